// The implicit creep step (protocols/implicit_creep.hpp) on the smallest Burger's Bonded Model assembly
// (tests/engine/test_bbm_assembly.cpp: a free disk B between a parallel bond and a Burgers contact, a
// constant force F on B): creep steps with FIRE between them follow the analytic BBM curve
// (analytic/bbm.hpp) loading and unloading (reference section 8 T2), and multiplying every viscosity
// and the time by lambda gives the same curve against t/lambda (T4), which the explicit time-scaled
// integration does not.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "analytic/bbm.hpp"
#include "engine/fire.hpp"
#include "engine/world.hpp"
#include "protocols/implicit_creep.hpp"

namespace creepdem {
namespace {

constexpr double kR = 1e-3, kRho = 2600.0;
constexpr double kK3 = 2.0e6, kKm = 1.0e6, kKk = 1.5e6;  // [N/m]
constexpr double kCk = 1.5e4, kCm = 2.0e5;               // [N s/m]: tau_K = 10 ms, Maxwell 200 ms
constexpr double kForce = 1.0;                           // [N]

struct Assembly {
    World world;
    double mass = 0.0;
    explicit Assembly(double lambda, double damping) : world(settings(damping)) {
        LinearModel::Params linear;
        linear.normal_stiffness = 1e6;
        linear.shear_stiffness = 1e6;
        linear.friction = 0.5;
        BurgersModel::Params burgers;
        burgers.normal = {kKk, lambda * kCk, kKm, lambda * kCm};
        burgers.shear = burgers.normal;
        burgers.tension_mode = BurgersTensionMode::Allowed;  // the branch is in tension during recovery
        ParallelBondModel::Params bond;
        bond.linear = linear;
        bond.bond_normal_stiffness = bond.bond_shear_stiffness = kK3 / (2.0 * kR);
        bond.tensile_strength = bond.cohesion = std::numeric_limits<double>::infinity();
        world.set_default_models(linear, linear);
        world.add_particle(-2.0 * kR, 0.0, kR, kRho);
        world.add_particle(0.0, 0.0, kR, kRho);
        world.add_particle(2.0 * kR, 0.0, kR, kRho);
        auto& p = world.particles();
        for (std::uint32_t i : {0u, 2u}) p.inv_mass[i] = p.inv_inertia[i] = 0.0;
        world.set_contact_rule({linear, burgers}, [](const ParticleStore&, std::uint32_t i, std::uint32_t j) {
            return (i == 2 || j == 2) ? std::size_t{1} : std::size_t{0};
        });
        world.timestep();
        EXPECT_EQ(world.install_bonds(bond, 1e-9, [](const ParticleStore&, std::uint32_t i, std::uint32_t j) {
            return i != 2 && j != 2;
        }), 1u);
        mass = 1.0 / p.inv_mass[1];
    }
    static WorldSettings settings(double damping) {
        WorldSettings ws;
        ws.local_damping = damping;
        return ws;
    }
    void set_force(double f) { world.set_gravity({f / mass, 0.0}); }
};

struct Curve {
    std::vector<double> t, u;
    std::uint64_t cycles = 0;
};

// Load at 0, removal at t_load, steps h, all times x lambda; samples after every step.
Curve implicit_run(double lambda, double h, double t_load, double t_end) {
    Assembly a(lambda, 0.7);
    FireSettings fs;
    fs.tolerance = 1e-11;
    Curve c;
    a.set_force(kForce);
    c.cycles += creep_step(a.world, 0.0, fs, std::nullopt).cycles;  // the elastic jump, clock frozen
    const auto n_load = static_cast<long>(std::llround(t_load / h)), n_end = static_cast<long>(std::llround(t_end / h));
    for (long n = 1; n <= n_end; ++n) {
        if (n == n_load + 1) {
            a.set_force(0.0);
            c.cycles += creep_step(a.world, 0.0, fs, std::nullopt).cycles;
        }
        const FireResult r = creep_step(a.world, lambda * h, fs, std::nullopt);
        EXPECT_TRUE(r.converged);
        c.cycles += r.cycles;
        c.t.push_back(static_cast<double>(n) * h);  // in units of the lambda = 1 clock
        c.u.push_back(a.world.particles().x[1]);
    }
    return c;
}

analytic::BbmParams bbm() { return {{kKk, kCk, kKm, kCm}, kK3}; }

TEST(ImplicitCreep, BbmAssemblyFollowsTheAnalyticBbmLoadingAndUnloading) {
    // h = 0.2 ms against the BBM's fast time of a few ms: the exponential update's O(h^2) error is
    // ~2e-5 of the creep (tests/engine/test_burgers_exponential.cpp), the FIRE tolerance 1e-11 adds
    // ~1e-11; bound 1e-4 of the final creep displacement F/K3 (reference T2).
    const double t_load = 0.1, t_end = 0.2, h = 2e-4;
    const Curve c = implicit_run(1.0, h, t_load, t_end);
    double worst_load = 0.0, worst_unload = 0.0;
    for (std::size_t k = 0; k < c.t.size(); ++k) {
        const double t = c.t[k];
        const bool loading = t <= t_load + 1e-12;
        const double expected = loading ? analytic::bbm_creep_strain(bbm(), kForce, t)
                                        : analytic::bbm_recovery_strain(bbm(), kForce, t_load, t);
        double& worst = loading ? worst_load : worst_unload;
        worst = std::max(worst, std::abs(c.u[k] - expected) / (kForce / kK3));
    }
    std::printf("[ measured ] implicit BBM assembly: error loading %.3g, unloading %.3g, %llu FIRE cycles for %zu steps\n",
                worst_load, worst_unload, static_cast<unsigned long long>(c.cycles), c.t.size());
    EXPECT_LT(worst_load, 1e-4);
    EXPECT_LT(worst_unload, 1e-4);
}

TEST(ImplicitCreep, TimeScaleInvarianceAndTheExplicitSchemeThatLacksIt) {
    // Viscosities and times x lambda in {1e-2, 1, 1e2}: the exponential update depends on h/tau only
    // and the equilibrium solves see the same mechanical problem, so the curves against t/lambda agree
    // to the solve tolerance (1e-11); reference T4 bound 1e-5, cycle counts within 5 %.
    const double t_load = 0.02, t_end = 0.04, h = 1e-3;
    const Curve base = implicit_run(1.0, h, t_load, t_end);
    for (double lambda : {1e-2, 1e2}) {
        const Curve c = implicit_run(lambda, h, t_load, t_end);
        ASSERT_EQ(c.u.size(), base.u.size());
        double worst = 0.0;
        for (std::size_t k = 0; k < c.u.size(); ++k) worst = std::max(worst, std::abs(c.u[k] - base.u[k]) / (kForce / kK3));
        std::printf("[ measured ] lambda = %g: implicit curve difference %.3g, cycles %llu vs %llu\n", lambda, worst,
                    static_cast<unsigned long long>(c.cycles), static_cast<unsigned long long>(base.cycles));
        EXPECT_LT(worst, 1e-5);
        EXPECT_NEAR(static_cast<double>(c.cycles), static_cast<double>(base.cycles), 0.05 * static_cast<double>(base.cycles));
    }
    // The explicit scheme (PFC cycle, local damping, real masses) at lambda = 1 and 1e-2: at 1e-2 the
    // Kelvin time (0.1 ms) is shorter than the disk's period (0.3 ms), inertia shows, and the curve
    // against t/lambda moves by far more than 1e-5 -- recorded, this is what the implicit mode fixes.
    auto explicit_curve = [&](double lambda) {
        Assembly a(lambda, 0.7);
        a.set_force(kForce);
        std::vector<double> u;
        for (int k = 1; k <= 4; ++k) {  // samples at t = 5, 10, 15, 20 ms (x lambda) of the loading
            while (a.world.time() < lambda * 5e-3 * k) a.world.step();
            u.push_back(a.world.particles().x[1]);
        }
        return u;
    };
    const std::vector<double> e1 = explicit_curve(1.0), e2 = explicit_curve(1e-2);
    double worst = 0.0;
    for (std::size_t k = 0; k < e1.size(); ++k) worst = std::max(worst, std::abs(e1[k] - e2[k]) / (kForce / kK3));
    std::printf("[ measured ] explicit scheme, lambda = 1e-2 vs 1: curve difference %.3g\n", worst);
    EXPECT_GT(worst, 1e-5);
}

// Friction in the equilibrium solve is a return mapping from the committed state (World::set_trial_step):
// the solve's answer is a function of the load and the committed state, not of the path the solver takes
// to it. A disk on two fixed disks (contact normals 60 deg from the horizontal, kn = ks, friction 0.6:
// loading straight down asks fs/fn = ks cos 60 / (kn sin 60) = 0.577 < 0.6, so no slip) is settled under
// its weight; the weight is then doubled and the new equilibrium solved twice, from rest (path A) and
// from a first guess that turns the disk by 20x the rotation its contacts take elastically before they
// slip (path B, a detour through slip). The two answers must agree to the solve's tolerance. With the incremental law (the trial step
// not opened: fire_relax alone) the detour's slip stays in the answer, which the last check shows.
TEST(ImplicitCreep, FrictionInTheSolveIsAFunctionOfTheEndStateNotOfTheSolversPath) {
    constexpr double r = 1e-3, kn = 1e6, mu = 0.6;
    World world{WorldSettings{}};
    LinearModel::Params linear;
    linear.normal_stiffness = kn;
    linear.shear_stiffness = kn;
    linear.friction = mu;
    world.set_default_models(linear, linear);
    world.add_particle(-r, 0.0, r, kRho);
    world.add_particle(r, 0.0, r, kRho);
    world.add_particle(0.0, std::sqrt(3.0) * r, r, kRho);  // touching both
    auto& p = world.particles();
    for (std::uint32_t i : {0u, 1u}) p.inv_mass[i] = p.inv_inertia[i] = 0.0;
    const double weight = 1.0;  // [N]
    world.set_gravity({0.0, -weight * p.inv_mass[2]});
    world.timestep();
    FireSettings fs;
    fs.tolerance = 1e-10;
    ASSERT_TRUE(creep_step(world, 0.0, fs, std::nullopt).converged);  // the committed state
    world.set_gravity({0.0, -2.0 * weight * p.inv_mass[2]});
    // A contact slips when its shear force passes mu fn, fn ~ the weight: after a shear displacement of
    // at most mu weight/ks, i.e. a turn of the top disk by mu weight/(ks r). The detour turns it 20 x that.
    FireStart detour;
    detour.dx = detour.dy = detour.dtheta = std::vector<double>(3, 0.0);
    detour.dtheta[2] = 20.0 * mu * weight / kn / r;
    struct End {
        double x, y, theta, fs_left, fs_right;
    };
    auto solve = [&](const FireStart* start, bool trial) {
        World w = world;
        const FireResult res = trial ? creep_step(w, 0.0, fs, std::nullopt, start) : fire_relax(w, fs, std::nullopt, start);
        EXPECT_TRUE(res.converged);
        const auto& t = w.ball_table<LinearModel>();
        EXPECT_EQ(t.size(), 3u);  // the pair of fixed disks touches too; the two contacts of the top disk:
        double f[2] = {0.0, 0.0};
        int n = 0;
        for (std::size_t k = 0; k < t.size(); ++k)
            if (t.pair[k].j == 2) f[n++] = t.state[k].fs;
        EXPECT_EQ(n, 2);
        return End{w.particles().x[2], w.particles().y[2], w.particles().theta[2], f[0], f[1]};
    };
    const double y_committed = world.particles().y[2];
    const End a = solve(nullptr, true), b = solve(&detour, true);
    // What may differ: (1) the solve stops at an unbalanced-force ratio of 1e-10, ~1e-10 of the elastic
    // displacement u_el = weight/kn; (2) the contact kinematics are incremental: a turn d(theta) moves
    // the contact point by d(theta) times the arm r - overlap/2, and the arm changes along the path with
    // the overlap (by less than the disk's drop |dy|), so a contact's shear increments over the detour
    // sum to the end state's within detour x |dy| (a geometric term of the engine's kinematics, as in
    // PFC); the disk's turn and drop together take up both contacts' errors: bound 2 detour |dy|.
    const double u_el = weight / kn;
    const double bound = 1e-7 * u_el + 2.0 * detour.dtheta[2] * std::abs(a.y - y_committed);
    EXPECT_NEAR(b.x, a.x, bound);
    EXPECT_NEAR(b.y, a.y, bound);
    EXPECT_NEAR(b.theta * r, a.theta * r, bound);
    EXPECT_NEAR(b.fs_left, a.fs_left, kn * bound);  // fs = ks x the shear displacement
    EXPECT_NEAR(b.fs_right, a.fs_right, kn * bound);
    // The incremental law (no trial step) on the same detour ends somewhere else: the slip of the
    // detour is locked into the contacts' shear forces and the disk's rotation.
    const End ia = solve(nullptr, false), ib = solve(&detour, false);
    EXPECT_NEAR(ia.theta * r, a.theta * r, 1e-7 * u_el);  // from rest both laws agree here (no slip)
    EXPECT_GT(std::abs(ib.theta - ia.theta) * r, 100.0 * bound);
    std::printf("[ measured ] friction in the solve: the detour through slip moves the answer by %.3g of the elastic "
                "displacement with the return mapping (bound %.3g), %.3g with the incremental law\n",
                std::abs(b.theta - a.theta) * r / u_el, bound / u_el, std::abs(ib.theta - ia.theta) * r / u_el);
}

}  // namespace
}  // namespace creepdem
