#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/atomic_file.hpp"
#include "io/vtk_writer.hpp"
#include "io_test_support.hpp"
#include "mini_xml.hpp"

namespace creepdem {
namespace {

using test::XmlElement;

// Values of one DataArray, decoded from binary (header checked) or ASCII.
template <class T>
std::vector<T> array_values(const XmlElement& array) {
    std::string text = array.text;
    std::erase_if(text, [](char c) { return c == ' ' || c == '\n'; });
    std::vector<T> values;
    if (array.attr("format") == "binary") {
        const auto bytes = test::base64_decode(text);
        std::uint32_t header = 0;
        EXPECT_GE(bytes.size(), sizeof header);
        std::memcpy(&header, bytes.data(), sizeof header);
        EXPECT_EQ(header, bytes.size() - sizeof header) << "UInt32 header must hold the data size in bytes";
        values.resize((bytes.size() - sizeof header) / sizeof(T));
        if (!values.empty()) std::memcpy(values.data(), bytes.data() + sizeof header, values.size() * sizeof(T));
    } else {
        std::istringstream in(array.text);
        std::string token;
        while (in >> token) {
            if constexpr (std::is_same_v<T, double>) values.push_back(std::strtod(token.c_str(), nullptr));
            else values.push_back(static_cast<T>(std::stol(token)));
        }
    }
    return values;
}

const XmlElement& find_array(const XmlElement& parent, const std::string& name) {
    for (const auto* a : parent.all("DataArray")) {
        if (a->attr("Name") == name) return *a;
    }
    throw std::runtime_error("no DataArray " + name);
}

std::vector<std::uint64_t> bits_of(const std::vector<double>& v) {
    std::vector<std::uint64_t> bits;
    for (const double d : v) bits.push_back(std::bit_cast<std::uint64_t>(d));
    return bits;
}

struct Particles {
    std::vector<double> x{0.0, 1.5e-3, -2.25e-3};
    std::vector<double> y{0.1, -0.2, 1.0 / 3.0};
    std::vector<double> radius{1e-3, 1.25e-3, 0.8e-3};
    std::vector<double> vx{1.0, -0.0, std::numeric_limits<double>::denorm_min()};
    std::vector<double> vy{std::numeric_limits<double>::quiet_NaN(), 2.0, -3.0};
    std::vector<std::int32_t> group{0, 1, 7};

    ParticleSnapshot snapshot() const {
        return ParticleSnapshot{x, y,
                                {VtkField{"radius", 1, radius}, vtk_vector_field("velocity", vx, vy),
                                 VtkField{"group", 1, group}},
                                {}};
    }
};

TEST(VtkWriter, BinaryParticlesDecodeBitExactly) {
    const Particles p;
    const XmlElement root = test::parse_xml(particles_vtp_text(p.snapshot()));
    EXPECT_EQ(root.name, "VTKFile");
    EXPECT_EQ(root.attr("type"), "PolyData");
    EXPECT_EQ(root.attr("header_type"), "UInt32");
    EXPECT_EQ(root.attr("byte_order"), std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian");
    const XmlElement& piece = root.child("PolyData").child("Piece");
    EXPECT_EQ(piece.attr("NumberOfPoints"), "3");
    EXPECT_EQ(piece.attr("NumberOfVerts"), "3");
    EXPECT_EQ(piece.attr("NumberOfLines"), "0");

    const XmlElement& point_data = piece.child("PointData");
    const XmlElement& radius = find_array(point_data, "radius");
    EXPECT_EQ(radius.attr("type"), "Float64");
    EXPECT_EQ(radius.attr("format"), "binary");
    EXPECT_EQ(radius.attr("NumberOfComponents"), "1");
    EXPECT_EQ(bits_of(array_values<double>(radius)), bits_of(p.radius));

    const XmlElement& velocity = find_array(point_data, "velocity");
    EXPECT_EQ(velocity.attr("NumberOfComponents"), "3");
    const std::vector<double> expected_velocity{p.vx[0], p.vy[0], 0.0, p.vx[1], p.vy[1], 0.0, p.vx[2], p.vy[2], 0.0};
    EXPECT_EQ(bits_of(array_values<double>(velocity)), bits_of(expected_velocity));  // NaN, -0 and denormal kept

    const XmlElement& group = find_array(point_data, "group");
    EXPECT_EQ(group.attr("type"), "Int32");
    EXPECT_EQ(array_values<std::int32_t>(group), p.group);

    const XmlElement& points = piece.child("Points").child("DataArray");
    EXPECT_EQ(points.attr("NumberOfComponents"), "3");
    const std::vector<double> expected_points{p.x[0], p.y[0], 0.0, p.x[1], p.y[1], 0.0, p.x[2], p.y[2], 0.0};
    EXPECT_EQ(bits_of(array_values<double>(points)), bits_of(expected_points));

    const XmlElement& verts = piece.child("Verts");
    EXPECT_EQ(array_values<std::int32_t>(find_array(verts, "connectivity")), (std::vector<std::int32_t>{0, 1, 2}));
    EXPECT_EQ(array_values<std::int32_t>(find_array(verts, "offsets")), (std::vector<std::int32_t>{1, 2, 3}));
}

TEST(VtkWriter, AsciiParticlesRoundTripFiniteValuesExactly) {
    Particles p;
    p.vy[0] = 5.0;  // decimal text keeps no NaN payload bits; compare finite values only
    const XmlElement root = test::parse_xml(particles_vtp_text(p.snapshot(), VtkEncoding::Ascii));
    const XmlElement& piece = root.child("PolyData").child("Piece");
    const XmlElement& radius = find_array(piece.child("PointData"), "radius");
    EXPECT_EQ(radius.attr("format"), "ascii");
    EXPECT_EQ(bits_of(array_values<double>(radius)), bits_of(p.radius));
    const std::vector<double> expected_points{p.x[0], p.y[0], 0.0, p.x[1], p.y[1], 0.0, p.x[2], p.y[2], 0.0};
    EXPECT_EQ(bits_of(array_values<double>(piece.child("Points").child("DataArray"))), bits_of(expected_points));
    EXPECT_EQ(array_values<std::int32_t>(find_array(piece.child("PointData"), "group")), p.group);
    EXPECT_EQ(array_values<std::int32_t>(find_array(piece.child("Verts"), "offsets")), (std::vector<std::int32_t>{1, 2, 3}));
}

TEST(VtkWriter, LinesCarryCellDataAndTwoPointsPerSegment) {
    const std::vector<double> x0{0.0, 1.0}, y0{0.0, 1.0}, x1{1.0, 2.0}, y1{0.5, -1.0};
    const std::vector<double> force{10.0, -2.5};
    const std::vector<std::int32_t> model{2, 0};
    const LineSnapshot lines{x0, y0, x1, y1, {VtkField{"normal_force", 1, force}, VtkField{"model", 1, model}}, {}};
    for (const auto encoding : {VtkEncoding::Binary, VtkEncoding::Ascii}) {
        const XmlElement root = test::parse_xml(lines_vtp_text(lines, encoding));
        const XmlElement& piece = root.child("PolyData").child("Piece");
        EXPECT_EQ(piece.attr("NumberOfPoints"), "4");
        EXPECT_EQ(piece.attr("NumberOfLines"), "2");
        EXPECT_EQ(piece.attr("NumberOfVerts"), "0");
        EXPECT_EQ(array_values<double>(piece.child("Points").child("DataArray")),
                  (std::vector<double>{0, 0, 0, 1, 0.5, 0, 1, 1, 0, 2, -1, 0}));
        EXPECT_EQ(array_values<std::int32_t>(find_array(piece.child("Lines"), "connectivity")),
                  (std::vector<std::int32_t>{0, 1, 2, 3}));
        EXPECT_EQ(array_values<std::int32_t>(find_array(piece.child("Lines"), "offsets")), (std::vector<std::int32_t>{2, 4}));
        EXPECT_EQ(array_values<double>(find_array(piece.child("CellData"), "normal_force")), force);
        EXPECT_EQ(array_values<std::int32_t>(find_array(piece.child("CellData"), "model")), model);
        EXPECT_TRUE(piece.child("PointData").children.empty());
    }
}

TEST(VtkWriter, EmptySnapshotIsWellFormed) {
    const XmlElement root = test::parse_xml(particles_vtp_text(ParticleSnapshot{{}, {}, {VtkField{"radius", 1, std::vector<double>{}}}, {}}));
    const XmlElement& piece = root.child("PolyData").child("Piece");
    EXPECT_EQ(piece.attr("NumberOfPoints"), "0");
    EXPECT_TRUE(array_values<double>(find_array(piece.child("PointData"), "radius")).empty());
    EXPECT_NO_THROW(test::parse_xml(lines_vtp_text(LineSnapshot{})));
}

TEST(VtkWriter, FieldNamesAreXmlEscaped) {
    const std::vector<double> x{0.0}, v{1.0};
    const XmlElement root = test::parse_xml(particles_vtp_text(ParticleSnapshot{x, x, {VtkField{"a<b & \"c\"", 1, v}}, {}}));
    EXPECT_NO_THROW(find_array(root.child("PolyData").child("Piece").child("PointData"), "a<b & \"c\""));
}

TEST(VtkWriter, SizeMismatchesAreRejected) {
    const std::vector<double> two{0.0, 1.0}, three{0.0, 1.0, 2.0};
    EXPECT_THROW((void)particles_vtp_text(ParticleSnapshot{two, three, {}, {}}), std::invalid_argument);
    EXPECT_THROW((void)particles_vtp_text(ParticleSnapshot{two, two, {VtkField{"r", 1, three}}, {}}), std::invalid_argument);
    EXPECT_THROW((void)particles_vtp_text(ParticleSnapshot{two, two, {VtkField{"v", 3, three}}, {}}), std::invalid_argument);
    EXPECT_THROW((void)particles_vtp_text(ParticleSnapshot{two, two, {VtkField{"r", 1, two}, VtkField{"r", 1, two}}, {}}),
                 std::invalid_argument);
    EXPECT_THROW((void)particles_vtp_text(ParticleSnapshot{two, two, {VtkField{"", 1, two}}, {}}), std::invalid_argument);
    EXPECT_THROW((void)particles_vtp_text(ParticleSnapshot{two, two, {VtkField{"r", 0, std::vector<double>{}}}, {}}),
                 std::invalid_argument);
    EXPECT_THROW((void)lines_vtp_text(LineSnapshot{two, two, two, three, {}, {}}), std::invalid_argument);
    EXPECT_THROW((void)vtk_vector_field("v", two, three), std::invalid_argument);
}

TEST(VtkWriter, WritesTheTextAtomically) {
    test::ScratchDir dir;
    const Particles p;
    write_particles_vtp(dir / "vtk/particles_000000.vtp", p.snapshot());
    EXPECT_EQ(test::read_file(dir / "vtk/particles_000000.vtp"), particles_vtp_text(p.snapshot()));

    const auto target = dir / "walls.vtp";
    std::filesystem::create_directory(target);  // rename over a directory fails
    EXPECT_THROW(write_lines_vtp(target, LineSnapshot{}), InputError);
    EXPECT_FALSE(std::filesystem::exists(temp_path_for(target)));
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"vtk", "walls.vtp"}));
}

TEST(VtkWriter, SnapshotNamesSortInTimeOrder) {
    EXPECT_EQ(vtk_snapshot_name("particles", 42), "particles_000042.vtp");
    EXPECT_EQ(vtk_snapshot_name("contacts", 0), "contacts_000000.vtp");
    EXPECT_LT(vtk_snapshot_name("p", 9), vtk_snapshot_name("p", 10));
}

}  // namespace
}  // namespace creepdem
