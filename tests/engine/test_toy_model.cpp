// The contact-model seam, proved by a model that lives in this test file only: a toy elastic normal
// spring (fn = k overlap, no shear, no damping) runs through a World over its own model list, with no
// change inside src/ (docs/dev/adding-a-contact-model.md). Two equal disks collide head on with no
// damping: a linear spring gives a half-period contact, T = pi sqrt(m_eff/k), a peak overlap
// v_rel sqrt(m_eff/k), and the disks leave with their speeds reversed (restitution 1) — the closed forms
// of the undamped spring-mass oscillator.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string_view>
#include <tuple>

#include "engine/world_impl.hpp"
#include "io/table_reader.hpp"

namespace creepdem {
namespace {

struct ToySpringModel {
    static constexpr std::string_view name = "toy_spring";
    struct Params {
        double stiffness = 0.0;  ///< kn [N/m]
    };
    struct State {
        double fn = 0.0, fs = 0.0;  ///< [N]
        double kn = 0.0;            ///< [N/m]
    };
    static Params read(TableReader& t) { return {t.number("stiffness", Range::positive())}; }
    static State create(const Params& p, const ContactGeometry&) { return {0.0, 0.0, p.stiffness}; }
    static ContactForce update(State& s, const ContactKinematics& k, double) {
        s.fn = k.overlap > 0.0 ? s.kn * k.overlap : 0.0;  // Hooke's law on the overlap, no tension
        return {s.fn, 0.0, 0.0};
    }
    static bool persists(const State&) { return false; }
    static double translational_stiffness(const State& s) { return s.kn; }
    static double normal_stiffness(const State& s) { return s.kn; }
    static double rotational_stiffness(const State&) { return 0.0; }
    static double strain_energy(const State& s, double) { return s.kn > 0.0 ? 0.5 * s.fn * s.fn / s.kn : 0.0; }
    static double dissipated_energy(const State&) { return 0.0; }
    static double friction_energy(const State&) { return 0.0; }
};
static_assert(ContactModel<ToySpringModel>);
static_assert(!BondedModel<ToySpringModel> && !ReportsCracks<ToySpringModel> && !CreepStepModel<ToySpringModel>);

using ToyWorld = BasicWorld<std::tuple<ToySpringModel>>;

TEST(ToyModel, TwoDisksCollideAsAnUndampedSpring) {
    const double r = 1e-3, density = 2000.0, k = 1e5, v = 0.1;  // SI
    WorldSettings ws;
    ws.local_damping = 0.0;
    ToyWorld world(ws);
    world.set_default_models(ToySpringModel::Params{k}, ToySpringModel::Params{k});
    const auto a = world.add_particle(-1.5 * r, 0.0, r, density);
    const auto b = world.add_particle(1.5 * r, 0.0, r, density);
    world.particles().vx[a] = v;
    world.particles().vx[b] = -v;

    const double m = density * std::numbers::pi * r * r * ws.thickness;
    const double m_eff = 0.5 * m, omega = std::sqrt(k / m_eff);
    const double dt = (std::numbers::pi / omega) / 400.0;  // 400 steps per contact
    world.set_fixed_timestep(dt);

    double peak_overlap = 0.0, t_first = -1.0, t_last = -1.0;
    // Until well after the contact: the gap of 1 R closes at 2 v in 0.5 R/v, then the contact.
    const int steps = static_cast<int>((0.5 * r / v + 3.0 * std::numbers::pi / omega) / dt);
    for (int s = 0; s < steps; ++s) {
        world.step();
        const double overlap = 2.0 * r - (world.particles().x[b] - world.particles().x[a]);
        if (overlap > 0.0) {
            if (t_first < 0.0) t_first = world.time();
            t_last = world.time();
            peak_overlap = std::max(peak_overlap, overlap);
        }
    }
    ASSERT_GT(t_first, 0.0) << "the disks never touched";
    // Leapfrog on a linear spring: phase and amplitude errors O((omega dt)^2) ~ 6e-5; the contact's
    // start and end are seen to one step, 1/400 of its duration.
    EXPECT_NEAR(world.particles().vx[a], -v, 1e-3 * v);
    EXPECT_NEAR(world.particles().vx[b], v, 1e-3 * v);
    EXPECT_NEAR(peak_overlap, 2.0 * v / omega, 1e-3 * 2.0 * v / omega);
    EXPECT_NEAR(t_last - t_first, std::numbers::pi / omega, 2.0 * dt);
    // The World's energy balance sees the toy's hooks: all kinetic again, nothing dissipated.
    const EnergyBalance e = world.energy();
    EXPECT_NEAR(e.kinetic, m * v * v, 2e-3 * m * v * v);
    EXPECT_EQ(e.friction + e.viscous + e.fracture, 0.0);
}

}  // namespace
}  // namespace creepdem
