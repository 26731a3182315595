#pragma once
// Branching from a finished test (docs/checkpoints.md "Branching"): `[specimen] state =
// "DIR/final_state.bin"` starts a test from the grains, contacts (broken bonds, creep branches and
// all) and walls that another test left, as one loaded block of rock feeds several tests in a lab
// series. The state carries its contacts' parameters, so the branch must describe the same material:
// its [simulation] thickness, [contacts] and [[flaws]], and a creep test's time scale, must equal the
// source's, and both must be confined or neither.

#include "scenario/scenario.hpp"
#include "specimen/specimen.hpp"

namespace creepdem {

/// The specimen of a branch: the source test's specimen with its final world. Throws InputError
/// naming the file and what differs.
Specimen branch_specimen(const Scenario& branch);

}  // namespace creepdem
