#pragma once
// Reading numeric CSV files with a header line: laboratory curves given by the user, and histories
// written by earlier runs (history.csv) for comparisons.
//
// Accepted: '#' comment lines and blank lines anywhere, a UTF-8 byte-order mark, CRLF line ends,
// spaces around fields, header names in double quotes, numbers as std::from_chars reads them plus a
// leading '+' (so nan, inf, -inf, 1e-3, .5). Not accepted: quoted or empty data fields, other
// separators, a header without data rows. Every error is an InputError of the form
// "<file>:<line>: column '<name>': expected a number, got 'abc'". A reader that needs only some
// columns says which (`numeric`): the others may hold anything (text, empty fields) and are skipped.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace creepdem {

/// A numeric CSV file read column by column.
struct CsvTable {
    std::string source;                        ///< file name used in messages
    std::vector<std::string> names;            ///< header names, in file order
    std::vector<std::vector<double>> columns;  ///< columns[c][row], same order as `names`; empty if skipped
    std::vector<char> numeric;                 ///< numeric[c]: column c was read (1) or skipped (0)
    std::vector<std::size_t> line_numbers;     ///< 1-based file line of each row, for later messages

    [[nodiscard]] std::size_t num_rows() const { return line_numbers.size(); }
    [[nodiscard]] bool has_column(std::string_view name) const;
    /// The named column; throws InputError "<file>: no column '<name>'; the header has: a, b".
    [[nodiscard]] std::span<const double> column(std::string_view name) const;
};

/// Which columns are read as numbers, by header name; empty: every column.
using CsvColumnFilter = std::function<bool(std::string_view name)>;

/// Parses CSV `text`; `source` names it in error messages (usually the file path). Every name in
/// `required_columns` must be in the header. Columns `numeric` rejects are skipped (any content).
[[nodiscard]] CsvTable parse_csv(std::string_view text, std::string_view source,
                                 std::span<const std::string> required_columns = {},
                                 const CsvColumnFilter& numeric = {});

/// Reads and parses the file at `path` (see parse_csv).
[[nodiscard]] CsvTable read_csv(const std::filesystem::path& path,
                                std::span<const std::string> required_columns = {},
                                const CsvColumnFilter& numeric = {});

}  // namespace creepdem
