#pragma once
// A parameter sweep (docs/sweeps.md): a base scenario and the points to run it at, read from a sweep
// file with the scenario files' strict, located checking.
//
//   base = "../ucs_small.toml"                      # relative to the sweep file
//   seeds = [1, 2, 3]                               # optional: every point at each simulation.seed
//   results = ["ucs_Pa", "young_modulus_Pa"]        # summary.json "results" keys for sweep.csv (dotted: nested)
//   [grid]  "contacts.bond.tensile_strength" = [20e6, 30e6]    # every combination of the lists, or
//   [list]  ...                                                 # equal-length lists taken together, or
//   [sample] method = "latin_hypercube" | "random", count, seed, [sample.bounds] key = [lo, hi]
//   [plot]  x = "contacts.bond.tensile_strength", y = "ucs_Pa"  # sweep.png
//
// Parameters are scenario keys, given as `creepdem run --set` takes them; they are listed in
// alphabetical order. Points are numbered from 1: each parameter set in order, each seed in turn.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace creepdem {

struct SweepPoint {
    std::size_t index = 0;                 ///< 1-based
    std::vector<std::string> values;       ///< TOML text of each parameter's value, in SweepDef::parameters order
    std::optional<std::int64_t> seed;      ///< simulation.seed, when the sweep has seeds
    /// The point's overrides ("key=value"), parameters then the seed.
    std::vector<std::string> overrides(const std::vector<std::string>& parameters) const;
};

struct SweepDef {
    std::filesystem::path file;            ///< the sweep file
    std::filesystem::path base;            ///< the base scenario, resolved against the sweep file's folder
    std::vector<std::string> parameters;   ///< dotted scenario keys
    bool seeds = false;                    ///< points carry a seed
    std::vector<SweepPoint> points;
    std::vector<std::string> results;      ///< summary results to tabulate (dotted paths)
    std::optional<std::string> plot_x, plot_y;  ///< a parameter (or "seed") and a result
    bool pictures = false;                 ///< the runs draw their specimen pictures
    std::uint32_t vtk_frames = 2;          ///< VTK frames of each run (run --vtk-frames): the first and last state
};

/// Reads and checks a sweep file. Throws InputError (file:line:col, key, what was expected).
/// `creepdem sweep --points`: "3", "1-5", "1-5,8,10-12" -> the point numbers (from 1, sorted, each
/// once), each in [1, points]; InputError naming the flag otherwise.
std::vector<std::size_t> parse_point_selection(const std::string& text, std::size_t points);

SweepDef read_sweep(const std::filesystem::path& file);
/// The same from text (tests); `file` is used in messages and to resolve `base`.
SweepDef parse_sweep(const std::string& text, const std::filesystem::path& file);

}  // namespace creepdem
