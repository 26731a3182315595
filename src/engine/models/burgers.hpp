#pragma once
// PFC "burger" contact model (Itasca PFC manual, "Burger's Model"; docs/theory/contact-models.md §1): in the
// normal and in the shear direction a Kelvin section (spring Kk parallel to dashpot Ck) in series
// with a Maxwell section (spring Km in series with dashpot Cm); Coulomb friction caps the shear
// force; by default the contact carries no tension (PFC M_t = 1). docs/models/burgers.md.
//
// Discrete update (trapezoidal rule on both dashpots, exact Maxwell spring; docs/theory/contact-models.md §1):
//     A = 1 + Kk dt/(2 Ck),  B = 1 - Kk dt/(2 Ck)
//     C = dt/(2 Ck A) + 1/Km + dt/(2 Cm),   D = dt/(2 Ck A) - 1/Km + dt/(2 Cm)
//     f^{n+1}   = [ du + (1 - B/A) u_k^n - D f^n ] / C
//     u_k^{n+1} = [ B u_k^n + dt (f^{n+1} + f^n)/(2 Ck) ] / A
// It is A-stable and second-order accurate; it is not L-stable (for dt >> Ck/Kk the Kelvin factor
// B/A -> -1 and an inconsistent state rings, bounded). The scalar update is the pure function
// burgers_step() below (with its two halves burgers_trial_force() and burgers_commit()), so that a
// later exact exponential update (docs/theory/physical-time-creep.md §6, pitfall 1) can replace it without
// touching the contact logic: the state (f, u_k) is the full state of the four-element network.
//
// Per direction the coefficients are evaluated in a form that has finite limits at both ends of
// every dashpot (never 0/0 or inf/inf):
//     s_k = dt/(2 Ck A) = dt/(2 Ck + Kk dt)   (-> 1/Kk for Ck -> 0, -> 0 for Ck -> inf)
//     1 - B/A = 2 Kk s_k,   B/A = 1 - 2 Kk s_k,   m = dt/(2 Cm)   (-> 0 for Cm -> inf)
// Sign convention inside the kernel: f and u are "network" force and displacement of one direction,
// f > 0 when the network is compressed by u > 0 (normal: u = overlap increment dun, f = fn;
// shear: u = dus, f = -fs because the shear force on body 2 opposes its shear displacement).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>

#include "engine/contact_kinematics.hpp"
#include "engine/models/state_fields.hpp"

namespace creepdem {

class TableReader;

/// Contact constants of one direction (normal or shear) [SI].
struct BurgersDirection {
    double kelvin_stiffness = 0.0;   ///< Kk [N/m], > 0
    double kelvin_viscosity = 0.0;   ///< Ck [N s/m], > 0 (+inf = Kelvin section locked)
    double maxwell_stiffness = 0.0;  ///< Km [N/m], > 0
    double maxwell_viscosity = 0.0;  ///< Cm [N s/m], > 0 (+inf = no Maxwell flow: a standard linear solid)
};

/// History of one direction: everything the network needs, plus the Maxwell dashpot for output.
struct BurgersBranchState {
    double force = 0.0;    ///< f, force in the network (Maxwell spring) [N], > 0 compressive
    double kelvin = 0.0;   ///< u_k, Kelvin section displacement [m]
    double dashpot = 0.0;  ///< u_mC, Maxwell dashpot displacement [m] (output only; not needed by the update)
};

/// The step constants of one direction for one dt (docs/theory/contact-models.md §1).
struct BurgersStepConstants {
    double kelvin_compliance = 0.0;  ///< s_k = dt/(2 Ck A) [m/N]
    double kelvin_factor = 0.0;      ///< B/A = 1 - 2 Kk s_k [-]
    double maxwell_flow = 0.0;       ///< m = dt/(2 Cm) [m/N]
    double c = 0.0;                  ///< C = s_k + 1/Km + m [m/N]
    double d = 0.0;                  ///< D = s_k - 1/Km + m [m/N]
};

inline BurgersStepConstants burgers_step_constants(const BurgersDirection& k, double dt) {
    BurgersStepConstants s;
    const double den = 2.0 * k.kelvin_viscosity + k.kelvin_stiffness * dt;  // 2 Ck A
    // den == 0 only for Ck = 0 and dt = 0: the instantaneous limit of a spring-only Kelvin section.
    s.kelvin_compliance = den > 0.0 ? dt / den : 1.0 / k.kelvin_stiffness;
    s.kelvin_factor = 1.0 - 2.0 * k.kelvin_stiffness * s.kelvin_compliance;
    s.maxwell_flow = dt / (2.0 * k.maxwell_viscosity);
    const double spring = 1.0 / k.maxwell_stiffness;
    s.c = s.kelvin_compliance + spring + s.maxwell_flow;
    s.d = s.kelvin_compliance - spring + s.maxwell_flow;
    return s;
}

/// Displacement of the network over the step if its force goes from f^n to f_new:
/// du(f_new) = C f_new + D f^n - (1 - B/A) u_k^n (the inverse of burgers_trial_force) [m].
inline double burgers_network_increment(const BurgersStepConstants& s, const BurgersDirection& k,
                                        const BurgersBranchState& b, double f_new) {
    return s.c * f_new + s.d * b.force - 2.0 * k.kelvin_stiffness * s.kelvin_compliance * b.kelvin;
}

/// f^{n+1} = [du + (1 - B/A) u_k^n - D f^n]/C for a displacement increment du [N]; pure.
inline double burgers_trial_force(const BurgersStepConstants& s, const BurgersDirection& k,
                                  const BurgersBranchState& b, double du) {
    return (du + 2.0 * k.kelvin_stiffness * s.kelvin_compliance * b.kelvin - s.d * b.force) / s.c;
}

/// Advances the internal state to the force f_new (the trial force, or a capped one after slip or
/// opening: docs/theory/contact-models.md §1 note 1, u_k is recomputed with the force actually carried). Returns the
/// energy dissipated by the two dashpots over the step, trapezoidal power
///     W = (mean Kelvin dashpot force) du_k + (mean f) du_mC  >= 0   [J],
/// which closes the discrete energy balance exactly: mean(f) du = dE_strain + W (+ slip work).
inline double burgers_commit(const BurgersStepConstants& s, const BurgersDirection& k, BurgersBranchState& b,
                             double f_new) {
    const double f_old = b.force, uk_old = b.kelvin;
    const double f_sum = f_old + f_new;
    const double uk_new = s.kelvin_factor * uk_old + s.kelvin_compliance * f_sum;
    const double du_dashpot = s.maxwell_flow * f_sum;
    const double kelvin_dashpot_sum = f_sum - k.kelvin_stiffness * (uk_old + uk_new);  // 2 x mean dashpot force
    b.force = f_new;
    b.kelvin = uk_new;
    b.dashpot += du_dashpot;
    return 0.5 * kelvin_dashpot_sum * (uk_new - uk_old) + 0.5 * f_sum * du_dashpot;
}

/// One displacement-controlled step of one direction: returns f^{n+1} [N] and advances the state.
/// `dissipated` (if given) receives the dashpot work of the step [J].
inline double burgers_step(const BurgersDirection& k, BurgersBranchState& b, double du, double dt,
                           double* dissipated = nullptr) {
    const BurgersStepConstants s = burgers_step_constants(k, dt);
    const double f = burgers_trial_force(s, k, b, du);
    const double w = burgers_commit(s, k, b, f);
    if (dissipated) *dissipated += w;
    return f;
}

/// One force-controlled step of a Burgers branch in parallel with a linear spring K3 (the BBM at one
/// contact; docs/theory/contact-models.md §2; K3 = 0 is a lone Burgers element under a prescribed force). Given the
/// total force F^{n+1} at the end of the step and the displacement u^n, returns the displacement
/// increment du such that K3 (u^n + du) + f^{n+1} = F^{n+1}, and advances the state. dt = 0 is the
/// exact instantaneous (elastic) response to a force jump (docs/theory/contact-models.md §1 note 2).
inline double burgers_force_controlled_step(const BurgersDirection& k, BurgersBranchState& b, double parallel_stiffness,
                                            double displacement, double total_force, double dt,
                                            double* dissipated = nullptr) {
    const BurgersStepConstants s = burgers_step_constants(k, dt);
    // f^{n+1} = (du - r)/C with r = D f^n - (1 - B/A) u_k^n; F = K3 (u + du) + f^{n+1}.
    const double r = burgers_network_increment(s, k, b, 0.0);
    const double du = (total_force - parallel_stiffness * displacement + r / s.c) / (parallel_stiffness + 1.0 / s.c);
    const double f = burgers_trial_force(s, k, b, du);
    const double w = burgers_commit(s, k, b, f);
    if (dissipated) *dissipated += w;
    return du;
}

/// Elastic energy of one direction: f^2/(2 Km) + Kk u_k^2/2 [J].
inline double burgers_strain_energy(const BurgersDirection& k, const BurgersBranchState& b) {
    return 0.5 * b.force * b.force / k.maxwell_stiffness + 0.5 * k.kelvin_stiffness * b.kelvin * b.kelvin;
}

/// What happens when the normal force would become tensile.
enum class BurgersTensionMode : std::uint8_t {
    None,     ///< PFC M_t = 1 (default): no tension; the network unloads to zero force and a gap opens
    Allowed,  ///< PFC M_t = 0: the normal force may become tensile; the contact stays active once touched
};

struct BurgersModel {
    static constexpr std::string_view name = "burgers";

    /// Material-level parameters. Either contact constants (normal.maxwell_stiffness > 0: the eight
    /// values of `normal` and `shear` are used as they are) or moduli (maxwell_modulus > 0), mapped per
    /// contact like the parallel bond (docs/theory/contact-models.md §1 note 4): K = E A/L, C = eta A/L with
    /// A = 2 lambda min(R1, R2) t and L = R1 + R2 (R2 and R2 for a ball-wall contact); shear constants
    /// = normal constants / shear_ratio. Viscous constants are divided by viscosity_divisor.
    struct Params {
        BurgersDirection normal;          ///< contact constants, normal [N/m, N s/m]; used when normal.maxwell_stiffness > 0
        BurgersDirection shear;           ///< contact constants, shear [N/m, N s/m]
        double kelvin_modulus = 0.0;      ///< E_K (analytic E1) [Pa]; moduli form when maxwell_modulus > 0
        double kelvin_viscosity = 0.0;    ///< eta_K (analytic eta1) [Pa s]
        double maxwell_modulus = 0.0;     ///< E_M (analytic E2) [Pa]
        double maxwell_viscosity = 0.0;   ///< eta_M (analytic eta2) [Pa s]
        double shear_ratio = 1.0;         ///< normal/shear ratio of stiffnesses and viscosities [-], moduli form
        double radius_multiplier = 1.0;   ///< lambda: contact radius r = lambda min(R1, R2) [-], moduli form
        double friction = 0.5;            ///< Coulomb coefficient mu [-]
        BurgersTensionMode tension_mode = BurgersTensionMode::None;
        /// Time scaling k (docs/theory/time-scale.md): every viscosity (N s/m or Pa s) is divided by it, so
        /// a run with divisor k runs the viscous history k times faster. Set by the creep protocol,
        /// not a scenario key. Default 1 [-].
        double viscosity_divisor = 1.0;
    };

    /// Per-contact constants and history.
    struct State {
        BurgersDirection normal_constants;  ///< per-contact constants, normal
        BurgersDirection shear_constants;   ///< per-contact constants, shear
        BurgersBranchState normal;          ///< normal network (f = fn while closed)
        BurgersBranchState shear;           ///< shear network (f = -fs)
        double normal_gap = 0.0;      ///< opening the normal network could not follow (tension mode None) [m], >= 0
        double mu = 0.0;              ///< [-]
        double fn = 0.0;              ///< normal force of the last update, compression > 0 [N]
        double fs = 0.0;              ///< shear force on body 2 along +t [N]
        double viscous_energy = 0.0;  ///< cumulative dashpot dissipation [J]
        double slip_energy = 0.0;     ///< cumulative frictional dissipation [J]
        BurgersTensionMode tension_mode = BurgersTensionMode::None;
        bool active = false;          ///< touching (or, tension Allowed, touched since creation)
        /// Implicit creep step in progress (burgers_creep_step.hpp; docs/creep-physical-time.md): while
        /// `on`, the network is a function of the committed state relaxed over the step, `start`, and of
        /// the total displacement since the step began (return mapping from the committed state), so
        /// the pseudo-cycles of an equilibrium solve never advance the dashpots themselves.
        struct CreepStep {
            BurgersBranchState normal_start, shear_start;  ///< Phi z of the committed state
            double normal_gain_f = 0.0, normal_gain_k = 0.0;  ///< df/du [N/m], du_k/du [-] over the step
            double shear_gain_f = 0.0, shear_gain_k = 0.0;
            double gap_start = 0.0;   ///< normal_gap when the step began [m]
            double dun = 0.0;         ///< overlap increment since the step began [m]
            double dus = 0.0;         ///< shear increment since the step began [m]
            double slip = 0.0;        ///< shear slip of the current trial [m]
            bool on = false;
        } step;
    };

    /// Reads the parameters from a scenario table (docs/models/burgers.md).
    static Params read(TableReader& table);
    static State create(const Params& p, const ContactGeometry& g);
    /// The named contact state, field by field (state_fields.hpp).
    static std::array<StateField<State>, 12> state_fields() {
        return {{
            StateField<State>{"fn", "N", [](const State& s, const NoColdState&) { return s.fn; }},
            StateField<State>{"fs", "N", [](const State& s, const NoColdState&) { return s.fs; }},
            StateField<State>{"active", "-", [](const State& s, const NoColdState&) { return s.active ? 1.0 : 0.0; }},
            StateField<State>{"normal_force", "N", [](const State& s, const NoColdState&) { return s.normal.force; }},
            StateField<State>{"normal_kelvin", "m", [](const State& s, const NoColdState&) { return s.normal.kelvin; }},
            StateField<State>{"normal_dashpot", "m", [](const State& s, const NoColdState&) { return s.normal.dashpot; }},
            StateField<State>{"shear_force", "N", [](const State& s, const NoColdState&) { return s.shear.force; }},
            StateField<State>{"shear_kelvin", "m", [](const State& s, const NoColdState&) { return s.shear.kelvin; }},
            StateField<State>{"shear_dashpot", "m", [](const State& s, const NoColdState&) { return s.shear.dashpot; }},
            StateField<State>{"normal_gap", "m", [](const State& s, const NoColdState&) { return s.normal_gap; }},
            StateField<State>{"viscous_energy", "J", [](const State& s, const NoColdState&) { return s.viscous_energy; }},
            StateField<State>{"slip_energy", "J", [](const State& s, const NoColdState&) { return s.slip_energy; }},
        }};
    }
    static ContactForce update(State& s, const ContactKinematics& k, double dt);
    /// update() during an implicit creep step: the same laws (no tension, Coulomb cap) evaluated from
    /// the step's start state and the total increment; dt plays no part.
    static ContactForce creep_step_update(State& s, const ContactKinematics& k);

    /// Tension None: never kept beyond the search range (it carries force only while overlapping, and
    /// an overlapping pair is always within the range). Tension Allowed: kept while active, like a
    /// bond, so that a tensile force never vanishes at an arbitrary separation.
    static bool persists(const State& s) { return s.active && s.tension_mode == BurgersTensionMode::Allowed; }
    /// Km,n + Km,s: the stiffest instantaneous response (1/C < Km for every dt; docs/theory/contact-models.md §1 note 3; docs/theory/time-integration.md §2).
    static double translational_stiffness(const State& s) {
        return s.normal_constants.maxwell_stiffness + s.shear_constants.maxwell_stiffness;
    }
    static double normal_stiffness(const State& s) { return s.normal_constants.maxwell_stiffness; }
    static double rotational_stiffness(const State&) { return 0.0; }
    /// f^2/(2 Km) + Kk u_k^2/2, normal and shear [J].
    static double strain_energy(const State& s, double overlap);
    static double dissipated_energy(const State& s) { return s.viscous_energy + s.slip_energy; }
    static double friction_energy(const State& s) { return s.slip_energy; }

    // Creep-step hook of the physical-time solver (contact_model.hpp, CreepStepModel).
    /// The committed state relaxes over h; the solve then evaluates the contact from it (burgers_creep_step.hpp).
    static void begin_creep_step(State& s, double h);
    /// The converged trial becomes the committed state; the step's dissipation is booked.
    static void end_creep_step(State& s);
    /// 1/|fastest eigenvalue| of the displacement-driven network over both directions
    /// (burgers_exponential.hpp) [s]: -(a + c + sqrt((a - c)^2 + 4 c Km/Ck))/2.
    static double shortest_viscous_time(const State& s) {
        auto fastest = [](const BurgersDirection& k) {
            const double a = k.maxwell_stiffness * (1.0 / k.kelvin_viscosity + 1.0 / k.maxwell_viscosity);
            const double c = k.kelvin_stiffness / k.kelvin_viscosity;
            const double rate = 0.5 * (a + c + std::sqrt((a - c) * (a - c) + 4.0 * c * k.maxwell_stiffness / k.kelvin_viscosity));
            return rate > 0.0 ? 1.0 / rate : std::numeric_limits<double>::infinity();
        };
        return std::min(fastest(s.normal_constants), fastest(s.shear_constants));
    }
    /// Viscous displacement (Kelvin + Maxwell dashpot) of the normal network [m].
    static double viscous_displacement(const State& s) { return s.normal.kelvin + s.normal.dashpot; }
    /// Touching: its network carries force and flows.
    static bool creeps(const State& s) { return s.active; }
};

/// Returns what is wrong with a parameter set, or an empty string if it is valid.
std::string validate(const BurgersModel::Params& p);

std::string_view to_string(BurgersTensionMode mode);

// ---- hot kernel, inline so the per-model force loop is one tight loop ----------------------------

inline ContactForce BurgersModel::update(State& s, const ContactKinematics& k, double dt) {
    const bool allowed = s.tension_mode == BurgersTensionMode::Allowed;
    if (!s.active) {
        if (k.overlap <= 0.0) return {};
        // First touch: start from the instantaneous elastic state f = Km overlap, u_k = 0, no shear
        // force (docs/theory/contact-models.md §1 note 2); the dashpots start flowing with the next step. A contact that
        // is created already overlapping thus carries the force of its overlap.
        s.active = true;
        s.normal = {s.normal_constants.maxwell_stiffness * k.overlap, 0.0, 0.0};
        s.shear = {};
        s.normal_gap = 0.0;
        s.fn = s.normal.force;
        s.fs = 0.0;
        if (s.step.on || k.trial != TrialStep::None) {
            // First touch inside an implicit creep step (also of a contact the search made during the
            // solve): elastic (dashpots locked) for the rest of the solve, so that the pseudo-cycles
            // never advance a dashpot.
            s.step.on = true;
            s.step.normal_start = s.normal;
            s.step.shear_start = {};
            s.step.normal_gain_f = s.normal_constants.maxwell_stiffness;
            s.step.shear_gain_f = s.shear_constants.maxwell_stiffness;
            s.step.normal_gain_k = s.step.shear_gain_k = 0.0;
            s.step.gap_start = s.step.dun = s.step.dus = s.step.slip = 0.0;
        }
        return {s.fn, 0.0, 0.0};
    }
    if (k.overlap <= 0.0 && !allowed) {
        // Separated: the contact carries nothing. The energy still stored in the springs (a Kelvin
        // spring left compressed) would be dissipated by its dashpot while it recovers: count it so.
        s.viscous_energy += burgers_strain_energy(s.normal_constants, s.normal) +
                            burgers_strain_energy(s.shear_constants, s.shear);
        s.normal = {};
        s.shear = {};
        s.normal_gap = 0.0;
        s.fn = 0.0;
        s.fs = 0.0;
        s.active = false;
        s.step.on = false;
        return {};
    }

    if (s.step.on) return creep_step_update(s, k);

    // Normal. The gap (tension None) is opening the network could not follow: the grains must close it
    // before the network is compressed again, so it is taken off the increment.
    const BurgersStepConstants cn = burgers_step_constants(s.normal_constants, dt);
    double fn = burgers_trial_force(cn, s.normal_constants, s.normal, k.dun - s.normal_gap);
    if (fn < 0.0 && !allowed) {
        // No tension: the network unloads to zero force (u_k recomputed with it, as after slip) and
        // what it cannot follow becomes the gap: gap' = gap - du + du_network(0) > 0.
        s.normal_gap += burgers_network_increment(cn, s.normal_constants, s.normal, 0.0) - k.dun;
        fn = 0.0;
    } else {
        s.normal_gap = 0.0;
    }
    s.viscous_energy += burgers_commit(cn, s.normal_constants, s.normal, fn);

    // Shear: network driven by dus (f = -fs), Coulomb cap |fs| <= mu fn.
    const BurgersStepConstants cs = burgers_step_constants(s.shear_constants, dt);
    double f = burgers_trial_force(cs, s.shear_constants, s.shear, k.dus);
    const double limit = fn > 0.0 ? s.mu * fn : 0.0;
    if (f > limit || f < -limit) {
        // Slip (docs/theory/contact-models.md §1 note 1, project choice): the network carries the capped force and its
        // internal state is advanced with it; the rest of the increment is slip, dissipated at the
        // mean network force (as in the linear model).
        const double capped = f > 0.0 ? limit : -limit;
        const double slip = k.dus - burgers_network_increment(cs, s.shear_constants, s.shear, capped);
        const double work = 0.5 * (s.shear.force + capped) * slip;
        s.slip_energy += work < 0.0 ? -work : work;
        f = capped;
    }
    s.viscous_energy += burgers_commit(cs, s.shear_constants, s.shear, f);

    s.fn = fn;
    s.fs = -f;
    return {s.fn, s.fs, 0.0};
}

inline ContactForce BurgersModel::creep_step_update(State& s, const ContactKinematics& k) {
    // The network state is linear in its displacement over the step: z = start + gain du_net
    // (burgers_exponential.hpp). Maxwell dashpot by compatibility du = du_k + df/Km + du_mC.
    auto advance = [](const BurgersBranchState& b0, double gain_f, double gain_k, double km, double du) {
        BurgersBranchState b;
        b.force = b0.force + gain_f * du;
        b.kelvin = b0.kelvin + gain_k * du;
        b.dashpot = b0.dashpot + du - gain_k * du - gain_f * du / km;
        return b;
    };
    auto& st = s.step;
    st.dun += k.dun;
    st.dus += k.dus;
    const bool allowed = s.tension_mode == BurgersTensionMode::Allowed;
    // Normal: the gap the network could not follow is taken off the total increment first.
    double du_n = st.dun - st.gap_start;
    double fn = st.normal_start.force + st.normal_gain_f * du_n;
    if (fn < 0.0 && !allowed) {
        const double du_free = -st.normal_start.force / st.normal_gain_f;  // network unloaded to f = 0
        s.normal_gap = du_free - du_n;
        du_n = du_free;
        fn = 0.0;
    } else {
        s.normal_gap = 0.0;
    }
    s.normal = advance(st.normal_start, st.normal_gain_f, st.normal_gain_k, s.normal_constants.maxwell_stiffness, du_n);
    s.normal.force = fn;
    // Shear (f = -fs), Coulomb cap |fs| <= mu fn: the capped force fixes the network increment; the
    // rest of the total increment is slip.
    double du_s = st.dus;
    double f = st.shear_start.force + st.shear_gain_f * du_s;
    const double limit = fn > 0.0 ? s.mu * fn : 0.0;
    st.slip = 0.0;
    if (f > limit || f < -limit) {
        f = f > 0.0 ? limit : -limit;
        du_s = (f - st.shear_start.force) / st.shear_gain_f;
        if (k.trial == TrialStep::Cascade) {
            // A load change or cascade: friction follows the solve's path (contact_kinematics.hpp).
            // The slip leaves the total increment for good, so a reversal starts elastic from the
            // capped force; its work is booked now. A cap from the committed state instead makes the
            // shear force a function of the displacements with dfs/dun != dfn/dus: not conservative,
            // and FIRE circulated a grain held only by sliding Burgers contacts without end
            // (docs/creep-physical-time.md, "Friction in the solves").
            const double slipped = st.dus - du_s;
            const double work = 0.5 * (s.shear.force + f) * slipped;
            s.slip_energy += work < 0.0 ? -work : work;
            st.dus = du_s;
        } else {
            st.slip = st.dus - du_s;
        }
    }
    s.shear = advance(st.shear_start, st.shear_gain_f, st.shear_gain_k, s.shear_constants.maxwell_stiffness, du_s);
    s.shear.force = f;
    s.fn = fn;
    s.fs = -f;
    return {s.fn, s.fs, 0.0};
}

}  // namespace creepdem
