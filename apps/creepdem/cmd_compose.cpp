// `creepdem compose RUN_DIR... --out DIR`: lays finished runs side by side.
//   Uniaxial runs (Xia et al. 2021, Figures 9 and 10): one stress-strain plot with every run's curve,
//   the crack pictures at crack initiation, at the peak and at the end in one row each, the rose
//   diagrams in one row, and figures.csv with each run's UCS, E50, crack totals, main cluster,
//   wing-crack and coalescence angles. scripts/figure9.sh runs the paper's three flaw examples and the
//   intact one, then this. Library: analysis/compose_runs.hpp.
//   Creep runs in physical time (Figure 7b): the grains' displacement in one hold, and its non-affine
//   part, on one colour scale per row. Library: analysis/creep_displacement.hpp.

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "analysis/compose_runs.hpp"
#include "analysis/creep_displacement.hpp"
#include "commands.hpp"
#include "core/error.hpp"

namespace creepdem::cli {

void register_compose(CLI::App& app, Action& action) {
    struct Options {
        std::vector<std::string> runs;
        std::string out;
        std::vector<std::string> labels;
        std::string title = "Uniaxial compression";
        int stage = 0;
        int panel_width = 1100;
    };
    auto opt = std::make_shared<Options>();
    auto* cmd = app.add_subcommand(
        "compose",
        "Lay finished runs side by side. Uniaxial runs (the paper's Figures 9 and 10): OUT/stress_strain.png (all "
        "curves), OUT/initiation_cracks.png, OUT/peak_cracks.png, OUT/final_cracks.png and OUT/crack_rose.png (one "
        "panel per run) and OUT/figures.csv (UCS, E50, cracks, main crack cluster, wing-crack and coalescence angles "
        "per run). Creep runs in physical time (Figure 7b): OUT/creep_displacement.png and "
        "OUT/creep_displacement_nonaffine.png (each grain's displacement in one hold, and what is left of it after "
        "the uniform creep strain, on one colour scale) and OUT/creep_displacement.csv. Each RUN_DIR is the output "
        "directory of `creepdem run`, run with pictures (no --no-pictures); all of one protocol.");
    cmd->add_option("runs", opt->runs, "run output directories, in the order of the panels")->required();
    cmd->add_option("--out", opt->out, "output directory (created if missing)")->required();
    cmd->add_option("--labels", opt->labels, "comma-separated legend/panel titles, one per run (default: scenario names)")
        ->delimiter(',');
    cmd->add_option("--title", opt->title, "title of the stress-strain plot")->capture_default_str();
    cmd->add_option("--stage", opt->stage,
                    "creep runs: the hold (1-based) whose displacement is shown (default: the last one every run held "
                    "to its end)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--panel-width", opt->panel_width, "creep runs: width of each run's panel [px], 200 to 4000")
        ->capture_default_str();
    cmd->callback([&action, opt] {
        action = [opt] {
            std::vector<std::filesystem::path> runs(opt->runs.begin(), opt->runs.end());
            const std::string protocol = analysis::read_run_protocol(runs.front());
            for (const auto& r : runs)
                if (const std::string p = analysis::read_run_protocol(r); p != protocol)
                    throw InputError(fmt::format("compose: {} is a {} run but {} is a {} run; compose runs of one protocol",
                                                 runs.front().string(), protocol, r.string(), p));
            std::vector<std::filesystem::path> written;
            if (protocol == "creep") {
                analysis::CreepComposeOptions o;
                o.labels = opt->labels;
                o.stage = opt->stage;
                o.panel_width_px = opt->panel_width;
                written = analysis::compose_creep_displacements(runs, opt->out, o);
            } else {
                if (opt->stage != 0 || opt->panel_width != 1100)
                    throw InputError("compose: --stage and --panel-width are for creep runs");
                analysis::ComposeOptions o;
                o.labels = opt->labels;
                o.title = opt->title;
                written = analysis::compose_runs(runs, opt->out, o);
            }
            std::printf("creepdem compose: %zu runs -> %s\n", runs.size(), opt->out.c_str());
            for (const auto& p : written) std::printf("  %s\n", p.string().c_str());
            return kExitOk;
        };
    });
}

}  // namespace creepdem::cli
