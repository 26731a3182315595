#include "sweep/sweep_definition.hpp"

#include <algorithm>
#include <cstdlib>
#include <numeric>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/random.hpp"
#include "io/table_reader.hpp"
#include "io/text_file.hpp"

namespace creepdem {

std::vector<std::string> SweepPoint::overrides(const std::vector<std::string>& parameters) const {
    std::vector<std::string> out;
    for (std::size_t k = 0; k < parameters.size(); ++k) out.push_back(parameters[k] + "=" + values[k]);
    if (seed) out.push_back(fmt::format("simulation.seed={}", *seed));
    return out;
}

namespace {

std::string float_text(double v) {
    std::string s = fmt::format("{}", v);
    if (s.find_first_of(".eEni") == std::string::npos) s += ".0";
    return s;
}

void check_key(TableReader& t, const std::string& key) {
    const bool ok = !key.empty() && key.front() != '.' && key.back() != '.' && key.find("..") == std::string::npos &&
                    key.find('=') == std::string::npos;
    if (!ok) t.fail(key, "expected a dotted scenario key such as contacts.bond.tensile_strength");
    if (key == "simulation.seed") t.fail(key, "give the seeds with the top-level key  seeds = [...]");
}

// Every combination of the lists, the first parameter varying slowest.
std::vector<std::vector<std::string>> grid(TableReader& t, std::vector<std::string>& names) {
    names = t.keys();
    std::vector<std::vector<std::string>> lists;
    for (const auto& n : names) {
        check_key(t, n);
        lists.push_back(t.toml_values(n));
    }
    std::vector<std::vector<std::string>> sets = {{}};
    for (const auto& list : lists) {
        std::vector<std::vector<std::string>> next;
        for (const auto& s : sets)
            for (const auto& v : list) {
                next.push_back(s);
                next.back().push_back(v);
            }
        sets = std::move(next);
    }
    return sets;
}

// Equal-length lists taken together: point k has the k-th value of each.
std::vector<std::vector<std::string>> zipped(TableReader& t, std::vector<std::string>& names) {
    names = t.keys();
    std::vector<std::vector<std::string>> lists;
    for (const auto& n : names) {
        check_key(t, n);
        lists.push_back(t.toml_values(n));
        if (lists.back().size() != lists.front().size())
            t.fail(n, fmt::format("has {} values but {} has {}: [list] takes the lists together", lists.back().size(),
                                  names.front(), lists.front().size()));
    }
    std::vector<std::vector<std::string>> sets(lists.empty() ? 0 : lists.front().size());
    for (std::size_t k = 0; k < sets.size(); ++k)
        for (const auto& list : lists) sets[k].push_back(list[k]);
    return sets;
}

// `count` points in the bounds: independent uniform deviates, or a Latin hypercube (one point in each
// of `count` equal strata of every parameter, strata paired at random; McKay, Beckman & Conover 1979).
std::vector<std::vector<std::string>> sampled(TableReader& t, std::vector<std::string>& names) {
    const std::string method = t.choice("method", {"random", "latin_hypercube"});
    const auto count = static_cast<std::size_t>(t.integer("count", 1, 100000));
    Rng rng(static_cast<std::uint64_t>(t.integer_or("seed", 1, 0, INT64_MAX)));
    auto bounds = t.table("bounds");
    names = bounds.keys();
    if (names.empty()) bounds.fail("", "expected at least one  key = [low, high]");
    std::vector<std::vector<std::string>> sets(count);
    for (const auto& n : names) {
        check_key(bounds, n);
        const auto b = bounds.numbers(n);
        if (b.size() != 2 || !(b[1] > b[0])) bounds.fail(n, "expected [low, high] with high > low");
        std::vector<std::size_t> strata(count);
        std::iota(strata.begin(), strata.end(), std::size_t{0});
        if (method == "latin_hypercube")
            for (std::size_t k = count; k > 1; --k) std::swap(strata[k - 1], strata[rng.next() % k]);  // Fisher-Yates
        for (std::size_t k = 0; k < count; ++k) {
            const double u = method == "latin_hypercube" ? (static_cast<double>(strata[k]) + rng.uniform()) / static_cast<double>(count)
                                                         : rng.uniform();
            sets[k].push_back(float_text(b[0] + u * (b[1] - b[0])));
        }
    }
    bounds.finish();
    return sets;
}

}  // namespace

SweepDef parse_sweep(const std::string& text, const std::filesystem::path& file) {
    const toml::table root_table = parse_toml(text, file.string());
    TableReader root(root_table, file.string(), "");
    SweepDef d;
    d.file = file;
    const std::string base = root.string("base");
    d.base = std::filesystem::path(base).is_absolute() ? std::filesystem::path(base) : file.parent_path() / base;
    if (!std::filesystem::exists(d.base)) root.fail("base", fmt::format("the scenario '{}' does not exist", d.base.string()));
    std::vector<std::int64_t> seeds;
    if (root.has("seeds")) {
        for (const std::string& s : root.toml_values("seeds")) {
            std::int64_t v = 0;
            if (fmt::format("{}", v = std::strtoll(s.c_str(), nullptr, 10)) != s || v < 0)
                root.fail("seeds", "expected an array of integers >= 0");
            if (std::find(seeds.begin(), seeds.end(), v) != seeds.end()) root.fail("seeds", fmt::format("seed {} is given twice", v));
            seeds.push_back(v);
        }
        d.seeds = true;
    }
    if (root.has("results")) d.results = root.strings("results");
    d.pictures = root.boolean_or("pictures", false);
    d.vtk_frames = static_cast<std::uint32_t>(root.integer_or("vtk_frames", 2, 2, 100000));
    std::vector<std::vector<std::string>> sets;
    int kinds = 0;
    for (const char* kind : {"grid", "list", "sample"}) {
        auto t = root.optional_table(kind);
        if (!t) continue;
        ++kinds;
        const std::string k = kind;
        sets = k == "grid" ? grid(*t, d.parameters) : k == "list" ? zipped(*t, d.parameters) : sampled(*t, d.parameters);
        t->finish();
    }
    if (kinds > 1) root.fail("grid", "give one of [grid], [list] or [sample]");
    if (kinds == 0 && seeds.empty()) root.fail("grid", "missing: give [grid], [list], [sample] or seeds = [...]");
    if (kinds == 0) sets = {{}};
    for (const auto& values : sets) {
        const std::size_t n = seeds.empty() ? 1 : seeds.size();
        for (std::size_t s = 0; s < n; ++s) {
            SweepPoint p;
            p.index = d.points.size() + 1;
            p.values = values;
            if (!seeds.empty()) p.seed = seeds[s];
            d.points.push_back(std::move(p));
        }
    }
    if (auto plot = root.optional_table("plot")) {
        d.plot_x = plot->string("x");
        d.plot_y = plot->string("y");
        const bool known_x = *d.plot_x == "seed" ? d.seeds
                                                 : std::find(d.parameters.begin(), d.parameters.end(), *d.plot_x) != d.parameters.end();
        if (!known_x) plot->fail("x", "expected one of the sweep's parameters (or \"seed\")");
        if (std::find(d.results.begin(), d.results.end(), *d.plot_y) == d.results.end())
            plot->fail("y", "expected one of the sweep's results");
        plot->finish();
    }
    root.finish();
    return d;
}

std::vector<std::size_t> parse_point_selection(const std::string& text, std::size_t points) {
    const auto bad = [&](const std::string& why) {
        return InputError(fmt::format("--points {}: {} (expected point numbers from 1 to {}, e.g. 1-5,8)", text, why, points));
    };
    const auto number = [&](const std::string& s) {
        if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos) throw bad(fmt::format("'{}' is not a point number", s));
        const unsigned long long v = std::strtoull(s.c_str(), nullptr, 10);
        if (v < 1 || v > points) throw bad(fmt::format("point {} does not exist", s));
        return static_cast<std::size_t>(v);
    };
    std::vector<std::size_t> out;
    std::size_t at = 0;
    while (true) {
        const std::size_t comma = text.find(',', at);
        const std::string item = text.substr(at, comma == std::string::npos ? std::string::npos : comma - at);
        const std::size_t dash = item.find('-');
        const std::size_t first = number(dash == std::string::npos ? item : item.substr(0, dash));
        const std::size_t last = dash == std::string::npos ? first : number(item.substr(dash + 1));
        if (last < first) throw bad(fmt::format("the range {} runs backwards", item));
        for (std::size_t k = first; k <= last; ++k) out.push_back(k);
        if (comma == std::string::npos) break;
        at = comma + 1;
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

SweepDef read_sweep(const std::filesystem::path& file) { return parse_sweep(read_text_file(file), file); }

}  // namespace creepdem
