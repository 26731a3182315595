#pragma once
// A simulated creep curve (creepdem's history.csv of a `kind = "creep"` run: columns physical_time,
// axial_strain and stage, docs/output-files.md) against a measured one (the paper's Fig. 7d):
// the simulation is interpolated linearly at the laboratory times and the error statistics of
// error_metrics.hpp are computed per laboratory stage and over all stages.
//
// Time alignment (Alignment::FirstStage, the default): the simulation's time axis is shifted so that
// its stage 1 starts when the laboratory's stage 1 starts. The simulation's stage-1 start is the
// physical_time of the last history row before the first row with stage = 1 (the protocol samples
// that row just before raising the load). Alignment::None compares the time axes as they are.
// Laboratory rows outside the simulated time span (a simulation that failed or stopped early) are
// not compared and are counted.
//
// Load steps: the simulation raises each stage's load over a finite time (an explicit run's servo
// ramp; a physical-time run's is instantaneous). Laboratory rows of stage k before the simulation
// has reached that load, the first history row of stage k whose axial_stress is within 1 % of the
// stage's held stress (the median of its rows), are not compared either: they would measure the
// ramp, not the creep (up to 100 % error on the first row). They are counted as rows_in_load_steps.
// Without an axial_stress column every stage row is compared.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "lab/creep_fit.hpp"
#include "lab/load_stages.hpp"

namespace creepdem::lab {

struct SimCurve {
    std::string source;
    std::vector<double> time;    ///< physical time [s], strictly increasing
    std::vector<double> strain;  ///< axial strain [-]
    double stage1_start = 0.0;   ///< [s], see the header; 0 without a stage column
    bool has_stages = false;
    /// Per stage k >= 1 (index k - 1): when the simulation reached its load [s]; NaN where unknown.
    std::vector<double> stage_loaded_time;
};

/// Reads a history.csv (needs physical_time and axial_strain; stage optional). Rows of equal time
/// (a protocol may sample twice at one instant) keep the later one.
SimCurve read_sim_history(const std::filesystem::path& path);
SimCurve parse_sim_history(std::string_view text, std::string_view source);

enum class Alignment { FirstStage, None };

struct CompareResult {
    double time_shift = 0.0;            ///< added to the simulation's time [s]
    std::vector<double> sim_at_lab;     ///< interpolated strain at every lab row (NaN where not compared)
    std::vector<std::size_t> rows;      ///< lab rows compared (stage rows inside the simulated span)
    std::size_t rows_outside = 0;       ///< stage rows beyond the simulated span
    std::size_t rows_in_load_steps = 0; ///< stage rows before the simulation reached the stage's load
    ErrorStats overall;
    std::vector<StageErrors> stages;    ///< stages with at least one compared row
};

/// Throws InputError if no laboratory stage row falls inside the simulated span.
CompareResult compare_curves(const SimCurve& sim, const StagedCurve& lab, Alignment alignment);

/// Linear interpolation of (x, y) at xi; x strictly increasing, x.front() <= xi <= x.back().
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double xi);

}  // namespace creepdem::lab
