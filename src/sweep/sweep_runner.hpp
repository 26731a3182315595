#pragma once
// Runs a sweep (docs/sweeps.md): one run folder per point under DIR, and DIR/sweep.csv with each
// point's inputs, status and chosen results (plus DIR/sweep.png when the sweep file has a [plot]).
//
// Every point is a `creepdem run` (or `creepdem resume`) child process with its own log, so a point
// that fails, or crashes, is recorded with its reason and the sweep goes on. Resumable: a point whose
// folder holds a completed (or failed) run of the same inputs is read back, not run; an interrupted
// one is resumed from its checkpoint. Locally `jobs` points run at once; started by mpirun, rank 0
// hands out points and the other ranks run them (sweep_mpi.cpp). The table is the same either way.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/mpi_launch.hpp"
#include "sweep/sweep_definition.hpp"

namespace creepdem {

struct SweepOptions {
    std::filesystem::path out;  ///< the sweep's folder
    int jobs = 1;               ///< points run at once (local runs)
    int threads = 1;            ///< OpenMP threads of each point's run
    bool progress = true;       ///< a line per point on stderr
    /// Only these points run (numbers from 1, as the folders point_NNNN); empty = all. The others
    /// that have not run before are listed as not_run in sweep.csv.
    std::vector<std::size_t> only;
};

/// What became of one point.
struct PointOutcome {
    std::string status;          ///< completed, failed, interrupted (or not_run)
    std::string reason;          ///< why a point failed or was not completed
    nlohmann::json results;      ///< the run's summary results
    double seconds = 0.0;        ///< wall clock of its run
};

/// A point as the runner handles it: the overrides of its run and its folder.
struct PreparedPoint {
    SweepPoint point;
    std::vector<std::string> overrides;  ///< the point's, plus its specimen file
    std::filesystem::path dir;
    std::filesystem::path specimen;      ///< its specimen file (empty: the scenario's own)
    std::string invalid;                 ///< the input error of its scenario, if any
};

/// Checks every point's scenario (base + overrides) and gives each its folder and specimen file.
std::vector<PreparedPoint> prepare_points(const SweepDef& def, const SweepOptions& options);
/// A completed or failed run of these inputs in the point's folder (then it is not run again).
bool point_is_done(const PreparedPoint& p, const std::string& base_text, PointOutcome& outcome);
/// The points that still have to run (of `only`, when given); the others' outcomes (refused inputs,
/// runs done before) are filled in. `done_before` counts the runs read back.
std::vector<const PreparedPoint*> points_to_run(const std::vector<PreparedPoint>& points, const std::string& base_text,
                                                std::vector<PointOutcome>& outcomes, std::size_t& done_before,
                                                const std::vector<std::size_t>& only = {});
/// The sweep's outputs and its exit code: 130 with a note when it was interrupted.
int finish_sweep(const SweepDef& def, const SweepOptions& options, const std::vector<PointOutcome>& outcomes);
/// Makes the specimens that the points to run need, once each, before any point runs.
void make_specimens(const std::vector<const PreparedPoint*>& todo, const SweepDef& def, const SweepOptions& options);
/// Runs one point to its end (a child process; resumed when its folder has a checkpoint).
PointOutcome run_point(const PreparedPoint& p, const SweepDef& def, const SweepOptions& options);
/// Runs the points locally, `options.jobs` at a time; outcomes by point.
void run_points_locally(const std::vector<const PreparedPoint*>& todo, const SweepDef& def, const SweepOptions& options,
                        std::vector<PointOutcome>& outcomes);

/// The value at a dotted path of a run's results ("failure.stage", "stages.0.creep_strain": arrays by
/// 0-based index), or null.
const nlohmann::json* result_at(const nlohmann::json& results, const std::string& key);

/// sweep.csv: point, the parameters, seed, status, the results, reason.
std::string sweep_csv(const SweepDef& def, const std::vector<PointOutcome>& outcomes);
/// Writes DIR/sweep.csv (atomically) as it stands while the sweep runs, the points under way (their
/// indices, from 1) marked "running": after every point, so a sweep of hours shows where it is and a
/// lost machine (SIGKILL, no final write) leaves the finished points in it.
void write_table_so_far(const SweepDef& def, const SweepOptions& options, std::vector<PointOutcome> outcomes,
                        const std::vector<std::size_t>& running);
/// Writes DIR/sweep.csv (atomically) and DIR/sweep.png when the sweep has a [plot].
void write_sweep_outputs(const SweepDef& def, const SweepOptions& options, const std::vector<PointOutcome>& outcomes);

/// Runs the whole sweep; returns the exit code (0 when every point ran, failed points included;
/// 130 when interrupted).
int run_sweep(const SweepDef& def, const SweepOptions& options);

/// Under mpirun (core/mpi_launch.hpp tells): the runs over the ranks (sweep_mpi.cpp).
int run_sweep_mpi(const SweepDef& def, const SweepOptions& options);

}  // namespace creepdem
