// Reading laboratory creep CSVs: unit conversion to SI and the errors a user sees for bad files.

#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"
#include "lab/lab_curve.hpp"

namespace creepdem::lab {
namespace {

// Expects parse_lab_curve to throw an InputError whose message contains every fragment.
void expect_error(const std::string& text, std::initializer_list<std::string> fragments, const LabUnits& units = {}) {
    try {
        (void)parse_lab_curve(text, "lab.csv", units);
        FAIL() << "no error for:\n" << text;
    } catch (const InputError& e) {
        const std::string msg = e.what();
        for (const auto& f : fragments) EXPECT_NE(msg.find(f), std::string::npos) << "'" << f << "' not in: " << msg;
    }
}

TEST(LabCurve, ConvertsHeaderUnitsToSi) {
    const auto c = parse_lab_curve("# comment\ntime_min,stress_kPa,strain_percent,temperature_C\n"
                                   "0,0,0,23\n1.5,2000,0.25,23\n",
                                   "lab.csv");
    ASSERT_EQ(c.size(), 2u);
    // 1.5 min = 90 s, 2000 kPa = 2e6 Pa, 0.25 % = 2.5e-3: exact in binary after one multiplication
    // each to within one rounding (1 ulp relative).
    EXPECT_DOUBLE_EQ(c.time[1], 90.0);
    EXPECT_DOUBLE_EQ(c.stress[1], 2e6);
    EXPECT_DOUBLE_EQ(c.strain[1], 2.5e-3);
    EXPECT_EQ(c.line_numbers[1], 4u);
    EXPECT_EQ(c.strain_column, "strain_percent");
}

TEST(LabCurve, AcceptsAxialPrefixesCaseAndEveryUnitSpelling) {
    const auto c = parse_lab_curve("Time_h,Axial_Stress_MPa,axial_strain_microstrain\n2,3,1500\n", "lab.csv");
    EXPECT_DOUBLE_EQ(c.time[0], 7200.0);
    EXPECT_DOUBLE_EQ(c.stress[0], 3e6);
    EXPECT_DOUBLE_EQ(c.strain[0], 1.5e-3);
    EXPECT_DOUBLE_EQ(*unit_factor("time", "d"), 86400.0);
    EXPECT_DOUBLE_EQ(*unit_factor("stress", "GPa"), 1e9);
    EXPECT_DOUBLE_EQ(*unit_factor("strain", "%"), 1e-2);
    EXPECT_DOUBLE_EQ(*unit_factor("strain", "pct"), 1e-2);
    EXPECT_DOUBLE_EQ(*unit_factor("strain", "permille"), 1e-3);
    EXPECT_DOUBLE_EQ(*unit_factor("strain", "ue"), 1e-6);
    EXPECT_DOUBLE_EQ(*unit_factor("strain", "fraction"), 1.0);
    EXPECT_FALSE(unit_factor("time", "weeks").has_value());
}

TEST(LabCurve, IgnoresColumnsWhoseSuffixIsNotAUnit) {
    // A confining stress sigma_3 and a strain rate next to the axial columns are not taken for them.
    const auto c = parse_lab_curve("time_h,sigma_3_MPa,stress_MPa,strain_rate_per_s,strain_percent\n1,0.5,2,1e-9,0.2\n",
                                   "lab.csv");
    EXPECT_EQ(c.stress_column, "stress_MPa");
    EXPECT_EQ(c.strain_column, "strain_percent");
    EXPECT_DOUBLE_EQ(c.stress[0], 2e6);
}

TEST(LabCurve, TextColumnsAreIgnoredAndANumberColumnStillChecked) {
    // A sample name, an empty comment and a note in text beside the three columns: read as documented.
    const auto c = parse_lab_curve("sample,time_h,stress_MPa,strain_percent,note\nA-1,1,2,0.2,\nA-1,2,2,0.25,cracked at top\n",
                                   "lab.csv");
    ASSERT_EQ(c.size(), 2u);
    EXPECT_DOUBLE_EQ(c.time[1], 7200.0);
    EXPECT_DOUBLE_EQ(c.strain[1], 0.0025);
    // Text in one of the three columns is still a located error.
    expect_error("time_h,stress_MPa,strain_percent\n1,2,0.2\n2,two,0.25\n", {"lab.csv:3", "stress_MPa", "expected a number"});
}

TEST(LabCurve, BareNamesTakeTheirUnitsFromTheCaller) {
    const auto c = parse_lab_curve("time,stress,strain\n0,0,0\n1,2,0.001\n", "lab.csv",
                                   LabUnits{.time = "d", .stress = "MPa", .strain = "fraction"});
    EXPECT_DOUBLE_EQ(c.time[1], 86400.0);
    EXPECT_DOUBLE_EQ(c.stress[1], 2e6);
    EXPECT_DOUBLE_EQ(c.strain[1], 1e-3);
}

TEST(LabCurve, RejectsMissingAmbiguousOrDoubleUnits) {
    expect_error("time,stress_MPa,strain\n0,0,0\n", {"lab.csv", "'time'", "column 1", "no unit", "--time-unit"});
    expect_error("time_h,stress_MPa,strain_percent\n0,0,0\n", {"already states its unit", "--time-unit"},
                 LabUnits{.time = "s", .stress = "", .strain = ""});
    expect_error("time_weeks,stress_MPa,strain_percent\n0,0,0\n", {"lab.csv", "unknown time unit 'weeks'", "s, min, h, d"});
    expect_error("time,stress,strain\n0,0,0\n", {"--stress-unit bar", "unknown stress unit"},
                 LabUnits{.time = "s", .stress = "bar", .strain = "percent"});
    expect_error("time_h,stress_MPa\n0,0\n", {"lab.csv", "no strain column", "strain_percent", "time_h, stress_MPa"});
    expect_error("time_h,stress_MPa,strain_percent,eps_percent\n0,0,0,0\n",
                 {"'strain_percent' (column 3)", "'eps_percent' (column 4)", "both strain"});
}

TEST(LabCurve, RejectsBadRowsWithFileLineAndColumn) {
    expect_error("time_h,stress_MPa,strain_percent\n0,0,0\n1,2,abc\n",
                 {"lab.csv:3", "column 'strain_percent'", "expected a number", "'abc'"});
    expect_error("time_h,stress_MPa,strain_percent\n0,0,0\n1,nan,0.1\n",
                 {"lab.csv:3", "column 'stress_MPa' (column 2)", "expected a finite number"});
    expect_error("time_h,stress_MPa,strain_percent\n0,0,0\n2,2,0.1\n# note\n2,2,0.2\n",
                 {"lab.csv:5", "column 'time_h' (column 1)", "not after 2 on line 3", "strictly increasing"});
    expect_error("time_h,stress_MPa,strain_percent\n0,0\n", {"lab.csv:2", "expected 3 fields"});
    expect_error("time_h,stress_MPa,strain_percent\n", {"lab.csv:1", "no data rows"});
}

}  // namespace
}  // namespace creepdem::lab

namespace creepdem::lab {
namespace {

// A laboratory file whose header is one 2 MB word (or a unit that is a long binary string) is refused
// with a message of bounded length: the echoed header is cut (core/excerpt.hpp) and says how much is
// left out; control bytes are escaped.
TEST(LabCurve, AHugeOrBinaryHeaderGivesABoundedMessage) {
    const std::string header = std::string(2'000'000, 'x') + ",b";
    try {
        (void)parse_lab_curve(header + "\n1,2\n", "lab.csv");
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_LT(what.size(), 1000u);
        EXPECT_NE(what.find("more bytes)"), std::string::npos) << what;
    }
    try {
        (void)parse_lab_curve("time_h,stress_MPa,strain_\x1b[31m" + std::string(5000, 'y') + "\n1,2,3\n", "lab.csv");
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_LT(what.size(), 1000u) << what.size();
        EXPECT_EQ(what.find('\x1b'), std::string::npos) << "a control byte reached the message";
    }
}

}  // namespace
}  // namespace creepdem::lab
