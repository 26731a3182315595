#pragma once
// The verification run of `creepdem calibrate-creep --lab` (docs/calibration.md section 9.3): the
// calibration iterates on the scenario's first stage only; this runs the best parameters ONCE over
// every stage of the laboratory curve and measures that run against the curve over all stages, by
// the same library calls as `creepdem compare` (lab/curve_compare.hpp, lab/compare_report.hpp).
//
//   Stage list: the stages lab/load_stages.hpp detects in the laboratory CSV replace the scenario's
//   own (its time scale is kept). Stage k holds the stage's mean stress for
//   start(k+1) - start(k), so that after compare's stage-1 alignment every simulated stage starts on
//   the first laboratory row of its stage; the last stage lasts until its last row (times
//   1 + 1e-6, so that rounding cannot leave that row outside the run): the run covers every row.
//   Verdict ("matches within the reported error"): a stage matches when the DEM-vs-laboratory
//   average relative error (ARE, lab/error_metrics.hpp) of the stage is at most the match
//   tolerance (default 3 %, the paper's "average error less than 3 %", Xia et al. 2021 Sect. 3),
//   every laboratory row of the stage was compared and the DEM specimen did not fail in it. The
//   analytic fit's own ARE of the stage is reported beside it. A stage that does not match is named
//   with what the run shows about why: creep failure; a stress the DEM servo never reached; bonds
//   broken; the fit itself missing the stage (the data are not linear BBM creep there); or, where
//   the fit follows the data and the DEM does not, "a linear BBM cannot follow the DEM" at that
//   stress, with the side of the data the DEM lies on (its mean signed relative error); not reached.

#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lab/load_stages.hpp"
#include "scenario/scenario.hpp"

namespace creepdem::calibrate {

/// The creep stages of a laboratory curve (see the header). Throws InputError naming the file and
/// the stage for a stage whose stress is not > 0 (the DEM creep protocol holds compressive stresses)
/// or whose duration is not > 0.
std::vector<CreepStageDef> lab_creep_stages(const lab::StagedCurve& lab);

/// `calibrated` (a kind = "creep" scenario) with its stage list replaced by lab_creep_stages(lab).
Scenario verification_scenario(Scenario calibrated, const lab::StagedCurve& lab);

/// What the verification knows about one laboratory stage.
struct StageCheck {
    int stage = 0;
    double stress = 0.0;                                          ///< [Pa]
    std::size_t lab_rows = 0;                                     ///< rows of the laboratory stage
    std::size_t rows_compared = 0;                                ///< of which inside the simulated span
    double dem_are = std::numeric_limits<double>::quiet_NaN();    ///< DEM vs lab [-]; NaN if not compared
    double dem_max = std::numeric_limits<double>::quiet_NaN();    ///< largest pointwise relative error [-]
    double dem_bias = std::numeric_limits<double>::quiet_NaN();   ///< mean signed (sim - lab)/lab [-]: > 0 above the data
    double fit_are = std::numeric_limits<double>::quiet_NaN();    ///< analytic fit vs lab [-]; NaN if unknown
    int cracks = 0;                                               ///< bonds broken in the DEM stage
    bool failed_here = false;                                     ///< the DEM specimen failed in this stage
    bool held = true;                                             ///< the DEM servo reached the stage's stress
};

struct StageVerdict {
    bool matches = false;
    std::vector<std::string> reasons;  ///< why not (empty when it matches)
};

/// The verdict of the header for one stage, with `tolerance` the match tolerance [-] (> 0).
StageVerdict judge_stage(const StageCheck& check, double tolerance);

/// Mean of (sim - lab)/lab over the compared rows of `stage` with lab strain != 0 (NaN if none).
double stage_bias(const lab::StagedCurve& lab, const std::vector<double>& sim_at_lab, const lab::LabStage& stage);

struct VerificationOptions {
    std::filesystem::path run_dir;      ///< where the verification run writes (history.csv, summary.json)
    std::filesystem::path compare_dir;  ///< where compare.json and compare.png go
    std::filesystem::path fit_file;     ///< fit.json, for the fit's own errors (overall and per stage)
    int threads = 1;                    ///< OpenMP threads of the run
    double match_tolerance = 0.03;      ///< [-]
};

/// Runs `calibrated` over the laboratory stages, prints the comparison table of `creepdem compare`
/// and one verdict line per stage, writes compare.json/compare.png, and returns the `verification`
/// block of calibration.json. `all_match` is set to whether every stage matches. A run that throws
/// SimulationError is reported in the block (no comparison) and leaves all_match false.
nlohmann::json run_verification(const Scenario& calibrated, const lab::StagedCurve& lab,
                                const VerificationOptions& options, bool& all_match);

}  // namespace creepdem::calibrate
