// `creepdem sweep` as a user runs it (docs/sweeps.md): the example sweep (the tiny UCS specimen over
// bond strength and seed, here 4 points) gives the same sweep.csv with --jobs 1 and over three MPI ranks
// (two points at a time, finishing in another order); --jobs 2 is run by the interrupted sweep below; a point whose input is refused is recorded with its reason; an interrupted sweep, run
// again, reads its completed points back and finishes only the missing one, from its checkpoint.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/creepdem_child.hpp"
#include "scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;
using creepdem::test::run_child;
using creepdem::test::slurp;

const fs::path kExamples = fs::path(CREEPDEM_SOURCE_DIR) / "examples" / "sweeps";

// mpirun as CI runs it: as root (containers), with more ranks than cores.
void allow_mpirun_here() {
    ::setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
    ::setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
    ::setenv("OMPI_MCA_rmaps_base_oversubscribe", "1", 1);
}

// DIR/sweep.toml: the tiny UCS example on seeds 1-3, one result.
void write_three_seed_sweep(const fs::path& d) {
    fs::copy_file(kExamples / "ucs_tiny.toml", d / "ucs_tiny.toml");
    std::ofstream(d / "sweep.toml") << "base = \"ucs_tiny.toml\"\nseeds = [1, 2, 3]\nresults = [\"ucs_Pa\"]\n";
}

std::size_t rows_with(const std::string& csv, const std::string& word) {
    std::size_t n = 0;
    for (std::size_t at = 0; (at = csv.find(word, at)) != std::string::npos; at += word.size()) ++n;
    return n;
}

TEST(SweepCli, OneJobAndThreeMpiRanksGiveTheSameTable) {
    // The example sweep (examples/sweeps/bond_strength_seeds.toml) on two seeds instead of three: 4 points.
    const creepdem::test::ScratchDir scratch("sweep");
    const fs::path d = scratch.path();
    fs::copy_file(kExamples / "ucs_tiny.toml", d / "ucs_tiny.toml");
    std::string example = slurp(kExamples / "bond_strength_seeds.toml");
    example.replace(example.find("seeds = [1, 2, 3]"), 17, "seeds = [1, 2]");
    std::ofstream(d / "sweep.toml") << example;
    const std::string sweep = "sweep.toml";
    const auto one = run_child({"sweep", sweep, "--out", "jobs1", "--jobs", "1"}, d);
    ASSERT_EQ(one.code, 0) << one.err;
    const std::string table = slurp(d / "jobs1" / "sweep.csv");
    EXPECT_EQ(table.substr(0, table.find('\n')),
              "point,contacts.bond.tensile_strength,seed,status,ucs_Pa,young_modulus_Pa,poisson_ratio,cracks_tension,"
              "cracks_shear,reason");
    EXPECT_EQ(rows_with(table, ",completed,"), 4u) << table;
    EXPECT_TRUE(fs::exists(d / "jobs1" / "sweep.png"));
    EXPECT_EQ(std::distance(fs::directory_iterator(d / "jobs1" / "specimens"), fs::directory_iterator{}), 4)
        << "one specimen (CSV and JSON) per seed, shared by the two bond strengths";
    // Each point's run is a creepdem run with the point's overrides: check one against its own summary.
    const auto summary = nlohmann::json::parse(slurp(d / "jobs1" / "point_0003" / "summary.json"));
    const auto overrides = summary["overrides"].get<std::vector<std::string>>();
    EXPECT_EQ(overrides[0], "contacts.bond.tensile_strength=30000000.0");
    EXPECT_EQ(overrides[1], "simulation.seed=1");

    allow_mpirun_here();
    const auto mpi = run_child({"--oversubscribe", "-np", "3", CREEPDEM_BINARY, "sweep", sweep, "--out", "mpi"}, d, 0, 0.0, "mpirun");
    if (mpi.code == 98 || mpi.err.find("built without MPI") != std::string::npos) GTEST_SKIP() << "no MPI: " << mpi.err;
    ASSERT_EQ(mpi.code, 0) << mpi.err;
    EXPECT_NE(mpi.err.find("on 2 ranks"), std::string::npos) << mpi.err;
    EXPECT_EQ(slurp(d / "mpi" / "sweep.csv"), table);
}

TEST(SweepCli, InterruptedSweepFinishesOnlyTheMissingPoints) {
    const creepdem::test::ScratchDir scratch("sweep");
    const fs::path d = scratch.path();
    fs::copy_file(kExamples / "ucs_tiny.toml", d / "ucs_tiny.toml");
    std::ofstream(d / "sweep.toml") << "base = \"ucs_tiny.toml\"\nseeds = [1, 2]\nresults = [\"ucs_Pa\"]\n"
                                       "[list]\n\"contacts.bond.tensile_strength\" = [30e6, -1.0]\n";
    // Stopped once point 1 has completed: point 2 is interrupted (it keeps its checkpoint).
    const fs::path first = d / "out" / "point_0001" / "summary.json";
    const auto stopped = run_child({"sweep", "sweep.toml", "--out", "out"}, d, SIGINT, 0.0, CREEPDEM_BINARY,
                                   [&] { return fs::exists(first); });
    ASSERT_EQ(stopped.code, 130) << stopped.err;
    const std::string partial = slurp(d / "out" / "sweep.csv");
    EXPECT_NE(partial.find("\n1,30000000.0,1,completed,"), std::string::npos) << partial;
    EXPECT_NE(partial.find("\n2,30000000.0,2,"), std::string::npos) << partial;
    EXPECT_EQ(rows_with(partial, ",failed,"), 2u) << "the refused points are recorded as failed: " << partial;
    // A point refused by the scenario's checks names the key and the override.
    EXPECT_NE(partial.find("--set contacts.bond.tensile_strength=-1.0"), std::string::npos) << partial;
    const std::string point1 = slurp(first);

    const auto again = run_child({"sweep", "sweep.toml", "--out", "out", "--jobs", "2"}, d);
    ASSERT_EQ(again.code, 0) << again.err;
    EXPECT_NE(again.err.find("1 done before, 1 to run"), std::string::npos) << again.err;
    EXPECT_EQ(slurp(first), point1) << "the completed point was not run again";
    const std::string table = slurp(d / "out" / "sweep.csv");
    EXPECT_EQ(rows_with(table, ",completed,"), 2u) << table;
    EXPECT_FALSE(fs::exists(d / "out" / "point_0002" / "checkpoint.bin"));
    if (partial.find("\n2,30000000.0,2,interrupted,") != std::string::npos) {
        EXPECT_NE(slurp(d / "out" / "point_0002" / "log.txt").find("interrupted"), std::string::npos)
            << "point 2 went on from its checkpoint";
    }
}

TEST(SweepCli, TheTableIsWrittenAfterEveryPoint) {
    // One point at a time, stopped as soon as sweep.csv exists: it is written once point 1 has finished,
    // so the sweep stops in point 2 and point 3 never runs. Before, the table was written only at the
    // sweep's end, so no signal came and all three points ran.
    const creepdem::test::ScratchDir scratch("sweep");
    const fs::path d = scratch.path();
    write_three_seed_sweep(d);
    const fs::path table = d / "out" / "sweep.csv";
    const auto stopped = run_child({"sweep", "sweep.toml", "--out", "out", "--jobs", "1"}, d, SIGINT, 0.0, CREEPDEM_BINARY,
                                   [&] { return fs::exists(table); });
    ASSERT_EQ(stopped.code, 130) << stopped.err;
    const std::string final_table = slurp(table);
    EXPECT_NE(final_table.find("\n1,1,completed,"), std::string::npos) << final_table;
    EXPECT_NE(final_table.find("\n3,3,not_run,"), std::string::npos) << final_table;
}

TEST(SweepCli, AnMpiSweepWritesTheTableAfterEveryPoint) {
    // One running rank, three points one after the other: the first sweep.csv appears when point 1 has
    // finished, with point 2 under way and point 3 not started. Before, rank 0 wrote the table only at
    // the sweep's end, so its first version was the whole table.
    const creepdem::test::ScratchDir scratch("sweep");
    const fs::path d = scratch.path();
    write_three_seed_sweep(d);
    const fs::path table = d / "out" / "sweep.csv";
    std::string first_table;
    allow_mpirun_here();
    // The watch never asks for the signal: it keeps the table's first version while the sweep runs on.
    const auto mpi = run_child({"--oversubscribe", "-np", "2", CREEPDEM_BINARY, "sweep", "sweep.toml", "--out", "out"}, d,
                               SIGINT, 0.0, "mpirun", [&] {
                                   if (first_table.empty() && fs::exists(table)) first_table = slurp(table);
                                   return false;
                               });
    if (mpi.code == 98 || mpi.err.find("built without MPI") != std::string::npos) GTEST_SKIP() << "no MPI: " << mpi.err;
    ASSERT_EQ(mpi.code, 0) << mpi.err;
    EXPECT_NE(first_table.find("\n1,1,completed,"), std::string::npos) << first_table;
    EXPECT_NE(first_table.find("\n2,2,running,"), std::string::npos) << first_table;
    EXPECT_NE(first_table.find("\n3,3,not_run,"), std::string::npos) << first_table;
    EXPECT_EQ(rows_with(slurp(table), ",completed,"), 3u) << slurp(table);
}

}  // namespace
