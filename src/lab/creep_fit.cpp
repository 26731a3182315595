#include "lab/creep_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

#include <fmt/format.h>
#include <unsupported/Eigen/LevenbergMarquardt>

#include "core/error.hpp"
#include "lab/superposition.hpp"

namespace creepdem::lab {

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kBadResidual = 1e10;    // returned where the model overflows: LM rejects such a step
constexpr double kJacobianStep = 1e-6;   // central difference in ln(p): truncation error ~1e-12 relative
constexpr double kRankTolerance = 1e-10; // smallest/largest singular value of J below this: not identifiable

// Residuals (eps_model - eps_lab)/scale at the fitted rows, as a function of x = ln(p).
struct Residuals : Eigen::DenseFunctor<double> {
    Residuals(ModelKind kind, std::vector<StressStep> steps, std::vector<double> times, std::vector<double> data,
              double scale)
        : DenseFunctor(kind == ModelKind::Bbm ? 5 : 4, static_cast<int>(times.size())),
          kind_(kind), steps_(std::move(steps)), times_(std::move(times)), data_(std::move(data)), scale_(scale) {}

    int operator()(const VectorXd& x, VectorXd& f) const {
        f.resize(values());
        const VectorXd p = x.array().exp();
        if (!p.allFinite() || (p.array() <= 0.0).any()) {
            f.setConstant(kBadResidual);
            return 0;
        }
        const std::vector<double> eps = superposed_strain(make_model(kind_, p), steps_, times_);
        for (std::size_t i = 0; i < eps.size(); ++i) {
            const double r = (eps[i] - data_[i]) / scale_;
            f[static_cast<Eigen::Index>(i)] = std::isfinite(r) ? r : kBadResidual;
        }
        return 0;
    }

    int df(const VectorXd& x, MatrixXd& jac) const {
        jac.resize(values(), inputs());
        VectorXd xp = x, fp(values()), fm(values());
        for (int j = 0; j < inputs(); ++j) {
            xp[j] = x[j] + kJacobianStep;
            (*this)(xp, fp);
            xp[j] = x[j] - kJacobianStep;
            (*this)(xp, fm);
            xp[j] = x[j];
            jac.col(j) = (fp - fm) / (2.0 * kJacobianStep);
        }
        return 0;
    }

private:
    ModelKind kind_;
    std::vector<StressStep> steps_;
    std::vector<double> times_;
    std::vector<double> data_;
    double scale_;
};

const char* status_text(Eigen::LevenbergMarquardtSpace::Status s) {
    using namespace Eigen::LevenbergMarquardtSpace;
    switch (s) {
        case RelativeReductionTooSmall: return "converged (relative reduction of the cost below ftol)";
        case RelativeErrorTooSmall: return "converged (relative change of the parameters below xtol)";
        case RelativeErrorAndReductionTooSmall: return "converged (cost and parameters below ftol and xtol)";
        case CosinusTooSmall: return "converged (gradient orthogonal to the residuals)";
        case TooManyFunctionEvaluation: return "stopped: too many evaluations";
        case FtolTooSmall: return "stopped: ftol too small, no further reduction possible";
        case XtolTooSmall: return "stopped: xtol too small, no further improvement possible";
        case GtolTooSmall: return "stopped: gtol too small";
        default: return "stopped: improper input or user request";
    }
}

// Slope of strain vs time over the last third of a stage (least squares), for the starting values.
double late_slope(const LabCurve& c, const LabStage& st) {
    const std::size_t n = st.rows();
    const std::size_t first = st.first_row + (n >= 6 ? 2 * n / 3 : 0);
    double st_sum = 0, se_sum = 0, stt = 0, ste = 0;
    const auto m = static_cast<double>(st.last_row - first + 1);
    for (std::size_t r = first; r <= st.last_row; ++r) {
        st_sum += c.time[r];
        se_sum += c.strain[r];
    }
    const double tm = st_sum / m, em = se_sum / m;
    for (std::size_t r = first; r <= st.last_row; ++r) {
        stt += (c.time[r] - tm) * (c.time[r] - tm);
        ste += (c.time[r] - tm) * (c.strain[r] - em);
    }
    return stt > 0.0 ? ste / stt : 0.0;
}

// Starting points in ln(p) from stage 1, read as a single creep test: eps(0+) = sigma/E2, late slope
// sigma/eta2, transient amplitude sigma/E1, and a grid of Kelvin times (Table 1 creep equation).
std::vector<VectorXd> starting_points(const StagedCurve& staged, ModelKind kind) {
    const LabCurve& c = staged.curve;
    const LabStage& st = staged.stages.front();
    const double sigma = std::abs(st.stress);
    const double duration = std::max(st.end_time - st.start_time, 1e-300);
    const double e_end = std::abs(c.strain[st.last_row]);
    double e0 = std::abs(c.strain[st.first_row]);
    if (!(e0 > 0.0) || e0 > e_end) e0 = 0.5 * e_end;
    if (!(e0 > 0.0)) e0 = 1e-4;
    double slope = std::abs(late_slope(c, st));
    if (!(slope > 0.0)) slope = 0.01 * e0 / duration;
    double transient = e_end - e0 - slope * duration;
    if (!(transient > 0.05 * e0)) transient = 0.05 * e0;

    const double e2 = sigma / e0, eta2 = sigma / slope, e1 = sigma / transient;
    std::vector<VectorXd> starts;
    for (const double tau_fraction : {0.01, 0.05, 0.2, 1.0}) {
        for (const double e1_factor : {1.0, 0.3}) {
            const double e1s = e1 * e1_factor;
            const double eta1 = e1s * tau_fraction * duration;
            if (kind == ModelKind::Burgers) {
                VectorXd x(4);
                x << std::log(e1s), std::log(eta1), std::log(e2), std::log(eta2);
                starts.push_back(x);
                continue;
            }
            // BBM: eps(0+) = sigma/(E2 + E3) and a creep limit sigma/E3 beyond the data.
            for (const double limit_factor : {2.0, 10.0}) {
                const double e3 = sigma / (limit_factor * e_end);
                const double e2b = std::max(e2 - e3, 0.1 * e2);
                VectorXd x(5);
                x << std::log(e1s), std::log(eta1), std::log(e2b), std::log(eta2), std::log(e3);
                starts.push_back(x);
            }
        }
    }
    return starts;
}

}  // namespace

const char* model_name(ModelKind kind) { return kind == ModelKind::Bbm ? "bbm" : "burgers"; }

analytic::AnalyticModel make_model(ModelKind kind, const VectorXd& p) {
    const analytic::BurgersParams b{.kelvin_modulus = p[0], .kelvin_viscosity = p[1], .maxwell_modulus = p[2],
                                    .maxwell_viscosity = p[3]};
    if (kind == ModelKind::Burgers) return b;
    return analytic::BbmParams{.burgers = b, .bond_modulus = p[4]};
}

analytic::AnalyticModel FitResult::analytic_model() const { return make_model(model, values); }

std::vector<StageErrors> stage_errors(const StagedCurve& staged, const std::vector<double>& model_strain,
                                      int fitted_stage) {
    std::vector<StageErrors> out;
    for (const LabStage& st : staged.stages) {
        const std::span<const double> lab(staged.curve.strain.data() + st.first_row, st.rows());
        const std::span<const double> mod(model_strain.data() + st.first_row, st.rows());
        StageErrors e;
        e.stage = st.number;
        e.stress = st.stress;
        e.fitted = fitted_stage == 0 || fitted_stage == st.number;
        e.stats = error_stats(lab, mod);
        e.stats.max_relative_index += st.first_row;  // as a row of the curve
        out.push_back(e);
    }
    return out;
}

FitResult fit_creep_model(const StagedCurve& staged, const FitOptions& options) {
    const LabCurve& c = staged.curve;
    const int n_stages = static_cast<int>(staged.stages.size());
    if (options.stage < 0 || options.stage > n_stages) {
        throw InputError(fmt::format("--stage {}: {} has stages 1 to {}", options.stage, c.source, n_stages));
    }
    FitResult result;
    result.model = options.model;
    result.fitted_stage = options.stage;
    result.names = {"E1", "eta1", "E2", "eta2"};
    result.units = {"Pa", "Pa*s", "Pa", "Pa*s"};
    if (options.model == ModelKind::Bbm) {
        result.names.emplace_back("E3");
        result.units.emplace_back("Pa");
    }
    const auto p = static_cast<Eigen::Index>(result.names.size());

    std::vector<double> times, data;
    for (const LabStage& st : staged.stages) {
        if (options.stage != 0 && st.number != options.stage) continue;
        for (std::size_t r = st.first_row; r <= st.last_row; ++r) {
            result.rows.push_back(r);
            times.push_back(c.time[r]);
            data.push_back(c.strain[r]);
        }
    }
    const auto n = static_cast<Eigen::Index>(times.size());
    if (n <= p) {
        throw InputError(fmt::format("{}: {} row(s) to fit but the {} model has {} parameters; expected more rows",
                                     c.source, n, model_name(options.model), p));
    }
    double scale = 0.0;
    for (const double d : data) scale = std::max(scale, std::abs(d));
    if (!(scale > 0.0)) throw InputError(fmt::format("{}: the strain is zero on every fitted row", c.source));

    const std::vector<StressStep> steps = stress_steps(staged);
    // The solver's rows: every fitted row, or an even subsample of each stage (header).
    std::vector<double> solve_times, solve_data;
    if (result.rows.size() <= options.max_solve_rows) {
        solve_times = times;
        solve_data = data;
    } else {
        const double keep = static_cast<double>(options.max_solve_rows) / static_cast<double>(result.rows.size());
        std::size_t at = 0;  // index into times/data, stage by stage in the same order as above
        for (const LabStage& st : staged.stages) {
            if (options.stage != 0 && st.number != options.stage) continue;
            const std::size_t n_stage = st.rows();
            const auto k = std::max<std::size_t>(2, static_cast<std::size_t>(std::llround(keep * static_cast<double>(n_stage))));
            const std::size_t take = std::min(k, n_stage);
            for (std::size_t i = 0; i < take; ++i) {
                // Evenly spaced indices from the stage's first row to its last.
                const std::size_t r = take == 1 ? 0 : (i * (n_stage - 1) + (take - 1) / 2) / (take - 1);
                solve_times.push_back(times[at + r]);
                solve_data.push_back(data[at + r]);
            }
            at += n_stage;
        }
    }
    result.solved_rows = solve_times.size();
    Residuals functor(options.model, steps, solve_times, solve_data, scale);
    const auto n_solve = static_cast<Eigen::Index>(solve_times.size());

    double best_cost = std::numeric_limits<double>::infinity();
    VectorXd best_x;
    std::vector<double> costs;
    const auto starts = starting_points(staged, options.model);
    for (const VectorXd& start : starts) {
        VectorXd x = start;
        Eigen::LevenbergMarquardt<Residuals> lm(functor);
        lm.setXtol(1e-13);
        lm.setFtol(1e-15);
        lm.setGtol(0.0);
        lm.setMaxfev(static_cast<Eigen::Index>(options.max_evaluations));
        const auto status = lm.minimize(x);
        VectorXd f(n_solve);
        functor(x, f);
        const double cost = f.squaredNorm();
        costs.push_back(cost);
        if (options.on_start) options.on_start(costs.size(), starts.size(), static_cast<std::size_t>(lm.nfev()));
        if (cost < best_cost) {
            best_cost = cost;
            best_x = x;
            result.status = status_text(status);
            result.evaluations = static_cast<std::size_t>(lm.nfev());
        }
    }
    result.starts = starts.size();
    for (const double cost : costs) {
        if (cost <= best_cost * (1.0 + 1e-6) + 1e-300) ++result.starts_at_best;
    }

    result.values = best_x.array().exp();
    // Uncertainty from the Jacobian at the optimum (header comment): the Jacobian of the rows the
    // estimate was made from, the noise s from every fitted row.
    double rss = best_cost;
    if (n_solve < n) {
        const Residuals all_rows(options.model, steps, times, data, scale);
        VectorXd f_all(n);
        all_rows(best_x, f_all);
        rss = f_all.squaredNorm();
    }
    MatrixXd jac;
    functor.df(best_x, jac);
    const Eigen::JacobiSVD<MatrixXd> svd(jac, Eigen::ComputeThinV);
    const VectorXd sv = svd.singularValues();
    result.identifiable = sv.minCoeff() > kRankTolerance * sv.maxCoeff();
    const double s2 = rss / static_cast<double>(n - p);
    result.residual_sigma = std::sqrt(s2) * scale;
    MatrixXd cov = MatrixXd::Zero(p, p);
    for (Eigen::Index k = 0; k < p; ++k) {
        const double inv = sv[k] > 0.0 ? 1.0 / (sv[k] * sv[k]) : std::numeric_limits<double>::infinity();
        cov += s2 * inv * svd.matrixV().col(k) * svd.matrixV().col(k).transpose();
    }
    result.log_standard_errors = cov.diagonal().array().sqrt();
    result.standard_errors = result.values.array() * result.log_standard_errors.array();  // delta method
    result.correlation.resize(p, p);
    for (Eigen::Index i = 0; i < p; ++i) {
        for (Eigen::Index j = 0; j < p; ++j) result.correlation(i, j) = cov(i, j) / std::sqrt(cov(i, i) * cov(j, j));
    }

    result.model_strain = superposed_strain(result.analytic_model(), steps, c.time);
    std::vector<double> fitted_lab, fitted_model;
    for (const std::size_t r : result.rows) {
        fitted_lab.push_back(c.strain[r]);
        fitted_model.push_back(result.model_strain[r]);
    }
    result.errors = error_stats(fitted_lab, fitted_model);
    result.errors.max_relative_index = result.rows[result.errors.max_relative_index];
    result.stage_errors = stage_errors(staged, result.model_strain, options.stage);
    return result;
}

}  // namespace creepdem::lab
