#include "io/duration_text.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <utility>

#include <fmt/format.h>

namespace creepdem {

namespace {

// Largest first (format_physical_duration picks the first that fits).
constexpr std::array<std::pair<std::string_view, double>, 6> kUnits{{
    {"y", 365.25 * 86400.0}, {"w", 7.0 * 86400.0}, {"d", 86400.0}, {"h", 3600.0}, {"min", 60.0}, {"s", 1.0}}};

}  // namespace

std::optional<double> parse_duration(std::string_view text) {
    auto trim = [](std::string_view s) {
        while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
        while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
        return s;
    };
    text = trim(text);
    double value = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end == text.data()) return std::nullopt;
    const std::string_view unit = trim(text.substr(static_cast<std::size_t>(end - text.data())));
    for (const auto& [name, seconds] : kUnits) {
        if (unit == name) {
            const double s = value * seconds;
            if (!std::isfinite(s)) return std::nullopt;
            return s;
        }
    }
    return std::nullopt;
}

std::string format_physical_duration(double seconds) {
    for (const auto& [name, unit] : kUnits)
        if (std::abs(seconds) >= unit) return fmt::format("{:.3g} {}", seconds / unit, name);
    return fmt::format("{:.3g} s", seconds);  // below a second
}

}  // namespace creepdem
