#include "calibrate/secant_calibration.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "core/error.hpp"

namespace creepdem::calibrate {

namespace {


double worst_error(const CalibrationStep& s) { return std::max(std::abs(s.young_modulus_error), std::abs(s.ucs_error)); }

}  // namespace

const CalibrationStep& CalibrationResult::best() const {
    return *std::min_element(steps.begin(), steps.end(),
                             [](const auto& a, const auto& b) { return worst_error(a) < worst_error(b); });
}

void validate(const MacroTargets& t) {
    if (!(t.young_modulus > 0.0 && std::isfinite(t.young_modulus))) {
        throw InputError(fmt::format("--target-E must be a finite modulus > 0 in Pa, got {}", t.young_modulus));
    }
    if (!(t.ucs > 0.0 && std::isfinite(t.ucs))) {
        throw InputError(fmt::format("--target-ucs must be a finite strength > 0 in Pa, got {}", t.ucs));
    }
    if (!(t.tolerance > 0.0 && t.tolerance < 1.0)) {
        throw InputError(fmt::format("--tolerance must be in (0, 1), got {}", t.tolerance));
    }
    if (t.max_runs < 1) throw InputError("--max-runs must be at least 1");
}

CalibrationResult calibrate_secant(const MacroTargets& t, const MacroRun& run, const StepReport& report) {
    validate(t);

    const Eigen::Vector2d target(std::log(t.young_modulus), std::log(t.ucs));
    CalibrationResult result;
    Eigen::Vector2d y = Eigen::Vector2d::Zero();
    Eigen::Matrix2d jacobian = Eigen::Matrix2d::Identity();
    Eigen::Vector2d previous_y = Eigen::Vector2d::Zero(), previous_f = Eigen::Vector2d::Zero();
    for (int k = 1; k <= t.max_runs; ++k) {
        CalibrationStep step;
        step.run = k;
        step.modulus_factor = std::exp(y[0]);
        step.strength_factor = std::exp(y[1]);
        step.measured = run(step.modulus_factor, step.strength_factor, k);
        if (!(step.measured.young_modulus > 0.0) || !(step.measured.ucs > 0.0)) {
            throw SimulationError(fmt::format("calibration run {} measured E = {} Pa and UCS = {} Pa; both must be > 0",
                                              k, step.measured.young_modulus, step.measured.ucs));
        }
        step.young_modulus_error = step.measured.young_modulus / t.young_modulus - 1.0;
        step.ucs_error = step.measured.ucs / t.ucs - 1.0;
        result.steps.push_back(step);
        if (report) report(step);
        if (worst_error(step) <= t.tolerance) {
            result.converged = true;
            break;
        }
        const Eigen::Vector2d f(std::log(step.measured.young_modulus) - target[0], std::log(step.measured.ucs) - target[1]);
        if (k > 1) {
            const Eigen::Vector2d dy = y - previous_y, df = f - previous_f;
            if (dy.squaredNorm() > 0.0) jacobian += (df - jacobian * dy) * dy.transpose() / dy.squaredNorm();  // Broyden
            if (!(std::abs(jacobian.determinant()) > 1e-6)) jacobian.setIdentity();  // lost its rank: restart
        }
        Eigen::Vector2d dy = -jacobian.partialPivLu().solve(f);
        for (int i = 0; i < 2; ++i) dy[i] = std::clamp(dy[i], -kMaxLogStep, kMaxLogStep);
        previous_y = y;
        previous_f = f;
        y += dy;
    }
    return result;
}

}  // namespace creepdem::calibrate
