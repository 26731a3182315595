#pragma once
// Stage: hold an axial stress for a physical duration in physical time (docs/creep-physical-time.md,
// docs/theory/physical-time-creep.md §7): creep steps h with the exact exponential update of every
// Burgers contact and a FIRE equilibrium solve between them, the clock frozen during load changes and
// cascades.
//
// The load change: a quasi-static ramp of the platen stress from the previous hold's stress (0 before
// the first) to this one's, the dashpots locked; a bond that would break is located on the ramp and
// its cascade solved before the ramp goes on. Step control: h starts at h_min = min_step_factor x
// tau_min after each load change or event, grows by at most 2 per step under the viscous-rate
// indicator rho (target rate_tolerance) and is capped at max_step_fraction x the hold. A step in which
// a bond breaks is rejected and halved until it is shorter than event_time_tolerance x the hold (the
// failure located in time), then accepted and the cascade is solved with h = 0 until no bond breaks in
// a solve. A cascade that does not settle within max_cascade_cycles, or an equilibrium that cannot be
// found even at h_min, is creep failure, reported with the stage and the physical time.
//
// One PhysicalTimeCreep serves the holds of a test in turn: it keeps the clock (LabTest::hold_clock),
// the solver settings from its quasi-static check and the last load's predictor. History stage values:
// step_h (the creep step), rejected_steps (so far), relaxation_cycles (of the last solve).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "protocols/creep_report.hpp"
#include "protocols/failed_step_memory.hpp"
#include "protocols/implicit_creep.hpp"
#include "protocols/load_ramp_locator.hpp"
#include "protocols/stages/lab_test.hpp"
#include "protocols/stages/strain_ramp.hpp"

namespace creepdem {

struct PhysicalTimeSettings {
    double rate_tolerance = 0.025;          ///< target of the viscous-rate indicator rho [-]
    double equilibrium_tolerance = 1e-6;    ///< FIRE unbalanced ratio [-]
    double event_time_tolerance = 1e-6;     ///< bond failures located to this x the hold's duration [-]
    double max_step_fraction = 0.2;         ///< h <= this x the hold's duration [-]
    double min_step_factor = 1e-4;          ///< h >= this x the shortest viscous time [-]
    std::uint64_t max_relaxation_cycles = 200000;  ///< FIRE cycles per solve before giving up
    std::uint64_t max_cascade_cycles = 2000000;    ///< cycles of one cascade before "runaway"
    double failure_strain = 0.05;           ///< creep failure at this axial strain [-]
    std::uint64_t max_load_solves = 5000;   ///< trial solves of one load ramp before it counts as failure
};

/// How the physical-time strain ramp steps.
struct PhysicalTimeLoading {
    double strain_increment = 2e-5;        ///< axial strain per loading step, at most [-]
    double event_strain_tolerance = 1e-6;  ///< bond failures located to this axial strain [-]
};

/// One hold as the solver ran it: the shared record, the outcome and the solver's counters.
struct PhysicalTimeHoldResult {
    HoldStop stop = HoldStop::Done;          ///< Done or Failure
    CreepStageRecord record;
    std::optional<CreepFailure> failure;
    std::uint64_t steps = 0, rejected = 0, cycles = 0, load_cycles = 0, cascade_cycles = 0, events = 0;
    std::uint64_t location_solves = 0;       ///< rejected trials that located a bond failure (secant)
    std::uint64_t load_events = 0, load_location_solves = 0;  ///< the same on the load ramp
    /// The grains at the end of the load change: the hold's instantaneous state, from which its creep
    /// displacement is measured (the paper's Fig. 7b; record/creep_displacement.hpp).
    AssemblyPositions loaded;
    // The hold's platen and time limits (internal to the solver).
    FirePlaten platen{0, 0.0};
    double t_end = 0.0, h_max = 0.0, t_event = 0.0;  ///< [s]
    double from_stress = 0.0, increment = 0.0;       ///< the load change [Pa]
};

/// Checkpoints (core/archive.hpp): the solver platen of a hold.
template <class Archive>
void serialize(Archive& a, FirePlaten& p) {
    raw_all(a, p.wall, p.applied_force_y, p.axial_stiffness, p.base_wall, p.coarse_interval, p.coarse_gain, p.collapse_y);
    raw_vector(a, p.side_walls);
}

template <class Archive>
void serialize(Archive& a, AssemblyPositions& p) {
    a(p.x, p.y, p.theta);
    raw(a, p.platen_y);
}

template <class Archive>
void serialize(Archive& a, PhysicalTimeHoldResult& r) {
    raw_all(a, r.stop, r.record);
    a(r.failure);
    raw_all(a, r.steps, r.rejected, r.cycles, r.load_cycles, r.cascade_cycles, r.events, r.location_solves, r.load_events,
            r.load_location_solves);
    a(r.loaded, r.platen);
    raw_all(a, r.t_end, r.h_max, r.t_event, r.from_stress, r.increment);
}

class PhysicalTimeCreep {
public:
    /// After relaxation. Checks that the problem is quasi-static (the shortest viscous time >= 100 x the
    /// elastic wave transit time; InputError otherwise) and holds the test's clock from here.
    PhysicalTimeCreep(LabTest& test, const PhysicalTimeSettings& settings);
    /// The test it runs on.
    [[nodiscard]] LabTest& test() { return test_; }

    /// One load stage (LabTest::begin_load_stage is called here): load change, then creep steps.
    PhysicalTimeHoldResult hold(double stress, double duration);

    /// Loading at the axial strain rate of `stage` in physical time (stages/physical_time_strain_ramp.cpp):
    /// displacement increments of the platens with a creep step over each, bond failures located in
    /// time, cascades at fixed platens. The same result as the explicit strain_ramp (stages/strain_ramp.hpp).
    StrainRampResult strain_ramp(const StrainRamp& stage, const PhysicalTimeLoading& loading, const RampObserver& observer = {});

    [[nodiscard]] double time() const { return t_; }                       ///< physical time [s]
    [[nodiscard]] double shortest_viscous_time() const { return tau_min_; }  ///< [s]
    [[nodiscard]] double wave_transit_time() const { return t_wave_; }       ///< [s]
    [[nodiscard]] double explicit_timestep() const { return dt_explicit_; }  ///< [s]
    [[nodiscard]] std::uint64_t total_cycles() const { return total_cycles_; }
    [[nodiscard]] std::uint64_t rejected_steps() const { return rejected_total_; }
    /// Every bond-failure event: stage, physical_time_s, bonds_broken, in_cascade.
    [[nodiscard]] const nlohmann::json& events() const { return events_; }

    /// Checkpoints (LabTest::keep): the clock, the counters, the set-up and the last load's predictor.
    template <class Archive>
    void serialize(Archive& a);

private:
    // Why a solve sequence (a cascade, the load ramp) could not go on.
    struct Trouble {
        CreepFailureKind kind;
        std::string reason;
    };

    RockWorld& rock() { return test_.rock(); }
    const RockWorld& rock() const { return test_.rock(); }
    RockGauges sample();
    void fail(PhysicalTimeHoldResult& st, CreepFailureKind kind, std::string reason);
    void fail(PhysicalTimeHoldResult& st, const Trouble& trouble) { fail(st, trouble.kind, trouble.reason); }
    static bool running(const PhysicalTimeHoldResult& st) { return st.stop == HoldStop::Done; }
    // Solves with failure on and the clock frozen until a solve breaks no bond; the platen
    // force-controlled, or (nullopt) every wall held where it is.
    std::optional<Trouble> cascade(std::uint64_t& cascade_cycles, const std::optional<FirePlaten>& platen);
    FirePlaten platen_at(const PhysicalTimeHoldResult& st, double fraction) const;
    // `pl` with the coarse axial correction (fire.hpp): the stiffness the last load measured.
    FirePlaten with_coarse_correction(FirePlaten pl) const;
    // What the load ramp and the creep steps carry from one step to the next (a checkpoint saves it).
    struct CreepLoop {
        PhysicalTimeHoldResult st;
        bool loading = false;          // in the load ramp (ramp_load), before the creep steps
        LoadRampLocator ramp;
        AssemblyPositions ramp_start;  // where the ramp started (the predictor of the next load)
        std::uint64_t ramp_cycles = 0;
        FirePlaten platen;             // the creep steps' platen
        double h = 0.0, h_previous = 0.0;
        bool have_previous = false;
        std::vector<ViscousSample> previous_before;
        AssemblyPositions previous_positions;
        FailedStepMemory failed_steps;  // the hold's solves that did not converge
        template <class Archive>
        void serialize(Archive& a) {
            a(st);
            raw(a, loading);
            a(ramp, ramp_start);
            raw(a, ramp_cycles);
            a(platen);
            raw_all(a, h, h_previous, have_previous);
            raw_vector(a, previous_before);
            a(previous_positions);
            raw(a, failed_steps);
        }
    };
    void start_hold(CreepLoop& loop, double stress, double duration);
    void ramp_load(CreepLoop& loop);
    void finish_load(CreepLoop& loop);
    void creep_steps(CreepLoop& loop);

    LabTest& test_;
    World& world_;
    PhysicalTimeSettings s_;
    // Clock, load and the history's stage values.
    double t_ = 0.0, target_ = 0.0, last_stress_ = 0.0, h_used_ = 0.0;
    std::uint64_t rejected_total_ = 0, cycles_step_ = 0, total_cycles_ = 0;
    // Set-up: time scales, solver settings.
    double tau_min_ = 0.0, t_wave_ = 0.0, dt_explicit_ = 0.0, h_min_ = 0.0, collapse_y_ = 0.0;
    double rate_floor_ = 0.0;  // of the viscous-rate indicator (set from s_ by the constructor, not saved)
    double axial_stiffness_ = 0.0;  // secant axial stiffness of the last load [N/m] (coarse correction)
    std::uint64_t coarse_interval_ = 10;
    FireSettings fs_, fs_creep_;
    // The last elastic load change's move, for the next one's predictor.
    AssemblyPositions load_from_, load_to_;
    double load_increment_ = 0.0;
    nlohmann::json events_ = nlohmann::json::array();
};

template <class Archive>
void PhysicalTimeCreep::serialize(Archive& a) {
    raw_all(a, s_, t_, target_, last_stress_, h_used_, rejected_total_, cycles_step_, total_cycles_, tau_min_, t_wave_,
            dt_explicit_, h_min_, collapse_y_, axial_stiffness_, coarse_interval_, fs_, fs_creep_, load_increment_);
    a(load_from_, load_to_);
    std::vector<std::uint8_t> events;  // CBOR: every double exactly
    if constexpr (!Archive::is_loading::value) events = nlohmann::json::to_cbor(events_);
    raw_vector(a, events);
    if constexpr (Archive::is_loading::value) events_ = nlohmann::json::from_cbor(events);
}

}  // namespace creepdem
