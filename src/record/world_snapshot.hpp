#pragma once
// What the outputs read off a World: the standard history columns and the VTK snapshots.

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "engine/world.hpp"

namespace creepdem {

/// Standard history columns: step, time, energies, contact count, unbalanced ratio, wall forces.
std::vector<std::string> world_history_columns(const World& world);
/// Values for world_history_columns(), appended to `row`.
void append_world_history(const World& world, std::vector<double>& row);

/// Writes particles, contacts (force-carrying, as lines centre-to-centre / centre-to-wall), walls and
/// the cracks so far (one point each) as .vtp files `<stem>_<index>.vtp` in `dir`; returns the four
/// file names (relative to dir). `x_ref`, `y_ref`: the positions the particles' "displacement" is
/// measured from (the run's first snapshot); empty = zero displacement. docs/output-files.md lists
/// every array.
struct SnapshotFiles {
    std::string particles, contacts, walls, cracks;
};
SnapshotFiles write_world_vtk(const World& world, const std::filesystem::path& dir, std::size_t index,
                              std::span<const double> x_ref = {}, std::span<const double> y_ref = {});

}  // namespace creepdem
