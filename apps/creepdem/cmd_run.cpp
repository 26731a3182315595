// `creepdem run SCENARIO.toml`: runs a scenario file (docs/scenario.md) and writes its outputs.
// `creepdem resume DIR`: continues a run from its checkpoint (docs/checkpoints.md).

#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "run/resume.hpp"
#include "run/run_scenario.hpp"
#include "number_checks.hpp"

namespace creepdem::cli {

namespace {

// The options `run` and `resume` share: they change how a run goes, never its results.
struct RunningOptions {
    int threads = 0;
    bool quiet = false;
    double checkpoint_every = -1.0;
};

void add_running_options(CLI::App* cmd, RunningOptions& o) {
    cmd->add_option("--threads", o.threads, "OpenMP threads, exactly this many (default: [simulation].threads, whose default 0 = auto: up to all cores, chosen by measurement)")
        ->check(whole_number(1, 1024));
    cmd->add_flag("--quiet", o.quiet, "No progress output");
    cmd->add_option("--checkpoint-every", o.checkpoint_every,
                    "Seconds of wall clock between checkpoints (default: [output].checkpoint_every, 600; 0 = only when interrupted)")
        ->check(number_in(0.0, 1e9, "a number of seconds in [0, 1e9]"));
}

void apply(const RunningOptions& o, RunOverrides& ov) {
    if (o.threads > 0) ov.threads = o.threads;
    if (o.checkpoint_every >= 0.0) ov.checkpoint_every = o.checkpoint_every;
    ov.progress = !o.quiet;
}

}  // namespace

void register_run(CLI::App& app, Action& action) {
    auto* cmd = app.add_subcommand("run", "Run a scenario file (TOML; see docs/scenario.md)");
    struct Options {
        std::string scenario;
        std::string out;
        std::vector<std::string> set;
        std::uint64_t max_steps = 0;
        bool no_pictures = false;
        std::uint32_t vtk_frames = 0;
        bool strict = false;
        RunningOptions running;
    };
    auto opt = std::make_shared<Options>();
    cmd->add_option("scenario", opt->scenario, "Scenario file (.toml)")->required();
    cmd->add_option("--out", opt->out, "Output directory (default: [output].dir of the scenario)");
    cmd->add_option("--set", opt->set,
                    "Override a scenario key, KEY=VALUE with a dotted key (e.g. contacts.bond.tensile_strength=25e6); "
                    "checked like the file; repeatable")
        ->allow_extra_args(false);
    cmd->add_option("--max-steps", opt->max_steps, "Stop after at most this many steps (quick looks, tests)")
        ->check(whole_number(1));
    cmd->add_flag("--no-pictures", opt->no_pictures, "Skip the PNG specimen pictures (faster; plots are still drawn)");
    cmd->add_option("--vtk-frames", opt->vtk_frames,
                    "VTK frames of the test, first and last included (default: [output].vtk_frames, 20)")
        ->check(whole_number(2, 100000));
    cmd->add_flag("--strict", opt->strict,
                  "Input warnings (values out of scale for rock: a unit slip?) are errors, suspect results exit 1");
    add_running_options(cmd, opt->running);
    cmd->callback([&action, opt] {
        action = [opt] {
            Scenario s = read_scenario(opt->scenario, opt->set);
            RunOverrides o;
            if (!opt->out.empty()) o.out_dir = opt->out;
            if (opt->max_steps > 0) o.max_steps = opt->max_steps;
            o.pictures = !opt->no_pictures;
            if (opt->vtk_frames > 0) o.vtk_frames = opt->vtk_frames;
            o.strict = opt->strict;
            apply(opt->running, o);
            install_interrupt_handlers();
            return run_scenario(std::move(s), o);
        };
    });
}

void register_resume(CLI::App& app, Action& action) {
    auto* cmd = app.add_subcommand("resume", "Continue an interrupted run from DIR/checkpoint.bin (docs/checkpoints.md)");
    struct Options {
        std::string dir;
        RunningOptions running;
    };
    auto opt = std::make_shared<Options>();
    cmd->add_option("dir", opt->dir, "Output directory of the run")->required();
    add_running_options(cmd, opt->running);
    cmd->callback([&action, opt] {
        action = [opt] {
            RunOverrides o;
            apply(opt->running, o);
            install_interrupt_handlers();
            return resume_run(opt->dir, o);
        };
    });
}

}  // namespace creepdem::cli
