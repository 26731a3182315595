#pragma once
// Stage: relax with the platens held still until the unbalanced-force ratio is small, so that the
// locked-in genesis stress redistributes; then the gauges take the relaxed state as their reference
// (H0, W0: strains are measured from here).

#include <cstdint>

#include "protocols/stages/lab_test.hpp"

namespace creepdem {

struct Relax {
    double unbalanced_ratio = 1e-3;     ///< stop below this unbalanced-force ratio [-]
    std::uint64_t max_steps = 20000;    ///< or after this many steps
};

enum class RelaxStop { Equilibrium, StepLimit };

struct RelaxResult {
    RelaxStop stop = RelaxStop::Equilibrium;
    std::uint64_t steps = 0;
    double unbalanced_ratio = 0.0;      ///< at the end [-]
};

/// Cycles in blocks of 100 steps, testing the ratio after each; samples nothing.
RelaxResult relax(LabTest& test, const Relax& stage);

}  // namespace creepdem
