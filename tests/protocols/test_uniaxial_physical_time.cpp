// The uniaxial test in physical time (solver = "implicit"; stages/physical_time_strain_ramp.cpp) on the
// tiny BBM specimen (10 mm x 20 mm, ~400 grains, Table 7 contacts, creep group at 0.48 mm):
//  - at 0.5 /s the dashpots of every Burgers contact are locked (test ~0.02 s against viscous times of
//    2,160 s and more), so the physical-time test and the explicit one at the same rate load the same
//    elastic-brittle assembly: independent computations (FIRE equilibria at fixed platens against time
//    steps of the real masses) that must agree;
//  - at a rate whose test lasts several viscous times the creep contacts relax while they are loaded,
//    so the specimen is softer: the rate dependence the explicit test cannot show;
//  - (the same bits at 1 and 2 threads: the checkpoint test of this solver, tests/cli/test_checkpoint_cli.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "io/text_file.hpp"
#include "protocols/uniaxial.hpp"
#include "rock_scenario.hpp"
#include "scratch_dir.hpp"

namespace creepdem {
namespace {

std::string scenario(const std::string& protocol, double viscosity_divisor = 1.0, const std::string& output = "") {
    std::string s = test::rock_scenario_head("ucs_physical_time_test", 11e6, "creep_group_radius = 0.48e-3\n");
    s += test::table7_creep_table(viscosity_divisor);
    return s + "[protocol]\nkind = \"uniaxial\"\nstop_fraction = 0.9\n" + protocol + "[output]\nvtk = false\n" + output;
}

struct RunOutput {
    nlohmann::json results;
    std::string history;
};

RunOutput run(const std::string& text, const std::string& tag, int threads = 1) {
    Scenario sc = parse_scenario(text, tag + ".toml");
    sc.world.threads = threads;
    const test::ScratchDir scratch("protocols");
    const auto dir = scratch / tag;
    RecorderOptions o{dir, 10.0, false, false, false, std::nullopt, nullptr};
    EXPECT_EQ(run_uniaxial(sc, test::tiny_rock_specimen(), o), 0);
    const auto summary = nlohmann::json::parse(read_text_file(dir / "summary.json"));
    return {summary["results"], read_text_file(dir / "history.csv")};
}

double relative(double a, double b) { return std::abs(a - b) / std::abs(b); }

TEST(UniaxialPhysicalTime, AgreesWithTheExplicitTestWhenFastAndIsSofterWhenSlow) {
    // Fast: 0.5 /s, every dashpot locked (the test lasts ~0.02 s).
    const RunOutput exp = run(scenario("strain_rate = 0.5\n", 1.0, "history_every = 100\n"), "explicit_fast");
    const RunOutput imp = run(scenario("strain_rate = 0.5\nsolver = \"implicit\"\n"), "implicit_fast");
    ASSERT_EQ(imp.results["solver"], "implicit");
    EXPECT_EQ(imp.results["stop_reason"], "post_peak");
    const double e_exp = exp.results["young_modulus_Pa"], e_imp = imp.results["young_modulus_Pa"];
    const double s_exp = exp.results["ucs_Pa"], s_imp = imp.results["ucs_Pa"];
    std::printf("fast: E50 explicit %.4g implicit %.4g GPa; UCS %.4g / %.4g MPa\n", e_exp / 1e9, e_imp / 1e9, s_exp / 1e6,
                s_imp / 1e6);
    // E50 is elastic: the two agree to the explicit test's own quasi-static error, the platen imbalance
    // before the peak, plus 1 % for its sampling (a row every 100 steps).
    EXPECT_LT(relative(e_imp, e_exp), 0.01 + exp.results["max_platen_imbalance_pre_peak"].get<double>());
    // The peak depends on which bonds break first, and the explicit cascades are dynamic where the
    // physical-time ones are quasi-static: 10 % (measured: 0.1 %).
    EXPECT_LT(relative(s_imp, s_exp), 0.10);

    // Slow: viscosities / 10 (Kelvin time 216 s, Maxwell time 2,160 s) at 1e-5 /s, a test of ~1,000 s,
    // several Kelvin times, in steps of 1e-4 strain (h = 10 s, 0.05 Kelvin times). (At 0.5 /s these
    // viscosities are still locked: the fast run stands for both.)
    const std::string slow = scenario("strain_rate = 1e-5\nsolver = \"implicit\"\nstrain_increment = 1e-4\n", 10.0);
    const RunOutput one = run(slow, "slow_t1", 1);
    const double e_slow = one.results["young_modulus_Pa"], s_slow = one.results["ucs_Pa"];
    std::printf("slow: E50 %.4g GPa, UCS %.4g MPa, physical time %.4g s\n", e_slow / 1e9, s_slow / 1e6,
                one.results["physical_time_s"].get<double>());
    // The relaxed creep contacts carry less of the load: softer by more than the solver's noise (the
    // equilibria are converged to 1e-6 of the mean contact force; 1 % is far above it), and weaker.
    EXPECT_LT(e_slow, 0.99 * e_imp);
    EXPECT_LT(s_slow, s_imp);
    EXPECT_GT(one.results["physical_time_s"].get<double>(), 100.0);
    // The same bits at 2 threads: Checkpoints.PhysicalTimeUniaxialInterruptedAndResumedGivesTheSameResults
    // resumes a run of this solver at 2 threads and compares it with the 1-thread one byte for byte.
}

}  // namespace
}  // namespace creepdem
