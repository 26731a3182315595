#include "protocols/stages/consolidate.hpp"

#include <cmath>

#include <fmt/format.h>

namespace creepdem {

namespace {

struct ConsolidateLoop {
    std::uint64_t start = 0;  // the world's step count at the stage's start
    ConsolidateResult r;
};

}  // namespace

ConsolidateResult consolidate(LabTest& test, const Consolidate& stage) {
    if (auto done = test.replayed_result<ConsolidateResult>()) return *done;
    RockWorld& rock = test.rock();
    World& world = rock.world;
    std::span<Wall> walls = world.walls();
    const std::uint64_t every = test.settings().history_every;
    ConsolidateLoop loop;
    if (!test.resumed(loop)) {
        test.set_confinement({stage.stress, stage.servo});
        walls[rock.bottom].velocity = {0.0, 0.0};
        loop.r.first_row = test.last_row();
        loop.start = world.step_count();
    }
    ConsolidateResult& r = loop.r;
    const std::uint64_t start = loop.start;
    while (true) {
        test.step_boundary(loop);
        const std::uint64_t k = world.step_count() - start;
        if (k >= stage.max_steps) { r.stop = ConsolidateStop::StepLimit; break; }
        test.servo_top_platen(stage.stress, stage.servo);
        test.step();
        if ((k + 1) % every != 0) continue;
        const RockGauges g = test.sample();
        const double axial_error = std::abs(g.top_force / rock.area - stage.stress) / stage.stress;
        const double lateral_error = std::abs(test.lateral_stress() - stage.stress) / stage.stress;
        test.progress(0.0, fmt::format("consolidating to {:.3g} MPa: axial {:.3g}, lateral {:.3g} MPa", stage.stress / 1e6,
                                       g.axial_stress / 1e6, test.lateral_stress() / 1e6));
        if (axial_error < stage.tolerance && lateral_error < stage.tolerance &&
            world.unbalanced_force_ratio() < stage.unbalanced_ratio)
            break;
    }
    walls[rock.top].velocity = {0.0, 0.0};
    r.steps = world.step_count() - start;
    test.sample_if_new();
    r.axial_stress = test.last_sample().gauges.axial_stress;
    r.lateral_stress = test.lateral_stress();
    reset_gauges(rock);
    r.last_row = test.last_row();
    return test.completed(r);
}

}  // namespace creepdem
