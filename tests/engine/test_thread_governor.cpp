// The thread governor (engine/thread_governor.hpp) on a simulated machine: each thread count steps at
// a given rate, the clock advances by 1/rate per step, and the governor's choices decide the
// throughput. The bounds follow from its schedule: after the first round it probes each other count
// for one 0.2 s window per 8-64 windows on the chosen one, so it loses at most a few percent.

#include <functional>

#include <gtest/gtest.h>

#include "engine/thread_governor.hpp"

namespace creepdem {
namespace {

struct Simulated {
    double seconds = 0.0;
    std::uint64_t steps = 0;
};

// Runs the governor for `duration` simulated seconds; rate(threads, t) in steps/s.
Simulated run_governed(ThreadGovernor& g, double t0, double duration, const std::function<double(int, double)>& rate) {
    Simulated s;
    double t = t0;
    int threads = g.threads();
    while (t < t0 + duration) {
        t += 1.0 / rate(threads, t);
        ++s.steps;
        if (g.wants_clock()) threads = g.step_done(t);
    }
    s.seconds = t - t0;
    return s;
}

TEST(ThreadGovernor, CandidatesAreTheMaximumAndItsHalvesDownToOne) {
    EXPECT_EQ(ThreadGovernor(8).candidates(), (std::vector<int>{8, 4, 2, 1}));
    EXPECT_EQ(ThreadGovernor(6).candidates(), (std::vector<int>{6, 3, 1}));
    EXPECT_EQ(ThreadGovernor(1).candidates(), (std::vector<int>{1}));
    EXPECT_EQ(ThreadGovernor(2).threads(), 2);  // starts with the maximum
}

TEST(ThreadGovernor, OnAnIdleMachineItRunsTheMaximumAndLosesAtMostTwoPercent) {
    ThreadGovernor g(2);
    // 2 threads 1.8x faster than 1 (measured on the bonded bench, bench/README.md); 5,000 steps/s.
    auto rate = [](int threads, double) { return threads == 2 ? 9000.0 : 5000.0; };
    const Simulated s = run_governed(g, 0.0, 120.0, rate);
    const double throughput = static_cast<double>(s.steps) / s.seconds;
    EXPECT_EQ(g.threads(), 2);
    EXPECT_GT(throughput, 0.98 * 9000.0);
    EXPECT_LT(throughput, 9000.0);  // it did probe 1 thread
}

TEST(ThreadGovernor, WithACoreTakenByAnotherProcessItRunsOneThread) {
    ThreadGovernor g(2);
    // Measured with a busy loop on one of 2 cores: 2 threads 2.5x slower than 1.
    auto rate = [](int threads, double) { return threads == 2 ? 2000.0 : 5000.0; };
    const Simulated s = run_governed(g, 0.0, 120.0, rate);
    EXPECT_EQ(g.threads(), 1);
    EXPECT_GT(static_cast<double>(s.steps) / s.seconds, 0.97 * 5000.0);
}

TEST(ThreadGovernor, WhenAnotherProcessStartsItMovesToOneThreadWithinASecond) {
    ThreadGovernor g(2);
    const double busy_from = 30.0;
    auto rate = [&](int threads, double t) {
        if (t < busy_from) return threads == 2 ? 9000.0 : 5000.0;
        return threads == 2 ? 2000.0 : 5000.0;
    };
    run_governed(g, 0.0, busy_from, rate);
    ASSERT_EQ(g.threads(), 2);
    // The chosen count's rate collapses below 0.7x the rate it was chosen on: it probes again at once.
    // At most three 0.2 s windows: the one the change falls in, one that sees the drop, one probe.
    run_governed(g, busy_from, 1.0, rate);
    EXPECT_EQ(g.threads(), 1);
    // And when the other process ends, it returns to 2 threads at its next probe (at most 64 windows).
    auto quiet = [](int threads, double) { return threads == 2 ? 9000.0 : 5000.0; };
    run_governed(g, busy_from + 1.0, 64 * ThreadGovernor::kWindowSeconds + 1.0, quiet);
    EXPECT_EQ(g.threads(), 2);
}

TEST(ThreadGovernor, APhaseOfCostlierStepsOnAnIdleMachineDoesNotMakeItProbe) {
    ThreadGovernor g(2);
    // At t = 30 s the run enters a phase whose steps cost 1.6x more, on every count (a solver phase,
    // not another process): 2 threads stay faster than 1 thread's last rate, so no probe is due to it.
    auto rate = [](int threads, double t) {
        const double r = threads == 2 ? 9000.0 : 5000.0;
        return t < 30.0 ? r : r / 1.6;
    };
    run_governed(g, 0.0, 30.0, rate);
    const std::uint64_t one_before = g.steps_per_candidate()[1];
    run_governed(g, 30.0, 30.0, rate);
    const double one_during = static_cast<double>(g.steps_per_candidate()[1] - one_before);
    EXPECT_EQ(g.threads(), 2);
    // At most the scheduled probes: one 0.2 s window per 64 windows (12.8 s), so at most 3 in 30 s.
    EXPECT_LE(one_during, 3.0 * 0.21 * 5000.0 / 1.6);
}

TEST(ThreadGovernor, NearlyEqualRatesDoNotMakeItSwitchBackAndForth) {
    ThreadGovernor g(2);
    auto rate = [](int threads, double) { return threads == 2 ? 5100.0 : 5000.0; };  // within the 5 % margin
    run_governed(g, 0.0, 60.0, rate);
    EXPECT_EQ(g.threads(), 2);
    // Every step after the first probe round ran on 2 threads except one probe window per round.
    const auto& steps = g.steps_per_candidate();
    EXPECT_GT(static_cast<double>(steps[0]) / static_cast<double>(steps[0] + steps[1]), 0.95);
}

TEST(ThreadGovernor, ASmallWorldReadsTheClockAboutOncePerMillisecondNotEveryStep) {
    ThreadGovernor g(2);
    std::uint64_t reads = 0, steps = 0;
    double t = 0.0;
    int threads = g.threads();
    while (t < 10.0) {  // 1e6 steps/s: a clock read per step would cost a few percent
        t += 1e-6;
        ++steps;
        if (g.wants_clock()) {
            ++reads;
            threads = g.step_done(t);
        }
    }
    (void)threads;
    EXPECT_LT(static_cast<double>(reads), 10.0 / 0.5e-3);  // at most one read per 0.5 ms
    EXPECT_GT(static_cast<double>(reads), 10.0 / 8e-3);    // and enough to close 0.2 s windows on time
    EXPECT_EQ(steps, g.steps_per_candidate()[0] + g.steps_per_candidate()[1]);
}

TEST(ThreadGovernor, AWorldAssignedOverAnotherKeepsItsGovernorAndACopyContinuesIt) {
    // The physical-time solver restores a backup World after a rejected trial (world = backup): the
    // governor must not rewind with it, or it returns to the probe it was in when the backup was made.
    ThreadGovernorSlot running;
    running.governor = ThreadGovernor(2);
    auto rate = [](int threads, double) { return threads == 2 ? 9000.0 : 5000.0; };
    const ThreadGovernorSlot backup = running;  // taken early, during the first probe round
    run_governed(running.governor, 0.0, 10.0, rate);
    const std::uint64_t steps = running.governor.steps_per_candidate()[0];
    ASSERT_GT(steps, 0u);
    running = backup;  // the restore
    EXPECT_EQ(running.governor.steps_per_candidate()[0], steps);
    const ThreadGovernorSlot copy = running;  // a new World from this one continues what it learnt
    EXPECT_EQ(copy.governor.steps_per_candidate()[0], steps);
    EXPECT_EQ(copy.governor.threads(), 2);
}

TEST(ThreadGovernor, OneCandidateNeverAsksForTheClock) {
    ThreadGovernor g(1);
    for (int k = 0; k < 1000; ++k) EXPECT_FALSE(g.wants_clock());
    EXPECT_EQ(g.threads(), 1);
}

}  // namespace
}  // namespace creepdem
