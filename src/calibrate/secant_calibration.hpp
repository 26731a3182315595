#pragma once
// Two DEM scale factors found from two macro targets by a secant (Broyden) iteration on their
// logarithms (docs/calibration.md §9). Generic: the caller supplies the "run" that turns factors
// into measured macro properties (a small UCS test in creepdem calibrate, a closed form in tests).
//
//   y = (ln a, ln b): a multiplies every contact and bond modulus, b every bond strength;
//   F(y) = (ln E(y) - ln E_target, ln UCS(y) - ln UCS_target);
//   y_{k+1} = y_k - B_k^{-1} F(y_k), each component of the step capped at ln 4;
//   B_{k+1} = B_k + (dF - B_k dy) dy^T / (dy^T dy)        (Broyden 1965, "good" update).
// B_0 = identity: in bonded-particle models E is nearly proportional to the moduli and UCS to the
// bond strengths (Potyondy & Cundall 2004, Sect. 3), so the first step is already close. The loop
// stops when both relative errors are within the tolerance, or after max_runs runs.

#include <functional>
#include <vector>

namespace creepdem::calibrate {

/// The secant steps' cap in log space, ln 4: no run more than 4x away from the last (both secant
/// calibrations, the UCS one here and the creep one in creep_secant.cpp).
inline constexpr double kMaxLogStep = 1.3862943611198906;

struct MacroTargets {
    double young_modulus = 0.0;  ///< E50 target [Pa]
    double ucs = 0.0;            ///< target uniaxial compressive strength [Pa]
    double tolerance = 0.02;     ///< relative, for both
    int max_runs = 8;            ///< runs at most, the first (factors 1, 1) included
};

struct MacroProperties {
    double young_modulus = 0.0;  ///< [Pa]
    double ucs = 0.0;            ///< [Pa]
};

struct CalibrationStep {
    int run = 0;                  ///< 1-based
    double modulus_factor = 1.0;  ///< a
    double strength_factor = 1.0; ///< b
    MacroProperties measured;
    double young_modulus_error = 0.0;  ///< E/E_target - 1
    double ucs_error = 0.0;            ///< UCS/UCS_target - 1
};

struct CalibrationResult {
    std::vector<CalibrationStep> steps;
    bool converged = false;
    [[nodiscard]] const CalibrationStep& best() const;  ///< the step with the smallest max |error|
};

/// Throws InputError naming the flag (--target-E, --target-ucs, --tolerance, --max-runs).
void validate(const MacroTargets& targets);

/// `run(a, b, run_number)` measures the macro properties with the factors; `report` (may be empty)
/// is called after every run. Throws InputError for unusable targets or a non-positive measurement.
using MacroRun = std::function<MacroProperties(double modulus_factor, double strength_factor, int run)>;
using StepReport = std::function<void(const CalibrationStep&)>;
CalibrationResult calibrate_secant(const MacroTargets& targets, const MacroRun& run, const StepReport& report = {});

}  // namespace creepdem::calibrate
