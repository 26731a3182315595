#pragma once
// Stage: unload, the platens moving apart at a constant axial strain rate (each at rate H0 / 2) until
// the axial stress is down to a target (0 by default: the platens just leave the specimen), or a step
// count. History rows every history_every steps, one at its end.

#include <cstdint>

#include "protocols/stages/lab_test.hpp"

namespace creepdem {

struct Unload {
    double strain_rate = 0.2;           ///< axial strain rate of the unloading [1/s], > 0
    double to_stress = 0.0;             ///< stop when the axial stress is at or below this [Pa]
    std::uint64_t max_steps = 0;        ///< steps of this stage; 0 = no limit
};

enum class UnloadStop { Unloaded, StepLimit };

struct UnloadResult {
    UnloadStop stop = UnloadStop::Unloaded;
    std::uint64_t steps = 0;
    double stress_at_end = 0.0;         ///< [Pa]
    double strain_at_end = 0.0;         ///< the residual axial strain when unloaded [-]
    std::size_t first_row = 0, last_row = 0;
};

UnloadResult unload(LabTest& test, const Unload& stage);

}  // namespace creepdem
