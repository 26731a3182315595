#include "run/branch.hpp"

#include <sstream>
#include <utility>

#include <fmt/format.h>

#include "core/error.hpp"
#include "io/table_reader.hpp"
#include "record/checkpoint_file.hpp"
#include "run/resume.hpp"
#include "run/run_header.hpp"

namespace creepdem {

namespace {

// The parsed TOML of a scenario with its overrides applied.
toml::table table_of(const std::string& text, const std::string& file, const std::vector<std::string>& overrides) {
    toml::table t = parse_toml(text, file);
    apply_overrides(t, overrides);
    return t;
}

bool same_node(const toml::table& a, const toml::table& b, std::string_view key) {
    const toml::node* x = a.get(key);
    const toml::node* y = b.get(key);
    if (!x || !y) return x == y;
    if (x->is_table() && y->is_table()) return *x->as_table() == *y->as_table();
    if (x->is_array() && y->is_array()) return *x->as_array() == *y->as_array();
    return false;
}

double viscosity_divisor(const Scenario& s) {
    const auto* creep = std::get_if<CreepProtocolDef>(&s.protocol);
    return creep && creep->solver == "explicit" ? creep->time_scale : 1.0;
}

double confining_stress(const Scenario& s) {
    if (const auto* c = std::get_if<CreepProtocolDef>(&s.protocol)) return c->confining_stress;
    if (const auto* u = std::get_if<UniaxialProtocolDef>(&s.protocol)) return u->confining_stress;
    return 0.0;
}

}  // namespace

Specimen branch_specimen(const Scenario& branch) {
    const std::filesystem::path file = *branch.specimen->state;
    RunFile run = read_run_file(file);
    RunHeader& header = run.header;
    const Scenario source = parse_scenario(header.text, header.file, header.overrides);
    const toml::table a = table_of(header.text, header.file, header.overrides);
    const toml::table b = table_of(branch.text, branch.file, branch.overrides);
    auto differs = [&](const std::string& what) {
        throw InputError(fmt::format("{}: [specimen] state = '{}': {} differ from those of the test that left the state "
                                     "({}); its contacts carry that test's parameters, so a branch keeps them",
                                     branch.file, file.string(), what, header.file));
    };
    if (!same_node(a, b, "contacts")) differs("the [contacts] tables");
    if (!same_node(a, b, "flaws")) differs("the [[flaws]]");
    if (source.world.thickness != branch.world.thickness) differs("[simulation] thickness");
    if (viscosity_divisor(source) != viscosity_divisor(branch)) differs("the creep time scales (viscosities divided by k)");
    if ((confining_stress(source) > 0.0) != (confining_stress(branch) > 0.0)) differs("the side walls (confinement)");
    Specimen s = std::move(header.specimen);
    s.world_state = std::move(run.rest);
    return s;
}

}  // namespace creepdem
