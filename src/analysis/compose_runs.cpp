#include "analysis/compose_runs.hpp"

#include <cmath>
#include <iterator>
#include <limits>

#include <fmt/format.h>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "io/csv_reader.hpp"
#include "io/plot.hpp"
#include "io/text_file.hpp"
#include "render/side_by_side.hpp"

namespace creepdem::analysis {

namespace {

namespace fs = std::filesystem;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

/// The number at a JSON pointer, NaN when absent or null (a field a run did not reach).
double number_at(const nlohmann::json& j, const char* pointer) {
    const nlohmann::json::json_pointer p(pointer);
    if (!j.contains(p)) return kNan;
    const auto& v = j.at(p);
    return v.is_number() ? v.get<double>() : kNan;
}


/// Gnuplot colours of the curves, in run order (the first is black: the intact reference, if given first).
const char* curve_colour(std::size_t k) {
    static const char* colours[] = {"black", "#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2"};
    return colours[k % std::size(colours)];
}

}  // namespace

std::string csv_text(std::string s) {
    for (char& c : s) {
        if (c == ',') c = ';';
        if (c == '\n' || c == '\r') c = ' ';
    }
    return s;
}

nlohmann::json read_run_summary(const fs::path& dir) {
    const fs::path summary = dir / "summary.json";
    if (!fs::exists(summary)) {
        throw InputError(fmt::format("{}: not a run directory (no summary.json; has the run finished?)", dir.string()));
    }
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(read_text_file(summary));
    } catch (const nlohmann::json::exception& e) {
        throw InputError(fmt::format("{}: not valid JSON: {}", summary.string(), e.what()));
    }
    if (!j.is_object()) throw InputError(fmt::format("{}: expected a JSON object", summary.string()));
    return j;
}

std::string run_label(const nlohmann::json& summary, const fs::path& dir) {
    const auto name = summary.find("name");
    return name != summary.end() && name->is_string() ? name->get<std::string>() : dir.filename().string();
}

std::string read_run_protocol(const fs::path& dir) {
    const nlohmann::json j = read_run_summary(dir);
    const nlohmann::json::json_pointer p("/results/protocol");
    if (!j.contains(p) || !j.at(p).is_string())
        throw InputError(fmt::format("{}: no results.protocol (did the run finish?)", (dir / "summary.json").string()));
    return j.at(p).get<std::string>();
}

ComposedRun read_composed_run(const fs::path& dir) {
    ComposedRun r;
    r.dir = dir;
    r.crack_pattern_dir = dir;
    r.summary = read_run_summary(dir);
    r.label = run_label(r.summary, dir);
    // A later analysis of the run (`creepdem crack-pattern RUN`, default output) replaces the run's own.
    const fs::path again = dir / "crack_pattern" / "crack_pattern.json";
    if (fs::exists(again)) {
        try {
            r.summary["results"]["crack_pattern"] = nlohmann::json::parse(read_text_file(again));
        } catch (const nlohmann::json::exception& e) {
            throw InputError(fmt::format("{}: not valid JSON: {}", again.string(), e.what()));
        }
        r.crack_pattern_dir = dir / "crack_pattern";
    }
    const std::vector<std::string> columns = {"axial_strain", "axial_stress"};
    const CsvTable h = read_csv(dir / "history.csv", columns);
    const auto e = h.column("axial_strain"), s = h.column("axial_stress");
    r.axial_strain.assign(e.begin(), e.end());
    r.axial_stress.assign(s.begin(), s.end());
    return r;
}

std::string figures_csv(const std::vector<ComposedRun>& runs) {
    std::string out =
        "run,label,ucs_Pa,young_modulus_Pa,strain_at_peak,cracks_tension,cracks_shear,main_cluster_cracks,"
        "main_cluster_length_m,main_cluster_angle_from_horizontal_deg,wing0_angle_from_horizontal_deg,"
        "wing1_angle_from_horizontal_deg,coalescence_angle_from_horizontal_deg\n";
    auto it = std::back_inserter(out);
    for (const ComposedRun& r : runs) {
        const nlohmann::json& s = r.summary;
        // Wings and coalescence of the first flaw (the paper's specimens have one).
        auto wing = [&](int tip) {
            const char* p = tip == 0 ? "/results/crack_pattern/wing_cracks/0/angle_from_horizontal_deg"
                                     : "/results/crack_pattern/wing_cracks/1/angle_from_horizontal_deg";
            return number_at(s, p);
        };
        fmt::format_to(it, "{},{},{},{},{},{},{},{},{},{},{},{},{}\n", csv_text(r.dir.string()), csv_text(r.label),
                       number_at(s, "/results/ucs_Pa"), number_at(s, "/results/young_modulus_Pa"),
                       number_at(s, "/results/strain_at_peak"), number_at(s, "/cracks/tension"),
                       number_at(s, "/cracks/shear"), number_at(s, "/results/crack_pattern/clusters/main/0/cracks"),
                       number_at(s, "/results/crack_pattern/clusters/main/0/length_m"),
                       number_at(s, "/results/crack_pattern/clusters/main/0/angle_from_horizontal_deg"), wing(0), wing(1),
                       number_at(s, "/results/crack_pattern/coalescence/0/angle_from_horizontal_deg"));
    }
    return out;
}

std::vector<fs::path> compose_runs(const std::vector<fs::path>& run_dirs, const fs::path& out,
                                   const ComposeOptions& options) {
    if (run_dirs.empty()) throw InputError("compose: no run directories given");
    if (!options.labels.empty() && options.labels.size() != run_dirs.size()) {
        throw InputError(fmt::format("compose: --labels has {} entries but {} run directories were given",
                                     options.labels.size(), run_dirs.size()));
    }
    std::vector<ComposedRun> runs;
    std::vector<fs::path> pictures, roses;
    for (std::size_t k = 0; k < run_dirs.size(); ++k) {
        runs.push_back(read_composed_run(run_dirs[k]));
        if (!options.labels.empty()) runs.back().label = options.labels[k];
        const fs::path picture = run_dirs[k] / "pictures" / "final_cracks.png";
        if (!fs::exists(picture)) {
            throw InputError(fmt::format("{}: no pictures/final_cracks.png (was the run made with --no-pictures?)",
                                         run_dirs[k].string()));
        }
        pictures.push_back(picture);
        const fs::path rose = runs.back().crack_pattern_dir / "crack_rose.png";
        if (fs::exists(rose)) roses.push_back(rose);
    }
    prepare_output_directory(out);
    std::vector<fs::path> written;

    LinePlot plot;
    plot.title = options.title;
    plot.x_label = "axial strain [%]";
    plot.y_label = "axial stress [MPa]";
    plot.key_position = "left top";
    for (std::size_t k = 0; k < runs.size(); ++k) {
        Series s;
        s.label = runs[k].label;
        s.color = curve_colour(k);
        for (std::size_t i = 0; i < runs[k].axial_strain.size(); ++i) {
            s.x.push_back(100.0 * runs[k].axial_strain[i]);
            s.y.push_back(runs[k].axial_stress[i] / 1e6);
        }
        plot.series.push_back(std::move(s));
    }
    render_png(plot, out / "stress_strain.png");
    written.push_back(out / "stress_strain.png");

    std::vector<std::string> titles;
    for (const ComposedRun& r : runs) {
        const double ucs = number_at(r.summary, "/results/ucs_Pa");
        titles.push_back(std::isfinite(ucs) ? fmt::format("{} (UCS {:.3g} MPa)", r.label, ucs / 1e6) : r.label);
    }
    // Fig. 10's three stages: crack initiation and the peak where every run drew them, and the end.
    for (const char* moment : {"initiation_cracks.png", "peak_cracks.png"}) {
        std::vector<fs::path> row;
        for (const fs::path& d : run_dirs)
            if (fs::exists(d / "pictures" / moment)) row.push_back(d / "pictures" / moment);
        if (row.size() != run_dirs.size()) continue;
        render_side_by_side_png(row, titles, out / moment);
        written.push_back(out / moment);
    }
    render_side_by_side_png(pictures, titles, out / "final_cracks.png");
    written.push_back(out / "final_cracks.png");
    if (roses.size() == runs.size()) {
        render_side_by_side_png(roses, titles, out / "crack_rose.png");
        written.push_back(out / "crack_rose.png");
    }
    write_file_atomically(out / "figures.csv", figures_csv(runs));
    written.push_back(out / "figures.csv");
    return written;
}

}  // namespace creepdem::analysis
