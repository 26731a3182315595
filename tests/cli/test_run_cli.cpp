// `creepdem run` as a user runs it: outputs exist and parse, bad input exits 2 and writes nothing,
// and 1- and 2-thread runs of the same scenario give bit-identical results.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

struct Result {
    int code;
    std::string err;
};

Result run(const std::string& args, const fs::path& scratch) {
    const fs::path err = scratch / "stderr.txt";
    const std::string cmd = std::string(CREEPDEM_BINARY) + " " + args + " 2> " + err.string() + " > /dev/null";
    const int status = std::system(cmd.c_str());
    return {WEXITSTATUS(status), slurp(err)};
}

fs::path scratch_dir(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("creepdem_cli_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

/// `git rev-parse --short=12 HEAD` of the source checkout, or "unknown" where it is not one.
std::string git_head() {
    const std::string cmd = "git -C " + std::string(CREEPDEM_SOURCE_DIR) + " rev-parse --short=12 HEAD 2>/dev/null";
    std::string text;
    if (FILE* p = ::popen(cmd.c_str(), "r")) {
        char buffer[64];
        while (std::fgets(buffer, sizeof buffer, p)) text += buffer;
        if (::pclose(p) != 0) text.clear();
    }
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    return text.empty() ? "unknown" : text;
}

const std::string kExample = std::string(CREEPDEM_SOURCE_DIR) + "/examples/gravity_deposit.toml";

TEST(RunCli, GravityDepositWritesHistorySummaryAndParaViewFiles) {
    const fs::path d = scratch_dir("deposit");
    const auto r = run("run " + kExample + " --max-steps 3000 --quiet --out " + (d / "out").string(), d);
    ASSERT_EQ(r.code, 0) << r.err;
    const fs::path out = d / "out";
    const std::string history = slurp(out / "history.csv");
    EXPECT_EQ(history.rfind("step,time,timestep,kinetic_energy", 0), 0u);
    const auto summary = nlohmann::json::parse(slurp(out / "summary.json"));
    EXPECT_EQ(summary["status"], "completed");
    EXPECT_EQ(summary["particles"], 2000);
    EXPECT_EQ(summary["steps"], 3000);
    EXPECT_EQ(summary["results"]["stop_reason"], "max_steps");
    // 3,000 steps do not settle the deposit to the example's own target (stop_unbalanced_ratio): said.
    const auto& ratio = summary["results"]["unbalanced_ratio"];  // null: infinite, the grains still fall
    EXPECT_TRUE(ratio.is_null() || ratio.get<double>() > 5e-3) << ratio;
    ASSERT_EQ(summary["results"]["warnings"].size(), 1u);
    EXPECT_NE(summary["results"]["warnings"][0].get<std::string>().find("above its target stop_unbalanced_ratio = 0.005"),
              std::string::npos) << summary["results"]["warnings"];
    EXPECT_NE(r.err.find("warning: the settle stopped on max_steps"), std::string::npos) << r.err;
    EXPECT_EQ(summary["scenario"]["text"], slurp(kExample));
    // The code that made the run (cmake/build_commit.cmake), against git's own answer for the checkout.
    EXPECT_EQ(summary["creepdem_commit"].get<std::string>().substr(0, 12), git_head()) << summary["creepdem_commit"];
    EXPECT_EQ(summary["finished_utc"].get<std::string>().size(), 20u) << summary["finished_utc"];  // 2026-12-25T01:07:33Z
    for (const char* f : {"particles.pvd", "contacts.pvd", "walls.pvd", "vtk/particles_000000.vtp", "vtk/particles_000001.vtp"}) {
        EXPECT_TRUE(fs::exists(out / f)) << f;
    }
    // Nothing temporary is left behind.
    for (const auto& e : fs::recursive_directory_iterator(out)) {
        EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
    }
    fs::remove_all(d);
}

TEST(RunCli, OneAndTwoThreadsGiveBitIdenticalResults) {
    const fs::path d = scratch_dir("threads");
    for (const std::string t : {"1", "2"}) {
        const auto r = run("run " + kExample + " --max-steps 6000 --quiet --threads " + t + " --out " + (d / ("t" + t)).string(), d);
        ASSERT_EQ(r.code, 0) << r.err;
    }
    EXPECT_EQ(slurp(d / "t1/history.csv"), slurp(d / "t2/history.csv"));
    // The final VTK snapshot holds every position and velocity as raw doubles (base64).
    EXPECT_EQ(slurp(d / "t1/vtk/particles_000001.vtp"), slurp(d / "t2/vtk/particles_000001.vtp"));
    fs::remove_all(d);
}

TEST(RunCli, BadScenarioExitsTwoWithTheLocationAndWritesNothing) {
    const fs::path d = scratch_dir("bad");
    std::string text = slurp(kExample);
    text.replace(text.find("friction = 0.5"), 14, "friction = -1");
    std::ofstream(d / "bad.toml") << text;
    const auto r = run("run " + (d / "bad.toml").string() + " --out " + (d / "out").string(), d);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("bad.toml:29:12: [contacts.ball_ball] friction: expected a number >= 0, got -1"),
              std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(d / "out"));
    fs::remove_all(d);
}

// Errors that only the run can find (the genesis box, the specimen file) are located at the key
// responsible, as the parser locates its own: file:line:col: [table] key: ...
TEST(RunCli, ErrorsFoundAfterParsingNameTheFileLineAndKey) {
    const fs::path d = scratch_dir("after_parse");
    const std::string base = slurp(std::string(CREEPDEM_SOURCE_DIR) + "/examples/sweeps/ucs_tiny.toml");
    std::string tiny = base;  // a box of 2.1 mm x 2.1 mm: about 6 grains of 0.2-0.5 mm at porosity 0.16
    tiny.replace(tiny.find("width = 0.01"), 12, "width = 2.1e-3");
    tiny.replace(tiny.find("height = 0.02"), 13, "height = 2.1e-3");
    tiny.replace(tiny.find("out/specimens/tiny_10x20.csv"), 28, (d / "box.csv").string());
    std::ofstream(d / "box.toml") << tiny;
    const auto r = run("run " + (d / "box.toml").string() + " --quiet --out " + (d / "out").string(), d);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("box.toml:10:9: [specimen.genesis] width: the box holds only"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(d / "out" / "summary.json"));

    std::string missing = base;  // no [specimen.genesis] to make the missing file with
    missing.erase(missing.find("[specimen.genesis]"), missing.find("[contacts]") - missing.find("[specimen.genesis]"));
    missing.replace(missing.find("out/specimens/tiny_10x20.csv"), 28, (d / "none.csv").string());
    std::ofstream(d / "missing.toml") << missing;
    const auto m = run("run " + (d / "missing.toml").string() + " --quiet --out " + (d / "out2").string(), d);
    EXPECT_EQ(m.code, 2) << m.err;
    EXPECT_NE(m.err.find("missing.toml:8:8: [specimen] file: '"), std::string::npos) << m.err;
    // An override is named as the parser names it.
    const auto o = run("run " + (d / "box.toml").string() + " --quiet --set specimen.genesis.width=2.0e-3 --out " +
                           (d / "out3").string(), d);
    EXPECT_EQ(o.code, 2) << o.err;
    EXPECT_NE(o.err.find("--set specimen.genesis.width=2.0e-3: [specimen.genesis] width: the box holds only"),
              std::string::npos) << o.err;
    fs::remove_all(d);
}

TEST(RunCli, UnknownFlagAndMissingFileExitTwo) {
    const fs::path d = scratch_dir("flags");
    EXPECT_EQ(run("run " + kExample + " --thread 2", d).code, 2);
    const auto r = run("run /nonexistent.toml", d);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("/nonexistent.toml"), std::string::npos) << r.err;
    fs::remove_all(d);
}

TEST(RunCli, OverflowStopsTheRunWithTheReason) {
    // Gravity of 1e308 m/s^2 is a finite number that overflows the energies within steps: exit 1 and
    // a message naming the column, never "completed" with inf in the history.
    const fs::path d = scratch_dir("overflow");
    const auto r = run("run " + kExample + " --max-steps 3000 --quiet --set output.history_every=10 --set 'simulation.gravity=[0.0, -1e308]' --out " +
                           (d / "out").string(), d);
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_NE(r.err.find("the run overflowed"), std::string::npos) << r.err;
    const auto summary = nlohmann::json::parse(slurp(d / "out" / "summary.json"));
    EXPECT_EQ(summary["status"], "failed");
    fs::remove_all(d);
}

TEST(RunCli, UnitSlipIsWarnedAndMarkedSuspectAndStrictMakesItAnError) {
    // tensile_strength = 30 (MPa meant): a located warning, every bond breaks, the summary says suspect.
    const fs::path d = scratch_dir("slip");
    const std::string ucs = std::string(CREEPDEM_SOURCE_DIR) + "/examples/sweeps/ucs_tiny.toml";
    const std::string slip = " --set contacts.bond.tensile_strength=30 --set specimen.file=\\\"" + (d / "tiny.csv").string() + "\\\"";
    const auto r = run("run " + ucs + slip + " --quiet --no-pictures --out " + (d / "out").string(), d);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("warning: --set contacts.bond.tensile_strength=30: [contacts.bond] tensile_strength = 30 Pa is out of scale"),
              std::string::npos) << r.err;
    const auto summary = nlohmann::json::parse(slurp(d / "out" / "summary.json"));
    EXPECT_EQ(summary["suspect"], true);
    EXPECT_EQ(summary["input_warnings"].size(), 1u);
    bool all_broke = false;
    for (const auto& reason : summary["suspect_reasons"]) all_broke |= reason.get<std::string>().find("bonds broke") != std::string::npos;
    EXPECT_TRUE(all_broke) << summary["suspect_reasons"];
    const auto strict = run("run " + ucs + slip + " --strict --quiet --no-pictures --out " + (d / "strict").string(), d);
    EXPECT_EQ(strict.code, 2) << strict.err;
    EXPECT_NE(strict.err.find("(an error with --strict)"), std::string::npos) << strict.err;
    EXPECT_FALSE(fs::exists(d / "strict" / "summary.json"));
    fs::remove_all(d);
}

TEST(RunCli, UnknownCommandIsNamedWithTheNearestOne) {
    const fs::path d = scratch_dir("unknown");
    const auto r = run("rnu x.toml", d);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("unknown command 'rnu'; did you mean 'run'?"), std::string::npos) << r.err;
    EXPECT_NE(run("frobnicate", d).err.find("unknown command 'frobnicate'"), std::string::npos);
    fs::remove_all(d);
}

// Numeric flags say what they expected and name the flag: a negative count is refused, not wrapped
// into an unsigned value; text where a number belongs says "not an integer" / "not a finite number".
TEST(RunCli, NumericFlagsNameTheFlagAndWhatWasExpected) {
    const fs::path d = scratch_dir("flags");
    const std::string lab = (d / "lab.csv").string();
    {
        std::ofstream f(lab);
        f << "time,stress,strain\n0,1e6,0.001\n1,1e6,0.0011\n2,1e6,0.0012\n3,1e6,0.0013\n";
    }
    struct Case {
        std::string args, message;
    };
    const Case cases[] = {
        {"fit " + lab + " --stage-min-rows -3", "--stage-min-rows: expected a whole number >= 1, got -3"},
        {"fit " + lab + " --stage-min-rows 2.5", "--stage-min-rows: expected a whole number >= 1, got '2.5' (not an integer)"},
        {"run x.toml --threads abc", "--threads: expected a whole number in [1, 1024], got 'abc' (not an integer)"},
        {"run x.toml --max-steps -1", "--max-steps: expected a whole number >= 1, got -1"},
        {"run x.toml --checkpoint-every nan", "--checkpoint-every: expected a number of seconds in [0, 1e9], got 'nan' (not a finite number)"},
        {"fit " + lab + " --stage-tolerance 0.05x", "--stage-tolerance: expected a number, got '0.05x'"},
    };
    for (const Case& c : cases) {
        const auto r = run(c.args, d);
        EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    }
    fs::remove_all(d);
}

}  // namespace
