// Step control's memory of failed solves (protocols/failed_step_memory.hpp), driven by a model of the
// stall it was made for: a solver whose equilibrium solve fails for every step longer than h_star
// (the flowing small specimen: 1.68 s converged in ~1,000 cycles, 2.36 s and 3.37 s never in 200,000)
// under a controller that wants to double the step after every accepted one. Without the memory every
// second trial fails. With it the failed trials grow only like the logarithm of the accepted steps
// (the patience doubles at each failure) and no accepted step is shorter than h_star / 2.
#include <algorithm>
#include <cstdint>
#include <cstdio>

#include <gtest/gtest.h>

#include "protocols/failed_step_memory.hpp"

namespace creepdem {
namespace {

struct Tally {
    std::uint64_t accepted = 0, failed = 0;
    double smallest = 1e300, sum = 0.0;
};

Tally drive(double h_star, std::uint64_t accepted_steps, bool with_memory) {
    FailedStepMemory memory;
    Tally t;
    double h = 0.01 * h_star;
    while (t.accepted < accepted_steps) {
        if (h > h_star) {  // the solve does not converge: halve, as the solver does
            ++t.failed;
            if (with_memory) memory.failed(h);
            h *= 0.5;
            continue;
        }
        ++t.accepted;
        if (t.accepted > 20) {  // past the start's doublings
            t.smallest = std::min(t.smallest, h);
            t.sum += h;
        }
        if (with_memory) memory.accept();
        h = with_memory ? memory.limit(2.0 * h) : 2.0 * h;
    }
    return t;
}

TEST(FailedStepMemory, AStepThatKeepsFailingIsTriedLogarithmicallyRarely) {
    const double h_star = 1.7;
    const std::uint64_t n = 20000;
    const Tally without = drive(h_star, n, false);
    const Tally with = drive(h_star, n, true);
    std::printf("[ measured ] failed trials over %llu accepted steps: %llu without memory, %llu with; mean step %.3g h*\n",
                static_cast<unsigned long long>(n), static_cast<unsigned long long>(without.failed),
                static_cast<unsigned long long>(with.failed), with.sum / (n - 20) / h_star);
    EXPECT_GT(without.failed, n / 3);  // the stall: a failure for about every second accepted step
    // Each lift that fails costs at most 3 trials (a cap above h* shrinks by 0.7 per failure, and a
    // lift multiplies it by 1.5 < 0.7^-2), and the lifts come after 8, 16, 32 ... accepted steps until
    // the patience saturates at 4096: log2(4096/8) + 1 = 10 lifts, then one per 4096 steps.
    const double lifts = 10.0 + static_cast<double>(n) / FailedStepMemory::kMaxPatience;
    EXPECT_LE(static_cast<double>(with.failed), 3.0 * (lifts + 1.0));
    // The accepted steps stay near the longest that converges.
    EXPECT_GT(with.smallest, 0.5 * h_star);  // at worst the halved step after a failed trial (> h*)
    EXPECT_GT(with.sum / static_cast<double>(n - 20), 0.45 * h_star);
}

TEST(FailedStepMemory, WithoutAFailureTheStepIsNeverCapped) {
    FailedStepMemory memory;
    for (int i = 0; i < 100; ++i) memory.accept();
    EXPECT_EQ(memory.limit(1e30), 1e30);
    memory.failed(2.0);
    EXPECT_DOUBLE_EQ(memory.limit(1e30), 1.4);
    for (std::uint32_t i = 0; i < FailedStepMemory::kFirstPatience; ++i) memory.accept();
    EXPECT_DOUBLE_EQ(memory.limit(1e30), 1.4 * 1.5);  // lifted after the patience
}

}  // namespace
}  // namespace creepdem
