#pragma once
// A model's named contact state, listed for outputs that show it field by field (the Python API's
// contact tables, docs/python.md): each field a name, its unit and a reader of one contact's state.
// Every model of the project's ModelList lists its fields (the DescribesState hook in
// contact_model.hpp); a model without the list does not compile into the Python module.

#include <array>
#include <cstddef>

#include "engine/models/cold_state.hpp"

namespace creepdem {

/// One named field of a contact: read from its hot State and, for a model with one, its Cold part.
template <class State, class Cold = NoColdState>
struct StateField {
    const char* name;                                 ///< column name, e.g. "bond_fn"
    const char* unit;                                 ///< SI unit, e.g. "N"
    double (*read)(const State& s, const Cold& c);    ///< the field of one contact (bool fields read as 0 or 1)
};

}  // namespace creepdem
