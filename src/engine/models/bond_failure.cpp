#include "engine/models/bond_failure.hpp"

#include <string>
#include <vector>

#include "io/table_reader.hpp"

namespace creepdem {

std::string_view to_string(ShearStrengthLaw law) {
    switch (law) {
        case ShearStrengthLaw::Pfc: return "pfc";
        case ShearStrengthLaw::TensionCutoff: return "tension_cutoff";
        case ShearStrengthLaw::AsPrinted: return "as_printed";
    }
    return "unknown";
}

bool parse_shear_strength_law(std::string_view name, ShearStrengthLaw& law) {
    for (const ShearStrengthLaw l : {ShearStrengthLaw::Pfc, ShearStrengthLaw::TensionCutoff, ShearStrengthLaw::AsPrinted}) {
        if (name == to_string(l)) {
            law = l;
            return true;
        }
    }
    return false;
}

ShearStrengthLaw read_shear_strength_law(TableReader& table) {
    ShearStrengthLaw law = ShearStrengthLaw::Pfc;
    const std::string name = table.choice_or("shear_strength_law", "pfc", {"pfc", "tension_cutoff", "as_printed"});
    parse_shear_strength_law(name, law);
    return law;
}

}  // namespace creepdem
