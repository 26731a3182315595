#include "protocols/stages/strain_hold.hpp"

#include <fmt/format.h>

namespace creepdem {

namespace {

struct StrainHoldLoop {
    std::uint64_t start = 0;  // the world's step count at the stage's start
    double t_start = 0.0;     // the world's time then [s]
    StrainHoldResult r;
};

}  // namespace

StrainHoldResult strain_hold(LabTest& test, const StrainHold& stage) {
    if (auto done = test.replayed_result<StrainHoldResult>()) return *done;
    RockWorld& rock = test.rock();
    World& world = rock.world;
    const std::uint64_t every = test.settings().history_every;
    StrainHoldLoop loop;
    if (!test.resumed(loop)) {
        world.walls()[rock.top].velocity = world.walls()[rock.bottom].velocity = {0.0, 0.0};
        loop.r.first_row = test.last_row();
        loop.r.stress_at_start = axial_stress(rock);
        loop.start = world.step_count();
        loop.t_start = world.time();
    }
    StrainHoldResult& r = loop.r;
    const std::uint64_t start = loop.start;
    const double t_start = loop.t_start, t_end = t_start + stage.duration / test.settings().time_scale;
    while (world.time() < t_end) {
        test.step_boundary(loop);
        const std::uint64_t k = world.step_count() - start;
        if (stage.max_steps && k >= stage.max_steps) { r.stop = HoldStop::StepLimit; break; }
        test.step();
        if ((k + 1) % every == 0) {
            const RockGauges g = test.sample();
            test.progress((world.time() - t_start) / (t_end - t_start),
                          fmt::format("strain hold {:.3g} h stress {:.3g} MPa", test.physical_time() / 3600.0, g.axial_stress / 1e6));
        }
    }
    r.steps = world.step_count() - start;
    test.sample_if_new();
    r.stress_at_end = test.last_sample().gauges.axial_stress;
    r.last_row = test.last_row();
    return test.completed(r);
}

}  // namespace creepdem
