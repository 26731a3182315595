#pragma once
// PFC "smoothjoint" contact model in 2D (Mas Ivars et al. 2011, Int. J. Rock Mech. Min. Sci. 48:219-244;
// Itasca PFC 7 manual, "Smooth-Joint Model"). docs/models/smooth-joint.md.
//
// The contact behaves as a planar joint of fixed orientation, whatever the centre line of the two
// grains: the relative displacement of the contact point is resolved on the JOINT normal n_j and the
// joint plane t_j, so two grains across a joint slide along the joint. Used for the closed flaws of
// pre-flawed specimens (src/protocols/flaws.hpp).
//
// Geometry (like the parallel bond): R_bar = lambda min(R1, R2), A = 2 R_bar t.
// Stiffness per area kn_bar, ks_bar [Pa/m] (or kn_bar = E*/(R1 + R2), ks_bar = kn_bar/kappa).
// Orientation: the joint plane makes joint_angle_deg = a with +x; n_j = (-sin a, cos a), turned at the
// contact's first update to point from body 1 into body 2 (n_j . n >= 0; PFC: n_j points into
// surface 2); t_j = (-n_j.y, n_j.x). n_j is then fixed in space for the contact's life.
//
// Force-displacement law (PFC smoothjoint), with dU the displacement increment of body 2's contact
// point relative to body 1 (dU = -dun n + dus t from the engine's kinematics):
//     dU_n = dU . n_j (> 0 opening),  dU_s = dU . t_j
//     g    = joint overlap: at the first update g = overlap |n . n_j| (the centre-line overlap projected on
//            the joint normal: our reading of PFC's initial joint gap, sign reversed), then g -= dU_n
//     F_n  = kn_bar A g                       (compression > 0; bonded joints also carry tension)
//     F_s* = F_s - ks_bar A dU_s              (incremental, on body 2 along t_j)
//   bonded (tension/shear strength, checked after the update, like the parallel bond):
//     sigma = -F_n/A >= sigma_c                           -> tension crack
//     tau = |F_s*|/A >= c + (F_n/A) tan(phi)              -> shear crack
//     a broken joint continues, in the same step, as an unbonded joint.
//   unbonded (no tension, Coulomb on the joint plane, dilation psi):
//     g <= 0: F_n = F_s = 0 (open joint; shear history forgotten)
//     |F_s*| > mu F_n: F_s = mu F_n F_s*/|F_s*|, and the slip u_slip = (|F_s*| - mu F_n)/(ks_bar A)
//     dilates the joint: g += u_slip tan(psi), F_n = kn_bar A g   (PFC: F_n += kn_bar A u_slip tan psi)
//   in a creep step of the physical-time solver (k.trial == ReturnMapping) the unbonded rules are a
//     return mapping from the committed joint: F_s* = F_s,0 - ks_bar A sum(dU_s), and the slip and dilation
//     are those of the whole step (docs/theory/physical-time-creep.md §6, Pitfall 7); a bond that
//     breaks inside the solve starts the mapping at its break.
// The force on body 2 is F_n n_j + F_s t_j, returned in the engine's centre-line frame
// (fn = F . n, fs = F . t); the joint gives no moment (PFC: M_c = 0). The shear part along t still
// turns the grains through the arm to the contact point, as for every contact (world_step.inl).
//
// Contact life (departure from PFC's small-/large-strain switch): the contact persists beyond the
// search range while bonded, or while the joint is closed (g > 0) and the grains are less than R_bar
// apart along their centre line; an open joint beyond the search range is deleted.

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <utility>

#include "engine/contact_kinematics.hpp"
#include "engine/crack.hpp"
#include "engine/models/bond_failure.hpp"
#include "engine/models/state_fields.hpp"

namespace creepdem {

class TableReader;

struct SmoothJointModel {
    static constexpr std::string_view name = "smooth_joint";

    struct Params {
        double normal_stiffness = 0.0;    ///< kn_bar [Pa/m] (stress per displacement); used when > 0
        double shear_stiffness = 0.0;     ///< ks_bar [Pa/m]; used with normal_stiffness
        double effective_modulus = 0.0;   ///< E* [Pa]: kn_bar = E*/(R1 + R2) when > 0
        double stiffness_ratio = 1.0;     ///< kappa = kn_bar/ks_bar [-] with effective_modulus
        double radius_multiplier = 1.0;   ///< lambda: R_bar = lambda min(R1, R2) [-], > 0
        double friction = 0.0;            ///< mu, Coulomb coefficient on the joint plane [-], >= 0
        double dilation_angle_deg = 0.0;  ///< psi [deg], [0, 90)
        double tensile_strength = 0.0;    ///< sigma_c [Pa]; 0 = unbonded joint (with cohesion 0)
        double cohesion = 0.0;            ///< c [Pa]; > 0 together with tensile_strength
        double friction_angle_deg = 0.0;  ///< phi of the bonded shear strength [deg], [0, 90)
        ShearStrengthLaw shear_strength_law = ShearStrengthLaw::Pfc;  ///< how sigma_n enters tau_c
        double joint_angle_deg = 0.0;     ///< joint plane from +x, counter-clockwise [deg] (flaws set it)
    };

    struct State {
        double fn = 0.0;              ///< normal force along the centre line n, compression > 0 [N]
        double fs = 0.0;              ///< shear force on body 2 along t [N]
        double joint_fn = 0.0;        ///< F_n along n_j, compression > 0 [N]
        double joint_fs = 0.0;        ///< F_s on body 2 along t_j [N]
        double overlap = 0.0;         ///< g, joint overlap along n_j [m] (> 0 closed)
        double jx = 0.0, jy = 1.0;    ///< joint normal n_j, oriented at the first update [-]
        double kn_area = 0.0;         ///< kn_bar A [N/m]
        double ks_area = 0.0;         ///< ks_bar A [N/m]
        double radius = 0.0;          ///< R_bar [m]
        double area = 0.0;            ///< A = 2 R_bar t [m^2]
        double mu = 0.0;              ///< [-]
        double tan_dilation = 0.0;    ///< tan(psi) [-]
        double tensile_strength = 0.0;  ///< sigma_c [Pa]
        double cohesion = 0.0;          ///< c [Pa]
        double tan_friction = 0.0;      ///< tan(phi) [-]
        double centre_gap = 0.0;        ///< surface gap along the centre line at the last update [m]
        double slip_energy = 0.0;       ///< frictional dissipation [J]
        BondFailure failure;            ///< fracture energy and the failure record
        double fs_start = 0.0;          ///< trial step: joint_fs committed when it began [N]
        double dus_step = 0.0;          ///< trial step: dU_s since it began [m]
        double slip_step = 0.0;         ///< trial step: slip of the current trial (>= 0) [m]
        bool closed_at_start = false;   ///< trial step: closed when it began (keeps its history through openings)
        bool oriented = false;          ///< n_j turned towards body 2 (first update done)
        bool bonded = false;
        ShearStrengthLaw shear_law = ShearStrengthLaw::Pfc;  ///< Params::shear_strength_law
        std::uint8_t pending_crack = 0;  ///< CrackType of a break not yet logged; 0 = none
    };

    static Params read(TableReader& table);
    /// An unbonded joint (what the contact search creates through a contact rule).
    static State create(const Params& p, const ContactGeometry& g);
    /// The named contact state, field by field (state_fields.hpp).
    static std::array<StateField<State>, 10> state_fields() {
        return {{
            StateField<State>{"fn", "N", [](const State& s, const NoColdState&) { return s.fn; }},
            StateField<State>{"fs", "N", [](const State& s, const NoColdState&) { return s.fs; }},
            StateField<State>{"bonded", "-", [](const State& s, const NoColdState&) { return s.bonded ? 1.0 : 0.0; }},
            StateField<State>{"joint_fn", "N", [](const State& s, const NoColdState&) { return s.joint_fn; }},
            StateField<State>{"joint_fs", "N", [](const State& s, const NoColdState&) { return s.joint_fs; }},
            StateField<State>{"joint_overlap", "m", [](const State& s, const NoColdState&) { return s.overlap; }},
            StateField<State>{"joint_nx", "-", [](const State& s, const NoColdState&) { return s.jx; }},
            StateField<State>{"joint_ny", "-", [](const State& s, const NoColdState&) { return s.jy; }},
            StateField<State>{"tensile_strength", "Pa", [](const State& s, const NoColdState&) { return s.tensile_strength; }},
            StateField<State>{"cohesion", "Pa", [](const State& s, const NoColdState&) { return s.cohesion; }},
        }};
    }
    /// A bonded joint (World::install_bonds): unbonded if the parameters have no strength.
    static State create_bonded(const Params& p, const ContactGeometry& g, std::uint32_t id1, std::uint32_t id2);
    static ContactForce update(State& s, const ContactKinematics& k, double dt);

    static bool persists(const State& s) { return s.bonded || (s.overlap > 0.0 && s.centre_gap < s.radius); }
    static double translational_stiffness(const State& s) { return s.kn_area + s.ks_area; }
    static double normal_stiffness(const State& s) { return s.kn_area; }
    static double rotational_stiffness(const State&) { return 0.0; }
    /// F_n^2/(2 kn_bar A) + F_s^2/(2 ks_bar A) [J].
    static double strain_energy(const State& s, double overlap);
    static double dissipated_energy(const State& s) { return s.slip_energy + s.failure.fracture_energy; }
    static double friction_energy(const State& s) { return s.slip_energy; }
    static double fracture_energy(const State& s) { return s.failure.fracture_energy; }
    static bool bond_intact(const State& s) { return s.bonded; }
    /// Every stiffness and modulus times `factor` (calibration).
    static void scale_moduli(Params& p, double factor) {
        p.normal_stiffness *= factor;
        p.shear_stiffness *= factor;
        p.effective_modulus *= factor;
    }
    /// The bond strengths times `factor` (calibration).
    static void scale_strengths(Params& p, double factor) {
        p.tensile_strength *= factor;
        p.cohesion *= factor;
    }

    // Crack hook (crack.hpp), shared with the parallel bond (bond_failure.hpp): a bonded joint that
    // breaks is a micro-crack.
    static bool crack_pending(const State& s) { return s.pending_crack != 0; }
    static CrackReport take_crack(State& s) {
        return s.failure.take_crack(s.pending_crack, s.radius, s.tensile_strength, s.cohesion, s.tan_friction, s.shear_law);
    }

    /// Peripheral stresses of the joint's current force [Pa]: sigma tension > 0, tau, and tau_c.
    static double tensile_stress(const State& s) { return -s.joint_fn / s.area; }
    static double shear_stress(const State& s) { return (s.joint_fs < 0.0 ? -s.joint_fs : s.joint_fs) / s.area; }
    static double shear_strength(const State& s) {
        return bond_shear_strength(s.cohesion, s.joint_fn / s.area, s.tan_friction, s.shear_law);
    }
    /// How close a bonded joint is to breaking (bond_failure.hpp), >= 1 exactly when update() breaks
    /// it; -inf when unbonded.
    static double failure_ratio(const State& s) {
        if (!s.bonded) return -std::numeric_limits<double>::infinity();
        return bond_failure_ratio(tensile_stress(s), s.tensile_strength, shear_stress(s), shear_strength(s));
    }
    /// Breaks the bonded joint now, in the mode nearer its strength (an event located in time by the
    /// creep solver): the unbonded rules apply at once (an open joint carries nothing, the shear force
    /// is capped at mu F_n), and the strain energy that goes is booked as fracture energy. fn and fs (the
    /// centre-line frame) follow at the next update.
    static void force_break(State& s);

    // Trial-step hook of the physical-time solver (contact_model.hpp, TrialStepModel).
    /// The committed joint is where the step's return mapping starts.
    static void begin_creep_step(State& s, double /*h*/) {
        s.fs_start = s.joint_fs;
        s.dus_step = s.slip_step = 0.0;
        s.closed_at_start = s.overlap > 0.0;
    }
    /// The converged trial is the committed joint; its slip is booked as in update().
    static void end_creep_step(State& s);
};

/// Returns what is wrong with a parameter set, or an empty string if it is valid.
std::string validate(const SmoothJointModel::Params& p);

// ---- hot kernel, inline so the per-model force loop is one tight loop ----------------------------

inline ContactForce SmoothJointModel::update(State& s, const ContactKinematics& k, double /*dt*/) {
    if (!s.oriented) {  // n_j into body 2 (PFC: n_j points into surface 2); initial joint overlap
        const double c = k.nx * s.jx + k.ny * s.jy;
        if (c < 0.0) {
            s.jx = -s.jx;
            s.jy = -s.jy;
        }
        s.overlap = k.overlap * (c < 0.0 ? -c : c);  // centre-line overlap projected on n_j
        s.oriented = true;
    }
    const double jx = s.jx, jy = s.jy;     // n_j
    const double tx = -jy, ty = jx;        // t_j
    // Relative displacement of the contact point of body 2, global frame: dU = -dun n + dus t, t = (-ny, nx).
    const double dux = -k.dun * k.nx - k.dus * k.ny;
    const double duy = -k.dun * k.ny + k.dus * k.nx;
    const double dun_j = dux * jx + duy * jy;  // > 0 opening
    const double dus_j = dux * tx + duy * ty;
    s.overlap -= dun_j;
    s.centre_gap = -k.overlap;
    const double fs_old = s.joint_fs;
    const double fs_trial = fs_old - s.ks_area * dus_j;  // PFC smoothjoint: F_s* = F_s - ks A dU_s
    double fn = s.kn_area * s.overlap;                   // F_n = kn A g (compression > 0)
    double fs = fs_trial;
    bool broke_now = false;
    if (s.bonded && k.bonds_may_break) {
        const BondCheck check = check_bond_strength(-fn / s.area, s.tensile_strength, [&] {
            return std::pair{(fs < 0.0 ? -fs : fs) / s.area,
                             bond_shear_strength(s.cohesion, fn / s.area, s.tan_friction, s.shear_law)};
        });
        if (check.broke()) {
            broke_now = true;
            s.bonded = false;
            s.failure.record(check, -fn / s.area, s.pending_crack);
            s.failure.fracture_energy += fn * fn / (2.0 * s.kn_area) + fs * fs / (2.0 * s.ks_area);  // minus what stays, below
            s.fs_start = fs_old;  // a trial's return mapping starts at the break (this cycle's dU_s follows)
            s.dus_step = s.slip_step = 0.0;
        }
    }
    if (!s.bonded && k.trial == TrialStep::ReturnMapping) {
        s.dus_step += dus_j;
        const double g = s.overlap - s.slip_step * s.tan_dilation;  // without this trial's dilation
        if (g <= 0.0) {  // open joint: no tension. Closed when the step began, it keeps the committed
            s.overlap = g;  // history (open at the end, it commits 0); else its shear starts at closing.
            fn = fs = 0.0;
            s.slip_step = 0.0;
            if (!s.closed_at_start) s.dus_step = 0.0;
        } else {
            fn = s.kn_area * g;
            fs = s.fs_start - s.ks_area * s.dus_step;
            const double limit = s.mu * fn;
            const double mag = fs < 0.0 ? -fs : fs;
            s.slip_step = 0.0;
            if (mag > limit) {
                s.slip_step = (mag - limit) / s.ks_area;
                fs = fs > 0.0 ? limit : -limit;
            }
            s.overlap = g + s.slip_step * s.tan_dilation;
            fn = s.kn_area * s.overlap;
        }
        if (broke_now) s.failure.fracture_energy -= fn * fn / (2.0 * s.kn_area) + fs * fs / (2.0 * s.ks_area);
    } else if (!s.bonded) {
        if (s.overlap <= 0.0) {  // open joint: no tension, shear history forgotten
            fn = 0.0;
            fs = 0.0;
        } else {
            const double limit = s.mu * fn;  // Coulomb on the joint plane
            const double mag = fs < 0.0 ? -fs : fs;
            if (mag > limit) {
                const double capped = fs > 0.0 ? limit : -limit;
                const double slip = (mag - limit) / s.ks_area;  // slip along t_j [m]
                // Dilation: the slip opens the joint by slip tan(psi) against its normal stiffness.
                const double fn_dilated = fn + s.kn_area * slip * s.tan_dilation;
                // Dissipated: mean shear force times the slip, minus the energy the dilation stores.
                const double work = 0.5 * ((fs_old < 0.0 ? -fs_old : fs_old) + limit) * slip;
                s.slip_energy += work - (fn_dilated * fn_dilated - fn * fn) / (2.0 * s.kn_area);
                s.overlap += slip * s.tan_dilation;
                fn = fn_dilated;
                fs = capped;
            }
        }
        if (broke_now) {
            s.failure.fracture_energy -= fn * fn / (2.0 * s.kn_area) + fs * fs / (2.0 * s.ks_area);
        }
    }
    s.joint_fn = fn;
    s.joint_fs = fs;
    // Force on body 2, F = F_n n_j + F_s t_j, in the centre-line frame.
    const double fx = fn * jx + fs * tx, fy = fn * jy + fs * ty;
    s.fn = fx * k.nx + fy * k.ny;
    s.fs = -fx * k.ny + fy * k.nx;
    return {s.fn, s.fs, 0.0};
}

inline void SmoothJointModel::end_creep_step(State& s) {
    if (!s.bonded && s.slip_step > 0.0) {
        // As update(): mean shear force times the slip, minus the energy the dilation stores.
        const double fn_base = s.joint_fn - s.kn_area * s.slip_step * s.tan_dilation;
        const double work = 0.5 * ((s.fs_start < 0.0 ? -s.fs_start : s.fs_start) + (s.joint_fs < 0.0 ? -s.joint_fs : s.joint_fs)) * s.slip_step;
        s.slip_energy += work - (s.joint_fn * s.joint_fn - fn_base * fn_base) / (2.0 * s.kn_area);
    }
    s.fs_start = s.joint_fs;
    s.dus_step = s.slip_step = 0.0;
}

}  // namespace creepdem
