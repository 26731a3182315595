// How far a bond's incremental force can drift from its geometry when the timestep changes.
//
// The World's contact laws are incremental (PFC): at step n a bond adds k A du with du = v dt_n, the
// relative velocity v_{n-1/2} that made the last move times the timestep of THIS step. The last move
// was v_{n-1/2} dt_{n-1}. While dt is constant the two agree and a bond's normal force equals
// kn A times the change of the centre distance (to rounding, for a purely normal motion). At a
// change of dt they differ by v (dt_n - dt_{n-1}): the bond's force drifts from its geometry by
//     e = kn A sum over the changes of v_{n-1/2} (dt_n - dt_{n-1}),
// a first-order term per change that the leapfrog's own error does not have. The first test checks
// this formula against the drift an alternating timestep produces; the second measures the drift of
// every bond of the tiny specimen through a uniaxial test with the automatic timestep (which changes
// at contact searches), the case users run, and bounds it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <utility>

#include <gtest/gtest.h>

#include "protocols/rock_scenario.hpp"
#include "protocols/rock_setup.hpp"
#include "protocols/stages/lab_test.hpp"
#include "protocols/stages/relax.hpp"
#include "protocols/stages/strain_ramp.hpp"
#include "scratch_dir.hpp"
#include "engine/table7_bond.hpp"

namespace creepdem {
namespace {

using PB = ParallelBondModel;

TEST(BondIncrements, DriftAtTimestepChangesIsTheClosedForm) {
    PB::Params p = test::table7_bond();
    p.tensile_strength = p.cohesion = std::numeric_limits<double>::infinity();
    const double r = 0.4e-3, gap = 1e-6;  // bonded across a gap: the linear part stays off
    const double m = 2600.0 * std::numbers::pi * r * r;
    const double kn_a = p.bond_effective_modulus;  // kn_bar A = (E/(2R)) (2 R t), t = 1
    const double period = 2 * std::numbers::pi * std::sqrt(m / kn_a);
    WorldSettings ws;
    ws.local_damping = 0.0;
    ws.threads = 1;
    ws.timestep = period / 200;
    World world(ws);
    world.set_default_models(p.linear, p.linear);
    world.add_particle(0, 0, r, 2600.0);
    world.add_particle(2 * r + gap, 0, r, 2600.0);
    world.particles().inv_mass[0] = world.particles().inv_inertia[0] = 0.0;
    ASSERT_EQ(world.install_bonds(p, 2 * gap), 1u);
    world.particles().vx[1] = 0.5 * gap * 2 * std::numbers::pi / period;
    auto& x = world.particles().x;
    const auto& bond = world.ball_table<PB>().state.at(0);
    // Step 0 takes a first increment from the initial velocity as if the body had arrived with it,
    // though it has not moved: count the force from its end and the distance from its start.
    const double d0 = x[1] - x[0];
    world.step();
    const double f0 = bond.bond_fn;
    double predicted = 0.0, worst = 0.0, scale = 0.0;
    double dt_last = period / 200;
    for (int n = 1; n < 2000; ++n) {
        const double dt = (n / 7) % 2 ? period / 200 : 0.6 * period / 200;  // changes every 7 steps
        world.set_fixed_timestep(dt);
        const double v = world.particles().vx[1] - world.particles().vx[0];  // v_{n-1/2}
        predicted += kn_a * v * (dt_last - dt);  // du = -v dt against the move -v dt_last (compression > 0)
        const double d = x[1] - x[0];
        world.step();
        const double e = (bond.bond_fn - f0) - kn_a * (d0 - d);
        worst = std::max(worst, std::abs(e - predicted));
        scale = std::max(scale, std::abs(bond.bond_fn - f0));
        dt_last = dt;
    }
    std::printf("drift %.3g N of forces up to %.3g N; formula off by %.3g N\n", std::abs(predicted), scale, worst);
    ASSERT_GT(std::abs(predicted), 1e-6 * scale);  // the alternation does drift
    EXPECT_LT(worst, 1e-9 * scale);                 // exactly as the formula says
}

TEST(BondIncrements, DriftThroughAUniaxialTestWithTheAutomaticTimestepIsBounded) {
    const Scenario sc = parse_scenario(test::rock_scenario_head("drift", 30e6) + "[protocol]\nkind = \"uniaxial\"\n[output]\nvtk = false\n",
                                       "drift.toml");
    RockWorld rock = make_rock_world(sc, test::tiny_rock_specimen());
    World& world = rock.world;
    const auto& table = world.ball_table<PB>();
    // Each bond's centre distance now (bonds are installed at rest, force 0), by the grains' ids.
    const auto& p = world.particles();
    auto key = [&](std::size_t k) { return std::pair(p.id[table.pair[k].i], p.id[table.pair[k].j]); };
    auto distance = [&](std::size_t k) {
        const auto [i, j] = table.pair[k];
        return std::hypot(p.x[j] - p.x[i], p.y[j] - p.y[i]);
    };
    std::map<std::pair<std::uint32_t, std::uint32_t>, double> d_install;
    for (std::size_t k = 0; k < table.size(); ++k) d_install[key(k)] = distance(k);
    const std::size_t bonds = table.size();
    const test::ScratchDir scratch("bond_drift");
    LabTest test(rock, sc, {scratch / "run", 10.0, false, false, false, std::nullopt, nullptr}, {"axial_strain", "axial_stress"},
                 {100, 0, 1.0});
    relax(test, {1e-3, 20000});
    // To 0.6 % axial strain (about half the peak strain), where no bond has broken yet.
    const double dt_before = world.current_timestep();
    strain_ramp(test, {2.0, 500, 6e-3, 0.0, 0});
    ASSERT_EQ(table.size(), bonds);
    double worst = 0.0, largest = 0.0;
    for (std::size_t k = 0; k < table.size(); ++k) {
        const auto& s = table.state[k];
        if (!s.bonded) continue;
        largest = std::max(largest, std::abs(s.bond_fn));
        worst = std::max(worst, std::abs(s.bond_fn - s.kn_area * (d_install.at(key(k)) - distance(k))));
    }
    std::printf("dt %.4g -> %.4g s, %llu searches; bond force drift %.3g N of forces up to %.3g N (%.2g)\n", dt_before,
                world.current_timestep(), static_cast<unsigned long long>(world.search_count()), worst, largest, worst / largest);
    ASSERT_GT(largest, 0.0);
    // Measured 2.7e-5 of the largest bond force (2026-12-17): four times that is the bound, far below
    // the 1e-3 to which any result is reported and below one step's increment of a bond near the peak.
    EXPECT_LT(worst / largest, 1e-4);
}

}  // namespace
}  // namespace creepdem
