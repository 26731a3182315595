#pragma once
// Physical durations written with a unit, as a lab report writes them: "30 d", "12 h", "90 min",
// "1.5 y". Written by hand: no Debian library parses durations with these units (std::chrono parses
// only its own formats), and the grammar is one number and one unit.

#include <optional>
#include <string>
#include <string_view>

namespace creepdem {

/// Seconds of `text`: a decimal number, optional spaces, and one of the units s, min, h, d, w
/// (7 d), y (the Julian year, 365.25 d). nullopt when the text is not of that form.
[[nodiscard]] std::optional<double> parse_duration(std::string_view text);

/// What parse_duration accepts, for error messages.
inline constexpr std::string_view kDurationUnits = "s, min, h, d, w or y (365.25 d)";

/// A duration for reports: the largest unit with a value >= 1 ("30 d", "2.5 h", "45 s").
[[nodiscard]] std::string format_physical_duration(double seconds);

}  // namespace creepdem
