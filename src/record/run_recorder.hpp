#pragma once
// Everything a run leaves in its output directory, in one place:
//   DIR/history.csv   standard world columns + the protocol's own, every N steps; rewritten
//                     atomically every few seconds so a killed run leaves a complete file
//   DIR/summary.json  what the run found (written at the end, also when the run fails)
//   DIR/vtk/*.vtp and DIR/{particles,contacts,walls}.pvd   ParaView series
// and the progress line on stderr.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/world.hpp"
#include "io/history_table.hpp"
#include "io/periodic_flusher.hpp"
#include "io/progress.hpp"
#include "io/pvd_series.hpp"
#include "record/checkpoint_file.hpp"
#include "scenario/scenario.hpp"

namespace creepdem {

struct RecorderOptions {
    std::filesystem::path dir;
    double flush_seconds = 10.0;
    bool vtk = true;
    bool progress = true;
    bool pictures = true;  ///< PNG specimen pictures (cairo) at the protocol's key moments
    /// Checkpoints of the test (docs/checkpoints.md); none when absent (the Python API's default).
    std::optional<CheckpointPolicy> checkpoint;
    /// The state a resumed run continues from (the checkpoint's, after its run header).
    std::shared_ptr<const std::string> resume;
};

class RunRecorder {
public:
    RunRecorder(const Scenario& scenario, const World& world, RecorderOptions options,
                std::vector<std::string> protocol_columns = {});

    /// One history row: the world's standard columns, then `protocol_values` (same order as the
    /// protocol_columns given at construction).
    void sample(const World& world, const std::vector<double>& protocol_values = {});
    /// One VTK snapshot of the world (particles, contacts, walls), added to the .pvd series.
    void snapshot(const World& world);
    /// Snapshots written so far (numbered from 0; 0 while vtk is off).
    [[nodiscard]] std::size_t snapshots_written() const { return snapshots_; }
    /// Removes snapshots by number: their files and their entries in the .pvd series (a test that
    /// thins its frames, LabTest::progress). The numbers of the others stay.
    void drop_snapshots(const std::vector<std::size_t>& numbers);

    /// Progress as a fraction in [0, 1] with a short text ("step 1200, t = 0.01 s").
    /// `steps`: the World's step count now; the bar shows its rate (steps/s).
    void progress(double fraction, const std::string& text, bool eta_known = true,
                  std::optional<std::uint64_t> steps = std::nullopt);

    /// Writes history.csv, the .pvd files and summary.json. `status` is "completed", "stopped",
    /// "interrupted" or "failed"; `results` is the protocol's own part of the summary.
    void finish(const World& world, const std::string& status, const nlohmann::json& results,
                const std::string& message = {});

    /// Checkpoints: the history rows, the snapshot count and the .pvd series.
    void save_state(cereal::BinaryOutputArchive& archive) const;
    void load_state(cereal::BinaryInputArchive& archive);
    /// Marks the results as not physical (summary.json "suspect": true, with the reasons; on stderr).
    void mark_suspect(const std::string& reason);
    [[nodiscard]] const std::vector<std::string>& suspect_reasons() const { return suspect_; }
    /// Writes history.csv now (before a stop).
    void flush_history();

    const HistoryTable& history() const { return history_; }
    const std::filesystem::path& dir() const { return options_.dir; }
    double elapsed_seconds() const;

private:
    void write_series() const;  // the four .pvd files
    const Scenario& scenario_;
    RecorderOptions options_;
    HistoryTable history_;
    PeriodicFlusher flusher_;
    PvdSeries particles_pvd_, contacts_pvd_, walls_pvd_, cracks_pvd_;
    std::vector<double> x_first_, y_first_;  // positions at the first snapshot (the displacement's reference)
    std::size_t snapshots_ = 0;
    std::unique_ptr<ProgressReporter> progress_;
    double start_s_;
    std::vector<double> row_;
    std::vector<std::string> suspect_;
    bool overflowed_ = false;
};

/// The crack counts of a summary's "results": by criterion (cracks_tension, cracks_shear), by the sign of
/// the bond's normal stress at failure (cracks_under_tension, cracks_under_compression), and the two
/// crossings (tension cracks under compression: bending; shear cracks under tension: beyond the
/// Mohr-Coulomb apex, docs/models/parallel-bond.md).
void add_crack_counts(nlohmann::json& results, const CrackCounts& counts);

}  // namespace creepdem
