#pragma once
// The strain-time plot of a multi-stage creep run (the paper's Fig. 7a/c/d): axial strain against
// physical time in hours, the crack count on the second axis, a label at the start of each stage.
// Shared by the explicit (creep.cpp) and the implicit (creep_implicit.cpp) creep protocols.

#include <filesystem>
#include <string>
#include <vector>

#include "io/history_table.hpp"

namespace creepdem {

struct StageMarker {
    double start_time = 0.0;  ///< physical time at the start of the stage [s]
    double stress = 0.0;      ///< held axial stress [Pa]
};

/// Writes `file` (PNG, with its gnuplot .gp/.dat beside it) from the history's physical_time,
/// axial_strain and cracks columns; row 0 (before loading) is left out.
void write_strain_time_png(const HistoryTable& history, const std::vector<StageMarker>& stages,
                           const std::string& title, const std::filesystem::path& file);

/// One stage's creep part: history rows [settled_row, last_row] at `stress` [Pa]; first_row is the
/// sample before its load change.
struct StageCreep {
    double stress = 0.0;
    std::size_t first_row = 0;
    std::size_t settled_row = 0;  ///< where the instantaneous part ended (creep_stages.hpp settled_index)
    std::size_t last_row = 0;
};

/// The creep view of a multi-stage test, so attenuated, steady and accelerated creep are measured, not
/// labelled: `strain_png` has each stage's creep strain (axial strain minus the strain where its load
/// step settled) as a percentage of its instantaneous strain, against the time since then; `rate_png` the creep rate on a log axis (least-squares
/// slope over 2 window + 1 samples, creep_stages.hpp windowed_rate; the samples where it is not
/// positive are left out of the log axis). Times in hours of physical time.
void write_creep_view_pngs(const HistoryTable& history, const std::vector<StageCreep>& stages, std::size_t window,
                           const std::string& title, const std::filesystem::path& strain_png,
                           const std::filesystem::path& rate_png);

}  // namespace creepdem
