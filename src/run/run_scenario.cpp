#include "run/run_scenario.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "protocols/brazilian.hpp"
#include "protocols/creep.hpp"
#include "protocols/settle.hpp"
#include "protocols/uniaxial.hpp"
#include "specimen/specimen_cache.hpp"
#include "record/run_recorder.hpp"
#include "specimen/random_placement.hpp"

namespace creepdem {

World build_world(const Scenario& s) {
    World world(s.world);
    for (const auto& w : s.walls) world.add_wall(w);
    world.set_default_models(s.ball_ball, s.ball_wall);
    if (s.random_particles) place_random_disks(world, *s.random_particles, s.seed);
    world.sort_particles_spatially();
    return world;
}

int run_scenario(Scenario scenario, const RunOverrides& overrides) {
    if (overrides.out_dir) scenario.output.dir = *overrides.out_dir;
    if (overrides.threads) scenario.world.threads = *overrides.threads;
    if (overrides.max_steps) {
        std::visit([&](auto& p) {
            p.max_steps = p.max_steps == 0 ? *overrides.max_steps : std::min(p.max_steps, *overrides.max_steps);
        }, scenario.protocol);
    }
    RecorderOptions options{scenario.output.dir, scenario.output.flush_seconds, scenario.output.vtk, overrides.progress,
                           overrides.pictures};
    if (scenario.specimen) {
        const Specimen specimen = obtain_specimen(*scenario.specimen, scenario.world.threads, overrides.progress);
        if (std::holds_alternative<CreepProtocolDef>(scenario.protocol)) return run_creep(scenario, specimen, options);
        if (std::holds_alternative<BrazilianProtocolDef>(scenario.protocol)) return run_brazilian(scenario, specimen, options);
        return run_uniaxial(scenario, specimen, options);
    }
    World world = build_world(scenario);
    return run_settle(scenario, world, options);
}

}  // namespace creepdem
