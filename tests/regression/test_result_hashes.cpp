// Result hashes, one per protocol (the determinism hash of Box2D's tests): a short run of each
// protocol on a tiny specimen, at 1 and at 2 threads, hashed over what it leaves behind —
// history.csv, cracks.csv and the "results" part of summary.json (the rest of the summary holds wall
// times and paths). The hashes of 1 and 2 threads must agree (bit-identical threads), and both must
// equal the recorded one.
//
// A recorded hash is a change detector, not a physics check: it fails when any result moves by a bit.
// A change that moves results on purpose records the new hash printed here, says so in its commit and
// shows the paper examples' figures before and after. Recorded with g++ 12 on Debian 12, x86-64
// (the build compiles with -ffp-contract=off, so the bits do not depend on FMA contraction).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "protocols/rock_scenario.hpp"
#include "io/fnv1a.hpp"
#include "io/text_file.hpp"
#include "protocols/brazilian.hpp"
#include "protocols/creep.hpp"
#include "protocols/uniaxial.hpp"
#include "run/run_scenario.hpp"
#include "scratch_dir.hpp"
#include "specimen/genesis.hpp"
#include "specimen/specimen.hpp"

namespace creepdem {
namespace {

/// FNV-1a over history.csv, cracks.csv (when written) and the dump of summary.json's "results".
std::string result_hash(const std::filesystem::path& dir) {
    std::uint64_t h = fnv1a_64(read_text_file(dir / "history.csv"));
    if (std::filesystem::exists(dir / "cracks.csv")) h = fnv1a_64(read_text_file(dir / "cracks.csv"), h);
    const auto summary = nlohmann::json::parse(read_text_file(dir / "summary.json"));
    EXPECT_EQ(summary["status"], "completed") << dir;
    return hash_hex(fnv1a_64(summary["results"].dump(), h));
}

const Specimen& tiny_specimen() {
    static const Specimen sp = test::tiny_rock_specimen();
    return sp;
}

using ProtocolRun = int (*)(const Scenario&, const Specimen&, const RecorderOptions&);

/// Runs a specimen protocol at `threads` and returns its hash.
std::string run_on_specimen(ProtocolRun protocol, const std::string& text, const std::string& tag, int threads) {
    Scenario sc = parse_scenario(text, tag + ".toml");
    sc.world.threads = threads;
    const test::ScratchDir scratch("regression");
    const auto dir = scratch / fmt::format("{}_t{}", tag, threads);
    EXPECT_EQ(protocol(sc, tiny_specimen(), RecorderOptions{dir, 10.0, false, false, false, std::nullopt, nullptr}), 0);
    return result_hash(dir);
}

void expect_recorded(const std::string& t1, const std::string& t2, const char* recorded) {
    EXPECT_EQ(t1, t2) << "1 and 2 threads gave different results";
    EXPECT_EQ(t1, recorded) << "the results moved (new hash " << t1
                            << "): if on purpose, record it here and say so in the commit";
}

/// A specimen protocol run at 1 and at 2 threads, both hashes compared with the recorded one.
void expect_recorded_on_specimen(ProtocolRun protocol, const std::string& text, const std::string& tag,
                                 const char* recorded) {
    expect_recorded(run_on_specimen(protocol, text, tag, 1), run_on_specimen(protocol, text, tag, 2), recorded);
}

// Creep contacts as in the creep examples (group radius 0.48 mm on the tiny specimen: ~70 contacts).
std::string creep_head(const std::string& name, double viscosity_divisor) {
    return test::rock_scenario_head(name, 11e6, "creep_group_radius = 0.48e-3\n") +
           test::table7_creep_table(viscosity_divisor);
}

TEST(ResultHash, Settle) {
    // 300 disks dropped into a box: linear contacts with dashpots, gravity, four walls.
    auto text = [](const std::filesystem::path& dir, int threads) {
        return fmt::format(R"(name = "settle_hash"
[simulation]
gravity = [0.0, -9.81]
threads = {}
seed = 3
[box]
width = 0.02
height = 0.04
[particles]
generator = "random"
count = 300
radius_min = 0.3e-3
radius_max = 0.6e-3
region = [0.0, 0.01, 0.02, 0.04]
[contacts.ball_ball]
model = "linear"
effective_modulus = 3.0e7
stiffness_ratio = 1.5
friction = 0.5
normal_damping_ratio = 0.3
[contacts.ball_wall]
model = "linear"
effective_modulus = 3.0e7
stiffness_ratio = 1.5
friction = 0.3
[protocol]
kind = "settle"
max_steps = 6000
[output]
dir = "{}"
history_every = 500
vtk = false
)", threads, dir.string());
    };
    const test::ScratchDir scratch("regression");
    std::string hash[2];
    for (int threads : {1, 2}) {
        const auto dir = scratch / fmt::format("settle_t{}", threads);
        RunOverrides o;
        o.progress = false;
        o.pictures = false;
        EXPECT_EQ(run_scenario(parse_scenario(text(dir, threads), "settle_hash.toml"), o), 0);
        hash[threads - 1] = result_hash(dir);
    }
    expect_recorded(hash[0], hash[1], "25cd8924f4230892");
}

TEST(ResultHash, UniaxialWithAClosedFlaw) {
    // Bonds pulled apart, a smooth-jointed flaw through the centre, to 90 % of the peak after it.
    const Specimen& sp = tiny_specimen();
    const std::string text = test::rock_scenario_head("uniaxial_hash", 30e6) +
                             "[contacts.joint]\nmodel = \"smooth_joint\"\neffective_modulus = 1.45e9\n"
                             "stiffness_ratio = 1.5\nfriction = 0.1\n"
                             "[protocol]\nkind = \"uniaxial\"\nstrain_rate = 2.0\nstop_fraction = 0.9\n"
                             "[output]\nhistory_every = 100\nvtk = false\n" +
                             fmt::format("[[flaws]]\ncentre = [{}, {}]\nlength = 0.004\nangle_deg = 45\n",
                                         0.5 * (sp.x_min + sp.x_max), 0.5 * (sp.y_min + sp.y_max));
    expect_recorded_on_specimen(run_uniaxial, text, "uniaxial", "fb9bbd15b4812b16");
}

TEST(ResultHash, CreepExplicit) {
    // Two 6 h stages (4 and 8 MPa) at a time scale of 1e7: loads, holds under the servo, creep.
    const std::string text = creep_head("creep_explicit_hash", 1e7) +
                             "[protocol]\nkind = \"creep\"\nstresses = [4e6, 8e6]\nduration = 21600.0\n"
                             "time_scale = 1e7\n[output]\nhistory_every = 500\nvtk = false\n";
    expect_recorded_on_specimen(run_creep, text, "creep_explicit", "9d38b0ee330ed27c");
}

TEST(ResultHash, CreepInPhysicalTime) {
    // One 2 h stage at 4 MPa in physical time, loose tolerances: load ramp, creep steps, FIRE solves.
    const std::string text = creep_head("creep_implicit_hash", 1.0) +
                             "[protocol]\nkind = \"creep\"\nstresses = [4e6]\nduration = 7200.0\nsolver = \"implicit\"\n"
                             "equilibrium_tolerance = 1e-4\nrate_tolerance = 0.4\n[output]\nvtk = false\n";
    expect_recorded_on_specimen(run_creep, text, "creep_implicit", "11a27519f30d6d58");
}

TEST(ResultHash, CreepInPhysicalTimeToFailure) {
    // 4 then 9 MPa for 2 h each in physical time: bonds located and broken on the 9 MPa load ramp, two
    // creep events, their cascades under the force-controlled platen, and the runaway cascade of the
    // creep failure (3.0 h). The hash above has no bond failure, so it missed a change of the cascades.
    const std::string text = creep_head("creep_implicit_failure_hash", 1.0) +
                             "[protocol]\nkind = \"creep\"\nstresses = [4e6, 9e6]\nduration = 7200.0\nsolver = \"implicit\"\n"
                             "equilibrium_tolerance = 1e-4\nrate_tolerance = 0.4\n[output]\nvtk = false\n";
    expect_recorded_on_specimen(run_creep, text, "creep_implicit_failure", "fbae96caf5dfcc9b");
}

TEST(ResultHash, UniaxialInPhysicalTime) {
    // The uniaxial test in physical time: displacement increments (friction following each solve's
    // path), creep steps of the relaxing Burgers contacts, bond failures located in strain, to 90 % of
    // the peak after it (viscosities / 10, a test of ~1,000 s; tests/protocols/test_uniaxial_physical_time.cpp).
    const std::string text = creep_head("uniaxial_implicit_hash", 10.0) +
                             "[protocol]\nkind = \"uniaxial\"\nstop_fraction = 0.9\nstrain_rate = 1e-5\nsolver = \"implicit\"\n"
                             "strain_increment = 1e-4\n[output]\nvtk = false\n";
    expect_recorded_on_specimen(run_uniaxial, text, "uniaxial_implicit", "001414582c8cce0f");
}

TEST(ResultHash, TriaxialAtAConfiningStress) {
    // Side walls under the servo at 2 MPa: consolidation, then loading to 0.6 % strain.
    const std::string text = test::rock_scenario_head("triaxial_hash", 30e6) +
                             "[protocol]\nkind = \"uniaxial\"\nstrain_rate = 2.0\nmax_strain = 0.006\nconfining_stress = 2e6\n"
                             "[output]\nhistory_every = 100\nvtk = false\n";
    expect_recorded_on_specimen(run_uniaxial, text, "triaxial", "3c7291f74b3c7a9f");
}

TEST(ResultHash, Brazilian) {
    // The tiny specimen trimmed to a 10 mm disc, split between two platens with friction.
    std::string text = test::rock_scenario_head("brazilian_hash", 30e6) +
                       "[protocol]\nkind = \"brazilian\"\nstrain_rate = 2.0\n[output]\nhistory_every = 100\nvtk = false\n";
    text.replace(text.find("friction = 0.0"), 14, "friction = 0.5");  // the platens' (ball_wall) friction
    expect_recorded_on_specimen(run_brazilian, text, "brazilian", "833101ea70768adc");
}

TEST(ResultHash, ConfinedCreepInPhysicalTime) {
    // One 2 h stage at 6 MPa under 1 MPa of confinement, in physical time: the side walls are held by
    // forces inside every equilibrium solve.
    const std::string text = creep_head("confined_creep_hash", 1.0) +
                             "[protocol]\nkind = \"creep\"\nstresses = [6e6]\nduration = 7200.0\nsolver = \"implicit\"\n"
                             "confining_stress = 1e6\nequilibrium_tolerance = 1e-4\nrate_tolerance = 0.4\n[output]\nvtk = false\n";
    expect_recorded_on_specimen(run_creep, text, "confined_creep", "6c527563bd6177b9");
}

TEST(ResultHash, PaperSpecimenGenesis) {
    // The 10,282-grain specimen every paper example shares (their [specimen.genesis]), made at 1 and
    // 2 threads and hashed over its saved CSV (the particles_fnv1a of its JSON). Every figure recorded
    // for the paper examples was made on this packing; the tiny specimen above misses a change that
    // moves a borderline contact of it (contact views on sqrt instead of hypot did, unnoticed, on
    // 2026-12-18). ~8 s per run.
    const Scenario sc = read_scenario(std::string(CREEPDEM_SOURCE_DIR) + "/examples/paper/creep_physical_time.toml");
    ASSERT_TRUE(sc.specimen && sc.specimen->genesis);
    const test::ScratchDir scratch("regression_genesis");
    std::string hash[2];
    for (int threads : {1, 2}) {
        const Specimen sp = make_specimen(*sc.specimen->genesis, threads);
        const auto csv = scratch / fmt::format("paper_t{}.csv", threads);
        save_specimen(sp, csv);
        hash[threads - 1] = hash_hex(fnv1a_64(read_text_file(csv)));
    }
    expect_recorded(hash[0], hash[1], "4dcb6dace6f28ec7");
}

}  // namespace
}  // namespace creepdem
