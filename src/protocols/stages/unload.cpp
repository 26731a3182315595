#include "protocols/stages/unload.hpp"

#include <fmt/format.h>

namespace creepdem {

namespace {

struct UnloadLoop {
    std::uint64_t start = 0;      // the world's step count at the stage's start
    double stress_at_start = 0.0; // [Pa]
    UnloadResult r;
};

}  // namespace

UnloadResult unload(LabTest& test, const Unload& stage) {
    if (auto done = test.replayed_result<UnloadResult>()) return *done;
    RockWorld& rock = test.rock();
    World& world = rock.world;
    std::span<Wall> walls = world.walls();
    const std::uint64_t every = test.settings().history_every;
    UnloadLoop loop;
    if (!test.resumed(loop)) {
        loop.r.first_row = test.last_row();
        loop.start = world.step_count();
        loop.stress_at_start = axial_stress(rock);
    }
    UnloadResult& r = loop.r;
    const std::uint64_t start = loop.start;
    const double v = stage.strain_rate * rock.h0 / 2.0;
    const double stress_at_start = loop.stress_at_start;
    while (axial_stress(rock) > stage.to_stress) {
        test.step_boundary(loop);
        const std::uint64_t k = world.step_count() - start;
        if (stage.max_steps && k >= stage.max_steps) { r.stop = UnloadStop::StepLimit; break; }
        walls[rock.bottom].velocity = {0.0, -v};
        walls[rock.top].velocity = {0.0, v};
        test.step();
        if ((k + 1) % every == 0) {
            const RockGauges g = test.sample();
            const double span = stress_at_start - stage.to_stress;
            test.progress(span > 0.0 ? (stress_at_start - g.axial_stress) / span : 1.0,
                          fmt::format("unloading: stress {:.3g} MPa", g.axial_stress / 1e6));
        }
    }
    walls[rock.bottom].velocity = walls[rock.top].velocity = {0.0, 0.0};
    r.steps = world.step_count() - start;
    test.sample_if_new();
    r.stress_at_end = test.last_sample().gauges.axial_stress;
    r.strain_at_end = test.last_sample().gauges.axial_strain;
    r.last_row = test.last_row();
    return test.completed(r);
}

}  // namespace creepdem
