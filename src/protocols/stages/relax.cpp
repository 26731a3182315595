#include "protocols/stages/relax.hpp"

namespace creepdem {

RelaxResult relax(LabTest& test, const Relax& stage) {
    if (auto done = test.replayed_result<RelaxResult>()) return *done;
    RockWorld& rock = test.rock();
    RelaxResult r;
    if (!test.resumed(r)) rock.world.walls()[rock.top].velocity = rock.world.walls()[rock.bottom].velocity = {0.0, 0.0};
    while (r.steps < stage.max_steps) {
        test.step_boundary(r);
        for (int k = 0; k < 100; ++k) test.step();
        r.steps += 100;
        if (rock.world.unbalanced_force_ratio() < stage.unbalanced_ratio) break;
    }
    reset_gauges(rock);
    r.unbalanced_ratio = rock.world.unbalanced_force_ratio();
    r.stop = r.unbalanced_ratio < stage.unbalanced_ratio ? RelaxStop::Equilibrium : RelaxStop::StepLimit;
    return test.completed(r);
}

}  // namespace creepdem
