#pragma once
// What `creepdem fit` shows and writes: the terminal table, fit.json (keys E1, eta1, E2, eta2[, E3]
// in SI, each {value, standard_error, ...}; docs/calibration.md lists every key) and fit.png (data vs
// fitted curve, with its gnuplot .gp/.dat).

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/plot.hpp"
#include "lab/creep_fit.hpp"

namespace creepdem::lab {

std::string fit_table(const StagedCurve& staged, const FitResult& fit);

nlohmann::json fit_json(const StagedCurve& staged, const FitResult& fit);

/// Per-stage error records shared by fit.json and compare.json.
nlohmann::json stage_errors_json(const StagedCurve& staged, const std::vector<StageErrors>& errors);
nlohmann::json error_json(const ErrorStats& stats, const StagedCurve& staged);

/// A dense model curve over the whole test (with the jumps at the steps drawn vertically), for plots.
void model_curve(const StagedCurve& staged, const analytic::AnalyticModel& model, std::vector<double>& time,
                 std::vector<double>& strain);

/// The strain-time plot of a laboratory curve (axial strain [%] against time [h], the measured rows as
/// points, labelled `data_label`) that fit.png and compare.png add their model or simulated curve to.
LinePlot lab_strain_plot(const LabCurve& lab, const std::string& title, const std::string& data_label);

/// A fraction as "12.3 %" (three digits), "n/a" when it is not finite.
std::string percent_text(double fraction);

/// Writes fit.json and fit.png (+ .gp, .dat) into `dir`; returns the paths written.
std::vector<std::filesystem::path> write_fit_outputs(const std::filesystem::path& dir, const StagedCurve& staged,
                                                     const FitResult& fit);

}  // namespace creepdem::lab
