#pragma once
// The creep-life curve (static fatigue): the time to failure of single-stage creep tests against
// their stress as a fraction of the short-term strength, and the classic exponential law fitted to it,
//     t_f = A exp(-b sigma/sigma_c),  i.e.  ln t_f = ln A - b r
// (Wiederhorn & Bolz 1970 for glass; Kranz 1980 and Brantut, Heap, Meredith & Baud 2013 for rocks:
// ln t_f linear in the stress over the range that fails). docs/creep-life.md.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace creepdem {

/// One single-stage creep test.
struct CreepLifePoint {
    std::string run;               ///< its folder (as given)
    double stress_ratio = 0.0;     ///< sigma / sigma_c [-]
    double stress = 0.0;           ///< [Pa]
    double strength = 0.0;         ///< sigma_c, the measured (or given) strength [Pa]
    double duration = 0.0;         ///< the stage's length [s]
    bool failed = false;
    double time_to_failure = 0.0;  ///< from the stage's start [s]; 0 when it failed on loading
    /// Failed before any creep to speak of: in the stage's first creep step, or before 1 % of the
    /// shortest viscous time (less than 1 % of the fastest relaxation had happened). The specimen was at
    /// its loading strength; t_f is the solver's resolution there, not a creep life. Not fitted.
    bool immediate = false;
};

/// The law's least-squares fit to ln t_f over the points that failed by creep (t_f > 0, not immediate).
struct CreepLifeFit {
    bool ok = false;          ///< at least two such points at two different ratios
    double a = 0.0;           ///< A [s]
    double b = 0.0;           ///< b [-]
    double r_squared = 0.0;   ///< of ln t_f
    std::size_t points = 0;   ///< used in the fit
};

[[nodiscard]] CreepLifeFit fit_creep_life(const std::vector<CreepLifePoint>& points);

/// A point from a run folder's summary.json (a creep test of one stage at a stress_ratio). Throws
/// InputError naming the folder and what is missing.
[[nodiscard]] CreepLifePoint read_creep_life_point(const std::filesystem::path& run);

/// The run folders of `path`: the point folders of a sweep (point_NNNN with a summary.json) or the
/// folder itself when it holds a summary.json.
[[nodiscard]] std::vector<std::filesystem::path> creep_life_runs(const std::filesystem::path& path);

/// creep_life.csv: stress_ratio,stress_Pa,time_to_failure_s,failed (sorted by ratio; a test that did
/// not fail has its stage duration, a lower bound, and failed = 0).
[[nodiscard]] std::string creep_life_csv(const std::vector<CreepLifePoint>& points);

/// The fit and the points as JSON (creep_life.json).
[[nodiscard]] nlohmann::json creep_life_json(const std::vector<CreepLifePoint>& points, const CreepLifeFit& fit);

/// Writes DIR/creep_life.csv, creep_life.json and creep_life.png (log time against the ratio: the
/// failures, the tests that outlived their stage, the fitted law).
void write_creep_life(const std::vector<CreepLifePoint>& points, const CreepLifeFit& fit, const std::filesystem::path& dir,
                      const std::string& title);

}  // namespace creepdem
