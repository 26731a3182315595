#include "io/vtk_writer.hpp"

#include <bit>
#include <cstring>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <unordered_set>

#include <fmt/format.h>

#include "core/atomic_file.hpp"
#include "io/base64.hpp"
#include "io/xml_text.hpp"

namespace creepdem {

namespace {

static_assert(std::endian::native == std::endian::little || std::endian::native == std::endian::big);
constexpr const char* kByteOrder = std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian";

const char* vtk_type_name(double) { return "Float64"; }
const char* vtk_type_name(std::int32_t) { return "Int32"; }

void append_ascii(std::string& out, double v) { fmt::format_to(std::back_inserter(out), "{:.17g}", v); }
void append_ascii(std::string& out, std::int32_t v) { fmt::format_to(std::back_inserter(out), "{}", v); }

template <class T>
void append_data_array(std::string& out, std::string_view name, int components, std::span<const T> values,
                       VtkEncoding encoding) {
    fmt::format_to(std::back_inserter(out),
                   "        <DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"{}\">\n          ",
                   vtk_type_name(T{}), detail::xml_escape(name), components,
                   encoding == VtkEncoding::Binary ? "binary" : "ascii");
    if (encoding == VtkEncoding::Binary) {
        const std::size_t data_bytes = values.size_bytes();
        if (data_bytes > std::numeric_limits<std::uint32_t>::max()) {
            throw std::invalid_argument(fmt::format("VTK array '{}' has {} bytes; the UInt32 header holds at most 4 GiB",
                                                    name, data_bytes));
        }
        // One base64 stream over header + data (vtkXMLWriter::WriteBinaryData, uncompressed case).
        const auto header = static_cast<std::uint32_t>(data_bytes);
        std::vector<std::byte> block(sizeof header + data_bytes);
        std::memcpy(block.data(), &header, sizeof header);
        if (data_bytes > 0) std::memcpy(block.data() + sizeof header, values.data(), data_bytes);
        append_base64(block, out);
    } else {
        for (std::size_t i = 0; i < values.size(); ++i) {
            if (i > 0) out += (i % 6 == 0) ? "\n          " : " ";
            append_ascii(out, values[i]);
        }
    }
    out += "\n        </DataArray>\n";
}

void check_fields(const std::vector<VtkField>& fields, std::size_t tuples, std::string_view what) {
    std::unordered_set<std::string_view> names;
    for (const auto& field : fields) {
        if (field.name.empty()) throw std::invalid_argument(fmt::format("VTK {} field with an empty name", what));
        if (!names.insert(field.name).second) {
            throw std::invalid_argument(fmt::format("VTK {} field '{}' given twice", what, field.name));
        }
        if (field.components < 1) {
            throw std::invalid_argument(fmt::format("VTK {} field '{}': {} components", what, field.name, field.components));
        }
        const std::size_t size = std::visit([](const auto& v) { return v.size(); }, field.values);
        if (size != tuples * static_cast<std::size_t>(field.components)) {
            throw std::invalid_argument(fmt::format("VTK {} field '{}': {} values, expected {} x {} components",
                                                    what, field.name, size, tuples, field.components));
        }
    }
}

void append_fields(std::string& out, std::string_view element, const std::vector<VtkField>& fields, VtkEncoding encoding) {
    if (fields.empty()) {
        fmt::format_to(std::back_inserter(out), "      <{}/>\n", element);
        return;
    }
    fmt::format_to(std::back_inserter(out), "      <{}>\n", element);
    for (const auto& field : fields) {
        std::visit([&](const auto& v) { append_data_array(out, field.name, field.components, std::span(v), encoding); },
                   field.values);
    }
    fmt::format_to(std::back_inserter(out), "      </{}>\n", element);
}

// FieldData string arrays, as vtkXMLWriter writes a vtkStringArray in ascii: the byte values of each
// string followed by a 0.
void append_field_data(std::string& out, const std::vector<VtkStringArray>& arrays) {
    if (arrays.empty()) return;
    out += "    <FieldData>\n";
    for (const VtkStringArray& a : arrays) {
        fmt::format_to(std::back_inserter(out), "      <Array type=\"String\" Name=\"{}\" NumberOfTuples=\"{}\" format=\"ascii\">\n        ",
                       detail::xml_escape(a.name), a.values.size());
        for (const std::string& v : a.values) {
            if (v.find('\0') != std::string::npos)
                throw std::invalid_argument(fmt::format("VTK string array '{}': a value holds a NUL byte", a.name));
            for (const char c : v) fmt::format_to(std::back_inserter(out), "{} ", static_cast<unsigned>(static_cast<unsigned char>(c)));
            out += "0 ";
        }
        out += "\n      </Array>\n";
    }
    out += "    </FieldData>\n";
}

std::int32_t checked_int32(std::size_t n) {
    if (n > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
        throw std::invalid_argument(fmt::format("VTK file with {} points: more than Int32 connectivity holds", n));
    }
    return static_cast<std::int32_t>(n);
}

// Points (x, y, 0); cell c joins points [c * points_per_cell, (c + 1) * points_per_cell):
// one point per cell gives Verts (particles), two give Lines (contacts, walls).
struct Geometry {
    std::vector<double> points;  // 3 per point
    std::size_t num_cells = 0;
    std::int32_t points_per_cell = 1;
};

std::string polydata_text(const Geometry& geometry, const std::vector<VtkField>& point_fields, const std::vector<VtkField>& cell_fields,
                          const std::vector<VtkStringArray>& field_data, VtkEncoding encoding) {
    const std::size_t num_points = geometry.points.size() / 3;
    const std::int32_t n_points = checked_int32(num_points);
    std::vector<std::int32_t> connectivity(num_points);
    for (std::int32_t i = 0; i < n_points; ++i) connectivity[static_cast<std::size_t>(i)] = i;
    std::vector<std::int32_t> offsets(geometry.num_cells);
    for (std::size_t c = 0; c < geometry.num_cells; ++c) {
        offsets[c] = static_cast<std::int32_t>(c + 1) * geometry.points_per_cell;
    }
    const bool lines = geometry.points_per_cell == 2;
    const char* cell_element = lines ? "Lines" : "Verts";

    std::string out;
    out.reserve(num_points * 3 * 8 * 2 + 1024);
    fmt::format_to(std::back_inserter(out),
                   "<?xml version=\"1.0\"?>\n"
                   "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"{}\" header_type=\"UInt32\">\n"
                   "  <PolyData>\n",
                   kByteOrder);
    append_field_data(out, field_data);
    fmt::format_to(std::back_inserter(out),
                   "    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\" NumberOfLines=\"{}\" "
                   "NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n",
                   num_points, lines ? 0 : geometry.num_cells, lines ? geometry.num_cells : 0);
    append_fields(out, "PointData", point_fields, encoding);
    append_fields(out, "CellData", cell_fields, encoding);
    out += "      <Points>\n";
    append_data_array(out, "Points", 3, std::span<const double>(geometry.points), encoding);
    out += "      </Points>\n";
    fmt::format_to(std::back_inserter(out), "      <{}>\n", cell_element);
    append_data_array(out, "connectivity", 1, std::span<const std::int32_t>(connectivity), encoding);
    append_data_array(out, "offsets", 1, std::span<const std::int32_t>(offsets), encoding);
    fmt::format_to(std::back_inserter(out), "      </{}>\n", cell_element);
    out += "    </Piece>\n  </PolyData>\n</VTKFile>\n";
    return out;
}

}  // namespace

VtkField vtk_vector_field(std::string name, std::span<const double> vx, std::span<const double> vy) {
    if (vx.size() != vy.size()) {
        throw std::invalid_argument(fmt::format("vtk_vector_field '{}': {} x values, {} y values", name, vx.size(), vy.size()));
    }
    std::vector<double> values(3 * vx.size(), 0.0);
    for (std::size_t i = 0; i < vx.size(); ++i) {
        values[3 * i] = vx[i];
        values[3 * i + 1] = vy[i];
    }
    return VtkField{std::move(name), 3, std::move(values)};
}

std::string particles_vtp_text(const ParticleSnapshot& snapshot, VtkEncoding encoding) {
    const std::size_t n = snapshot.x.size();
    if (snapshot.y.size() != n) {
        throw std::invalid_argument(fmt::format("particle snapshot: {} x, {} y coordinates", n, snapshot.y.size()));
    }
    check_fields(snapshot.fields, n, "particle");
    Geometry geometry{std::vector<double>(3 * n, 0.0), n, 1};
    for (std::size_t i = 0; i < n; ++i) {
        geometry.points[3 * i] = snapshot.x[i];
        geometry.points[3 * i + 1] = snapshot.y[i];
    }
    return polydata_text(geometry, snapshot.fields, {}, snapshot.field_data, encoding);
}

std::string lines_vtp_text(const LineSnapshot& snapshot, VtkEncoding encoding) {
    const std::size_t n = snapshot.x0.size();
    if (snapshot.y0.size() != n || snapshot.x1.size() != n || snapshot.y1.size() != n) {
        throw std::invalid_argument(fmt::format("line snapshot: end arrays of sizes {}, {}, {}, {}", n,
                                                snapshot.y0.size(), snapshot.x1.size(), snapshot.y1.size()));
    }
    check_fields(snapshot.fields, n, "line");
    Geometry geometry{std::vector<double>(6 * n, 0.0), n, 2};
    for (std::size_t i = 0; i < n; ++i) {
        geometry.points[6 * i] = snapshot.x0[i];
        geometry.points[6 * i + 1] = snapshot.y0[i];
        geometry.points[6 * i + 3] = snapshot.x1[i];
        geometry.points[6 * i + 4] = snapshot.y1[i];
    }
    return polydata_text(geometry, {}, snapshot.fields, snapshot.field_data, encoding);
}

void write_particles_vtp(const std::filesystem::path& path, const ParticleSnapshot& snapshot, VtkEncoding encoding) {
    write_file_atomically(path, particles_vtp_text(snapshot, encoding));
}

void write_lines_vtp(const std::filesystem::path& path, const LineSnapshot& snapshot, VtkEncoding encoding) {
    write_file_atomically(path, lines_vtp_text(snapshot, encoding));
}

std::string vtk_snapshot_name(std::string_view stem, std::size_t index) {
    return fmt::format("{}_{:06}.vtp", stem, index);
}

}  // namespace creepdem
