#pragma once
// Stage: consolidate a confined specimen to an isotropic stress before a triaxial test: the top
// platen's servo brings the axial stress to the confining stress while the side walls' servo holds it
// laterally (LabTest::set_confinement, set here), until both are within a tolerance and the assembly is
// at rest. The gauges then take the consolidated state as their reference, so that the strains of the
// stages that follow are those of the deviatoric loading (the convention of triaxial testing).

#include <cstdint>

#include "protocols/stages/lab_test.hpp"

namespace creepdem {

struct Consolidate {
    double stress = 0.0;                 ///< isotropic stress [Pa], > 0
    ServoSettings servo{0.5, 0.5};       ///< of the top platen and the side walls
    double tolerance = 0.02;             ///< axial and lateral stress within this relative error [-]
    double unbalanced_ratio = 1e-3;      ///< and the unbalanced-force ratio below this [-]
    std::uint64_t max_steps = 200000;
};

enum class ConsolidateStop { Consolidated, StepLimit };

struct ConsolidateResult {
    ConsolidateStop stop = ConsolidateStop::Consolidated;
    std::uint64_t steps = 0;
    double axial_stress = 0.0, lateral_stress = 0.0;  ///< at the end [Pa]
    std::size_t first_row = 0, last_row = 0;
};

ConsolidateResult consolidate(LabTest& test, const Consolidate& stage);

}  // namespace creepdem
