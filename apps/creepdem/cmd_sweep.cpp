// `creepdem sweep SWEEP.toml --out DIR`: a base scenario run at every point of a parameter sweep,
// locally (--jobs N) or over MPI ranks under mpirun (docs/sweeps.md).

#include <string>

#include "commands.hpp"
#include "core/interrupt.hpp"
#include "sweep/sweep_definition.hpp"
#include "sweep/sweep_runner.hpp"
#include "number_checks.hpp"

namespace creepdem::cli {

void register_sweep(CLI::App& app, Action& action) {
    auto* cmd = app.add_subcommand("sweep", "Run a scenario at every point of a parameter sweep (docs/sweeps.md)");
    struct Options {
        std::string sweep, out, points;
        int jobs = 1, threads = 1;
        bool quiet = false;
    };
    auto opt = std::make_shared<Options>();
    cmd->add_option("sweep", opt->sweep, "Sweep file (.toml)")->required();
    cmd->add_option("--out", opt->out, "Output folder (default: out/<sweep file name>)");
    cmd->add_option("--jobs", opt->jobs, "Points run at once on this machine (ignored under mpirun: one per rank)")
        ->check(whole_number(1, 1024));
    cmd->add_option("--threads", opt->threads, "OpenMP threads of each point's run (default 1)")->check(whole_number(1, 1024));
    cmd->add_option("--points", opt->points,
                    "Run only these points (numbers from 1 as in point_NNNN, e.g. 1-5,8); the others not run before "
                    "are listed as not_run");
    cmd->add_flag("--quiet", opt->quiet, "No line per point");
    cmd->callback([&action, opt] {
        action = [opt] {
            const SweepDef def = read_sweep(opt->sweep);
            SweepOptions o;
            o.out = opt->out.empty() ? std::filesystem::path("out") / std::filesystem::path(opt->sweep).stem()
                                   : std::filesystem::path(opt->out);
            o.jobs = opt->jobs;
            o.threads = opt->threads;
            o.progress = !opt->quiet;
            if (!opt->points.empty()) o.only = parse_point_selection(opt->points, def.points.size());
            install_interrupt_handlers();
            return run_sweep(def, o);
        };
    });
}

}  // namespace creepdem::cli
