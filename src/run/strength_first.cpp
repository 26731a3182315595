#include "run/strength_first.hpp"

#include <cstdio>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "io/text_file.hpp"
#include "protocols/uniaxial.hpp"

namespace creepdem {

namespace {

// The peak stress of a completed strength test's summary.json; nullopt if there is none.
std::optional<double> completed_strength(const std::filesystem::path& dir) {
    const std::filesystem::path file = dir / "summary.json";
    if (!std::filesystem::exists(file)) return std::nullopt;
    const nlohmann::json s = nlohmann::json::parse(read_text_file(file), nullptr, false);
    if (s.is_discarded() || s.value("status", "") != "completed") return std::nullopt;
    const auto results = s.find("results");
    if (results == s.end() || !results->contains("ucs_Pa") || !(*results)["ucs_Pa"].is_number()) return std::nullopt;
    return (*results)["ucs_Pa"].get<double>();
}

// The uniaxial (triaxial when confined) test of the creep scenario's specimen and contacts.
Scenario strength_scenario(const Scenario& creep) {
    const auto& c = std::get<CreepProtocolDef>(creep.protocol);
    UniaxialProtocolDef u;
    u.strain_rate = c.strength_strain_rate;
    u.relax_ratio = c.relax_ratio;
    u.relax_max_steps = c.relax_max_steps;
    u.confining_stress = c.confining_stress;
    Scenario s = creep;
    s.name = creep.name + "_strength";
    s.protocol = u;
    s.output.final_state = false;
    return s;
}

}  // namespace

StrengthFirst with_measured_strength(const Scenario& creep, const Specimen& specimen, const RecorderOptions& options) {
    const std::filesystem::path dir = strength_dir(options.dir);
    const auto& protocol = std::get<CreepProtocolDef>(creep.protocol);
    std::optional<double> strength = protocol.given_strength > 0.0 ? std::optional<double>(protocol.given_strength)
                                     : options.resume               ? completed_strength(dir)
                                                                    : std::nullopt;
    if (!strength) {
        std::fprintf(stderr, "%s: the specimen's strength first (a %s test at %g /s, into %s)\n", creep.name.c_str(),
                     protocol.confining_stress > 0.0 ? "triaxial" : "uniaxial", protocol.strength_strain_rate,
                     dir.string().c_str());
        RecorderOptions o = options;
        o.dir = dir;
        o.checkpoint.reset();  // short; run again if interrupted
        o.resume.reset();
        const int code = run_uniaxial(strength_scenario(creep), specimen, o);
        if (code != kExitOk) return {creep, code};  // interrupted (its summary says so)
        strength = completed_strength(dir);
        if (!strength) throw SimulationError(fmt::format("the strength test in {} did not complete", dir.string()));
    }
    if (!(*strength > 0.0)) throw SimulationError(fmt::format("the strength test in {} measured no strength", dir.string()));
    Scenario s = creep;
    auto& p = std::get<CreepProtocolDef>(s.protocol);
    for (std::size_t k = 0; k < p.stages.size(); ++k) p.stages[k].stress = p.stress_ratios[k] * *strength;
    p.measured_strength = *strength;
    return {s, 0};
}

}  // namespace creepdem
