#pragma once
// Strict, located reading of one TOML table of a scenario file.
//
// Every value is read through a TableReader, which knows the file and the table's dotted path, checks
// type and range, and remembers which keys were read. finish() then rejects any key nobody read, so a
// typo ("frction") is an error naming file, line, key and the keys that are allowed - never a silent
// default. Error format:  scenario.toml:12:1: [contacts.ball_ball] friction: expected a number >= 0, got -0.5

#include <cstdint>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "core/vec2.hpp"

namespace creepdem {

/// Allowed closed/open range for a number, with a phrase for error messages.
struct Range {
    double min = -std::numeric_limits<double>::infinity();
    double max = std::numeric_limits<double>::infinity();
    bool min_open = false;  ///< min itself not allowed
    bool max_open = false;

    static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
    static Range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
    static Range unit_interval_open_top() { return {0.0, 1.0, false, true}; }  ///< [0, 1)
    static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
    bool contains(double v) const;
    std::string describe() const;
};

class TableReader {
public:
    /// `path` is the dotted name of the table ("" for the root), `file` the scenario file name.
    TableReader(const toml::table& table, std::string file, std::string path);

    bool has(std::string_view key) const { return table_->contains(key); }

    double number(std::string_view key, Range range = {});
    double number_or(std::string_view key, double fallback, Range range = {});
    /// A number, or the string `keyword` (or absence) which gives nullopt.
    std::optional<double> number_or_keyword(std::string_view key, std::string_view keyword, Range range = {});
    std::int64_t integer(std::string_view key, std::int64_t min, std::int64_t max);
    std::int64_t integer_or(std::string_view key, std::int64_t fallback, std::int64_t min, std::int64_t max);
    bool boolean_or(std::string_view key, bool fallback);
    std::string string(std::string_view key);
    std::string string_or(std::string_view key, std::string fallback);
    /// A string that must be one of `choices`.
    std::string choice(std::string_view key, const std::vector<std::string>& choices);
    std::string choice_or(std::string_view key, std::string fallback, const std::vector<std::string>& choices);
    /// [x, y] pair of numbers.
    Vec2 vec2(std::string_view key, Range range = {});
    Vec2 vec2_or(std::string_view key, Vec2 fallback, Range range = {});
    /// A list of numbers (any length >= 1).
    std::vector<double> numbers(std::string_view key, Range range = {});
    /// A physical duration in seconds: a number of seconds or a string with a unit ("30 d", "12 h";
    /// io/duration_text.hpp). `range` applies to the seconds.
    double duration(std::string_view key, Range range = {});
    /// A list of durations, each as duration() reads it.
    std::vector<double> durations(std::string_view key, Range range = {});

    /// Sub-table; required or optional.
    TableReader table(std::string_view key);
    std::optional<TableReader> optional_table(std::string_view key);
    /// Array of tables ([[key]]); empty if absent.
    std::vector<TableReader> array_of_tables(std::string_view key);

    /// A non-empty list of strings.
    std::vector<std::string> strings(std::string_view key);
    /// The table's keys (sorted).
    std::vector<std::string> keys() const;
    /// The elements of the array `key` as TOML text ("3.0e7", "\"implicit\"", "[1, 2]"), for overrides
    /// built from a list. At least `min_size` elements.
    std::vector<std::string> toml_values(std::string_view key, std::size_t min_size = 1);
    /// Marks a key as handled by someone else (e.g. a dispatcher that reads "model" first).
    void mark_read(std::string_view key) { read_.insert(std::string(key)); }

    /// Throws InputError for the first key that was never read, listing the allowed ones.
    void finish() const;

    /// An InputError located at `key` (or at the table if the key is absent).
    [[noreturn]] void fail(std::string_view key, std::string_view message) const;

    /// "file:line:col" of a key (of the table when the key is absent).
    std::string where_of(std::string_view key) const { return where(table_->get(key)); }

    const std::string& file() const { return file_; }
    const std::string& path() const { return path_; }

private:
    const toml::node* get(std::string_view key);
    std::string where(const toml::node* node) const;
    std::string key_name(std::string_view key) const;
    double to_number(std::string_view key, const toml::node& node, Range range) const;
    double to_duration(std::string_view key, const toml::node& node, Range range) const;
    /// numbers() or durations(): a non-empty array, each element read as one.
    std::vector<double> list(std::string_view key, Range range, bool as_durations);

    const toml::table* table_;
    std::string file_, path_;
    std::set<std::string> read_;
    std::set<std::string> allowed_;  // keys asked for, present or not (for the error message)
};

/// "file:line:col" of a node of a file (or the override that gave it).
std::string location_of(const toml::node& node, const std::string& file);

/// "a.b.c" -> {"a", "b", "c"} (empty parts kept, for the caller to refuse).
std::vector<std::string> split_dotted_key(const std::string& key);

/// Applies command-line overrides "dotted.key=VALUE" (VALUE in TOML; a bare word is a string) to a
/// parsed file: tables are made as needed, a value is replaced. The values' locations name their
/// override, so the readers' errors say "--set KEY=VALUE: ..." (docs/scenario.md, "Overrides").
void apply_overrides(toml::table& root, const std::vector<std::string>& overrides);

/// Parses TOML text; syntax errors become InputError with file:line:column.
toml::table parse_toml(const std::string& text, const std::string& file);

}  // namespace creepdem
