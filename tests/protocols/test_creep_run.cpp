// The multi-stage creep protocol on a tiny bonded specimen (10 mm x 20 mm, ~400 grains), Table 7
// parameters, short stages (time scale 8.64e6: a 24 h stage is 10 ms simulated):
//  - a parallel-bond-only specimen does not creep under constant stress, the BBM specimen creeps and the
//    creep attenuates; the servo holds the stress;
//  - under increasing stages the BBM specimen cracks only in the late stages and the run detects and
//    reports the creep failure.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "io/csv_reader.hpp"
#include "io/text_file.hpp"
#include "protocols/creep.hpp"
#include "rock_scenario.hpp"
#include "scratch_dir.hpp"

namespace creepdem {
namespace {

std::string scenario(bool with_burgers, const std::string& stresses) {
    std::string s = test::rock_scenario_head("creep_test", 11e6, with_burgers ? "creep_group_radius = 0.48e-3\n" : "");
    if (with_burgers) s += test::table7_creep_table();
    s += "[protocol]\nkind = \"creep\"\nstresses = " + stresses +
         "\nduration = 86400.0\ntime_scale = 8.64e6\nrate_window = 5\n[output]\nhistory_every = 200\nvtk = false\n";
    return s;
}

nlohmann::json run(const std::string& text, const Specimen& sp, const std::string& tag, CsvTable* history = nullptr) {
    const Scenario sc = parse_scenario(text, tag + ".toml");
    const test::ScratchDir scratch("protocols");
    const auto dir = scratch / tag;
    RecorderOptions o{dir, 10.0, false, false, false, std::nullopt, nullptr};
    EXPECT_EQ(run_creep(sc, sp, o), 0);
    auto summary = nlohmann::json::parse(read_text_file(dir / "summary.json"));
    if (history) *history = read_csv(dir / "history.csv");
    return summary;
}

TEST(CreepRun, BondOnlySpecimenDoesNotCreepAndTheBbmSpecimenCreepsAttenuating) {
    const Specimen sp = test::tiny_rock_specimen();
    CsvTable h;
    const auto pbm = run(scenario(false, "[4e6]"), sp, "pbm", &h)["results"]["stages"][0];
    const auto bbm = run(scenario(true, "[4e6]"), sp, "bbm")["results"];
    const auto st = bbm["stages"][0];
    ASSERT_TRUE(pbm["held"].get<bool>());
    ASSERT_TRUE(st["held"].get<bool>());
    const double pbm_inst = pbm["instantaneous_strain"].get<double>(), pbm_creep = pbm["creep_strain"].get<double>();
    const double bbm_inst = st["instantaneous_strain"].get<double>(), bbm_creep = st["creep_strain"].get<double>();
    ASSERT_GT(pbm_inst, 0.0);
    // Bond-only: elastic-brittle, no viscosity: the strain within the stage stays within the servo's
    // hold tolerance (2 % of the stress, hence ~2 % of the elastic strain).
    EXPECT_LT(std::abs(pbm_creep), 0.02 * pbm_inst);
    // BBM: Burgers contacts carry part of the load and creep: well above the servo noise, bounded, attenuating.
    EXPECT_GT(bbm["creep_contacts"].get<int>(), 0);
    EXPECT_GT(bbm_creep, 0.01 * bbm_inst);
    EXPECT_GT(bbm_creep, 5.0 * std::abs(pbm_creep)) << "pbm creep " << pbm_creep << " of " << pbm_inst;
    EXPECT_NE(st["phases"].get<std::string>().find("attenuated"), std::string::npos) << st["phases"];
    EXPECT_FALSE(bbm["failed"].get<bool>());
    // The servo holds the target once reached: stress error within 2 % on every later sample.
    const auto err = h.column("stress_error"), stage = h.column("stage");
    std::size_t held = 0, checked = 0;
    for (std::size_t k = 0; k < h.num_rows(); ++k) {
        if (stage[k] != 1.0) continue;
        if (!held && std::abs(err[k]) < 0.02) held = k;
        if (held && k > held + 2) {
            EXPECT_LT(std::abs(err[k]), 0.02) << "row " << k;
            ++checked;
        }
    }
    EXPECT_GT(checked, 20u);
}

TEST(CreepRun, CracksFormLateAndCreepFailureIsDetected) {
    const Specimen sp = test::tiny_rock_specimen();
    const auto r = run(scenario(true, "[2e6, 6e6, 10e6, 14e6, 18e6, 22e6]"), sp, "stages")["results"];
    ASSERT_TRUE(r["failed"].get<bool>()) << r.dump(2);
    const int failure_stage = r["failure"]["stage"].get<int>();
    EXPECT_GT(failure_stage, 1);
    EXPECT_GT(r["failure"]["physical_time_s"].get<double>(), 86400.0 * (failure_stage - 1));
    const auto& stages = r["stages"];
    EXPECT_EQ(stages[0]["cracks_formed"].get<int>(), 0);            // no cracks at 2 MPa
    EXPECT_GT(stages[failure_stage - 1]["cracks_formed"].get<int>(), 10);  // the failing stage cracks
}

}  // namespace
}  // namespace creepdem
