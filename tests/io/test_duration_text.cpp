// Durations with units: each unit against its definition in seconds, and text that is not one number
// and one unit is refused (nullopt), never read as a default.
#include <gtest/gtest.h>

#include "io/duration_text.hpp"

namespace creepdem {
namespace {

TEST(DurationText, EachUnitIsItsNumberOfSeconds) {
    EXPECT_EQ(parse_duration("45 s"), 45.0);
    EXPECT_EQ(parse_duration("90 min"), 5400.0);
    EXPECT_EQ(parse_duration("12 h"), 43200.0);
    EXPECT_EQ(parse_duration("30 d"), 30.0 * 86400.0);
    EXPECT_EQ(parse_duration("2 w"), 14.0 * 86400.0);
    EXPECT_EQ(parse_duration("1 y"), 365.25 * 86400.0);  // the Julian year
    EXPECT_EQ(parse_duration("1.5e-3 s"), 1.5e-3);
    EXPECT_EQ(parse_duration("  24h "), 86400.0);        // spaces around and none before the unit
}

TEST(DurationText, TextThatIsNotANumberAndAUnitIsRefused) {
    for (const char* bad : {"", "30", "d", "30 days", "30 D", "h 12", "12 h 5 min", "1e400 s", "nan s", "3,5 h"})
        EXPECT_FALSE(parse_duration(bad).has_value()) << '"' << bad << '"';
}

TEST(DurationText, ReportsPickTheLargestUnitThatFits) {
    EXPECT_EQ(format_physical_duration(30.0 * 86400.0), "4.29 w");
    EXPECT_EQ(format_physical_duration(86400.0), "1 d");
    EXPECT_EQ(format_physical_duration(5400.0), "1.5 h");
    EXPECT_EQ(format_physical_duration(45.0), "45 s");
    EXPECT_EQ(format_physical_duration(0.25), "0.25 s");
}

}  // namespace
}  // namespace creepdem
