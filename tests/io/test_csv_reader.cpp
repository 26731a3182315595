#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/csv_reader.hpp"
#include "io_test_support.hpp"

namespace creepdem {
namespace {

using test::expect_input_error;

TEST(CsvReader, ReadsColumnsByNameWithCommentsBlankLinesAndSpaces) {
    const CsvTable t = parse_csv(
        "# laboratory creep test, sample 3\n"
        "time, strain , \"stress\"\r\n"
        "\n"
        "0, 0, 1e6\r\n"
        "  # mid-file comment\n"
        "10.5,+1.5e-4,  -2.5\n"
        "20,nan,inf\n",
        "lab.csv");
    EXPECT_EQ(t.source, "lab.csv");
    EXPECT_EQ(t.names, (std::vector<std::string>{"time", "strain", "stress"}));
    ASSERT_EQ(t.num_rows(), 3U);
    EXPECT_EQ(t.line_numbers, (std::vector<std::size_t>{4, 6, 7}));
    const auto strain = t.column("strain");
    EXPECT_EQ(strain[0], 0.0);
    EXPECT_EQ(strain[1], 1.5e-4);
    EXPECT_TRUE(std::isnan(strain[2]));
    EXPECT_EQ(t.column("stress")[0], 1e6);
    EXPECT_EQ(t.column("stress")[1], -2.5);
    EXPECT_TRUE(std::isinf(t.column("stress")[2]));
    EXPECT_EQ(t.column("time")[1], 10.5);
}

TEST(CsvReader, ByteOrderMarkAndMissingFinalNewlineAreFine) {
    const CsvTable t = parse_csv("\xEF\xBB\xBFx,y\n1,2", "excel.csv");
    EXPECT_EQ(t.names, (std::vector<std::string>{"x", "y"}));
    EXPECT_EQ(t.column("y")[0], 2.0);
}

TEST(CsvReader, BadNumberNamesFileLineColumnAndText) {
    const auto message = expect_input_error(
        [] { (void)parse_csv("time,strain\n0,0\n# c\n1,abc\n", "lab.csv"); },
        {"lab.csv:4:", "column 'strain'", "expected a number", "got 'abc'"});
    EXPECT_EQ(message, "lab.csv:4: column 'strain': expected a number, got 'abc'");
}

TEST(CsvReader, TrailingGarbageAndEmptyFieldsAreNotNumbers) {
    expect_input_error([] { (void)parse_csv("a,b\n1.5x,2\n", "f.csv"); }, {"f.csv:2:", "column 'a'", "got '1.5x'"});
    expect_input_error([] { (void)parse_csv("a,b\n1,\n", "f.csv"); }, {"f.csv:2:", "column 'b'", "got an empty field"});
    expect_input_error([] { (void)parse_csv("a\n+-1\n", "f.csv"); }, {"got '+-1'"});
    expect_input_error([] { (void)parse_csv("a\n1,5e3\n", "f.csv"); }, {"f.csv:2: expected 1 field (a), got 2"});
    expect_input_error([] { (void)parse_csv("a\n1e999\n", "f.csv"); }, {"f.csv:2:", "out of the range of a double"});
}

TEST(CsvReader, WrongFieldCountNamesTheExpectedColumns) {
    const auto message = expect_input_error([] { (void)parse_csv("time,strain,stress\n1,2,3\n1,2\n", "lab.csv"); },
                                            {"lab.csv:3:"});
    EXPECT_EQ(message, "lab.csv:3: expected 3 fields (time, strain, stress), got 2");
    expect_input_error([] { (void)parse_csv("a,b\n1,2,3\n", "lab.csv"); }, {"lab.csv:2:", "expected 2 fields", "got 3"});
}

TEST(CsvReader, EmptyFileAndCommentOnlyFile) {
    expect_input_error([] { (void)parse_csv("", "lab.csv"); }, {"lab.csv", "empty file", "header"});
    expect_input_error([] { (void)parse_csv("# only a comment\n\n   \n", "lab.csv"); }, {"lab.csv", "empty file"});
}

TEST(CsvReader, HeaderWithoutRows) {
    expect_input_error([] { (void)parse_csv("# c\ntime,strain\n", "lab.csv"); }, {"lab.csv:2:", "no data rows"});
}

TEST(CsvReader, DuplicateAndEmptyHeaderNames) {
    const auto message = expect_input_error([] { (void)parse_csv("# c\ntime,strain,time\n1,2,3\n", "lab.csv"); },
                                            {"lab.csv:2:", "'time'", "twice"});
    EXPECT_EQ(message, "lab.csv:2: column 'time' appears twice in the header");
    expect_input_error([] { (void)parse_csv("time,,strain\n1,2,3\n", "lab.csv"); },
                       {"lab.csv:1:", "header field 2 is empty"});
}

TEST(CsvReader, MissingRequiredColumnNamesItAndTheHeader) {
    const std::vector<std::string> required{"time", "stress"};
    const auto message = expect_input_error([&] { (void)parse_csv("time,strain\n1,2\n", "lab.csv", required); },
                                            {"lab.csv:1:", "'stress'"});
    EXPECT_EQ(message, "lab.csv:1: missing required column 'stress'; the header has: time, strain");
    EXPECT_NO_THROW((void)parse_csv("stress,time\n1,2\n", "lab.csv", required));
}

TEST(CsvReader, UnknownColumnLookupNamesTheFile) {
    const CsvTable t = parse_csv("a,b\n1,2\n", "lab.csv");
    EXPECT_TRUE(t.has_column("a"));
    EXPECT_FALSE(t.has_column("c"));
    const auto message = expect_input_error([&] { (void)t.column("c"); }, {"lab.csv", "'c'"});
    EXPECT_EQ(message, "lab.csv: no column 'c'; the header has: a, b");
}

TEST(CsvReader, ReadsFromDiskAndNamesTheFileInErrors) {
    test::ScratchDir dir;
    test::write_file(dir / "lab.csv", "strain\n0.1\nabc\n");
    const auto path = (dir / "lab.csv").string();
    expect_input_error([&] { (void)read_csv(dir / "lab.csv"); }, {path + ":3:", "column 'strain'", "got 'abc'"});
    expect_input_error([&] { (void)read_csv(dir / "missing.csv"); }, {"cannot read", "missing.csv"});
    expect_input_error([&] { (void)read_csv(dir.path()); }, {"cannot read", "directory"});
}

}  // namespace
TEST(CsvReader, EchoedInputIsBoundedAndEscaped) {
    // A 1 MB field and binary bytes: the message stays short and printable.
    const std::string huge(1'000'000, 'x');
    try {
        (void)parse_csv("a,b\n1," + huge + "\n", "big.csv");
        ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_LT(m.size(), 300u);
        EXPECT_NE(m.find("(999920 more bytes)"), std::string::npos) << m;
    }
    try {
        (void)parse_csv(std::string("a\n\x1b[31m\xff\n"), "binary.csv");
        ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("\\x1b[31m\\xff"), std::string::npos) << m;
        for (const char c : m) EXPECT_TRUE(c >= 0x20 && c < 0x7f) << "unprintable byte in: " << m;
    }
}

}  // namespace creepdem
