#include "analysis/crack_log_csv.hpp"

#include <array>
#include <charconv>
#include <limits>
#include <string>
#include <string_view>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/error.hpp"
#include "io/text_file.hpp"

namespace creepdem::analysis {

namespace {

constexpr std::array<std::string_view, 13> kColumns = {"step",   "time",     "x",             "y",      "angle_deg",
                                                       "type",   "id1",      "id2",           "stress", "strength",
                                                       "normal_stress", "length", "model"};
// The log before normal_stress was logged (2026-12-17); its cracks read back with normal_stress NaN.
constexpr std::array<std::string_view, 12> kColumnsBefore = {"step", "time",   "x",     "y",        "angle_deg", "type",
                                                             "id1",  "id2",    "stress", "strength", "length",   "model"};

template <class T>
T parse_field(std::string_view field, const std::string& where, std::string_view column, const char* expected) {
    T value{};
    const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
    if (ec != std::errc{} || end != field.data() + field.size() || field.empty()) {
        throw InputError(fmt::format("{}: column '{}': expected {}, got '{}'", where, column, expected, field));
    }
    return value;
}

}  // namespace

std::vector<Crack> read_cracks_csv(const std::filesystem::path& csv) {
    const std::string text = read_text_file(csv);
    std::vector<Crack> cracks;
    std::size_t line_no = 0, pos = 0;
    bool with_normal_stress = true;
    while (pos < text.size()) {
        const std::size_t eol = text.find('\n', pos);
        std::string_view line(text.data() + pos, (eol == std::string::npos ? text.size() : eol) - pos);
        pos = eol == std::string::npos ? text.size() : eol + 1;
        ++line_no;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        std::array<std::string_view, kColumns.size()> f;
        std::size_t n = 0, start = 0;
        while (true) {
            const std::size_t comma = line.find(',', start);
            if (n < f.size()) f[n] = line.substr(start, comma == std::string_view::npos ? comma : comma - start);
            ++n;
            if (comma == std::string_view::npos) break;
            start = comma + 1;
        }
        const std::string where = fmt::format("{}:{}", csv.string(), line_no);
        if (line_no == 1) {
            auto is_header = [&](const auto& columns) {
                bool same = n == columns.size();
                for (std::size_t k = 0; same && k < n; ++k) same = f[k] == columns[k];
                return same;
            };
            with_normal_stress = !is_header(kColumnsBefore);
            if (with_normal_stress && !is_header(kColumns)) {
                throw InputError(fmt::format("{}: not a crack log: expected the header '{}', got '{}'", where,
                                             fmt::join(kColumns, ","), line));
            }
            continue;
        }
        if (line.empty()) continue;
        const std::size_t fields = with_normal_stress ? kColumns.size() : kColumnsBefore.size();
        if (n != fields) throw InputError(fmt::format("{}: expected {} fields, got {}", where, fields, n));
        Crack c;
        c.step = parse_field<std::uint64_t>(f[0], where, kColumns[0], "a step number");
        c.time = parse_field<double>(f[1], where, kColumns[1], "a number");
        c.x = parse_field<double>(f[2], where, kColumns[2], "a number");
        c.y = parse_field<double>(f[3], where, kColumns[3], "a number");
        c.angle_deg = parse_field<double>(f[4], where, kColumns[4], "a number");
        if (f[5] == "tension") c.type = CrackType::Tension;
        else if (f[5] == "shear") c.type = CrackType::Shear;
        else throw InputError(fmt::format("{}: column 'type': expected tension or shear, got '{}'", where, f[5]));
        c.id1 = parse_field<std::uint32_t>(f[6], where, kColumns[6], "a grain id");
        c.id2 = parse_field<std::uint32_t>(f[7], where, kColumns[7], "a grain id");
        c.stress = parse_field<double>(f[8], where, kColumns[8], "a number");
        c.strength = parse_field<double>(f[9], where, kColumns[9], "a number");
        if (with_normal_stress) {
            c.normal_stress = parse_field<double>(f[10], where, kColumns[10], "a number");
            c.length = parse_field<double>(f[11], where, kColumns[11], "a number");
        } else {
            c.normal_stress = std::numeric_limits<double>::quiet_NaN();
            c.length = parse_field<double>(f[10], where, kColumnsBefore[10], "a number");
        }
        cracks.push_back(c);
    }
    if (line_no == 0) throw InputError(fmt::format("{}: empty file, expected the crack log header", csv.string()));
    return cracks;
}

}  // namespace creepdem::analysis
