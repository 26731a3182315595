#pragma once
// Per-stage analysis of a multi-stage creep record (pure functions, tested alone).
//
// For one stage of constant stress, from its (time, axial strain, cracks) samples:
//   instantaneous strain  the strain when the servo first holds the target (the stage's elastic jump)
//   creep strain          stage-end strain minus the instantaneous strain
//   strain rate           d(strain)/dt by central differences over a moving window (noise of the servo
//                         and of the DEM is smoothed over `window` samples)
//   minimum strain rate   the smallest windowed rate after the instantaneous part
//   phases                attenuated: the rate falls by more than a factor `decay` from the start of the
//                         creep part; steady: a stretch where the rate stays within +-`steady_band` of
//                         its median for at least a quarter of the stage; accelerated: the rate at the
//                         end exceeds `accel` times the minimum and is still increasing.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace creepdem {

struct StagePhases {
    bool attenuated = false;
    bool steady = false;
    bool accelerated = false;
    std::string describe() const;  ///< e.g. "attenuated+steady"
};

struct StageAnalysis {
    std::size_t settled_index = 0;       ///< where the instantaneous part ends (settled_index())
    double instantaneous_strain = 0.0;   ///< strain at settled_index minus the stage's first [-]
    double creep_strain = 0.0;           ///< [-]
    double min_strain_rate = 0.0;        ///< [1/s] (in the time unit of `t`)
    double final_strain_rate = 0.0;      ///< [1/s]
    StagePhases phases;
};

struct StageAnalysisOptions {
    std::size_t window = 5;       ///< samples each side for the rate
    double decay = 2.0;           ///< attenuated if the rate falls by this factor
    double steady_band = 0.5;     ///< relative band around the median rate for "steady"
    double accel = 3.0;           ///< accelerated if the end rate > accel x the minimum and rising
    /// The load step may overshoot (explicit protocol: a servo with inertia), so the instantaneous part
    /// ends where it has settled (settled_index); false: at the held sample (a quasi-static load step).
    bool load_step_overshoots = true;
};

/// Windowed strain rate at every sample (least-squares slope over [k - w, k + w]).
std::vector<double> windowed_rate(std::span<const double> t, std::span<const double> strain, std::size_t window);

/// Where the load step of a creep stage has settled: `held_index` (the first sample at which the target
/// stress is held), unless the strain overshoots there and falls back, as it does behind a servo that
/// reaches the stress while the specimen still moves. Then it is the first minimum after the overshoot.
/// An overshoot is the first maximum from `held_index` on, within 2 window + 1 samples, from which the
/// strain falls by at least half of its rise since `held_index` and by more than 1e-4 of the step's
/// strain (sampling noise is not one); the search for the minimum ends 4 window + 2 samples after
/// `held_index`. `strain` starts at the stage's first sample. docs/creep.md, "Instantaneous strain".
std::size_t settled_index(std::span<const double> strain, std::size_t held_index, std::size_t window);

/// `held_index`: first sample at which the stage's target is held; the instantaneous part ends where
/// the load step has settled (settled_index), the creep part is the rest.
StageAnalysis analyse_stage(std::span<const double> t, std::span<const double> strain, std::size_t held_index,
                            const StageAnalysisOptions& options = {});

}  // namespace creepdem
