#pragma once
// A ParaView collection (.pvd): the list of snapshot files of one series with their simulated times,
// so that ParaView's time slider steps through the run. One series per kind of snapshot
// (particles.pvd, contacts.pvd, walls.pvd).
//
// Usage during a run: write the snapshot (write_particles_vtp), then add() it and write() the .pvd.
// Both writes are atomic and the .pvd only ever lists snapshots already complete on disk, so a
// killed run still opens in ParaView up to its last snapshot.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace creepdem {

class PvdSeries {
public:
    struct Entry {
        double time;                 ///< simulated time of the snapshot [s]
        std::filesystem::path file;  ///< relative to the .pvd's directory (keeps the output folder movable)
    };

    /// Appends a snapshot. Times must be finite and non-decreasing (std::invalid_argument otherwise).
    void add(double time, std::filesystem::path file);

    [[nodiscard]] const std::vector<Entry>& entries() const { return entries_; }
    /// Replaces the list (a run resumed from a checkpoint takes back its series).
    void replace_entries(std::vector<Entry> entries) { entries_ = std::move(entries); }
    [[nodiscard]] std::size_t size() const { return entries_.size(); }

    /// The .pvd XML: times with 17 significant digits (exact), file paths with '/' separators.
    [[nodiscard]] std::string to_xml() const;
    void write(const std::filesystem::path& path) const;

private:
    std::vector<Entry> entries_;
};

}  // namespace creepdem
