#pragma once
// The time history of a run (history.csv): a fixed set of named columns, one row per sample.
//
// Rows are kept in memory for the whole run, column by column, so that analysis after the run
// (creep-rate fits, comparisons with laboratory curves) can read a column by name without parsing the
// file back. At ~20 columns of doubles a million rows cost 160 MB; a run samples its history far
// less often than it steps, so this stays small in practice.
//
// Formatting is incremental: to_csv() formats only the rows added since its last call and keeps the
// text, so rewriting history.csv every few seconds of a long run costs one file write, not a
// re-format of the whole table. That cache makes to_csv() unsafe to call from two threads at once;
// the engine writes its outputs from one thread.

#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace creepdem {

class HistoryTable {
public:
    /// Significant digits written per number unless set_precision() says otherwise ({:.10g}).
    static constexpr int kDefaultPrecision = 10;

    /// Columns are fixed here. Each name must be non-empty, unique and CSV-safe: printable ASCII
    /// without ',', '"' or '#' and without leading or trailing spaces. Throws InputError naming the
    /// offending column otherwise.
    explicit HistoryTable(std::vector<std::string> column_names);

    /// Appends one sample; `values[i]` belongs to column i. Throws std::invalid_argument when the
    /// size differs from the number of columns (a programming error in the caller).
    void add_row(std::span<const double> values);
    void add_row(std::initializer_list<double> values) { add_row(std::span<const double>(values.begin(), values.size())); }

    /// Replaces every row by `columns` (columns[c][row], one vector per column, all of one length):
    /// a run resumed from a checkpoint takes back its history. Throws std::invalid_argument otherwise.
    void replace_rows(std::vector<std::vector<double>> columns);
    /// Significant digits of every number in the CSV text, 1..17 (17 round-trips any double).
    void set_precision(int significant_digits);
    [[nodiscard]] int precision() const { return precision_; }

    [[nodiscard]] const std::vector<std::string>& column_names() const { return names_; }
    [[nodiscard]] std::size_t num_columns() const { return names_.size(); }
    [[nodiscard]] std::size_t num_rows() const { return columns_.empty() ? 0 : columns_.front().size(); }

    [[nodiscard]] std::optional<std::size_t> find_column(std::string_view name) const;
    /// All values of the named column, oldest first. Throws InputError listing the known columns when
    /// there is no such column. The span is invalidated by the next add_row().
    [[nodiscard]] std::span<const double> column(std::string_view name) const;
    [[nodiscard]] std::span<const double> column(std::size_t index) const { return columns_.at(index); }

    /// Header line, then one line per row, '\n' line ends. NaN and infinities are written as
    /// nan, inf and -inf (what the CSV reader and numpy/pandas read back).
    [[nodiscard]] std::string to_csv() const;

    /// Writes to_csv() to `path` atomically (core/atomic_file.hpp): a reader, or a killed run, sees
    /// either the previous complete file or the new complete file.
    void write(const std::filesystem::path& path) const;

private:
    void format_pending_rows() const;

    std::vector<std::string> names_;
    std::vector<std::vector<double>> columns_;  // columns_[c][row]
    int precision_ = kDefaultPrecision;
    // Cache of formatted rows [0, formatted_rows_); reset when the precision changes.
    mutable std::string body_;
    mutable std::size_t formatted_rows_ = 0;
};

}  // namespace creepdem
