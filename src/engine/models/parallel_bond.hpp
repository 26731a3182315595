#pragma once
// PFC "linearpbond" contact model in 2D (Potyondy & Cundall 2004; Itasca PFC manual, "Linear Parallel
// Bond Model"; docs/theory/contact-models.md §3): the linear frictional model of linear.hpp in parallel with an
// elastic bond of finite size that carries force and moment until it breaks. docs/models/parallel-bond.md.
//
// Bond geometry (unit thickness t):  R_bar = lambda min(R1, R2),  A = 2 R_bar t,  I = (2/3) R_bar^3 t.
// Bond stiffness per unit area: kn_bar, ks_bar [Pa/m], or from the bond modulus kn_bar = E_bar*/(R1 + R2),
// ks_bar = kn_bar / kappa_bar.
//
// Sign convention (the engine's, contact_kinematics.hpp): the bond normal force F_bar_n is kept
// COMPRESSION-POSITIVE, like the linear part; PFC and docs/theory/contact-models.md §3 write it tension-positive, so
// F_bar_n(here) = -F_bar_n(PFC). With dun = overlap increment (> 0 closing):
//     dF_bar_n = +kn_bar A dun         (PFC: dF_n = kn_bar A d(delta_n), d(delta_n) > 0 opening, tension > 0)
//     dF_bar_s = -ks_bar A dus         (shear force on body 2 along +t opposes the shear displacement of 2)
//     dM_bar   = -kn_bar I dtheta      (moment on body 2; dtheta = (omega2 - omega1) dt; body 1 gets -M_bar)
// Stresses at the bond periphery (P&C 2004 eq. 9; tension > 0):
//     sigma = -F_bar_n/A + beta |M_bar| R_bar / I,    tau = |F_bar_s| / A
// Failure (docs/theory/contact-models.md §3), checked after the increment, in this order:
//     sigma >= sigma_c                                -> tension crack
//     tau   >= tau_c(c, sigma_n, phi), sigma_n = F_bar_n/A (compression > 0)   -> shear crack
// with tau_c = c + sigma_n tan(phi) under PFC's law (the default; the other readings of the paper's law:
// bond_failure.hpp ShearStrengthLaw, docs/models/parallel-bond.md "Shear-strength law").
// A broken bond loses its force and moment in the same step; the contact carries on as the linear
// frictional model (no tension, Coulomb cap) and no longer persists beyond the search range.
//
// New contacts made by the contact search are unbonded (PFC: a new linearpbond contact has
// pb_state 0). Bonds are installed explicitly, by World::install_bonds (specimen genesis), which
// calls create_bonded(); that is also where per-contact strengths are drawn.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <utility>

#include "engine/contact_kinematics.hpp"
#include "engine/crack.hpp"
#include "engine/models/bond_failure.hpp"
#include "engine/models/linear.hpp"
#include "engine/models/state_fields.hpp"

namespace creepdem {

class TableReader;

struct ParallelBondModel {
    static constexpr std::string_view name = "parallel_bond";

    struct Params {
        /// The linear frictional part; same keys and meaning as the "linear" model (linear.hpp).
        LinearModel::Params linear;
        double bond_normal_stiffness = 0.0;   ///< kn_bar [Pa/m] (stress per displacement); used when > 0
        double bond_shear_stiffness = 0.0;    ///< ks_bar [Pa/m]; used with bond_normal_stiffness
        double bond_effective_modulus = 0.0;  ///< E_bar* [Pa]: kn_bar = E_bar*/(R1 + R2) when > 0
        double bond_stiffness_ratio = 1.0;    ///< kappa_bar = kn_bar/ks_bar [-] with bond_effective_modulus
        double radius_multiplier = 1.0;       ///< lambda_bar: R_bar = lambda_bar min(R1, R2) [-], > 0
        double moment_contribution = 1.0;     ///< beta_bar: weight of the bending stress in sigma [-], [0, 1]
        double tensile_strength = 0.0;        ///< sigma_c, mean [Pa], > 0 (+inf = never breaks in tension)
        double tensile_strength_sd = 0.0;     ///< standard deviation of sigma_c [Pa], >= 0
        double cohesion = 0.0;                ///< c, mean [Pa], > 0 (+inf = never breaks in shear)
        double cohesion_sd = 0.0;             ///< standard deviation of c [Pa], >= 0
        double friction_angle_deg = 0.0;      ///< phi_bar [deg], [0, 90)
        ShearStrengthLaw shear_strength_law = ShearStrengthLaw::Pfc;  ///< how sigma_n enters tau_c
        std::uint64_t strength_seed = 0;      ///< seed of the per-contact strength draws [-]
    };

    /// Per-contact constants and history, read every step (the hot part, 168 bytes; it was 248 before
    /// the fields of Cold left the stream, 184 before the totals fn, fs went: normal_force, shear_force).
    struct State {
        LinearModel::State linear;    ///< the frictional part (its own force and energies)
        double bond_fn = 0.0;         ///< F_bar_n, compression > 0 [N]
        double bond_fs = 0.0;         ///< F_bar_s on body 2 along +t [N]
        double bond_moment = 0.0;     ///< M_bar on body 2 [N m]
        double kn_area = 0.0;         ///< kn_bar A [N/m]
        double ks_area = 0.0;         ///< ks_bar A [N/m]
        double kn_inertia = 0.0;      ///< kn_bar I [N m/rad]
        double radius = 0.0;          ///< R_bar [m]
        double area = 0.0;            ///< A = 2 R_bar t [m^2]
        double inertia = 0.0;         ///< I = (2/3) R_bar^3 t [m^4]
        double tensile_strength = 0.0;     ///< sigma_c of this bond [Pa]
        double cohesion = 0.0;             ///< c of this bond [Pa]
        double tan_friction = 0.0;         ///< tan(phi_bar) [-]
        double moment_contribution = 1.0;  ///< beta_bar [-]
        bool bonded = false;
        ShearStrengthLaw shear_law = ShearStrengthLaw::Pfc;  ///< Params::shear_strength_law
        std::uint8_t pending_crack = 0;    ///< CrackType of a break not yet logged; 0 = none
    };
    /// What only a slip, a break or a creep step reads (cold_state.hpp, 56 bytes); Cold{} for a new contact.
    struct Cold {
        LinearModel::Cold linear;  ///< the frictional part's slip energy and trial-step fields
        BondFailure failure;       ///< fracture energy and the failure record
    };

    /// Per-contact strengths drawn for one bond.
    struct Strengths {
        double tensile = 0.0;   ///< [Pa]
        double cohesion = 0.0;  ///< [Pa]
    };

    /// Reads the parameters from a scenario table (docs/models/parallel-bond.md).
    static Params read(TableReader& table);
    /// An unbonded contact (what the contact search creates): linear behaviour, bond constants set.
    static State create(const Params& p, const ContactGeometry& g);
    /// The named contact state, field by field (state_fields.hpp).
    static std::array<StateField<State, Cold>, 11> state_fields() {
        using F = StateField<State, Cold>;
        return {{
            F{"fn", "N", [](const State& s, const Cold&) { return normal_force(s); }},
            F{"fs", "N", [](const State& s, const Cold&) { return shear_force(s); }},
            F{"bonded", "-", [](const State& s, const Cold&) { return s.bonded ? 1.0 : 0.0; }},
            F{"bond_fn", "N", [](const State& s, const Cold&) { return s.bond_fn; }},
            F{"bond_fs", "N", [](const State& s, const Cold&) { return s.bond_fs; }},
            F{"bond_moment", "N m", [](const State& s, const Cold&) { return s.bond_moment; }},
            F{"bond_radius", "m", [](const State& s, const Cold&) { return s.radius; }},
            F{"tensile_strength", "Pa", [](const State& s, const Cold&) { return s.tensile_strength; }},
            F{"cohesion", "Pa", [](const State& s, const Cold&) { return s.cohesion; }},
            F{"linear_fn", "N", [](const State& s, const Cold&) { return s.linear.fn; }},
            F{"linear_fs", "N", [](const State& s, const Cold&) { return s.linear.fs; }},
        }};
    }
    /// A bonded contact between grains with user ids id1, id2 (World::install_bonds).
    static State create_bonded(const Params& p, const ContactGeometry& g, std::uint32_t id1, std::uint32_t id2);
    /// Strengths of the bond between id1 and id2: normal deviates truncated to > 0, drawn from an Rng
    /// seeded by a hash of (strength_seed, min id, max id), so they do not depend on creation order,
    /// on which body is 1 or 2, or on the thread count.
    static Strengths draw_strengths(const Params& p, std::uint32_t id1, std::uint32_t id2);

    static ContactForce update(State& s, Cold& c, const ContactKinematics& k, double dt);

    // Trial-step hook of the physical-time solver (contact_model.hpp, TrialStepModel): the linear
    /// part's friction is a return mapping over the step; the bond is elastic (its increments add up
    /// to the total one whatever the path) and breaks only where the solver locates it.
    static void begin_creep_step(const State& s, Cold& c, double h) { LinearModel::begin_creep_step(s.linear, c.linear, h); }
    static void end_creep_step(const State& s, Cold& c) { LinearModel::end_creep_step(s.linear, c.linear); }

    static bool persists(const State& s) { return s.bonded; }  ///< bonds are kept beyond the search range
    /// Total normal force of the last update, linear part + bond, compression > 0 [N]: the sum the
    /// kernel returns (the same addition, so the same bits), not kept in the hot state.
    static double normal_force(const State& s) { return s.linear.fn + s.bond_fn; }
    /// Total shear force on body 2 along +t of the last update [N].
    static double shear_force(const State& s) { return s.linear.fs + s.bond_fs; }
    static double translational_stiffness(const State& s) {
        return LinearModel::translational_stiffness(s.linear) + (s.bonded ? s.kn_area + s.ks_area : 0.0);
    }
    static double normal_stiffness(const State& s) {
        return LinearModel::normal_stiffness(s.linear) + (s.bonded ? s.kn_area : 0.0);
    }
    static double rotational_stiffness(const State& s) { return s.bonded ? s.kn_inertia : 0.0; }
    /// Linear part + bond: F_bar_n^2/(2 kn_bar A) + F_bar_s^2/(2 ks_bar A) + M_bar^2/(2 kn_bar I) [J].
    static double strain_energy(const State& s, double overlap);
    static double bond_strain_energy(const State& s);
    /// Linear slip and dashpot energy, plus the bond energy released by breakage [J].
    static double dissipated_energy(const State& s, const Cold& c) {
        return LinearModel::dissipated_energy(s.linear, c.linear) + c.failure.fracture_energy;
    }
    static double friction_energy(const State& s, const Cold& c) { return LinearModel::friction_energy(s.linear, c.linear); }
    static double fracture_energy(const State&, const Cold& c) { return c.failure.fracture_energy; }
    static bool bond_intact(const State& s) { return s.bonded; }
    static double bond_moment(const State& s) { return s.bond_moment; }  ///< M_bar on body 2 [N m]
    /// Every stiffness and modulus of the linear part and the bond times `factor` (calibration).
    static void scale_moduli(Params& p, double factor) {
        LinearModel::scale_moduli(p.linear, factor);
        p.bond_normal_stiffness *= factor;
        p.bond_shear_stiffness *= factor;
        p.bond_effective_modulus *= factor;
    }
    /// The bond strengths and their standard deviations times `factor` (calibration).
    static void scale_strengths(Params& p, double factor) {
        p.tensile_strength *= factor;
        p.tensile_strength_sd *= factor;
        p.cohesion *= factor;
        p.cohesion_sd *= factor;
    }

    // Crack hook (crack.hpp), shared with the smooth joint (bond_failure.hpp).
    static bool crack_pending(const State& s) { return s.pending_crack != 0; }
    static CrackReport take_crack(State& s, Cold& c) {
        return c.failure.take_crack(s.pending_crack, s.radius, s.tensile_strength, s.cohesion, s.tan_friction, s.shear_law);
    }

    /// Peripheral stresses of the current bond force (P&C 2004 eq. 9) [Pa].
    static double tensile_stress(const State& s) {
        return -s.bond_fn / s.area + s.moment_contribution * std::abs(s.bond_moment) * s.radius / s.inertia;
    }
    static double shear_stress(const State& s) { return std::abs(s.bond_fs) / s.area; }
    static double shear_strength(const State& s) {
        return bond_shear_strength(s.cohesion, s.bond_fn / s.area, s.tan_friction, s.shear_law);
    }
    /// The average normal stress -F_bar_n/A, tension > 0 [Pa] (logged with each crack).
    static double normal_stress(const State& s) { return -s.bond_fn / s.area; }

    /// How close the bond is to breaking (bond_failure.hpp), >= 1 exactly when update() breaks it;
    /// -inf for no bond.
    static double failure_ratio(const State& s) {
        if (!s.bonded) return -std::numeric_limits<double>::infinity();
        return bond_failure_ratio(tensile_stress(s), s.tensile_strength, shear_stress(s), shear_strength(s));
    }
    /// Breaks the bond now, in the mode nearer its strength (an event located in time by the creep
    /// solver); logged like any break.
    static void force_break(State& s, Cold& c) {
        if (!s.bonded) return;
        c.failure.record(nearer_failure_mode(tensile_stress(s), s.tensile_strength, shear_stress(s), shear_strength(s)),
                         normal_stress(s), s.pending_crack);
        release_bond(s, c);
    }
    /// The bond's force and moment go, its strain energy is booked as fracture energy.
    static void release_bond(State& s, Cold& c) {
        c.failure.fracture_energy += bond_strain_energy(s);
        s.bond_fn = s.bond_fs = s.bond_moment = 0.0;
        s.bonded = false;
    }
};

/// Returns what is wrong with a parameter set, or an empty string if it is valid.
std::string validate(const ParallelBondModel::Params& p);

// ---- hot kernel, inline so the per-model force loop is one tight loop ----------------------------

inline ContactForce ParallelBondModel::update(State& s, Cold& c, const ContactKinematics& k, double dt) {
    const ContactForce lin = LinearModel::update(s.linear, c.linear, k, dt);  // the frictional part, unchanged
    if (s.bonded) {
        s.bond_fn += s.kn_area * k.dun;           // compression > 0 (PFC: -kn_bar A d(delta_n))
        s.bond_fs -= s.ks_area * k.dus;
        s.bond_moment -= s.kn_inertia * k.dtheta;
        if (k.bonds_may_break) {
            const BondCheck check = check_bond_strength(tensile_stress(s), s.tensile_strength, [&] {
                return std::pair{shear_stress(s), shear_strength(s)};
            });
            if (check.broke()) {
                c.failure.record(check, normal_stress(s), s.pending_crack);
                release_bond(s, c);
            }
        }
    }
    return {lin.fn + s.bond_fn, lin.fs + s.bond_fs, s.bond_moment};  // = normal_force(s), shear_force(s)
}

}  // namespace creepdem
