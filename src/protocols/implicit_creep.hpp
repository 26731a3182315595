#pragma once
// The implicit creep step of the physical-time creep mode (docs/creep-physical-time.md;
// docs/theory/physical-time-creep.md §7): every Burgers contact advances by the exact exponential
// update over h (engine/models/burgers_creep_step.hpp) while FIRE (engine/fire.hpp) brings the
// assembly back to equilibrium with the clock frozen; the step is committed only when the solve
// converges. h = 0 is a solve with the dashpots locked (load changes, cascades).

#include <cstdint>
#include <limits>
#include <vector>
#include <optional>

#include "engine/fire.hpp"
#include "engine/world.hpp"

namespace creepdem {

/// Opens a trial step of length h [s] (h = 0: the clock frozen, dashpots locked) at every contact,
/// ball-ball and ball-wall (World::set_trial_step; docs/creep-physical-time.md, "Friction in the
/// solves"). ReturnMapping (creep steps): the Burgers networks relax over h, the frictional laws keep
/// their committed shear force, and every law is evaluated from that state and the total increment.
/// Cascade (load changes and cascades, h = 0): only the Burgers networks are held; friction follows
/// the solve's path.
void begin_creep_step(World& world, double h, TrialStep mode = TrialStep::ReturnMapping);
/// Commits the step at every contact: the converged trial is the new state, its dissipation booked.
void end_creep_step(World& world);

/// One creep step: begin, FIRE to equilibrium, end. On failure to converge the World is left as the
/// solve left it (the caller restores its copy).
/// With `start`, the solve begins from the predicted positions (fire.hpp).
FireResult creep_step(World& world, double h, const FireSettings& fire, std::optional<FirePlaten> platen,
                      const FireStart* start = nullptr, TrialStep mode = TrialStep::ReturnMapping);

/// Positions of the grains and of a platen, for the linear predictor of the next creep step.
struct AssemblyPositions {
    std::vector<double> x, y, theta;
    double platen_y = 0.0;
};
AssemblyPositions assembly_positions(const World& world, std::uint32_t platen_wall);
/// A predicted move: factor x (to - from), for every grain and the platen; empty (nullopt) if the
/// grain counts differ. The linear predictor of a creep step (docs/theory/physical-time-creep.md
/// §7) is the last step's move x h/h_previous; that of a load change the last load change's move x the
/// ratio of the stress increments (the response is elastic, the dashpots locked).
std::optional<FireStart> predicted_move(const AssemblyPositions& from, const AssemblyPositions& to, double factor);
/// The load change's predictor without the grains that left the specimen in the load change it copies
/// (a loose grain or a bonded pair flung off a free side, which a solve does not stop): a grain whose
/// predicted move exceeds 10 times the larger of the platen's and the median grain's starts where it is
/// (an elastic load change moves no grain of a connected specimen that far). Returns how many.
std::size_t drop_escaped_grains(FireStart& move);

/// Shortest viscous time of the creeping contacts (every model with creep steps: CreepStepModel),
/// e.g. for Burgers 1/|fastest eigenvalue| of its network over both directions [s]; +inf without any.
double shortest_viscous_time(World& world);

/// The elastic wave transit time of a specimen of height `height` and volume `volume`: height over the
/// P-wave speed sqrt(M/rho), M the affine P-wave modulus of its grain contacts along the height
/// (World::affine_p_wave_modulus, instantaneous stiffnesses: Burgers Km), rho its bulk density (the
/// grains' mass over the volume) [s]. The separation criterion of docs/theory/physical-time-creep.md §6.
/// The affine M bounds the modulus from above, so the time is a lower estimate of the first arrival.
double wave_transit_time(const World& world, double height, double volume);

/// Viscous displacement (Burgers: Kelvin + Maxwell dashpot of the normal network) of every creeping
/// contact, per model its ball table then its wall table, keyed by the pair, for the viscous-rate
/// indicator [m].
struct ViscousSample {
    std::uint32_t i, j;
    bool with_wall;
    double viscous;
};
std::vector<ViscousSample> viscous_displacements(World& world);

/// rho = max |r_new - r_old| / max(max |r_new|, floor x max |u| / h) over the contacts present in both
/// lists (r = rate of the viscous displacement over a step: (after - before)/h for two consecutive
/// steps; u the viscous displacement after it); 0 when nothing flows. The floor is the mixed error norm
/// of ODE step control (Hairer, Norsett & Wanner, Solving ODEs I, §II.4: atol + rtol |y|): once the
/// flow has stopped (every creep contact relaxed to no force), the rates are the equilibrium solver's
/// noise and a purely relative rho of noise stays O(1), pinning h at h_min for the rest of the stage.
double viscous_rate_indicator(const std::vector<ViscousSample>& before_previous, const std::vector<ViscousSample>& before,
                              const std::vector<ViscousSample>& after, double h_previous, double h, double floor);

/// The failure ratio (bond_failure.hpp) of every intact ball-ball bond of every model whose failures
/// the solver locates (LocatesBondFailure: parallel bonds, bonded smooth joints), keyed by the model and
/// the pair, in table order; `index` is the row in the model's table now.
struct BondRatio {
    std::uint32_t i, j;
    bool with_wall;
    std::size_t model;  ///< index in ModelList
    std::size_t index;
    double ratio;
};
std::vector<BondRatio> bond_ratios(World& world);

/// Where the bonds stand after a trial creep step of length h evaluated with failure suspended,
/// from their ratios before and after it, each taken as linear in time over the step (the secant of
/// the event location; docs/theory/physical-time-creep.md §7).
struct BondEventEstimate {
    double first_crossing = std::numeric_limits<double>::infinity();   ///< time into the step at which the first bond reaches 1 [s]
    double time_to_failure = std::numeric_limits<double>::infinity();  ///< after the step, the least (1 - s)/s_dot of the rising bonds below 1 [s]
};
BondEventEstimate estimate_bond_events(const std::vector<BondRatio>& before, const std::vector<BondRatio>& after, double h);

/// What a trial step of length h that evaluated the bonds with failure suspended means for them
/// (docs/theory/physical-time-creep.md §7): Accept (no bond due), Event (accept the step and break the
/// bonds due at its end: one crossed within t_event of it, reaches its strength within t_event, or
/// broke inside the solve) or Retry (a bond crossed more than t_event before the step's end: retry with
/// the step `retry_h`, just past the estimated crossing). One rule for creep holds and loading steps.
struct StepEventVerdict {
    enum class Kind { Accept, Event, Retry } kind = Kind::Accept;
    double retry_h = 0.0;  ///< [s], for Retry
};
StepEventVerdict judge_step_events(const BondEventEstimate& bonds, bool broke_in_solve, double h, double t_event);

/// The bonds of `after` due at the end of a step of length h: reached their strength, or would within
/// t_event at their rate over the step (sorted as `after`).
std::vector<BondRatio> due_bonds(const std::vector<BondRatio>& before, const std::vector<BondRatio>& after, double h,
                                 double t_event);

/// Breaks every bond due (due_bonds) and logs their cracks; returns how many.
std::size_t break_bonds_due(World& world, const std::vector<BondRatio>& before, const std::vector<BondRatio>& after,
                            double h, double t_event);

}  // namespace creepdem
