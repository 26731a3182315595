#include "lab/compare_report.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/atomic_file.hpp"
#include "io/json_summary.hpp"
#include "io/plot.hpp"
#include "lab/fit_report.hpp"

namespace creepdem::lab {

std::string compare_table(const SimCurve& sim, const StagedCurve& lab, const CompareResult& res) {
    std::string t;
    t += fmt::format("creepdem compare: simulation {} vs laboratory {}\n", sim.source, lab.curve.source);
    t += describe_stages(lab);
    t += fmt::format("  time shift applied to the simulation: {:.6g} h; {} lab row(s) compared, {} outside the "
                     "simulated span, {} during the simulation's load steps\n",
                     res.time_shift / 3600.0, res.rows.size(), res.rows_outside, res.rows_in_load_steps);
    for (const StageErrors& e : res.stages) {
        t += fmt::format("    stage {} ({:.4g} MPa, {} rows): average relative error {}, max {}, rms {:.3e}\n", e.stage,
                         e.stress / 1e6, e.stats.count, percent_text(e.stats.mean_relative), percent_text(e.stats.max_relative),
                         e.stats.rms_absolute);
    }
    t += fmt::format("  overall: average relative error {} (max {} at line {}), rms {:.3e}\n",
                     percent_text(res.overall.mean_relative), percent_text(res.overall.max_relative),
                     lab.curve.line_numbers[res.overall.max_relative_index], res.overall.rms_absolute);
    return t;
}

nlohmann::json compare_json(const SimCurve& sim, const StagedCurve& lab, const CompareResult& res) {
    nlohmann::json j;
    j["simulation"] = {{"file", sim.source}, {"rows", sim.time.size()}, {"stage1_start_s", sim.stage1_start}};
    j["laboratory"] = {{"file", lab.curve.source},
                       {"rows", lab.curve.size()},
                       {"columns", {lab.curve.time_column, lab.curve.stress_column, lab.curve.strain_column}},
                       {"stage_tolerance_Pa", lab.tolerance}};
    j["time_shift_s"] = res.time_shift;
    j["rows_compared"] = res.rows.size();
    j["rows_outside_simulation"] = res.rows_outside;
    j["rows_in_load_steps"] = res.rows_in_load_steps;
    j["overall"] = error_json(res.overall, lab);
    j["average_relative_error_percent"] = json_number(100.0 * res.overall.mean_relative);
    j["max_relative_error_percent"] = json_number(100.0 * res.overall.max_relative);
    j["stages"] = stage_errors_json(lab, res.stages);
    for (auto& s : j["stages"]) s.erase("fitted");
    j["error_definition"] =
        "simulation interpolated linearly at the laboratory times; average relative error = mean of |eps_sim - "
        "eps_lab| / |eps_lab| over the compared rows, in percent (docs/calibration.md)";
    return j;
}

std::vector<std::filesystem::path> write_compare_outputs(const std::filesystem::path& dir, const SimCurve& sim,
                                                         const StagedCurve& lab, const CompareResult& res) {
    prepare_output_directory(dir);
    std::vector<std::filesystem::path> written;
    write_json_atomically(dir / "compare.json", compare_json(sim, lab, res));
    written.push_back(dir / "compare.json");

    LinePlot plot = lab_strain_plot(
        lab.curve, fmt::format("simulation vs laboratory (average relative error {:.2f} %)", 100.0 * res.overall.mean_relative),
        "laboratory");
    Series simulated;
    simulated.label = "simulation";
    simulated.color = "#D55E00";
    for (std::size_t i = 0; i < sim.time.size(); ++i) {
        simulated.x.push_back((sim.time[i] + res.time_shift) / 3600.0);
        simulated.y.push_back(sim.strain[i] * 100.0);
    }
    plot.series.push_back(simulated);
    render_png(plot, dir / "compare.png");
    written.push_back(dir / "compare.png");
    return written;
}

}  // namespace creepdem::lab
