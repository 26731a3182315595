// `creepdem calibrate-creep`: bad input is refused before any run (exit 2, no output directory), and
// one iteration on a tiny specimen (~150 grains, one stage of ~1e4 steps) writes calibration.json
// with the target the fitted BBM gives and the mapped DEM parameters. With --lab, the verification
// run covers every stage of the laboratory file, and its errors are what an independent
// `creepdem compare` of its history gives; with --lab --no-verify, the best run's stage 1 is compared.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>

#include "protocols/rock_scenario.hpp"
#include "scratch_dir.hpp"

namespace creepdem {
namespace {

namespace fs = std::filesystem;

int run(const test::ScratchDir& dir, const std::string& args, std::string& err) {
    const std::string cmd = fmt::format("cd '{}' && OMP_WAIT_POLICY=PASSIVE '{}' {} >stdout 2>stderr", dir.path().string(),
                                        CREEPDEM_BINARY, args);
    const int status = std::system(cmd.c_str());
    std::ifstream in(dir / "stderr");
    err.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

// The fit of examples/calibration/lab_synthetic.csv, rounded to its truth, in fit.json's form.
constexpr const char* kFit = R"({"model": "bbm", "E1": {"value": 2e8}, "eta1": {"value": 2.9e12},
  "E2": {"value": 1e8}, "eta2": {"value": 8e12}, "E3": {"value": 9.5e8}})";

// examples/calibration/creep_tiny.toml, smaller (6 mm x 12 mm) and with k = 1e8 (a 24 h stage in ~1e4 steps).
const std::string kScenario = R"(name = "creep_cli"
[simulation]
local_damping = 0.7
timestep = "auto"
seed = 7
[specimen]
file = "tiny.csv"
[specimen.genesis]
width = 0.006
height = 0.012
radius_min = 0.2e-3
radius_max = 0.5e-3
porosity = 0.16
density = 2600.0
effective_modulus = 1.45e9
stiffness_ratio = 1.5
friction = 0.5
[contacts]
bond_gap_tolerance = 1e-6
creep_group_radius = 0.45e-3
creep_contacts = "either"
)" + creepdem::test::table7_contact_tables(11e6) + R"([contacts.creep]
model = "burgers"
kelvin_modulus = 0.1e9
kelvin_viscosity = 2.16e11
maxwell_modulus = 0.1e9
maxwell_viscosity = 2.16e12
friction = 0.5
[protocol]
kind = "creep"
stresses = [2e6, 4e6]
duration = 86400.0
time_scale = 1.0e8
[output]
history_every = 200
snapshot_every = 0
vtk = false
)";

TEST(CalibrateCreepCli, RefusesBadInputBeforeAnyRun) {
    test::ScratchDir dir("calibcreepcli");
    const std::string src = CREEPDEM_SOURCE_DIR;
    write(dir / "fit.json", kFit);
    write(dir / "burgers_fit.json", R"({"E1": 2e8, "eta1": 2.9e12, "E2": 1e8, "eta2": 8e12})");
    write(dir / "creep.toml", kScenario);
    std::string err;
    EXPECT_EQ(run(dir, fmt::format("calibrate-creep '{}/examples/ucs_small.toml' --fit fit.json --out a", src), err), 2);
    EXPECT_NE(err.find("kind = \"creep\""), std::string::npos) << err;
    EXPECT_EQ(run(dir, "calibrate-creep creep.toml --fit burgers_fit.json --out b", err), 2);
    EXPECT_NE(err.find("burgers_fit.json"), std::string::npos) << err;
    EXPECT_NE(err.find("\"E3\""), std::string::npos) << err;
    EXPECT_EQ(run(dir, "calibrate-creep creep.toml --fit fit.json --tolerance 0 --out c", err), 2);
    EXPECT_NE(err.find("--tolerance"), std::string::npos) << err;
    EXPECT_EQ(run(dir, "calibrate-creep creep.toml --fit fit.json --jacobian guess --out d", err), 2);
    EXPECT_NE(err.find("--jacobian"), std::string::npos) << err;
    for (const char* d : {"a", "b", "c", "d"}) EXPECT_FALSE(fs::exists(dir / d)) << d;
}

TEST(CalibrateCreepCli, OneIterationOnATinySpecimenWritesTheReport) {
    test::ScratchDir dir("calibcreepcli");
    write(dir / "fit.json", kFit);
    write(dir / "creep.toml", kScenario);
    std::string err;
    const int rc = run(dir, "calibrate-creep creep.toml --fit fit.json --max-iterations 1 --out cal", err);
    ASSERT_TRUE(rc == 0 || rc == 1) << rc << "\n" << err;  // converged or not after one run: both are results
    std::ifstream in(dir / "cal" / "calibration.json");
    ASSERT_TRUE(in.good());
    const auto j = nlohmann::json::parse(in);
    // Target = the fitted BBM's eps0 = sigma/(E2 + E3) (corrected eq 13), computed here independently.
    EXPECT_NEAR(j["target"]["instantaneous_strain"].get<double>(), 2e6 / (1e8 + 9.5e8), 1e-15);
    EXPECT_EQ(j["stage"]["stress_Pa"].get<double>(), 2e6);  // the first stage only
    ASSERT_EQ(j["runs"].size(), 1u);
    const auto& r = j["runs"][0];
    EXPECT_EQ(r["modulus_factor"].get<double>(), 1.0);
    const double phi = j["creep_share_phi"].get<double>();
    ASSERT_GT(phi, 0.0);
    ASSERT_LT(phi, 1.0);
    // The first guess is the mapping itself: E_K = E1/phi, E_bar* = E3/(1 - phi) (rounding only).
    EXPECT_NEAR(r["dem"]["creep"]["kelvin_modulus"].get<double>(), 2e8 / phi, 1e-6 * 2e8 / phi);
    EXPECT_NEAR(r["dem"]["bond"]["bond_effective_modulus"].get<double>(), 9.5e8 / (1 - phi), 1e-6 * 9.5e8);
    EXPECT_GT(r["instantaneous_strain"].get<double>(), 0.0);
    EXPECT_GT(r["creep_strain"].get<double>(), 0.0);
    // The error columns are the measures against the target.
    EXPECT_NEAR(r["instantaneous_error"].get<double>(),
                r["instantaneous_strain"].get<double>() / j["target"]["instantaneous_strain"].get<double>() - 1, 1e-12);
    EXPECT_EQ(j["converged"].get<bool>(), rc == 0);
    EXPECT_TRUE(fs::exists(dir / "cal" / "run_1" / "history.csv"));
    EXPECT_FALSE(fs::exists(dir / "cal" / "compare.json"));  // no --lab, no comparison
}

nlohmann::json read_json(const fs::path& path) {
    std::ifstream in(path);
    return nlohmann::json::parse(in);
}

// Under mpirun the runs of a batch are dealt out over the ranks (calibration_ranks.hpp): with the
// Jacobian made of runs (3 at once), 3 ranks give the report of one process, every number to the bit.
TEST(CalibrateCreepCli, OverMpiRanksGivesTheReportOfOneProcess) {
    test::ScratchDir dir("calibcreepcli");
    write(dir / "fit.json", kFit);
    write(dir / "creep.toml", kScenario);
    std::string err;
    const std::string args = "calibrate-creep creep.toml --fit fit.json --jacobian runs --max-iterations 1";
    const int one = run(dir, args + " --jobs 1 --out one", err);
    ASSERT_TRUE(one == 0 || one == 1) << one << "\n" << err;
    const std::string mpirun = fmt::format(
        "cd '{}' && OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_WAIT_POLICY=PASSIVE mpirun --oversubscribe "
        "-np 3 '{}' {} --out mpi >mpi_stdout 2>mpi_stderr",
        dir.path().string(), CREEPDEM_BINARY, args);
    const int status = std::system(mpirun.c_str());
    std::ifstream in(dir / "mpi_stderr");
    const std::string mpi_err((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (mpi_err.find("built without MPI") != std::string::npos || !WIFEXITED(status) || WEXITSTATUS(status) == 127)
        GTEST_SKIP() << "no MPI: " << mpi_err;
    ASSERT_EQ(WEXITSTATUS(status), one) << mpi_err;
    const auto a = read_json(dir / "one" / "calibration.json");
    const auto b = read_json(dir / "mpi" / "calibration.json");
    ASSERT_EQ(a["runs"].size(), 3u);  // the base run and the two Jacobian runs: one batch of 3, one per rank
    EXPECT_EQ(a["runs"].dump(), b["runs"].dump());
    EXPECT_EQ(a["calibrated_parameters"].dump(), b["calibrated_parameters"].dump());
    EXPECT_EQ(a["initial_jacobian"].dump(), b["initial_jacobian"].dump());
    for (int k = 1; k <= 3; ++k) EXPECT_TRUE(fs::exists(dir / "mpi" / fmt::format("run_{}", k) / "summary.json")) << k;
    // Rank 0 alone prints the table: one header line, not three.
    std::ifstream out(dir / "mpi_stdout");
    const std::string table((std::istreambuf_iterator<char>(out)), std::istreambuf_iterator<char>());
    std::size_t headers = 0;
    for (std::size_t at = table.find("iter  run"); at != std::string::npos; at = table.find("iter  run", at + 1)) ++headers;
    EXPECT_EQ(headers, 1u) << table;
}

TEST(CalibrateCreepCli, TheUcsCalibrationUnderMpirunSaysWhyItCannotUseTheRanks) {
    test::ScratchDir dir("calibcreepcli");
    write(dir / "ucs.toml", "name = \"x\"\n");
    // Started as one of 3 ranks (the variable mpirun sets): refused before the scenario is read.
    const std::string cmd = fmt::format(
        "cd '{}' && OMPI_COMM_WORLD_SIZE=3 '{}' calibrate ucs.toml --target-E 1e9 --target-ucs 1e7 --out cal 2>stderr",
        dir.path().string(), CREEPDEM_BINARY);
    const int status = std::system(cmd.c_str());
    std::ifstream in(dir / "stderr");
    const std::string err((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 2) << err;
    EXPECT_NE(err.find("form a chain"), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(dir / "cal"));
}

TEST(CalibrateCreepCli, BadLabFileExitsTwoBeforeAnyRun) {
    test::ScratchDir dir("calibcreepcli");
    write(dir / "fit.json", kFit);
    write(dir / "creep.toml", kScenario);
    write(dir / "lab.csv", "time_h,stress_MPa,strain_percent\n0,2,0.1\n1,2,abc\n");
    std::string err;
    EXPECT_EQ(run(dir, "calibrate-creep creep.toml --fit fit.json --lab lab.csv --out cal", err), 2);
    EXPECT_NE(err.find("lab.csv:3"), std::string::npos) << err;       // the file and the bad line
    EXPECT_NE(err.find("strain_percent"), std::string::npos) << err;  // and its column
    EXPECT_FALSE(fs::exists(dir / "cal"));               // no run, not even the output directory
    EXPECT_FALSE(fs::exists(dir / "tiny.csv"));          // nor the specimen
    // A well-formed file with a stage the DEM creep protocol cannot hold (tension) is refused as early.
    write(dir / "tension.csv", "time_h,stress_MPa,strain_percent\n0,0,0\n1,2,0.2\n2,2,0.21\n3,2,0.22\n"
                               "4,-2,-0.1\n5,-2,-0.11\n6,-2,-0.12\n");
    EXPECT_EQ(run(dir, "calibrate-creep creep.toml --fit fit.json --lab tension.csv --out cal", err), 2);
    EXPECT_NE(err.find("tension.csv: stage 2"), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(dir / "cal"));
    EXPECT_FALSE(fs::exists(dir / "tiny.csv"));
    write(dir / "good.csv", "time_h,stress_MPa,strain_percent\n0,0,0\n1,2,0.2\n2,2,0.21\n3,2,0.22\n");
    EXPECT_EQ(run(dir, "calibrate-creep creep.toml --fit fit.json --lab good.csv --match-tolerance 0 --out cal", err), 2);
    EXPECT_NE(err.find("--match-tolerance"), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(dir / "tiny.csv"));
    EXPECT_EQ(run(dir, "calibrate-creep creep.toml --fit fit.json --no-verify --out cal", err), 2);  // needs --lab
    EXPECT_NE(err.find("--lab"), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(dir / "cal"));
}

TEST(CalibrateCreepCli, WithLabWritesTheOverlayAndTheErrorOfCompare) {
    test::ScratchDir dir("calibcreepcli");
    const std::string lab = fmt::format("{}/examples/calibration/lab_synthetic.csv", CREEPDEM_SOURCE_DIR);
    write(dir / "creep.toml", kScenario);
    std::string err;
    // fit.json with the fit's own error, from the real command (as a user runs it).
    ASSERT_EQ(run(dir, fmt::format("fit --model bbm '{}' --out fit", lab), err), 0) << err;
    const int rc = run(dir, fmt::format("calibrate-creep creep.toml --fit fit/fit.json --max-iterations 1 --lab '{}' "
                                        "--no-verify --out cal", lab), err);
    ASSERT_TRUE(rc == 0 || rc == 1) << rc << "\n" << err;
    {
        std::ifstream out(dir / "stdout");
        const std::string text((std::istreambuf_iterator<char>(out)), std::istreambuf_iterator<char>());
        EXPECT_NE(text.find("analytic BBM fit"), std::string::npos) << text;  // both errors side by side
        EXPECT_NE(text.find("calibrated DEM run"), std::string::npos) << text;
    }
    EXPECT_TRUE(fs::exists(dir / "cal" / "compare.png"));
    ASSERT_TRUE(fs::exists(dir / "cal" / "compare.json"));
    EXPECT_FALSE(fs::exists(dir / "cal" / "verify"));  // --no-verify: no verification run
    const auto cal = read_json(dir / "cal" / "calibration.json");
    EXPECT_FALSE(cal.contains("verification"));
    const int best = cal["best_run"].get<int>();
    // Independent call: `creepdem compare` of the best run's history with the same lab file.
    ASSERT_EQ(run(dir, fmt::format("compare cal/run_{}/history.csv '{}' --out cmp", best, lab), err), 0) << err;
    const auto mine = read_json(dir / "cal" / "compare.json");
    const auto theirs = read_json(dir / "cmp" / "compare.json");
    // Same inputs through the same functions: equal to the last bit, per stage and overall.
    const double are = theirs["average_relative_error_percent"].get<double>();
    ASSERT_TRUE(std::isfinite(are));
    EXPECT_EQ(mine["average_relative_error_percent"].get<double>(), are);
    EXPECT_EQ(mine["max_relative_error_percent"].get<double>(), theirs["max_relative_error_percent"].get<double>());
    EXPECT_EQ(mine["rows_compared"], theirs["rows_compared"]);
    EXPECT_EQ(mine["stages"].size(), theirs["stages"].size());
    const auto& block = cal["lab_comparison"];
    EXPECT_EQ(block["dem_average_relative_error_percent"].get<double>(), are);
    // The fit's own error beside it is fit.json's.
    EXPECT_EQ(block["fit_average_relative_error_percent"].get<double>(),
              read_json(dir / "fit" / "fit.json")["average_relative_error_percent"].get<double>());
}

// The verification run: a two-stage synthetic laboratory curve (2 and 4 MPa, 24 h each, hourly) made
// by `creepdem synthetic-lab`, fitted, then calibrate-creep --lab on the 6 mm x 12 mm specimen
// (one iteration of one stage, then one run of both stages: ~3e4 steps in all, a few seconds).
TEST(CalibrateCreepCli, VerificationRunCoversEveryLabStageAndEqualsCompare) {
    test::ScratchDir dir("calibcreepcli");
    write(dir / "creep.toml", kScenario);
    std::string err;
    ASSERT_EQ(run(dir, "synthetic-lab --model bbm --E1 2e8 --eta1 2.9e12 --E2 1e8 --eta2 8e12 --E3 9.5e8 "
                       "--stresses 2e6,4e6 --stage-duration 86400 --interval 3600 --noise 3e-6 --seed 7 --out lab2.csv",
                  err), 0) << err;
    ASSERT_EQ(run(dir, "fit --model bbm lab2.csv --out fit", err), 0) << err;
    const int rc = run(dir, "calibrate-creep creep.toml --fit fit/fit.json --max-iterations 1 --jobs 1 --lab lab2.csv "
                            "--out cal", err);
    ASSERT_TRUE(rc == 0 || rc == 1) << rc << "\n" << err;
    const auto cal = read_json(dir / "cal" / "calibration.json");
    ASSERT_TRUE(cal.contains("verification")) << cal.dump(2);
    const auto& v = cal["verification"];
    ASSERT_FALSE(v.contains("run_error")) << v.dump(2);
    EXPECT_FALSE(cal.contains("lab_comparison"));  // replaced by the verification

    // As many stages as the laboratory file (2, by the synthetic-lab command), in the run itself too,
    // at the laboratory's stresses, with the scenario's time scale.
    ASSERT_EQ(v["stages"].size(), 2u);
    const auto summary = read_json(dir / "cal" / "verify" / "summary.json");
    const auto& run_stages = summary["results"]["stages"];
    ASSERT_EQ(run_stages.size(), 2u);
    EXPECT_NEAR(run_stages[0]["stress_Pa"].get<double>(), 2e6, 1e-9 * 2e6);  // stress column exact in the file
    EXPECT_NEAR(run_stages[1]["stress_Pa"].get<double>(), 4e6, 1e-9 * 4e6);
    EXPECT_NEAR(run_stages[1]["duration_s"].get<double>(), 86400.0, 2e-6 * 86400.0);  // + the 1e-6 end margin
    EXPECT_EQ(summary["results"]["time_scale"].get<double>(), 1e8);
    EXPECT_EQ(cal["runs"].size(), 1u);  // the iteration itself stays on the first stage
    EXPECT_EQ(read_json(dir / "cal" / "run_1" / "summary.json")["results"]["stages"].size(), 1u);

    // Independent call: `creepdem compare` of the verification run's history with the same lab file.
    ASSERT_EQ(run(dir, "compare cal/verify/history.csv lab2.csv --out cmp", err), 0) << err;
    const auto theirs = read_json(dir / "cmp" / "compare.json");
    const auto mine = read_json(dir / "cal" / "compare.json");
    // Same inputs through the same functions: equal to the last bit, per stage and overall.
    const double are = theirs["average_relative_error_percent"].get<double>();
    ASSERT_TRUE(std::isfinite(are));
    EXPECT_EQ(v["overall"]["dem_average_relative_error_percent"].get<double>(), are);
    EXPECT_EQ(v["overall"]["dem_max_relative_error_percent"].get<double>(),
              theirs["max_relative_error_percent"].get<double>());
    EXPECT_EQ(mine["average_relative_error_percent"].get<double>(), are);
    EXPECT_EQ(theirs["rows_outside_simulation"].get<int>(), 0);  // the run covers every laboratory row
    ASSERT_EQ(theirs["stages"].size(), 2u);
    const auto fit = read_json(dir / "fit" / "fit.json");
    for (std::size_t k = 0; k < 2; ++k) {
        EXPECT_EQ(v["stages"][k]["dem_average_relative_error_percent"].get<double>(),
                  theirs["stages"][k]["average_relative_error_percent"].get<double>()) << k;
        EXPECT_EQ(v["stages"][k]["rows_compared"], theirs["stages"][k]["rows"]) << k;
        // The fit's own per-stage error beside it is fit.json's.
        EXPECT_EQ(v["stages"][k]["fit_average_relative_error_percent"].get<double>(),
                  fit["stages"][k]["average_relative_error_percent"].get<double>()) << k;
    }
    EXPECT_EQ(v["overall"]["fit_average_relative_error_percent"].get<double>(),
              fit["average_relative_error_percent"].get<double>());
    EXPECT_TRUE(fs::exists(dir / "cal" / "compare.png"));
}

// A laboratory stage far above the specimen's strength (60 MPa; the Table 7 rock's UCS is ~20 MPa):
// the verification says plainly that the DEM specimen did not carry it, as the run's own summary
// records, and that stage does not match (one 24 h stage of ~1e4 steps, then two: under 1 s).
TEST(CalibrateCreepCli, VerificationNamesAStageTheSpecimenCannotCarry) {
    test::ScratchDir dir("calibcreepcli");
    write(dir / "creep.toml", kScenario);
    write(dir / "fit.json", kFit);
    std::string err;
    ASSERT_EQ(run(dir, "synthetic-lab --model bbm --E1 2e8 --eta1 2.9e12 --E2 1e8 --eta2 8e12 --E3 9.5e8 "
                       "--stresses 4e6,60e6 --stage-duration 86400 --interval 3600 --out lab.csv",
                  err), 0) << err;
    const int rc = run(dir, "calibrate-creep creep.toml --fit fit.json --max-iterations 1 --jobs 1 --lab lab.csv --out cal",
                       err);
    ASSERT_TRUE(rc == 0 || rc == 1) << rc << "\n" << err;
    const auto summary = read_json(dir / "cal" / "verify" / "summary.json");
    ASSERT_EQ(summary["results"]["stages"].size(), 2u);
    ASSERT_FALSE(summary["results"]["stages"][1]["held"].get<bool>());  // the premise: 60 MPa is not carried
    const auto cal = read_json(dir / "cal" / "calibration.json");
    const auto& stage2 = cal["verification"]["stages"][1];
    EXPECT_FALSE(stage2["stress_held"].get<bool>());
    EXPECT_FALSE(stage2["matches"].get<bool>());
    std::ifstream out(dir / "stdout");
    const std::string text((std::istreambuf_iterator<char>(out)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("DID NOT CARRY stage 2"), std::string::npos) << text;
    EXPECT_NE(text.find("DOES NOT MATCH"), std::string::npos) << text;
}

}  // namespace
}  // namespace creepdem
