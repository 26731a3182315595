// The Burgers contact kernel alone (engine/models/burgers.hpp), against closed forms:
// creep and recovery of one Burgers element (analytic/burgers.hpp) and of the BBM (Burgers parallel
// to a spring K3, analytic/bbm.hpp) under a prescribed force, second-order convergence, stability
// and the limits of the dashpots, the discrete energy balance, friction, tension and parameters.
// Analytic moduli map to contact constants one to one (E -> K [N/m], eta -> C [N s/m],
// sigma0 -> F [N], strain -> displacement [m]): the equations are the same.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "analytic/bbm.hpp"
#include "analytic/burgers.hpp"
#include "core/error.hpp"
#include "engine/models/burgers.hpp"
#include "io/table_reader.hpp"

namespace creepdem {
namespace {

void report(const char* what, double value) { std::printf("[ measured ] %s = %.3g\n", what, value); }

analytic::BurgersParams as_analytic(const BurgersDirection& k) {
    return {k.kelvin_stiffness, k.kelvin_viscosity, k.maxwell_stiffness, k.maxwell_viscosity};
}

// Base set of docs/theory/bbm-analytic.md §2 read in force units: Kk = Km = K3 = 1e7 N/m, Ck = 6e4 N s/m,
// Cm = 6e5 N s/m (tau_K = 6 ms, BBM tau_fast = 3.955 ms, tau_slow = 182 ms), F = 6e6 N.
constexpr BurgersDirection kBase{1.0e7, 6.0e4, 1.0e7, 6.0e5};
constexpr double kBaseK3 = 1.0e7;
constexpr double kBaseForce = 6.0e6;

/// Force-controlled creep for t_load, then removal and recovery to t_end, with a zero-length step at
/// both jumps (the exact elastic response, docs/theory/contact-models.md §1 note 2). Returns the largest error relative
/// to the largest displacement, over the load and the recovery separately, comparing every step.
struct CreepErrors {
    double creep = 0.0, recovery = 0.0;
};
CreepErrors load_unload_errors(const BurgersDirection& k, double k3, double force, double dt, double t_load,
                               double t_end) {
    const bool bbm = k3 > 0.0;
    const analytic::BbmParams bp{as_analytic(k), k3};
    auto exact_creep = [&](double t) {
        return bbm ? analytic::bbm_creep_strain(bp, force, t) : analytic::burgers_creep_strain(as_analytic(k), force, t);
    };
    auto exact_recovery = [&](double t) {
        return bbm ? analytic::bbm_recovery_strain(bp, force, t_load, t)
                   : analytic::burgers_recovery_strain(as_analytic(k), force, t_load, t);
    };
    const double scale = exact_creep(t_load);
    BurgersBranchState b;
    double u = burgers_force_controlled_step(k, b, k3, 0.0, force, 0.0);  // t = 0+
    CreepErrors e;
    e.creep = std::abs(u - exact_creep(0.0)) / scale;
    const auto n_load = static_cast<long>(std::llround(t_load / dt));
    const auto n_end = static_cast<long>(std::llround(t_end / dt));
    for (long n = 1; n <= n_load; ++n) {
        u += burgers_force_controlled_step(k, b, k3, u, force, dt);
        e.creep = std::max(e.creep, std::abs(u - exact_creep(static_cast<double>(n) * dt)) / scale);
    }
    u += burgers_force_controlled_step(k, b, k3, u, 0.0, 0.0);  // removal at t_load: elastic jump
    e.recovery = std::abs(u - exact_recovery(t_load)) / scale;
    for (long n = n_load + 1; n <= n_end; ++n) {
        u += burgers_force_controlled_step(k, b, k3, u, 0.0, dt);
        e.recovery = std::max(e.recovery, std::abs(u - exact_recovery(static_cast<double>(n) * dt)) / scale);
    }
    return e;
}

TEST(BurgersKernel, CoefficientsMatchPhysicsMdAndHaveFiniteLimits) {
    const BurgersDirection k{2.0e6, 3.0e3, 5.0e6, 7.0e4};
    const double dt = 1e-4;
    const auto s = burgers_step_constants(k, dt);
    // Textbook A, B, C, D (docs/theory/contact-models.md §1).
    const double a = 1.0 + k.kelvin_stiffness * dt / (2.0 * k.kelvin_viscosity);
    const double b = 1.0 - k.kelvin_stiffness * dt / (2.0 * k.kelvin_viscosity);
    const double c = dt / (2.0 * k.kelvin_viscosity * a) + 1.0 / k.maxwell_stiffness + dt / (2.0 * k.maxwell_viscosity);
    const double d = dt / (2.0 * k.kelvin_viscosity * a) - 1.0 / k.maxwell_stiffness + dt / (2.0 * k.maxwell_viscosity);
    EXPECT_NEAR(s.kelvin_factor, b / a, 1e-15);
    EXPECT_NEAR(s.c, c, 1e-15 * c);
    EXPECT_NEAR(s.d, d, 1e-12 * std::abs(d));
    // Limits: Ck -> 0 (s_k -> 1/Kk, B/A -> -1), Ck -> inf and Cm -> inf (terms vanish), dt = 0.
    const double inf = std::numeric_limits<double>::infinity();
    auto soft = burgers_step_constants({2.0e6, 0.0, 5.0e6, 7.0e4}, dt);
    EXPECT_DOUBLE_EQ(soft.kelvin_compliance, 1.0 / 2.0e6);
    EXPECT_DOUBLE_EQ(soft.kelvin_factor, -1.0);
    auto locked = burgers_step_constants({2.0e6, inf, 5.0e6, inf}, dt);
    EXPECT_EQ(locked.kelvin_compliance, 0.0);
    EXPECT_EQ(locked.kelvin_factor, 1.0);
    EXPECT_EQ(locked.maxwell_flow, 0.0);
    EXPECT_DOUBLE_EQ(locked.c, 1.0 / 5.0e6);
    auto jump = burgers_step_constants(k, 0.0);  // zero-length step: f += Km du exactly
    EXPECT_DOUBLE_EQ(jump.c, 1.0 / 5.0e6);
    EXPECT_DOUBLE_EQ(jump.d, -1.0 / 5.0e6);
    // Incremental stiffness 1/C < Km for every dt (what the explicit integrator sees; Km bounds it).
    for (double h : {1e-9, 1e-6, 1e-3, 1.0, 1e3}) EXPECT_LT(1.0 / burgers_step_constants(k, h).c, k.maxwell_stiffness);
}

// Lone Burgers element under a constant force (docs/theory/contact-models.md §2 with K3 = 0): the trapezoidal rule
// integrates the Maxwell dashpot exactly under a constant force, so the only error is the Kelvin
// decay factor (1 - x/2)/(1 + x/2) vs e^{-x}, x = dt/tau_K: global error ~ (t/tau) x^2/12 of the
// Kelvin term, 2e-5 at dt = tau_K/60 over 6 tau_K, far below the required 0.5 %. Bound: 1e-4.
TEST(BurgersKernel, CreepAndRecoveryUnderConstantForceFollowAnalyticBurgers) {
    const double tau = kBase.kelvin_viscosity / kBase.kelvin_stiffness;  // 6 ms
    const double dt = tau / 60.0;
    const CreepErrors e = load_unload_errors(kBase, 0.0, kBaseForce, dt, 6.0 * tau, 12.0 * tau);
    report("Burgers creep, max error / u(t_load), dt = tau_K/60", e.creep);
    report("Burgers recovery, max error / u(t_load)", e.recovery);
    EXPECT_LT(e.creep, 1e-4);
    EXPECT_LT(e.recovery, 1e-4);
    // The required 0.5 % holds already with 10 steps per retardation time.
    const CreepErrors coarse = load_unload_errors(kBase, 0.0, kBaseForce, tau / 10.0, 6.0 * tau, 12.0 * tau);
    report("Burgers creep, dt = tau_K/10", coarse.creep);
    EXPECT_LT(coarse.creep, 5e-3);
    EXPECT_LT(coarse.recovery, 5e-3);
}

// BBM at one contact (Burgers + K3, docs/theory/contact-models.md §2) vs the corrected closed forms (bbm.hpp), load
// 0.1 s and recovery to 0.2 s as in the paper's Figure 6. docs/theory/contact-models.md §5 measured 4.1e-7 over the
// whole history at dt = 3e-5 s; the O(dt^2) error at dt = 1e-4 s is then ~5e-6. Bound 2e-5 (the
// required 1 % is far away), and 1e-3 at the paper's coarse dt = 1e-3 s (8.7: 4.2e-4).
TEST(BurgersKernel, BbmCreepAndRecoveryFollowAnalyticBbm) {
    const CreepErrors fine = load_unload_errors(kBase, kBaseK3, kBaseForce, 1e-4, 0.1, 0.2);
    report("BBM creep, dt = 1e-4 s", fine.creep);
    report("BBM recovery, dt = 1e-4 s", fine.recovery);
    EXPECT_LT(fine.creep, 2e-5);
    EXPECT_LT(fine.recovery, 2e-5);
    const CreepErrors coarse = load_unload_errors(kBase, kBaseK3, kBaseForce, 1e-3, 0.1, 0.2);
    report("BBM creep, dt = 1e-3 s", coarse.creep);
    report("BBM recovery, dt = 1e-3 s", coarse.recovery);
    EXPECT_LT(coarse.creep, 1e-3);
    EXPECT_LT(coarse.recovery, 1e-3);
    // Spot values of docs/theory/bbm-analytic.md §3-4 (base set, sigma0 = 6 MPa): eps(0.1) = 0.487139,
    // eps(0.2) = 0.047701, read back from the discrete run at dt = 1e-5 s.
    BurgersBranchState b;
    double u = burgers_force_controlled_step(kBase, b, kBaseK3, 0.0, kBaseForce, 0.0);
    EXPECT_NEAR(u, 0.3, 1e-12);
    for (int n = 0; n < 10000; ++n) u += burgers_force_controlled_step(kBase, b, kBaseK3, u, kBaseForce, 1e-5);
    EXPECT_NEAR(u, 0.487139, 2e-6);
    u += burgers_force_controlled_step(kBase, b, kBaseK3, u, 0.0, 0.0);
    EXPECT_NEAR(u, 0.187139, 2e-6);
    for (int n = 0; n < 10000; ++n) u += burgers_force_controlled_step(kBase, b, kBaseK3, u, 0.0, 1e-5);
    EXPECT_NEAR(u, 0.047701, 2e-6);
}

// Second order: halving dt divides the error by 4. Measured on the BBM load/unload history (both
// dashpots and the parallel spring active, both jumps handled by zero-length steps, so there is no
// O(dt) ramp offset). Tolerance on the ratio: 4 +- 0.2, i.e. observed order 2 +- 0.07, which leaves
// room for the O(dt^3) term at the coarsest dt (tau_fast/4).
TEST(BurgersKernel, ErrorIsSecondOrderInDt) {
    double previous_creep = 0.0, previous_recovery = 0.0;
    for (double dt : {1e-3, 5e-4, 2.5e-4, 1.25e-4}) {
        const CreepErrors e = load_unload_errors(kBase, kBaseK3, kBaseForce, dt, 0.1, 0.2);
        if (previous_creep > 0.0) {
            const double rc = previous_creep / e.creep, rr = previous_recovery / e.recovery;
            std::printf("[ measured ] dt = %.3g s: error ratio creep %.4f, recovery %.4f\n", dt, rc, rr);
            EXPECT_NEAR(rc, 4.0, 0.2) << dt;
            EXPECT_NEAR(rr, 4.0, 0.2) << dt;
        }
        previous_creep = e.creep;
        previous_recovery = e.recovery;
    }
}

// Displacement step u0, then held: no work enters, so the discrete energy f^2/(2 Km) + Kk u_k^2/2
// can only decrease (burgers_commit's dissipation is >= 0 and closes the balance exactly), hence
// |f| <= Km u0 at every step, for any dashpot from 1e-12 to 1e12 K dt (A-stability). Tolerance
// 1e-12 of the initial energy per step (rounding of a few operations), 1e-11 for the balance
// accumulated over the 2000 steps.
TEST(BurgersKernel, HeldDisplacementStaysBoundedForAnyDashpot) {
    const double kk = 1e6, km = 2e6, dt = 1e-3, u0 = 1e-3;
    int cases = 0;
    for (double ck_ratio : {1e-12, 1e-6, 1.0, 1e6, 1e12}) {
        for (double cm_ratio : {1e-12, 1e-6, 1.0, 1e6, 1e12}) {
            const BurgersDirection k{kk, ck_ratio * kk * dt, km, cm_ratio * km * dt};
            BurgersBranchState b;
            double f = burgers_step(k, b, u0, 0.0);
            ASSERT_DOUBLE_EQ(f, km * u0);
            double energy = burgers_strain_energy(k, b), dissipated = 0.0;
            const double e0 = energy;
            for (int n = 0; n < 2000; ++n) {
                f = burgers_step(k, b, 0.0, dt, &dissipated);
                const double e = burgers_strain_energy(k, b);
                ASSERT_TRUE(std::isfinite(f) && std::isfinite(b.kelvin));
                ASSERT_LE(e, energy + 1e-12 * e0) << ck_ratio << " " << cm_ratio << " step " << n;
                ASSERT_LE(std::abs(f), km * u0 * (1.0 + 1e-12));
                energy = e;
            }
            EXPECT_NEAR(energy + dissipated, e0, 1e-11 * e0) << ck_ratio << " " << cm_ratio;  // 2000 steps of rounding
            ++cases;
        }
    }
    EXPECT_EQ(cases, 25);
}

// Limits under a constant force F (creep, K3 = 0), dt = 1e-3 s, Kk = 1e6, Km = 2e6 N/m.
TEST(BurgersKernel, DashpotLimitsReduceToTheSimplerModels) {
    const double kk = 1e6, km = 2e6, dt = 1e-3, force = 10.0;
    const double inf = std::numeric_limits<double>::infinity();
    auto creep = [&](const BurgersDirection& k, BurgersBranchState b, int steps, std::vector<double>* out = nullptr) {
        double u = burgers_force_controlled_step(k, b, 0.0, 0.0, force, 0.0) + b.kelvin;
        for (int n = 1; n <= steps; ++n) {
            u += burgers_force_controlled_step(k, b, 0.0, u, force, dt);
            if (out) out->push_back(u);
        }
        return u;
    };
    // Huge Maxwell viscosity (1e12 Km dt, and +inf): Kelvin-only creep (standard linear solid),
    // u = F/Km + F/Kk (1 - e^{-t/tau}); tau = 20 dt here, CN error ~ (t/tau)(dt/tau)^2/12 = 1e-3 of the
    // Kelvin term at t = 5 tau, so 1e-3 of u. The finite case differs by F t/Cm = 5e-14 m (negligible).
    for (double cm : {1e12 * km * dt, inf}) {
        const BurgersDirection k{kk, 20.0 * dt * kk, km, cm};
        const double u = creep(k, {}, 100);
        const double exact = force / km + force / kk * (1.0 - std::exp(-5.0));
        EXPECT_NEAR(u, exact, 1e-3 * exact) << cm;
    }
    // Huge Kelvin viscosity (1e12 Kk dt, and +inf): Maxwell-only creep u = F/Km + F t/Cm; the
    // trapezoid is exact for a constant force, and the locked Kelvin moves by F t/Ck ~ 1e-11 of u.
    for (double ck : {1e12 * kk * dt, inf}) {
        const BurgersDirection k{kk, ck, km, 50.0 * km * dt};
        const double u = creep(k, {}, 100);
        const double exact = force / km + force * 0.1 / k.maxwell_viscosity;
        EXPECT_NEAR(u, exact, 1e-10 * exact) << ck;
    }
    // Tiny Kelvin viscosity (1e-12 Kk dt): the Kelvin spring responds instantly. From the consistent
    // state u_k = F/Kk the trapezoid keeps it exactly: u = F/Km + F/Kk + F t/Cm.
    const BurgersDirection soft{kk, 1e-12 * kk * dt, km, 50.0 * km * dt};
    {
        BurgersBranchState b;
        b.kelvin = force / kk;
        const double u = creep(soft, b, 100);
        const double exact = force / km + force / kk + force * 0.1 / soft.maxwell_viscosity;
        EXPECT_NEAR(u, exact, 1e-10 * exact);
    }
    // From the inconsistent state u_k = 0 (the elastic state of a force jump) the trapezoid is not
    // L-stable: u_k rings between 0 and 2F/Kk with factor B/A = -1 + 4e-12, bounded, and the mean of
    // two steps is the instantaneous Kelvin response (docs/theory/physical-time-creep.md §6, pitfall 1).
    {
        std::vector<double> u;
        creep(soft, {}, 100, &u);
        for (std::size_t n = 1; n < u.size(); ++n) {
            const double t_mid = (static_cast<double>(n) + 0.5) * dt;
            const double mean = 0.5 * (u[n - 1] + u[n]);
            const double exact = force / km + force / kk + force * t_mid / soft.maxwell_viscosity;
            EXPECT_NEAR(mean, exact, 1e-9 * exact) << n;
            const double exact_n = exact + 0.5 * force * dt / soft.maxwell_viscosity;  // at t = (n + 1) dt
            EXPECT_LE(std::abs(u[n] - exact_n), force / kk * (1.0 + 1e-9)) << n;      // bounded ring
        }
    }
    // Tiny Maxwell viscosity (1e-12 Km dt) under a held displacement: the exact force drops to 0 at
    // once; the trapezoid gives f^{n+1} ~ -f^n, a bounded ring of the initial amplitude (the
    // energy bound of HeldDisplacementStaysBoundedForAnyDashpot), with a two-step mean ~ 0.
    {
        const BurgersDirection fluid{kk, 20.0 * dt * kk, km, 1e-12 * km * dt};
        BurgersBranchState b;
        const double f0 = burgers_step(fluid, b, 1e-3, 0.0);
        double f_prev = f0;
        for (int n = 0; n < 50; ++n) {
            const double f = burgers_step(fluid, b, 0.0, dt);
            EXPECT_LE(std::abs(f), f0 * (1.0 + 1e-12));
            EXPECT_LT(std::abs(0.5 * (f + f_prev)), 1e-9 * f0);
            f_prev = f;
        }
    }
}

// burgers_commit's dissipation closes the discrete energy balance exactly for any history:
// sum of mean(f) du = strain energy + dashpot work. Random displacement increments; tolerance 1e-11
// of the work moved through (rounding over 1e4 steps).
TEST(BurgersKernel, DiscreteEnergyBalanceIsExact) {
    const BurgersDirection k{3e6, 2e3, 5e6, 4e4};
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> step(-1e-7, 1.2e-7);
    BurgersBranchState b;
    double work = 0.0, dissipated = 0.0, gross = 0.0;
    for (int n = 0; n < 10000; ++n) {
        const double du = step(rng), f_old = b.force;
        const double f = burgers_step(k, b, du, 1e-4, &dissipated);
        work += 0.5 * (f_old + f) * du;
        gross += std::abs(0.5 * (f_old + f) * du);
    }
    EXPECT_GT(dissipated, 0.0);
    EXPECT_NEAR(work, burgers_strain_energy(k, b) + dissipated, 1e-11 * gross);
}

// ---- the contact model ---------------------------------------------------------------------------

ContactGeometry pair_geometry(double r1, double r2) { return {r1, r2, 1.0, 1.0, false, 0.0}; }

BurgersModel::Params constants_params(const BurgersDirection& normal, const BurgersDirection& shear, double mu) {
    BurgersModel::Params p;
    p.normal = normal;
    p.shear = shear;
    p.friction = mu;
    return p;
}

ContactKinematics kin(double overlap, double dun, double dus) {
    return {.nx = 1, .ny = 0, .overlap = overlap, .vn = 0, .vs = 0, .dun = dun, .dus = dus, .dtheta = 0};
}

TEST(BurgersModel, ModuliMapLikeTheParallelBond) {
    BurgersModel::Params p;
    p.kelvin_modulus = 1e7;
    p.kelvin_viscosity = 6e4;
    p.maxwell_modulus = 2e7;
    p.maxwell_viscosity = 6e5;
    p.shear_ratio = 2.5;
    p.radius_multiplier = 0.8;
    p.viscosity_divisor = 4.0;
    ASSERT_EQ(validate(p), "");
    // K = E A/L, C = eta A/L: A = 2 (0.8 x 0.3 mm) t, L = 0.8 mm; shear = normal / 2.5; C / divisor.
    const auto s = BurgersModel::create(p, pair_geometry(0.3e-3, 0.5e-3));
    const double scale = 2.0 * 0.8 * 0.3e-3 * 1.0 / 0.8e-3;
    EXPECT_DOUBLE_EQ(s.normal_constants.kelvin_stiffness, 1e7 * scale);
    EXPECT_DOUBLE_EQ(s.normal_constants.kelvin_viscosity, 6e4 * scale / 4.0);
    EXPECT_DOUBLE_EQ(s.normal_constants.maxwell_stiffness, 2e7 * scale);
    EXPECT_DOUBLE_EQ(s.normal_constants.maxwell_viscosity, 6e5 * scale / 4.0);
    EXPECT_DOUBLE_EQ(s.shear_constants.kelvin_stiffness, 1e7 * scale / 2.5);
    EXPECT_DOUBLE_EQ(s.shear_constants.maxwell_viscosity, 6e5 * scale / 4.0 / 2.5);
    // Time constants C/K = eta/E do not depend on the grain size.
    const auto big = BurgersModel::create(p, pair_geometry(3e-3, 5e-3));
    EXPECT_NEAR(big.normal_constants.kelvin_viscosity / big.normal_constants.kelvin_stiffness,
                s.normal_constants.kelvin_viscosity / s.normal_constants.kelvin_stiffness, 1e-18);
    // Ball-wall: r = lambda R, L = R.
    const auto w = BurgersModel::create(p, {kInfiniteRadius, 0.4e-3, 1.0, 1.0, true, 0.0});
    EXPECT_DOUBLE_EQ(w.normal_constants.maxwell_stiffness, 2e7 * 2.0 * 0.8);
    // Timestep stiffness: Km,n + Km,s.
    EXPECT_DOUBLE_EQ(BurgersModel::translational_stiffness(s), 2e7 * scale * (1.0 + 1.0 / 2.5));
    // Contact constants are used as given (viscosities still divided by the divisor).
    const auto c = BurgersModel::create(constants_params({1, 2, 3, 4}, {5, 6, 7, 8}, 0.3), pair_geometry(1, 1));
    EXPECT_EQ(c.shear_constants.maxwell_stiffness, 7.0);
    EXPECT_EQ(c.normal_constants.kelvin_viscosity, 2.0);
    EXPECT_EQ(c.mu, 0.3);
}

TEST(BurgersModel, ValidationNamesTheProblem) {
    BurgersModel::Params p;
    EXPECT_NE(validate(p).find("either"), std::string::npos);
    p = constants_params({1, 2, 3, 4}, {5, 6, 7, 8}, 0.5);
    EXPECT_EQ(validate(p), "");
    p.maxwell_modulus = 1e7;
    EXPECT_NE(validate(p).find("not both"), std::string::npos);
    p = constants_params({1, 2, 3, 4}, {5, -6, 7, 8}, 0.5);
    EXPECT_NE(validate(p).find("shear_kelvin_viscosity"), std::string::npos);
    p = constants_params({1, 2, 3, 4}, {5, 6, 7, 8}, -0.1);
    EXPECT_NE(validate(p).find("friction"), std::string::npos);
    p = constants_params({1, 2, 3, 4}, {5, 6, 7, 8}, 0.5);
    p.viscosity_divisor = 0.0;
    EXPECT_NE(validate(p).find("viscosity_divisor"), std::string::npos);
}

BurgersModel::Params read_toml(const std::string& text) {
    const toml::table table = parse_toml(text, "case.toml");
    TableReader t(table, "case.toml", "contacts.ball_ball");
    auto p = BurgersModel::read(t);
    t.finish();
    return p;
}

TEST(BurgersModel, ReadsBothParameterFormsAndRejectsMixtures) {
    const auto m = read_toml(
        "kelvin_modulus = 1e7\nkelvin_viscosity = 6e4\nmaxwell_modulus = 2e7\nmaxwell_viscosity = 6e5\n"
        "shear_ratio = 2.0\nfriction = 0.4\ntension_mode = \"allowed\"\n");
    EXPECT_EQ(m.maxwell_modulus, 2e7);
    EXPECT_EQ(m.shear_ratio, 2.0);
    EXPECT_EQ(m.radius_multiplier, 1.0);
    EXPECT_EQ(m.friction, 0.4);
    EXPECT_EQ(m.tension_mode, BurgersTensionMode::Allowed);
    const auto c = read_toml(
        "normal_kelvin_stiffness = 1e6\nnormal_kelvin_viscosity = 1e3\nnormal_maxwell_stiffness = 2e6\n"
        "normal_maxwell_viscosity = 1e4\nshear_kelvin_stiffness = 5e5\nshear_kelvin_viscosity = 5e2\n"
        "shear_maxwell_stiffness = 1e6\nshear_maxwell_viscosity = 5e3\n");
    EXPECT_EQ(c.shear.maxwell_viscosity, 5e3);
    EXPECT_EQ(c.tension_mode, BurgersTensionMode::None);
    EXPECT_EQ(c.friction, 0.5);
    // Missing constant, mixed forms, bad mode, negative viscosity, unknown key: InputError.
    EXPECT_THROW(read_toml("normal_kelvin_stiffness = 1e6\n"), InputError);
    try {  // one constant given: the error names a missing constant, not a missing modulus
        read_toml("shear_maxwell_viscosity = 1e3\n");
        ADD_FAILURE();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("normal_kelvin_stiffness"), std::string::npos) << e.what();
    }
    EXPECT_THROW(read_toml("kelvin_modulus = 1e7\nkelvin_viscosity = 6e4\nmaxwell_modulus = 2e7\n"), InputError);
    EXPECT_THROW(read_toml("kelvin_modulus = 1e7\nkelvin_viscosity = 6e4\nmaxwell_modulus = 2e7\n"
                           "maxwell_viscosity = 6e5\nnormal_maxwell_stiffness = 1e6\n"),
                 InputError);
    EXPECT_THROW(read_toml("kelvin_modulus = 1e7\nkelvin_viscosity = 6e4\nmaxwell_modulus = 2e7\n"
                           "maxwell_viscosity = -6e5\n"),
                 InputError);
    EXPECT_THROW(read_toml("kelvin_modulus = 1e7\nkelvin_viscosity = 6e4\nmaxwell_modulus = 2e7\n"
                           "maxwell_viscosity = 6e5\ntension_mode = \"some\"\n"),
                 InputError);
    EXPECT_THROW(read_toml("kelvin_modulus = 1e7\nkelvin_viscosity = 6e4\nmaxwell_modulus = 2e7\n"
                           "maxwell_viscosity = 6e5\nkelvin_stifness = 3\n"),
                 InputError);
}

// The contact's shear direction is the scalar kernel driven by dus, with fs = -f (the force on body
// 2 opposes its shear displacement); the normal one is driven by dun. First touch is the elastic state.
TEST(BurgersModel, ContactUsesTheKernelInBothDirections) {
    const BurgersDirection n{1e6, 1e3, 2e6, 1e4}, t{5e5, 4e2, 1e6, 6e3};
    auto s = BurgersModel::create(constants_params(n, t, 10.0), pair_geometry(1e-3, 1e-3));
    const double dt = 1e-4;
    EXPECT_EQ(BurgersModel::update(s, kin(-1e-8, 1e-8, 0.0), dt).fn, 0.0);  // not touching yet
    EXPECT_FALSE(s.active);
    auto f = BurgersModel::update(s, kin(2e-6, 1e-6, 3e-7), dt);  // first touch
    EXPECT_TRUE(s.active);
    EXPECT_DOUBLE_EQ(f.fn, 2e6 * 2e-6);
    EXPECT_EQ(f.fs, 0.0);
    BurgersBranchState bn{2e6 * 2e-6, 0.0, 0.0}, bs;
    double overlap = 2e-6;
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> dn(-1e-8, 2e-8), ds(-2e-8, 2e-8);
    for (int k = 0; k < 500; ++k) {
        const double dun = dn(rng), dus = ds(rng);
        overlap += dun;
        f = BurgersModel::update(s, kin(overlap, dun, dus), dt);
        const double fn = burgers_step(n, bn, dun, dt), fs = -burgers_step(t, bs, dus, dt);
        ASSERT_NEAR(f.fn, fn, 1e-12 * std::abs(fn));
        ASSERT_NEAR(f.fs, fs, 1e-12 * std::abs(fn));
        ASSERT_EQ(f.fs, s.fs);
    }
    EXPECT_EQ(s.slip_energy, 0.0);  // mu = 10: never slipped
    EXPECT_NEAR(BurgersModel::strain_energy(s, overlap), burgers_strain_energy(n, bn) + burgers_strain_energy(t, bs),
                1e-12 * burgers_strain_energy(n, bn));
}

// Coulomb cap with a constant normal force (normal Kelvin and Maxwell dashpots locked, +inf, so
// fn = Km overlap stays fixed) and sliding at constant shear velocity. Once slipping, the network
// carries f* = mu fn and its Kelvin section relaxes to f*/Kk (u_k is advanced with the capped force,
// docs/theory/contact-models.md §1 note 1), the Maxwell dashpot flows at f*/Cm, and the slip dissipates
// f* (v - f*/Cm) per unit time. Tolerances: 1e-9 relative (the Kelvin state is exponentially
// converged after 40 retardation times; the rest is rounding).
TEST(BurgersModel, FrictionCapsTheShearForceAndKeepsTheStateConsistent) {
    const double inf = std::numeric_limits<double>::infinity();
    const BurgersDirection n{1e6, inf, 1e6, inf}, t{4e5, 4e1, 8e5, 2e3};  // shear tau_K = 1e-4 s
    const double mu = 0.4, dt = 1e-5, v = 1e-2, overlap = 1e-5;  // Cm v = 20 N > cap
    auto s = BurgersModel::create(constants_params(n, t, mu), pair_geometry(1e-3, 1e-3));
    BurgersModel::update(s, kin(overlap, 0.0, 0.0), dt);
    const double fn = 1e6 * overlap, cap = mu * fn;  // 10 N, 4 N
    bool slipped = false;
    double slip_energy_before = 0.0;
    for (int k = 0; k < 3000; ++k) {
        const auto f = BurgersModel::update(s, kin(overlap, 0.0, v * dt), dt);
        ASSERT_DOUBLE_EQ(f.fn, fn);
        ASSERT_LE(std::abs(f.fs), cap * (1.0 + 1e-15));
        slipped = slipped || s.slip_energy > 0.0;
        if (k == 2998) slip_energy_before = s.slip_energy;
    }
    ASSERT_TRUE(slipped);
    EXPECT_DOUBLE_EQ(s.fs, -cap);
    EXPECT_NEAR(s.shear.kelvin, cap / t.kelvin_stiffness, 1e-9 * cap / t.kelvin_stiffness);
    const double dashpot_before = s.shear.dashpot;
    BurgersModel::update(s, kin(overlap, 0.0, v * dt), dt);
    EXPECT_NEAR(s.shear.dashpot - dashpot_before, cap * dt / t.maxwell_viscosity, 1e-9 * cap * dt / t.maxwell_viscosity);
    const double slip_power = cap * (v - cap / t.maxwell_viscosity);
    EXPECT_NEAR((s.slip_energy - slip_energy_before) / (2.0 * dt), slip_power, 1e-6 * slip_power);
    // One big increment from rest: the slip is the increment minus what the network takes at the cap.
    auto r = BurgersModel::create(constants_params(n, t, mu), pair_geometry(1e-3, 1e-3));
    BurgersModel::update(r, kin(overlap, 0.0, 0.0), dt);
    const auto cs = burgers_step_constants(t, dt);
    const double big = 1e-4;  // trial force ~ 60 N >> 4 N
    const double slip = big - burgers_network_increment(cs, t, BurgersBranchState{}, cap);
    BurgersModel::update(r, kin(overlap, 0.0, big), dt);
    EXPECT_DOUBLE_EQ(r.fs, -cap);
    EXPECT_NEAR(r.slip_energy, 0.5 * cap * slip, 1e-12 * cap * slip);
    EXPECT_NEAR(r.shear.kelvin, cs.kelvin_compliance * cap, 1e-20);
}

// A contact the search makes while a trial step of the physical-time solver is open (it was not there
// when the step began, so the step's begin never saw it) joins the step at its first touch: elastic,
// dashpots locked, however many pseudo-cycles follow and whatever their dt. Without that its dashpots
// would flow over the solver's fictitious time (tau_K = 1e-4 s here, pseudo-cycles of 1e-3 s).
TEST(BurgersModel, ContactBornInsideATrialStepStaysElasticUntilTheStepEnds) {
    const BurgersDirection n{1e6, 1e2, 2e6, 1e3}, t{4e5, 4e1, 8e5, 2e3};
    auto s = BurgersModel::create(constants_params(n, t, 0.5), pair_geometry(1e-3, 1e-3));
    ASSERT_FALSE(s.step.on);
    const double overlap = 1e-6, dt = 1e-3;
    ContactKinematics k = kin(overlap, 0.0, 0.0);
    k.trial = TrialStep::ReturnMapping;
    BurgersModel::update(s, k, dt);  // first touch: f = Km overlap
    for (int c = 0; c < 100; ++c) {  // then 0.5 um more overlap, and 0.1 um of shear within the cap
        k.overlap = overlap + (c + 1) * 0.005e-6;
        k.dun = 0.005e-6;
        k.dus = 0.001e-6;
        BurgersModel::update(s, k, dt);
    }
    // Elastic in both directions: f = Km x the total displacement, no Kelvin or dashpot motion.
    EXPECT_NEAR(s.fn, n.maxwell_stiffness * 1.5e-6, 1e-9 * n.maxwell_stiffness * 1.5e-6);
    EXPECT_NEAR(s.fs, -t.maxwell_stiffness * 0.1e-6, 1e-9 * t.maxwell_stiffness * 0.1e-6);
    EXPECT_EQ(s.normal.kelvin, 0.0);
    EXPECT_NEAR(s.normal.dashpot, 0.0, 1e-22);
    EXPECT_EQ(s.shear.kelvin, 0.0);
    EXPECT_NEAR(s.shear.dashpot, 0.0, 1e-22);
    // The step ends: committed, and the next step relaxes it (the dashpots flow over h only).
    BurgersModel::end_creep_step(s);
    EXPECT_FALSE(s.step.on);
}

// Tension mode None (default, PFC M_t = 1) and Allowed (M_t = 0), with a Maxwell-only normal network
// (Kelvin locked, +inf): Km = 1e6 N/m, Cm = 1e3 N s/m (tau_M = 1 ms), dt = 1e-5 s.
TEST(BurgersModel, TensionModes) {
    const double inf = std::numeric_limits<double>::infinity();
    const BurgersDirection n{1e6, inf, 1e6, 1e3}, t{1e6, inf, 1e6, inf};
    const double dt = 1e-5, u0 = 1e-6;
    for (auto mode : {BurgersTensionMode::None, BurgersTensionMode::Allowed}) {
        auto p = constants_params(n, t, 0.5);
        p.tension_mode = mode;
        auto s = BurgersModel::create(p, pair_geometry(1e-3, 1e-3));
        double overlap = u0;
        BurgersModel::update(s, kin(overlap, 0.0, 0.0), dt);  // f = 1 N
        for (int k = 0; k < 200; ++k) BurgersModel::update(s, kin(overlap, 0.0, 0.0), dt);  // relaxes to ~e^-2 N
        const double f_held = s.fn;
        EXPECT_NEAR(f_held, std::exp(-2.0), 1e-4);
        EXPECT_NEAR(s.normal.dashpot, u0 - f_held / 1e6, 1e-15);  // u = f/Km + u_mC
        // Pull back by 0.5 um in one step: the trial force is tensile.
        const auto cn = burgers_step_constants(n, dt);
        const BurgersBranchState before = s.normal;
        const double trial = burgers_trial_force(cn, n, before, -0.5e-6);
        ASSERT_LT(trial, 0.0);
        overlap -= 0.5e-6;
        auto f = BurgersModel::update(s, kin(overlap, -0.5e-6, 0.0), dt);
        if (mode == BurgersTensionMode::Allowed) {
            EXPECT_DOUBLE_EQ(f.fn, trial);
            EXPECT_EQ(s.normal_gap, 0.0);
            // Still active, and kept by the search, after the grains separate.
            f = BurgersModel::update(s, kin(-1e-6, -overlap - 1e-6, 0.0), dt);
            EXPECT_LT(f.fn, trial);
            EXPECT_TRUE(s.active);
            EXPECT_TRUE(BurgersModel::persists(s));
            continue;
        }
        // None: no force; the network unloaded to zero (dashpot flowed with the mean force f/2) and
        // the gap is the opening it could not follow: gap = du_network(0) - du.
        EXPECT_EQ(f.fn, 0.0);
        EXPECT_FALSE(BurgersModel::persists(s));
        const double gap = burgers_network_increment(cn, n, before, 0.0) + 0.5e-6;
        EXPECT_NEAR(s.normal_gap, gap, 1e-18);
        EXPECT_NEAR(s.normal.dashpot, before.dashpot + cn.maxwell_flow * f_held, 1e-18);
        // Held: the gap stays (no force, no flow); pushing back less than the gap: still no force.
        BurgersModel::update(s, kin(overlap, 0.0, 0.0), dt);
        EXPECT_NEAR(s.normal_gap, gap, 1e-18);
        overlap += 0.5 * gap;
        f = BurgersModel::update(s, kin(overlap, 0.5 * gap, 0.0), dt);
        EXPECT_EQ(f.fn, 0.0);
        EXPECT_NEAR(s.normal_gap, 0.5 * gap, 1e-18);
        // Closing the gap and 0.1 um more: the network is compressed by the excess only,
        // f = 0.1 um / C (from zero force, locked Kelvin): continuous re-contact.
        overlap += 0.5 * gap + 1e-7;
        f = BurgersModel::update(s, kin(overlap, 0.5 * gap + 1e-7, 0.0), dt);
        EXPECT_NEAR(f.fn, 1e-7 / cn.c, 1e-9 * f.fn);
        EXPECT_EQ(s.normal_gap, 0.0);
        // Separation (overlap <= 0) deactivates and resets; the stored energy is counted as dissipated.
        const double stored = BurgersModel::strain_energy(s, overlap), dissipated = BurgersModel::dissipated_energy(s);
        f = BurgersModel::update(s, kin(-1e-9, -overlap - 1e-9, 0.0), dt);
        EXPECT_EQ(f.fn, 0.0);
        EXPECT_FALSE(s.active);
        EXPECT_EQ(s.normal.force, 0.0);
        EXPECT_NEAR(BurgersModel::dissipated_energy(s), dissipated + stored, 1e-15 * (dissipated + stored));
    }
}

}  // namespace
}  // namespace creepdem
