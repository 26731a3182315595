#pragma once
// The contact-model seam (docs/dev/adding-a-contact-model.md). A model is a struct of static functions
// over its own Params and State; the World keeps one table per model of its list and folds over the
// list, so a model's force loop is one tight loop with no branching on type.
//
// ContactModel is what every model must have; the concepts after it are named optional hooks. Code
// that needs a hook folds over the model list and either uses it where a model has it, or fails to
// compile where a model must have it (static_assert) — it never skips a model silently.

#include <concepts>
#include <cstdint>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <variant>

#include "engine/contact_kinematics.hpp"
#include "engine/crack.hpp"
#include "engine/models/cold_state.hpp"
#include "engine/models/state_fields.hpp"

namespace creepdem {

class TableReader;

// ---- what every model has -----------------------------------------------------------------------------
//
// A model with a Cold part (engine/models/cold_state.hpp) takes it in the functions that need it, as
// (State&, Cold&); the World calls every model through the adapters below, which pass it where it exists.

template <class M>
concept ContactModel = requires(TableReader& table, const typename M::Params& p, const ContactGeometry& g,
                                typename M::State& s, const typename M::State& cs, ColdStateOf<M>& c,
                                const ColdStateOf<M>& cc, const ContactKinematics& k, double x) {
    { M::name } -> std::convertible_to<std::string_view>;           // the scenario's  model = "<name>"
    { M::read(table) } -> std::same_as<typename M::Params>;          // scenario keys -> Params
    { M::create(p, g) } -> std::same_as<typename M::State>;          // per-contact constants
    requires requires { { M::update(s, k, x) } -> std::same_as<ContactForce>; }     // the kernel (pure, own
        || requires { { M::update(s, c, k, x) } -> std::same_as<ContactForce>; };   // state only)
    { M::persists(cs) } -> std::same_as<bool>;                       // kept beyond the search skin?
    { M::translational_stiffness(cs) } -> std::convertible_to<double>;  // timestep estimate, servo gain
    { M::normal_stiffness(cs) } -> std::convertible_to<double>;      // its normal part (the wave speed)
    { M::rotational_stiffness(cs) } -> std::convertible_to<double>;
    { M::strain_energy(cs, x) } -> std::convertible_to<double>;      // energy balance [J]
    requires requires { { M::dissipated_energy(cs) } -> std::convertible_to<double>; }
        || requires { { M::dissipated_energy(cs, cc) } -> std::convertible_to<double>; };
    requires requires { { M::friction_energy(cs) } -> std::convertible_to<double>; }
        || requires { { M::friction_energy(cs, cc) } -> std::convertible_to<double>; };
    // Last forces (outputs, pictures): members fn, fs, or M::normal_force(s), M::shear_force(s) where
    // a model adds them up from its parts instead of keeping a copy in the hot state.
    requires requires { { M::normal_force(cs) } -> std::convertible_to<double>; } || requires { { cs.fn } -> std::convertible_to<double>; };
    requires requires { { M::shear_force(cs) } -> std::convertible_to<double>; } || requires { { cs.fs } -> std::convertible_to<double>; };
};

/// The normal force of the last update, compression > 0 [N] (M::normal_force where a model has it).
template <class M>
inline double normal_force_of(const typename M::State& s) {
    if constexpr (requires { M::normal_force(s); }) return M::normal_force(s);
    else return s.fn;
}
/// The shear force on body 2 along +t of the last update [N] (M::shear_force where a model has it).
template <class M>
inline double shear_force_of(const typename M::State& s) {
    if constexpr (requires { M::shear_force(s); }) return M::shear_force(s);
    else return s.fs;
}

/// The kernel of model M on one contact, its cold part passed where the model has one.
template <class M>
inline ContactForce update_contact(typename M::State& s, ColdStateOf<M>& c, const ContactKinematics& k, double dt) {
    if constexpr (HasColdState<M>) return M::update(s, c, k, dt);
    else return M::update(s, k, dt);
}

template <class M>
double dissipated_energy_of(const typename M::State& s, const ColdStateOf<M>& c) {
    if constexpr (HasColdState<M>) return M::dissipated_energy(s, c);
    else return M::dissipated_energy(s);
}

template <class M>
double friction_energy_of(const typename M::State& s, const ColdStateOf<M>& c) {
    if constexpr (HasColdState<M>) return M::friction_energy(s, c);
    else return M::friction_energy(s);
}

// ---- optional hooks ---------------------------------------------------------------------------------

/// Bonded creation (World::install_bonds, specimen genesis): a bond between grains with user ids.
/// The named state of a contact, field by field (state_fields.hpp): what the Python API's contact
/// tables show. Every model of the project's list has it (python/bindings/world.cpp asserts it).
template <class M>
concept DescribesState = requires { M::state_fields(); };

template <class M>
concept BondedModel = requires(const typename M::Params& p, const ContactGeometry& g, std::uint32_t id) {
    { M::create_bonded(p, g, id, id) } -> std::same_as<typename M::State>;
};

/// Bond strain energy released by breakage, booked apart from the dashpots' energy.
template <class M>
concept HasFractureEnergy = requires(const typename M::State& s, const ColdStateOf<M>& c) {
    requires requires { { M::fracture_energy(s) } -> std::convertible_to<double>; }
        || requires { { M::fracture_energy(s, c) } -> std::convertible_to<double>; };
};

/// An intact bond between the two grains, drawn as a bond in the specimen pictures.
template <class M>
concept HasBondState = requires(const typename M::State& s) {
    { M::bond_intact(s) } -> std::same_as<bool>;
};

/// A bond that carries a moment (the parallel bond's M_bar), shown in the VTK contacts [N m].
template <class M>
concept HasBondMoment = HasBondState<M> && requires(const typename M::State& s) {
    { M::bond_moment(s) } -> std::convertible_to<double>;
};

/// Bond failures located in time by the physical-time creep solver: how close the bond is to breaking
/// (>= 1 exactly when update() breaks it) and a break made now, in the mode nearer its strength.
template <class M>
concept LocatesBondFailure = HasBondState<M> && requires(typename M::State& s, const typename M::State& cs,
                                                         ColdStateOf<M>& c) {
    { M::failure_ratio(cs) } -> std::convertible_to<double>;
    requires requires { { M::force_break(s) } -> std::same_as<void>; }
        || requires { { M::force_break(s, c) } -> std::same_as<void>; };
};

/// Trial steps of the physical-time solver (World::set_trial_step): a law with a path-dependent part
/// (friction, a dashpot) keeps the state committed when the step began and evaluates every
/// pseudo-cycle of the equilibrium solve from it and the total increment (a return mapping); the end
/// commits the converged trial and books its dissipation. A model without this hook must be
/// path-independent over a solve (an elastic law).
template <class M>
concept TrialStepModel = requires(typename M::State& s, ColdStateOf<M>& c, double h) {
    requires requires {                                      // h: the creep step [s], 0 with the clock frozen
        { M::begin_creep_step(s, h) } -> std::same_as<void>;
        { M::end_creep_step(s) } -> std::same_as<void>;
    } || requires {
        { M::begin_creep_step(s, c, h) } -> std::same_as<void>;
        { M::end_creep_step(s, c) } -> std::same_as<void>;
    };
};

/// Creep steps of the physical-time solver: the state advances exactly over a step h while the
/// equilibrium solve runs, then commits (engine/models/burgers_creep_step.hpp).
template <class M>
concept CreepStepModel = TrialStepModel<M> && requires(const typename M::State& cs) {
    { M::shortest_viscous_time(cs) } -> std::convertible_to<double>;   // [s]
    { M::viscous_displacement(cs) } -> std::convertible_to<double>;    // the normal dashpots' [m]
    { M::creeps(cs) } -> std::same_as<bool>;                           // carries viscous flow now
};

/// Stiffness scaling (calibration): every modulus and stiffness of a parameter set times a factor,
/// the ratios between them kept.
template <class M>
concept ScalesModuli = requires(typename M::Params& p, double factor) {
    { M::scale_moduli(p, factor) } -> std::same_as<void>;
};

/// Strength scaling (calibration): the bond strengths of a parameter set times a factor.
template <class M>
concept ScalesStrengths = requires(typename M::Params& p, double factor) {
    { M::scale_strengths(p, factor) } -> std::same_as<void>;
};

template <class M>
double fracture_energy_of(const typename M::State& s, const ColdStateOf<M>& c) {
    if constexpr (!HasFractureEnergy<M>) return 0.0;
    else if constexpr (HasColdState<M>) return M::fracture_energy(s, c);
    else return M::fracture_energy(s);
}

template <class M>
void force_break_of(typename M::State& s, ColdStateOf<M>& c) {
    if constexpr (HasColdState<M>) M::force_break(s, c);
    else M::force_break(s);
}

template <class M>
void begin_creep_step_of(typename M::State& s, ColdStateOf<M>& c, double h) {
    if constexpr (HasColdState<M>) M::begin_creep_step(s, c, h);
    else M::begin_creep_step(s, h);
}

template <class M>
void end_creep_step_of(typename M::State& s, ColdStateOf<M>& c) {
    if constexpr (HasColdState<M>) M::end_creep_step(s, c);
    else M::end_creep_step(s);
}

// ---- model lists --------------------------------------------------------------------------------------

template <class Models> struct ModelSpecOf;
/// A model with its parameters, as read from a scenario: the alternative's index is the model's index in
/// the list.
template <class... M> struct ModelSpecOf<std::tuple<M...>> {
    static_assert((ContactModel<M> && ...), "every entry of a model list must satisfy ContactModel");
    using type = std::variant<typename M::Params...>;
};

/// Index in `Models` of the model whose Params is P.
template <class Models, class P, std::size_t I = 0>
constexpr std::size_t model_index_of_params() {
    static_assert(I < std::tuple_size_v<Models>, "parameter type is not the Params of a model in the list");
    if constexpr (std::is_same_v<P, typename std::tuple_element_t<I, Models>::Params>) return I;
    else return model_index_of_params<Models, P, I + 1>();
}

/// Calls f(std::integral_constant<I>, model-type tag) for every model of the list, in order.
template <class Models, class F>
constexpr void for_each_model(F&& f) {
    [&]<std::size_t... I>(std::index_sequence<I...>) {
        (f(std::integral_constant<std::size_t, I>{}, std::type_identity<std::tuple_element_t<I, Models>>{}), ...);
    }(std::make_index_sequence<std::tuple_size_v<Models>>{});
}

}  // namespace creepdem
