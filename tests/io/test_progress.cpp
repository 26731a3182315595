#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "io/progress.hpp"

namespace creepdem {
namespace {

// A non-terminal stream (tmpfile) and a clock the test moves by hand.
class ProgressTest : public ::testing::Test {
protected:
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> file{std::tmpfile(), &std::fclose};
    double now = 1000.0;

    ProgressOptions options(std::optional<bool> terminal = std::nullopt) {
        ProgressOptions o;
        o.clock = [this] { return now; };
        o.terminal = terminal;
        return o;
    }
    std::string output() {
        std::fflush(file.get());
        std::rewind(file.get());
        std::string text;
        int c = 0;
        while ((c = std::fgetc(file.get())) != EOF) text += static_cast<char>(c);
        return text;
    }
};

TEST(FormatDuration, HoursMinutesSeconds) {
    EXPECT_EQ(format_duration(0.0), "0s");
    EXPECT_EQ(format_duration(42.4), "42s");
    EXPECT_EQ(format_duration(59.6), "1m00s");
    EXPECT_EQ(format_duration(192.0), "3m12s");
    EXPECT_EQ(format_duration(3600.0), "1h00m00s");
    EXPECT_EQ(format_duration(2 * 3600.0 + 5 * 60.0 + 7.0), "2h05m07s");
    EXPECT_EQ(format_duration(100 * 3600.0), "100h00m00s");
    EXPECT_EQ(format_duration(-1.0), "--");
    EXPECT_EQ(format_duration(std::numeric_limits<double>::infinity()), "--");
}

TEST(FormatRate, SiPrefixes) {
    EXPECT_EQ(format_rate(950.0), "950");
    EXPECT_EQ(format_rate(12345.0), "12.3k");
    EXPECT_EQ(format_rate(4.56e6), "4.56M");
    EXPECT_EQ(format_rate(0.5), "0.5");
}

TEST_F(ProgressTest, PlainStreamIsDetectedAsNotATerminal) {
    ProgressReporter progress("run", 100.0, file.get(), options());
    EXPECT_FALSE(progress.is_terminal());
}

TEST_F(ProgressTest, PlainLinesAreThrottledToTheLogInterval) {
    ProgressReporter progress("run", 1'000'000.0, file.get(), options());
    // Many updates within the first 10 s: nothing printed.
    for (int i = 1; i <= 99; ++i) {
        now += 0.1;
        progress.update(i * 1000.0, "step");
    }
    EXPECT_EQ(output(), "");

    now = 1000.0 + 80.0;  // 420000 of 1000000 in 80 s: 110 s to go
    progress.update(420'000.0, "step 420000/1000000");
    EXPECT_EQ(output(), "[run] 42% step 420000/1000000 ETA 1m50s\n");

    now += 9.9;
    progress.update(450'000.0, "step 450000/1000000");
    EXPECT_EQ(output(), "[run] 42% step 420000/1000000 ETA 1m50s\n");  // throttled

    now += 0.1;  // 10 s after the last line
    progress.update(500'000.0, "step 500000/1000000");
    EXPECT_EQ(output(),
              "[run] 42% step 420000/1000000 ETA 1m50s\n"
              "[run] 50% step 500000/1000000 ETA 1m30s\n");
}

TEST_F(ProgressTest, LogIntervalIsConfigurableAndEtaFormatsHours) {
    auto o = options();
    o.log_interval_s = 60.0;
    ProgressReporter progress("creep", 100.0, file.get(), std::move(o));
    now += 59.0;
    progress.update(1.0);
    EXPECT_EQ(output(), "");
    now += 1.0;  // 1% in 60 s: 99 min to go
    progress.update(1.0);
    EXPECT_EQ(output(), "[creep] 1% ETA 1h39m00s\n");
}

TEST_F(ProgressTest, AnUnknownEndShowsNoEtaAndTheRateCanBeLeftOut) {
    auto o = options(true);
    o.bar_width = 10;
    o.show_rate = false;
    ProgressReporter progress("ucs", 1.0, file.get(), std::move(o));
    now += 1.0;
    progress.update(0.02, "strain 0.1%", false);  // before the peak: where the test stops is not known
    EXPECT_EQ(output(), "\r[ucs] [----------]   2% strain 0.1% ETA --");
    now += 1.0;
    progress.update(0.5, "s", true);  // 50 % in 2 s: 2 s to go, and no "/s" rate of a fraction
    EXPECT_NE(output().find("\r[ucs] [#####-----]  50% s ETA 2s"), std::string::npos) << output();
}

// The bar of a test is a fraction of the test; its speed is a count (the World's steps) per second,
// measured over the last window of >= 2 s, so it shows the speed now, not the average since the start.
TEST_F(ProgressTest, TheStepRateIsMeasuredOverTheLastWindow) {
    auto o = options();
    o.show_rate = false;
    o.count_unit = "steps";
    o.log_interval_s = 1.0;
    ProgressReporter progress("creep", 1.0, file.get(), std::move(o));
    now += 1.0;
    progress.update(0.1, "a", true, 1000.0);  // the window opens: no rate yet
    EXPECT_EQ(output(), "[creep] 10% a ETA 9s\n");
    now += 2.0;
    progress.update(0.2, "b", true, 61000.0);  // 60,000 steps in 2 s
    EXPECT_NE(output().find("[creep] 20% b  30k steps/s ETA"), std::string::npos) << output();
    now += 1.0;
    progress.update(0.3, "c", true, 62000.0);  // inside the next window: the last rate stands
    EXPECT_NE(output().find("[creep] 30% c  30k steps/s ETA"), std::string::npos) << output();
    now += 1.0;
    progress.update(0.4, "d", true, 63000.0);  // 2,000 steps in the 2 s since the last mark: slower now
    EXPECT_NE(output().find("[creep] 40% d  1k steps/s ETA"), std::string::npos) << output();
}

TEST_F(ProgressTest, FinishPrintsOnceWithElapsedTime) {
    ProgressReporter progress("run", 200.0, file.get(), options());
    now += 3.0;
    progress.update(200.0, "step 200/200");
    now += 0.5;
    progress.finish();
    progress.finish();
    progress.update(200.0, "ignored");
    EXPECT_EQ(output(), "[run] 100% step 200/200 done in 4s\n");
}

TEST_F(ProgressTest, PercentIsFlooredAndClamped) {
    ProgressReporter progress("run", 100.0, file.get(), options());
    now += 10.0;
    progress.update(29.0);  // 0.29 * 100 is 28.999999999999996 in doubles
    now += 10.0;
    progress.update(99.99);
    now += 10.0;
    progress.update(150.0);
    EXPECT_EQ(output(), "[run] 29% ETA 24s\n[run] 99% ETA 0s\n[run] 100% ETA 0s\n");
}

TEST_F(ProgressTest, ZeroTotalWorkCountsAsComplete) {
    ProgressReporter progress("run", 0.0, file.get(), options());
    progress.finish();
    EXPECT_EQ(output(), "[run] 100% done in 0s\n");
}

TEST_F(ProgressTest, TerminalBarRedrawsInPlaceAtMostTenTimesASecond) {
    auto o = options(true);
    o.bar_width = 10;
    {
        ProgressReporter progress("run", 100.0, file.get(), std::move(o));
        now += 1.0;
        progress.update(10.0, "step 10/100");  // first update draws at once
        now += 0.05;
        progress.update(11.0, "step 11/100");  // within 0.1 s: throttled
        now += 0.15;
        progress.update(50.0, "s 50");
        const std::string expected_first = "\r[run] [#---------]  10% step 10/100  10/s ETA 9s";
        const std::string second = "\r[run] [#####-----]  50% s 50  41.7/s ETA 1s";
        // The shorter second line is padded to blank out the first.
        EXPECT_EQ(output(), expected_first + second + std::string(expected_first.size() - second.size(), ' '));
        now += 1.0;
        progress.update(100.0);
        progress.finish("step 100/100");
        const std::string text = output();
        EXPECT_NE(text.find("\r[run] [##########] 100% step 100/100  45.5/s done in 2s"), std::string::npos) << text;
        EXPECT_EQ(text.back(), '\n');
    }
}

TEST_F(ProgressTest, UnfinishedTerminalBarIsClosedWithANewline) {
    {
        ProgressReporter progress("run", 100.0, file.get(), options(true));
        now += 1.0;
        progress.update(10.0);
    }
    const std::string text = output();
    ASSERT_FALSE(text.empty());
    EXPECT_EQ(text.back(), '\n');
    EXPECT_EQ(text.front(), '\r');
}

}  // namespace
}  // namespace creepdem
