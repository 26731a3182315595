#pragma once
// A model's named contact state, listed for outputs that show it field by field (the Python API's
// contact tables, docs/python.md): each field a name, its unit and a reader of one contact's State.
// Every model of the project's ModelList lists its fields (the DescribesState hook in
// contact_model.hpp); a model without the list does not compile into the Python module.

#include <array>
#include <cstddef>

namespace creepdem {

template <class State>
struct StateField {
    const char* name;                    ///< column name, e.g. "bond_fn"
    const char* unit;                    ///< SI unit, e.g. "N"
    double (*read)(const State& s);      ///< the field of one contact (bool fields read as 0 or 1)
};

}  // namespace creepdem
