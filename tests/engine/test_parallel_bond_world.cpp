// Parallel bonds in the World: two disks under prescribed motion (closed forms for stiffness and the
// three failure modes, crack position and orientation), free oscillations that check the signs of the
// force and moment scatter, and a bonded assembly that breaks identically with 1 and 2 threads.
//
// Prescribed motion: both disks are fixed (inv_mass = 0, so the integrator leaves them alone) and the
// test sets their positions and velocities before each step from the closed form. As in the engine's
// cycle, the velocity seen at step k is the one that brought the body to its position x_k, so step k
// (0-based) uses x_k = x_0 + (k + 1) v dt. The bond then accumulates exactly k A (v dt) per step, so
// the break step and the force at failure are known: the first step at or above the strength
// overshoots it by less than one step's increment, which is the tolerance on the stress at failure.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "table7_bond.hpp"

#include "assemblies.hpp"
#include "core/error.hpp"

namespace creepdem {
namespace {

using PB = ParallelBondModel;

constexpr double kR = 0.4e-3;  // disk radius [m]
constexpr double kDt = 1e-7;   // fixed timestep [s]

PB::Params table7() { return test::table7_bond(); }

WorldSettings fixed_dt() {
    WorldSettings ws;
    ws.timestep = kDt;
    ws.local_damping = 0.0;
    ws.threads = 1;
    return ws;
}

struct Motion {
    double x, y, vx, vy, omega;
};

/// Two fixed disks, bonded; body 1 at the origin. Returns the bond's row in the table (always 0).
struct DrivenPair {
    World world{fixed_dt()};
    PB::Params params;
    std::uint32_t b1 = 0, b2 = 1;

    DrivenPair(PB::Params p, double r1, double r2, double x2, double y2) : params(p) {
        LinearModel::Params lp = p.linear;  // the search makes linear contacts; install_bonds converts them
        world.set_default_models(lp, lp);
        b1 = world.add_particle(0.0, 0.0, r1, 2600.0);
        b2 = world.add_particle(x2, y2, r2, 2600.0);
        for (auto i : {b1, b2}) world.particles().inv_mass[i] = world.particles().inv_inertia[i] = 0.0;
        EXPECT_EQ(world.install_bonds(p, 1e-9), 1u);
        EXPECT_EQ(world.ball_table<LinearModel>().size(), 0u);
    }
    PB::State& bond() { return world.ball_table<PB>().state.at(0); }
    /// Prescribes the motion of both disks for the next step and takes it.
    void step(const Motion& m1, const Motion& m2) {
        auto& p = world.particles();
        for (auto [i, m] : {std::pair{b1, m1}, std::pair{b2, m2}}) {
            p.x[i] = m.x;
            p.y[i] = m.y;
            p.vx[i] = m.vx;
            p.vy[i] = m.vy;
            p.omega[i] = m.omega;
        }
        world.step();
    }
};

const Motion kAtRest{0, 0, 0, 0, 0};

TEST(ParallelBondWorld, PulledApartItBreaksInTensionWhenSigmaReachesSigmaC) {
    PB::Params p = table7();
    p.cohesion = 40e6;  // Mohr-Coulomb apex c/tan(phi) = 69 MPa above sigma_c (test_parallel_bond.cpp)
    DrivenPair pair(p, kR, kR, 2 * kR, 0.0);
    const PB::State s0 = pair.bond();
    const double kn_bar = s0.kn_area / s0.area;
    // Opening v dt per step: sigma after n steps = n kn_bar v dt; sigma_c reached at n = 1000.5.
    const double v = 30e6 / (kn_bar * 1000.5 * kDt);
    const double df = s0.kn_area * v * kDt;  // force increment per step [N]
    int k = 0;
    for (; k < 2000 && pair.world.cracks().empty(); ++k) {
        if (k == 1000) {  // after 1000 steps, still bonded: tension -1000 df, no linear force (gap > 0)
            EXPECT_TRUE(pair.bond().bonded);
            EXPECT_NEAR(PB::normal_force(pair.bond()), -1000 * df, 1e-9 * 1000 * df);
            EXPECT_NEAR(pair.world.energy().strain, std::pow(1000 * df, 2) / (2 * s0.kn_area),
                        1e-8 * pair.world.energy().strain);
        }
        pair.step(kAtRest, {2 * kR + (k + 1) * v * kDt, 0, v, 0, 0});
    }
    ASSERT_EQ(pair.world.cracks().size(), 1u);
    const Crack& c = pair.world.cracks()[0];
    EXPECT_EQ(c.step, 1000u);  // the 1001st step
    EXPECT_NEAR(c.time, 1000 * kDt, 1e-12 * c.time);  // time at the start of that step
    EXPECT_EQ(c.type, CrackType::Tension);
    EXPECT_EQ(c.model, "parallel_bond");
    // Force at failure = sigma A in [sigma_c A, sigma_c A + one step's increment).
    const double f_break = c.stress * s0.area;
    EXPECT_GE(f_break, 30e6 * s0.area);
    EXPECT_LT(f_break - 30e6 * s0.area, df);
    EXPECT_NEAR(f_break, 1001 * df, 1e-9 * f_break);
    EXPECT_EQ(c.strength, 30e6);
    EXPECT_EQ(c.normal_stress, c.stress);  // pulled straight: the average normal stress is the peripheral one
    EXPECT_EQ(pair.world.crack_counts().tension, 1u);
    EXPECT_EQ(pair.world.crack_counts().shear, 0u);
    EXPECT_EQ(pair.world.crack_counts().under_tension(), 1u);
    // The released bond energy is booked as fracture energy.
    EXPECT_NEAR(pair.world.energy().fracture, f_break * f_break / (2 * s0.kn_area), 1e-9 * pair.world.energy().fracture);
    EXPECT_EQ(pair.world.energy().strain, 0.0);
    // After the break: linear frictional, no tension, and no longer kept beyond the search range.
    for (int n = 0; n < 10; ++n, ++k) pair.step(kAtRest, {2 * kR + (k + 1) * v * kDt, 0, v, 0, 0});
    EXPECT_FALSE(pair.bond().bonded);
    EXPECT_EQ(PB::normal_force(pair.bond()), 0.0);
    EXPECT_EQ(pair.world.cracks().size(), 1u);  // reported once
    pair.world.particles().x[pair.b2] = 3 * kR;  // far beyond the skin
    pair.world.invalidate_contacts();
    pair.step(kAtRest, {3 * kR, 0, 0, 0, 0});
    EXPECT_EQ(pair.world.contact_count(), 0u);
}

TEST(ParallelBondWorld, ShearedUnderNormalLoadItBreaksInShearAtCPlusSigmaNTanPhi) {
    PB::Params p = table7();
    DrivenPair pair(p, kR, kR, 2 * kR, 0.0);
    const PB::State s0 = pair.bond();
    const double kn_bar = s0.kn_area / s0.area, ks_bar = s0.ks_area / s0.area;
    // 1. Compress the bond to sigma_n = 5 MPa in 100 steps (the linear part is compressed too).
    const double sigma_n = 5e6, delta = sigma_n / kn_bar, v1 = delta / (100 * kDt);
    for (int k = 0; k < 100; ++k) pair.step(kAtRest, {2 * kR - (k + 1) * v1 * kDt, 0, -v1, 0, 0});
    EXPECT_NEAR(pair.bond().bond_fn / s0.area, sigma_n, 1e-9 * sigma_n);
    // 2. Shear: body 2 goes round body 1 at constant distance d (no spin), so the normal force stays
    //    and the contact point slides by v dt per step (v_s = v exactly, v_n = 0 up to rounding).
    const double d = 2 * kR - 100 * v1 * kDt;
    const double tau_c = 11e6 + sigma_n * std::tan(std::numbers::pi / 6);
    const double v = tau_c / (ks_bar * 700.5 * kDt);
    auto circle = [&](int k) {
        const double a = (k + 1) * v * kDt / d;
        return Motion{d * std::cos(a), d * std::sin(a), -v * std::sin(a), v * std::cos(a), 0.0};
    };
    int k = 0;
    for (; k < 2000 && pair.world.cracks().empty(); ++k) pair.step(kAtRest, circle(k));
    ASSERT_EQ(pair.world.cracks().size(), 1u);
    const Crack& c = pair.world.cracks()[0];
    EXPECT_EQ(c.type, CrackType::Shear);
    EXPECT_EQ(c.step, 100u + 700u);
    // Strength c + sigma_n tan(phi): sigma_n is held to rounding (1e-9 relative allowed).
    EXPECT_NEAR(c.strength, tau_c, 1e-9 * tau_c);
    EXPECT_GE(c.stress, c.strength);
    EXPECT_LT(c.stress - c.strength, ks_bar * v * kDt);  // one step's shear stress increment
    EXPECT_EQ(pair.world.crack_counts().shear, 1u);
    EXPECT_NEAR(c.normal_stress, -sigma_n, 1e-9 * sigma_n);  // broken under compression
    EXPECT_EQ(pair.world.crack_counts().under_compression(), 1u);
    EXPECT_EQ(pair.world.crack_counts().shear_under_tension, 0u);
    // Still in compression after the break: the linear part alone, shear force at the Coulomb cap.
    for (int n = 0; n < 20; ++n, ++k) pair.step(kAtRest, circle(k));
    const PB::State& s = pair.bond();
    EXPECT_FALSE(s.bonded);
    EXPECT_GT(PB::normal_force(s), 0.0);
    EXPECT_EQ(PB::normal_force(s), s.linear.fn);
    EXPECT_NEAR(PB::shear_force(s), -0.5 * s.linear.fn, 1e-12 * s.linear.fn);  // opposes the +t sliding of body 2
}

TEST(ParallelBondWorld, BentByAMomentItBreaksWhenBetaMRbarOverIReachesSigmaC) {
    DrivenPair pair(table7(), kR, kR, 2 * kR, 0.0);
    const PB::State s0 = pair.bond();
    const double kn_bar = s0.kn_area / s0.area;
    // Opposite spins: no shear at the contact point, relative rotation 2 w dt per step.
    // sigma = |M| R_bar / I = n kn_bar R_bar (2 w dt); sigma_c at n = 500.5.
    const double w = 30e6 / (kn_bar * s0.radius * 2 * kDt * 500.5);
    int k = 0;
    for (; k < 1000 && pair.world.cracks().empty(); ++k) {
        if (k == 500) {  // relative rotation 500 * 2 w dt, counter-clockwise on body 2: M < 0
            EXPECT_NEAR(pair.bond().bond_moment, -s0.kn_inertia * 500 * 2 * w * kDt, 1e-9 * 500 * 2 * w * kDt * s0.kn_inertia);
            EXPECT_EQ(pair.bond().bond_fs, 0.0);
        }
        pair.step({0, 0, 0, 0, -w}, {2 * kR, 0, 0, 0, w});
    }
    ASSERT_EQ(pair.world.cracks().size(), 1u);
    const Crack& c = pair.world.cracks()[0];
    EXPECT_EQ(c.type, CrackType::Tension);
    EXPECT_EQ(c.step, 500u);
    EXPECT_GE(c.stress, 30e6);
    EXPECT_LT(c.stress - 30e6, kn_bar * s0.radius * 2 * w * kDt);
}

TEST(ParallelBondWorld, UnbrokenStiffnessesMatchTheClosedForms) {
    PB::Params p = table7();
    p.linear.friction = 100.0;  // keep the linear shear spring elastic
    p.tensile_strength = p.cohesion = std::numeric_limits<double>::infinity();
    DrivenPair pair(p, kR, kR, 2 * kR, 0.0);
    const PB::State s0 = pair.bond();
    auto contact_fn = [&] {
        double fn = std::numeric_limits<double>::quiet_NaN();
        pair.world.for_each_contact([&](const ContactView& cv) { fn = cv.fn; });
        return fn;
    };
    // Normal, in compression: fn / delta = kn + kn_bar A (linear and bond in parallel). Rounding:
    // the overlap is a difference of positions of 8e-4 m (1e-19 m ulp) against delta = 1e-7 m, and
    // the bond sums 100 equal increments: 1e-9 relative is ample.
    const double v = 1e-7 / (100 * kDt);
    double u = 0.0;  // closing displacement of body 2 [m]
    auto normal_steps = [&](int n, double vel) {  // vel > 0 closing
        for (int k = 0; k < n; ++k) {
            u += vel * kDt;
            pair.step(kAtRest, {2 * kR - u, 0, -vel, 0, 0});
        }
    };
    normal_steps(100, v);
    EXPECT_NEAR(contact_fn() / u, s0.linear.kn + s0.kn_area, 1e-9 * s0.kn_area);
    // Back through zero to an opening: only the bond carries it, fn / u = kn_bar A (u < 0).
    normal_steps(200, -v);
    EXPECT_LT(u, 0.0);
    EXPECT_NEAR(contact_fn() / u, s0.kn_area, 1e-9 * s0.kn_area);
    // Shear at an overlap of delta (round body 1 at constant distance): fs / us = -(ks + ks_bar A).
    normal_steps(200, v);
    const double d = 2 * kR - u, vs = 1e-8 / (100 * kDt);
    const double fs0 = PB::shear_force(pair.bond());
    double a = 0.0;
    for (int k = 0; k < 100; ++k) {
        a += vs * kDt / d;
        pair.step(kAtRest, {d * std::cos(a), d * std::sin(a), -vs * std::sin(a), vs * std::cos(a), 0});
    }
    const double us = 100 * vs * kDt;
    EXPECT_NEAR((PB::shear_force(pair.bond()) - fs0) / us, -(s0.linear.ks + s0.ks_area), 1e-9 * s0.ks_area);
    // Bending, in place: M / dtheta = -kn_bar I.
    const double m0 = pair.bond().bond_moment, w = 1e-6 / (100 * kDt);
    for (int k = 0; k < 100; ++k) pair.step({0, 0, 0, 0, -w}, {d * std::cos(a), d * std::sin(a), 0, 0, w});
    const double dtheta = 100 * 2 * w * kDt;
    EXPECT_NEAR((pair.bond().bond_moment - m0) / dtheta, -s0.kn_inertia, 1e-9 * s0.kn_inertia);
}

// Free oscillations check the scatter of the bond force and moment to the bodies (their signs and
// that each body gets its share). Leapfrog has a period error of (omega dt)^2/24 relative; with
// ~200 steps per period that is 4e-5, and the zero-crossing interpolation adds less: tolerance 2e-4.
double measured_period(World& world, std::uint32_t i, bool rotation, int steps) {
    std::vector<double> ups;
    double prev = rotation ? world.particles().omega[i] : world.particles().vx[i];
    for (int k = 0; k < steps; ++k) {
        world.step();
        const double now = rotation ? world.particles().omega[i] : world.particles().vx[i];
        if (prev < 0.0 && now >= 0.0) ups.push_back(k + prev / (prev - now));  // in steps
        prev = now;
    }
    if (ups.size() < 3) return 0.0;
    return (ups.back() - ups.front()) / static_cast<double>(ups.size() - 1) * world.current_timestep();
}

TEST(ParallelBondWorld, BondedPairOscillatesInBendingWithTheClosedFormPeriod) {
    PB::Params p = table7();
    p.tensile_strength = p.cohesion = std::numeric_limits<double>::infinity();
    const double m = 2600.0 * std::numbers::pi * kR * kR, inertia = 0.5 * m * kR * kR;
    const double kn_i = p.bond_effective_modulus / (2 * kR) * (2.0 / 3.0) * kR * kR * kR;
    // Equal disks with opposite spins: theta_r'' = -(2 kn_bar I / I_disk) theta_r.
    const double period = 2 * std::numbers::pi / std::sqrt(2 * kn_i / inertia);
    WorldSettings ws = fixed_dt();
    ws.timestep = period / 200;
    World world(ws);
    world.set_default_models(p.linear, p.linear);
    world.add_particle(0, 0, kR, 2600.0);
    world.add_particle(2 * kR, 0, kR, 2600.0);
    ASSERT_EQ(world.install_bonds(p, 1e-9), 1u);
    world.particles().omega[0] = -1.0;
    world.particles().omega[1] = 1.0;
    const double t = measured_period(world, 1, true, 2000);
    EXPECT_NEAR(t / period, 1.0, 2e-4);
    EXPECT_EQ(world.particles().omega[0], -world.particles().omega[1]);  // exact antisymmetry
    EXPECT_EQ(world.particles().vx[1], 0.0);                             // no shear: no translation
}

TEST(ParallelBondWorld, BondedPairOscillatesInTensionCompressionWithTheClosedFormPeriod) {
    PB::Params p = table7();
    p.tensile_strength = p.cohesion = std::numeric_limits<double>::infinity();
    const double gap = 1e-6;  // bond across a gap: the linear part stays off (amplitude < gap)
    const double m = 2600.0 * std::numbers::pi * kR * kR;
    const double kn_a = p.bond_effective_modulus / (2 * kR) * 2 * kR;
    const double period = 2 * std::numbers::pi * std::sqrt(m / kn_a);  // body 1 fixed
    WorldSettings ws = fixed_dt();
    ws.timestep = period / 200;
    World world(ws);
    world.set_default_models(p.linear, p.linear);
    world.add_particle(0, 0, kR, 2600.0);
    world.add_particle(2 * kR + gap, 0, kR, 2600.0);
    world.particles().inv_mass[0] = world.particles().inv_inertia[0] = 0.0;
    EXPECT_EQ(world.install_bonds(p, 0.5 * gap), 0u);  // outside the tolerance
    ASSERT_EQ(world.install_bonds(p, 2 * gap), 1u);
    world.particles().vx[1] = 0.5 * gap * 2 * std::numbers::pi / period;  // amplitude gap/2
    const double t = measured_period(world, 1, false, 2000);
    EXPECT_NEAR(t / period, 1.0, 2e-4);
}

TEST(ParallelBondWorld, BreakingKeepsTheEnergyBalanceClosedWithTheFractureTerm) {
    // Two free disks flying apart at +-v, undamped, bonded: the bond stretches and breaks; the disks
    // then fly on with kinetic energy KE0 - (bond energy at failure). The balance total() must hold
    // with the fracture term. Tolerance: the leapfrog work over one step differs from the spring
    // energy by at most F_break * (relative velocity) * dt, one step's work.
    PB::Params p = table7();
    p.cohesion = 40e6;  // tension crack
    const double m = 2600.0 * std::numbers::pi * kR * kR;
    const double kn_a = p.bond_effective_modulus / (2 * kR) * 2 * kR;
    const double delta_c = 30e6 * 2 * kR / kn_a;                  // opening at failure
    const double v = 2.0 * delta_c * std::sqrt(kn_a / (2 * m));    // twice the speed needed to break
    const double dt = 0.01 / std::sqrt(2 * kn_a / m);
    WorldSettings ws = fixed_dt();
    ws.timestep = dt;
    World world(ws);
    world.set_default_models(p.linear, p.linear);
    world.add_particle(0, 0, kR, 2600.0);
    world.add_particle(2 * kR, 0, kR, 2600.0);
    ASSERT_EQ(world.install_bonds(p, 1e-9), 1u);
    world.particles().vx[0] = -v;
    world.particles().vx[1] = v;
    const double ke0 = world.energy().total();
    EXPECT_DOUBLE_EQ(ke0, m * v * v);
    double v_rel = 0.0;
    for (int k = 0; k < 1000 && world.cracks().empty(); ++k) {
        v_rel = world.particles().vx[1] - world.particles().vx[0];
        world.step();
    }
    ASSERT_EQ(world.cracks().size(), 1u);
    world.run(10);
    const EnergyBalance e = world.energy();
    const double f_break = world.cracks()[0].stress * 2 * kR;
    const double tol = f_break * v_rel * dt;
    EXPECT_NEAR(e.total(), ke0, tol);
    EXPECT_GT(e.fracture, 10 * tol);  // the term matters: without it the balance would be off
    EXPECT_EQ(e.strain, 0.0);
    EXPECT_NEAR(e.fracture, f_break * f_break / (2 * kn_a), 1e-9 * e.fracture);
}

TEST(ParallelBondWorld, CrackRecordsPositionOrientationAndUserIds) {
    // Body 1 (R1 = 1 mm) and body 2 (R2 = 0.5 mm) on a normal at 30 deg, pulled apart along it.
    // A first particle is removed so that indices (0, 1) and user ids (1, 2) differ.
    WorldSettings ws = fixed_dt();
    World world(ws);
    PB::Params p = table7();
    p.cohesion = 40e6;  // tension crack (Mohr-Coulomb apex above sigma_c)
    world.set_default_models(p.linear, p.linear);
    const double r1 = 1e-3, r2 = 0.5e-3, nx = std::cos(std::numbers::pi / 6), ny = std::sin(std::numbers::pi / 6);
    const double x1 = 0.01, y1 = 0.02;
    world.add_particle(1.0, 1.0, r1, 2600.0);
    world.add_particle(x1, y1, r1, 2600.0);
    world.add_particle(x1 + (r1 + r2) * nx, y1 + (r1 + r2) * ny, r2, 2600.0);
    world.remove_particles({true, false, false});
    auto& ps = world.particles();
    ASSERT_EQ(ps.id[0], 1u);
    ASSERT_EQ(ps.id[1], 2u);
    for (int i : {0, 1}) ps.inv_mass[i] = ps.inv_inertia[i] = 0.0;
    ASSERT_EQ(world.install_bonds(p, 1e-9), 1u);
    const double kn_bar = p.bond_effective_modulus / (r1 + r2);
    const double v = 30e6 / (kn_bar * 300.5 * kDt);
    int k = 0;
    for (; k < 1000 && world.cracks().empty(); ++k) {
        const double s = (r1 + r2) + (k + 1) * v * kDt;
        ps.x[1] = x1 + s * nx;
        ps.y[1] = y1 + s * ny;
        ps.vx[1] = v * nx;
        ps.vy[1] = v * ny;
        world.step();
    }
    ASSERT_EQ(world.cracks().size(), 1u);
    const Crack& c = world.cracks()[0];
    EXPECT_EQ(c.step, 300u);
    EXPECT_EQ(c.id1, 1u);
    EXPECT_EQ(c.id2, 2u);
    // The crack line is the contact plane: 30 + 90 = 120 deg from the +x axis. Rounding of the
    // normal from positions (1e-2 m, ulp 2e-18) against 1.5e-3 m: 1e-12 deg is ample.
    EXPECT_NEAR(c.angle_deg, 120.0, 1e-12);
    // Contact point: on the line of centres, R1 + gap/2 from centre 1, gap = 301 v dt at that step.
    const double a = r1 + 0.5 * 301 * v * kDt;
    EXPECT_NEAR(c.x, x1 + a * nx, 1e-15);
    EXPECT_NEAR(c.y, y1 + a * ny, 1e-15);
    EXPECT_DOUBLE_EQ(c.length, 2 * r2);  // bond diameter 2 lambda min(R1, R2)
    EXPECT_EQ(cracks_csv(world.cracks()).substr(0, 5), "step,");
}

TEST(ParallelBondWorld, InstallBondsRejectsAModelWithoutBondsAndKeepsExistingBonds) {
    World world(fixed_dt());
    PB::Params p = table7();
    world.set_default_models(p, p.linear);  // the search makes unbonded parallel-bond contacts
    world.add_particle(0, 0, kR, 2600.0);
    world.add_particle(2 * kR, 0, kR, 2600.0);
    world.add_particle(4 * kR + 0.05 * kR, 0, kR, 2600.0);  // gap 0.05 R: bonded only with tol >= gap
    EXPECT_THROW(world.install_bonds(p.linear, 1e-9), InputError);
    // A filter that accepts no pair bonds nothing.
    EXPECT_EQ(world.install_bonds(p, 1e-9, [](const ParticleStore&, std::uint32_t, std::uint32_t) { return false; }), 0u);
    world.timestep();  // search
    ASSERT_EQ(world.ball_table<PB>().size(), 2u);
    EXPECT_FALSE(world.ball_table<PB>().state[0].bonded);
    EXPECT_EQ(world.install_bonds(p, 1e-9), 1u);  // bonded in place
    EXPECT_TRUE(world.ball_table<PB>().state[0].bonded);
    EXPECT_FALSE(world.ball_table<PB>().state[1].bonded);
    // A tolerance wider than the search skin (0.2 R) still finds every pair: (1, 2) at 0.05 R is
    // bonded; (0, 2) at a gap of 2.05 R stays out. The bonded (0, 1) is left alone.
    world.ball_table<PB>().state[0].bond_fn = 1.0;
    EXPECT_EQ(world.install_bonds(p, 0.5 * kR), 1u);
    ASSERT_EQ(world.ball_table<PB>().size(), 2u);
    EXPECT_EQ(world.ball_table<PB>().state[0].bond_fn, 1.0);
    EXPECT_TRUE(world.ball_table<PB>().state[1].bonded);
    world.step();  // the bond across the gap persists beyond the skin
    EXPECT_EQ(world.ball_table<PB>().size(), 2u);
    EXPECT_GT(world.critical_timestep(), 0.0);
}

// A bonded lattice of 34 x 34 disks (> 1024 bonds and particles, so the loops do run in parallel
// with 2 threads), shaken by random velocities so that many bonds break.
struct BrokenLattice {
    ParticleStore particles;
    std::vector<Crack> cracks;
    std::size_t bonds = 0;
};

BrokenLattice shake(int threads, bool batched_kernels = true) {
    WorldSettings ws;
    ws.threads = threads;
    World world(ws);
    world.set_batched_kernels(batched_kernels);
    PB::Params p = table7();
    p.tensile_strength = 5e6;
    p.tensile_strength_sd = 1.5e6;
    p.cohesion = 5e6;
    p.cohesion_sd = 1.5e6;
    p.strength_seed = 99;
    world.set_default_models(p.linear, p.linear);
    test::fill_lattice(world, 0.034, 0.034, 1.0e-3, 0.495e-3, 0.505e-3, 3.0, 3);
    BrokenLattice out;
    out.bonds = world.install_bonds(p, 0.02e-3);
    world.run(800);
    out.particles = world.particles();
    out.cracks = world.cracks();
    EXPECT_EQ(world.crack_counts().total(), out.cracks.size());
    return out;
}

bool bit_equal(const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

TEST(ParallelBondWorld, CracksAndStatesAreIdenticalForOneAndTwoThreads) {
    const BrokenLattice a = shake(1), b = shake(2);
    EXPECT_GT(a.bonds, 1024u);
    EXPECT_EQ(a.bonds, b.bonds);
    ASSERT_GT(a.cracks.size(), 50u);
    EXPECT_LT(a.cracks.size(), a.bonds);  // some, not all
    const auto shear = std::count_if(a.cracks.begin(), a.cracks.end(), [](const Crack& c) { return c.type == CrackType::Shear; });
    EXPECT_GT(shear, 0);
    EXPECT_LT(static_cast<std::size_t>(shear), a.cracks.size());
    EXPECT_TRUE(a.cracks == b.cracks);  // every field, bit for bit
    EXPECT_TRUE(bit_equal(a.particles.x, b.particles.x));
    EXPECT_TRUE(bit_equal(a.particles.y, b.particles.y));
    EXPECT_TRUE(bit_equal(a.particles.omega, b.particles.omega));
    // Cracks are logged in step order.
    EXPECT_TRUE(std::is_sorted(a.cracks.begin(), a.cracks.end(), [](const Crack& x, const Crack& y) { return x.step < y.step; }));
}

TEST(ParallelBondWorld, TheBatchedKernelsChangeNoBit) {
    // The four-contact kernels (docs/dev/batched-kernels.md) against the scalar ones over a run in which
    // bonds break in both modes; on 1 and 2 threads. Without AVX2 both runs are scalar (nothing to compare).
    if (!cpu_has_avx2()) GTEST_SKIP() << "this processor has no AVX2: no batched kernels";
    const BrokenLattice scalar = shake(1, false), batched = shake(1, true), batched2 = shake(2, true);
    ASSERT_GT(scalar.cracks.size(), 50u);
    for (const BrokenLattice* b : {&batched, &batched2}) {
        EXPECT_TRUE(b->cracks == scalar.cracks);  // every field, bit for bit
        EXPECT_TRUE(bit_equal(b->particles.x, scalar.particles.x));
        EXPECT_TRUE(bit_equal(b->particles.y, scalar.particles.y));
        EXPECT_TRUE(bit_equal(b->particles.vx, scalar.particles.vx));
        EXPECT_TRUE(bit_equal(b->particles.omega, scalar.particles.omega));
    }
}

}  // namespace
}  // namespace creepdem
