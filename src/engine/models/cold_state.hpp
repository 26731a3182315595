#pragma once
// Hot and cold contact state (docs/dev/adding-a-contact-model.md, "Hot and cold state"). A model may keep
// the fields its kernel reads only on rare events (a slip, a break, a creep step) in a second struct,
// `Cold`, stored in its own column of the contact table, so that the force loop streams only the hot
// `State`: the bonded loop's speed at 1e5 grains and more follows the bytes it streams per contact
// (bench/README.md). A new contact's Cold part is always Cold{} (value-initialised).

namespace creepdem {

/// The cold part of a model that keeps all of its state hot.
struct NoColdState {};

template <class M>
concept HasColdState = requires { typename M::Cold; };

template <class M> struct ColdStateOfModel { using type = NoColdState; };
template <HasColdState M> struct ColdStateOfModel<M> { using type = typename M::Cold; };
/// The type of a model's cold column: M::Cold, or NoColdState.
template <class M> using ColdStateOf = typename ColdStateOfModel<M>::type;

}  // namespace creepdem
