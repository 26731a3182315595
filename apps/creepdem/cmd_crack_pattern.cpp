// `creepdem crack-pattern RUN_DIR`: the crack-pattern analysis of a finished run again, from its
// cracks.csv, summary.json and history.csv, optionally with other distances (how the cluster and
// wing angles depend on the definitions). Library: analysis/reanalyse_run.hpp; docs/crack-pattern.md.

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "analysis/reanalyse_run.hpp"
#include "commands.hpp"
#include "core/error.hpp"
#include "number_checks.hpp"

namespace creepdem::cli {

void register_crack_pattern(CLI::App& app, Action& action) {
    struct Options {
        std::string run;
        std::string out;
        double link = 0.0, tip = 0.0, reach = 0.0;
        CLI::Option *link_option = nullptr, *tip_option = nullptr, *reach_option = nullptr;
    };
    auto opt = std::make_shared<Options>();
    auto* cmd = app.add_subcommand(
        "crack-pattern",
        "Analyse the cracks of a finished run again (clusters, orientations, wing cracks, coalescence; "
        "docs/crack-pattern.md): writes OUT/crack_pattern.json, OUT/clusters.csv and OUT/crack_rose.png. With the "
        "run's own distances it reproduces the run's results.crack_pattern.");
    cmd->add_option("run", opt->run, "run output directory (with summary.json and cracks.csv)")->required();
    cmd->add_option("--out", opt->out, "output directory (default: RUN/crack_pattern)");
    opt->link_option = cmd->add_option("--link-distance", opt->link,
                                       "cracks this close are one cluster [m] (default: the run's; 4 x the largest grain radius)")
                           ->check(positive_number());
    opt->tip_option = cmd->add_option("--tip-radius", opt->tip,
                                      "a crack this close to a flaw tip starts a wing [m] (default: the link distance)")
                          ->check(positive_number());
    opt->reach_option = cmd->add_option("--reach", opt->reach, "furthest wing crack from its tip [m] (default: the flaw length)")
                            ->check(positive_number());
    cmd->callback([&action, opt] {
        action = [opt] {
            analysis::ReanalysisOptions o;
            if (opt->link_option->count()) o.link_distance = opt->link;
            if (opt->tip_option->count()) o.tip_radius = opt->tip;
            if (opt->reach_option->count()) o.reach = opt->reach;
            const std::filesystem::path run(opt->run);
            const std::filesystem::path out = opt->out.empty() ? run / "crack_pattern" : std::filesystem::path(opt->out);
            const auto j = analysis::reanalyse_run(run, out, o);
            std::printf("creepdem crack-pattern: %s: %zu cracks in %zu clusters -> %s\n", opt->run.c_str(),
                        j["cracks"]["total"].get<std::size_t>(), j["clusters"]["count"].get<std::size_t>(), out.c_str());
            return kExitOk;
        };
    });
}

}  // namespace creepdem::cli
