// The multi-stage creep protocol with solver = "implicit" (physical time; protocols/creep_implicit.cpp)
// on a tiny bonded BBM specimen (10 mm x 20 mm, ~400 grains), one short stage: it creeps (attenuating,
// like the explicit mode's test), logs h, rejected steps and relaxation cycles, gives the same bits for
// 1 and 2 threads, and refuses a problem that is not quasi-static and a time_scale with a clear message.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "analysis/creep_displacement.hpp"
#include "core/error.hpp"
#include "io/text_file.hpp"
#include "protocols/creep.hpp"
#include "rock_scenario.hpp"
#include "scratch_dir.hpp"

namespace creepdem {
namespace {

std::string scenario(double viscosity_divisor, const std::string& protocol_extra = "") {
    std::string s = test::rock_scenario_head("creep_implicit_test", 11e6, "creep_group_radius = 0.48e-3\n");
    s += test::table7_creep_table(viscosity_divisor);
    // One stage of 2 h (0.9 Kelvin times): the attenuated part. Loose tolerances keep it short.
    s += "[protocol]\nkind = \"creep\"\nstresses = [4e6]\nduration = 7200.0\nsolver = \"implicit\"\n"
         "equilibrium_tolerance = 1e-4\nrate_tolerance = 0.4\n" + protocol_extra + "[output]\nvtk = false\n";
    return s;
}

struct RunOutput {
    nlohmann::json summary;
    std::string history;
};

// In a scratch directory of its own, or with pictures in `keep` (which outlives the call).
RunOutput run(const std::string& text, const Specimen& sp, const std::string& tag, int threads,
              const std::filesystem::path* keep = nullptr) {
    Scenario sc = parse_scenario(text, tag + ".toml");
    sc.world.threads = threads;
    const test::ScratchDir scratch("protocols");
    const auto dir = keep ? *keep : scratch / tag;
    RecorderOptions o{dir, 10.0, false, false, keep != nullptr, std::nullopt, nullptr};
    EXPECT_EQ(run_creep(sc, sp, o), 0);
    return {nlohmann::json::parse(read_text_file(dir / "summary.json")), read_text_file(dir / "history.csv")};
}

TEST(CreepImplicitRun, CreepsInPhysicalTimeLogsItsStepsAndIsThreadIndependent) {
    const Specimen sp = test::tiny_rock_specimen();
    const RunOutput one = run(scenario(1.0), sp, "implicit_t1", 1);
    const auto& r = one.summary["results"];
    ASSERT_EQ(r["solver"], "implicit");
    ASSERT_EQ(r["stages"].size(), 1u);
    const auto& st = r["stages"][0];
    // Creep: positive, and small against the elastic jump at 4 MPa (the BBM creeps by a fraction of
    // its instantaneous strain in 0.9 Kelvin times); attenuating (the explicit mode's test asserts the same).
    EXPECT_GT(st["creep_strain"].get<double>(), 0.0);
    EXPECT_LT(st["creep_strain"].get<double>(), st["instantaneous_strain"].get<double>());
    EXPECT_NE(st["phases"].get<std::string>().find("attenuated"), std::string::npos);
    EXPECT_GT(st["creep_steps"].get<int>(), 5);
    EXPECT_GT(r["total_cycles"].get<double>(), 0.0);
    EXPECT_TRUE(r.contains("speed_up_vs_explicit_estimate"));
    for (const char* column : {"physical_time", "step_h", "rejected_steps", "relaxation_cycles"})
        EXPECT_NE(one.history.find(column), std::string::npos) << column;
    // 2 threads: the same history, byte for byte (every loop and sum is thread-count independent;
    // the ~1,000 contacts of this specimen do not all reach the parallel threshold, the sums do).
    const RunOutput two = run(scenario(1.0), sp, "implicit_t2", 2);
    EXPECT_EQ(one.history, two.history);
}

TEST(CreepImplicitRun, ABondOnlyTwinDoesNotCreepInPhysicalTime) {
    // The paper's Fig. 7a in physical time: with no creep group (no grain reaches the split radius) every
    // contact is a parallel bond, which has no viscosity, so under the held stress the strain cannot move.
    // What is left is the difference between two equilibria each converged to the default tolerance:
    // creep below 1e-5 of the instantaneous strain (measured: 3e-8), where the BBM twin above creeps
    // by more than 1e-2 of it. There is no viscous time scale, so the summary has no explicit estimate
    // (null, not a cost of 0).
    std::string text = scenario(1.0);
    text.replace(text.find("creep_group_radius = 0.48e-3"), 28, "creep_group_radius = 1.0");
    text.replace(text.find("equilibrium_tolerance = 1e-4\n"), 29, "");  // the default, as the examples
    const RunOutput pbm = run(text, test::tiny_rock_specimen(), "pbm_twin", 1);
    const auto& r = pbm.summary["results"];
    ASSERT_EQ(r["creep_contacts"].get<int>(), 0);
    const auto& st = r["stages"][0];
    EXPECT_GT(st["instantaneous_strain"].get<double>(), 0.0);
    EXPECT_LT(std::abs(st["creep_strain"].get<double>()), 1e-5 * st["instantaneous_strain"].get<double>())
        << st["creep_strain"] << " of " << st["instantaneous_strain"];
    EXPECT_FALSE(r["failed"].get<bool>());
    EXPECT_TRUE(r["explicit_cycles_estimate"].is_null());
    EXPECT_TRUE(r["speed_up_vs_explicit_estimate"].is_null());
}

TEST(CreepImplicitRun, TheBbmGrainsMoveInTheHoldAndThoseOfTheBondOnlyTwinDoNot) {
    // The paper's Fig. 7b: each grain's displacement in the hold (analysis/creep_displacement.hpp), for
    // the BBM specimen and its bond-only twin, composed side by side. The twin's grains can only move by
    // the difference of two converged equilibria (its creep strain is below 1e-5 of the instantaneous
    // strain, the test above, where the BBM's exceeds 1e-2): its largest displacement stays below 1e-3
    // of the BBM's rms one. The BBM's uniform-strain fit is the creep strain seen by the grains; the
    // platens see it too (summary creep_strain): the two measures differ by the grains near the
    // platens and the sides (measured: 22 % on this 400-grain specimen, 12 % on the 1,600-grain one),
    // so 30 %; a wrong reference state or sign is off by 100 % or more. Measured twin ratio: 6e-7.
    const Specimen sp = test::tiny_rock_specimen();
    std::string bbm = scenario(1.0);
    bbm.replace(bbm.find("equilibrium_tolerance = 1e-4\n"), 29, "");
    std::string pbm = bbm;
    pbm.replace(pbm.find("creep_group_radius = 0.48e-3"), 28, "creep_group_radius = 1.0");
    const test::ScratchDir scratch("protocols-kept");  // not run()'s own ("protocols"), which it removes
    const auto bbm_dir = scratch / "bbm", pbm_dir = scratch / "pbm";
    const RunOutput b = run(bbm, sp, "bbm", 1, &bbm_dir);
    run(pbm, sp, "pbm", 1, &pbm_dir);
    for (const auto& d : {bbm_dir, pbm_dir}) {
        EXPECT_TRUE(std::filesystem::exists(d / "creep_displacement" / "stage1.csv")) << d;
        EXPECT_TRUE(std::filesystem::exists(d / "pictures" / "stage1_creep_displacement.png")) << d;
    }
    const analysis::DisplacementField fb = analysis::read_displacement_csv(bbm_dir / "creep_displacement" / "stage1.csv");
    const analysis::DisplacementField fp = analysis::read_displacement_csv(pbm_dir / "creep_displacement" / "stage1.csv");
    ASSERT_EQ(fb.x.size(), sp.size());
    double bbm_rms = 0.0, pbm_max = 0.0;
    for (std::size_t i = 0; i < fb.x.size(); ++i) {
        bbm_rms += (fb.ux[i] * fb.ux[i] + fb.uy[i] * fb.uy[i]) / static_cast<double>(fb.x.size());
        pbm_max = std::max(pbm_max, std::hypot(fp.ux[i], fp.uy[i]));
    }
    bbm_rms = std::sqrt(bbm_rms);
    EXPECT_LT(pbm_max, 1e-3 * bbm_rms) << pbm_max << " against " << bbm_rms;
    const double creep = b.summary["results"]["stages"][0]["creep_strain"].get<double>();
    const analysis::AffineFit fit = analysis::fit_affine(fb);
    EXPECT_NEAR(-fit.gyy, creep, 0.3 * creep);
    const auto written = analysis::compose_creep_displacements({pbm_dir, bbm_dir}, scratch / "compose", {{"PBM", "BBM"}, 0});
    ASSERT_EQ(written.size(), 3u);
    for (const auto& f : written) EXPECT_TRUE(std::filesystem::exists(f)) << f;
    EXPECT_NE(read_text_file(written[2]).find("\n2,BBM,1,"), std::string::npos) << read_text_file(written[2]);
}

TEST(CreepImplicitRun, RefusesAProblemThatIsNotQuasiStaticAndATimeScale) {
    const Specimen sp = test::tiny_rock_specimen();
    // Viscosities / 1e8: the Kelvin time falls to ~2e-5 s, a few wave transit times.
    const Scenario sc = parse_scenario(scenario(1e8), "fast.toml");
    const test::ScratchDir scratch("protocols");
    RecorderOptions o{scratch / "fast", 10.0, false, false, false, std::nullopt, nullptr};
    try {
        run_creep(sc, sp, o);
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("quasi-static"), std::string::npos) << e.what();
    }
    try {
        parse_scenario(scenario(1.0, "time_scale = 1e6\n"), "scaled.toml");
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("time_scale"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace creepdem

namespace creepdem {
namespace {

// A 30-day stage (the paper's stages are 24 h) at default tolerances: after the Maxwell dashpots have
// shed the creep contacts' load to the bonds the flow stops, and the step must grow to its cap
// instead of staying at h_min on the equilibrium solver's noise (which took > 14 million cycles for
// half of such a stage before the rate indicator had its floor; implicit_creep.hpp).
TEST(CreepImplicitRun, ThirtyDayStageTakesABoundedNumberOfCycles) {
    const Specimen sp = test::tiny_rock_specimen();
    std::string s = test::rock_scenario_head("creep_30d", 11e6, "creep_group_radius = 0.48e-3\n") + test::table7_creep_table();
    s += "[protocol]\nkind = \"creep\"\nstresses = [7.5e6]\nduration = \"30 d\"\nsolver = \"implicit\"\n[output]\nvtk = false\n";
    const RunOutput out = run(s, sp, "creep_30d", 1);
    const auto& r = out.summary["results"];
    ASSERT_EQ(r["stages"].size(), 1u);
    const auto& st = r["stages"][0];
    std::printf("30 d: %d steps (%d rejected), %.0f cycles, creep strain %.4g, failed %d\n", st["creep_steps"].get<int>(),
                st["rejected_steps"].get<int>(), r["total_cycles"].get<double>(), st["creep_strain"].get<double>(),
                r["failed"].get<bool>());
    EXPECT_FALSE(r["failed"].get<bool>());
    EXPECT_EQ(st["duration_s"].get<double>(), 30.0 * 86400.0);
    // The cost model of docs/theory/physical-time-creep.md §9: ~25 doublings from h_min to the cap,
    // a few hundred rate-controlled steps over the transients, each a few transits of ~100 cycles:
    // 1e6 cycles is 7x the measured 1.5e5, and 15x below what the pinned step had spent at half-time.
    EXPECT_LT(r["total_cycles"].get<double>(), 1e6);
    EXPECT_LT(st["creep_steps"].get<int>(), 2000);
    EXPECT_GT(st["creep_strain"].get<double>(), 0.0);
}

}  // namespace
}  // namespace creepdem
