#include "io/history_table.hpp"

#include <cmath>
#include <iterator>
#include <stdexcept>
#include <unordered_set>

#include <fmt/format.h>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace creepdem {

namespace {

void validate_column_name(const std::string& name) {
    if (name.empty()) throw InputError("history table: empty column name");
    for (const char c : name) {
        const bool printable = c >= 0x20 && c < 0x7f;
        if (!printable || c == ',' || c == '"' || c == '#') {
            throw InputError(fmt::format("history table: column '{}': name must be printable ASCII "
                                         "without ',', '\"' or '#'",
                                         name));
        }
    }
    if (name.front() == ' ' || name.back() == ' ') {
        throw InputError(fmt::format("history table: column '{}': name has leading or trailing spaces", name));
    }
}

void append_number(std::string& out, double value, int precision) {
    // fmt writes "-nan" for a NaN with its sign bit set; a NaN has no meaningful sign.
    if (std::isnan(value)) {
        out += "nan";
        return;
    }
    fmt::format_to(std::back_inserter(out), "{:.{}g}", value, precision);
}

}  // namespace

HistoryTable::HistoryTable(std::vector<std::string> column_names) : names_(std::move(column_names)) {
    if (names_.empty()) throw InputError("history table: no columns");
    std::unordered_set<std::string_view> seen;
    for (const auto& name : names_) {
        validate_column_name(name);
        if (!seen.insert(name).second) {
            throw InputError(fmt::format("history table: column '{}' appears twice", name));
        }
    }
    columns_.resize(names_.size());
}

void HistoryTable::add_row(std::span<const double> values) {
    if (values.size() != names_.size()) {
        throw std::invalid_argument(fmt::format("HistoryTable::add_row: {} values for {} columns",
                                                values.size(), names_.size()));
    }
    for (std::size_t c = 0; c < values.size(); ++c) columns_[c].push_back(values[c]);
}

void HistoryTable::replace_rows(std::vector<std::vector<double>> columns) {
    if (columns.size() != names_.size()) throw std::invalid_argument("HistoryTable::replace_rows: wrong column count");
    for (const auto& c : columns)
        if (c.size() != columns.front().size()) throw std::invalid_argument("HistoryTable::replace_rows: ragged columns");
    columns_ = std::move(columns);
    body_.clear();
    formatted_rows_ = 0;
}

void HistoryTable::set_precision(int significant_digits) {
    if (significant_digits < 1 || significant_digits > 17) {
        throw std::invalid_argument(fmt::format("HistoryTable::set_precision: {} digits, expected 1..17",
                                                significant_digits));
    }
    if (significant_digits == precision_) return;
    precision_ = significant_digits;
    body_.clear();
    formatted_rows_ = 0;
}

std::optional<std::size_t> HistoryTable::find_column(std::string_view name) const {
    for (std::size_t c = 0; c < names_.size(); ++c) {
        if (names_[c] == name) return c;
    }
    return std::nullopt;
}

std::span<const double> HistoryTable::column(std::string_view name) const {
    if (const auto index = find_column(name)) return columns_[*index];
    throw InputError(fmt::format("history table has no column '{}'; columns are: {}", name,
                                 fmt::join(names_, ", ")));
}

void HistoryTable::format_pending_rows() const {
    const std::size_t rows = num_rows();
    for (std::size_t r = formatted_rows_; r < rows; ++r) {
        for (std::size_t c = 0; c < columns_.size(); ++c) {
            if (c > 0) body_ += ',';
            append_number(body_, columns_[c][r], precision_);
        }
        body_ += '\n';
    }
    formatted_rows_ = rows;
}

std::string HistoryTable::to_csv() const {
    format_pending_rows();
    std::string text = fmt::format("{}\n", fmt::join(names_, ","));
    text += body_;
    return text;
}

void HistoryTable::write(const std::filesystem::path& path) const { write_file_atomically(path, to_csv()); }

}  // namespace creepdem
