#pragma once
// Several uniaxial runs side by side (Xia et al. 2021, Figure 9: the 15, 45 and 80 degree flaws,
// with the intact specimen for reference). From each run directory it reads history.csv
// (axial_strain, axial_stress), summary.json and pictures/final_cracks.png, and writes into `out`:
//   stress_strain.png (+ .gp, .dat)  every run's stress-strain curve in one gnuplot plot
//   initiation_cracks.png, peak_cracks.png, final_cracks.png
//                                    the crack pictures at crack initiation, at the peak (Fig. 10's
//                                    stages; when every run drew them) and at the end, one row each
//   crack_rose.png                   the rose diagrams in one row (when every run has crack_rose.png)
// A run analysed again with `creepdem crack-pattern RUN` contributes that analysis (RUN/crack_pattern/).
//   figures.csv                      one row per run: UCS, E50, crack totals, main cluster, wings,
//                                    coalescence (the numbers to set beside the paper's Figs. 9-10)
// Works on any list of uniaxial run directories (`creepdem compose`, scripts/figure9.sh).

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace creepdem::analysis {

/// What the composition needs from one run directory.
struct ComposedRun {
    std::filesystem::path dir;
    std::string label;                  ///< the curve's legend and the picture's title
    std::vector<double> axial_strain;   ///< [-]
    std::vector<double> axial_stress;   ///< [Pa]
    nlohmann::json summary;             ///< summary.json (results.crack_pattern: see read_composed_run)
    std::filesystem::path crack_pattern_dir;  ///< where crack_rose.png is: dir, or dir/crack_pattern
};

/// Reads a run directory. When the run was analysed again by `creepdem crack-pattern RUN` (default
/// output RUN/crack_pattern/), that analysis replaces results.crack_pattern and its rose is used.
/// InputError naming the file when summary.json or history.csv is missing or malformed, or
/// history.csv lacks the axial_strain/axial_stress columns (not a uniaxial run).
ComposedRun read_composed_run(const std::filesystem::path& dir);

/// A run directory's summary.json; InputError naming the directory or the file when it is missing,
/// not JSON or not an object.
nlohmann::json read_run_summary(const std::filesystem::path& dir);
/// Text for one CSV field: commas and line breaks, which would break the row, become ';' and ' '.
std::string csv_text(std::string s);
/// A run's label: its scenario name, else the directory's name.
std::string run_label(const nlohmann::json& summary, const std::filesystem::path& dir);

/// The protocol a run directory's summary.json names (results.protocol: "uniaxial", "creep", ...);
/// InputError naming the file when it is missing, not JSON, or names none.
std::string read_run_protocol(const std::filesystem::path& dir);

/// One row of figures.csv per run (header first); missing numbers are written nan.
std::string figures_csv(const std::vector<ComposedRun>& runs);

struct ComposeOptions {
    std::vector<std::string> labels;  ///< one per run, or empty: the runs' scenario names
    std::string title = "Uniaxial compression";
};

/// Composes the runs into `out` (created if missing); returns the files written. InputError for no
/// runs, a label count that differs from the run count, or a run without pictures/final_cracks.png.
std::vector<std::filesystem::path> compose_runs(const std::vector<std::filesystem::path>& run_dirs,
                                                const std::filesystem::path& out, const ComposeOptions& options);

}  // namespace creepdem::analysis
