// creepdem command-line entry point: parse, run the chosen sub-command, map errors to exit codes
// (0 ok, 1 simulation failure, 2 input error, 130 interrupted with the state saved).

#include <cstdio>
#include <algorithm>
#include <exception>
#include <new>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "number_checks.hpp"
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/error.hpp"
#include "core/excerpt.hpp"
#include "core/interrupt.hpp"
#include "record/build_commit.hpp"

int main(int argc, char** argv) {
    using namespace creepdem;
    CLI::App app{"creepdem " CREEPDEM_VERSION
                 " - Distinct Element simulation of rock creep (Burger's Bonded Model, Xia et al. 2021)"};
    app.require_subcommand(1);
    app.set_version_flag("--version", fmt::format("creepdem {} (commit {})", CREEPDEM_VERSION, build_commit()));

    cli::Action action;
    cli::register_analytic(app, action);
    cli::register_analytic_study(app, action);
    cli::register_run(app, action);
    cli::register_resume(app, action);
    cli::register_sweep(app, action);
    cli::register_creep_life(app, action);
    cli::register_bench(app, action);
    cli::register_fit(app, action);
    cli::register_compare(app, action);
    cli::register_synthetic_lab(app, action);
    cli::register_calibrate(app, action);
    cli::register_compose(app, action);
    cli::register_crack_pattern(app, action);
    cli::check_every_number(app);  // "--x: expected a whole number >= 0, got -3" instead of a wrapped value

    // An unknown command is named, with the nearest one (CLI11 would say only "A subcommand is required").
    std::vector<std::string> names;
    for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) names.push_back(sub->get_name());
    if (argc >= 2 && argv[1][0] != '-' && std::find(names.begin(), names.end(), argv[1]) == names.end()) {
        std::fprintf(stderr, "creepdem: error: unknown command '%s'; did you mean '%s'? Commands: %s\n",
                     excerpt(argv[1]).c_str(), cli::nearest(argv[1], names).c_str(), fmt::format("{}", fmt::join(names, ", ")).c_str());
        return kExitInputError;
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);  // prints help or the parse error
        return code == 0 ? kExitOk : kExitInputError;
    }
    try {
        return action ? action() : kExitOk;
    } catch (const Interrupted& e) {
        if (!e.message.empty())
            std::fprintf(stderr, "creepdem: interrupted: %s\n", e.message.c_str());
        else
            std::fprintf(stderr, "creepdem: interrupted at step %llu; the state is saved (summary.json says how to continue)\n",
                         e.step);
        return kExitInterrupted;
    } catch (const InputError& e) {
        std::fprintf(stderr, "creepdem: error: %s\n", e.what());
        return kExitInputError;
    } catch (const SimulationError& e) {
        std::fprintf(stderr, "creepdem: simulation failed: %s\n", e.what());
        return kExitSimulationFailure;
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "creepdem: out of memory: the run asked for more memory than this machine has (fewer or "
                             "larger grains, or a smaller region)\n");
        return kExitSimulationFailure;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "creepdem: internal error: %s\n", e.what());
        return kExitSimulationFailure;
    }
}
