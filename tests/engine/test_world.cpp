// World bookkeeping: contact history survives contact searches, particles can be removed.
#include <cmath>
#include <cstddef>

#include <gtest/gtest.h>

#include "engine/world.hpp"

namespace creepdem {
namespace {

// Linear contacts (kn = ks = 1e6 N/m) with the given friction, no local damping, a fixed 1e-7 s step.
World undamped_linear_world(double friction) {
    WorldSettings ws;
    ws.local_damping = 0.0;
    ws.timestep = 1e-7;
    World world(ws);
    LinearModel::Params lp;
    lp.normal_stiffness = 1e6;
    lp.shear_stiffness = 1e6;
    lp.friction = friction;
    world.set_default_models(lp, lp);
    return world;
}

TEST(World, ShearHistorySurvivesContactSearch) {
    World world = undamped_linear_world(10.0);
    world.add_particle(0.0, 0.0, 1e-3, 2600.0);
    world.add_particle(1.999e-3, 0.0, 1e-3, 2600.0);  // overlap 1 um
    auto& p = world.particles();
    p.inv_mass[0] = 0.0;  // hold ball 0
    p.inv_inertia[0] = 0.0;
    p.vy[1] = 1e-3;       // ball 1 slides tangentially
    world.step();
    const double fs_before = world.ball_table<LinearModel>().state[0].fs;
    ASSERT_NE(fs_before, 0.0);
    world.invalidate_contacts();
    world.step();
    EXPECT_EQ(world.ball_table<LinearModel>().size(), 1u);
    // One more increment of the same sign: history kept, not restarted from zero.
    EXPECT_NEAR(world.ball_table<LinearModel>().state[0].fs, 2.0 * fs_before, 1e-3 * std::abs(fs_before));
}

// A linear contact's slip energy lives in its table's cold column (engine/models/cold_state.hpp): when a
// search retires an earlier row, the surviving contact's cold part must move with it. A sliding pair
// beside a pair that flies apart (and leaves the table first) books exactly the slip energy of the
// same sliding pair alone: the same operations on the same numbers, so the same bits.
TEST(World, SlipEnergyStaysWithItsContactWhenAnEarlierRowIsRetired) {
    auto run = [](bool with_pair_flying_apart, std::size_t& contacts_left) {
        World world = undamped_linear_world(0.01);  // cap 0.01 N at 1 um overlap: sliding after ~100 steps of 1e-10 m
        if (with_pair_flying_apart) {  // rows (0, 1): first in the table
            world.add_particle(-10e-3, 0.0, 1e-3, 2600.0);
            world.add_particle(-8.001e-3, 0.0, 1e-3, 2600.0);
        }
        const std::size_t a = world.particles().size();
        world.add_particle(0.0, 0.0, 1e-3, 2600.0);
        world.add_particle(1.999e-3, 0.0, 1e-3, 2600.0);  // overlap 1 um
        auto& p = world.particles();
        if (with_pair_flying_apart) {  // 2e-6 m apart per step: beyond the 0.2 mm skin after 100 steps
            p.vx[0] = -10.0;
            p.vx[1] = 10.0;
        }
        p.inv_mass[a] = 0.0;  // hold one ball, slide the other tangentially
        p.inv_inertia[a] = 0.0;
        p.vy[a + 1] = 1e-3;
        for (int n = 0; n < 600; ++n) world.step();
        contacts_left = world.ball_table<LinearModel>().size();
        return world.energy().friction;
    };
    std::size_t left_alone = 0, left_beside = 0;
    const double alone = run(false, left_alone);
    const double beside = run(true, left_beside);
    ASSERT_EQ(left_alone, 1u);
    ASSERT_EQ(left_beside, 1u);  // the pair that flew apart was retired by a search
    ASSERT_GT(alone, 0.0);       // the pair slid
    EXPECT_EQ(beside, alone);
}

TEST(World, RemoveParticlesKeepsOrderAndContacts) {
    World world;
    LinearModel::Params lp;
    lp.normal_stiffness = 1e6;
    lp.shear_stiffness = 1e6;
    world.set_default_models(lp, lp);
    for (int k = 0; k < 4; ++k) world.add_particle(k * 1.9e-3, 0.0, 1e-3, 2600.0);
    world.step();
    ASSERT_EQ(world.ball_table<LinearModel>().size(), 3u);
    world.remove_particles({false, true, false, false});
    EXPECT_EQ(world.particles().size(), 3u);
    EXPECT_EQ(world.particles().id[1], 2u);
    ASSERT_EQ(world.ball_table<LinearModel>().size(), 1u);  // only 2-3 (now 1-2) survives
    EXPECT_EQ(world.ball_table<LinearModel>().pair[0], (ContactPair{1, 2}));
}

}  // namespace
}  // namespace creepdem

namespace creepdem {
namespace {

// The affine P-wave modulus against its closed form for two disks in contact along a direction at 60
// degrees from x: C_yyyy = l^2 (kn ny^4 + ks nx^2 ny^2) / V, and a contact that carries no force
// does not count.
TEST(World, AffinePWaveModulusOfOneContactIsItsClosedForm) {
    WorldSettings ws;
    ws.timestep = 1e-7;
    World world(ws);
    LinearModel::Params lp;
    lp.normal_stiffness = 3e6;
    lp.shear_stiffness = 1e6;
    world.set_default_models(lp, lp);
    const double l = 1.999e-3, angle = M_PI / 3.0;  // overlap 1 um
    world.add_particle(0.0, 0.0, 1e-3, 2600.0);
    world.add_particle(l * std::cos(angle), l * std::sin(angle), 1e-3, 2600.0);
    world.add_particle(10e-3, 0.0, 1e-3, 2600.0);  // far away: never in contact
    world.step();
    ASSERT_NE(world.ball_table<LinearModel>().state[0].fn, 0.0);
    const double volume = 2.5e-6;
    const double nx = std::cos(angle), ny = std::sin(angle);
    // The grains moved by one step; the closed form uses the geometry the query sees.
    const auto& p = world.particles();
    const double l_now = std::hypot(p.x[1] - p.x[0], p.y[1] - p.y[0]);
    const double expected = l_now * l_now * (3e6 * std::pow(ny, 4) + 1e6 * nx * nx * ny * ny) / volume;
    EXPECT_NEAR(world.affine_p_wave_modulus(volume), expected, 1e-9 * expected);
    // Pulled apart: no force, no stiffness.
    world.particles().x[1] += 1e-4;
    world.particles().vx[1] = world.particles().vy[1] = world.particles().vx[0] = world.particles().vy[0] = 0.0;
    world.step();
    EXPECT_EQ(world.affine_p_wave_modulus(volume), 0.0);
}

}  // namespace
}  // namespace creepdem
