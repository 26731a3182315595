#include "protocols/stages/relax.hpp"

namespace creepdem {

RelaxResult relax(LabTest& test, const Relax& stage) {
    RockWorld& rock = test.rock();
    for (Wall& w : rock.world.walls()) w.velocity = {0.0, 0.0};
    RelaxResult r;
    r.steps = relax_rock(rock, stage.unbalanced_ratio, stage.max_steps);
    r.unbalanced_ratio = rock.world.unbalanced_force_ratio();
    r.stop = r.unbalanced_ratio < stage.unbalanced_ratio ? RelaxStop::Equilibrium : RelaxStop::StepLimit;
    return r;
}

}  // namespace creepdem
