#pragma once
// Checks of numeric flags that say what was expected. CLI11's own answer "--threads abc" with "not in
// range" and let "-3" wrap into an unsigned option (18446744073709551613); these parse the text
// themselves, before CLI11 converts it, so the message is "--stage-min-rows: expected a whole number
// >= 1, got -3". `check_every_number` gives every numeric option of the program such a check.

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <system_error>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "core/excerpt.hpp"

namespace creepdem::cli {

/// A whole number in [lo, hi] (decimal digits, an optional sign).
inline CLI::Validator whole_number(long long lo, long long hi = std::numeric_limits<long long>::max()) {
    const bool open_above = hi == std::numeric_limits<long long>::max();
    const bool any = open_above && lo == std::numeric_limits<long long>::min();
    std::string expected = any ? "a whole number"
                           : open_above ? fmt::format("a whole number >= {}", lo)
                                        : fmt::format("a whole number in [{}, {}]", lo, hi);
    return CLI::Validator(
        [lo, hi, expected](std::string& text) -> std::string {
            long long v = 0;
            const char* begin = text.data();
            const char* end = begin + text.size();
            const auto [at, ec] = std::from_chars(begin + (text.size() > 1 && text[0] == '+' ? 1 : 0), end, v);
            if (ec == std::errc::result_out_of_range) return fmt::format("expected {}, got {} (too large)", expected, excerpt(text));
            if (ec != std::errc() || at != end) return fmt::format("expected {}, got '{}' (not an integer)", expected, excerpt(text));
            if (v < lo || v > hi) return fmt::format("expected {}, got {}", expected, v);
            return {};
        },
        any ? "INT" : open_above ? fmt::format("INT >= {}", lo) : fmt::format("INT in [{}, {}]", lo, hi));
}

/// A finite number in [lo, hi]; `expected` says so in the message.
inline CLI::Validator number_in(double lo, double hi, std::string expected) {
    return CLI::Validator(
        [lo, hi, expected](std::string& text) -> std::string {
            const char* begin = text.c_str();
            char* end = nullptr;
            const double v = std::strtod(begin, &end);
            if (text.empty() || end != begin + text.size() || !std::isfinite(v))
                return fmt::format("expected {}, got '{}' (not a finite number)", expected, excerpt(text));
            if (v < lo || v > hi) return fmt::format("expected {}, got {}", expected, excerpt(text));
            return {};
        },
        "NUMBER");
}
inline CLI::Validator positive_number() {
    return number_in(std::numeric_limits<double>::min(), std::numeric_limits<double>::max(), "a number > 0");
}
/// Any number, nan and inf included (a syntax check: the command says what range it needs).
inline CLI::Validator any_number() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            const char* begin = text.c_str();
            char* end = nullptr;
            (void)std::strtod(begin, &end);
            if (text.empty() || end != begin + text.size()) return fmt::format("expected a number, got '{}'", excerpt(text));
            return {};
        },
        "NUMBER");
}

/// Every numeric option of `app` and its subcommands that has no check of its own gets one by its type:
/// an unsigned integer a whole number >= 0, a signed one a whole number, a floating one a finite number.
inline void check_every_number(CLI::App& app) {
    for (CLI::Option* opt : app.get_options()) {
        bool has_check = true;
        try {
            opt->get_validator(0);
        } catch (const CLI::OptionNotFound&) {
            has_check = false;
        }
        if (has_check) continue;
        const std::string type = opt->get_type_name();
        if (type == "UINT") opt->check(whole_number(0));
        else if (type == "INT") opt->check(whole_number(std::numeric_limits<long long>::min()));
        else if (type == "FLOAT") opt->check(any_number());
    }
    for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) check_every_number(*sub);
}

}  // namespace creepdem::cli
