#pragma once
// ParaView snapshots: VTK XML PolyData (.vtp) files for particles (points carrying radius, velocity,
// group id ... as point data) and for line sets (contacts, walls: one segment per cell, carrying
// force, model id ... as cell data). How to open them: docs/output-files.md.
//
// Encoding: by default format="binary", i.e. each DataArray is inline base64 of a UInt32 byte count
// followed by the raw little-endian (native) values, header and data encoded as one base64 stream,
// exactly what VTK's own vtkXMLWriter writes for uncompressed inline binary data. This is exact
// (no decimal round trip) and about 2.5x smaller and much faster than ASCII. VtkEncoding::Ascii
// writes the same file with decimal numbers (17 significant digits), for reading by eye. String
// arrays (FieldData) are always written as vtkXMLWriter's ascii strings: each character's code, each
// string ended by 0.
//
// The writers take plain arrays, not engine types; they check sizes and throw std::invalid_argument
// on a mismatch (a programming error). Writes are atomic (core/atomic_file.hpp).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace creepdem {

enum class VtkEncoding { Binary, Ascii };

/// One named data array: point data for particles, cell data for line sets.
struct VtkField {
    std::string name;    ///< array name shown in ParaView ("radius", "velocity", "group")
    int components = 1;  ///< values per tuple: 1 scalar, 3 vector (2D vectors carry z = 0)
    /// Tuples one after the other (x0 y0 z0 x1 ...). Float64 or Int32 in the file; Int32 suits ids,
    /// which ParaView can then colour as categories.
    std::variant<std::vector<double>, std::vector<std::int32_t>> values;
};

/// A named list of strings for the file's FieldData (one per dataset, not per point or cell): the
/// lookup table of an integer id array, e.g. "model_names" for the contacts' "model".
struct VtkStringArray {
    std::string name;
    std::vector<std::string> values;  ///< without NUL bytes
};

/// A 3-component field (vx, vy, 0) from two component arrays of equal length: velocity, force.
[[nodiscard]] VtkField vtk_vector_field(std::string name, std::span<const double> vx, std::span<const double> vy);

/// Disks as points (with one vertex cell each, so that every ParaView representation shows them).
struct ParticleSnapshot {
    std::span<const double> x;     ///< centre x [m]
    std::span<const double> y;     ///< centre y [m]
    std::vector<VtkField> fields;  ///< point data, one tuple per particle; include "radius" [m]
    std::vector<VtkStringArray> field_data;
};

/// Segments, one line cell each: contacts (centre to centre) or walls.
struct LineSnapshot {
    std::span<const double> x0, y0;  ///< first end [m]
    std::span<const double> x1, y1;  ///< second end [m]
    std::vector<VtkField> fields;    ///< cell data, one tuple per segment (normal force [N], model id)
    std::vector<VtkStringArray> field_data;
};

[[nodiscard]] std::string particles_vtp_text(const ParticleSnapshot& snapshot, VtkEncoding encoding = VtkEncoding::Binary);
[[nodiscard]] std::string lines_vtp_text(const LineSnapshot& snapshot, VtkEncoding encoding = VtkEncoding::Binary);

void write_particles_vtp(const std::filesystem::path& path, const ParticleSnapshot& snapshot,
                         VtkEncoding encoding = VtkEncoding::Binary);
void write_lines_vtp(const std::filesystem::path& path, const LineSnapshot& snapshot,
                     VtkEncoding encoding = VtkEncoding::Binary);

/// "<stem>_<index, 6 digits>.vtp", e.g. vtk_snapshot_name("particles", 42) == "particles_000042.vtp";
/// zero-padded so that file listings sort in time order.
[[nodiscard]] std::string vtk_snapshot_name(std::string_view stem, std::size_t index);

}  // namespace creepdem
