#pragma once
// Least-squares fit of the Burgers model or the BBM (analytic/) to a staged laboratory creep curve
// (docs/calibration.md).
//
// - Model of the data: Boltzmann superposition of the stage steps (superposition.hpp).
// - Unknowns: x = ln(E1, eta1, E2, eta2[, E3]), so every parameter stays positive.
// - Objective: sum over the fitted rows of (eps_model - eps_lab)^2 (unweighted: one gauge, the same
//   noise on every row), divided by a constant scale for conditioning.
// - Solver: Eigen's Levenberg-Marquardt (unsupported/Eigen/LevenbergMarquardt, MINPACK lmder) with a
//   central-difference Jacobian in x; several starts built from the data, the lowest cost wins.
// - Uncertainty: Cov(x) = s^2 (J^T J)^-1 with s^2 = RSS/(N - p) (J from an SVD, so a rank-deficient
//   J shows up as an infinite error instead of garbage), mapped to the parameters by the delta method,
//   SE(p) = p SE(ln p).
// - Large files: above FitOptions::max_solve_rows fitted rows the solver works on an even subsample of
//   each stage (its first and last rows kept, each stage in proportion to its rows). Least squares on an
//   even subsample estimates the same parameters as on every row, with a variance that is negligible
//   next to the model's misfit at thousands of rows. The errors and the residual sigma s are computed on
//   every row at the optimum; the standard errors are those of the estimate actually made, s^2 (J^T J)^-1
//   with J of the subsample. 1e6 rows fit in seconds, not minutes.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "analytic/load_unload.hpp"
#include "lab/error_metrics.hpp"
#include "lab/load_stages.hpp"

namespace creepdem::lab {

enum class ModelKind { Burgers, Bbm };

/// "burgers" or "bbm".
const char* model_name(ModelKind kind);

struct FitOptions {
    ModelKind model = ModelKind::Burgers;
    int stage = 0;                ///< fit only this stage (1-based); 0 = all stages at once
    std::size_t max_evaluations = 2000;  ///< per start (residual evaluations, Jacobians not counted)
    std::size_t max_solve_rows = 5000;   ///< the solver's subsample above this many fitted rows (header)
    /// Called after each start with (starts done, starts in all, evaluations of that start); may be empty.
    std::function<void(std::size_t, std::size_t, std::size_t)> on_start = {};
};

struct StageErrors {
    int stage = 0;
    double stress = 0.0;  ///< [Pa]
    bool fitted = false;  ///< whether the stage's rows were in the fit
    ErrorStats stats;
};

struct FitResult {
    ModelKind model = ModelKind::Burgers;
    int fitted_stage = 0;                ///< as FitOptions::stage (0 = all)
    std::vector<std::string> names;      ///< "E1", "eta1", "E2", "eta2"[, "E3"]
    std::vector<std::string> units;      ///< "Pa" or "Pa*s"
    Eigen::VectorXd values;              ///< SI
    Eigen::VectorXd standard_errors;     ///< SI, delta method; +inf where not identifiable
    Eigen::VectorXd log_standard_errors; ///< SE of ln(p)
    Eigen::MatrixXd correlation;         ///< of ln(p)
    bool identifiable = true;            ///< J^T J well conditioned (smallest/largest singular value > 1e-10)
    double residual_sigma = 0.0;         ///< s = sqrt(RSS/(N - p)) [strain]
    std::vector<std::size_t> rows;       ///< fitted row indices into the curve
    std::size_t solved_rows = 0;         ///< rows the solver worked on (rows.size(), or its subsample)
    std::vector<double> model_strain;    ///< model strain at every row of the curve
    ErrorStats errors;                   ///< over the fitted rows
    std::vector<StageErrors> stage_errors;  ///< every stage
    std::size_t starts = 0;              ///< starts tried
    std::size_t starts_at_best = 0;      ///< starts that reached the best cost (within 1e-6 relative)
    std::size_t evaluations = 0;         ///< residual evaluations of the winning start
    std::string status;                  ///< the solver's stop reason for the winning start

    [[nodiscard]] analytic::AnalyticModel analytic_model() const;
};

/// Throws InputError for an unknown stage or fewer rows than parameters.
FitResult fit_creep_model(const StagedCurve& staged, const FitOptions& options);

/// The model with parameters (E1, eta1, E2, eta2[, E3]) in SI.
analytic::AnalyticModel make_model(ModelKind kind, const Eigen::VectorXd& values);

/// Model strain at every row of `staged` with `model`, and the error statistics per stage and over
/// `rows` (used by the fit and by compare-like checks).
std::vector<StageErrors> stage_errors(const StagedCurve& staged, const std::vector<double>& model_strain,
                                      int fitted_stage);

}  // namespace creepdem::lab
