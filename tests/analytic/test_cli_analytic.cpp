// `creepdem analytic` and `creepdem analytic-study` run as a user would: exit codes, messages,
// CSV format (parsed back and compared with the library bit for bit), and no partial files.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include "analytic/load_unload.hpp"
#include "analytic/parameter_study.hpp"

namespace creepdem {
namespace {

namespace fs = std::filesystem;

struct CliResult {
    int exit_code = -1;
    std::string out;
    std::string err;
};

std::string read_all(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class AnalyticCli : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() /
               (std::string("creepdem_cli_") + info->name() + "_" + std::to_string(::getpid()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    CliResult run(const std::string& args) const {
        const std::string cmd = std::string("'") + CREEPDEM_BINARY + "' " + args + " >'" + (dir_ / "stdout").string() +
                                "' 2>'" + (dir_ / "stderr").string() + "'";
        const int status = std::system(cmd.c_str());
        CliResult r;
        r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        r.out = read_all(dir_ / "stdout");
        r.err = read_all(dir_ / "stderr");
        fs::remove(dir_ / "stdout");
        fs::remove(dir_ / "stderr");
        return r;
    }

    /// Files left in the test directory (outputs, and any temporary that should not be there).
    std::vector<std::string> leftovers() const {
        std::vector<std::string> names;
        for (const auto& e : fs::recursive_directory_iterator(dir_)) names.push_back(e.path().filename().string());
        return names;
    }

    std::string csv() const { return (dir_ / "out.csv").string(); }

    fs::path dir_;
};

const std::string kBase = "--E1 1e7 --E2 1e7 --eta1 6e4 --eta2 6e5 --sigma0 6e6 --t-load 0.1 --t-end 0.2 --dt 0.001";

/// The base BBM command line with one flag's value replaced (CLI11 rejects a repeated flag).
std::string bbm_args_with(const std::string& flag, const std::string& value) {
    std::istringstream in("--E3 1e7 " + kBase);
    std::string out = "analytic --model bbm";
    std::string name;
    std::string old;
    while (in >> name >> old) out += " " + name + " " + (name == flag ? value : old);
    return out;
}

std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
    std::vector<std::vector<std::string>> rows;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        std::vector<std::string> cells;
        std::istringstream row(line);
        std::string cell;
        while (std::getline(row, cell, ',')) cells.push_back(cell);
        rows.push_back(cells);
    }
    return rows;
}

TEST_F(AnalyticCli, BbmCsvHasHeaderOneRowPerStepAnd17DigitsThatMatchTheLibrary) {
    const CliResult r = run("analytic --model bbm --E3 1e7 " + kBase + " --out '" + csv() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find(csv()), std::string::npos);  // says where the file went
    const auto rows = parse_csv(read_all(csv()));
    ASSERT_EQ(rows.size(), 202u);  // header + round(0.2/0.001) + 1
    EXPECT_EQ(rows[0], (std::vector<std::string>{"t", "strain"}));
    analytic::BbmParams p = analytic::paper_base_parameters();
    const analytic::LoadUnloadCurve expected = analytic::load_unload_curve(p, analytic::paper_study_protocol());
    for (std::size_t i = 1; i < rows.size(); ++i) {
        ASSERT_EQ(rows[i].size(), 2u);
        EXPECT_EQ(std::strtod(rows[i][0].c_str(), nullptr), expected.time[i - 1]);
        EXPECT_EQ(std::strtod(rows[i][1].c_str(), nullptr), expected.strain[i - 1]) << rows[i][1];
        // 17 significant digits: the mantissa has 17 digits unless trailing zeros were dropped.
        EXPECT_LE(rows[i][1].size(), 24u);
    }
    EXPECT_EQ(rows[1][0], "0");
    EXPECT_EQ(rows[1][1], "0.29999999999999999");  // eps(0+) = 0.3 with 17 digits
    EXPECT_EQ(rows[101][0], "0.1");
    EXPECT_EQ(rows[201][0], "0.2");
}

TEST_F(AnalyticCli, BurgersCsvMatchesTheLibrary) {
    const CliResult r = run("analytic --model burgers " + kBase + " --out '" + csv() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto rows = parse_csv(read_all(csv()));
    ASSERT_EQ(rows.size(), 202u);
    const analytic::LoadUnloadCurve expected =
        analytic::load_unload_curve(analytic::paper_base_parameters().burgers, analytic::paper_study_protocol());
    for (std::size_t i = 1; i < rows.size(); ++i) {
        EXPECT_EQ(std::strtod(rows[i][1].c_str(), nullptr), expected.strain[i - 1]);
    }
}

TEST_F(AnalyticCli, E3IsRequiredForBbmAndRefusedForBurgers) {
    CliResult r = run("analytic --model bbm " + kBase + " --out '" + csv() + "'");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("--E3"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("required"), std::string::npos) << r.err;
    r = run("analytic --model burgers --E3 1e7 " + kBase + " --out '" + csv() + "'");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("--E3 is only for --model bbm"), std::string::npos) << r.err;
    EXPECT_TRUE(leftovers().empty());
}

TEST_F(AnalyticCli, ParseErrorsExitWith2AndAMessage) {
    const std::string out = " --out '" + csv() + "'";
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"analytic --model bbm --E3 1e7 " + kBase + out + " --bogus 1", "bogus"},           // unknown flag
        {"analytic --model bbm --E3 1e7 " + kBase + out + " --dt", "--dt"},                 // missing value
        {"analytic --model bbm --E3 1e7 " + kBase + out + " --dt 0.002", "--dt"},           // repeated flag
        {bbm_args_with("--dt", "abc") + out, "abc"},                                         // not a number
        {bbm_args_with("--eta1", "1e4x") + out, "1e4x"},                                     // trailing junk
        {bbm_args_with("--sigma0", "''") + out, "--sigma0"},                                 // empty value
        {"analytic --model maxwell --E3 1e7 " + kBase + out, "maxwell"},                    // unknown model
        {"analytic --model bbm --E3 1e7 --E1 1e7 --E2 1e7 --eta1 6e4 --sigma0 6e6 --t-load 0.1 --t-end 0.2 "
         "--dt 0.001" + out, "--eta2"},                                                       // required flag missing
        {"no-such-command", "unknown command 'no-such-command'; did you mean"},
    };
    for (const auto& [args, needle] : cases) {
        const CliResult r = run(args);
        EXPECT_EQ(r.exit_code, 2) << args;
        EXPECT_NE(r.err.find(needle), std::string::npos) << args << "\nstderr: " << r.err;
    }
    EXPECT_TRUE(leftovers().empty());
}

TEST_F(AnalyticCli, BadValuesExitWith2NamingTheFlagAndWriteNothing) {
    const std::string out = " --out '" + csv() + "'";
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"--eta1 -3", "--eta1 must be a finite positive Kelvin viscosity in Pa·s, got -3"},
        {"--eta2 nan", "--eta2 must be a finite positive"},
        {"--E1 0", "--E1 must be a finite positive"},
        {"--E2 inf", "--E2 must be a finite positive"},
        {"--E3 -1e7", "--E3 must be a finite positive"},
        {"--sigma0 0", "--sigma0 must be a finite nonzero"},
        {"--dt 0", "--dt must be a finite positive"},
        {"--t-end 0.2005", "whole multiple of --dt"},
        {"--t-end 0.05", "must be greater than --t-load"},
        {"--t-load -1", "--t-load must be a finite positive"},
    };
    for (const auto& [override_flag, needle] : cases) {
        const auto space = override_flag.find(' ');
        const CliResult r =
            run(bbm_args_with(override_flag.substr(0, space), override_flag.substr(space + 1)) + out);
        EXPECT_EQ(r.exit_code, 2) << override_flag;
        EXPECT_NE(r.err.find(needle), std::string::npos) << override_flag << "\nstderr: " << r.err;
    }
    EXPECT_TRUE(leftovers().empty());
}

TEST_F(AnalyticCli, UnwritableOutputIsAnInputErrorWithoutLeftovers) {
    fs::create_directories(dir_ / "a_directory");
    CliResult r = run("analytic --model bbm --E3 1e7 " + kBase + " --out '" + (dir_ / "a_directory").string() + "'");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("a_directory"), std::string::npos) << r.err;
    std::ofstream(dir_ / "a_file") << "x";
    r = run("analytic --model bbm --E3 1e7 " + kBase + " --out '" + (dir_ / "a_file" / "out.csv").string() + "'");
    EXPECT_EQ(r.exit_code, 2);
    for (const auto& name : leftovers()) EXPECT_EQ(name.find(".tmp-"), std::string::npos) << name;
}

TEST_F(AnalyticCli, HelpDocumentsEveryFlagWithUnits) {
    const CliResult r = run("analytic --help");
    EXPECT_EQ(r.exit_code, 0);
    for (const char* s : {"--model", "--E1", "--E2", "--E3", "--eta1", "--eta2", "--sigma0", "--t-load", "--t-end",
                          "--dt", "--out", "[Pa]", "[Pa·s]", "[s]"}) {
        EXPECT_NE(r.out.find(s), std::string::npos) << s;
    }
    const CliResult s = run("analytic-study --help");
    EXPECT_EQ(s.exit_code, 0);
    EXPECT_NE(s.out.find("--out"), std::string::npos);
}

TEST_F(AnalyticCli, StudyWritesOneCsvAndPngPerTable) {
    if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot not installed";
    const fs::path out = dir_ / "study";
    const CliResult r = run("analytic-study --out '" + out.string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find(out.string()), std::string::npos);
    const std::vector<std::pair<std::string, std::string>> tables = {
        {"table2_eta1", "t,eta1=2e4,eta1=6e4,eta1=1e5"}, {"table3_eta2", "t,eta2=2e5,eta2=6e5,eta2=1e6"},
        {"table4_E1", "t,E1=5e6,E1=1e7,E1=1.5e7"},      {"table5_E2", "t,E2=5e6,E2=1e7,E2=1.5e7"},
        {"table6_E3", "t,E3=5e6,E3=1e7,E3=1.5e7"}};
    for (const auto& [stem, header] : tables) {
        const auto rows = parse_csv(read_all(out / (stem + ".csv")));
        ASSERT_EQ(rows.size(), 202u) << stem;
        std::string joined;
        for (const auto& c : rows[0]) joined += (joined.empty() ? "" : ",") + c;
        EXPECT_EQ(joined, header);
        EXPECT_EQ(read_all(out / (stem + ".png")).substr(0, 4), "\x89PNG");
        EXPECT_TRUE(fs::exists(out / (stem + ".gp")));
        EXPECT_TRUE(fs::exists(out / (stem + ".dat")));
    }
    // Base-set column of Table 2 = docs/theory/bbm-analytic.md §4 numbers.
    const auto rows = parse_csv(read_all(out / "table2_eta1.csv"));
    EXPECT_NEAR(std::strtod(rows[101][2].c_str(), nullptr), 0.487139, 0.5e-6);
    EXPECT_NEAR(std::strtod(rows[201][2].c_str(), nullptr), 0.047701, 0.5e-6);
    EXPECT_TRUE(fs::exists(out / "study.json"));
    for (const auto& name : leftovers()) EXPECT_EQ(name.find(".tmp-"), std::string::npos) << name;
}

TEST_F(AnalyticCli, StudyIntoAFileIsAnInputError) {
    std::ofstream(dir_ / "occupied") << "x";
    const CliResult r = run("analytic-study --out '" + (dir_ / "occupied").string() + "'");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("occupied"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace creepdem
