#pragma once
// Each sub-command of the creepdem CLI lives in its own cmd_<name>.cpp and registers itself here.
// A registration adds a CLI11 sub-command and, when that sub-command is chosen, stores the action to run
// after parsing. Actions return an exit code (core/error.hpp) and may throw InputError/SimulationError.

#include <functional>

#include <CLI/CLI.hpp>

namespace creepdem::cli {

using Action = std::function<int()>;

void register_analytic(CLI::App& app, Action& action);
void register_analytic_study(CLI::App& app, Action& action);
void register_run(CLI::App& app, Action& action);
void register_resume(CLI::App& app, Action& action);
void register_sweep(CLI::App& app, Action& action);
void register_bench(CLI::App& app, Action& action);
void register_fit(CLI::App& app, Action& action);
void register_compare(CLI::App& app, Action& action);
void register_synthetic_lab(CLI::App& app, Action& action);
void register_calibrate(CLI::App& app, Action& action);
void register_compose(CLI::App& app, Action& action);
void register_crack_pattern(CLI::App& app, Action& action);

}  // namespace creepdem::cli
