#include "analysis/reanalyse_run.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "analysis/crack_log_csv.hpp"
#include "analysis/crack_pattern.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "io/csv_reader.hpp"
#include "io/json_summary.hpp"
#include "io/text_file.hpp"
#include "scenario/scenario.hpp"

namespace creepdem::analysis {

namespace fs = std::filesystem;

nlohmann::json reanalyse_run(const fs::path& run_dir, const fs::path& out, const ReanalysisOptions& options) {
    const fs::path summary_path = run_dir / "summary.json";
    if (!fs::exists(summary_path)) {
        throw InputError(fmt::format("{}: not a run directory (no summary.json)", run_dir.string()));
    }
    nlohmann::json summary;
    try {
        summary = nlohmann::json::parse(read_text_file(summary_path));
    } catch (const nlohmann::json::exception& e) {
        throw InputError(fmt::format("{}: not valid JSON: {}", summary_path.string(), e.what()));
    }
    const nlohmann::json::json_pointer text_at("/scenario/text");
    if (!summary.contains(text_at) || !summary.at(text_at).is_string()) {
        throw InputError(fmt::format("{}: no scenario.text (the scenario the run was made from)", summary_path.string()));
    }
    // Messages about the copied scenario name the summary it came from.
    const Scenario sc = parse_scenario(summary.at(text_at).get<std::string>(), summary_path.string() + " (scenario.text)");

    CrackPatternOptions o;
    const nlohmann::json::json_pointer link_at("/results/crack_pattern/link_distance_m");
    if (options.link_distance) o.link_distance = *options.link_distance;
    else if (summary.contains(link_at) && summary.at(link_at).is_number()) o.link_distance = summary.at(link_at).get<double>();
    else if (sc.specimen && sc.specimen->genesis) o.link_distance = default_crack_pattern_options(sc.specimen->genesis->radius_max).link_distance;
    else throw InputError(fmt::format("{}: the run records no link distance: give --link-distance", summary_path.string()));
    o.wings.tip_radius = options.tip_radius.value_or(o.link_distance);  // as default_crack_pattern_options
    o.wings.reach = options.reach.value_or(0.0);

    const std::vector<Crack> cracks = read_cracks_csv(run_dir / "cracks.csv");
    std::vector<CrackStageCounts> stages;
    const nlohmann::json::json_pointer protocol_at("/results/protocol");
    if (summary.contains(protocol_at) && summary.at(protocol_at) == "uniaxial") {
        // As in run_uniaxial: the loading rows start after the two rows of the relaxation.
        const std::vector<std::string> cols = {"axial_strain", "axial_stress", "cracks_tension", "cracks_shear"};
        const CsvTable h = read_csv(run_dir / "history.csv", cols);
        const std::size_t first = std::min<std::size_t>(2, h.num_rows());
        auto tail = [&](const char* c) { return h.column(c).subspan(first); };
        stages = crack_counts_by_stage(tail("axial_strain"), tail("axial_stress"), tail("cracks_tension"), tail("cracks_shear"));
    }
    prepare_output_directory(out);
    const auto name_it = summary.find("name");
    const std::string name = name_it != summary.end() && name_it->is_string() ? name_it->get<std::string>() : "run";
    nlohmann::json j = write_crack_pattern(out, cracks, sc.flaws, o, stages, name + ": crack orientations");
    write_json_atomically(out / "crack_pattern.json", j);
    return j;
}

}  // namespace creepdem::analysis
