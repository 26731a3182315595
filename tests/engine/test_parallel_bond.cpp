// The parallel-bond kernel alone (no World): geometry and stiffness, increment signs, the three
// failure modes at their closed-form step, behaviour after breakage, strength draws, parameter reading.
// docs/models/parallel-bond.md. Unless stated, comparisons are exact up to a few ulp (EXPECT_DOUBLE_EQ
// = 4 ulp), because the kernel does the same few floating-point operations as the closed form.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "engine/models/parallel_bond.hpp"
#include "table7_bond.hpp"
#include "io/table_reader.hpp"

namespace creepdem {
namespace {

using PB = ParallelBondModel;

ContactGeometry pair_geometry(double r1, double r2) { return {r1, r2, 1.0, 1.0, false, 0.0}; }

PB::Params table7() { return test::table7_bond(); }

// One bonded contact as a table row holds it: the hot State and its Cold part (cold_state.hpp), with
// the kernel's calls that take both.
struct Bond : PB::State {
    PB::Cold cold{};
};
Bond bonded(const PB::Params& p, const ContactGeometry& g, std::uint32_t id1, std::uint32_t id2) {
    return {PB::create_bonded(p, g, id1, id2), {}};
}
ContactForce update(Bond& b, const ContactKinematics& k, double dt) { return PB::update(b, b.cold, k, dt); }
CrackReport take_crack(Bond& b) { return PB::take_crack(b, b.cold); }
void force_break(Bond& b) { PB::force_break(b, b.cold); }
double fracture_energy(const Bond& b) { return PB::fracture_energy(b, b.cold); }
double dissipated_energy(const Bond& b) { return PB::dissipated_energy(b, b.cold); }

ContactKinematics kin(double overlap, double dun, double dus, double dtheta) {
    return {.nx = 1, .ny = 0, .overlap = overlap, .vn = 0, .vs = 0, .dun = dun, .dus = dus, .dtheta = dtheta};
}

TEST(ParallelBondModel, GeometryAndStiffnessFollowPotyondyCundall) {
    PB::Params p = table7();
    p.radius_multiplier = 0.8;
    const double r1 = 0.3e-3, r2 = 0.5e-3;
    const auto s = bonded(p, pair_geometry(r1, r2), 1, 2);
    const double rb = 0.8 * r1, area = 2.0 * rb, inertia = 2.0 / 3.0 * rb * rb * rb;  // t = 1
    const double kn_bar = 1.45e9 / (r1 + r2), ks_bar = kn_bar / 2.0;                  // E_bar = kn_bar (R1 + R2)
    EXPECT_DOUBLE_EQ(s.radius, rb);
    EXPECT_DOUBLE_EQ(s.area, area);
    EXPECT_DOUBLE_EQ(s.inertia, inertia);
    EXPECT_DOUBLE_EQ(s.kn_area, kn_bar * area);
    EXPECT_DOUBLE_EQ(s.ks_area, ks_bar * area);
    EXPECT_DOUBLE_EQ(s.kn_inertia, kn_bar * inertia);
    EXPECT_TRUE(s.bonded);
    EXPECT_TRUE(PB::persists(s));
    // Timestep stiffnesses: kn + ks + (kn_bar + ks_bar) A and kn_bar I while bonded.
    EXPECT_DOUBLE_EQ(PB::translational_stiffness(s), s.linear.kn + s.linear.ks + (kn_bar + ks_bar) * area);
    EXPECT_DOUBLE_EQ(PB::rotational_stiffness(s), kn_bar * inertia);
    // Direct stiffnesses per area.
    p.bond_effective_modulus = 0.0;
    p.bond_normal_stiffness = 4e12;
    p.bond_shear_stiffness = 1e12;
    const auto d = PB::create(p, pair_geometry(r1, r2));
    EXPECT_DOUBLE_EQ(d.kn_area, 4e12 * area);
    EXPECT_DOUBLE_EQ(d.ks_area, 1e12 * area);
    // A contact made by the search is unbonded: linear behaviour, does not persist.
    EXPECT_FALSE(d.bonded);
    EXPECT_FALSE(PB::persists(d));
    EXPECT_DOUBLE_EQ(PB::translational_stiffness(d), d.linear.kn + d.linear.ks);
    EXPECT_EQ(PB::rotational_stiffness(d), 0.0);
}

TEST(ParallelBondModel, IncrementSignsMatchTheEngineConvention) {
    PB::Params p = table7();
    p.tensile_strength = p.cohesion = std::numeric_limits<double>::infinity();
    auto s = bonded(p, pair_geometry(0.4e-3, 0.4e-3), 1, 2);
    // Closing by dun > 0 (no overlap yet: the linear part is off): compressive bond force, fn > 0.
    auto f = update(s, kin(-1e-6, 1e-9, 0.0, 0.0), 1.0);
    EXPECT_DOUBLE_EQ(f.fn, s.kn_area * 1e-9);
    EXPECT_DOUBLE_EQ(s.bond_fn, s.kn_area * 1e-9);
    // Shear of body 2 along +t: the force on body 2 points along -t.
    f = update(s, kin(-1e-6, 0.0, 2e-9, 0.0), 1.0);
    EXPECT_DOUBLE_EQ(f.fs, -s.ks_area * 2e-9);
    // Body 2 turned counter-clockwise relative to body 1: clockwise (negative) moment on body 2.
    f = update(s, kin(-1e-6, 0.0, 0.0, 3e-6), 1.0);
    EXPECT_DOUBLE_EQ(f.moment, -s.kn_inertia * 3e-6);
    EXPECT_DOUBLE_EQ(f.fn, s.kn_area * 1e-9);  // earlier increments are kept
    EXPECT_DOUBLE_EQ(f.fs, -s.ks_area * 2e-9);
    // With overlap the linear part adds kn overlap in parallel.
    const double overlap = 1e-7;
    f = update(s, kin(overlap, 0.0, 0.0, 0.0), 1.0);
    EXPECT_DOUBLE_EQ(f.fn, s.linear.kn * overlap + s.kn_area * 1e-9);
    // Strain energy: F^2/(2 kn_bar A) + Fs^2/(2 ks_bar A) + M^2/(2 kn_bar I), plus the linear part.
    const double e_bond = s.bond_fn * s.bond_fn / (2 * s.kn_area) + s.bond_fs * s.bond_fs / (2 * s.ks_area) +
                          s.bond_moment * s.bond_moment / (2 * s.kn_inertia);
    EXPECT_DOUBLE_EQ(PB::bond_strain_energy(s), e_bond);
    EXPECT_DOUBLE_EQ(PB::strain_energy(s, overlap), e_bond + LinearModel::strain_energy(s.linear, overlap));
}

// Steps at a constant increment until the bond breaks; returns the 1-based step of the break.
template <class Kin>
int steps_to_break(Bond& s, Kin k, int max_steps) {
    for (int n = 1; n <= max_steps; ++n) {
        update(s, k, 1.0);
        if (!s.bonded) return n;
    }
    return -1;
}

TEST(ParallelBondModel, TensionBreaksAtTheFirstStepWithSigmaAtLeastSigmaC) {
    PB::Params p = table7();
    p.cohesion = 40e6;  // apex c/tan(phi) = 69 MPa > sigma_c: see the Mohr-Coulomb apex test below
    auto s = bonded(p, pair_geometry(0.4e-3, 0.4e-3), 1, 2);
    // Opening by delta per step: sigma_n = n kn_bar delta. Choose delta so that sigma_c is reached at
    // n = 400.5 (half a step from any integer, so accumulated rounding cannot move the break).
    const double kn_bar = s.kn_area / s.area;
    const double delta = p.tensile_strength / (kn_bar * 400.5);
    EXPECT_EQ(steps_to_break(s, kin(-1e-6, -delta, 0.0, 0.0), 1000), 401);
    ASSERT_TRUE(PB::crack_pending(s));
    const CrackReport r = take_crack(s);
    EXPECT_FALSE(PB::crack_pending(s));
    EXPECT_EQ(r.type, CrackType::Tension);
    EXPECT_DOUBLE_EQ(r.strength, 30e6);
    EXPECT_NEAR(r.stress, 401 * kn_bar * delta, 1e-9 * 30e6);  // sum of 401 equal increments
    EXPECT_GE(r.stress, 30e6);
    EXPECT_LT(r.stress - 30e6, kn_bar * delta);  // less than one step's increment above
    EXPECT_DOUBLE_EQ(r.length, 2.0 * 0.4e-3);
    // The bond is gone in the same step, with its energy booked as fracture energy.
    EXPECT_EQ(s.bond_fn, 0.0);
    EXPECT_EQ(PB::normal_force(s), 0.0);
    EXPECT_NEAR(fracture_energy(s), std::pow(r.stress * s.area, 2) / (2 * s.kn_area), 1e-9 * fracture_energy(s));
    EXPECT_DOUBLE_EQ(dissipated_energy(s), fracture_energy(s));
}

TEST(ParallelBondModel, ShearBreaksWhenTauReachesCohesionPlusSigmaNTanPhi) {
    const PB::Params p = table7();
    auto s = bonded(p, pair_geometry(0.4e-3, 0.4e-3), 1, 2);
    const double kn_bar = s.kn_area / s.area, ks_bar = s.ks_area / s.area;
    // Compress the bond to sigma_n = 5 MPa (no overlap, so the linear part is off), then shear.
    const double sigma_n = 5e6;
    update(s, kin(-1e-6, sigma_n / kn_bar, 0.0, 0.0), 1.0);
    ASSERT_DOUBLE_EQ(s.bond_fn / s.area, sigma_n);
    const double tau_c = 11e6 + sigma_n * std::tan(30.0 * std::numbers::pi / 180.0);  // 13.887 MPa
    const double dus = tau_c / (ks_bar * 300.5);
    EXPECT_EQ(steps_to_break(s, kin(-1e-6, 0.0, dus, 0.0), 1000), 301);
    const CrackReport r = take_crack(s);
    EXPECT_EQ(r.type, CrackType::Shear);
    EXPECT_NEAR(r.strength, tau_c, 1e-12 * tau_c);
    EXPECT_GE(r.stress, r.strength);
    EXPECT_LT(r.stress - r.strength, ks_bar * dus);
    // Compression raises the shear strength: the same bond without normal stress breaks sooner.
    auto u = bonded(p, pair_geometry(0.4e-3, 0.4e-3), 1, 2);
    EXPECT_EQ(steps_to_break(u, kin(-1e-6, 0.0, dus, 0.0), 1000),
              static_cast<int>(std::ceil(11e6 / (ks_bar * dus))));
    // Tension lowers it: sigma_n = -5 MPa gives c - 5 MPa tan(phi).
    auto w = bonded(p, pair_geometry(0.4e-3, 0.4e-3), 1, 2);
    update(w, kin(-1e-6, -sigma_n / kn_bar, 0.0, 0.0), 1.0);
    steps_to_break(w, kin(-1e-6, 0.0, dus, 0.0), 1000);
    EXPECT_NEAR(take_crack(w).strength, 11e6 - sigma_n * std::tan(std::numbers::pi / 6), 1e-12 * 11e6);
}

TEST(ParallelBondModel, BendingBreaksInTensionWhenBetaMRbarOverIReachesSigmaC) {
    PB::Params p = table7();
    p.moment_contribution = 0.5;
    p.cohesion = std::numeric_limits<double>::infinity();
    auto s = bonded(p, pair_geometry(0.4e-3, 0.4e-3), 1, 2);
    const double kn_bar = s.kn_area / s.area;
    // sigma = beta |M| R_bar / I with M = n kn_bar I dtheta: sigma = n beta kn_bar R_bar dtheta.
    const double dtheta = p.tensile_strength / (0.5 * kn_bar * s.radius * 200.5);
    EXPECT_EQ(steps_to_break(s, kin(-1e-6, 0.0, 0.0, -dtheta), 1000), 201);  // sign of M irrelevant
    const CrackReport r = take_crack(s);
    EXPECT_EQ(r.type, CrackType::Tension);
    EXPECT_LT(r.stress - 30e6, 0.5 * kn_bar * s.radius * dtheta);
    EXPECT_EQ(s.bond_moment, 0.0);
    // Bending and tension add: a bond pre-stretched to sigma_c/2 breaks at half the rotation.
    auto t = bonded(p, pair_geometry(0.4e-3, 0.4e-3), 1, 2);
    update(t, kin(-1e-6, -0.5 * p.tensile_strength / kn_bar, 0.0, 0.0), 1.0);
    EXPECT_EQ(steps_to_break(t, kin(-1e-6, 0.0, 0.0, dtheta), 1000), 101);  // 200.5/2 = 100.25
}

TEST(ParallelBondModel, FailureRatioReachesOneAtTheBreakingStepAndForceBreakLogsTheNearerMode) {
    // The physical-time creep solver suspends failure in trial steps and locates breaks on
    // failure_ratio: it must reach 1 at exactly the step at which update() breaks the bond.
    PB::Params p = table7();
    p.cohesion = 40e6;
    auto live = bonded(p, pair_geometry(0.4e-3, 0.4e-3), 1, 2);
    auto held = live;
    const double delta = p.tensile_strength / ((live.kn_area / live.area) * 400.5);
    const int breaks_at = steps_to_break(live, kin(-1e-6, -delta, 0.0, 0.0), 1000);
    ASSERT_EQ(breaks_at, 401);
    ContactKinematics suspended = kin(-1e-6, -delta, 0.0, 0.0);
    suspended.bonds_may_break = false;
    int reaches_one = -1;
    for (int n = 1; n <= 1000 && reaches_one < 0; ++n) {
        update(held, suspended, 1.0);
        if (PB::failure_ratio(held) >= 1.0) reaches_one = n;
    }
    EXPECT_EQ(reaches_one, breaks_at);
    EXPECT_TRUE(held.bonded);  // suspended: still carrying its (over-strength) force
    EXPECT_FALSE(PB::crack_pending(held));
    // ratio = sigma/sigma_c in pure tension (the shear ratio is 0 here).
    EXPECT_NEAR(PB::failure_ratio(held), 401.0 / 400.5, 1e-12);
    force_break(held);
    EXPECT_FALSE(held.bonded);
    ASSERT_TRUE(PB::crack_pending(held));
    const CrackReport r = take_crack(held);
    EXPECT_EQ(r.type, CrackType::Tension);
    EXPECT_DOUBLE_EQ(r.strength, p.tensile_strength);
    EXPECT_EQ(held.bond_fn, 0.0);
    EXPECT_EQ(PB::normal_force(held), held.linear.fn);
    EXPECT_EQ(PB::failure_ratio(held), -std::numeric_limits<double>::infinity());
    // In shear at zero normal stress the ratio is tau/c, and force_break logs a shear crack.
    auto sh = bonded(table7(), pair_geometry(0.4e-3, 0.4e-3), 1, 2);
    ContactKinematics shear = kin(-1e-6, 0.0, 0.9 * 11e6 / (sh.ks_area / sh.area), 0.0);
    shear.bonds_may_break = false;
    update(sh, shear, 1.0);
    EXPECT_NEAR(PB::failure_ratio(sh), 0.9, 1e-12);
    force_break(sh);
    EXPECT_EQ(take_crack(sh).type, CrackType::Shear);
}

TEST(ParallelBondModel, MohrCoulombApexBelowTheTensileStrengthGivesShearCracksInPullOut) {
    // docs/theory/contact-models.md §3 taken literally: tau_c = c + sigma_n tan(phi) falls to 0 at the apex
    // sigma_n = -c/tan(phi). With Table 7 (c = 11 MPa, phi = 30 deg) that is 19.05 MPa < sigma_c =
    // 30 MPa, so a bond pulled straight apart (tau = 0) breaks in shear at 19.05 MPa, not in tension.
    const PB::Params p = table7();
    auto s = bonded(p, pair_geometry(0.4e-3, 0.4e-3), 1, 2);
    const double kn_bar = s.kn_area / s.area;
    const double apex = 11e6 / std::tan(std::numbers::pi / 6);
    const double delta = apex / (kn_bar * 100.5);
    EXPECT_EQ(steps_to_break(s, kin(-1e-6, -delta, 0.0, 0.0), 1000), 101);
    const CrackReport r = take_crack(s);
    EXPECT_EQ(r.type, CrackType::Shear);
    EXPECT_EQ(r.stress, 0.0);
    EXPECT_LE(r.strength, 0.0);
    EXPECT_GT(r.strength, -kn_bar * delta * std::tan(std::numbers::pi / 6));  // within one step of the apex
    EXPECT_GT(r.normal_stress, apex);  // a shear crack under tension: the second classification tells
}

TEST(ParallelBondModel, EachShearStrengthLawMeetsItsClosedFormUnderCompressionAndTension) {
    // bond_failure.hpp ShearStrengthLaw: a bond pre-loaded to an average normal stress sigma_n
    // (compression > 0) in one step, then sheared in equal steps, breaks in shear at
    //     pfc             tau_c = c + sigma_n tan(phi)
    //     tension_cutoff  tau_c = c + max(sigma_n, 0) tan(phi)
    //     as_printed      tau_c = c - sigma_n tan(phi)
    // at +-5 MPa (below sigma_c = 30 MPa and the PFC apex 19 MPa, so tension never breaks it first).
    // The crack carries the normal stress it broke under, tension > 0.
    const double tan_phi = std::tan(std::numbers::pi / 6), c = 11e6;
    struct Case {
        ShearStrengthLaw law;
        double sigma_n, tau_c;
    };
    for (const Case& k : {Case{ShearStrengthLaw::Pfc, 5e6, c + 5e6 * tan_phi},
                          Case{ShearStrengthLaw::Pfc, -5e6, c - 5e6 * tan_phi},
                          Case{ShearStrengthLaw::TensionCutoff, 5e6, c + 5e6 * tan_phi},
                          Case{ShearStrengthLaw::TensionCutoff, -5e6, c},
                          Case{ShearStrengthLaw::AsPrinted, 5e6, c - 5e6 * tan_phi},
                          Case{ShearStrengthLaw::AsPrinted, -5e6, c + 5e6 * tan_phi}}) {
        SCOPED_TRACE(fmt::format("{} at sigma_n = {} MPa", to_string(k.law), k.sigma_n / 1e6));
        PB::Params p = table7();
        p.shear_strength_law = k.law;
        auto s = bonded(p, pair_geometry(0.4e-3, 0.4e-3), 1, 2);
        const double kn_bar = s.kn_area / s.area, ks_bar = s.ks_area / s.area;
        update(s, kin(k.sigma_n > 0 ? 1e-6 : -1e-6, k.sigma_n / kn_bar, 0.0, 0.0), 1.0);
        ASSERT_TRUE(s.bonded);
        EXPECT_NEAR(s.bond_fn / s.area, k.sigma_n, 1e-9 * std::abs(k.sigma_n));
        const double dus = k.tau_c / (ks_bar * 200.5);  // tau_c reached in the 201st shear step
        int n = 1;
        for (; n <= 400 && s.bonded; ++n) update(s, kin(k.sigma_n > 0 ? 1e-6 : -1e-6, 0.0, dus, 0.0), 1.0);
        EXPECT_EQ(n - 1, 201);
        const CrackReport r = take_crack(s);
        EXPECT_EQ(r.type, CrackType::Shear);
        EXPECT_NEAR(r.strength, k.tau_c, 1e-9 * k.tau_c);
        EXPECT_NEAR(r.normal_stress, -k.sigma_n, 1e-9 * std::abs(k.sigma_n));
    }
}

TEST(ParallelBondModel, UnderTheTensionCutoffABondPulledApartBreaksInTensionAtSigmaC) {
    // The pull-out of the apex test below, with tension no longer lowering the shear strength: the bond
    // holds past 19 MPa and breaks in tension at sigma_c = 30 MPa, under tension.
    PB::Params p = table7();
    p.shear_strength_law = ShearStrengthLaw::TensionCutoff;
    auto s = bonded(p, pair_geometry(0.4e-3, 0.4e-3), 1, 2);
    const double kn_bar = s.kn_area / s.area;
    const double delta = 30e6 / (kn_bar * 100.5);
    EXPECT_EQ(steps_to_break(s, kin(-1e-6, -delta, 0.0, 0.0), 1000), 101);
    const CrackReport r = take_crack(s);
    EXPECT_EQ(r.type, CrackType::Tension);
    EXPECT_EQ(r.strength, 30e6);
    EXPECT_EQ(r.normal_stress, r.stress);  // no moment: the peripheral stress is the average one
    EXPECT_GE(r.normal_stress, 30e6);
}

TEST(ParallelBondModel, AsPrintedACompressedBondBreaksInShearAtTheMirroredApex) {
    // The law as the paper prints it, sigma tension-positive: compression lowers the shear strength, to 0
    // at sigma_n = c/tan(phi) = 19.05 MPa, so a bond pressed straight together (tau = 0) breaks in
    // shear there, under compression.
    PB::Params p = table7();
    p.shear_strength_law = ShearStrengthLaw::AsPrinted;
    auto s = bonded(p, pair_geometry(0.4e-3, 0.4e-3), 1, 2);
    const double kn_bar = s.kn_area / s.area;
    const double apex = 11e6 / std::tan(std::numbers::pi / 6);
    const double delta = apex / (kn_bar * 100.5);
    EXPECT_EQ(steps_to_break(s, kin(1e-6, delta, 0.0, 0.0), 1000), 101);
    const CrackReport r = take_crack(s);
    EXPECT_EQ(r.type, CrackType::Shear);
    EXPECT_EQ(r.stress, 0.0);
    EXPECT_LE(r.strength, 0.0);
    EXPECT_LT(r.normal_stress, -apex);
}

TEST(ParallelBondModel, TheShearStrengthLawIsReadByName) {
    for (const auto& [name, law] : {std::pair{"pfc", ShearStrengthLaw::Pfc},
                                    std::pair{"tension_cutoff", ShearStrengthLaw::TensionCutoff},
                                    std::pair{"as_printed", ShearStrengthLaw::AsPrinted}}) {
        ShearStrengthLaw read = ShearStrengthLaw::Pfc;
        EXPECT_TRUE(parse_shear_strength_law(name, read));
        EXPECT_EQ(read, law);
        EXPECT_EQ(to_string(law), name);
    }
    ShearStrengthLaw read = ShearStrengthLaw::TensionCutoff;
    EXPECT_FALSE(parse_shear_strength_law("mohr_coulomb", read));
    EXPECT_EQ(read, ShearStrengthLaw::TensionCutoff);  // left as it was
}

TEST(ParallelBondModel, TensionIsCheckedBeforeShear) {
    PB::Params p = table7();
    auto s = bonded(p, pair_geometry(0.4e-3, 0.4e-3), 1, 2);
    const double kn_bar = s.kn_area / s.area, ks_bar = s.ks_area / s.area;
    // One step that exceeds both strengths: logged as tension.
    update(s, kin(-1e-6, -2 * p.tensile_strength / kn_bar, 2 * p.cohesion / ks_bar, 0.0), 1.0);
    EXPECT_EQ(take_crack(s).type, CrackType::Tension);
}

TEST(ParallelBondModel, AfterBreakingItIsLinearFrictional) {
    const PB::Params p = table7();
    auto s = bonded(p, pair_geometry(0.4e-3, 0.4e-3), 1, 2);
    const double kn_bar = s.kn_area / s.area;
    update(s, kin(-1e-6, -2 * p.tensile_strength / kn_bar, 0.0, 0.0), 1.0);
    ASSERT_FALSE(s.bonded);
    ASSERT_EQ(take_crack(s).type, CrackType::Tension);
    EXPECT_FALSE(PB::persists(s));
    EXPECT_DOUBLE_EQ(PB::translational_stiffness(s), s.linear.kn + s.linear.ks);
    // No tension: opening further gives nothing.
    auto f = update(s, kin(-2e-6, -1e-7, 0.0, 1e-3), 1.0);
    EXPECT_EQ(f.fn, 0.0);
    EXPECT_EQ(f.fs, 0.0);
    EXPECT_EQ(f.moment, 0.0);
    // Back in contact: kn overlap, and the shear force is capped at mu Fn (PFC linear).
    const double overlap = 1e-7;
    f = update(s, kin(overlap, 0.0, 0.0, 0.0), 1.0);
    EXPECT_DOUBLE_EQ(f.fn, s.linear.kn * overlap);
    f = update(s, kin(overlap, 0.0, 10 * overlap, 0.0), 1.0);  // ks * 10 overlap >> mu kn overlap
    EXPECT_DOUBLE_EQ(f.fs, -0.5 * s.linear.kn * overlap);
    EXPECT_FALSE(PB::crack_pending(s));  // a broken bond reports once
}

TEST(ParallelBondModel, StrengthDrawsHaveTheGivenMeanAndSdAndDependOnlyOnThePair) {
    PB::Params p = table7();
    p.tensile_strength = 30e6;
    p.tensile_strength_sd = 6e6;  // 5 sd above 0: truncation removes 2.9e-7 of the mass, negligible
    p.cohesion = 11e6;
    p.cohesion_sd = 2e6;
    p.strength_seed = 12345;
    const std::uint32_t n = 200;  // pairs (i, j), i < j < n: 19900 bonds
    std::vector<double> ten, coh;
    for (std::uint32_t i = 0; i < n; ++i)
        for (std::uint32_t j = i + 1; j < n; ++j) {
            const auto st = PB::draw_strengths(p, i, j);
            ten.push_back(st.tensile);
            coh.push_back(st.cohesion);
        }
    auto mean_sd = [](const std::vector<double>& v) {
        double m = 0, q = 0;
        for (double x : v) m += x;
        m /= static_cast<double>(v.size());
        for (double x : v) q += (x - m) * (x - m);
        return std::pair{m, std::sqrt(q / static_cast<double>(v.size() - 1))};
    };
    // Tolerance 5 standard errors: se(mean) = sd/sqrt(N), se(sd) = sd/sqrt(2N) (normal sample).
    const double big_n = static_cast<double>(ten.size());
    const auto [mt, st] = mean_sd(ten);
    const auto [mc, sc] = mean_sd(coh);
    EXPECT_NEAR(mt, 30e6, 5 * 6e6 / std::sqrt(big_n));
    EXPECT_NEAR(st, 6e6, 5 * 6e6 / std::sqrt(2 * big_n));
    EXPECT_NEAR(mc, 11e6, 5 * 2e6 / std::sqrt(big_n));
    EXPECT_NEAR(sc, 2e6, 5 * 2e6 / std::sqrt(2 * big_n));
    // Tensile and cohesion draws are independent: |correlation| < 5/sqrt(N).
    double cov = 0;
    for (std::size_t k = 0; k < ten.size(); ++k) cov += (ten[k] - mt) * (coh[k] - mc);
    EXPECT_LT(std::abs(cov / (big_n - 1) / (st * sc)), 5 / std::sqrt(big_n));
    // Deterministic, symmetric in (i, j), independent of the order of creation.
    EXPECT_EQ(PB::draw_strengths(p, 7, 3).tensile, PB::draw_strengths(p, 3, 7).tensile);
    EXPECT_EQ(PB::draw_strengths(p, 7, 3).cohesion, PB::draw_strengths(p, 3, 7).cohesion);
    std::size_t k = 0;
    for (std::uint32_t i = 0; i < n; ++i)
        for (std::uint32_t j = i + 1; j < n; ++j, ++k)
            if (i == 3 && j == 7) {
                EXPECT_EQ(ten[k], PB::draw_strengths(p, 7, 3).tensile);
            }
    const auto st_bonded = bonded(p, pair_geometry(1e-3, 1e-3), 7, 3);
    EXPECT_EQ(st_bonded.tensile_strength, PB::draw_strengths(p, 3, 7).tensile);
    EXPECT_EQ(st_bonded.cohesion, PB::draw_strengths(p, 3, 7).cohesion);
    // Another seed gives other values; no sd gives the mean exactly.
    PB::Params q = p;
    q.strength_seed = 12346;
    EXPECT_NE(PB::draw_strengths(q, 3, 7).tensile, PB::draw_strengths(p, 3, 7).tensile);
    q.tensile_strength_sd = 0.0;
    EXPECT_EQ(PB::draw_strengths(q, 3, 7).tensile, 30e6);
}

TEST(ParallelBondModel, StrengthDrawsAreTruncatedToPositiveValues) {
    PB::Params p = table7();
    p.tensile_strength = 1e6;
    p.tensile_strength_sd = 2e6;  // half the untruncated law would be negative
    std::vector<double> v;
    for (std::uint32_t i = 0; i < 20000; ++i) v.push_back(PB::draw_strengths(p, i, i + 1).tensile);
    EXPECT_GT(*std::min_element(v.begin(), v.end()), 0.0);
    // Mean of N(mu, s) truncated to > 0: mu + s phi(a)/(1 - Phi(a)), a = -mu/s = -0.5:
    // phi(-0.5) = 0.3520653, Phi(0.5) = 0.6914625 -> 1e6 + 2e6 * 0.5091604 = 2.018321e6.
    // The truncated law's sd is 1.4216e6 (< 2e6); tolerance 5 standard errors 5 * 2e6/sqrt(N).
    double m = 0;
    for (double x : v) m += x;
    m /= static_cast<double>(v.size());
    EXPECT_NEAR(m, 2.018321e6, 5 * 2e6 / std::sqrt(20000.0));
}

TEST(ParallelBondModel, ValidationNamesTheProblem) {
    PB::Params p = table7();
    EXPECT_EQ(validate(p), "");
    auto bad = [&](auto change, const char* word) {
        PB::Params q = p;
        change(q);
        const std::string msg = validate(q);
        EXPECT_NE(msg.find(word), std::string::npos) << "message: '" << msg << "'";
    };
    bad([](PB::Params& q) { q.tensile_strength = 0; }, "tensile_strength");
    bad([](PB::Params& q) { q.cohesion = -1; }, "cohesion");
    bad([](PB::Params& q) { q.friction_angle_deg = 90; }, "friction_angle_deg");
    bad([](PB::Params& q) { q.moment_contribution = 1.5; }, "moment_contribution");
    bad([](PB::Params& q) { q.radius_multiplier = 0; }, "radius_multiplier");
    bad([](PB::Params& q) { q.bond_effective_modulus = 0; }, "bond_effective_modulus");
    bad([](PB::Params& q) { q.bond_normal_stiffness = 1e12; }, "not both");
    bad([](PB::Params& q) { q.tensile_strength_sd = -1; }, "tensile_strength_sd");
    bad([](PB::Params& q) { q.linear.friction = -1; }, "friction");
}

PB::Params read_toml(const std::string& text) {
    const toml::table table = parse_toml(text, "scenario.toml");
    TableReader t(table, "scenario.toml", "contacts.ball_ball");
    t.mark_read("model");
    PB::Params p = PB::read(t);
    t.finish();
    return p;
}

TEST(ParallelBondModel, ReadsScenarioKeysAndRejectsBadOnes) {
    const PB::Params p = read_toml(R"(
model = "parallel_bond"
effective_modulus = 1.45e9
stiffness_ratio = 2.0
friction = 0.5
bond_effective_modulus = 1.45e9
bond_stiffness_ratio = 2.5
radius_multiplier = 0.9
moment_contribution = 0.8
tensile_strength = 30e6
tensile_strength_sd = 3e6
cohesion = 11e6
cohesion_sd = 1e6
friction_angle_deg = 30
shear_strength_law = "tension_cutoff"
strength_seed = 7
)");
    EXPECT_EQ(p.linear.effective_modulus, 1.45e9);
    EXPECT_EQ(p.linear.friction, 0.5);
    EXPECT_EQ(p.bond_effective_modulus, 1.45e9);
    EXPECT_EQ(p.bond_stiffness_ratio, 2.5);
    EXPECT_EQ(p.radius_multiplier, 0.9);
    EXPECT_EQ(p.moment_contribution, 0.8);
    EXPECT_EQ(p.tensile_strength, 30e6);
    EXPECT_EQ(p.tensile_strength_sd, 3e6);
    EXPECT_EQ(p.cohesion, 11e6);
    EXPECT_EQ(p.cohesion_sd, 1e6);
    EXPECT_EQ(p.friction_angle_deg, 30.0);
    EXPECT_EQ(p.strength_seed, 7u);
    EXPECT_EQ(p.shear_strength_law, ShearStrengthLaw::TensionCutoff);
    // Defaults: lambda = 1, beta = 1, phi = 0, no scatter, PFC's shear-strength law.
    const PB::Params d = read_toml("effective_modulus = 1e9\nbond_effective_modulus = 1e9\ntensile_strength = 1e6\ncohesion = 1e6\n");
    EXPECT_EQ(d.radius_multiplier, 1.0);
    EXPECT_EQ(d.moment_contribution, 1.0);
    EXPECT_EQ(d.friction_angle_deg, 0.0);
    EXPECT_EQ(d.tensile_strength_sd, 0.0);
    EXPECT_EQ(d.shear_strength_law, ShearStrengthLaw::Pfc);
    auto fails_with = [](const std::string& text, const char* word) {
        try {
            read_toml(text);
            ADD_FAILURE() << "accepted: " << text;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
        }
    };
    const std::string ok = "effective_modulus = 1e9\nbond_effective_modulus = 1e9\n";
    fails_with(ok + "cohesion = 1e6\n", "tensile_strength");                                // required
    fails_with(ok + "tensile_strength = 1e6\ncohesion = 1e6\nfriction_angle_deg = 95\n", "friction_angle_deg");
    fails_with(ok + "tensile_strength = -1e6\ncohesion = 1e6\n", "tensile_strength");
    fails_with(ok + "tensile_strength = 1e6\ncohesion = 1e6\ntensile_strength_sdev = 1\n", "tensile_strength_sdev");
    fails_with("effective_modulus = 1e9\ntensile_strength = 1e6\ncohesion = 1e6\n", "bond_effective_modulus");
    fails_with(ok + "tensile_strength = 1e6\ncohesion = 1e6\nshear_strength_law = \"coulomb\"\n", "shear_strength_law");
}

}  // namespace
}  // namespace creepdem
