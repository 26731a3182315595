#include <cmath>
#include <limits>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/atomic_file.hpp"
#include "io/fnv1a.hpp"
#include "io/json_summary.hpp"
#include "io_test_support.hpp"

namespace creepdem {
namespace {

TEST(Fnv1a, KnownVectors) {
    // Reference values of the 64-bit FNV-1a test suite (Fowler/Noll/Vo).
    EXPECT_EQ(fnv1a_64(""), 0xcbf29ce484222325ULL);
    EXPECT_EQ(fnv1a_64("a"), 0xaf63dc4c8601ec8cULL);
    EXPECT_EQ(fnv1a_64("foobar"), 0x85944171f73967e8ULL);
    static_assert(fnv1a_64("a") == 0xaf63dc4c8601ec8cULL);  // usable at compile time
}

TEST(Fnv1a, ContinuesAcrossChunksAndFormatsAsSixteenHexDigits) {
    EXPECT_EQ(fnv1a_64("bar", fnv1a_64("foo")), fnv1a_64("foobar"));
    EXPECT_EQ(hash_hex(0x85944171f73967e8ULL), "85944171f73967e8");
    EXPECT_EQ(hash_hex(0x1ULL), "0000000000000001");
}

TEST(JsonSummary, NonFiniteNumbersBecomeNull) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_TRUE(json_number(nan).is_null());
    EXPECT_TRUE(json_number(-inf).is_null());
    EXPECT_EQ(json_number(2.5), nlohmann::json(2.5));
    // Also when a raw double reaches the document without json_number().
    const nlohmann::json doc{{"failure_time_s", inf}, {"rate", nan}, {"ok", 1.0}};
    const auto back = nlohmann::json::parse(json_to_text(doc));
    EXPECT_TRUE(back["failure_time_s"].is_null());
    EXPECT_TRUE(back["rate"].is_null());
    EXPECT_EQ(back["ok"], 1.0);
}

TEST(JsonSummary, TwoSpaceIndentAndFinalNewline) {
    const nlohmann::json doc{{"a", 1}, {"b", {{"c", "x"}}}};
    EXPECT_EQ(json_to_text(doc), "{\n  \"a\": 1,\n  \"b\": {\n    \"c\": \"x\"\n  }\n}\n");
}

TEST(JsonSummary, InvalidUtf8IsReplacedNotThrown) {
    const nlohmann::json doc{{"text", std::string("# caf\xe9\n")}};  // Latin-1 e-acute
    std::string text;
    ASSERT_NO_THROW(text = json_to_text(doc));
    EXPECT_EQ(nlohmann::json::parse(text)["text"], "# caf\xef\xbf\xbd\n");  // U+FFFD
}

TEST(JsonSummary, InputFileRecordHoldsHashSizeAndFullText) {
    const std::string text = "[run]\nname = \"creep\"\n";
    const auto record = input_file_record("scenario.toml", text);
    EXPECT_EQ(record["path"], "scenario.toml");
    EXPECT_EQ(record["bytes"], text.size());
    EXPECT_EQ(record["fnv1a_64"], hash_hex(fnv1a_64(text)));
    EXPECT_EQ(record["text"], text);
}

TEST(JsonSummary, WritesAtomicallyAndRoundTrips) {
    test::ScratchDir dir;
    test::write_file(dir / "scenario.toml", "a = 1\n");
    nlohmann::json summary;
    summary["scenario"] = read_input_file_record(dir / "scenario.toml");
    summary["peak_stress_Pa"] = json_number(1.25e8);
    write_json_atomically(dir / "run/summary.json", summary);
    const auto back = nlohmann::json::parse(test::read_file(dir / "run/summary.json"));
    EXPECT_EQ(back, summary);
    EXPECT_EQ(back["scenario"]["text"], "a = 1\n");
    EXPECT_EQ(back["scenario"]["fnv1a_64"], hash_hex(fnv1a_64("a = 1\n")));
    test::expect_input_error([&] { (void)read_input_file_record(dir / "nope.toml"); }, {"cannot read", "nope.toml"});
}

TEST(JsonSummary, FailedWriteLeavesNoTargetAndNoTempFile) {
    test::ScratchDir dir;
    const auto target = dir / "summary.json";
    std::filesystem::create_directory(target);
    EXPECT_THROW(write_json_atomically(target, nlohmann::json{{"a", 1}}), InputError);
    EXPECT_FALSE(std::filesystem::exists(temp_path_for(target)));
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"summary.json"});
}

// A kill during a write leaves "<name>.tmp-<pid>" behind; the next command that prepares the folder
// removes the ones whose process is gone, and keeps those of a running process (this one's: it may be
// writing) and files that only look alike.
TEST(AtomicFile, StaleTempFilesOfDeadProcessesAreRemovedWhenTheFolderIsPrepared) {
    test::ScratchDir dir;
    auto touch = [&](const std::string& name) {
        write_file_atomically(dir / "staging", "x");
        std::filesystem::rename(dir / "staging", dir / name);
    };
    touch("summary.json.tmp-999999999");   // above any pid_max: no such process
    touch("history.csv.tmp-2147483000");   // likewise
    const std::string mine = "fit.json.tmp-" + std::to_string(static_cast<long>(::getpid()));
    touch(mine);
    touch("notes.tmp-draft");              // not a pid
    touch("history.csv");
    prepare_output_directory(dir.path());
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{mine, "history.csv", "notes.tmp-draft"}));
}

}  // namespace
}  // namespace creepdem
