#include "io/csv_reader.hpp"

#include <algorithm>
#include <charconv>
#include <system_error>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/excerpt.hpp"
#include "io/text_file.hpp"

namespace creepdem {

namespace {

std::string_view trim(std::string_view s) {
    constexpr std::string_view kSpace = " \t\r\v\f";
    const auto first = s.find_first_not_of(kSpace);
    if (first == std::string_view::npos) return {};
    return s.substr(first, s.find_last_not_of(kSpace) - first + 1);
}

std::vector<std::string_view> split_fields(std::string_view line) {
    std::vector<std::string_view> fields;
    std::size_t start = 0;
    while (true) {
        const auto comma = line.find(',', start);
        fields.push_back(trim(line.substr(start, comma == std::string_view::npos ? comma : comma - start)));
        if (comma == std::string_view::npos) return fields;
        start = comma + 1;
    }
}

struct ParsedNumber {
    double value = 0.0;
    std::errc error{};  // invalid_argument or result_out_of_range when not a double
};

ParsedNumber parse_number(std::string_view field) {
    // from_chars rejects a leading '+', which spreadsheets write for positive values.
    if (field.size() > 1 && field.front() == '+' && field[1] != '-' && field[1] != '+') field.remove_prefix(1);
    ParsedNumber parsed;
    const char* last = field.data() + field.size();
    const auto [end, ec] = std::from_chars(field.data(), last, parsed.value);
    parsed.error = ec;
    if (ec == std::errc{} && end != last) parsed.error = std::errc::invalid_argument;
    if (field.empty()) parsed.error = std::errc::invalid_argument;
    return parsed;
}

std::string describe_bad_field(std::string_view field, std::errc error) {
    if (field.empty()) return "an empty field";
    if (error == std::errc::result_out_of_range) return fmt::format("'{}' (out of the range of a double)", excerpt(field));
    return fmt::format("'{}'", excerpt(field));
}

}  // namespace

bool CsvTable::has_column(std::string_view name) const {
    return std::find(names.begin(), names.end(), name) != names.end();
}

std::span<const double> CsvTable::column(std::string_view name) const {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) {
        throw InputError(fmt::format("{}: no column '{}'; the header has: {}", source, name, excerpt(fmt::format("{}", fmt::join(names, ", ")), 200)));
    }
    const auto c = static_cast<std::size_t>(it - names.begin());
    if (!numeric[c]) throw InputError(fmt::format("{}: column '{}' was not read as numbers", source, excerpt(name)));
    return columns[c];
}

CsvTable parse_csv(std::string_view text, std::string_view source, std::span<const std::string> required_columns,
                   const CsvColumnFilter& numeric) {
    if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);  // UTF-8 BOM from spreadsheet exports

    CsvTable table;
    table.source = std::string(source);
    std::size_t header_line = 0;
    std::size_t line_number = 0;
    std::size_t pos = 0;
    while (pos < text.size()) {
        const auto newline = text.find('\n', pos);
        const auto raw = text.substr(pos, newline == std::string_view::npos ? newline : newline - pos);
        pos = newline == std::string_view::npos ? text.size() : newline + 1;
        ++line_number;
        const auto line = trim(raw);
        if (line.empty() || line.front() == '#') continue;

        const auto fields = split_fields(line);
        if (header_line == 0) {
            header_line = line_number;
            for (std::size_t c = 0; c < fields.size(); ++c) {
                auto name = fields[c];
                if (name.size() >= 2 && name.front() == '"' && name.back() == '"') name = trim(name.substr(1, name.size() - 2));
                if (name.empty()) {
                    throw InputError(fmt::format("{}:{}: header field {} is empty; expected a column name",
                                                 source, line_number, c + 1));
                }
                if (table.has_column(name)) {
                    throw InputError(fmt::format("{}:{}: column '{}' appears twice in the header", source,
                                                 line_number, excerpt(name)));
                }
                table.names.emplace_back(name);
            }
            table.columns.resize(table.names.size());
            for (const auto& name : table.names) table.numeric.push_back(!numeric || numeric(name) ? 1 : 0);
            continue;
        }

        if (fields.size() != table.names.size()) {
            throw InputError(fmt::format("{}:{}: expected {} field{} ({}), got {}", source, line_number,
                                         table.names.size(), table.names.size() == 1 ? "" : "s",
                                         excerpt(fmt::format("{}", fmt::join(table.names, ", ")), 200), fields.size()));
        }
        for (std::size_t c = 0; c < fields.size(); ++c) {
            if (!table.numeric[c]) continue;
            const auto number = parse_number(fields[c]);
            if (number.error != std::errc{}) {
                throw InputError(fmt::format("{}:{}: column '{}': expected a number, got {}", source, line_number,
                                             excerpt(table.names[c]), describe_bad_field(fields[c], number.error)));
            }
            table.columns[c].push_back(number.value);
        }
        table.line_numbers.push_back(line_number);
    }

    if (header_line == 0) {
        throw InputError(fmt::format("{}: empty file; expected a header line naming the columns", source));
    }
    for (const auto& name : required_columns) {
        if (!table.has_column(name)) {
            throw InputError(fmt::format("{}:{}: missing required column '{}'; the header has: {}", source,
                                         header_line, name, excerpt(fmt::format("{}", fmt::join(table.names, ", ")), 200)));
        }
    }
    if (table.num_rows() == 0) {
        throw InputError(fmt::format("{}:{}: no data rows after the header", source, header_line));
    }
    return table;
}

CsvTable read_csv(const std::filesystem::path& path, std::span<const std::string> required_columns,
                  const CsvColumnFilter& numeric) {
    return parse_csv(read_text_file(path), path.string(), required_columns, numeric);
}

}  // namespace creepdem
