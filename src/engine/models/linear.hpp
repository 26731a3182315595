#pragma once
// PFC "linear" contact model: linear normal and shear springs, Coulomb friction, no tension, and an
// optional normal dashpot. Sources: Itasca PFC 7 manual, "Linear Model" (force-displacement law,
// deformability method) and docs/theory/contact-models.md §3 (linear part of the parallel bond).
//
// Normal:  Fn_l = kn * overlap (absolute form, so it is conservative)          [PFC linear, Fn^l]
//          Fn_d = cn * (-vn), cn = 2 beta sqrt(m* kn)                           [PFC dp_nratio, full mode]
// Shear:   Fs  <- Fs - ks * dus, then |Fs| <= mu * Fn_l                          [incremental, Coulomb]
//          in a creep step of the physical-time solver (k.trial == ReturnMapping):
//          Fs = clamp(Fs_0 - ks * sum(dus), +-mu Fn_l), Fs_0 the force committed when the step began
//          (docs/theory/physical-time-creep.md §6, Pitfall 7): the slip of a step is a function of its
//          end state, not of the solver's path to it.
// The contact carries force only while overlap > 0; when it opens the shear force is reset.
// With the dashpot in "full" mode (PFC dp_mode 0) the total normal force may be tensile during
// rebound; this is what makes the restitution coefficient exactly e = exp(-beta pi / sqrt(1 - beta^2)).

#include <algorithm>
#include <string>
#include <string_view>

#include "engine/contact_kinematics.hpp"
#include "engine/models/state_fields.hpp"

namespace creepdem {

class TableReader;

struct LinearModel {
    static constexpr std::string_view name = "linear";

    /// Material-level parameters. Stiffness is given either directly (normal_stiffness > 0) or by the
    /// deformability method (effective_modulus > 0): kn = A E*/L, A = 2 r t, r = min(R1, R2) (R1 for a
    /// wall), L = R1 + R2 (R1 for a wall); ks = kn / stiffness_ratio.
    struct Params {
        double normal_stiffness = 0.0;      ///< kn [N/m]; used when > 0
        double shear_stiffness = 0.0;       ///< ks [N/m]; used with normal_stiffness
        double effective_modulus = 0.0;     ///< E* [Pa]; deformability method when > 0
        double stiffness_ratio = 1.0;       ///< kn/ks [-] for the deformability method
        double friction = 0.5;              ///< Coulomb coefficient mu [-]
        double normal_damping_ratio = 0.0;  ///< beta_n [-], 0 <= beta_n < 1; critical damping = 1
    };

    /// Per-contact constants and history, read every step (the hot part, 56 bytes).
    struct State {
        double kn = 0.0;              ///< [N/m]
        double ks = 0.0;              ///< [N/m]
        double mu = 0.0;              ///< [-]
        double cn = 0.0;              ///< normal dashpot [N s/m]
        double fn = 0.0;              ///< normal force of the last update, spring + dashpot [N]
        double fs = 0.0;              ///< shear force on body 2 along +t [N]
        double dashpot_energy = 0.0;  ///< cumulative viscous dissipation [J]
    };
    /// What only a slip or a creep step reads (cold_state.hpp); Cold{} for a new contact.
    struct Cold {
        double slip_energy = 0.0;     ///< cumulative frictional dissipation [J]
        double fs_start = 0.0;        ///< trial step: fs committed when it began [N]
        double dus_step = 0.0;        ///< trial step: shear increment since it began (or since first touch) [m]
        bool closed_at_start = false; ///< trial step: touching when it began (keeps its history through openings)
    };

    /// Reads the parameters from a scenario table (docs/scenario.md, "linear").
    static Params read(TableReader& table);
    static State create(const Params& p, const ContactGeometry& g);
    static ContactForce update(State& s, Cold& c, const ContactKinematics& k, double dt);
    /// The named contact state, field by field (state_fields.hpp).
    static std::array<StateField<State, Cold>, 6> state_fields() {
        using F = StateField<State, Cold>;
        return {{
            F{"fn", "N", [](const State& s, const Cold&) { return s.fn; }},
            F{"fs", "N", [](const State& s, const Cold&) { return s.fs; }},
            F{"kn", "N/m", [](const State& s, const Cold&) { return s.kn; }},
            F{"ks", "N/m", [](const State& s, const Cold&) { return s.ks; }},
            F{"slip_energy", "J", [](const State&, const Cold& c) { return c.slip_energy; }},
            F{"dashpot_energy", "J", [](const State& s, const Cold&) { return s.dashpot_energy; }},
        }};
    }

    // Trial-step hook of the physical-time solver (contact_model.hpp, TrialStepModel).
    /// The committed shear force is where the step's return mapping starts.
    static void begin_creep_step(const State& s, Cold& c, double /*h*/) {
        c.fs_start = s.fs;
        c.dus_step = 0.0;
        c.closed_at_start = s.fn > 0.0;
    }
    /// The converged trial is the committed state; its slip is booked at the mean shear force.
    static void end_creep_step(const State& s, Cold& c);

    static bool persists(const State&) { return false; }  ///< never kept beyond the search range
    static double translational_stiffness(const State& s) { return s.kn + s.ks; }
    static double normal_stiffness(const State& s) { return s.kn; }
    static double rotational_stiffness(const State&) { return 0.0; }
    /// Elastic energy stored in the springs [J]: Fn^2/(2 kn) + Fs^2/(2 ks).
    static double strain_energy(const State& s, double overlap);
    static double dissipated_energy(const State& s, const Cold& c) { return c.slip_energy + s.dashpot_energy; }
    static double friction_energy(const State&, const Cold& c) { return c.slip_energy; }
    /// Every stiffness and modulus times `factor` (calibration; the ratios between them are kept).
    static void scale_moduli(Params& p, double factor) {
        p.normal_stiffness *= factor;
        p.shear_stiffness *= factor;
        p.effective_modulus *= factor;
    }
};

/// Returns what is wrong with a parameter set, or an empty string if it is valid.
std::string validate(const LinearModel::Params& p);

// ---- hot kernel, inline so the per-model force loop is one tight loop ----------------------------

inline ContactForce LinearModel::update(State& s, Cold& c, const ContactKinematics& k, double dt) {
    if (k.overlap <= 0.0) {  // open: no force, shear history forgotten (PFC linear, inactive contact)
        s.fn = 0.0;
        s.fs = 0.0;
        // In a trial step a contact that touched when the step began keeps its committed history through
        // an opening on the solver's path (open at the step's end, it commits fs = 0); one that did not
        // starts its shear displacement at its first touch, as the incremental law does.
        // (Outside trial steps dus_step is not read: begin_creep_step zeroes it.)
        if (k.trial == TrialStep::ReturnMapping) c.dus_step = c.closed_at_start ? c.dus_step + k.dus : 0.0;
        return {};
    }
    const double fn_spring = s.kn * k.overlap;
    const double fn_dashpot = -s.cn * k.vn;
    s.dashpot_energy += fn_dashpot * (-k.vn) * dt;

    if (k.trial == TrialStep::ReturnMapping) {  // from the committed force; the slip is booked at the end
        c.dus_step += k.dus;
        const double limit = s.mu * fn_spring;
        s.fs = std::clamp(c.fs_start - s.ks * c.dus_step, -limit, limit);
        s.fn = fn_spring + fn_dashpot;
        return {s.fn, s.fs, 0.0};
    }
    const double fs_old = s.fs;
    double fs = fs_old - s.ks * k.dus;
    const double limit = s.mu * fn_spring;
    if (fs > limit || fs < -limit) {
        const double capped = fs > 0.0 ? limit : -limit;
        // Slip displacement = total increment minus the elastic part; dissipated energy is the mean
        // shear force times the slip (PFC linear model energy "slip").
        const double elastic_dus = -(capped - fs_old) / s.ks;
        const double slip = k.dus - elastic_dus;
        const double work = 0.5 * (fs_old + capped) * slip;
        c.slip_energy += work < 0.0 ? -work : work;
        fs = capped;
    }
    s.fs = fs;
    s.fn = fn_spring + fn_dashpot;
    return {s.fn, fs, 0.0};
}

inline void LinearModel::end_creep_step(const State& s, Cold& c) {
    // Slip = total increment minus the elastic part (fs = fs_start - ks du_elastic); dissipated at the
    // mean shear force, as in update(). Open at the end: nothing booked (as update() on opening).
    if (s.fn == 0.0 && s.fs == 0.0) {
        c.fs_start = c.dus_step = 0.0;
        return;
    }
    const double slip = c.dus_step - (s.ks > 0.0 ? (c.fs_start - s.fs) / s.ks : 0.0);
    const double work = 0.5 * (c.fs_start + s.fs) * slip;
    c.slip_energy += work < 0.0 ? -work : work;
    c.fs_start = s.fs;
    c.dus_step = 0.0;
}

}  // namespace creepdem
