// The creep-life law's fit and its files: points made from a known law t_f = A exp(-b r) give back A
// and b to rounding; noise lowers R^2 below 1; tests that outlived their stage, or failed on loading,
// stay out of the fit but in the table; run folders are read from their summary.json with located
// refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "lab/creep_life.hpp"
#include "scratch_dir.hpp"

namespace creepdem {
namespace {

CreepLifePoint point(double r, double t, bool failed) {
    CreepLifePoint p;
    p.stress_ratio = r;
    p.stress = r * 1e7;
    p.strength = 1e7;
    p.duration = 3.15576e7;
    p.failed = failed;
    p.time_to_failure = failed ? t : p.duration;
    return p;
}

TEST(CreepLife, FitRecoversAKnownLaw) {
    const double a = 3.0e12, b = 25.0;
    std::vector<CreepLifePoint> pts;
    for (double r : {0.75, 0.8, 0.85, 0.9, 0.95}) pts.push_back(point(r, a * std::exp(-b * r), true));
    pts.push_back(point(0.7, 0.0, false));   // outlived its stage: a lower bound, not fitted
    pts.push_back(point(1.02, 0.0, true));   // failed on loading: t_f = 0, not on a log axis
    const CreepLifeFit fit = fit_creep_life(pts);
    ASSERT_TRUE(fit.ok);
    EXPECT_EQ(fit.points, 5u);
    EXPECT_NEAR(fit.b, b, 1e-9 * b);
    EXPECT_NEAR(fit.a, a, 1e-8 * a);
    EXPECT_NEAR(fit.r_squared, 1.0, 1e-12);
    // Scatter of +-factor 2 around the law: the slope stays close, R^2 falls.
    std::vector<CreepLifePoint> noisy;
    int k = 0;
    for (double r : {0.75, 0.8, 0.85, 0.9, 0.95}) noisy.push_back(point(r, a * std::exp(-b * r) * (k++ % 2 ? 2.0 : 0.5), true));
    const CreepLifeFit f2 = fit_creep_life(noisy);
    EXPECT_LT(f2.r_squared, 0.999);
    EXPECT_NEAR(f2.b, b, 0.25 * b);
}

TEST(CreepLife, NoLawFromFewerThanTwoRatios) {
    EXPECT_FALSE(fit_creep_life({point(0.9, 100.0, true)}).ok);
    EXPECT_FALSE(fit_creep_life({point(0.9, 100.0, true), point(0.9, 200.0, true), point(0.8, 0.0, false)}).ok);
}

TEST(CreepLife, TableIsSortedByRatioAndMarksTheSurvivors) {
    const std::string csv = creep_life_csv({point(0.9, 50.0, true), point(0.7, 0.0, false)});
    EXPECT_EQ(csv, "stress_ratio,stress_Pa,time_to_failure_s,failed\n"
                   "0.69999999999999996,7000000,31557600,0\n"
                   "0.90000000000000002,9000000,50,1\n");
}

TEST(CreepLife, RunFoldersAreReadFromTheirSummary) {
    const test::ScratchDir scratch("creep_life");
    const auto run = scratch / "point_0001";
    std::filesystem::create_directories(run);
    std::ofstream(run / "summary.json") << R"({"status": "completed", "results": {"protocol": "creep", "failed": true,
        "failure": {"time_in_stage_s": 1234.5}, "strength": {"ucs_Pa": 1.05e7},
        "stages": [{"stress_ratio": 0.8, "stress_Pa": 8.4e6, "duration_s": 86400.0}]}})";
    const auto runs = creep_life_runs(scratch.path());
    ASSERT_EQ(runs.size(), 1u);
    const CreepLifePoint p = read_creep_life_point(runs[0]);
    EXPECT_EQ(p.stress_ratio, 0.8);
    EXPECT_EQ(p.time_to_failure, 1234.5);
    EXPECT_TRUE(p.failed);
    EXPECT_EQ(p.strength, 1.05e7);
    EXPECT_FALSE(p.immediate);
    // 5 s against a fastest viscous time of 1000 s: failed at once, at the loading strength.
    std::ofstream(run / "summary.json") << R"({"status": "completed", "results": {"protocol": "creep", "failed": true,
        "shortest_viscous_time_s": 1000.0, "failure": {"time_in_stage_s": 5.0}, "strength": {"ucs_Pa": 1.05e7},
        "stages": [{"stress_ratio": 0.97, "stress_Pa": 1.0e7, "duration_s": 86400.0, "creep_steps": 4}]}})";
    EXPECT_TRUE(read_creep_life_point(run).immediate);
    // A multi-stage test is not a creep-life point, and says so.
    std::ofstream(run / "summary.json") << R"({"status": "completed", "results": {"protocol": "creep", "failed": false,
        "strength": {"ucs_Pa": 1e7}, "stages": [{}, {}]}})";
    try {
        (void)read_creep_life_point(run);
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("one stage; this one has 2"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("point_0001"), std::string::npos) << e.what();
    }
    EXPECT_THROW((void)creep_life_runs(scratch / "nothing_here"), InputError);
}

}  // namespace
}  // namespace creepdem

namespace creepdem {
namespace {

TEST(CreepLife, AnImmediateFailureIsNotFitted) {
    const double a = 3.0e12, b = 25.0;
    std::vector<CreepLifePoint> pts;
    for (double r : {0.8, 0.85, 0.9}) pts.push_back(point(r, a * std::exp(-b * r), true));
    CreepLifePoint edge = point(0.96, 0.1, true);
    edge.immediate = true;
    pts.push_back(edge);
    const CreepLifeFit fit = fit_creep_life(pts);
    EXPECT_EQ(fit.points, 3u);
    EXPECT_NEAR(fit.b, b, 1e-9 * b);
}

}  // namespace
}  // namespace creepdem
