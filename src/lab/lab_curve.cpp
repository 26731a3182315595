#include "lab/lab_curve.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/excerpt.hpp"
#include "io/csv_reader.hpp"
#include "io/text_file.hpp"

namespace creepdem::lab {

namespace {

struct UnitWord {
    std::string_view word;
    double factor;  // multiply a value in this unit by factor to get SI
};

// Time to seconds, stress to pascals, strain to a fraction.
constexpr std::array kTimeUnits = {UnitWord{"s", 1.0}, UnitWord{"min", 60.0}, UnitWord{"h", 3600.0},
                                   UnitWord{"d", 86400.0}};
constexpr std::array kStressUnits = {UnitWord{"pa", 1.0}, UnitWord{"kpa", 1e3}, UnitWord{"mpa", 1e6},
                                     UnitWord{"gpa", 1e9}};
constexpr std::array kStrainUnits = {UnitWord{"fraction", 1.0},   UnitWord{"percent", 1e-2},
                                     UnitWord{"pct", 1e-2},       UnitWord{"permille", 1e-3},
                                     UnitWord{"microstrain", 1e-6}, UnitWord{"ue", 1e-6}};

struct Quantity {
    std::string_view name;                  // "time", "stress", "strain"
    std::vector<std::string_view> bases;    // accepted column names without unit
    std::string_view unit_list;             // for messages
};

const std::array<Quantity, 3>& quantities() {
    static const std::array<Quantity, 3> q = {
        Quantity{"time", {"time", "t"}, "s, min, h, d"},
        Quantity{"stress", {"stress", "axial_stress", "sigma"}, "Pa, kPa, MPa, GPa"},
        Quantity{"strain", {"strain", "axial_strain", "eps", "epsilon"},
                 "fraction, percent (or pct), permille, microstrain (or ue)"},
    };
    return q;
}

std::string lower(std::string_view s) {
    std::string out(s);
    std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return out;
}

struct ColumnMatch {
    std::size_t index = 0;     // 0-based column in the file
    std::string name;          // as in the header
    std::string unit;          // from the name, lower case; empty for a bare name
};

// Which quantity (0, 1, 2) a header name denotes, with the unit suffix; nullopt for other columns.
std::optional<std::pair<std::size_t, std::string>> classify(const std::string& header_name) {
    const std::string name = lower(header_name);
    for (std::size_t q = 0; q < quantities().size(); ++q) {
        for (const auto base : quantities()[q].bases) {
            if (name == base) return std::pair{q, std::string{}};
            if (name.size() > base.size() + 1 && name.starts_with(base) && name[base.size()] == '_') {
                return std::pair{q, name.substr(base.size() + 1)};
            }
        }
    }
    return std::nullopt;
}

}  // namespace

std::optional<double> unit_factor(std::string_view quantity, std::string_view unit) {
    const std::string u = lower(unit);
    auto find = [&](const auto& table) -> std::optional<double> {
        for (const auto& w : table) {
            if (w.word == u) return w.factor;
        }
        return std::nullopt;
    };
    if (quantity == "time") return find(kTimeUnits);
    if (quantity == "stress") return find(kStressUnits);
    if (quantity == "strain") {
        if (u == "%") return 1e-2;
        return find(kStrainUnits);
    }
    return std::nullopt;
}

LabCurve parse_lab_curve(std::string_view text, std::string_view source, const LabUnits& units) {
    // Only the candidate columns are read as numbers: any other column may hold text (sample names,
    // comments) and is ignored, as docs/calibration.md says.
    const CsvTable table = parse_csv(text, source, {}, [](std::string_view name) { return classify(std::string(name)).has_value(); });
    const std::array<const std::string*, 3> given = {&units.time, &units.stress, &units.strain};
    const std::array<std::string_view, 3> flags = {"--time-unit", "--stress-unit", "--strain-unit"};

    std::array<std::optional<ColumnMatch>, 3> found, unknown_unit;
    for (std::size_t c = 0; c < table.names.size(); ++c) {
        const auto cls = classify(table.names[c]);
        if (!cls) continue;
        const auto [q, unit] = *cls;
        const Quantity& quantity = quantities()[q];
        if (!unit.empty() && !unit_factor(quantity.name, unit)) {
            // Not this quantity after all (sigma_3_MPa, strain_rate_...), unless nothing else is.
            if (!unknown_unit[q]) unknown_unit[q] = ColumnMatch{c, table.names[c], unit};
            continue;
        }
        if (found[q]) {
            throw InputError(fmt::format("{}: columns '{}' (column {}) and '{}' (column {}) are both {}; expected one "
                                         "{} column",
                                         source, found[q]->name, found[q]->index + 1, table.names[c], c + 1,
                                         quantity.name, quantity.name));
        }
        found[q] = ColumnMatch{c, table.names[c], unit};
    }

    LabCurve curve;
    curve.source = std::string(source);
    std::array<double, 3> factor{};
    for (std::size_t q = 0; q < 3; ++q) {
        const Quantity& quantity = quantities()[q];
        if (!found[q] && unknown_unit[q]) {
            throw InputError(fmt::format("{}: column '{}' (column {}): unknown {} unit '{}'; expected one of {}", source,
                                         excerpt(unknown_unit[q]->name), unknown_unit[q]->index + 1, quantity.name,
                                         excerpt(unknown_unit[q]->unit), quantity.unit_list));
        }
        if (!found[q]) {
            throw InputError(fmt::format("{}: no {} column; expected a header name such as '{}_{}' (units: {}); the "
                                         "header has: {}",
                                         source, quantity.name, quantity.bases[0],
                                         q == 0 ? "h" : (q == 1 ? "MPa" : "percent"), quantity.unit_list,
                                         excerpt(fmt::format("{}", fmt::join(table.names, ", ")), 200)));
        }
        const std::string& flag_unit = *given[q];
        if (!found[q]->unit.empty() && !flag_unit.empty()) {
            throw InputError(fmt::format("{}: column '{}' already states its unit; drop {} {}", source,
                                         excerpt(found[q]->name), flags[q], excerpt(flag_unit)));
        }
        const std::string unit = found[q]->unit.empty() ? flag_unit : found[q]->unit;
        if (unit.empty()) {
            throw InputError(fmt::format("{}: column '{}' (column {}) has no unit; name it like '{}_<unit>' or give {} "
                                         "(one of {})",
                                         source, found[q]->name, found[q]->index + 1, found[q]->name, flags[q],
                                         quantity.unit_list));
        }
        const auto f = unit_factor(quantity.name, unit);
        if (!f) {
            throw InputError(fmt::format("{} {}: unknown {} unit; expected one of {}", flags[q], unit, quantity.name,
                                         quantity.unit_list));
        }
        factor[q] = *f;
    }
    curve.time_column = found[0]->name;
    curve.stress_column = found[1]->name;
    curve.strain_column = found[2]->name;
    curve.line_numbers = table.line_numbers;

    std::array<std::vector<double>*, 3> out = {&curve.time, &curve.stress, &curve.strain};
    for (std::size_t q = 0; q < 3; ++q) {
        const auto& column = table.columns[found[q]->index];
        out[q]->reserve(column.size());
        for (std::size_t r = 0; r < column.size(); ++r) {
            if (!std::isfinite(column[r])) {
                throw InputError(fmt::format("{}:{}: column '{}' (column {}): expected a finite number, got {}", source,
                                             table.line_numbers[r], found[q]->name, found[q]->index + 1, column[r]));
            }
            out[q]->push_back(column[r] * factor[q]);
        }
    }
    for (std::size_t r = 1; r < curve.size(); ++r) {
        if (!(curve.time[r] > curve.time[r - 1])) {
            const auto& column = table.columns[found[0]->index];
            throw InputError(fmt::format("{}:{}: column '{}' (column {}): time {} is not after {} on line {}; expected "
                                         "strictly increasing times",
                                         source, table.line_numbers[r], found[0]->name, found[0]->index + 1, column[r],
                                         column[r - 1], table.line_numbers[r - 1]));
        }
    }
    return curve;
}

LabCurve read_lab_curve(const std::filesystem::path& path, const LabUnits& units) {
    return parse_lab_curve(read_text_file(path), path.string(), units);
}

}  // namespace creepdem::lab
