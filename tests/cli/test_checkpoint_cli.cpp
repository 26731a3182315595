// Checkpoints as a user meets them (docs/checkpoints.md): a run stopped by SIGINT at a random moment,
// or killed by SIGKILL after periodic checkpoints, and then `creepdem resume`d, leaves history.csv,
// cracks.csv and the summary's results byte-identical to those of the same run uninterrupted -- for
// the uniaxial test with both solvers and both creep solvers. A checkpoint that is truncated, corrupt, of another format
// or build, or whose scenario does not match, is refused with exit 2 and a message that says which.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <vector>


#include <nlohmann/json.hpp>

#include "creepdem_child.hpp"
#include "protocols/rock_scenario.hpp"
#include "scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;

using creepdem::test::slurp;
using Exit = creepdem::test::ChildExit;

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

Exit creepdem(const std::vector<std::string>& args, const fs::path& dir, int signal = 0, double delay_s = 0.0) {
    return creepdem::test::run_child(args, dir, signal, delay_s);
}

// The tiny bonded specimen (10 mm x 20 mm, ~400 grains) with Table 7's contacts; `extra` goes into [contacts].
std::string head(const std::string& name, const std::string& extra) {
    return "name = \"" + name + R"("
[simulation]
timestep = "auto"
threads = 1
seed = 5
[specimen]
file = "tiny.csv"
[specimen.genesis]
width = 0.01
height = 0.02
effective_modulus = 1.45e9
stiffness_ratio = 1.5
[contacts]
bond_gap_tolerance = 1e-6
)" + extra + creepdem::test::table7_contact_tables(11e6);
}

std::string creep_table(double viscosity_divisor) { return creepdem::test::table7_creep_table(viscosity_divisor); }

std::string uniaxial() {
    return head("ucs_tiny", "") + "[protocol]\nkind = \"uniaxial\"\nstrain_rate = 2.0\nstop_fraction = 0.9\n"
                                  "[output]\nhistory_every = 100\n";
}

std::string creep_explicit() {
    return head("creep_explicit_tiny", "creep_group_radius = 0.48e-3\n") + creep_table(1e7) +
           "[protocol]\nkind = \"creep\"\nstresses = [4e6, 8e6]\nduration = 21600.0\ntime_scale = 1e7\n"
           "[output]\nhistory_every = 500\n";
}

std::string creep_physical_time() {
    return head("creep_physical_tiny", "creep_group_radius = 0.48e-3\n") + creep_table(1.0) +
           "[protocol]\nkind = \"creep\"\nstresses = [4e6, 6e6, 8e6]\nduration = 7200.0\nsolver = \"implicit\"\n"
           "equilibrium_tolerance = 1e-4\nrate_tolerance = 0.4\n";
}

// The uniaxial test in physical time (stages/physical_time_strain_ramp.cpp) at a laboratory-like rate:
// ~180 loading steps with creep between them, bond failures located in time, a cascade at the end.
std::string uniaxial_physical_time() {
    return head("ucs_physical_tiny", "creep_group_radius = 0.48e-3\n") + creep_table(1.0) +
           "[protocol]\nkind = \"uniaxial\"\nstop_fraction = 0.9\nstrain_rate = 1e-5\nsolver = \"implicit\"\n"
           "strain_increment = 1e-4\nequilibrium_tolerance = 1e-4\n[output]\nhistory_every = 1\n";
}

// What must not move: the history, the crack log and the summary's results.
void expect_same_results(const fs::path& a, const fs::path& b) {
    EXPECT_TRUE(slurp(a / "history.csv") == slurp(b / "history.csv")) << "history.csv differs";
    EXPECT_TRUE(slurp(a / "cracks.csv") == slurp(b / "cracks.csv")) << "cracks.csv differs";
    const auto sa = nlohmann::json::parse(slurp(a / "summary.json")), sb = nlohmann::json::parse(slurp(b / "summary.json"));
    EXPECT_EQ(sb["status"], "completed");
    EXPECT_TRUE(sa["results"] == sb["results"]) << "the summary's results differ";
    EXPECT_EQ(sa["steps"], sb["steps"]);
    EXPECT_FALSE(fs::exists(b / "checkpoint.bin")) << "a completed run keeps no checkpoint";
    // The same VTK frames ([output] vtk_frames at even fractions of the progress): the series lists
    // the same files at the same times.
    if (!fs::exists(a / "particles.pvd")) return;  // [output] vtk = false
    const std::string frames = slurp(a / "particles.pvd");
    std::size_t n = 0;
    for (std::size_t at = frames.find("<DataSet"); at != std::string::npos; at = frames.find("<DataSet", at + 1)) ++n;
    EXPECT_GT(n, 2u) << "frames between the first and the last: " << frames;
    EXPECT_TRUE(frames == slurp(b / "particles.pvd")) << "the VTK series differ";
}

double random_fraction(double lo, double hi) {
    static std::mt19937 rng(std::random_device{}());
    return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// The reference run, then one stopped by SIGINT and resumed (at two threads), then one killed by
// SIGKILL after periodic checkpoints and resumed.
void interrupt_and_resume(const std::string& scenario, const std::string& tag) {
    const creepdem::test::ScratchDir scratch("checkpoint");
    const fs::path d = scratch.path();
    write(d / "scenario.toml", scenario);
    const Exit reference = creepdem({"run", "scenario.toml", "--out", "reference", "--quiet", "--no-pictures"}, d);
    ASSERT_EQ(reference.code, 0) << reference.err;
    // The reference's time includes the specimen's genesis (~0.5 s), which the later runs read from
    // tiny.csv instead: signals at up to 0.55 t land inside their runs.
    const double t = reference.seconds;

    const double at = random_fraction(0.15, 0.5) * t;
    const Exit stopped = creepdem({"run", "scenario.toml", "--out", "stopped", "--quiet", "--no-pictures"}, d, SIGINT, at);
    ASSERT_EQ(stopped.code, 130) << tag << ": SIGINT after " << at << " s of a " << t << " s run: " << stopped.err;
    const auto summary = nlohmann::json::parse(slurp(d / "stopped" / "summary.json"));
    EXPECT_EQ(summary["status"], "interrupted");
    EXPECT_NE(summary["message"].get<std::string>().find("creepdem resume"), std::string::npos);
    EXPECT_TRUE(fs::exists(d / "stopped" / "history.csv"));
    EXPECT_TRUE(fs::exists(d / "stopped" / "checkpoint.bin"));
    const Exit resumed = creepdem({"resume", "stopped", "--quiet", "--threads", "2"}, d);
    ASSERT_EQ(resumed.code, 0) << resumed.err;
    {
        SCOPED_TRACE(tag + ": resumed after SIGINT at " + std::to_string(at) + " s");
        expect_same_results(d / "reference", d / "stopped");
    }

    const double kill_at = random_fraction(0.3, 0.55) * t;
    const Exit killed = creepdem({"run", "scenario.toml", "--out", "killed", "--quiet", "--no-pictures",
                                  "--checkpoint-every", "0.02"}, d, SIGKILL, kill_at);
    ASSERT_EQ(killed.code, 128 + SIGKILL);
    ASSERT_TRUE(fs::exists(d / "killed" / "checkpoint.bin")) << tag << ": no periodic checkpoint after " << kill_at << " s";
    const Exit resumed_kill = creepdem({"resume", "killed", "--quiet"}, d);
    ASSERT_EQ(resumed_kill.code, 0) << resumed_kill.err;
    SCOPED_TRACE(tag + ": resumed after SIGKILL at " + std::to_string(kill_at) + " s");
    expect_same_results(d / "reference", d / "killed");
}

TEST(Checkpoints, UniaxialInterruptedAndResumedGivesTheSameResults) { interrupt_and_resume(uniaxial(), "uniaxial"); }

TEST(Checkpoints, ExplicitCreepInterruptedAndResumedGivesTheSameResults) {
    interrupt_and_resume(creep_explicit(), "explicit creep");
}

TEST(Checkpoints, PhysicalTimeCreepInterruptedAndResumedGivesTheSameResults) {
    interrupt_and_resume(creep_physical_time(), "physical-time creep");
}

TEST(Checkpoints, PhysicalTimeUniaxialInterruptedAndResumedGivesTheSameResults) {
    interrupt_and_resume(uniaxial_physical_time(), "physical-time uniaxial");
}

// A checkpoint to spoil: the uniaxial run stopped at once (on the specimen made first: a signal in the
// genesis would stop it with nothing saved).
fs::path stopped_run(const fs::path& d) {
    write(d / "scenario.toml", uniaxial());
    const Exit made = creepdem({"run", "scenario.toml", "--out", "first", "--quiet", "--no-pictures", "--max-steps", "1"}, d);
    EXPECT_EQ(made.code, 0) << made.err;
    const Exit e = creepdem({"run", "scenario.toml", "--out", "run", "--quiet", "--no-pictures"}, d, SIGINT, 0.3);
    EXPECT_EQ(e.code, 130) << e.err;
    return d / "run";
}

Exit resume_spoiled(const fs::path& d, const fs::path& run, const std::string& name, const std::function<void(std::string&)>& spoil) {
    const fs::path copy = d / name;
    fs::create_directories(copy);
    std::string bytes = slurp(run / "checkpoint.bin");
    spoil(bytes);
    write(copy / "checkpoint.bin", bytes);
    return creepdem({"resume", name, "--quiet"}, d);
}

TEST(Checkpoints, SpoiltCheckpointsAreRefusedSayingWhy) {
    const creepdem::test::ScratchDir scratch("checkpoint");
    const fs::path d = scratch.path();
    const fs::path run = stopped_run(d);
    ASSERT_TRUE(fs::exists(run / "checkpoint.bin"));
    struct Case {
        const char* name;
        std::function<void(std::string&)> spoil;
        const char* says;
    };
    const std::vector<Case> cases = {
        {"truncated", [](std::string& b) { b.resize(b.size() * 2 / 3); }, "truncated"},
        {"corrupt", [](std::string& b) { b[b.size() / 2] ^= 0x5a; }, "corrupt"},
        {"not_a_checkpoint", [](std::string& b) { b = "step,time\n1,0\n"; }, "not a creepdem checkpoint"},
        {"other_format", [](std::string& b) { b[16] = 9; }, "format version 9"},
        {"other_build", [](std::string& b) { b[20] ^= 1; }, "another build"},
        {"other_scenario", [](std::string& b) { b[28] ^= 1; }, "scenario"},
    };
    for (const Case& c : cases) {
        const Exit e = resume_spoiled(d, run, c.name, c.spoil);
        EXPECT_EQ(e.code, 2) << c.name << ": " << e.err;
        EXPECT_NE(e.err.find(c.says), std::string::npos) << c.name << ": " << e.err;
        EXPECT_NE(e.err.find("checkpoint.bin"), std::string::npos) << c.name << ": the message names the file: " << e.err;
    }
    const Exit none = creepdem({"resume", "nowhere", "--quiet"}, d);
    EXPECT_EQ(none.code, 2);
    EXPECT_NE(none.err.find("no checkpoint"), std::string::npos) << none.err;
}

}  // namespace

namespace {

TEST(Checkpoints, AGenesisStopsOnSigintAndSavesNoSpecimen) {
    // A 30 mm x 60 mm specimen (~3,700 grains: seconds of genesis), signalled as soon as its genesis
    // begins. Before the genesis looked for signals it ran to the end, saved the specimen and only then
    // stopped the test at step 0.
    const creepdem::test::ScratchDir scratch("checkpoint");
    const fs::path d = scratch.path();
    std::string text = uniaxial();
    text.replace(text.find("width = 0.01\nheight = 0.02"), 26, "width = 0.03\nheight = 0.06");
    write(d / "big.toml", text);
    const auto genesis_began = [&] { return slurp(d / "stderr.txt").find("specimen: genesis of") != std::string::npos; };
    const Exit e = creepdem::test::run_child({"run", "big.toml", "--out", "out"}, d, SIGINT, 0.0, CREEPDEM_BINARY,
                                            genesis_began);
    ASSERT_EQ(e.code, 130) << e.err;
    EXPECT_NE(e.err.find("interrupted: during the specimen's genesis; no specimen was saved"), std::string::npos) << e.err;
    EXPECT_FALSE(fs::exists(d / "tiny.csv"));  // the scenario's specimen file
    EXPECT_FALSE(fs::exists(d / "out" / "summary.json"));
    EXPECT_FALSE(fs::exists(d / "out" / "checkpoint.bin"));
}

TEST(Checkpoints, SettleStopsOnSigintWithItsOutputs) {
    // Loose disks keep no checkpoint, but a signal still stops the run with complete outputs.
    const creepdem::test::ScratchDir scratch("checkpoint");
    const fs::path d = scratch.path();
    const std::string example = std::string(CREEPDEM_SOURCE_DIR) + "/examples/gravity_deposit.toml";
    const Exit e = creepdem({"run", example, "--out", "settle", "--quiet"}, d, SIGINT, 1.0);
    ASSERT_EQ(e.code, 130) << e.err;
    const auto summary = nlohmann::json::parse(slurp(d / "settle" / "summary.json"));
    EXPECT_EQ(summary["status"], "interrupted");
    EXPECT_GT(summary["steps"].get<int>(), 0);
    EXPECT_FALSE(fs::exists(d / "settle" / "checkpoint.bin"));
    EXPECT_NE(slurp(d / "settle" / "history.csv").find('\n'), std::string::npos);
}

}  // namespace

namespace {

TEST(Checkpoints, BranchStartsFromTheStateAFinishedTestLeft) {
    // A creep stage at 4 MPa in physical time leaves final_state.bin; a uniaxial test branched from it
    // starts loaded at 4 MPa, with the source's broken bonds and creep and a crack log of its own.
    const creepdem::test::ScratchDir scratch("checkpoint");
    const fs::path d = scratch.path();
    const std::string material = head("source", "creep_group_radius = 0.48e-3\n") + creep_table(1.0);
    write(d / "source.toml", material + "[protocol]\nkind = \"creep\"\nstresses = [4e6]\nduration = 7200.0\n"
                                        "solver = \"implicit\"\nequilibrium_tolerance = 1e-4\nrate_tolerance = 0.4\n"
                                        "[output]\nfinal_state = true\n");
    const Exit source = creepdem({"run", "source.toml", "--out", "source", "--quiet", "--no-pictures"}, d);
    ASSERT_EQ(source.code, 0) << source.err;
    ASSERT_TRUE(fs::exists(d / "source" / "final_state.bin"));

    std::string branch = material;
    const auto at = branch.find("file = \"tiny.csv\"");
    branch.replace(at, branch.find("[contacts]") - at, "state = \"source/final_state.bin\"\n");
    write(d / "branch.toml", branch + "[protocol]\nkind = \"uniaxial\"\nstrain_rate = 2.0\nmax_strain = 0.004\n"
                                      "[output]\nhistory_every = 100\n");
    const Exit ucs = creepdem({"run", "branch.toml", "--out", "branch", "--quiet", "--no-pictures"}, d);
    ASSERT_EQ(ucs.code, 0) << ucs.err;
    const std::string history = slurp(d / "branch" / "history.csv");
    const std::string header = history.substr(0, history.find('\n'));
    std::size_t column = 0;
    for (std::size_t p = 0; p < header.find("axial_stress"); ++p) column += header[p] == ',';
    std::string first = history.substr(history.find('\n') + 1);
    first = first.substr(0, first.find('\n'));
    std::size_t p = 0;
    for (std::size_t c = 0; c < column; ++c) p = first.find(',', p) + 1;
    const double stress = std::stod(first.substr(p));
    EXPECT_NEAR(stress, 4e6, 0.05 * 4e6) << "the branch starts under the source's last load";
    EXPECT_EQ(first.substr(0, 2), "0,") << "its clock starts at step 0";
    const auto summary = nlohmann::json::parse(slurp(d / "branch" / "summary.json"));
    const auto source_summary = nlohmann::json::parse(slurp(d / "source" / "summary.json"));
    EXPECT_EQ(summary["results"]["creep_contacts"], source_summary["results"]["creep_contacts"]);

    // Another material cannot continue this state.
    std::string other = branch;
    other.replace(other.find("tensile_strength = 30e6"), 23, "tensile_strength = 20e6");
    write(d / "other.toml", other + "[protocol]\nkind = \"uniaxial\"\n");
    const Exit refused = creepdem({"run", "other.toml", "--out", "other", "--quiet"}, d);
    EXPECT_EQ(refused.code, 2);
    EXPECT_NE(refused.err.find("the [contacts] tables differ"), std::string::npos) << refused.err;
}

}  // namespace

namespace {

// A physical-time creep test of the tiny specimen at `ratios` of its strength (measured at 2 /s), loose
// tolerances.
std::string creep_at_ratios(const std::string& name, const std::string& ratios, const std::string& duration) {
    return head(name, "creep_group_radius = 0.48e-3\n") + creep_table(1.0) + "[protocol]\nkind = \"creep\"\nstress_ratios = " +
           ratios + "\nduration = \"" + duration + "\"\nstrength_strain_rate = 2.0\nsolver = \"implicit\"\n" +
           "equilibrium_tolerance = 1e-4\nrate_tolerance = 0.4\n[output]\nvtk = false\n";
}

// [protocol] stress_ratios: the strength test runs first on the same specimen (into DIR/strength), and
// every stage holds its ratio times the peak stress it measured; with [protocol] strength given, no
// strength test runs and the ratios are of that value.
TEST(StrengthFirst, CreepStagesHoldTheirRatiosOfTheMeasuredStrength) {
    const creepdem::test::ScratchDir scratch("strength_first");
    const fs::path d = scratch.path();
    write(d / "ratio.toml", creep_at_ratios("creep_ratio_tiny", "[0.5, 0.625]", "1 h"));
    const Exit measured = creepdem({"run", "ratio.toml", "--out", "measured", "--quiet", "--no-pictures"}, d);
    ASSERT_EQ(measured.code, 0) << measured.err;
    const auto strength = nlohmann::json::parse(slurp(d / "measured" / "strength" / "summary.json"));
    ASSERT_EQ(strength["status"], "completed");
    const double ucs = strength["results"]["ucs_Pa"].get<double>();
    ASSERT_GT(ucs, 1e6);
    const auto creep = nlohmann::json::parse(slurp(d / "measured" / "summary.json"))["results"];
    EXPECT_EQ(creep["strength"]["ucs_Pa"].get<double>(), ucs);
    ASSERT_EQ(creep["stages"].size(), 2u);
    // 0.5 and 0.625 are exact in binary: the products are exact too.
    EXPECT_EQ(creep["stages"][0]["stress_Pa"].get<double>(), 0.5 * ucs);
    EXPECT_EQ(creep["stages"][1]["stress_Pa"].get<double>(), 0.625 * ucs);
    EXPECT_EQ(creep["stages"][1]["stress_ratio"].get<double>(), 0.625);

    const Exit given = creepdem({"run", "ratio.toml", "--out", "given", "--quiet", "--no-pictures", "--set",
                                 "protocol.strength=8e6"}, d);
    ASSERT_EQ(given.code, 0) << given.err;
    EXPECT_FALSE(fs::exists(d / "given" / "strength"));
    const auto g = nlohmann::json::parse(slurp(d / "given" / "summary.json"))["results"];
    EXPECT_EQ(g["stages"][0]["stress_Pa"].get<double>(), 4e6);
    EXPECT_TRUE(g["strength"]["given"].get<bool>());
}

// Interrupted once its strength test has completed, the creep test resumes at the strength it measured:
// the strength test is read back (its summary keeps its bytes: a second run would rewrite its wall
// times) and the creep results equal those of the run left alone.
TEST(StrengthFirst, AnInterruptedCreepTestResumesWithTheStrengthItMeasured) {
    const creepdem::test::ScratchDir scratch("strength_resume");
    const fs::path d = scratch.path();
    write(d / "ratio.toml", creep_at_ratios("creep_ratio_resume", "[0.5, 0.625, 0.75]", "6 h"));
    const Exit reference = creepdem({"run", "ratio.toml", "--out", "reference", "--quiet", "--no-pictures"}, d);
    ASSERT_EQ(reference.code, 0) << reference.err;
    const fs::path strength = d / "stopped" / "strength" / "summary.json";
    const Exit stopped = creepdem::test::run_child({"run", "ratio.toml", "--out", "stopped", "--quiet", "--no-pictures"}, d,
                                                   SIGINT, 0.0, CREEPDEM_BINARY, [&] { return fs::exists(strength); });
    ASSERT_EQ(stopped.code, 130) << "the creep part ended before the signal: " << stopped.err;
    ASSERT_TRUE(fs::exists(d / "stopped" / "checkpoint.bin"));
    const std::string measured = slurp(strength);
    const Exit resumed = creepdem({"resume", "stopped", "--quiet"}, d);
    ASSERT_EQ(resumed.code, 0) << resumed.err;
    EXPECT_EQ(slurp(strength), measured) << "the strength test ran again";
    expect_same_results(d / "reference", d / "stopped");
}

}  // namespace
