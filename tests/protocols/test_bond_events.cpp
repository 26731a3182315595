// The event location of the physical-time creep solver (protocols/implicit_creep.hpp): from the bond
// failure ratios before and after a trial step, each taken as linear in time, the time into the step
// at which the first bond reaches its strength and, for the bonds still below it, the least time to
// failure at their rate. The closed forms are those of a straight line, so the checks are exact to
// rounding (1e-12 relative).
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "protocols/implicit_creep.hpp"

namespace creepdem {
namespace {

BondRatio bond(std::uint32_t i, std::uint32_t j, double ratio) { return {i, j, false, 1, 0, ratio}; }

TEST(BondEvents, FirstCrossingAndTimeToFailureAreThoseOfStraightLines) {
    const double h = 10.0;
    // (0,1) crosses: 0.5 -> 1.5 reaches 1 at h/2. (0,2): 0.8 -> 1.2 at h/2 too, (1,2) 0.2 -> 1.1 at 8/9 h.
    // (2,3) rises 0.9 -> 0.95, to 1 in another 10 s; (3,4) falls; (4,5) is new (no ratio before).
    const std::vector<BondRatio> before{bond(0, 1, 0.5), bond(0, 2, 0.8), bond(1, 2, 0.2), bond(2, 3, 0.9), bond(3, 4, 0.7)};
    const std::vector<BondRatio> after{bond(0, 1, 1.5), bond(0, 2, 1.2), bond(1, 2, 1.1), bond(2, 3, 0.95), bond(3, 4, 0.6),
                                       bond(4, 5, 0.99)};
    const BondEventEstimate e = estimate_bond_events(before, after, h);
    EXPECT_NEAR(e.first_crossing, 0.5 * h, 1e-12 * h);
    EXPECT_NEAR(e.time_to_failure, 10.0, 1e-12 * 10.0);
    // Without the crossing bonds: no crossing, the same time to failure.
    const std::vector<BondRatio> below{bond(2, 3, 0.95), bond(3, 4, 0.6)};
    const BondEventEstimate f = estimate_bond_events(before, below, h);
    EXPECT_EQ(f.first_crossing, std::numeric_limits<double>::infinity());
    EXPECT_NEAR(f.time_to_failure, 10.0, 1e-12 * 10.0);
    // Nothing rising: neither.
    const BondEventEstimate g = estimate_bond_events(before, {bond(3, 4, 0.6)}, h);
    EXPECT_EQ(g.first_crossing, std::numeric_limits<double>::infinity());
    EXPECT_EQ(g.time_to_failure, std::numeric_limits<double>::infinity());
    // A new bond already at its strength crosses at the start of the step.
    EXPECT_EQ(estimate_bond_events(before, {bond(4, 5, 1.0)}, h).first_crossing, 0.0);
}

// The verdict on a trial step (judge_step_events), shared by creep holds and loading steps: each of
// its four outcomes at the boundaries that separate them (the crossing exactly t_event before the
// step's end is still taken at it; the retry aims half a tolerance past the crossing).
TEST(BondEvents, StepVerdictRetriesEarlyCrossingsAndTakesTheRestAtTheStepEnd) {
    using Kind = StepEventVerdict::Kind;
    const double h = 10.0, t_event = 1.0;
    auto estimate = [](double crossing, double to_failure) {
        BondEventEstimate e;
        e.first_crossing = crossing;
        e.time_to_failure = to_failure;
        return e;
    };
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_EQ(judge_step_events(estimate(inf, inf), false, h, t_event).kind, Kind::Accept);
    EXPECT_EQ(judge_step_events(estimate(inf, 1.5), false, h, t_event).kind, Kind::Accept);
    EXPECT_EQ(judge_step_events(estimate(inf, 1.0), false, h, t_event).kind, Kind::Event);  // due within t_event
    EXPECT_EQ(judge_step_events(estimate(inf, inf), true, 0.5, t_event).kind, Kind::Event);  // broke in the solve
    EXPECT_EQ(judge_step_events(estimate(9.0, inf), false, h, t_event).kind, Kind::Event);   // crossed t_event before the end
    const StepEventVerdict retry = judge_step_events(estimate(4.0, inf), false, h, t_event);
    EXPECT_EQ(retry.kind, Kind::Retry);
    EXPECT_DOUBLE_EQ(retry.retry_h, 4.5);
    // A retry at the aimed step finds the crossing within t_event of its end: no second retry.
    EXPECT_EQ(judge_step_events(estimate(4.0, inf), false, retry.retry_h, t_event).kind, Kind::Event);
}

}  // namespace
}  // namespace creepdem
