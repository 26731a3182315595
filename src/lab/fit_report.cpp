#include "lab/fit_report.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/atomic_file.hpp"
#include "io/json_summary.hpp"
#include "io/plot.hpp"
#include "lab/superposition.hpp"

namespace creepdem::lab {

namespace {

constexpr const char* kErrorDefinition =
    "average relative error = mean over the compared rows of |eps_model - eps_lab| / |eps_lab| (rows with eps_lab = "
    "0 left out), in percent; our reading of the paper's 'average error' (Xia et al. 2021, Sect. 3, Fig. 7d), see "
    "docs/calibration.md";

}  // namespace

std::string percent_text(double fraction) { return std::isfinite(fraction) ? fmt::format("{:.3g} %", 100.0 * fraction) : "n/a"; }

nlohmann::json error_json(const ErrorStats& s, const StagedCurve& staged) {
    const bool has_max = s.relative_count > 0;
    return {
        {"rows", s.count},
        {"average_relative_error_percent", json_number(100.0 * s.mean_relative)},
        {"max_relative_error_percent", json_number(100.0 * s.max_relative)},
        {"max_relative_error_line", has_max ? nlohmann::json(staged.curve.line_numbers[s.max_relative_index]) : nullptr},
        {"rms_error", json_number(s.rms_absolute)},
        {"max_abs_error", json_number(s.max_absolute)},
    };
}

nlohmann::json stage_errors_json(const StagedCurve& staged, const std::vector<StageErrors>& errors) {
    nlohmann::json out = nlohmann::json::array();
    for (const StageErrors& e : errors) {
        const LabStage& st = staged.stages[static_cast<std::size_t>(e.stage - 1)];
        nlohmann::json j = error_json(e.stats, staged);
        j["stage"] = e.stage;
        j["stress_Pa"] = st.stress;
        j["start_time_s"] = st.start_time;
        j["end_time_s"] = st.end_time;
        j["first_line"] = staged.curve.line_numbers[st.first_row];
        j["last_line"] = staged.curve.line_numbers[st.last_row];
        j["fitted"] = e.fitted;
        out.push_back(j);
    }
    return out;
}

std::string fit_table(const StagedCurve& staged, const FitResult& fit) {
    std::string t;
    const std::string which = fit.fitted_stage == 0 ? fmt::format("all {} stages", staged.stages.size())
                                                    : fmt::format("stage {}", fit.fitted_stage);
    t += fmt::format("creepdem fit: {} model, {} of {} ({} rows fitted{})\n", model_name(fit.model), which,
                     staged.curve.source, fit.rows.size(),
                     fit.solved_rows < fit.rows.size()
                         ? fmt::format("; the solver on an even subsample of {}, the errors on all", fit.solved_rows)
                         : "");
    t += describe_stages(staged);
    t += "  parameter          value           std. error   (relative)\n";
    for (std::size_t i = 0; i < fit.names.size(); ++i) {
        const auto k = static_cast<Eigen::Index>(i);
        // Above ~30 % the delta method (linear in ln p) is rough; above 100 % the data do not fix p.
        const double rel = fit.log_standard_errors[k];
        t += fmt::format("  {:<5} [{:<4}]  {:>14.6e}  ± {:>11.3e}   ({}){}\n", fit.names[i], fit.units[i], fit.values[k],
                         fit.standard_errors[k], percent_text(rel),
                         !(rel <= 1.0) ? "  not determined by these data" : (rel > 0.3 ? "  (rough)" : ""));
    }
    if (!fit.identifiable) {
        t += "  WARNING: the Jacobian is (nearly) rank deficient: some parameters are not determined by these data\n";
    }
    t += fmt::format("  average relative error {} (max {} at line {}), rms residual {:.3e}, s = {:.3e}\n",
                     percent_text(fit.errors.mean_relative), percent_text(fit.errors.max_relative),
                     staged.curve.line_numbers[fit.errors.max_relative_index], fit.errors.rms_absolute,
                     fit.residual_sigma);
    for (const StageErrors& e : fit.stage_errors) {
        t += fmt::format("    stage {} ({:.4g} MPa{}): average {}, max {}\n", e.stage, e.stress / 1e6,
                         e.fitted ? "" : ", not fitted", percent_text(e.stats.mean_relative), percent_text(e.stats.max_relative));
    }
    t += fmt::format("  solver: Levenberg-Marquardt, {} starts, {} reached the best cost; {} after {} evaluations\n",
                     fit.starts, fit.starts_at_best, fit.status, fit.evaluations);
    return t;
}

nlohmann::json fit_json(const StagedCurve& staged, const FitResult& fit) {
    const LabCurve& c = staged.curve;
    nlohmann::json j;
    j["model"] = model_name(fit.model);
    j["convention"] = "E1, eta1: Kelvin spring and dashpot; E2, eta2: Maxwell spring and dashpot; E3: spring "
                      "parallel to the Burgers body (BBM). SI units: Pa, Pa*s.";
    j["fitted_stages"] = fit.fitted_stage == 0 ? nlohmann::json("all") : nlohmann::json(fit.fitted_stage);
    for (std::size_t i = 0; i < fit.names.size(); ++i) {
        const auto k = static_cast<Eigen::Index>(i);
        j[fit.names[i]] = {{"value", fit.values[k]},
                           {"standard_error", json_number(fit.standard_errors[k])},
                           {"log_standard_error", json_number(fit.log_standard_errors[k])},
                           {"unit", fit.units[i]}};
    }
    nlohmann::json corr = nlohmann::json::array();
    for (Eigen::Index r = 0; r < fit.correlation.rows(); ++r) {
        nlohmann::json row = nlohmann::json::array();
        for (Eigen::Index col = 0; col < fit.correlation.cols(); ++col) row.push_back(json_number(fit.correlation(r, col)));
        corr.push_back(row);
    }
    j["correlation_of_log_parameters"] = {{"names", fit.names}, {"matrix", corr}};
    j["identifiable"] = fit.identifiable;
    j["standard_error_method"] =
        "s^2 (J^T J)^-1 on ln(parameters), s^2 = RSS/(N - p), J by central differences at the optimum; "
        "SE(p) = p * SE(ln p) (delta method)";
    j["residual_sigma"] = fit.residual_sigma;
    j["errors"] = error_json(fit.errors, staged);
    j["average_relative_error_percent"] = json_number(100.0 * fit.errors.mean_relative);
    j["max_relative_error_percent"] = json_number(100.0 * fit.errors.max_relative);
    j["error_definition"] = kErrorDefinition;
    j["stages"] = stage_errors_json(staged, fit.stage_errors);
    j["stage_detection"] = {{"tolerance_Pa", staged.tolerance},
                            {"preload_rows", staged.preload_rows},
                            {"transition_rows", staged.transition_rows}};
    j["data"] = {{"file", c.source},
                 {"rows", c.size()},
                 {"columns", {c.time_column, c.stress_column, c.strain_column}},
                 {"rows_fitted", fit.rows.size()},
                 {"rows_solved", fit.solved_rows}};
    j["solver"] = {{"method", "Levenberg-Marquardt (Eigen 3 unsupported/LevenbergMarquardt, MINPACK lmder)"},
                   {"unknowns", "ln(parameters)"},
                   {"starts", fit.starts},
                   {"starts_at_best", fit.starts_at_best},
                   {"evaluations", fit.evaluations},
                   {"status", fit.status}};
    // The residuals of at most kResidualRows rows, evenly spaced (every k-th fitted row, the row of the
    // largest relative error kept), so that fit.json stays small for a 1e6-row file.
    constexpr std::size_t kResidualRows = 2000;
    const std::size_t every = (fit.rows.size() + kResidualRows - 1) / kResidualRows;
    j["residuals_every"] = every;
    nlohmann::json res = nlohmann::json::array();
    std::size_t stage_index = 0;
    for (std::size_t i = 0; i < fit.rows.size(); ++i) {
        const std::size_t r = fit.rows[i];
        if (i % every != 0 && r != fit.errors.max_relative_index && i + 1 != fit.rows.size()) continue;
        while (staged.stages[stage_index].last_row < r) ++stage_index;
        res.push_back({{"line", c.line_numbers[r]},
                       {"time_s", c.time[r]},
                       {"stage", staged.stages[stage_index].number},
                       {"strain_lab", c.strain[r]},
                       {"strain_fit", fit.model_strain[r]},
                       {"residual", fit.model_strain[r] - c.strain[r]}});
    }
    j["residuals"] = res;
    return j;
}

void model_curve(const StagedCurve& staged, const analytic::AnalyticModel& model, std::vector<double>& time,
                 std::vector<double>& strain) {
    time.clear();
    const LabCurve& c = staged.curve;
    const auto steps = stress_steps(staged);
    time.push_back(c.time.front());
    for (std::size_t k = 0; k < staged.stages.size(); ++k) {
        const double a = staged.stages[k].start_time;
        const double b = k + 1 < staged.stages.size() ? staged.stages[k + 1].start_time : c.time.back();
        time.push_back(std::nextafter(a, -1e300));  // just before the step: the jump is drawn vertically
        constexpr int kPointsPerStage = 200;
        for (int i = 0; i < kPointsPerStage; ++i) time.push_back(a + (b - a) * i / kPointsPerStage);
    }
    time.push_back(c.time.back());
    strain = superposed_strain(model, steps, time);
}

LinePlot lab_strain_plot(const LabCurve& lab, const std::string& title, const std::string& data_label) {
    LinePlot plot;
    plot.title = title;
    plot.x_label = "time [h]";
    plot.y_label = "axial strain [%]";
    plot.key_position = "left top";
    Series data;
    data.label = data_label;
    data.style = SeriesStyle::Points;
    data.color = "#0072B2";
    // At most ~5,000 points (every k-th row): a 1e6-row file would otherwise write a 40 MB plot file.
    constexpr std::size_t kMaxPoints = 5000;
    const std::size_t every = (lab.size() + kMaxPoints - 1) / kMaxPoints;
    for (std::size_t r = 0; r < lab.size(); r += every) {
        data.x.push_back(lab.time[r] / 3600.0);
        data.y.push_back(lab.strain[r] * 100.0);
    }
    plot.series = {data};
    return plot;
}

std::vector<std::filesystem::path> write_fit_outputs(const std::filesystem::path& dir, const StagedCurve& staged,
                                                     const FitResult& fit) {
    prepare_output_directory(dir);
    std::vector<std::filesystem::path> written;
    write_json_atomically(dir / "fit.json", fit_json(staged, fit));
    written.push_back(dir / "fit.json");

    LinePlot plot = lab_strain_plot(staged.curve,
                                    fmt::format("{} fit to {} (average relative error {:.2f} %)", model_name(fit.model),
                                                std::filesystem::path(staged.curve.source).filename().string(),
                                                100.0 * fit.errors.mean_relative),
                                    "laboratory data");
    Series model;
    model.label = fmt::format("{} fit", model_name(fit.model));
    model.color = "#D55E00";
    std::vector<double> t, e;
    model_curve(staged, fit.analytic_model(), t, e);
    for (std::size_t i = 0; i < t.size(); ++i) {
        model.x.push_back(t[i] / 3600.0);
        model.y.push_back(e[i] * 100.0);
    }
    plot.series.push_back(model);
    render_png(plot, dir / "fit.png");
    written.push_back(dir / "fit.png");
    return written;
}

}  // namespace creepdem::lab
