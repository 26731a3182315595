// `creepdem synthetic-lab`, `creepdem fit` and `creepdem compare` run as a user would: a synthetic
// lab file is made, fitted (parameters in fit.json against the ones that made it), compared with a
// history, and bad input gives exit code 2 with the file and line.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>

#include "lab/lab_curve.hpp"
#include "scratch_dir.hpp"

namespace creepdem {
namespace {

namespace fs = std::filesystem;

struct CliResult {
    int exit_code = -1;
    std::string out, err;
};

std::string read_all(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

CliResult run(const test::ScratchDir& dir, const std::string& args) {
    const std::string cmd = fmt::format("'{}' {} >'{}' 2>'{}'", CREEPDEM_BINARY, args, (dir / "stdout").string(),
                                        (dir / "stderr").string());
    const int status = std::system(cmd.c_str());
    CliResult r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = read_all(dir / "stdout");
    r.err = read_all(dir / "stderr");
    return r;
}

// Burgers truth of tests/lab/lab_test_data.hpp, three 24 h stages every 30 min.
constexpr const char* kSynthBurgers =
    "synthetic-lab --model burgers --E1 4e9 --eta1 4.32e13 --E2 1e9 --eta2 8.64e14 --stresses 2e6,4e6,6e6 "
    "--stage-duration 86400 --interval 1800";

TEST(LabCli, SyntheticFileIsLabelledAndFitRecoversItsParameters) {
    test::ScratchDir dir("labcli");
    const fs::path lab = dir / "lab.csv";
    const auto made = run(dir, fmt::format("{} --out '{}'", kSynthBurgers, lab.string()));
    ASSERT_EQ(made.exit_code, 0) << made.err;
    const std::string text = read_all(lab);
    EXPECT_EQ(text.rfind("# SYNTHETIC creep test - NOT a laboratory measurement.", 0), 0u);
    EXPECT_NE(text.find("# Remake with: creepdem synthetic-lab --model burgers"), std::string::npos);

    const auto fit = run(dir, fmt::format("fit --model burgers '{}' --out '{}'", lab.string(), (dir / "fit").string()));
    ASSERT_EQ(fit.exit_code, 0) << fit.err;
    EXPECT_NE(fit.out.find("E1"), std::string::npos);
    EXPECT_NE(fit.out.find("average relative error"), std::string::npos);
    const auto j = nlohmann::json::parse(read_all(dir / "fit" / "fit.json"));
    // Noise-free file written with 17 digits: recovery to 1e-6 relative (as in test_creep_fit).
    const std::pair<const char*, double> truth[] = {{"E1", 4e9}, {"eta1", 4.32e13}, {"E2", 1e9}, {"eta2", 8.64e14}};
    for (const auto& [key, value] : truth) {
        ASSERT_TRUE(j.contains(key)) << key;
        EXPECT_NEAR(j[key]["value"].get<double>() / value, 1.0, 1e-6) << key;
        EXPECT_TRUE(j[key]["standard_error"].is_number()) << key;
    }
    EXPECT_FALSE(j.contains("E3"));  // not a Burgers parameter
    EXPECT_EQ(j["stages"].size(), 3u);
    EXPECT_EQ(j["residuals"].size(), 3u * 48u + 1u);
    EXPECT_LT(j["average_relative_error_percent"].get<double>(), 1e-6);
    EXPECT_TRUE(fs::exists(dir / "fit" / "fit.png"));
    EXPECT_FALSE(dir.has_temp_files());
}

// A large file (25,921 rows): the solver works on an even subsample and says so, the parameters are
// still the truth's (noise-free: 1e-6), and fit.json keeps at most 2,000 residual rows (+ the row of
// the largest error and the last).
TEST(LabCli, ALargeFileIsFitOnASubsampleAndItsFitJsonStaysSmall) {
    test::ScratchDir dir("labcli_large");
    const fs::path lab = dir / "lab.csv";
    const auto made = run(dir, fmt::format("synthetic-lab --model burgers --E1 4e9 --eta1 4.32e13 --E2 1e9 --eta2 8.64e14 "
                                           "--stresses 2e6,4e6,6e6 --stage-duration 86400 --interval 10 --out '{}'",
                                           lab.string()));
    ASSERT_EQ(made.exit_code, 0) << made.err;
    const auto fit = run(dir, fmt::format("fit --model burgers '{}' --out '{}'", lab.string(), (dir / "fit").string()));
    ASSERT_EQ(fit.exit_code, 0) << fit.err;
    EXPECT_NE(fit.err.find("25921 rows; the solver works on an even subsample of 5000"), std::string::npos) << fit.err;
    EXPECT_NE(fit.err.find("start 8 of 8 done"), std::string::npos) << fit.err;
    const auto j = nlohmann::json::parse(read_all(dir / "fit" / "fit.json"));
    EXPECT_EQ(j["data"]["rows_fitted"].get<std::size_t>(), 25921u);
    EXPECT_NEAR(static_cast<double>(j["data"]["rows_solved"].get<std::size_t>()), 5000.0, 5.0);
    EXPECT_LE(j["residuals"].size(), 2002u);
    EXPECT_EQ(j["residuals_every"].get<std::size_t>(), 13u);  // ceil(25921 / 2000)
    const std::pair<const char*, double> truth[] = {{"E1", 4e9}, {"eta1", 4.32e13}, {"E2", 1e9}, {"eta2", 8.64e14}};
    for (const auto& [key, value] : truth) EXPECT_NEAR(j[key]["value"].get<double>() / value, 1.0, 1e-6) << key;
}

TEST(LabCli, BbmFitWritesE3AndCompareReportsAKnownError) {
    test::ScratchDir dir("labcli");
    const fs::path lab = dir / "lab.csv";
    ASSERT_EQ(run(dir, fmt::format("synthetic-lab --model bbm --E1 4e9 --eta1 4.32e13 --E2 1e9 --eta2 1e14 --E3 1e9 "
                                   "--stresses 2e6,4e6,6e6 --stage-duration 86400 --interval 1800 --noise 2e-6 "
                                   "--out '{}'",
                                   lab.string()))
                  .exit_code,
              0);
    const auto fit = run(dir, fmt::format("fit --model bbm '{}' --out '{}'", lab.string(), (dir / "fit").string()));
    ASSERT_EQ(fit.exit_code, 0) << fit.err;
    const auto j = nlohmann::json::parse(read_all(dir / "fit" / "fit.json"));
    ASSERT_TRUE(j.contains("E3"));
    // Within 4 standard errors (the library test checks 3 on its own seed; here the seed differs).
    const double e3 = j["E3"]["value"].get<double>(), se = j["E3"]["standard_error"].get<double>();
    EXPECT_LT(std::abs(e3 - 1e9), 4.0 * se) << e3 << " +- " << se;

    // A "simulation" equal to 1.02 x the lab strain at the lab times, with the stage-0 row the creep
    // protocol writes at the stage-1 start: every compared row has a relative error of exactly 2 %
    // (up to rounding of 1.02 e), and the stage-1 alignment must find a zero time shift.
    const lab::LabCurve c = lab::read_lab_curve(lab);
    std::string history = "physical_time,stage,axial_strain\n";
    history += fmt::format("0,0,0\n{:.17g},0,0\n", c.time[1]);
    for (std::size_t r = 1; r < c.size(); ++r) history += fmt::format("{:.17g},1,{:.17g}\n", c.time[r], 1.02 * c.strain[r]);
    std::ofstream(dir / "history.csv") << history;
    const auto cmp = run(dir, fmt::format("compare '{}' '{}' --out '{}'", (dir / "history.csv").string(), lab.string(),
                                          (dir / "cmp").string()));
    ASSERT_EQ(cmp.exit_code, 0) << cmp.err;
    const auto k = nlohmann::json::parse(read_all(dir / "cmp" / "compare.json"));
    EXPECT_EQ(k["time_shift_s"].get<double>(), 0.0);
    EXPECT_NEAR(k["average_relative_error_percent"].get<double>(), 2.0, 1e-9);
    EXPECT_NEAR(k["max_relative_error_percent"].get<double>(), 2.0, 1e-9);
    EXPECT_EQ(k["stages"].size(), 3u);
    EXPECT_TRUE(fs::exists(dir / "cmp" / "compare.png"));
}

TEST(LabCli, BadInputExitsTwoNamingTheFileLineAndColumn) {
    test::ScratchDir dir("labcli");
    std::ofstream(dir / "bad.csv") << "time_h,stress_MPa,strain_percent\n0,0,0\n1,2,0.1x\n";
    auto r = run(dir, fmt::format("fit --model burgers '{}'", (dir / "bad.csv").string()));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("bad.csv:3: column 'strain_percent'"), std::string::npos) << r.err;

    std::ofstream(dir / "nounit.csv") << "time,stress_MPa,strain_percent\n0,0,0\n";
    r = run(dir, fmt::format("fit --model burgers '{}'", (dir / "nounit.csv").string()));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("--time-unit"), std::string::npos) << r.err;

    const fs::path lab = dir / "lab.csv";
    ASSERT_EQ(run(dir, fmt::format("{} --out '{}'", kSynthBurgers, lab.string())).exit_code, 0);
    r = run(dir, fmt::format("fit --model burgers '{}' --stage 7", lab.string()));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("stages 1 to 3"), std::string::npos) << r.err;
    r = run(dir, fmt::format("fit --model burgers '{}' --stage 1 --all", lab.string()));
    EXPECT_EQ(r.exit_code, 2);
    r = run(dir, fmt::format("fit --model maxwell '{}'", lab.string()));
    EXPECT_EQ(r.exit_code, 2);
    r = run(dir, fmt::format("synthetic-lab --model burgers --E1 4e9 --eta1 4e13 --E2 1e9 --eta2 1e15 --E3 1e9 "
                             "--stresses 2e6 --stage-duration 100 --interval 10 --out '{}'",
                             (dir / "x.csv").string()));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("--E3"), std::string::npos) << r.err;
    r = run(dir, fmt::format("compare '{}' '{}'", lab.string(), lab.string()));  // a lab file is not a history
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("physical_time"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "x.csv"));
}

}  // namespace
}  // namespace creepdem
