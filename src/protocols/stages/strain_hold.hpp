#pragma once
// Stage: hold the strain, both platens still, for a physical duration: the specimen's stress relaxes
// through its creep contacts (a stress-relaxation test), or a ramp's load is held while a crack
// cascade settles. History rows every history_every steps, one at its end.

#include <cstdint>

#include "protocols/stages/lab_test.hpp"

namespace creepdem {

struct StrainHold {
    double duration = 0.0;              ///< physical duration [s] (simulated: duration / time_scale)
    std::uint64_t max_steps = 0;        ///< steps of this stage; 0 = no limit
};

struct StrainHoldResult {
    HoldStop stop = HoldStop::Done;     ///< Done or StepLimit
    std::uint64_t steps = 0;
    double stress_at_start = 0.0;       ///< axial stress [Pa]
    double stress_at_end = 0.0;         ///< axial stress [Pa]
    std::size_t first_row = 0, last_row = 0;
};

StrainHoldResult strain_hold(LabTest& test, const StrainHold& stage);

}  // namespace creepdem
