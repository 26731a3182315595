#pragma once
// How many OpenMP threads a World uses when the user leaves it to the program (threads = 0, "auto";
// docs/dev/threads.md). Chosen by measurement, because the best count depends on what else the
// machine runs: on an idle 2-core machine 2 threads step a 10,000-grain bonded specimen 1.8x faster
// than 1, but with another process keeping one core busy the threads wait at every barrier for a
// descheduled partner and 2 threads were measured 2.5x SLOWER than 1 (bench/README.md).
//
// The governor measures the step rate (steps per wall-clock second) of each candidate count (the
// maximum, its halves, ..., 1) over windows of about 0.2 s, runs the fastest, and probes the others
// again after a while (sooner when the chosen count's rate drops below theirs). Results never depend on the
// thread count (every parallel loop writes disjoint data, docs/dev/architecture.md), so this changes
// only the speed.

#include <cstdint>
#include <vector>

namespace creepdem {

class ThreadGovernor {
public:
    /// Candidates max_threads, max_threads/2, ..., 1; starts with max_threads.
    explicit ThreadGovernor(int max_threads = 1);

    /// One step done at wall-clock time `now` [s] (any monotonic clock). Returns the thread count for
    /// the next step.
    int step_done(double now);
    /// Whether the clock should be read after this step: the governor reads it about every
    /// millisecond, not at every step of a small world (a clock read costs tens of ns). Call once per
    /// step; when it returns true, call step_done with the time.
    bool wants_clock();

    int threads() const { return candidates_[current_]; }
    const std::vector<int>& candidates() const { return candidates_; }
    /// Steps run with each candidate so far (same order as candidates()).
    const std::vector<std::uint64_t>& steps_per_candidate() const { return steps_run_; }

    static constexpr double kWindowSeconds = 0.2;   ///< one rate measurement [s]
    static constexpr int kFirstExploitWindows = 8;  ///< windows on the chosen count before probing again
    static constexpr int kMaxExploitWindows = 64;   ///< ... doubled each time the same count wins, up to this
    static constexpr double kSwitchMargin = 1.05;   ///< another count must be this much faster to switch
    static constexpr double kDropRatio = 0.7;       ///< re-probe at once when the rate falls below this x the rate
                                                    ///< chosen on, and below another count's last rate

private:
    void close_window(double now);
    void queue_probes();  // a probe round over every candidate but the chosen one
    void start_probes();  // ... begun now, with the first of them

    std::vector<int> candidates_;
    std::vector<double> rate_;          // last measured steps/s per candidate (0 = not measured)
    std::vector<std::uint64_t> steps_run_;
    std::vector<std::size_t> probe_queue_;  // candidates still to measure in this round
    std::size_t current_ = 0;
    std::size_t chosen_ = 0;            // the count exploited between probe rounds
    double chosen_rate_ = 0.0;
    int exploit_windows_ = kFirstExploitWindows;
    int windows_left_ = 0;
    bool probing_ = false;
    bool started_ = false;
    double window_start_ = 0.0;
    std::uint64_t window_steps_ = 0;
    std::uint64_t clock_stride_ = 1, until_clock_ = 1;
    double last_clock_ = 0.0;
};

/// A World's governor: a copy of a World continues what its governor has learnt, but assigning
/// another World over one keeps the governor it had (the physical-time solver restores a backup after
/// a rejected trial: that rewinds the world, not the machine; a rewound governor would return to the
/// probe it was in when the backup was taken, trial after trial).
struct ThreadGovernorSlot {
    ThreadGovernor governor;
    ThreadGovernorSlot() = default;
    ThreadGovernorSlot(const ThreadGovernorSlot&) = default;
    ThreadGovernorSlot(ThreadGovernorSlot&&) = default;
    ThreadGovernorSlot& operator=(const ThreadGovernorSlot&) { return *this; }
    ThreadGovernorSlot& operator=(ThreadGovernorSlot&&) noexcept { return *this; }
    ~ThreadGovernorSlot() = default;
};

}  // namespace creepdem
