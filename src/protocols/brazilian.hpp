#pragma once
// The Brazilian test (indirect tension; ISRM 1978 suggested method, one of PFC's standard calibration
// tests of the bonded-particle model): the specimen is trimmed to the largest centred disc (the grains
// wholly inside it), placed between the two platens and compressed along a diameter at a constant
// rate until the force falls past its peak. The indirect tensile strength is
//     sigma_t = 2 F / (pi D t),
// F the peak platen force, D the disc's diameter, t the thickness (the elastic solution for two
// opposite line loads on a disc, Timoshenko & Goodier, Sect. 41: a uniform tension 2F/(pi D t) across
// the loaded diameter). Composition: relax, then a strain ramp (stages/); the platens need friction
// ([contacts.ball_wall] friction > 0), otherwise a disc held at two points slides out sideways.

#include "record/run_recorder.hpp"
#include "scenario/scenario.hpp"
#include "specimen/specimen.hpp"

namespace creepdem {

int run_brazilian(const Scenario& scenario, const Specimen& specimen, const RecorderOptions& options);

}  // namespace creepdem
