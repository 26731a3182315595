// The linear contact kernel alone: stiffness from the deformability method, Coulomb cap, opening.
#include <gtest/gtest.h>

#include <initializer_list>

#include "engine/models/linear.hpp"

namespace creepdem {
namespace {

ContactGeometry pair_geometry(double r1, double r2) { return {r1, r2, 1.0, 1.0, false, 0.0}; }

TEST(LinearModel, DeformabilityMethodGivesPfcStiffness) {
    LinearModel::Params p;
    p.effective_modulus = 1.0e9;
    p.stiffness_ratio = 2.5;
    // Ball-ball: kn = A E*/L, A = 2 min(R1,R2) t, L = R1 + R2 (PFC linear model, deformability method).
    const auto s = LinearModel::create(p, pair_geometry(0.3e-3, 0.5e-3));
    EXPECT_DOUBLE_EQ(s.kn, 2.0 * 0.3e-3 * 1.0 * 1.0e9 / 0.8e-3);
    EXPECT_DOUBLE_EQ(s.ks, s.kn / 2.5);
    // Ball-wall: r = L = R (so kn = 2 t E*, independent of the radius).
    const auto w = LinearModel::create(p, {kInfiniteRadius, 0.4e-3, 1.0, 1.0, true, 0.0});
    EXPECT_DOUBLE_EQ(w.kn, 2.0 * 1.0e9);
}

TEST(LinearModel, ShearForceIsCappedByFrictionAndSlipEnergyIsCounted) {
    LinearModel::Params p;
    p.normal_stiffness = 1.0e6;
    p.shear_stiffness = 5.0e5;
    p.friction = 0.4;
    auto s = LinearModel::create(p, pair_geometry(1e-3, 1e-3));
    LinearModel::Cold c;
    ContactKinematics k{.nx = 1, .ny = 0, .overlap = 1e-6, .vn = 0, .vs = 0, .dun = 0, .dus = 0, .dtheta = 0};  // overlap 1 um -> Fn = 1 N, cap 0.4 N
    k.dus = 0.5e-6;                                   // elastic: Fs = -0.25 N
    auto f = LinearModel::update(s, c, k, 1.0);
    EXPECT_DOUBLE_EQ(f.fn, 1.0);
    EXPECT_DOUBLE_EQ(f.fs, -0.25);
    EXPECT_EQ(c.slip_energy, 0.0);
    k.dus = 1.0e-6;                                   // trial -0.75 N -> capped at -0.4 N
    f = LinearModel::update(s, c, k, 1.0);
    EXPECT_DOUBLE_EQ(f.fs, -0.4);
    // Elastic part of the increment: (0.4 - 0.25)/ks = 0.3 um; slip 0.7 um at mean force 0.325 N.
    EXPECT_NEAR(c.slip_energy, 0.325 * 0.7e-6, 1e-18);
}

// Inside a trial step of the physical-time solver the shear force is a return mapping from the force
// committed when the step began: Fs = clamp(Fs0 - ks sum(dus), +-mu Fn), whatever the pseudo-path.
// A path that overshoots the cap and comes back is where the incremental law remembers the path.
TEST(LinearModel, TrialStepShearForceIsAFunctionOfTheTotalIncrementOnly) {
    LinearModel::Params p;
    p.normal_stiffness = 1.0e6;
    p.shear_stiffness = 5.0e5;
    p.friction = 0.4;
    ContactKinematics k{.nx = 1, .ny = 0, .overlap = 1e-6, .vn = 0, .vs = 0, .dun = 0, .dus = 0, .dtheta = 0};  // Fn = 1 N, cap 0.4 N
    struct Contact {
        LinearModel::State s;
        LinearModel::Cold c;
        double fs() const { return s.fs; }
    };
    Contact committed{LinearModel::create(p, pair_geometry(1e-3, 1e-3)), {}};
    k.dus = 0.4e-6;  // committed state: Fs0 = -0.2 N (elastic)
    LinearModel::update(committed.s, committed.c, k, 1.0);
    ASSERT_DOUBLE_EQ(committed.fs(), -0.2);
    // Path A: out to +2 um (trial -1.2 N, far past the cap) and back by 1.5 um: total +0.5 um.
    // Path B: straight to +0.5 um. Closed form for both: clamp(-0.2 - 5e5 * 0.5e-6) = -0.45 -> -0.4 N.
    // Path C: out to +2 um and back by 2.2 um: total -0.2 um, Fs = -0.2 + 0.1 = -0.1 N (no slip).
    auto run = [&](std::initializer_list<double> increments, bool trial) {
        Contact x = committed;
        k.trial = trial ? TrialStep::ReturnMapping : TrialStep::None;
        if (trial) LinearModel::begin_creep_step(x.s, x.c, 10.0);
        for (double d : increments) {
            k.dus = d;
            LinearModel::update(x.s, x.c, k, 1.0);
        }
        return x;
    };
    const auto a = run({1.0e-6, 1.0e-6, -0.75e-6, -0.75e-6}, true);
    const auto b = run({0.5e-6}, true);
    const auto c = run({1.0e-6, 1.0e-6, -1.1e-6, -1.1e-6}, true);
    EXPECT_NEAR(a.fs(), -0.4, 1e-15);
    EXPECT_NEAR(b.fs(), -0.4, 1e-15);
    EXPECT_NEAR(c.fs(), -0.1, 1e-15);
    // The incremental law on path A slips at the cap on the way out and unloads elastically from it:
    // -0.4 + 5e5 * 1.5e-6 = +0.35 N, 0.75 N away from the return mapping's answer.
    const auto a_incremental = run({1.0e-6, 1.0e-6, -0.75e-6, -0.75e-6}, false);
    EXPECT_NEAR(a_incremental.fs(), 0.35, 1e-15);
    // The trial books no slip while it runs; end_creep_step books the step's: elastic part
    // (Fs0 - Fs)/ks = 0.4 um of 0.5 um, slip 0.1 um at the mean force 0.3 N.
    EXPECT_EQ(a.c.slip_energy, committed.c.slip_energy);
    auto ended = a;
    LinearModel::end_creep_step(ended.s, ended.c);
    EXPECT_NEAR(ended.c.slip_energy - committed.c.slip_energy, 0.3 * 0.1e-6, 1e-21);
    EXPECT_EQ(ended.fs(), a.fs());  // the converged trial is the committed state
    auto ended_c = c;
    LinearModel::end_creep_step(ended_c.s, ended_c.c);
    EXPECT_NEAR(ended_c.c.slip_energy, committed.c.slip_energy, 1e-21);  // no slip on path C
}

TEST(LinearModel, NoTensionAndShearResetWhenOpen) {
    LinearModel::Params p;
    p.normal_stiffness = 1.0e6;
    p.shear_stiffness = 1.0e6;
    auto s = LinearModel::create(p, pair_geometry(1e-3, 1e-3));
    LinearModel::Cold c;
    ContactKinematics k{.nx = 1, .ny = 0, .overlap = 1e-6, .vn = 0, .vs = 0, .dun = 0, .dus = 1e-7, .dtheta = 0};
    LinearModel::update(s, c, k, 1.0);
    EXPECT_NE(s.fs, 0.0);
    k.overlap = -1e-9;  // separated
    const auto f = LinearModel::update(s, c, k, 1.0);
    EXPECT_EQ(f.fn, 0.0);
    EXPECT_EQ(f.fs, 0.0);
    EXPECT_EQ(s.fs, 0.0);
}

TEST(LinearModel, ValidationNamesTheProblem) {
    LinearModel::Params p;  // neither stiffness nor modulus
    EXPECT_NE(validate(p).find("effective_modulus"), std::string::npos);
    p.effective_modulus = 1e9;
    EXPECT_EQ(validate(p), "");
    p.normal_damping_ratio = 1.0;
    EXPECT_NE(validate(p).find("normal_damping_ratio"), std::string::npos);
    p.normal_damping_ratio = 0.0;
    p.friction = -0.1;
    EXPECT_NE(validate(p).find("friction"), std::string::npos);
}

}  // namespace
}  // namespace creepdem
