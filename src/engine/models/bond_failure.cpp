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

namespace {
constexpr ShearStrengthLaw kLaws[] = {ShearStrengthLaw::Pfc, ShearStrengthLaw::TensionCutoff, ShearStrengthLaw::AsPrinted};
}  // namespace

bool parse_shear_strength_law(std::string_view name, ShearStrengthLaw& law) {
    for (const ShearStrengthLaw l : kLaws) {
        if (name == to_string(l)) {
            law = l;
            return true;
        }
    }
    return false;
}

ShearStrengthLaw read_shear_strength_law(TableReader& table) {
    ShearStrengthLaw law = ShearStrengthLaw::Pfc;
    std::vector<std::string> names;  // the scenario's choices are the laws' own names
    for (const ShearStrengthLaw l : kLaws) names.emplace_back(to_string(l));
    const std::string name = table.choice_or("shear_strength_law", names.front(), names);
    parse_shear_strength_law(name, law);
    return law;
}

}  // namespace creepdem
