// Failure timing of the physical-time creep solver (solver = "implicit"; docs/theory/physical-time-creep.md
// §8, T6): a tiny bonded BBM specimen (10 mm x 20 mm, ~400 grains) with scattered bond
// strengths, one 24 h stage at 7 MPa in which 3 bonds break at the load and 7 by creep (4 events, at
// 0.63, 0.82, 10.5 and 23.8 h). Against a converged reference run, each failure time must be within
// max(0.5 % of the time since the stage start, 10 s), the same bonds must break in the same order and
// the crack count must agree to +-2. Failure times are read from cracks.csv (`time` is the physical
// time in this mode; docs/creep-physical-time.md).
//
// The reference: rate_tolerance 0.00625, event_time_tolerance 1e-9 (equilibrium_tolerance at its
// default 1e-6). Converged: halving rate_tolerance again with equilibrium_tolerance 1e-7 and
// event_time_tolerance 1e-10 moved the failure times by at most 0.045 % of the time since the stage
// start (34 s at 23.8 h: 0.09 of the tolerance). rate_tolerance dominates the error.
//
// Measured while writing this test, at the former default rate_tolerance 0.2: the same bonds
// break in the same order, but the creep failures come 0.33 %, 0.87 %, 0.22 % and 8.4 % of their times
// early, beyond the 0.5 % (the bond ratios rise slowly late in a stage, so the small error of
// the creep trajectory at rho = 0.2, ~0.2 % of the creep strain, moves their crossing times a lot).
// rate_tolerance 0.05 still misses two (0.43 %, 0.80 %: 1.6 x the tolerance); 0.025 meets it (0.71 x)
// at 16 % more cycles than 0.2. 0.025 is therefore the default, and the test asserts the issue's
// tolerance at the default tolerances.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/crack_log_csv.hpp"
#include "io/text_file.hpp"
#include "protocols/creep.hpp"
#include "rock_scenario.hpp"
#include "scratch_dir.hpp"

namespace creepdem {
namespace {

std::string scenario(const std::string& tolerances) {
    // Table 7 bonds (cohesion 11 MPa) with strength scatter (sd 3 MPa tensile, 1.5 MPa cohesion).
    std::string s = test::rock_scenario_head("creep_t6", 11e6, "creep_group_radius = 0.48e-3\n");
    s += "tensile_strength_sd = 3e6\ncohesion_sd = 1.5e6\nstrength_seed = 6\n";
    s += test::table7_creep_table();
    s += "[protocol]\nkind = \"creep\"\nstresses = [7e6]\nduration = 86400.0\nsolver = \"implicit\"\n" + tolerances +
         "[output]\nvtk = false\n";
    return s;
}

struct Failures {
    std::vector<Crack> cracks;  // in log order
    double stage_start = 0.0;   // [s]
    int cracks_formed = 0;
    double cycles = 0.0;
};

Failures run(const std::string& tolerances, const Specimen& sp, const std::string& tag) {
    const Scenario sc = parse_scenario(scenario(tolerances), tag + ".toml");
    const test::ScratchDir scratch("protocols");
    const auto dir = scratch / tag;
    RecorderOptions o{dir, 10.0, false, false, false, std::nullopt, nullptr};
    EXPECT_EQ(run_creep(sc, sp, o), 0);
    const auto r = nlohmann::json::parse(read_text_file(dir / "summary.json"))["results"];
    EXPECT_FALSE(r["failed"].get<bool>());
    return {analysis::read_cracks_csv(dir / "cracks.csv"), r["stages"][0]["start_time_s"].get<double>(),
            r["stages"][0]["cracks_formed"].get<int>(), r["total_cycles"].get<double>()};
}

// The tolerance on a failure time t (time since the stage start t - t0).
double tolerance(double since_start) { return std::max(0.005 * since_start, 10.0); }

// Compares a run with the reference: same bonds in the same order, crack count +-2; returns the
// largest timing error as a fraction of the tolerance, and prints the errors of the creep failures.
double compare(const Failures& run, const Failures& ref, const char* label) {
    EXPECT_NEAR(run.cracks_formed, ref.cracks_formed, 2) << label;
    EXPECT_EQ(run.cracks.size(), ref.cracks.size()) << label;
    double worst = 0.0;
    std::printf("[ measured ] T6 %s (%.0f cycles; reference %.0f): failure time - reference, %% of the time since "
                "the stage start:", label, run.cycles, ref.cycles);
    const std::size_t n = std::min(run.cracks.size(), ref.cracks.size());
    for (std::size_t k = 0; k < n; ++k) {
        const Crack &a = run.cracks[k], &b = ref.cracks[k];
        EXPECT_TRUE(a.id1 == b.id1 && a.id2 == b.id2)
            << label << ": crack " << k << " is bond " << a.id1 << "-" << a.id2 << ", reference " << b.id1 << "-" << b.id2;
        const double since = b.time - ref.stage_start;
        worst = std::max(worst, std::abs(a.time - b.time) / tolerance(since));
        if (since > 1.0 && (k == 0 || b.time - ref.cracks[k - 1].time > 1.0))  // the first crack of each creep event
            std::printf(" %+.3f (t = %.0f s)", 100 * (a.time - b.time) / since, since);
    }
    std::printf("; worst %.2f x the tolerance\n", worst);
    return worst;
}

TEST(CreepImplicitFailureTiming, BondsBreakAtTheReferenceTimesInTheReferenceOrder) {
    const Specimen sp = test::tiny_rock_specimen();
    const Failures ref = run("rate_tolerance = 0.00625\nevent_time_tolerance = 1e-9\n", sp, "reference");
    // The scenario is what the test needs: a few bonds (3-10) break by creep, spread over the stage.
    std::size_t creep_failures = 0;
    for (const Crack& c : ref.cracks) creep_failures += c.time - ref.stage_start > 1.0;
    ASSERT_GE(creep_failures, 3u);
    ASSERT_LE(creep_failures, 10u);
    ASSERT_GT(ref.cracks.back().time - ref.stage_start, 0.5 * 86400.0);

    const Failures dflt = run("", sp, "default");
    EXPECT_LE(compare(dflt, ref, "default tolerances"), 1.0);
}

}  // namespace
}  // namespace creepdem
