#pragma once
// Each sub-command of the creepdem CLI lives in its own cmd_<name>.cpp and registers itself here.
// A registration adds a CLI11 sub-command and, when that sub-command is chosen, stores the action to run
// after parsing. Actions return an exit code (core/error.hpp) and may throw InputError/SimulationError.

#include <algorithm>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

namespace creepdem::cli {

using Action = std::function<int()>;

/// The name in `names` closest to `word` (Levenshtein distance), for "did you mean" messages.
inline std::string nearest(std::string_view word, const std::vector<std::string>& names) {
    std::string best;
    std::size_t best_d = std::string::npos;
    for (const std::string& n : names) {
        std::vector<std::size_t> row(n.size() + 1);
        for (std::size_t j = 0; j <= n.size(); ++j) row[j] = j;
        for (std::size_t i = 1; i <= word.size(); ++i) {
            std::size_t diagonal = row[0];
            row[0] = i;
            for (std::size_t j = 1; j <= n.size(); ++j) {
                const std::size_t up = row[j];
                row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (word[i - 1] == n[j - 1] ? 0 : 1)});
                diagonal = up;
            }
        }
        if (row[n.size()] < best_d) {
            best_d = row[n.size()];
            best = n;
        }
    }
    return best;
}

void register_analytic(CLI::App& app, Action& action);
void register_analytic_study(CLI::App& app, Action& action);
void register_run(CLI::App& app, Action& action);
void register_resume(CLI::App& app, Action& action);
void register_sweep(CLI::App& app, Action& action);
void register_creep_life(CLI::App& app, Action& action);
void register_bench(CLI::App& app, Action& action);
void register_fit(CLI::App& app, Action& action);
void register_compare(CLI::App& app, Action& action);
void register_synthetic_lab(CLI::App& app, Action& action);
void register_calibrate(CLI::App& app, Action& action);
void register_compose(CLI::App& app, Action& action);
void register_crack_pattern(CLI::App& app, Action& action);

}  // namespace creepdem::cli
