#pragma once
// Progress of a long run on stderr.
//
// On a terminal: one bar redrawn in place with '\r', at most every 0.1 s (redrawing costs a write
// system call; a DEM loop may call update() every step):
//   [run] [##########--------------]  42% step 420000/1000000  12.3k/s ETA 3m12s
// Anywhere else (a log file, a batch system, a pipe): a plain line every 10 s, and nothing in
// between, so that a log of a week-long run stays readable:
//   [run] 42% step 420000/1000000 ETA 3m12s
// finish() prints the closing line (elapsed time instead of the ETA) in both modes.
//
// The ETA assumes the average rate since construction holds for the rest of the run; a caller that
// cannot know where its run ends yet says so (update's eta_known), and the ETA reads "--".

#include <cstdio>
#include <optional>
#include <string>
#include <string_view>

#include "io/seconds_clock.hpp"

namespace creepdem {

struct ProgressOptions {
    double terminal_interval_s = 0.1;      ///< minimum time between redraws on a terminal [s]
    double log_interval_s = 10.0;          ///< time between plain lines off a terminal [s]
    std::optional<bool> terminal;          ///< overrides isatty(fileno(stream)) when set
    SecondsClock clock = steady_seconds;   ///< wall clock [s]
    int bar_width = 24;                    ///< characters inside the bar's brackets
    bool show_rate = true;                 ///< the work done per second (off where the work is a fraction)
    /// With counts passed to update(): the count's rate is shown as "<rate> <count_unit>/s", measured
    /// over the last window of at least rate_window_s (a run's speed now, not its average since the start).
    std::string count_unit;
    double rate_window_s = 2.0;            ///< [s]
};

class ProgressReporter {
public:
    /// `total_work` in the caller's unit (steps, simulated seconds); <= 0 counts as already complete.
    ProgressReporter(std::string label, double total_work, std::FILE* stream = stderr, ProgressOptions options = {});
    /// Ends a bar left open (a run that threw) with a newline, so that the error starts on its own line.
    ~ProgressReporter();
    ProgressReporter(const ProgressReporter&) = delete;
    ProgressReporter& operator=(const ProgressReporter&) = delete;

    /// Records `done_work` and prints if the throttle allows. `extra_text` (e.g. "step 420/1000")
    /// goes after the percentage; it is kept for finish(). `eta_known` false: the end of the run is not
    /// known yet (a test that stops after a peak it has not reached), so the ETA reads "--".
    /// `count` (e.g. the World's step count), with ProgressOptions::count_unit: its rate is shown.
    void update(double done_work, std::string_view extra_text = {}, bool eta_known = true,
                std::optional<double> count = std::nullopt);

    /// Prints the closing line once (later calls do nothing): last percentage, extra text (this one
    /// or the last update's) and the elapsed time.
    void finish(std::string_view extra_text = {});

    [[nodiscard]] bool is_terminal() const { return terminal_; }

private:
    [[nodiscard]] int scaled_floor(int scale) const;  // floor(scale * done / total), clamped to [0, scale]
    [[nodiscard]] std::string plain_line(std::string_view tail) const;
    [[nodiscard]] std::string eta_text(double now) const;
    void draw_bar(double now, bool final);
    void print_line(const std::string& line);

    std::string label_;
    double total_work_;
    std::FILE* stream_;
    ProgressOptions options_;
    bool terminal_;
    double start_s_;
    double last_print_s_;
    bool printed_any_ = false;
    bool bar_open_ = false;  // a bar is on screen without its newline
    bool finished_ = false;
    std::size_t last_bar_length_ = 0;
    double done_work_ = 0.0;
    bool eta_known_ = true;
    std::string extra_;
    // The count's rate: the window's start, and the rate of the last complete window (< 0: none yet).
    double count_mark_ = 0.0, count_mark_s_ = 0.0, count_rate_ = -1.0;
    bool count_marked_ = false;
    [[nodiscard]] std::string rate_text() const;
};

/// Duration as the progress lines write it: "42s", "3m12s", "2h05m07s"; "--" when negative or not finite.
[[nodiscard]] std::string format_duration(double seconds);

/// Rate with an SI prefix and 3 significant digits: "950", "12.3k", "4.56M".
[[nodiscard]] std::string format_rate(double per_second);

}  // namespace creepdem
