#include "specimen/specimen.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "io/csv_reader.hpp"
#include "io/fnv1a.hpp"
#include "io/history_table.hpp"
#include "io/json_summary.hpp"
#include "io/text_file.hpp"

namespace creepdem {

Specimen specimen_from_world(const World& world, double x_min, double y_min, double x_max, double y_max) {
    const ParticleStore& p = world.particles();
    Specimen s;
    s.thickness = world.settings().thickness;
    s.x_min = x_min; s.y_min = y_min; s.x_max = x_max; s.y_max = y_max;
    s.id = p.id;
    s.x = p.x;
    s.y = p.y;
    s.radius = p.radius;
    s.density = p.density;
    s.group = p.group;
    return s;
}

void add_specimen_to_world(const Specimen& s, World& world) {
    CREEPDEM_ASSERT(world.particles().size() == 0);
    for (std::size_t k = 0; k < s.size(); ++k) world.add_particle(s.x[k], s.y[k], s.radius[k], s.density[k], s.group[k]);
    world.particles().id = s.id;
}

void save_specimen(const Specimen& s, const std::filesystem::path& csv) {
    HistoryTable t({"id", "x", "y", "radius", "density", "group"});
    t.set_precision(17);  // exact round trip: a reloaded specimen has the same contacts and bonds
    for (std::size_t k = 0; k < s.size(); ++k) {
        t.add_row({static_cast<double>(s.id[k]), s.x[k], s.y[k], s.radius[k], s.density[k],
                   static_cast<double>(s.group[k])});
    }
    const std::string text = t.to_csv();
    write_file_atomically(csv, text);
    nlohmann::json j = {{"format", "creepdem specimen 1"},
                        {"particles_file", csv.filename().string()},
                        {"particles", s.size()},
                        {"particles_fnv1a", hash_hex(fnv1a_64(text))},  // ties the pair together (load_specimen)
                        {"thickness_m", s.thickness},
                        {"box_m", {s.x_min, s.y_min, s.x_max, s.y_max}},
                        {"genesis", s.genesis}};
    write_json_atomically(std::filesystem::path(csv).replace_extension(".json"), j);
}

Specimen load_specimen(const std::filesystem::path& csv) {
    const auto json_path = std::filesystem::path(csv).replace_extension(".json");
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(read_text_file(json_path));
    } catch (const nlohmann::json::exception& e) {
        throw InputError(fmt::format("{}: not a creepdem specimen description: {}", json_path.string(), e.what()));
    }
    Specimen s;
    try {
        if (j.at("format") != "creepdem specimen 1") throw InputError(fmt::format("{}: unknown format", json_path.string()));
        s.thickness = j.at("thickness_m").get<double>();
        if (!(s.thickness > 0.0) || !std::isfinite(s.thickness))
            throw InputError(fmt::format("{}: thickness_m: expected a finite number > 0, got {}", json_path.string(), s.thickness));
        const auto box = j.at("box_m").get<std::vector<double>>();
        if (box.size() != 4) throw InputError(fmt::format("{}: box_m must have 4 numbers", json_path.string()));
        s.x_min = box[0]; s.y_min = box[1]; s.x_max = box[2]; s.y_max = box[3];
        for (double v : box)
            if (!std::isfinite(v)) throw InputError(fmt::format("{}: box_m: expected finite numbers", json_path.string()));
        if (!(s.x_max > s.x_min) || !(s.y_max > s.y_min))
            throw InputError(fmt::format("{}: box_m: expected [x_min, y_min, x_max, y_max] with max > min", json_path.string()));
        if (!j.contains("particles") || !j["particles"].is_number_unsigned())
            throw InputError(fmt::format("{}: particles: expected the number of particles (an integer >= 0)", json_path.string()));
        s.genesis = j.value("genesis", nlohmann::json::object());
        if (s.genesis.is_null()) s.genesis = nlohmann::json::object();
        if (!s.genesis.is_object()) throw InputError(fmt::format("{}: genesis: expected an object", json_path.string()));
        if (j.contains("particles_fnv1a") && !j["particles_fnv1a"].is_string())
            throw InputError(fmt::format("{}: particles_fnv1a: expected a string", json_path.string()));
    } catch (const nlohmann::json::exception& e) {
        throw InputError(fmt::format("{}: {}", json_path.string(), e.what()));
    }
    const std::string text = read_text_file(csv);
    if (j.contains("particles_fnv1a") && j["particles_fnv1a"].get<std::string>() != hash_hex(fnv1a_64(text))) {
        throw SpecimenOutOfStep(fmt::format("{} and {} are out of step: the CSV is not the one the JSON describes (a run "
                                            "killed between writing them, or files from two specimens)",
                                            csv.string(), json_path.string()));
    }
    const std::vector<std::string> cols = {"id", "x", "y", "radius", "density", "group"};
    const CsvTable t = parse_csv(text, csv.string(), cols);
    const auto id = t.column("id"), x = t.column("x"), y = t.column("y"), r = t.column("radius"),
               rho = t.column("density"), g = t.column("group");
    for (std::size_t k = 0; k < t.num_rows(); ++k) {
        if (!(r[k] > 0.0) || !(rho[k] > 0.0) || !std::isfinite(r[k]) || !std::isfinite(rho[k]) || !std::isfinite(x[k]) ||
            !std::isfinite(y[k]) || id[k] < 0 ||
            g[k] < 0 || id[k] != std::floor(id[k]) || g[k] != std::floor(g[k])) {
            throw InputError(fmt::format("{}:{}: invalid particle (radius and density must be finite and > 0, id and group "
                                         "non-negative integers, positions finite)", csv.string(), t.line_numbers[k]));
        }
        s.id.push_back(static_cast<std::uint32_t>(id[k]));
        s.x.push_back(x[k]);
        s.y.push_back(y[k]);
        s.radius.push_back(r[k]);
        s.density.push_back(rho[k]);
        s.group.push_back(static_cast<std::uint32_t>(g[k]));
    }
    if (j.value("particles", std::size_t{0}) != s.size()) {
        throw InputError(fmt::format("{}: has {} particles but {} says {} (files from different specimens?)",
                                     csv.string(), s.size(), json_path.string(), j.value("particles", 0)));
    }
    return s;
}

void keep_grains(Specimen& s, const std::vector<bool>& keep) {
    if (keep.size() != s.size())
        throw InputError(fmt::format("keep: expected one entry per grain ({}), got {}", s.size(), keep.size()));
    std::size_t n = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (!keep[i]) continue;
        s.id[n] = s.id[i];
        s.x[n] = s.x[i];
        s.y[n] = s.y[i];
        s.radius[n] = s.radius[i];
        s.density[n] = s.density[i];
        s.group[n] = s.group[i];
        ++n;
    }
    for (auto* v : {&s.x, &s.y, &s.radius, &s.density}) v->resize(n);
    s.id.resize(n);
    s.group.resize(n);
}

void fit_box_to_grains(Specimen& s) {
    if (s.size() == 0) throw InputError("the specimen has no grains left");
    s.x_min = s.y_min = std::numeric_limits<double>::infinity();
    s.x_max = s.y_max = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < s.size(); ++i) {
        s.x_min = std::min(s.x_min, s.x[i] - s.radius[i]);
        s.y_min = std::min(s.y_min, s.y[i] - s.radius[i]);
        s.x_max = std::max(s.x_max, s.x[i] + s.radius[i]);
        s.y_max = std::max(s.y_max, s.y[i] + s.radius[i]);
    }
}

Specimen trimmed_to_disc(const Specimen& s) {
    Specimen disc = s;
    const double cx = 0.5 * (s.x_min + s.x_max), cy = 0.5 * (s.y_min + s.y_max);
    const double r = 0.5 * std::min(s.width(), s.height());
    std::vector<bool> keep(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) keep[i] = std::hypot(s.x[i] - cx, s.y[i] - cy) + s.radius[i] <= r;
    keep_grains(disc, keep);
    fit_box_to_grains(disc);
    return disc;
}

}  // namespace creepdem
