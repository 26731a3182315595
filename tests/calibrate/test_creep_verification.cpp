// The verification run of `creepdem calibrate-creep --lab` (src/calibrate/creep_verification.hpp):
// the stage list taken from a laboratory curve, the scenario it makes, and the per-stage verdict.

#include <gtest/gtest.h>

#include <string>

#include "calibrate/creep_verification.hpp"
#include "core/error.hpp"
#include "lab/load_stages.hpp"
#include "lab/synthetic_lab.hpp"

namespace creepdem::calibrate {
namespace {

lab::StagedCurve synthetic(std::vector<double> stresses, double duration, double interval) {
    lab::SyntheticTest t;
    t.model = analytic::BbmParams{.burgers = {.kelvin_modulus = 2e8, .kelvin_viscosity = 2.9e12, .maxwell_modulus = 1e8,
                                              .maxwell_viscosity = 8e12},
                                  .bond_modulus = 9.5e8};
    t.stresses = std::move(stresses);
    t.stage_duration = duration;
    t.interval = interval;
    return lab::detect_stages(lab::synthetic_curve(t));
}

// synthetic-lab's stages last `duration` each (docs/calibration.md section 8): the stage list must
// give them back, with their stresses. Tolerance: 2e-6 relative covers the last stage's 1e-6 margin
// (the times themselves are sums of a few doubles of ~1e5 s, exact to ~1e-15).
TEST(CreepVerification, StagesOfASyntheticCurveAreItsStressesAndDurations) {
    const auto staged = synthetic({2e6, 4e6, 6e6}, 86400.0, 1800.0);
    ASSERT_EQ(staged.stages.size(), 3u);
    const auto stages = lab_creep_stages(staged);
    ASSERT_EQ(stages.size(), 3u);
    const double expected_stress[] = {2e6, 4e6, 6e6};
    for (std::size_t k = 0; k < 3; ++k) {
        EXPECT_NEAR(stages[k].stress, expected_stress[k], 1e-9 * expected_stress[k]) << k;
        EXPECT_NEAR(stages[k].duration, 86400.0, 2e-6 * 86400.0) << k;
    }
}

// A curve with a load ramp between the stages and an irregular sampling: stage k lasts from its first
// row to the next stage's first row; the last one to its last row (plus the 1e-6 relative margin).
TEST(CreepVerification, DurationsRunFromStageStartToStageStart) {
    lab::LabCurve c;
    c.source = "ramp.csv";
    const double t[] = {0, 100, 200, 400, 500, 550, 600, 700, 1000, 1300};
    const double s[] = {0, 1e6, 1e6, 1e6, 1.5e6, 2e6, 2e6, 2e6, 2e6, 2e6};  // 500: a ramp row (a run of 1)
    for (std::size_t i = 0; i < 10; ++i) {
        c.time.push_back(t[i]);
        c.stress.push_back(s[i]);
        c.strain.push_back(1e-3 * s[i] / 2e6);
        c.line_numbers.push_back(i + 2);
    }
    const auto staged = lab::detect_stages(c);
    ASSERT_EQ(staged.stages.size(), 2u);
    const auto stages = lab_creep_stages(staged);
    EXPECT_DOUBLE_EQ(stages[0].duration, 550.0 - 100.0);
    EXPECT_NEAR(stages[1].duration, 1300.0 - 550.0, 1e-5 * 750.0);
    EXPECT_GE(stages[1].duration, 1300.0 - 550.0);  // never short of the last row
    EXPECT_DOUBLE_EQ(stages[1].stress, 2e6);
}

TEST(CreepVerification, TensileOrZeroStagesAreRefusedNamingTheStage) {
    lab::StagedCurve staged = synthetic({2e6, 4e6}, 86400.0, 3600.0);
    staged.stages[1].stress = -4e6;
    try {
        lab_creep_stages(staged);
        FAIL() << "a tensile stage was accepted";
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("stage 2"), std::string::npos) << m;
        EXPECT_NE(m.find("--no-verify"), std::string::npos) << m;
    }
}

TEST(CreepVerification, ScenarioGetsTheLabStagesAndKeepsItsTimeScale) {
    Scenario s;
    s.file = "creep.toml";
    CreepProtocolDef p;
    p.stages = {{3e6, 1000.0}};
    p.time_scale = 1e7;
    s.protocol = p;
    const auto staged = synthetic({2e6, 4e6}, 86400.0, 3600.0);
    const Scenario v = verification_scenario(s, staged);
    const auto& vp = std::get<CreepProtocolDef>(v.protocol);
    ASSERT_EQ(vp.stages.size(), 2u);
    EXPECT_NEAR(vp.stages[1].stress, 4e6, 1e-9 * 4e6);
    EXPECT_EQ(vp.time_scale, 1e7);
    s.protocol = UniaxialProtocolDef{};
    EXPECT_THROW(verification_scenario(s, staged), InputError);
}

StageCheck covered_stage(double dem_are) {
    StageCheck c;
    c.stage = 2;
    c.stress = 4e6;
    c.lab_rows = 24;
    c.rows_compared = 24;
    c.dem_are = dem_are;
    c.dem_max = 3 * dem_are;
    c.dem_bias = 0.02;
    c.fit_are = 0.001;
    return c;
}

// The rule of the header: ARE <= tolerance on a fully simulated stage without failure.
TEST(CreepVerification, AStageMatchesAtOrBelowTheTolerance) {
    EXPECT_TRUE(judge_stage(covered_stage(0.03), 0.03).matches);
    EXPECT_TRUE(judge_stage(covered_stage(0.029), 0.03).reasons.empty());
    const StageVerdict above = judge_stage(covered_stage(0.031), 0.03);
    EXPECT_FALSE(above.matches);
    ASSERT_EQ(above.reasons.size(), 1u);  // no crack, the fit follows the data: the DEM is what differs
    EXPECT_NE(above.reasons[0].find("a linear BBM cannot follow the DEM"), std::string::npos) << above.reasons[0];
    EXPECT_NE(above.reasons[0].find("2 % above"), std::string::npos) << above.reasons[0];
    StageCheck first = covered_stage(0.05);
    first.stage = 1;
    first.dem_bias = -0.04;
    const StageVerdict f = judge_stage(first, 0.03);
    ASSERT_EQ(f.reasons.size(), 1u);
    EXPECT_NE(f.reasons[0].find("calibrated stage"), std::string::npos) << f.reasons[0];
    EXPECT_NE(f.reasons[0].find("4 % below"), std::string::npos) << f.reasons[0];
}

// The mean signed error by hand: rows (lab, sim) = (1e-3, 1.1e-3), (2e-3, 1.9e-3), (4e-3, not compared).
TEST(CreepVerification, BiasIsTheMeanSignedRelativeErrorOverComparedRows) {
    lab::LabCurve c;
    c.source = "bias.csv";
    for (int i = 0; i < 4; ++i) {
        c.time.push_back(100.0 * i);
        c.stress.push_back(i == 0 ? 0.0 : 2e6);
        c.strain.push_back(i == 0 ? 0.0 : (i == 3 ? 4e-3 : 1e-3 * i));
        c.line_numbers.push_back(static_cast<std::size_t>(i) + 2);
    }
    const auto staged = lab::detect_stages(c);
    ASSERT_EQ(staged.stages.size(), 1u);
    const std::vector<double> sim = {0.0, 1.1e-3, 1.9e-3, std::numeric_limits<double>::quiet_NaN()};
    EXPECT_NEAR(stage_bias(staged, sim, staged.stages[0]), (0.1 - 0.05) / 2.0, 1e-12);
}

TEST(CreepVerification, StagesThatDoNotMatchAreNamedWithWhatTheRunShows) {
    StageCheck cracked = covered_stage(0.17);
    cracked.cracks = 32;
    cracked.fit_are = 0.05;  // the linear fit misses too
    const StageVerdict v = judge_stage(cracked, 0.03);
    EXPECT_FALSE(v.matches);
    ASSERT_EQ(v.reasons.size(), 2u);
    EXPECT_NE(v.reasons[0].find("32 bond(s) broke"), std::string::npos) << v.reasons[0];
    EXPECT_NE(v.reasons[1].find("fit itself misses"), std::string::npos) << v.reasons[1];

    StageCheck failed = covered_stage(0.01);  // small ARE over the rows before the failure: still no match
    failed.rows_compared = 6;
    failed.failed_here = true;
    const StageVerdict f = judge_stage(failed, 0.03);
    EXPECT_FALSE(f.matches);
    EXPECT_NE(f.reasons[0].find("failed by creep"), std::string::npos) << f.reasons[0];

    StageCheck unheld = covered_stage(0.01);
    unheld.held = false;
    const StageVerdict h = judge_stage(unheld, 0.03);
    EXPECT_FALSE(h.matches);
    EXPECT_NE(h.reasons[0].find("never reached the stage's stress"), std::string::npos) << h.reasons[0];

    StageCheck unreached = covered_stage(0.0);
    unreached.rows_compared = 0;
    unreached.dem_are = std::numeric_limits<double>::quiet_NaN();
    const StageVerdict u = judge_stage(unreached, 0.03);
    EXPECT_FALSE(u.matches);
    EXPECT_NE(u.reasons[0].find("did not reach"), std::string::npos) << u.reasons[0];
}

}  // namespace
}  // namespace creepdem::calibrate
