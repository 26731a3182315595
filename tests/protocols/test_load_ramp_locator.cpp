// The load ramp of the physical-time creep solver (protocols/load_ramp_locator.hpp) driven by
// synthetic bond responses instead of equilibrium solves: a bond whose failure ratio is linear in the
// load is broken within the tolerance of its strength; one that grows faster than linearly is still
// located in a bounded number of trials (the bracket); and a path-dependent bond that a long trial
// breaks but short ones never do (as friction following each solve can make it) does not stop the
// ramp: the trials reach the full load.
#include <cmath>
#include <functional>
#include <vector>

#include <gtest/gtest.h>

#include "protocols/load_ramp_locator.hpp"

namespace creepdem {
namespace {

BondRatio bond(double ratio) { return {0, 1, false, 1, 0, ratio}; }

// One bond on a ramp: `response(f, d)` is its failure ratio after a trial to the load fraction f that
// was d long. Returns where it broke (or -1), and the locator for its counters.
struct RampOutcome {
    double broke_at = -1.0;
    LoadRampLocator ramp;
};
RampOutcome run_ramp(const std::function<double(double, double)>& response, std::uint64_t max_trials) {
    RampOutcome out;
    LoadRampLocator& ramp = out.ramp;
    bool intact = true;
    double committed = 0.0;  // the ratio in the committed state
    while (!ramp.finished() && ramp.trials() < max_trials) {
        const double f = ramp.trial(), d = ramp.increment();
        const double r = response(f, d);
        const std::vector<BondRatio> before = intact ? std::vector<BondRatio>{bond(committed)} : std::vector<BondRatio>{};
        const std::vector<BondRatio> after = intact ? std::vector<BondRatio>{bond(r)} : std::vector<BondRatio>{};
        switch (ramp.judge(before, after, false)) {
            case LoadRampLocator::Verdict::Reached: committed = r; break;
            case LoadRampLocator::Verdict::Retry: break;  // the state before the trial stays
            case LoadRampLocator::Verdict::Break:
                intact = false;
                out.broke_at = f;
                break;
            case LoadRampLocator::Verdict::Cascade: ADD_FAILURE() << "no other model broke"; break;
        }
    }
    return out;
}

TEST(LoadRampLocator, ALinearBondBreaksWithinTheToleranceOfItsStrength) {
    const double strength = 0.437;  // the load fraction at which the ratio reaches 1
    const RampOutcome o = run_ramp([&](double f, double) { return f / strength; }, 100);
    EXPECT_TRUE(o.ramp.finished());
    EXPECT_GE(o.broke_at, strength - 1e-12);
    EXPECT_LE(o.broke_at, strength + o.ramp.tolerance());
    EXPECT_EQ(o.ramp.breaks(), 1u);
    EXPECT_LE(o.ramp.trials(), 4u);  // the full trial, the one past the break, the rest of the ramp
    EXPECT_FALSE(o.ramp.elastic());
}

TEST(LoadRampLocator, AFasterThanLinearBondIsBracketedInABoundedNumberOfTrials) {
    // ratio = (f/0.6)^8: every secant falls short of the break; the bracket halves at least every
    // second trial, so locating it to 1e-3 of a bracket < 1 takes at most ~2 log2(1e3) = 20 short trials.
    const RampOutcome o = run_ramp([](double f, double) { return std::pow(f / 0.6, 8); }, 200);
    EXPECT_TRUE(o.ramp.finished());
    EXPECT_GE(o.broke_at, 0.6 - 1e-12);
    EXPECT_LE(o.broke_at, 0.6 + o.ramp.tolerance());
    EXPECT_LE(o.ramp.trials(), 40u);
}

TEST(LoadRampLocator, APathDependentBondDoesNotStopTheRamp) {
    // Long trials (d > 0.05) see ratio (f/0.4)^3; short ones never reach the strength (<= 0.999). The
    // bracket found by the long trials then closes onto a break that the short trials approaching it
    // never meet: without the step to the bracket's top, the trials shrank to zero length for ever.
    const RampOutcome o = run_ramp(
        [](double f, double d) {
            const double r = std::pow(f / 0.4, 3);
            return d > 0.05 ? r : std::min(r, 0.999);
        },
        2000);
    EXPECT_TRUE(o.ramp.finished()) << "stood at " << o.ramp.done() << " after " << o.ramp.trials() << " trials";
    EXPECT_LE(o.ramp.trials(), 200u);
}

TEST(LoadRampLocator, TheTrialThatBracketedABreakAimsTheNext) {
    // Two bonds, linear in the load, strengths at 0.4 and 0.7 of the increment (the second unaffected
    // by the first's break). The first trial, to the full load, crosses both; after the first is
    // located and broken, the next trial goes just past the second's crossing on that trial's secant,
    // not to the full load again: 1.0, 0.4, 0.7, 1.0 = 4 trials (5 when every break restarts at 1.0).
    LoadRampLocator ramp;
    const double strength[2] = {0.4, 0.7};
    bool intact[2] = {true, true};
    double committed[2] = {0.0, 0.0};
    double broke_at[2] = {-1.0, -1.0};
    auto ratios = [&](const double* r) {
        std::vector<BondRatio> v;
        for (int b = 0; b < 2; ++b)
            if (intact[b]) v.push_back({0, static_cast<std::uint32_t>(b + 1), false, 1, static_cast<std::size_t>(b), r[b]});
        return v;
    };
    while (!ramp.finished() && ramp.trials() < 20) {
        const double f = ramp.trial();
        const double r[2] = {f / strength[0], f / strength[1]};
        const std::vector<BondRatio> before = ratios(committed), after = ratios(r);
        switch (ramp.judge(before, after, false)) {
            case LoadRampLocator::Verdict::Reached: committed[0] = r[0]; committed[1] = r[1]; break;
            case LoadRampLocator::Verdict::Retry: break;
            case LoadRampLocator::Verdict::Break:
                for (int b = 0; b < 2; ++b) {
                    if (intact[b] && r[b] >= 1.0 - 1e-12) {
                        intact[b] = false;
                        broke_at[b] = f;
                    }
                }
                committed[0] = r[0];
                committed[1] = r[1];
                break;
            case LoadRampLocator::Verdict::Cascade: ADD_FAILURE() << "no other model broke"; break;
        }
    }
    EXPECT_TRUE(ramp.finished());
    for (int b = 0; b < 2; ++b) {
        EXPECT_GE(broke_at[b], strength[b] - 1e-12) << b;
        EXPECT_LE(broke_at[b], strength[b] + ramp.tolerance()) << b;
    }
    EXPECT_EQ(ramp.breaks(), 2u);
    EXPECT_EQ(ramp.trials(), 4u);
}

TEST(LoadRampLocator, AnElasticRampIsOneTrial) {
    const RampOutcome o = run_ramp([](double f, double) { return 0.5 * f; }, 10);
    EXPECT_TRUE(o.ramp.finished());
    EXPECT_EQ(o.ramp.trials(), 1u);
    EXPECT_TRUE(o.ramp.elastic());
    EXPECT_LT(o.broke_at, 0.0);
}

}  // namespace
}  // namespace creepdem
