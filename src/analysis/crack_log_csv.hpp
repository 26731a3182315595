#pragma once
// Reading a run's crack log back (cracks.csv, written by engine/crack.hpp cracks_csv) for analysing
// finished runs again: `creepdem crack-pattern RUN_DIR`.

#include <filesystem>
#include <vector>

#include "engine/crack.hpp"

namespace creepdem::analysis {

/// The cracks of `csv`, in file order. The header must be cracks_csv's; every error is an InputError
/// naming the file, the line and the column ("cracks.csv:7: column 'x': expected a number, got 'abc'").
/// Crack::model is left empty (the name is not kept). A log written before normal_stress was a column
/// (12 columns) reads back with normal_stress NaN.
std::vector<Crack> read_cracks_csv(const std::filesystem::path& csv);

}  // namespace creepdem::analysis
