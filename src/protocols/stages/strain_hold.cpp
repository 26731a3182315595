#include "protocols/stages/strain_hold.hpp"

#include <fmt/format.h>

namespace creepdem {

StrainHoldResult strain_hold(LabTest& test, const StrainHold& stage) {
    RockWorld& rock = test.rock();
    World& world = rock.world;
    world.walls()[rock.top].velocity = world.walls()[rock.bottom].velocity = {0.0, 0.0};
    const std::uint64_t every = test.settings().history_every;
    StrainHoldResult r;
    r.first_row = test.last_row();
    r.stress_at_start = axial_stress(rock);
    const std::uint64_t start = world.step_count();
    const double t_start = world.time(), t_end = t_start + stage.duration / test.settings().time_scale;
    while (world.time() < t_end) {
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
    return r;
}

}  // namespace creepdem
