#include "io/table_reader.hpp"

#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/excerpt.hpp"
#include "io/duration_text.hpp"

namespace creepdem {

namespace {
const char* type_name(const toml::node& n) {
    switch (n.type()) {
        case toml::node_type::string: return "string";
        case toml::node_type::integer: return "integer";
        case toml::node_type::floating_point: return "floating-point number";
        case toml::node_type::boolean: return "boolean";
        case toml::node_type::array: return "array";
        case toml::node_type::table: return "table";
        case toml::node_type::date: return "date";
        case toml::node_type::time: return "time";
        case toml::node_type::date_time: return "date-time";
        default: return "value";
    }
}
}  // namespace

bool Range::contains(double v) const {
    if (std::isnan(v)) return false;
    if (min_open ? !(v > min) : !(v >= min)) return false;
    if (max_open ? !(v < max) : !(v <= max)) return false;
    return true;
}

std::string Range::describe() const {
    const bool lo = std::isfinite(min), hi = std::isfinite(max);
    if (lo && hi) return fmt::format("a number in {}{:g}, {:g}{}", min_open ? "(" : "[", min, max, max_open ? ")" : "]");
    if (lo) return fmt::format("a number {} {:g}", min_open ? ">" : ">=", min);
    if (hi) return fmt::format("a number {} {:g}", max_open ? "<" : "<=", max);
    return "a finite number";
}

TableReader::TableReader(const toml::table& table, std::string file, std::string path)
    : table_(&table), file_(std::move(file)), path_(std::move(path)) {}

namespace {
// A value given on the command line (apply_overrides) carries the override as its source path.
std::string located(const toml::source_region& src, const std::string& file) {
    if (src.path && src.path->starts_with("--set ")) return *src.path;
    if (src.begin.line > 0) return fmt::format("{}:{}:{}", file, src.begin.line, src.begin.column);
    return file;
}
}  // namespace

std::string TableReader::where(const toml::node* node) const {
    return located(node ? node->source() : table_->source(), file_);
}

std::string TableReader::key_name(std::string_view key) const {
    return path_.empty() ? fmt::format("{}", key) : fmt::format("[{}] {}", path_, key);
}

void TableReader::fail(std::string_view key, std::string_view message) const {
    const toml::node* node = table_->get(key);
    throw InputError(fmt::format("{}: {}: {}", where(node), key_name(key), message));
}

const toml::node* TableReader::get(std::string_view key) {
    allowed_.insert(std::string(key));
    read_.insert(std::string(key));
    return table_->get(key);
}

double TableReader::to_number(std::string_view key, const toml::node& node, Range range) const {
    double v;
    if (auto d = node.as_floating_point()) v = d->get();
    else if (auto i = node.as_integer()) v = static_cast<double>(i->get());
    else {
        throw InputError(fmt::format("{}: {}: expected {}, got a {}", where(&node), key_name(key), range.describe(),
                                     type_name(node)));
    }
    if (!std::isfinite(v) || !range.contains(v)) {
        throw InputError(fmt::format("{}: {}: expected {}, got {:g}", where(&node), key_name(key), range.describe(), v));
    }
    return v;
}

double TableReader::number(std::string_view key, Range range) {
    const toml::node* n = get(key);
    if (!n) fail(key, fmt::format("missing required key (expected {})", range.describe()));
    return to_number(key, *n, range);
}

double TableReader::number_or(std::string_view key, double fallback, Range range) {
    const toml::node* n = get(key);
    return n ? to_number(key, *n, range) : fallback;
}

std::optional<double> TableReader::number_or_keyword(std::string_view key, std::string_view keyword, Range range) {
    const toml::node* n = get(key);
    if (!n) return std::nullopt;
    if (const auto* str = n->as_string()) {
        if (str->get() == keyword) return std::nullopt;
        throw InputError(fmt::format("{}: {}: expected \"{}\" or {}, got \"{}\"", where(n), key_name(key), keyword,
                                     range.describe(), str->get()));
    }
    return to_number(key, *n, range);
}

std::int64_t TableReader::integer(std::string_view key, std::int64_t min, std::int64_t max) {
    const toml::node* n = get(key);
    if (!n) fail(key, fmt::format("missing required key (expected an integer in [{}, {}])", min, max));
    const auto* i = n->as_integer();
    if (!i || i->get() < min || i->get() > max) {
        throw InputError(fmt::format("{}: {}: expected an integer in [{}, {}]", where(n), key_name(key), min, max));
    }
    return i->get();
}

std::int64_t TableReader::integer_or(std::string_view key, std::int64_t fallback, std::int64_t min, std::int64_t max) {
    return has(key) ? integer(key, min, max) : (get(key), fallback);
}

bool TableReader::boolean_or(std::string_view key, bool fallback) {
    const toml::node* n = get(key);
    if (!n) return fallback;
    const auto* b = n->as_boolean();
    if (!b) throw InputError(fmt::format("{}: {}: expected true or false", where(n), key_name(key)));
    return b->get();
}

std::string TableReader::string(std::string_view key) {
    const toml::node* n = get(key);
    if (!n) fail(key, "missing required key (expected a string)");
    const auto* s = n->as_string();
    if (!s) throw InputError(fmt::format("{}: {}: expected a string, got a {}", where(n), key_name(key), type_name(*n)));
    return s->get();
}

std::string TableReader::string_or(std::string_view key, std::string fallback) {
    return has(key) ? string(key) : (get(key), fallback);
}

std::string TableReader::choice(std::string_view key, const std::vector<std::string>& choices) {
    const std::string v = string(key);
    for (const auto& c : choices)
        if (c == v) return v;
    throw InputError(fmt::format("{}: {}: '{}' is not allowed; expected one of: {}", where(table_->get(key)),
                                 key_name(key), excerpt(v), fmt::join(choices, ", ")));
}

std::string TableReader::choice_or(std::string_view key, std::string fallback, const std::vector<std::string>& choices) {
    return has(key) ? choice(key, choices) : (get(key), fallback);
}

Vec2 TableReader::vec2(std::string_view key, Range range) {
    const toml::node* n = get(key);
    if (!n) fail(key, "missing required key (expected [x, y])");
    const auto* a = n->as_array();
    if (!a || a->size() != 2) throw InputError(fmt::format("{}: {}: expected an array of two numbers [x, y]", where(n), key_name(key)));
    return {to_number(key, *a->get(0), range), to_number(key, *a->get(1), range)};
}

Vec2 TableReader::vec2_or(std::string_view key, Vec2 fallback, Range range) {
    return has(key) ? vec2(key, range) : (get(key), fallback);
}

std::vector<double> TableReader::numbers(std::string_view key, Range range) { return list(key, range, false); }

std::vector<double> TableReader::list(std::string_view key, Range range, bool as_durations) {
    const char* what = as_durations ? "durations" : "numbers";
    const toml::node* n = get(key);
    if (!n) fail(key, fmt::format("missing required key (expected an array of {})", what));
    const auto* a = n->as_array();
    if (!a || a->empty()) throw InputError(fmt::format("{}: {}: expected a non-empty array of {}", where(n), key_name(key), what));
    std::vector<double> out;
    for (const auto& e : *a) out.push_back(as_durations ? to_duration(key, e, range) : to_number(key, e, range));
    return out;
}

double TableReader::to_duration(std::string_view key, const toml::node& node, Range range) const {
    const auto* text = node.as_string();
    if (!text) return to_number(key, node, range);
    const std::optional<double> seconds = parse_duration(text->get());
    if (!seconds) {
        throw InputError(fmt::format("{}: {}: expected a duration: seconds, or a number and a unit ({}) such as \"30 d\", "
                                     "got \"{}\"", where(&node), key_name(key), kDurationUnits, excerpt(text->get())));
    }
    if (!range.contains(*seconds)) {
        throw InputError(fmt::format("{}: {}: expected a duration in seconds that is {}, got \"{}\" = {:g} s", where(&node), key_name(key),
                                     range.describe(), excerpt(text->get()), *seconds));
    }
    return *seconds;
}

double TableReader::duration(std::string_view key, Range range) {
    const toml::node* n = get(key);
    if (!n) fail(key, fmt::format("missing required key (expected a duration: seconds that are {}, or a string such as \"30 d\")", range.describe()));
    return to_duration(key, *n, range);
}

std::vector<double> TableReader::durations(std::string_view key, Range range) { return list(key, range, true); }

TableReader TableReader::table(std::string_view key) {
    auto t = optional_table(key);
    if (!t) fail(key, "missing required table");
    return *t;
}

std::optional<TableReader> TableReader::optional_table(std::string_view key) {
    const toml::node* n = get(key);
    if (!n) return std::nullopt;
    const auto* t = n->as_table();
    if (!t) throw InputError(fmt::format("{}: {}: expected a table", where(n), key_name(key)));
    return TableReader(*t, file_, path_.empty() ? std::string(key) : fmt::format("{}.{}", path_, key));
}

std::vector<TableReader> TableReader::array_of_tables(std::string_view key) {
    const toml::node* n = get(key);
    std::vector<TableReader> out;
    if (!n) return out;
    const auto* a = n->as_array();
    if (!a) throw InputError(fmt::format("{}: {}: expected an array of tables ([[{}]])", where(n), key_name(key), key));
    for (std::size_t k = 0; k < a->size(); ++k) {
        const auto* t = a->get(k)->as_table();
        if (!t) throw InputError(fmt::format("{}: {}: element {} is not a table", where(a->get(k)), key_name(key), k + 1));
        out.emplace_back(*t, file_, fmt::format("{}{}[{}]", path_.empty() ? "" : path_ + ".", key, k + 1));
    }
    return out;
}

std::vector<std::string> TableReader::keys() const {
    std::vector<std::string> out;
    for (const auto& [k, v] : *table_) out.emplace_back(k.str());
    return out;
}

namespace {
// One TOML value as TOML text; a float keeps its exact value and stays a float.
std::string toml_text(const toml::node& n) {
    if (const auto* f = n.as_floating_point()) {
        std::string s = fmt::format("{}", f->get());
        if (s.find_first_of(".eEni") == std::string::npos) s += ".0";
        return s;
    }
    if (const auto* str = n.as_string()) {  // a basic string: quotes and backslashes escaped
        std::string s = "\"";
        for (const char c : str->get()) {
            if (c == '"' || c == '\\') s += '\\';
            s += c;
        }
        return s + "\"";
    }
    if (const auto* a = n.as_array()) {
        std::string s = "[";
        for (std::size_t k = 0; k < a->size(); ++k) s += (k ? ", " : "") + toml_text(*a->get(k));
        return s + "]";
    }
    std::ostringstream out;
    n.visit([&](const auto& v) { out << v; });
    return out.str();
}
}  // namespace

std::vector<std::string> TableReader::strings(std::string_view key) {
    const toml::node* n = get(key);
    if (!n) fail(key, "missing required key (expected an array of strings)");
    const auto* a = n->as_array();
    std::vector<std::string> out;
    if (a)
        for (const auto& e : *a)
            if (const auto* s = e.as_string()) out.push_back(s->get());
    if (!a || a->empty() || out.size() != a->size())
        throw InputError(fmt::format("{}: {}: expected a non-empty array of strings", where(n), key_name(key)));
    return out;
}

std::vector<std::string> TableReader::toml_values(std::string_view key, std::size_t min_size) {
    const toml::node* n = get(key);
    if (!n) fail(key, "missing required key (expected an array of values)");
    const auto* a = n->as_array();
    if (!a || a->size() < min_size)
        throw InputError(fmt::format("{}: {}: expected an array of at least {} value{}", where(n), key_name(key), min_size,
                                     min_size == 1 ? "" : "s"));
    std::vector<std::string> out;
    for (const auto& e : *a) {
        if (e.is_table()) throw InputError(fmt::format("{}: {}: expected values, got a table", where(&e), key_name(key)));
        out.push_back(toml_text(e));
    }
    return out;
}

void TableReader::finish() const {
    for (const auto& [k, v] : *table_) {
        const std::string key(k.str());
        if (read_.count(key)) continue;
        std::string allowed = allowed_.empty() ? "none" : fmt::format("{}", fmt::join(allowed_, ", "));
        const auto& src = k.source();
        const std::string at = src.begin.line > 0 && !(v.source().path && v.source().path->starts_with("--set "))
                                   ? located(src, file_) : where(&v);
        throw InputError(fmt::format("{}: {}: unknown key; allowed keys here: {}", at, key_name(key), allowed));
    }
}

std::string location_of(const toml::node& node, const std::string& file) { return located(node.source(), file); }

std::vector<std::string> split_dotted_key(const std::string& key) {
    std::vector<std::string> parts;
    for (std::size_t at = 0;;) {
        const auto dot = key.find('.', at);
        parts.push_back(key.substr(at, dot == std::string::npos ? std::string::npos : dot - at));
        if (dot == std::string::npos) break;
        at = dot + 1;
    }
    return parts;
}

void apply_overrides(toml::table& root, const std::vector<std::string>& overrides) {
    for (const std::string& o : overrides) {
        const std::string where = "--set " + o;
        const auto eq = o.find('=');
        if (eq == std::string::npos || eq == 0)
            throw InputError(fmt::format("{}: expected KEY=VALUE with a dotted key, e.g. contacts.bond.tensile_strength=25e6", where));
        const std::string key = o.substr(0, eq), text = o.substr(eq + 1);
        const std::vector<std::string> parts = split_dotted_key(key);
        for (const auto& p : parts)
            if (p.empty()) throw InputError(fmt::format("{}: the key '{}' has an empty part", where, key));
        // The value as TOML (a number, a quoted string, an array, true/false); a bare word is a string.
        toml::table parsed;
        try {
            parsed = toml::parse("value = " + text, where);
        } catch (const toml::parse_error&) {
            try {
                parsed = toml::parse("value = \"" + text + "\"", where);
            } catch (const toml::parse_error& e) {
                throw InputError(fmt::format("{}: the value is not TOML: {}", where, e.description()));
            }
        }
        toml::table* table = &root;
        for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
            toml::node* next = table->get(parts[k]);
            if (!next) {
                table->insert(parts[k], toml::table{});
                next = table->get(parts[k]);
            }
            table = next->as_table();
            if (!table)
                throw InputError(fmt::format("{}: '{}' is not a table in the scenario", where,
                                             fmt::join(parts.begin(), parts.begin() + static_cast<std::ptrdiff_t>(k) + 1, ".")));
        }
        table->insert_or_assign(parts.back(), std::move(*parsed.get("value")));
    }
}

toml::table parse_toml(const std::string& text, const std::string& file) {
    try {
        return toml::parse(text, file);
    } catch (const toml::parse_error& e) {
        const auto& b = e.source().begin;
        throw InputError(fmt::format("{}:{}:{}: TOML syntax error: {}", file, b.line, b.column, e.description()));
    }
}

}  // namespace creepdem
