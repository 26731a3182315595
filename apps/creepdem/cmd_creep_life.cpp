// `creepdem creep-life DIR... --out OUT`: the creep-life curve of single-stage creep tests at
// fractions of the strength (a sweep's folder or run folders): creep_life.csv, .json (the fitted
// law t_f = A exp(-b sigma/sigma_c)) and .png (docs/creep-life.md).

#include <cstdio>
#include <string>
#include <vector>

#include "commands.hpp"
#include "lab/creep_life.hpp"

namespace creepdem::cli {

void register_creep_life(CLI::App& app, Action& action) {
    auto* cmd = app.add_subcommand("creep-life", "The creep-life curve of single-stage creep tests (docs/creep-life.md)");
    struct Options {
        std::vector<std::string> inputs;
        std::string out, title = "creep life";
    };
    auto opt = std::make_shared<Options>();
    cmd->add_option("runs", opt->inputs, "Run folders, or a sweep's folder (its point_NNNN runs)")->required();
    cmd->add_option("--out", opt->out, "Output folder (default: the first input)");
    cmd->add_option("--title", opt->title, "Plot title");
    cmd->callback([&action, opt] {
        action = [opt] {
            std::vector<CreepLifePoint> points;
            for (const std::string& in : opt->inputs)
                for (const auto& run : creep_life_runs(in)) points.push_back(read_creep_life_point(run));
            const CreepLifeFit fit = fit_creep_life(points);
            const std::filesystem::path out(opt->out.empty() ? opt->inputs.front() : opt->out);
            write_creep_life(points, fit, out, opt->title);
            for (const auto& p : points)
                std::fprintf(stderr, "  r = %.3f  %6.2f MPa  %s %.4g s\n", p.stress_ratio, p.stress / 1e6,
                             p.failed ? "failed after" : "outlived its stage of", p.time_to_failure);
            if (fit.ok)
                std::fprintf(stderr, "creep life: t_f = %.4g s x exp(-%.4g sigma/sigma_c), R^2 = %.3f over %zu failures\n", fit.a,
                             fit.b, fit.r_squared, fit.points);
            else
                std::fprintf(stderr, "creep life: fewer than two failures after loading at different ratios: no law fitted\n");
            std::fprintf(stderr, "creep life: %s/creep_life.{csv,json,png}\n", out.string().c_str());
            return 0;
        };
    });
}

}  // namespace creepdem::cli
