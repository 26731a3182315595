// Protocol stages composed into tests that no built-in protocol runs, on the tiny bonded specimen
// (10 mm x 20 mm, ~400 grains, Table 7 parameters):
//  - a load-unload cycle below the crack initiation stress is elastic: no crack, the stress returns to 0
//    with (nearly) no residual strain, and the unloading stiffness equals the loading one;
//  - a stress-relaxation test (ramp, then hold the strain): the stress of a Burger's Bonded Model
//    specimen relaxes through its Maxwell dashpots, that of a bond-only specimen does not;
//  - the history's columns are gauges or stage values, rows of consecutive stages join.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "protocols/rock_setup.hpp"
#include "protocols/stages/lab_test.hpp"
#include "protocols/stages/relax.hpp"
#include "protocols/stages/strain_hold.hpp"
#include "protocols/stages/strain_ramp.hpp"
#include "protocols/stages/unload.hpp"
#include "rock_scenario.hpp"
#include "scratch_dir.hpp"

namespace creepdem {
namespace {

// with_burgers: the Burger's Bonded Model with a large creep group (R >= 0.42 mm: most contacts creep).
Scenario rock_scenario(bool with_burgers) {
    std::string s = test::rock_scenario_head("stages_test", 30e6, with_burgers ? "creep_group_radius = 0.42e-3\n" : "");
    if (with_burgers) s += test::table7_creep_table();
    s += "[protocol]\nkind = \"uniaxial\"\n[output]\nhistory_every = 100\nvtk = false\n";
    return parse_scenario(s, "stages_test.toml");
}

const Specimen& specimen() {
    static const Specimen sp = test::tiny_rock_specimen();
    return sp;
}

RecorderOptions quiet(const std::filesystem::path& dir) { return {dir, 10.0, false, false, false, std::nullopt, nullptr}; }

TEST(LabStages, LoadUnloadCycleBelowCrackingIsElastic) {
    const Scenario sc = rock_scenario(false);
    RockWorld rock = make_rock_world(sc, specimen());
    const test::ScratchDir scratch("stages");
    LabTest test(rock, sc, quiet(scratch / "cycle"), {"axial_strain", "axial_stress", "cracks"}, {100, 0, 1.0});
    test.sample();
    const RelaxResult relaxed = relax(test, {1e-3, 20000});
    EXPECT_EQ(relaxed.stop, RelaxStop::Equilibrium);
    test.sample();
    // 0.1 % strain: about a tenth of this specimen's peak strain (UCS ~ 30 MPa at ~1 %).
    const StrainRampResult up = strain_ramp(test, {0.5, 500, 1e-3, 0.0, 0});
    ASSERT_EQ(up.stop, RampStop::MaxStrain);
    const UnloadResult down = unload(test, {0.5, 0.0, 0});
    ASSERT_EQ(down.stop, UnloadStop::Unloaded);
    EXPECT_EQ(down.first_row, up.last_row);  // consecutive stages share the row between them
    EXPECT_EQ(rock.world.crack_counts().total(), 0u);
    EXPECT_LE(down.stress_at_end, 0.0);
    // Elastic: the platens leave the specimen at (nearly) its unloaded length. The residual strain is
    // the loss to local damping over the cycle; a tenth of the peak strain bounds it well clear of a
    // damaged specimen (a crack opening leaves strain of the order of the peak's).
    EXPECT_LT(std::abs(down.strain_at_end), 0.1 * up.strain_at_peak);
    // Unloading stiffness = loading stiffness: secants from the peak to half of it, on each branch.
    const auto e = test.history().column("axial_strain"), s = test.history().column("axial_stress");
    auto secant_to_half = [&](std::size_t first, std::size_t last, bool loading) {
        const double half = 0.5 * up.peak_stress;
        for (std::size_t k = first; k <= last; ++k) {
            if (loading ? s[k] >= half : s[k] <= half) {
                const std::size_t peak_row = up.last_row;
                return (s[peak_row] - s[k]) / (e[peak_row] - e[k]);
            }
        }
        return 0.0;
    };
    const double k_up = secant_to_half(up.first_row, up.last_row, true);
    const double k_down = secant_to_half(down.first_row, down.last_row, false);
    ASSERT_GT(k_up, 0.0);
    EXPECT_NEAR(k_down / k_up, 1.0, 0.1);
}

// Stress relaxation at fixed strain. With the viscosities divided by 2.16e7 the Maxwell time of a creep
// contact is eta2/E2 = 1 ms and the hold lasts 2 ms of simulated time (two Maxwell times): the
// creep contacts shed most of their force while the bonds keep theirs, so the specimen's stress drops
// by a fraction set by the creep contacts' share of the load. A bond-only specimen has no dashpot: its
// stress holds to within the damping noise of the sampling (2 %).
double relaxed_fraction(bool with_burgers, const std::filesystem::path& dir) {
    const Scenario sc = rock_scenario(with_burgers);
    RockWorld rock = make_rock_world(sc, specimen(), 2.16e7);
    LabTest test(rock, sc, quiet(dir), {"axial_strain", "axial_stress"}, {100, 0, 1.0});
    relax(test, {1e-3, 20000});
    test.sample();
    const StrainRampResult up = strain_ramp(test, {0.5, 500, 1e-3, 0.0, 0});
    EXPECT_EQ(up.stop, RampStop::MaxStrain);
    const StrainHoldResult held = strain_hold(test, {2e-3, 0});
    EXPECT_EQ(held.stop, HoldStop::Done);
    EXPECT_GT(held.stress_at_start, 0.0);
    return held.stress_at_end / held.stress_at_start;
}

TEST(LabStages, StrainHoldRelaxesTheBbmSpecimenOnly) {
    const test::ScratchDir scratch("stages");
    const double bbm = relaxed_fraction(true, scratch / "bbm");
    const double bonds_only = relaxed_fraction(false, scratch / "pbm");
    std::printf("relaxed to %.4f (BBM), %.4f (bonds only) of the held stress\n", bbm, bonds_only);
    EXPECT_LT(bbm, 0.9);
    EXPECT_NEAR(bonds_only, 1.0, 0.02);
}

TEST(LabTest, ColumnsAreGaugesOrStageValues) {
    const Scenario sc = rock_scenario(false);
    RockWorld rock = make_rock_world(sc, specimen());
    const test::ScratchDir scratch("stages");
    LabTest test(rock, sc, quiet(scratch / "columns"), {"stage", "target_stress", "my_value", "cracks"}, {100, 0, 2.0});
    test.sample();
    test.set_value("my_value", 3.5);
    test.set_value("not_a_column", 1.0);  // ignored: the history has no such column
    test.begin_load_stage(4e6);
    test.sample();
    const HistoryTable& h = test.history();
    ASSERT_EQ(h.num_rows(), 2u);
    EXPECT_EQ(h.column("my_value")[0], 0.0);
    EXPECT_EQ(h.column("my_value")[1], 3.5);
    EXPECT_EQ(h.column("stage")[1], 1.0);
    EXPECT_EQ(h.column("target_stress")[1], 4e6);
    EXPECT_FALSE(h.find_column("not_a_column"));
    // The physical clock is time_scale x the world's time until a solver holds it.
    rock.world.run(10);
    EXPECT_DOUBLE_EQ(test.physical_time(), 2.0 * rock.world.time());
    test.hold_clock(7.0);
    EXPECT_EQ(test.physical_time(), 7.0);
}

}  // namespace
}  // namespace creepdem
