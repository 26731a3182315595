#pragma once
// A creep test at fractions of the specimen's strength ([protocol] stress_ratios): the strength is
// measured first, on the same specimen, by the uniaxial protocol (triaxial at the creep test's
// confining stress) at [protocol] strength_strain_rate, into DIR/strength/ with all of its outputs;
// the creep stages then hold stress_ratio x that peak stress. A resumed creep run reads the completed
// strength test's summary instead of running it again (the test is deterministic: the same peak), and
// [protocol] strength gives it when it is known (a study of many ratios on one specimen).

#include "record/run_recorder.hpp"
#include "scenario/scenario.hpp"
#include "specimen/specimen.hpp"

namespace creepdem {

/// The strength test's folder inside a creep run's.
inline std::filesystem::path strength_dir(const std::filesystem::path& run_dir) { return run_dir / "strength"; }

/// Runs (or, when `options.resume` is set and it completed, reads) the strength test. Returns the
/// creep scenario with every stage's stress = its ratio x the strength and measured_strength set, or,
/// when the strength test was interrupted, its exit code (the creep test then does not start).
/// SimulationError when the strength test ends without a strength.
struct StrengthFirst {
    Scenario scenario;
    int interrupted_code = 0;  ///< != 0: the strength test's exit code
};
StrengthFirst with_measured_strength(const Scenario& creep, const Specimen& specimen, const RecorderOptions& options);

}  // namespace creepdem
