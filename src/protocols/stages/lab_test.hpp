#pragma once
// A specimen in a load frame under test: the rock (rock_setup.hpp: the world, its two platens and the
// gauges), the record of the run (history, snapshots, progress) and what one history row holds.
//
// A test is a sequence of stages acting on one LabTest (docs/dev/architecture.md "Protocols as
// stages"): relax, strain ramp, stress hold, strain hold, unload (relax.hpp, strain_ramp.hpp,
// stress_hold.hpp, strain_hold.hpp, unload.hpp). Each stage drives the platens, samples the history at
// the test's cadence and returns a typed result with an enum stop reason. The uniaxial and the
// multi-stage creep tests are compositions of them; a new test (a Brazilian disc, a load-unload
// cycle) is another composition and needs no new stage.
//
// Checkpoints (docs/checkpoints.md): every stage begins with replayed_result() and resumed(), calls
// step_boundary() with its loop state at each step boundary and ends with completed(). A resumed test
// runs its composition again from the top: the stages that had completed return their recorded
// results at once (nothing is written while replaying), and the stage that was running restores the
// whole test -- the world, the rock's gauges, this test, the history, the objects the composition
// keep()s -- and its own loop state, then continues: the run goes on bit for bit as if never stopped.
//
// History columns are named. Gauges (gauge_names()) are read from the rock at each sample; any other
// name is a stage value, which a stage sets (e.g. "strain_rate" by the stress hold) and which is 0
// until one does.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/archive.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "engine/servo.hpp"
#include "protocols/rock_setup.hpp"
#include "record/run_recorder.hpp"

namespace creepdem {

/// A confining stress held on the specimen's sides by the servo of two side walls (rock_setup.hpp,
/// add_confining_walls), at every step of every stage.
struct Confinement {
    double stress = 0.0;                 ///< lateral stress held [Pa], > 0
    ServoSettings servo{0.5, 0.5};       ///< PFC servo alpha [-] and speed cap [m/s]
};

/// Why a hold stage (stress_hold.hpp, strain_hold.hpp) ended.
enum class HoldStop { Done, StepLimit, Failure };

class LabTest {
public:
    struct Settings {
        std::uint64_t history_every = 1000;  ///< steps between history rows within a stage (>= 1)
        std::uint64_t snapshot_every = 0;    ///< steps between VTK snapshots within a ramp; 0 = none
        /// Physical seconds per simulated second (the explicit creep test's k, docs/theory/time-scale.md).
        double time_scale = 1.0;
        /// About this many VTK frames, evenly spaced in the test's progress (progress()), the first and
        /// the last state included; 2 (or less) = only those two, which the protocol writes.
        std::uint32_t frames = 2;
    };

    /// What the last history row recorded, for stages that look back (strain rates).
    struct LastSample {
        std::uint64_t step = 0;
        double physical_time = 0.0;  ///< [s]
        RockGauges gauges{};
        std::size_t cracks = 0;
    };

    /// `columns`: the test's history columns after the world's standard ones, by name.
    LabTest(RockWorld& rock, const Scenario& scenario, RecorderOptions options, std::vector<std::string> columns,
            Settings settings);

    /// The gauges a history column can name: physical_time, stage, target_stress, axial_strain,
    /// axial_stress, lateral_strain, stress_error (relative error of the top platen's stress against
    /// the target), platen_imbalance (|F_top - F_bottom| / mean), cracks_tension, cracks_shear, cracks,
    /// lateral_stress (of the side walls of a confined test).
    static const std::vector<std::string>& gauge_names();

    /// One step of the world; with a confinement, the side walls' servo first.
    void step();
    /// Sets the top platen's velocity by the servo law (engine/servo.hpp) towards an axial stress [Pa]
    /// on it; call before step().
    void servo_top_platen(double stress, const ServoSettings& servo);
    /// Holds `c` from the next step on (the rock needs its side walls: add_confining_walls).
    void set_confinement(const Confinement& c);
    /// No confining stress from the next step on: the side walls stop where they are.
    void release_confinement();
    [[nodiscard]] const std::optional<Confinement>& confinement() const { return confinement_; }
    /// Mean normal stress of the two side walls on the grains [Pa] (0 without side walls).
    [[nodiscard]] double lateral_stress() const;

    /// One history row; returns the gauge readings it recorded.
    RockGauges sample();
    /// One history row unless the last one was taken at this step.
    void sample_if_new();
    void snapshot() {
        if (!replaying()) recorder_.snapshot(rock_.world);
    }
    /// Progress of the running stage in [0, 1], mapped into the span set_progress_span gave it.
    /// `eta_known` false: where the stage ends is not known yet (ProgressReporter::update).
    void progress(double stage_fraction, const std::string& text, bool eta_known = true);
    /// The part [first, first + width] of the whole test's progress that the next stages cover.
    void set_progress_span(double first, double width) { progress_first_ = first; progress_width_ = width; }

    /// Called at every history sample, a step boundary: it may throw to stop the running stage there
    /// (the Python API raises KeyboardInterrupt through it on Ctrl-C). The world stays consistent.
    void set_interrupt_check(std::function<void()> check) { interrupt_check_ = std::move(check); }
    /// Called after every history row, before the interrupt check: an observer of the running stage
    /// (the Python API's on_sample) reads the test and the world there; empty = none. It may throw to
    /// stop the stage, as the interrupt check may.
    void set_sample_observer(std::function<void()> observer) { sample_observer_ = std::move(observer); }

    /// Sets a stage value column (ignored when the history has no such column).
    void set_value(std::string_view name, double value);
    /// A load stage begins: the "stage" column counts it, "target_stress" shows its target [Pa].
    void begin_load_stage(double target_stress);
    [[nodiscard]] int stage_number() const { return stage_; }
    [[nodiscard]] double target_stress() const { return target_; }

    /// Physical time [s]: time_scale x the world's time, unless a solver in physical time holds it.
    [[nodiscard]] double physical_time() const;
    /// The physical-time creep solver keeps its own clock (the world's stands still in its solves).
    void hold_clock(double physical_time);

    // ---- checkpoints (see the top of this file) --------------------------------------------
    /// At a stage's start: the result of a stage that had completed before the checkpoint this test
    /// resumes from (stages in order), or nothing.
    template <class Result>
    std::optional<Result> replayed_result();
    /// At a stage's end: keeps its result for the checkpoints, and returns it.
    template <class Result>
    Result completed(Result result);
    /// At a stage's start, after replayed_result() gave nothing: when this stage is the one the
    /// checkpoint was written in, restores the whole test and the stage's loop `state`; returns whether
    /// it did (else the stage starts afresh).
    template <class State>
    bool resumed(State& state);
    /// A step boundary of a stage whose loop `state` (with the world and this test) is all it needs to
    /// go on: writes a checkpoint when one is due; on an interrupt request writes one, the outputs so
    /// far and summary.json ("interrupted"), then throws Interrupted.
    template <class State>
    void step_boundary(const State& state);
    /// Whether the stages are being skipped to the checkpoint's (nothing is sampled or written then).
    [[nodiscard]] bool replaying() const { return resume_ != nullptr; }
    /// Whether the composition should draw its pictures now (they are wanted, and not replaying).
    [[nodiscard]] bool pictures() const { return options_.pictures && !replaying(); }
    /// An object of the composition that checkpoints keep (saved with the test, restored with it):
    /// serialized with its serialize(), or as bytes when trivially copyable. Keep objects before the
    /// first stage, or at least in the same order in every run.
    template <class T>
    void keep(T& object);
    void keep(std::function<void(OutArchive&)> save, std::function<void(InArchive&)> load);

    [[nodiscard]] const std::string& name() const { return name_; }  ///< the scenario's
    [[nodiscard]] RockWorld& rock() { return rock_; }
    [[nodiscard]] const RockWorld& rock() const { return rock_; }
    [[nodiscard]] World& world() { return rock_.world; }
    [[nodiscard]] RunRecorder& recorder() { return recorder_; }
    [[nodiscard]] const HistoryTable& history() const { return recorder_.history(); }
    /// Index of the last history row (0 when there is none).
    [[nodiscard]] std::size_t last_row() const;
    [[nodiscard]] const LastSample& last_sample() const { return last_; }
    [[nodiscard]] const Settings& settings() const { return settings_; }
    [[nodiscard]] const RecorderOptions& options() const { return options_; }

private:
    enum class Column { PhysicalTime, Stage, TargetStress, AxialStrain, AxialStress, LateralStrain, StressError,
                        PlatenImbalance, CracksTension, CracksShear, Cracks, LateralStress, Value };
    struct ColumnSource {
        Column column;
        std::size_t value = 0;  ///< index into values_ when column == Value
    };

    RockWorld& rock_;
    std::string name_;
    RecorderOptions options_;
    RunRecorder recorder_;
    Settings settings_;
    std::vector<ColumnSource> sources_;
    std::vector<std::string> value_names_;
    std::vector<double> values_;
    std::vector<double> row_;
    LastSample last_;
    int stage_ = 0;
    double target_ = 0.0;
    bool clock_held_ = false;
    double held_time_ = 0.0;
    double progress_first_ = 0.0, progress_width_ = 1.0;
    // The frames between the first and the last (Settings::frames; progress()): the progress spacing
    // between them, the progress of the next, and the snapshot numbers of those written so far.
    double frame_spacing_ = 0.0, next_frame_at_ = 0.0;
    std::vector<std::uint64_t> progress_frames_;
    std::function<void()> interrupt_check_;
    std::function<void()> sample_observer_;
    std::optional<Confinement> confinement_;

    // Checkpoints.
    struct Kept {
        std::function<void(OutArchive&)> save;
        std::function<void(InArchive&)> load;
    };
    template <class Archive>
    void fields(Archive& a);
    void write_checkpoint(const std::string& stage_state);
    void write_progress_frame(double fraction);
    std::string restore(const std::string& state);  // returns the stage's state bytes
    // A checkpoint whose state does not read back (corrupt past its checksum, or written by another
    // version of the program with the same data layout): an InputError naming the file, never an
    // "internal error".
    [[noreturn]] void unreadable_checkpoint(const std::exception& e) const;
    // Runs read(), turning any failure to read back (a misread length, cereal's own errors) into
    // unreadable_checkpoint; the InputErrors of the readers themselves pass as they are.
    template <class Read>
    decltype(auto) reading_checkpoint(Read&& read) const {
        try {
            return read();
        } catch (const InputError&) {
            throw;
        } catch (const std::exception& e) {
            unreadable_checkpoint(e);
        }
    }
    [[noreturn]] void stop_here();
    bool checkpoint_due();
    std::vector<std::string> journal_;      // results of the completed stages, in order
    std::size_t journal_next_ = 0;          // the next stage's index
    std::shared_ptr<const std::string> resume_;  // the test state to restore, until a stage restores it
    std::size_t resume_stage_ = 0;          // the index of the stage that was running
    std::vector<Kept> kept_;
    double last_checkpoint_s_ = 0.0;
};

template <class Result>
std::optional<Result> LabTest::replayed_result() {
    if (!resume_ || journal_next_ >= resume_stage_) return std::nullopt;
    Result r{};
    reading_checkpoint([&] { from_bytes(journal_[journal_next_++], r); });
    return r;
}

template <class Result>
Result LabTest::completed(Result result) {
    CREEPDEM_ASSERT(!replaying());
    journal_.resize(journal_next_);
    journal_.push_back(to_bytes(result));
    journal_next_ = journal_.size();
    return result;
}

template <class State>
bool LabTest::resumed(State& state) {
    if (!resume_) return false;
    CREEPDEM_ASSERT(journal_next_ == resume_stage_);
    const std::string bytes = restore(*resume_);
    reading_checkpoint([&] { from_bytes(bytes, state); });
    resume_.reset();
    return true;
}

template <class State>
void LabTest::step_boundary(const State& state) {
    if (!options_.checkpoint) return;
    const bool stop = interrupt_requested();
    if (!stop && !checkpoint_due()) return;
    write_checkpoint(to_bytes(state));
    if (stop) stop_here();
}

template <class T>
void LabTest::keep(T& object) {
    keep([&object](OutArchive& a) { if constexpr (RawBytes<T>) raw(a, object); else a(object); },
         [&object](InArchive& a) { if constexpr (RawBytes<T>) raw(a, object); else a(object); });
}

}  // namespace creepdem
