#pragma once
// What the two multi-stage creep solvers (explicit, time-scaled: creep.cpp; physical time:
// creep_implicit.cpp) report alike, written once: a stage's record, its summary.json entry, its
// pictures, the stop reason and the creep failure.

#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/archive.hpp"
#include "engine/world.hpp"
#include "io/history_table.hpp"
#include "protocols/creep_stages.hpp"
#include "protocols/rock_setup.hpp"
#include "protocols/strain_time_plot.hpp"
#include "record/run_recorder.hpp"
#include "record/world_pictures.hpp"

namespace creepdem {

/// One stage of a creep test as it ran: its target and the history rows and crack counts that frame it.
struct CreepStageRecord {
    std::size_t index = 0;       ///< 1-based
    double stress = 0.0;         ///< held axial stress [Pa]
    double duration = 0.0;       ///< physical duration [s]
    double start_time = 0.0;     ///< physical time at its start [s]
    std::size_t first_row = 0;   ///< history row before its load change
    std::size_t held_row = 0;    ///< first row with the target held (the instantaneous part ends)
    std::size_t last_row = 0;
    std::size_t cracks_before = 0, cracks_after = 0;
    bool held = false;           ///< the servo held the target within hold_tolerance (explicit solver)
};

/// The history columns of a creep test: the gauges both solvers record (stages/lab_test.hpp), with the
/// solver's own columns (`solver_columns`, stage values) between stress_error and the crack counts.
struct CreepHistory {
    static std::vector<std::string> columns(const std::vector<std::string>& solver_columns);
};

/// Why a creep test stopped early, when it did.
enum class CreepFailureKind {
    FailureStrain,     ///< the axial strain reached failure_strain
    AcceleratedCreep,  ///< the strain rate ran away while bonds kept breaking (explicit solver)
    ServoLost,         ///< the servo could not hold the stress (explicit solver): not a creep failure
    Cascade,           ///< a bond-failure cascade did not settle, or the specimen collapsed (physical time)
    NoEquilibrium,     ///< no equilibrium at the stage load or at the shortest creep step (physical time)
};

struct CreepFailure {
    CreepFailureKind kind = CreepFailureKind::FailureStrain;
    std::string reason;  ///< a sentence for the user: what happened, with the numbers
    int stage = 0;       ///< 1-based
    double time = 0.0;   ///< physical time [s]
    /// The specimen failed by creep (the stage is then in the accelerated phase); a lost servo is not.
    bool by_creep() const { return kind != CreepFailureKind::ServoLost; }
};

template <class Archive>
void serialize(Archive& a, CreepFailure& f) {
    raw(a, f.kind);
    a(f.reason);
    raw_all(a, f.stage, f.time);
}

enum class CreepStop { AllStagesDone, MaxSteps, Failure };

struct CreepOutcome {
    CreepStop stop = CreepStop::AllStagesDone;
    std::optional<CreepFailure> failure;  ///< set when stop == Failure
    bool running() const { return stop == CreepStop::AllStagesDone; }
    void fail(CreepFailure f) {
        stop = CreepStop::Failure;
        failure = std::move(f);
    }
};

template <class Archive>
void serialize(Archive& a, CreepOutcome& o) {
    raw(a, o.stop);
    a(o.failure);
}

/// summary.json's "stop_reason": "all stages done", "max_steps" or "creep failure".
std::string_view stop_reason_text(CreepStop stop);

/// The stage's analysis from the history (physical_time, axial_strain) between its rows.
StageAnalysis analyse_creep_stage(const HistoryTable& history, const CreepStageRecord& st, std::size_t window,
                                  bool load_step_overshoots);

/// The summary.json entry both solvers write for a stage; each adds its own fields.
nlohmann::json creep_stage_json(const HistoryTable& history, const CreepStageRecord& st, const StageAnalysis& an);

/// A test at fractions of the measured strength ([protocol] stress_ratios): results "strength"
/// {ucs_Pa, strain_rate_per_s, dir} and each stage's "stress_ratio". Nothing otherwise.
void add_measured_strength(nlohmann::json& results, const CreepProtocolDef& protocol);

/// "stop_reason", "failed" and, after a failure, "failure" {reason, stage, physical time, and the time
/// since the failing stage's start (its creep life: time_in_stage_s, from `stages`)}.
void add_creep_outcome(nlohmann::json& results, const CreepOutcome& outcome, const std::vector<CreepStageRecord>& stages);

/// The specimen pictures at the end of a stage, or at the failure when the test failed in it.
void write_stage_pictures(World& world, const RecorderOptions& options, const std::string& name,
                          const CreepStageRecord& st, bool failed_here, double time, const PictureReference& reference);

/// strain_time.png of all stages (the paper's Fig. 7), and the creep view: creep_strain.png and
/// creep_rate.png, each stage from where its load step settled (analyse_creep_stage with `window` and
/// `load_step_overshoots`, as the summary's stages).
void write_creep_plot(const HistoryTable& history, const std::vector<CreepStageRecord>& stages, const std::string& title,
                      const std::filesystem::path& dir, std::size_t window, bool load_step_overshoots);

/// The closing line on stderr after a creep failure; the time in hours to `digits` significant digits.
void print_creep_failure(const std::string& name, const CreepFailure& f, int digits);

}  // namespace creepdem
