#include "run/run_scenario.hpp"

#include <cstdio>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "io/text_file.hpp"
#include "protocols/brazilian.hpp"
#include "protocols/creep.hpp"
#include "protocols/settle.hpp"
#include "protocols/uniaxial.hpp"
#include "record/run_recorder.hpp"
#include "run/branch.hpp"
#include "run/resume.hpp"
#include "run/run_header.hpp"
#include "run/strength_first.hpp"
#include "specimen/random_placement.hpp"
#include "specimen/specimen_cache.hpp"

namespace creepdem {

World build_world(const Scenario& s) {
    World world(s.world);
    for (const auto& w : s.walls) world.add_wall(w);
    world.set_default_models(s.ball_ball, s.ball_wall);
    if (s.random_particles) place_random_disks(world, *s.random_particles, s.seed);
    world.sort_particles_spatially();
    return world;
}

namespace {

int run_test(const Scenario& scenario, const Specimen& specimen, const RecorderOptions& options) {
    if (const auto* creep = std::get_if<CreepProtocolDef>(&scenario.protocol)) {
        if (creep->stress_ratios.empty()) return run_creep(scenario, specimen, options);
        const StrengthFirst first = with_measured_strength(scenario, specimen, options);
        if (first.interrupted_code != 0) return first.interrupted_code;
        return run_creep(first.scenario, specimen, options);
    }
    if (std::holds_alternative<BrazilianProtocolDef>(scenario.protocol)) return run_brazilian(scenario, specimen, options);
    return run_uniaxial(scenario, specimen, options);
}

int run_scenario_here(Scenario& scenario, const RunOverrides& overrides);

}  // namespace

int run_scenario(Scenario scenario, const RunOverrides& overrides) {
    try {
        return run_scenario_here(scenario, overrides);
    } catch (const KeyedInputError& e) {  // found after parsing: located at its key as the parser would
        throw locate_key_error(scenario, e);
    }
}

namespace {

int run_scenario_here(Scenario& scenario, const RunOverrides& overrides) {
    if (overrides.out_dir) scenario.output.dir = *overrides.out_dir;
    if (overrides.threads) scenario.world.threads = *overrides.threads;
    if (overrides.checkpoint_every) scenario.output.checkpoint_every = *overrides.checkpoint_every;
    if (overrides.vtk_frames) scenario.output.vtk_frames = *overrides.vtk_frames;
    if (overrides.max_steps) {
        std::visit([&](auto& p) {
            p.max_steps = p.max_steps == 0 ? *overrides.max_steps : std::min(p.max_steps, *overrides.max_steps);
        }, scenario.protocol);
    }
    for (const std::string& w : scenario.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    if (overrides.strict && !scenario.warnings.empty())
        throw InputError(scenario.warnings.front() + " (an error with --strict)");
    RecorderOptions options{scenario.output.dir, scenario.output.flush_seconds, scenario.output.vtk, overrides.progress,
                            overrides.pictures, std::nullopt, overrides.resume};
    if (!scenario.specimen) {
        World world = build_world(scenario);
        check_runnable(world, scenario);
        return run_settle(scenario, world, options);
    }
    const Specimen specimen = overrides.specimen        ? *overrides.specimen
                              : scenario.specimen->state ? branch_specimen(scenario)
                                                         : obtain_specimen(*scenario.specimen, scenario.world.threads, overrides.progress);
    // Tests on a specimen save themselves (docs/checkpoints.md): periodically, and when interrupted.
    const std::filesystem::path checkpoint = checkpoint_path(scenario.output.dir);
    RunHeader header{scenario.file, scenario.text, scenario.overrides, overrides.max_steps.value_or(0), overrides.pictures,
                     overrides.vtk_frames.value_or(0), specimen};
    options.checkpoint = CheckpointPolicy{checkpoint, scenario.output.checkpoint_every, scenario_identity(scenario),
                                          checkpoint_layout(), to_bytes(header), scenario.output.final_state};
    int code = run_test(scenario, specimen, options);
    if (overrides.strict && code == kExitOk) {
        const auto summary = nlohmann::json::parse(read_text_file(scenario.output.dir / "summary.json"));
        if (summary.value("suspect", false)) {
            std::fprintf(stderr, "creepdem: the results are suspect (summary.json suspect_reasons); exit 1 with --strict\n");
            code = kExitSimulationFailure;
        }
    }
    // A run that ended has nothing to continue: its checkpoint goes (an interrupted one keeps it).
    std::error_code ignored;
    std::filesystem::remove(checkpoint, ignored);
    return code;
}

}  // namespace
}  // namespace creepdem
