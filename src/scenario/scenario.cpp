#include "scenario/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "core/error.hpp"
#include "io/fnv1a.hpp"
#include "io/text_file.hpp"
#include "io/table_reader.hpp"

namespace creepdem {

namespace {

// Reads [contacts.<which>]: "model" picks the entry of ModelList by name, the rest is that model's.
ModelSpec read_model_spec(TableReader& t) {
    std::vector<std::string> names;
    std::apply([&](auto... m) { (names.emplace_back(decltype(m)::name), ...); }, ModelList{});
    const std::string name = t.choice("model", names);
    std::optional<ModelSpec> spec;
    std::apply([&](auto... m) {
        ((name == decltype(m)::name ? (void)(spec = ModelSpec(decltype(m)::read(t))) : (void)0), ...);
    }, ModelList{});
    t.finish();
    return *spec;
}

void read_simulation(TableReader& t, Scenario& s) {
    WorldSettings& w = s.world;
    w.thickness = t.number_or("thickness", 1.0, Range::positive());
    w.gravity = t.vec2_or("gravity", {0.0, 0.0});
    w.local_damping = t.number_or("local_damping", 0.7, Range::unit_interval_open_top());
    // "auto" (critical estimate x safety, re-evaluated at every contact search) or a fixed value [s].
    w.timestep = t.number_or_keyword("timestep", "auto", Range::positive()).value_or(0.0);
    s.where["simulation.timestep"] = t.where_of("timestep");
    s.timestep_unchecked = t.boolean_or("timestep_unchecked", false);
    w.timestep_safety = t.number_or("timestep_safety", 0.8, {0.0, 1.0, true, false});
    w.search_skin = t.number_or("search_skin", 0.0, Range::non_negative());
    w.threads = static_cast<int>(t.integer_or("threads", 0, 0, 1024));
    s.seed = static_cast<std::uint64_t>(t.integer_or("seed", 1, 0, INT64_MAX));
}

void read_walls(TableReader& root, Scenario& s) {
    if (auto box = root.optional_table("box")) {
        const double w = box->number("width", Range::positive());
        const double h = box->number("height", Range::positive());
        const Vec2 o = box->vec2_or("origin", {0.0, 0.0});
        box->finish();
        s.walls.push_back({"bottom", o, {o.x + w, o.y}, {}, {}, {}, 0.0});
        s.walls.push_back({"right", {o.x + w, o.y}, {o.x + w, o.y + h}, {}, {}, {}, 0.0});
        s.walls.push_back({"top", {o.x + w, o.y + h}, {o.x, o.y + h}, {}, {}, {}, 0.0});
        s.walls.push_back({"left", {o.x, o.y + h}, o, {}, {}, {}, 0.0});
    }
    for (auto& t : root.array_of_tables("walls")) {
        Wall w;
        w.name = t.string("name");
        w.p0 = t.vec2("from");
        w.p1 = t.vec2("to");
        w.velocity = t.vec2_or("velocity", {0.0, 0.0});
        if (length(w.p1 - w.p0) <= 0.0) t.fail("to", "a wall needs two distinct end points");
        for (const auto& other : s.walls)
            if (other.name == w.name) t.fail("name", fmt::format("wall name '{}' is used twice", w.name));
        t.finish();
        s.walls.push_back(w);
    }
}

void read_particles(TableReader& t, Scenario& s) {
    const std::string generator = t.choice("generator", {"random"});
    RandomParticlesDef p;
    p.count = static_cast<std::uint64_t>(t.integer("count", 1, 50'000'000));
    p.radius_min = t.number("radius_min", Range::positive());
    p.radius_max = t.number("radius_max", Range::positive());
    if (p.radius_max < p.radius_min) t.fail("radius_max", "must be >= radius_min");
    p.density = t.number_or("density", 2600.0, Range::positive());
    p.velocity = t.vec2_or("velocity", {0.0, 0.0});
    if (t.has("region")) {
        const auto r = t.numbers("region");
        if (r.size() != 4 || r[2] <= r[0] || r[3] <= r[1]) {
            t.fail("region", "expected [x_min, y_min, x_max, y_max] with x_max > x_min and y_max > y_min");
        }
        p.x_min = r[0]; p.y_min = r[1]; p.x_max = r[2]; p.y_max = r[3];
    } else if (s.walls.size() >= 4 && s.walls[0].name == "bottom") {
        // Default region: the [box].
        p.x_min = s.walls[0].p0.x; p.y_min = s.walls[0].p0.y;
        p.x_max = s.walls[1].p1.x; p.y_max = s.walls[1].p1.y;
    } else {
        t.fail("region", "missing: give region = [x_min, y_min, x_max, y_max] (or a [box])");
    }
    if (p.x_max - p.x_min < 2.0 * p.radius_max || p.y_max - p.y_min < 2.0 * p.radius_max) {
        t.fail("region", "is smaller than one disk of radius_max");
    }
    // Random sequential placement jams at a covered fraction of ~0.547 for equal disks (Hinrichsen,
    // Feder & Jossang 1986): asking for more would only exhaust the placement attempts.
    const double mean_area = std::numbers::pi * (p.radius_min * p.radius_min + p.radius_min * p.radius_max +
                                                 p.radius_max * p.radius_max) / 3.0;  // E[pi r^2], r uniform
    const double region = (p.x_max - p.x_min) * (p.y_max - p.y_min);
    constexpr double kJamming = 0.547;
    if (static_cast<double>(p.count) * mean_area > kJamming * region) {
        t.fail("count", fmt::format("{} disks of radius {:g}-{:g} m cover {:.3g} m^2, more than random placement can fit in "
                                    "the region's {:.3g} m^2 (at most a fraction {} of it): about {} fit",
                                    p.count, p.radius_min, p.radius_max, static_cast<double>(p.count) * mean_area, region,
                                    kJamming, static_cast<std::uint64_t>(kJamming * region / mean_area)));
    }
    t.finish();
    s.random_particles = p;
}

// The keys of a test loaded by a strain ramp after a relaxation (uniaxial, brazilian).
template <class Protocol>
void read_ramp_keys(TableReader& t, Protocol& p) {
    p.strain_rate = t.number_or("strain_rate", p.strain_rate, Range::positive());
    p.stop_fraction = t.number_or("stop_fraction", p.stop_fraction, {0.0, 1.0, true, true});
    p.max_strain = t.number_or("max_strain", p.max_strain, {0.0, 1.0, true, true});
    p.max_steps = static_cast<std::uint64_t>(t.integer_or("max_steps", 0, 0, INT64_MAX));
    p.ramp_steps = static_cast<std::uint64_t>(t.integer_or("ramp_steps", static_cast<std::int64_t>(p.ramp_steps), 0, INT64_MAX));
    p.relax_ratio = t.number_or("relax_ratio", p.relax_ratio, Range::positive());
    p.relax_max_steps = static_cast<std::uint64_t>(t.integer_or("relax_max_steps", static_cast<std::int64_t>(p.relax_max_steps), 0, INT64_MAX));
}

void read_uniaxial(TableReader& t, Scenario& s) {
    UniaxialProtocolDef p;
    read_ramp_keys(t, p);
    p.imbalance_warning = t.number_or("imbalance_warning", p.imbalance_warning, Range::positive());
    p.confining_stress = t.number_or("confining_stress", 0.0, Range::non_negative());
    p.solver = t.choice_or("solver", p.solver, {"explicit", "implicit"});
    if (p.solver == "implicit") {
        if (p.confining_stress > 0.0)
            t.fail("confining_stress", "the implicit (physical-time) uniaxial test is unconfined: remove confining_stress or use "
                                       "solver = \"explicit\"");
        p.strain_increment = t.number_or("strain_increment", p.strain_increment, {0.0, 0.01, true, false});
        p.event_strain_tolerance = t.number_or("event_strain_tolerance", p.event_strain_tolerance, {0.0, 0.01, true, false});
        p.equilibrium_tolerance = t.number_or("equilibrium_tolerance", p.equilibrium_tolerance, {0.0, 1.0, true, true});
        p.max_relaxation_cycles = static_cast<std::uint64_t>(
            t.integer_or("max_relaxation_cycles", static_cast<std::int64_t>(p.max_relaxation_cycles), 1, INT64_MAX));
        p.max_cascade_cycles = static_cast<std::uint64_t>(
            t.integer_or("max_cascade_cycles", static_cast<std::int64_t>(p.max_cascade_cycles), 1, INT64_MAX));
    }
    if (!s.specimen) t.fail("kind", "the uniaxial protocol needs a [specimen]");
    t.finish();
    s.protocol = p;
}

void read_creep(TableReader& t, Scenario& s) {
    CreepProtocolDef p;
    const bool by_ratio = t.has("stress_ratios");
    if (by_ratio && t.has("stresses"))
        t.fail("stress_ratios", "give either stresses [Pa] or stress_ratios (fractions of the specimen's strength), not both");
    // A fraction of the strength above 1 fails on loading; up to 1.5 is allowed to show it.
    const auto stresses = by_ratio ? t.numbers("stress_ratios", {0.0, 1.5, true, false}) : t.numbers("stresses", Range::positive());
    if (by_ratio) {
        p.stress_ratios = stresses;
        p.strength_strain_rate = t.number_or("strength_strain_rate", p.strength_strain_rate, Range::positive());
        p.given_strength = t.number_or("strength", 0.0, Range::positive());
    } else {
        for (const char* key : {"strength", "strength_strain_rate"})
            if (t.has(key)) t.fail(key, "applies to stress_ratios only (the stages' stresses are given in stresses)");
    }
    std::vector<double> durations;
    if (t.has("durations")) {
        durations = t.durations("durations", Range::positive());
        if (durations.size() != stresses.size()) {
            t.fail("durations", fmt::format("has {} entries but {} has {}", durations.size(),
                                            by_ratio ? "stress_ratios" : "stresses", stresses.size()));
        }
    } else {
        durations.assign(stresses.size(), t.duration("duration", Range::positive()));
    }
    for (std::size_t k = 0; k < stresses.size(); ++k) p.stages.push_back({by_ratio ? 0.0 : stresses[k], durations[k]});
    p.time_scale = t.number_or("time_scale", p.time_scale, Range::positive());
    p.servo_relaxation = t.number_or("servo_relaxation", p.servo_relaxation, {0.0, 1.0, true, true});
    p.servo_max_velocity = t.number_or("servo_max_velocity", p.servo_max_velocity, Range::positive());
    p.hold_tolerance = t.number_or("hold_tolerance", p.hold_tolerance, {0.0, 1.0, true, true});
    p.failure_strain = t.number_or("failure_strain", p.failure_strain, {0.0, 1.0, true, true});
    p.failure_rate_factor = t.number_or("failure_rate_factor", p.failure_rate_factor, {1.0, 1e12, true, false});
    p.rate_window = static_cast<std::uint64_t>(t.integer_or("rate_window", static_cast<std::int64_t>(p.rate_window), 1, 100000));
    p.max_steps = static_cast<std::uint64_t>(t.integer_or("max_steps", 0, 0, INT64_MAX));
    p.relax_ratio = t.number_or("relax_ratio", p.relax_ratio, Range::positive());
    p.relax_max_steps = static_cast<std::uint64_t>(t.integer_or("relax_max_steps", static_cast<std::int64_t>(p.relax_max_steps), 0, INT64_MAX));
    p.solver = t.choice_or("solver", p.solver, {"explicit", "implicit"});
    p.confining_stress = t.number_or("confining_stress", 0.0, Range::non_negative());
    if (p.solver == "implicit") {
        if (t.has("time_scale")) {
            t.fail("time_scale", "the implicit solver runs in physical time: remove time_scale (or use solver = \"explicit\")");
        }
        p.rate_tolerance = t.number_or("rate_tolerance", p.rate_tolerance, {0.0, 10.0, true, true});
        p.equilibrium_tolerance = t.number_or("equilibrium_tolerance", p.equilibrium_tolerance, {0.0, 1.0, true, true});
        p.event_time_tolerance = t.number_or("event_time_tolerance", p.event_time_tolerance, {0.0, 1.0, true, true});
        p.max_step_fraction = t.number_or("max_step_fraction", p.max_step_fraction, {0.0, 1.0, true, false});
        p.min_step_factor = t.number_or("min_step_factor", p.min_step_factor, Range::positive());
        p.max_relaxation_cycles = static_cast<std::uint64_t>(
            t.integer_or("max_relaxation_cycles", static_cast<std::int64_t>(p.max_relaxation_cycles), 1, INT64_MAX));
        p.max_cascade_cycles = static_cast<std::uint64_t>(
            t.integer_or("max_cascade_cycles", static_cast<std::int64_t>(p.max_cascade_cycles), 1, INT64_MAX));
        p.max_load_solves = static_cast<std::uint64_t>(
            t.integer_or("max_load_solves", static_cast<std::int64_t>(p.max_load_solves), 1, INT64_MAX));
    }
    if (!s.specimen) t.fail("kind", "the creep protocol needs a [specimen]");
    t.finish();
    s.protocol = p;
}

void read_brazilian(TableReader& t, Scenario& s) {
    BrazilianProtocolDef p;
    read_ramp_keys(t, p);
    if (!s.specimen) t.fail("kind", "the brazilian protocol needs a [specimen]");
    t.finish();
    s.protocol = p;
}

void read_specimen(TableReader& t, Scenario& s) {
    SpecimenDef d;
    if (t.has("state")) {
        // A branch of a finished test: its specimen, world and contact models come with the state.
        d.state = t.string("state");
        for (const char* other : {"file", "genesis"})
            if (t.has(other)) t.fail(other, "give either state (a finished test's final_state.bin) or file, not both");
        t.finish();
        s.specimen = d;
        return;
    }
    d.file = t.string("file");
    if (auto g = t.optional_table("genesis")) {
        GenesisDef gd;
        gd.width = g->number_or("width", gd.width, Range::positive());
        gd.height = g->number_or("height", gd.height, Range::positive());
        gd.radius_min = g->number_or("radius_min", gd.radius_min, Range::positive());
        gd.radius_max = g->number_or("radius_max", gd.radius_max, Range::positive());
        if (gd.radius_max < gd.radius_min) g->fail("radius_max", "must be >= radius_min");
        // The packing cannot place a grain in a box narrower than it (dense_packing.cpp): refused here,
        // at the key, rather than as a failed run.
        for (const auto& [key, size] : {std::pair{"width", gd.width}, std::pair{"height", gd.height}})
            if (!(size > 2.0 * gd.radius_max))
                g->fail(key, fmt::format("{:g} m holds no grain: expected more than 2 x radius_max = {:g} m",
                                         size, 2.0 * gd.radius_max));
        gd.density = g->number_or("density", gd.density, Range::positive());
        gd.porosity = g->number_or("porosity", gd.porosity, {0.05, 0.6, false, false});
        gd.effective_modulus = g->number_or("effective_modulus", gd.effective_modulus, Range::positive());
        gd.stiffness_ratio = g->number_or("stiffness_ratio", gd.stiffness_ratio, Range::positive());
        gd.friction = g->number_or("friction", gd.friction, Range::non_negative());
        gd.ratio_tolerance = g->number_or("ratio_tolerance", gd.ratio_tolerance, Range::positive());
        gd.isotropic_stress = g->number_or("isotropic_stress", gd.isotropic_stress, Range::positive());
        gd.isotropic_tolerance = g->number_or("isotropic_tolerance", gd.isotropic_tolerance, {0.0, 1.0, true, true});
        gd.min_contacts = static_cast<int>(g->integer_or("min_contacts", gd.min_contacts, 0, 6));
        gd.floater_max_growth = g->number_or("floater_max_growth", gd.floater_max_growth, Range::non_negative());
        gd.seed = static_cast<std::uint64_t>(g->integer_or("seed", static_cast<std::int64_t>(s.seed), 0, INT64_MAX));
        gd.thickness = s.world.thickness;
        g->finish();
        d.genesis = gd;
    }
    t.finish();
    s.specimen = d;
}

void read_protocol(TableReader& t, Scenario& s) {
    const std::string kind = t.choice("kind", {"settle", "uniaxial", "creep", "brazilian"});
    if (kind == "uniaxial") return read_uniaxial(t, s);
    if (kind == "creep") return read_creep(t, s);
    if (kind == "brazilian") return read_brazilian(t, s);
    SettleProtocolDef p;
    p.duration = t.number_or("duration", 0.0, Range::non_negative());
    p.max_steps = static_cast<std::uint64_t>(t.integer_or("max_steps", 0, 0, INT64_MAX));
    p.stop_unbalanced_ratio = t.number_or("stop_unbalanced_ratio", 0.0, Range::non_negative());
    p.min_duration = t.number_or("min_duration", 0.0, Range::non_negative());
    if (p.duration == 0.0 && p.max_steps == 0 && p.stop_unbalanced_ratio == 0.0) {
        t.fail("kind", "the settle protocol needs a limit: duration, max_steps or stop_unbalanced_ratio");
    }
    if (!s.random_particles) t.fail("kind", "the settle protocol needs [particles]");
    t.finish();
    s.protocol = p;
}

// [[flaws]] (docs/scenario.md): straight pre-existing flaws of a bonded specimen.
void read_flaws(TableReader& root, Scenario& s) {
    for (auto& t : root.array_of_tables("flaws")) {
        FlawSpec f;
        const Vec2 c = t.vec2("centre");
        f.centre_x = c.x;
        f.centre_y = c.y;
        f.length = t.number("length", Range::positive());
        f.angle_deg = t.number("angle_deg", Range::closed(-180.0, 180.0));
        f.width = t.number_or("width", 0.0, Range::non_negative());
        if (!s.specimen) t.fail("centre", "flaws need a bonded [specimen]");
        if (f.width == 0.0 && !s.flaw_joint) {
            t.fail("width", "a closed flaw (width = 0) needs the joint model: add [contacts.joint] with model = \"smooth_joint\"");
        }
        t.finish();
        s.flaws.push_back(f);
    }
}

void read_output(TableReader& t, Scenario& s) {
    OutputDef& o = s.output;
    o.dir = t.string_or("dir", "out/" + s.name);
    o.history_every = static_cast<std::uint64_t>(t.integer_or("history_every", 1000, 1, INT64_MAX));
    o.snapshot_every = static_cast<std::uint64_t>(t.integer_or("snapshot_every", 0, 0, INT64_MAX));
    o.vtk_frames = static_cast<std::uint32_t>(t.integer_or("vtk_frames", 20, 2, 100000));
    o.vtk = t.boolean_or("vtk", true);
    o.flush_seconds = t.number_or("flush_seconds", 10.0, Range::positive());
    o.checkpoint_every = t.number_or("checkpoint_every", o.checkpoint_every, Range::non_negative());
    o.final_state = t.boolean_or("final_state", o.final_state);
    t.finish();
}

// Values in range but out of scale for rock and soil: the usual slip is MPa written where Pa is meant
// ("tensile_strength = 30"). Warnings, not errors: a model material may be unusual on purpose.
struct PlausibleRange {
    const char* key;
    double low, high;
    const char* what;
};
constexpr PlausibleRange kPlausible[] = {
    {"effective_modulus", 1e5, 1e12, "a modulus of rock or soil"},
    {"bond_effective_modulus", 1e5, 1e12, "a modulus of rock or soil"},
    {"kelvin_modulus", 1e5, 1e12, "a modulus of rock or soil"},
    {"maxwell_modulus", 1e5, 1e12, "a modulus of rock or soil"},
    {"tensile_strength", 1e5, 1e12, "a strength of rock or soil"},
    {"cohesion", 1e5, 1e12, "a strength of rock or soil"},
    {"stresses", 1e3, 1e10, "a stress on a rock specimen"},
    {"confining_stress", 1e3, 1e10, "a stress on a rock specimen"},
    {"isotropic_stress", 1e3, 1e10, "a stress on a rock specimen"},
};

void plausibility_warnings(const toml::table& table, const std::string& path, const std::string& file,
                           std::vector<std::string>& out) {
    for (const auto& [k, node] : table) {
        const std::string key(k.str());
        const std::string name = path.empty() ? key : path + "." + key;
        if (const auto* sub = node.as_table()) {
            plausibility_warnings(*sub, name, file, out);
            continue;
        }
        if (const auto* array = node.as_array(); array && array->is_array_of_tables()) {
            for (std::size_t i = 0; i < array->size(); ++i)
                plausibility_warnings(*array->get(i)->as_table(), fmt::format("{}[{}]", name, i + 1), file, out);
            continue;
        }
        for (const PlausibleRange& r : kPlausible) {
            if (key != r.key) continue;
            auto check = [&](const toml::node& n) {
                const double v = n.value<double>().value_or(0.0);
                if (!(v > 0.0) || !std::isfinite(v) || (v >= r.low && v <= r.high)) return;
                out.push_back(fmt::format("{}: [{}] {} = {:g} Pa is out of scale for {} ({:g} to {:g} Pa){}", location_of(n, file),
                                          path, key, v, r.what, r.low, r.high,
                                          v < r.low ? fmt::format("; all values are SI (if {:g} MPa is meant, write {:g})", v, v * 1e6) : ""));
            };
            if (const auto* a = node.as_array()) {
                for (const auto& e : *a) check(e);
            } else {
                check(node);
            }
        }
    }
}

}  // namespace

Scenario parse_scenario(const std::string& text, const std::string& file, const std::vector<std::string>& overrides) {
    toml::table root_table = parse_toml(text, file);
    apply_overrides(root_table, overrides);
    TableReader root(root_table, file, "");
    Scenario s;
    s.file = file;
    s.text = text;
    s.overrides = overrides;
    s.name = root.string_or("name", std::filesystem::path(file).stem().string());
    if (s.name.empty() || s.name.find_first_of("/\\") != std::string::npos) {
        root.fail("name", "must be a non-empty name without slashes");
    }
    auto sim = root.table("simulation");
    read_simulation(sim, s);
    sim.finish();
    read_walls(root, s);
    auto particles = root.optional_table("particles");
    auto specimen = root.optional_table("specimen");
    if (particles && specimen) root.fail("specimen", "give either [particles] or [specimen], not both");
    if (!particles && !specimen) root.fail("particles", "missing: give [particles] (loose disks) or [specimen] (rock)");
    if (particles) read_particles(*particles, s);
    if (specimen) read_specimen(*specimen, s);
    auto contacts = root.table("contacts");
    auto ball_ball = contacts.table("ball_ball");
    s.ball_ball = read_model_spec(ball_ball);
    if (auto ball_wall = contacts.optional_table("ball_wall")) s.ball_wall = read_model_spec(*ball_wall);
    else s.ball_wall = s.ball_ball;
    if (auto bond = contacts.optional_table("bond")) {
        BondingDef b;
        b.bond = read_model_spec(*bond);
        b.gap_tolerance = contacts.number_or("bond_gap_tolerance", 0.0, Range::non_negative());
        if (auto creep = contacts.optional_table("creep")) {
            b.creep = read_model_spec(*creep);
            b.creep_group_radius = contacts.number_or("creep_group_radius", b.creep_group_radius, Range::positive());
            b.creep_rule = contacts.choice_or("creep_contacts", b.creep_rule, {"either", "both"});
        }
        s.bonding = b;
    }
    if (auto joint = contacts.optional_table("joint")) {
        if (joint->has("joint_angle_deg")) {
            joint->fail("joint_angle_deg", "is set by each closed flaw's angle_deg ([[flaws]]); remove it here");
        }
        s.flaw_joint = read_model_spec(*joint);
        if (!std::holds_alternative<SmoothJointModel::Params>(*s.flaw_joint)) {
            joint->fail("model", "the flaws' joint model must be \"smooth_joint\"");
        }
    }
    contacts.finish();
    read_flaws(root, s);
    if (s.flaw_joint && std::none_of(s.flaws.begin(), s.flaws.end(), [](const FlawSpec& f) { return f.width == 0.0; })) {
        contacts.fail("joint", "is given but no closed flaw (width = 0) in [[flaws]] uses it");
    }
    auto protocol = root.table("protocol");
    read_protocol(protocol, s);
    if (auto output = root.optional_table("output")) {
        read_output(*output, s);
    } else {
        s.output.dir = "out/" + s.name;
    }
    root.finish();
    plausibility_warnings(root_table, "", file, s.warnings);
    return s;
}

Scenario read_scenario(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
    return parse_scenario(read_text_file(file), file.string(), overrides);
}

void check_runnable(World& world, const Scenario& s) {
    world.timestep();  // the first contact search; a non-finite critical timestep throws there
    const double critical = world.critical_timestep();
    if (s.world.timestep > 0.0 && s.world.timestep > critical && !s.timestep_unchecked) {
        const auto w = s.where.find("simulation.timestep");
        throw InputError(fmt::format(
            "{}: [simulation] timestep: {:g} s is above the critical timestep {:g} s of this assembly: the run would be "
            "unstable (grains tunnel through each other and the walls). Use timestep = \"auto\" or a value below {:g} s, "
            "or set timestep_unchecked = true if you know why it is safe",
            w == s.where.end() ? s.file : w->second, s.world.timestep, critical, critical));
    }
}

std::uint64_t scenario_identity(const Scenario& s) {
    std::uint64_t h = fnv1a_64(s.text);
    for (const std::string& o : s.overrides) h = fnv1a_64("\n--set " + o, h);
    return h;
}

InputError locate_key_error(const Scenario& s, const KeyedInputError& e) {
    const std::vector<std::string> parts = split_dotted_key(e.key());
    std::string table;
    for (std::size_t k = 0; k + 1 < parts.size(); ++k) table += (k ? "." : "") + parts[k];
    const std::string named = fmt::format("[{}] {}: {}", table, parts.back(), e.what());
    try {
        toml::table root = parse_toml(s.text, s.file);
        apply_overrides(root, s.overrides);
        // The deepest node of the key's path that the file (or an override) has: the key itself, or
        // the table it would be in when it was left to its default. A number is an array index.
        const toml::node* deepest = nullptr;
        const toml::node* node = &root;
        for (const std::string& part : parts) {
            const toml::node* next = nullptr;
            if (const auto* t = node->as_table()) next = t->get(part);
            else if (const auto* a = node->as_array(); a && !part.empty() && part.find_first_not_of("0123456789") == std::string::npos)
                next = a->get(static_cast<std::size_t>(std::stoul(part)));
            if (!next) break;
            deepest = node = next;
        }
        if (deepest) return InputError(fmt::format("{}: {}", location_of(*deepest, s.file), named));
    } catch (const InputError&) {
        // The text parsed when the scenario was read; if it no longer does, say what is known.
    }
    return InputError(fmt::format("{}: {}", s.file, named));
}

}  // namespace creepdem
