// The uniaxial test in physical time (solver = "implicit"; stages/physical_time_strain_ramp.cpp) on the
// tiny BBM specimen (10 mm x 20 mm, ~400 grains, Table 7 contacts, creep group at 0.48 mm):
//  - at 0.5 /s the dashpots of every Burgers contact are locked (test ~0.02 s against viscous times of
//    2,160 s and more), so the physical-time test and the explicit one at the same rate load the same
//    elastic-brittle assembly: independent computations (FIRE equilibria at fixed platens against time
//    steps of the real masses) that must agree;
//  - at a rate whose test lasts several viscous times the creep contacts relax while they are loaded,
//    so the specimen is softer: the rate dependence the explicit test cannot show;
//  - the result is the same for 1 and 2 threads, bit for bit.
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
    return s + "[protocol]\nkind = \"uniaxial\"\nstop_fraction = 0.7\n" + protocol + "[output]\nvtk = false\n" + output;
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

TEST(UniaxialPhysicalTime, AtAFastRateItAgreesWithTheExplicitTest) {
    const RunOutput exp = run(scenario("strain_rate = 0.5\n", 1.0, "history_every = 100\n"), "explicit_fast");
    const RunOutput imp = run(scenario("strain_rate = 0.5\nsolver = \"implicit\"\n"), "implicit_fast");
    ASSERT_EQ(imp.results["solver"], "implicit");
    EXPECT_EQ(imp.results["stop_reason"], "post_peak");
    // E50 is elastic: the two must agree to the explicit test's own quasi-static error, the platen
    // imbalance before the peak (a few % at 0.5 /s), plus 1 % for its sampling (100 steps).
    const double tol_e = 0.01 + exp.results["max_platen_imbalance_pre_peak"].get<double>();
    EXPECT_LT(relative(imp.results["young_modulus_Pa"], exp.results["young_modulus_Pa"]), tol_e);
    // The peak depends on which bonds break first, where the explicit cascades are dynamic and the
    // physical-time ones quasi-static: 10 % (measured on this specimen: see the test's log).
    EXPECT_LT(relative(imp.results["ucs_Pa"], exp.results["ucs_Pa"]), 0.10);
    std::printf("E50 explicit %.4g implicit %.4g GPa; UCS %.4g / %.4g MPa\n",
                exp.results["young_modulus_Pa"].get<double>() / 1e9, imp.results["young_modulus_Pa"].get<double>() / 1e9,
                exp.results["ucs_Pa"].get<double>() / 1e6, imp.results["ucs_Pa"].get<double>() / 1e6);
}

TEST(UniaxialPhysicalTime, ASlowTestIsSofterAndIsThreadIndependent) {
    // Viscosities / 100: Kelvin time 21.6 s, Maxwell time 216 s. At 1e-5 /s the test lasts ~1,000 s,
    // many viscous times; at 0.5 /s a few ms, none.
    const std::string slow = scenario("strain_rate = 1e-5\nsolver = \"implicit\"\n", 100.0);
    const RunOutput fast = run(scenario("strain_rate = 0.5\nsolver = \"implicit\"\n", 100.0), "fast");
    const RunOutput one = run(slow, "slow_t1", 1);
    const double e_fast = fast.results["young_modulus_Pa"], e_slow = one.results["young_modulus_Pa"];
    std::printf("E50 fast %.4g slow %.4g GPa; UCS %.4g / %.4g MPa; physical time %.4g / %.4g s\n", e_fast / 1e9,
                e_slow / 1e9, fast.results["ucs_Pa"].get<double>() / 1e6, one.results["ucs_Pa"].get<double>() / 1e6,
                fast.results["physical_time_s"].get<double>(), one.results["physical_time_s"].get<double>());
    // The relaxed creep contacts carry less of the load: softer by more than the solver's noise (the
    // equilibria are converged to 1e-6; 1 % is far above it).
    EXPECT_LT(e_slow, 0.99 * e_fast);
    EXPECT_GT(one.results["physical_time_s"].get<double>(), 100.0);
    const RunOutput two = run(slow, "slow_t2", 2);
    EXPECT_EQ(one.history, two.history);
}

}  // namespace
}  // namespace creepdem
