#pragma once
// Stage: hold an axial stress with the top platen under the servo (engine/servo.hpp), the bottom
// platen fixed, for a physical duration, explicitly cycled: one stage of a multi-stage creep test in
// the time-scaled explicit scheme (Xia et al. 2021, Sect. 3; docs/theory/time-scale.md). The duration
// runs duration / time_scale of simulated time (LabTest::Settings::time_scale, the viscosities being
// divided by it when the rock was made).
//
// Creep failure: the axial strain reaches failure_strain, or after the target is held the strain rate
// stays above failure_rate_factor x the stage's minimum rate for more than 3 x rate_window samples
// while cracks keep forming (accelerated creep; one bond break lifts the windowed rate for one window
// only), or the servo cannot hold the target (error > 20 % for 3 x rate_window samples: not a creep
// failure, reported as ServoLost). The history column "strain_rate", when the test has it, shows the
// strain rate per physical second over the last 2 rate_window + 1 samples.

#include <cstdint>
#include <optional>

#include "engine/servo.hpp"
#include "protocols/creep_report.hpp"
#include "protocols/stages/lab_test.hpp"

namespace creepdem {

struct StressHold {
    double stress = 0.0;                 ///< axial stress held [Pa], > 0
    double duration = 0.0;               ///< physical duration [s]
    ServoSettings servo;
    double hold_tolerance = 0.02;        ///< the target counts as held within this relative error [-]
    double failure_strain = 0.05;        ///< creep failure at this axial strain [-]
    double failure_rate_factor = 10.0;   ///< accelerated creep above this x the stage's minimum rate [-]
    std::uint64_t rate_window = 10;      ///< history samples each side for the strain rate
    std::uint64_t stop_at_world_step = 0;  ///< the test's step budget: stop when the world reaches it; 0 = none
};

struct StressHoldResult {
    HoldStop stop = HoldStop::Done;
    CreepStageRecord record;             ///< rows, crack counts, whether the target was held
    std::optional<CreepFailure> failure; ///< when stop == Failure
};

template <class Archive>
void serialize(Archive& a, StressHoldResult& r) {
    raw_all(a, r.stop, r.record);
    a(r.failure);
}

/// Runs one load stage (LabTest::begin_load_stage is called here).
StressHoldResult stress_hold(LabTest& test, const StressHold& stage);

}  // namespace creepdem
