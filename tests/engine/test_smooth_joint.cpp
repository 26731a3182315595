// The smooth-joint kernel alone (no World): geometry and stiffness per area, the relative displacement
// resolved on the JOINT normal and plane (not the centre line), Coulomb friction on the joint plane,
// dilation, no tension when unbonded, breakage when bonded, parameter reading. docs/models/smooth-joint.md.
// The kernel does the same few floating-point operations as the closed forms, but in a different order
// (it goes through the global frame and the centre-line frame and back), so comparisons allow 1e-12
// relative error: a few ulp of rounding per operation, far below any physical difference tested.
#include <cmath>
#include <initializer_list>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "engine/models/smooth_joint.hpp"
#include "io/table_reader.hpp"

namespace creepdem {
namespace {

using SJ = SmoothJointModel;
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kRel = 1e-12;

SJ::Params joint(double angle_deg) {
    SJ::Params p;
    p.normal_stiffness = 4e12;  // Pa/m
    p.shear_stiffness = 1e12;
    p.friction = 0.4;
    p.joint_angle_deg = angle_deg;
    return p;
}

ContactGeometry pair_geometry(double r1, double r2) { return {r1, r2, 1.0, 1.0, false, 0.0}; }

/// Kinematics of a step in which body 2's contact point moves by (ux, uy) relative to body 1, for a
/// centre line at angle beta (n = (cos beta, sin beta)) and the given centre-line overlap.
ContactKinematics moved(double beta_deg, double overlap, double ux, double uy) {
    const double nx = std::cos(beta_deg * kDeg), ny = std::sin(beta_deg * kDeg);
    const double un = ux * nx + uy * ny, us = -ux * ny + uy * nx;  // along n and t = (-ny, nx)
    return {.nx = nx, .ny = ny, .overlap = overlap, .vn = 0, .vs = 0, .dun = -un, .dus = us, .dtheta = 0};
}

struct Frame {
    double nx, ny, tx, ty;
};
Frame joint_frame(double angle_deg) {  // n_j = (-sin a, cos a); t_j = (-n_j.y, n_j.x), the engine's t of n
    const double a = angle_deg * kDeg;
    return {-std::sin(a), std::cos(a), -std::cos(a), -std::sin(a)};
}

void expect_rel(double actual, double expected, double scale) { EXPECT_NEAR(actual, expected, kRel * scale); }

TEST(SmoothJointModel, GeometryAndStiffnessPerAreaLikeTheParallelBond) {
    SJ::Params p = joint(30.0);
    p.radius_multiplier = 0.8;
    const double r1 = 0.3e-3, r2 = 0.5e-3;
    const auto s = SJ::create(p, pair_geometry(r1, r2));
    const double rb = 0.8 * r1, area = 2.0 * rb;  // R_bar = lambda min(R1, R2), A = 2 R_bar t (t = 1 m)
    EXPECT_DOUBLE_EQ(s.radius, rb);
    EXPECT_DOUBLE_EQ(s.area, area);
    EXPECT_DOUBLE_EQ(s.kn_area, 4e12 * area);
    EXPECT_DOUBLE_EQ(s.ks_area, 1e12 * area);
    EXPECT_DOUBLE_EQ(SJ::translational_stiffness(s), 5e12 * area);
    EXPECT_EQ(SJ::rotational_stiffness(s), 0.0);
    EXPECT_FALSE(s.bonded);
    // From a modulus: kn_bar = E*/(R1 + R2), ks_bar = kn_bar / kappa.
    SJ::Params m = p;
    m.normal_stiffness = m.shear_stiffness = 0.0;
    m.effective_modulus = 1.45e9;
    m.stiffness_ratio = 1.5;
    const auto e = SJ::create(m, pair_geometry(r1, r2));
    EXPECT_DOUBLE_EQ(e.kn_area, 1.45e9 / (r1 + r2) * area);
    EXPECT_DOUBLE_EQ(e.ks_area, 1.45e9 / (r1 + r2) / 1.5 * area);
}

// Closing the joint by delta along -n_j, with a centre line at 70 deg to the joint normal: the normal
// force is kn_bar A delta along n_j (not along the centre line), no shear on the joint plane.
TEST(SmoothJointModel, NormalStiffnessActsAlongTheJointNormal) {
    const double a = 25.0, beta = 45.0;  // joint plane at 25 deg, centre line at 45 deg (n . n_j = cos 70 deg)
    auto s = SJ::create(joint(a), pair_geometry(0.4e-3, 0.4e-3));
    const Frame f = joint_frame(a);
    const double delta = 2e-8;
    SJ::update(s, moved(beta, 0.0, 0.0, 0.0), 1.0);  // orients n_j, initial joint overlap 0
    const ContactForce out = SJ::update(s, moved(beta, delta, -delta * f.nx, -delta * f.ny), 1.0);
    const double fn = s.kn_area * delta;
    expect_rel(s.joint_fn, fn, fn);
    EXPECT_NEAR(s.joint_fs, 0.0, kRel * fn);
    // In the centre-line frame: F = fn n_j, so F . n = fn cos 70 deg and F . t = fn n_j . t.
    const double nx = std::cos(beta * kDeg), ny = std::sin(beta * kDeg);
    expect_rel(out.fn, fn * (f.nx * nx + f.ny * ny), fn);
    expect_rel(out.fs, fn * (-f.nx * ny + f.ny * nx), fn);
    EXPECT_EQ(out.moment, 0.0);
    EXPECT_DOUBLE_EQ(SJ::strain_energy(s, 0.0), fn * fn / (2.0 * s.kn_area));
}

// The joint normal is turned to point into body 2, whichever body the engine calls 1: the same
// physical closing gives the same compressive force when the centre line is reversed.
TEST(SmoothJointModel, JointNormalPointsIntoBodyTwo) {
    const double a = 25.0;
    const Frame f = joint_frame(a);
    const double delta = 1e-8;
    for (double beta : {45.0, 225.0}) {
        auto s = SJ::create(joint(a), pair_geometry(0.4e-3, 0.4e-3));
        SJ::update(s, moved(beta, 0.0, 0.0, 0.0), 1.0);
        const double sign = beta < 180.0 ? 1.0 : -1.0;  // n_j . n > 0 after orientation
        EXPECT_DOUBLE_EQ(s.jx, sign * f.nx);
        SJ::update(s, moved(beta, delta, -sign * delta * f.nx, -sign * delta * f.ny), 1.0);
        expect_rel(s.joint_fn, s.kn_area * delta, s.kn_area * delta);
    }
}

// Pre-compressed joint, then a shear displacement u along t_j below the friction limit: F_s = -ks_bar A u
// on the joint plane, the normal force unchanged; beyond the limit |F_s| = mu F_n.
TEST(SmoothJointModel, ShearStiffnessAndFrictionOnTheJointPlane) {
    const double a = -40.0, beta = 10.0;
    const Frame f = joint_frame(a);
    auto s = SJ::create(joint(a), pair_geometry(0.3e-3, 0.5e-3));
    SJ::update(s, moved(beta, 0.0, 0.0, 0.0), 1.0);
    const double delta = 5e-8;
    SJ::update(s, moved(beta, delta, -delta * f.nx, -delta * f.ny), 1.0);
    const double fn = s.kn_area * delta;
    const double u = 0.1 * 0.4 * fn / s.ks_area;  // 10 % of the slip displacement
    SJ::update(s, moved(beta, delta, u * f.tx, u * f.ty), 1.0);
    expect_rel(s.joint_fs, -s.ks_area * u, fn);
    expect_rel(s.joint_fn, fn, fn);
    // Far beyond the limit (20 x the slip displacement, in two steps): capped at mu F_n, opposing the slip.
    for (int k = 0; k < 2; ++k) SJ::update(s, moved(beta, delta, 10.0 * 0.4 * fn / s.ks_area * f.tx, 10.0 * 0.4 * fn / s.ks_area * f.ty), 1.0);
    expect_rel(s.joint_fs, -0.4 * fn, fn);
    expect_rel(s.joint_fn, fn, fn);  // no dilation
    EXPECT_GT(SJ::friction_energy(s), 0.0);
    // Sliding back: the force reverses through the elastic range.
    const double back = 0.4 * fn / s.ks_area;  // one slip displacement back: from -mu Fn to 0
    SJ::update(s, moved(beta, delta, -back * f.tx, -back * f.ty), 1.0);
    EXPECT_NEAR(s.joint_fs, 0.0, 1e-9 * fn);
}

// Dilation (PFC smoothjoint): a slip u_slip along the joint raises the normal force by kn_bar A u_slip tan psi.
TEST(SmoothJointModel, DilationRaisesTheNormalForceBySlipTimesTanPsi) {
    SJ::Params p = joint(0.0);
    p.dilation_angle_deg = 10.0;
    auto s = SJ::create(p, pair_geometry(0.4e-3, 0.4e-3));
    const double beta = 90.0;  // body 2 above body 1, joint horizontal: n = n_j = (0, 1), t_j = (-1, 0)
    SJ::update(s, moved(beta, 0.0, 0.0, 0.0), 1.0);
    const double delta = 4e-8;
    SJ::update(s, moved(beta, delta, 0.0, -delta), 1.0);
    const double fn = s.kn_area * delta;
    const double du = 3.0 * 0.4 * fn / s.ks_area;  // one step along t_j, 3 x the elastic limit
    SJ::update(s, moved(beta, delta, -du, 0.0), 1.0);
    const double slip = (s.ks_area * du - 0.4 * fn) / s.ks_area;
    const double fn_dilated = fn + s.kn_area * slip * std::tan(10.0 * kDeg);
    expect_rel(s.joint_fn, fn_dilated, fn);
    expect_rel(s.joint_fs, -0.4 * fn, fn);  // capped with the normal force before dilation
    expect_rel(s.overlap, delta + slip * std::tan(10.0 * kDeg), delta);
}

// Inside a trial step of the physical-time solver the unbonded joint is a return mapping from the
// joint committed when the step began: a path out past the cap and back gives the slip and dilation
// of its total increment only, equal to the one-increment result (the dilation test's closed form).
TEST(SmoothJointModel, TrialStepSlipAndDilationAreThoseOfTheTotalIncrement) {
    SJ::Params p = joint(0.0);
    p.dilation_angle_deg = 10.0;
    const double tan_psi = std::tan(10.0 * kDeg);
    auto committed = SJ::create(p, pair_geometry(0.4e-3, 0.4e-3));
    const double beta = 90.0;  // n = n_j = (0, 1), t_j = (-1, 0)
    SJ::update(committed, moved(beta, 0.0, 0.0, 0.0), 1.0);
    const double delta = 4e-8;
    SJ::update(committed, moved(beta, delta, 0.0, -delta), 1.0);
    const double fn = committed.kn_area * delta;
    const double unit = 0.4 * fn / committed.ks_area;  // the elastic range of the shear displacement
    auto trial = [&](std::initializer_list<double> steps_along_tj) {
        auto s = committed;
        SJ::begin_creep_step(s, 5.0);
        for (double u : steps_along_tj) {
            ContactKinematics k = moved(beta, delta, -u, 0.0);  // +u along t_j
            k.trial = TrialStep::ReturnMapping;
            SJ::update(s, k, 1.0);
        }
        return s;
    };
    // 3 elastic ranges in total, reached directly or by going out to 8 and coming back by 5.
    const auto direct = trial({3.0 * unit});
    const auto detour = trial({4.0 * unit, 4.0 * unit, -2.5 * unit, -2.5 * unit});
    const double slip = 2.0 * unit;  // 3 ranges minus the elastic one
    for (const auto* s : {&direct, &detour}) {
        expect_rel(s->joint_fs, -0.4 * fn, fn);
        expect_rel(s->joint_fn, fn + s->kn_area * slip * tan_psi, fn);
        expect_rel(s->overlap, delta + slip * tan_psi, delta);
    }
    // Ended, the step books its slip once, as the incremental law books one increment from the committed
    // joint to the same end: the mean of the start and end shear forces (0 and mu F_n) times the slip,
    // minus the energy the dilation stores.
    auto ended = detour;
    SJ::end_creep_step(ended);
    const double fn_dilated = fn + ended.kn_area * slip * tan_psi;
    const double work = 0.5 * 0.4 * fn * slip - (fn_dilated * fn_dilated - fn * fn) / (2.0 * ended.kn_area);
    auto one_increment = committed;
    SJ::update(one_increment, moved(beta, delta, -3.0 * unit, 0.0), 1.0);
    EXPECT_NEAR(ended.slip_energy - committed.slip_energy, work, 1e-9 * std::abs(work));
    EXPECT_NEAR(ended.slip_energy, one_increment.slip_energy, 1e-9 * std::abs(work));
    // The incremental law on the detour slips on the way out and dilates by that slip (8 - 1 ranges).
    auto incremental = committed;
    for (double u : {4.0 * unit, 4.0 * unit, -2.5 * unit, -2.5 * unit}) SJ::update(incremental, moved(beta, delta, -u, 0.0), 1.0);
    EXPECT_GT(incremental.overlap - detour.overlap, 4.0 * unit * tan_psi);
}

TEST(SmoothJointModel, UnbondedJointCarriesNoTension) {
    auto s = SJ::create(joint(0.0), pair_geometry(0.4e-3, 0.4e-3));
    SJ::update(s, moved(90.0, 0.0, 0.0, 0.0), 1.0);
    const ContactForce out = SJ::update(s, moved(90.0, -1e-8, 3e-9, 1e-8), 1.0);  // opening along n_j
    EXPECT_EQ(s.joint_fn, 0.0);
    EXPECT_EQ(s.joint_fs, 0.0);
    EXPECT_EQ(out.fn, 0.0);
    EXPECT_EQ(out.fs, 0.0);
    EXPECT_LT(s.overlap, 0.0);
    EXPECT_FALSE(SJ::persists(s));  // open: deleted once the grains leave the search range
}

// Bonded joint: tension until sigma = kn_bar g >= sigma_c, then a tension crack and no force.
TEST(SmoothJointModel, BondedJointBreaksInTensionAtItsStrength) {
    SJ::Params p = joint(0.0);
    p.tensile_strength = 5e6;
    p.cohesion = 10e6;
    auto s = SJ::create_bonded(p, pair_geometry(0.4e-3, 0.4e-3), 1, 2);
    ASSERT_TRUE(s.bonded);
    EXPECT_TRUE(SJ::persists(s));
    SJ::update(s, moved(90.0, 0.0, 0.0, 0.0), 1.0);
    const double per_step = 0.01 * 5e6 / 4e12;  // opening per step: 1 % of sigma_c / kn_bar = 1.25e-6 m
    int k = 0;
    for (; k < 200 && s.bonded; ++k) SJ::update(s, moved(90.0, 0.0, 0.0, per_step), 1.0);
    // sigma_c / kn_bar = 1.25e-6 m of opening at 1.25e-8 m per step: breaks at the 100th step (+-1 for rounding).
    EXPECT_NEAR(k, 100, 1);
    ASSERT_TRUE(SJ::crack_pending(s));
    const CrackReport r = SJ::take_crack(s);
    EXPECT_EQ(r.type, CrackType::Tension);
    EXPECT_GE(r.stress, 5e6);
    EXPECT_LT(r.stress, 5e6 * 1.02);  // overshoot by less than two steps' increment
    EXPECT_DOUBLE_EQ(r.length, 2.0 * s.radius);
    EXPECT_EQ(s.joint_fn, 0.0);
    EXPECT_GT(SJ::fracture_energy(s), 0.0);
}

TEST(SmoothJointModel, FailureRatioReachesOneAtTheBreakingStepAndForceBreakKeepsTheEnergyBalance) {
    // The physical-time creep solver locates bonded joints' failures like the parallel bond's: with
    // failure suspended the ratio must reach 1 at exactly the step at which update() breaks the joint.
    SJ::Params p = joint(0.0);
    p.tensile_strength = 5e6;
    p.cohesion = 10e6;
    auto live = SJ::create_bonded(p, pair_geometry(0.4e-3, 0.4e-3), 1, 2);
    SJ::update(live, moved(90.0, 0.0, 0.0, 0.0), 1.0);
    auto held = live;
    const double per_step = 5e6 / (4e12 * 100.5);  // breaks in the 101st step, away from a rounding tie
    int breaks_at = -1;
    for (int n = 1; n <= 200 && breaks_at < 0; ++n) {
        SJ::update(live, moved(90.0, 0.0, 0.0, per_step), 1.0);
        if (!live.bonded) breaks_at = n;
    }
    ASSERT_EQ(breaks_at, 101);
    ContactKinematics suspended = moved(90.0, 0.0, 0.0, per_step);
    suspended.bonds_may_break = false;
    int reaches_one = -1;
    for (int n = 1; n <= 200 && reaches_one < 0; ++n) {
        SJ::update(held, suspended, 1.0);
        if (SJ::failure_ratio(held) >= 1.0) reaches_one = n;
    }
    EXPECT_EQ(reaches_one, breaks_at);
    EXPECT_TRUE(held.bonded);
    EXPECT_NEAR(SJ::failure_ratio(held), 101.0 / 100.5, 1e-12);  // sigma/sigma_c, no shear
    // A forced break in tension: the open joint keeps nothing, so all its strain energy is fracture energy.
    const double stored = SJ::strain_energy(held, 0.0);
    SJ::force_break(held);
    EXPECT_FALSE(held.bonded);
    ASSERT_TRUE(SJ::crack_pending(held));
    const CrackReport r = SJ::take_crack(held);
    EXPECT_EQ(r.type, CrackType::Tension);
    EXPECT_DOUBLE_EQ(r.strength, p.tensile_strength);
    EXPECT_EQ(held.joint_fn, 0.0);
    EXPECT_DOUBLE_EQ(SJ::fracture_energy(held), stored);
    EXPECT_EQ(SJ::failure_ratio(held), -std::numeric_limits<double>::infinity());
}

TEST(SmoothJointModel, ReadsItsKeysAndRejectsInconsistentOnes) {
    auto read = [](const std::string& text) {
        const toml::table t = parse_toml(text, "j.toml");
        TableReader r(t, "j.toml", "contacts.joint");
        SJ::Params p = SJ::read(r);
        r.finish();
        return p;
    };
    const SJ::Params p = read("normal_stiffness = 2e12\nshear_stiffness = 1e12\nfriction = 0.3\ndilation_angle_deg = 5\n");
    EXPECT_EQ(p.normal_stiffness, 2e12);
    EXPECT_EQ(p.shear_stiffness, 1e12);
    EXPECT_EQ(p.friction, 0.3);
    EXPECT_EQ(p.dilation_angle_deg, 5.0);
    EXPECT_EQ(p.tensile_strength, 0.0);
    EXPECT_THROW(read("normal_stiffness = 2e12\nfriction = 0.3\n"), InputError);                 // no shear stiffness
    EXPECT_THROW(read("effective_modulus = 1e9\n"), InputError);                                   // no friction
    EXPECT_THROW(read("effective_modulus = 1e9\nfriction = 0.3\ntensile_strength = 1e6\n"), InputError);  // no cohesion
    EXPECT_THROW(read("effective_modulus = 1e9\nfriction = 0.3\ndilation_angle_deg = 90\n"), InputError);
    EXPECT_THROW(read("effective_modulus = 1e9\nfriction = 0.3\nfrction = 0.3\n"), InputError);   // typo
}

}  // namespace
}  // namespace creepdem
