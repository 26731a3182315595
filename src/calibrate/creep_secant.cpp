#include "calibrate/creep_secant.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "calibrate/secant_calibration.hpp"
#include "core/error.hpp"

namespace creepdem::calibrate {

namespace {


bool positive_finite(double x) { return x > 0.0 && std::isfinite(x); }

}  // namespace

CreepMeasures bbm_stage_measures(const analytic::BbmParams& fit, double stress, double duration) {
    CreepMeasures m;
    m.instantaneous_strain = analytic::bbm_instantaneous_strain(fit, stress);           // corrected eq 13
    m.creep_strain = analytic::bbm_creep_strain(fit, stress, duration) - m.instantaneous_strain;  // eq 17
    return m;
}

analytic::BbmParams scaled_bbm(const analytic::BbmParams& f, double a, double v) {
    analytic::BbmParams s = f;
    s.burgers.kelvin_modulus *= a;
    s.burgers.maxwell_modulus *= a;
    s.bond_modulus *= a;
    s.burgers.kelvin_viscosity *= a * v;
    s.burgers.maxwell_viscosity *= a * v;
    return s;
}

double analytic_viscosity_sensitivity(const CreepTargets& t) {
    constexpr double h = 1e-4;  // central difference: error O(h^2) ~ 1e-8, far below the iteration's tolerance
    const double up = bbm_stage_measures(scaled_bbm(t.fit, 1.0, std::exp(h)), t.stress, t.duration).creep_strain;
    const double down = bbm_stage_measures(scaled_bbm(t.fit, 1.0, std::exp(-h)), t.stress, t.duration).creep_strain;
    return (std::log(up) - std::log(down)) / (2.0 * h);
}

double CreepStep::worst_error() const { return std::max(std::abs(instantaneous_error), std::abs(creep_error)); }

const CreepStep& CreepCalibrationResult::best() const {
    const CreepStep* best = nullptr;
    for (const auto& s : steps) {
        if (s.iteration > 0 && (best == nullptr || s.worst_error() < best->worst_error())) best = &s;
    }
    if (best == nullptr) throw SimulationError("creep calibration: no iteration run");
    return *best;
}

void validate(const CreepTargets& t) {
    const auto& b = t.fit.burgers;
    const std::pair<const char*, double> params[] = {{"E1", b.kelvin_modulus},   {"eta1", b.kelvin_viscosity},
                                                     {"E2", b.maxwell_modulus},  {"eta2", b.maxwell_viscosity},
                                                     {"E3", t.fit.bond_modulus}};
    for (const auto& [name, value] : params) {
        if (!positive_finite(value)) {
            throw InputError(fmt::format("fitted BBM parameter {} must be finite and > 0, got {}", name, value));
        }
    }
    if (!positive_finite(t.stress)) throw InputError(fmt::format("creep stage stress must be > 0 Pa, got {}", t.stress));
    if (!positive_finite(t.duration)) {
        throw InputError(fmt::format("creep stage duration must be > 0 s, got {}", t.duration));
    }
    if (!(t.tolerance > 0.0 && t.tolerance < 1.0)) {
        throw InputError(fmt::format("--tolerance must be in (0, 1), got {}", t.tolerance));
    }
    if (t.max_iterations < 1) throw InputError("--max-iterations must be at least 1");
    if (t.jobs < 1) throw InputError("--jobs must be at least 1");
    if (!(t.jacobian_step > 0.0 && t.jacobian_step < 1.0)) {
        throw InputError(fmt::format("the Jacobian step must be in (0, 1) (log units), got {}", t.jacobian_step));
    }
}

CreepCalibrationResult calibrate_creep_secant(const CreepTargets& t, const CreepRuns& runs, const CreepReport& report) {
    validate(t);
    CreepCalibrationResult result;
    result.target = bbm_stage_measures(t.fit, t.stress, t.duration);
    const Eigen::Vector2d target(std::log(result.target.instantaneous_strain), std::log(result.target.creep_strain));

    int run_number = 0;
    const auto measure = [&](const std::vector<Eigen::Vector2d>& ys, int iteration) {
        std::vector<CreepPoint> points;
        for (const auto& y : ys) points.push_back({std::exp(y[0]), std::exp(y[1]), ++run_number});
        const std::vector<CreepMeasures> measured = runs(points);
        if (measured.size() != points.size()) throw SimulationError("creep calibration: runs returned too few results");
        std::vector<Eigen::Vector2d> fs;
        for (std::size_t i = 0; i < points.size(); ++i) {
            const CreepMeasures& m = measured[i];
            if (!positive_finite(m.instantaneous_strain) || !positive_finite(m.creep_strain)) {
                throw SimulationError(fmt::format(
                    "creep calibration run {} measured instantaneous strain {} and creep strain {}; both must be > 0 "
                    "(did the specimen fail or the stage not hold?)",
                    points[i].run, m.instantaneous_strain, m.creep_strain));
            }
            CreepStep step;
            step.iteration = (i == 0) ? iteration : 0;  // the extra points of one call are Jacobian runs
            step.run = points[i].run;
            step.modulus_factor = points[i].modulus_factor;
            step.viscosity_factor = points[i].viscosity_factor;
            step.measured = m;
            step.instantaneous_error = m.instantaneous_strain / result.target.instantaneous_strain - 1.0;
            step.creep_error = m.creep_strain / result.target.creep_strain - 1.0;
            result.steps.push_back(step);
            if (report) report(step);
            fs.emplace_back(std::log(m.instantaneous_strain) - target[0], std::log(m.creep_strain) - target[1]);
        }
        return fs;
    };

    Eigen::Vector2d y = Eigen::Vector2d::Zero();
    Eigen::Matrix2d jacobian;
    std::vector<Eigen::Vector2d> first;
    if (t.jacobian == InitialJacobian::Analytic) {
        // eps0 ~ 1/a exactly; d_eps ~ g(v)/a: the analytic BBM's own derivatives (header).
        jacobian << -1.0, 0.0, -1.0, analytic_viscosity_sensitivity(t);
        first = measure({y}, 1);
    } else {
        const double h = t.jacobian_step;
        first = measure({y, y + Eigen::Vector2d(h, 0.0), y + Eigen::Vector2d(0.0, h)}, 1);
        jacobian.col(0) = (first[1] - first[0]) / h;  // forward differences
        jacobian.col(1) = (first[2] - first[0]) / h;
    }
    for (int r = 0; r < 2; ++r) {
        for (int c = 0; c < 2; ++c) result.jacobian[r][c] = jacobian(r, c);
    }
    if (!(std::abs(jacobian.determinant()) > 1e-6)) {
        throw SimulationError(fmt::format("creep calibration: the initial Jacobian is singular (det = {}); the creep "
                                          "strain does not respond to the viscosities over this stage",
                                          jacobian.determinant()));
    }

    Eigen::Vector2d f = first[0];
    Eigen::Vector2d previous_y, previous_f;
    std::size_t current = result.steps.size() - first.size();  // the iteration run of this k
    for (int k = 1;; ++k) {
        if (result.steps[current].worst_error() <= t.tolerance) {
            result.converged = true;
            break;
        }
        if (k >= t.max_iterations) break;
        if (k > 1) {
            const Eigen::Vector2d dy = y - previous_y, df = f - previous_f;
            if (dy.squaredNorm() > 0.0) jacobian += (df - jacobian * dy) * dy.transpose() / dy.squaredNorm();  // Broyden
        }
        if (!(std::abs(jacobian.determinant()) > 1e-6)) {
            jacobian << -1.0, 0.0, -1.0, analytic_viscosity_sensitivity(t);  // lost its rank: restart analytic
        }
        Eigen::Vector2d dy = -jacobian.partialPivLu().solve(f);
        for (int i = 0; i < 2; ++i) dy[i] = std::clamp(dy[i], -kMaxLogStep, kMaxLogStep);
        previous_y = y;
        previous_f = f;
        y += dy;
        current = result.steps.size();
        f = measure({y}, k + 1)[0];
    }
    return result;
}

}  // namespace creepdem::calibrate
