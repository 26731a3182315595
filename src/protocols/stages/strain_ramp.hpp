#pragma once
// Stage: load at a constant axial strain rate, the two platens approaching each other each at
// v = rate H0 / 2 (ramped in linearly over ramp_steps, so the specimen is not hit by a sudden
// velocity), until the stress has fallen past its peak, a strain, or a step count (Potyondy & Cundall
// 2004, Sect. 4: the platens of the UCS test). History rows every history_every steps of the stage,
// one at its end.

#include <cstdint>
#include <functional>
#include <optional>

#include "protocols/stages/lab_test.hpp"

namespace creepdem {

struct StrainRamp {
    double strain_rate = 0.2;           ///< axial strain rate [1/s], > 0
    std::uint64_t ramp_steps = 2000;    ///< the platen speed ramps up linearly over these steps; 0 = at once
    double max_strain = 0.05;           ///< stop at this axial strain [-]
    double stop_fraction = 0.7;         ///< stop once post-peak stress < stop_fraction x peak; 0 = never [-]
    std::uint64_t max_steps = 0;        ///< steps of this stage; 0 = no limit
};

enum class RampStop {
    PostPeak,
    MaxStrain,
    StepLimit,
    Cascade,  ///< physical time: a bond-failure cascade at fixed platens did not settle (a violent failure)
};

struct StrainRampResult {
    RampStop stop = RampStop::MaxStrain;
    std::uint64_t steps = 0;
    double peak_stress = 0.0;           ///< highest sampled axial stress [Pa]
    double strain_at_peak = 0.0;        ///< [-]
    std::size_t cracks_at_peak = 0;
    /// Largest |F_top - F_bottom| / mean at samples above 20 % of the running peak, before the peak:
    /// a quasi-static test keeps it small.
    double max_imbalance_pre_peak = 0.0;
    std::size_t first_row = 0, last_row = 0;  ///< history rows: the one before the stage, its last
};

/// How far a strain ramp is towards its stop, for the progress line: the fraction and whether it is
/// known. A ramp that stops after its peak (stop_fraction > 0) cannot know its end before the peak
/// is behind it: until then the fraction is that of max_strain and the end is unknown. Past the peak,
/// the stress has dropped a share d of the way to stop_fraction x peak; taken as linear in strain,
/// the stop comes at strain_at_peak + (strain - strain_at_peak) / d (or max_strain, if sooner).
struct RampProgress {
    double fraction = 0.0;
    bool end_known = false;
};
RampProgress ramp_progress(const StrainRamp& stage, const StrainRampResult& r, double strain, double stress);

/// What an observer sees at each of the stage's history samples.
struct RampSample {
    const World& world;
    const RockGauges& gauges;
    bool new_peak;                      ///< this sample set the peak
    const StrainRampResult& so_far;     ///< peak and counters up to this sample
};
using RampObserver = std::function<void(const RampSample&)>;

StrainRampResult strain_ramp(LabTest& test, const StrainRamp& stage, const RampObserver& observer = {});

/// Books a history sample of a strain ramp (either solver) into `r`: the peak, and the platen imbalance
/// before it; returns whether this sample set the peak.
bool book_ramp_sample(StrainRampResult& r, const RockGauges& g, std::size_t cracks);
/// Whether the ramp stops at this sample (post-peak or max_strain), and why.
std::optional<RampStop> ramp_stop_at(const StrainRamp& stage, const StrainRampResult& r, const RockGauges& g);

}  // namespace creepdem
