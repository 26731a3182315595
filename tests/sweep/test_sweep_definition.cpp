// Sweep files (docs/sweeps.md): the points of a grid, a list, a random and a Latin-hypercube sample
// and seeds; bad sweep files are refused with the file, line and key.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "scratch_dir.hpp"
#include "sweep/sweep_definition.hpp"
#include "sweep/sweep_runner.hpp"

namespace creepdem {
namespace {

// A sweep file beside an (empty) base scenario: the definition only checks that the base exists.
SweepDef sweep_of(const test::ScratchDir& dir, const std::string& body) {
    std::ofstream(dir.path() / "base.toml") << "# base\n";
    return parse_sweep("base = \"base.toml\"\n" + body, dir.path() / "sweep.toml");
}

std::string error_of(const test::ScratchDir& dir, const std::string& body) {
    try {
        sweep_of(dir, body);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(SweepDefinition, GridTimesSeedsInOrder) {
    const test::ScratchDir dir("sweep");
    const SweepDef d = sweep_of(dir, "seeds = [4, 5]\nresults = [\"ucs_Pa\"]\n[grid]\n\"b.x\" = [1.0, 2.5]\n\"a.y\" = [\"p\", \"q\", \"r\"]\n");
    EXPECT_EQ(d.base, dir.path() / "base.toml");
    ASSERT_EQ(d.parameters, (std::vector<std::string>{"a.y", "b.x"}));  // alphabetical
    ASSERT_EQ(d.points.size(), 12u);                                     // 3 x 2 x 2 seeds
    EXPECT_EQ(d.points[0].overrides(d.parameters), (std::vector<std::string>{"a.y=\"p\"", "b.x=1.0", "simulation.seed=4"}));
    EXPECT_EQ(d.points[1].overrides(d.parameters).back(), "simulation.seed=5");
    EXPECT_EQ(d.points[2].values, (std::vector<std::string>{"\"p\"", "2.5"}));
    EXPECT_EQ(d.points[11].values, (std::vector<std::string>{"\"r\"", "2.5"}));
    for (std::size_t k = 0; k < d.points.size(); ++k) EXPECT_EQ(d.points[k].index, k + 1);
    EXPECT_EQ(d.results, std::vector<std::string>{"ucs_Pa"});
}

TEST(SweepDefinition, ListTakesTheListsTogether) {
    const test::ScratchDir dir("sweep");
    const SweepDef d = sweep_of(dir, "[list]\n\"p.a\" = [1, 2, 3]\n\"p.b\" = [10.0, 20.0, 3e7]\n");
    ASSERT_EQ(d.points.size(), 3u);
    EXPECT_EQ(d.points[2].values, (std::vector<std::string>{"3", "30000000.0"}));  // integers stay integers, floats floats
    EXPECT_FALSE(d.points[0].seed);
}

TEST(SweepDefinition, LatinHypercubeHasOnePointInEveryStratum) {
    const test::ScratchDir dir("sweep");
    const int n = 20;
    const SweepDef d = sweep_of(dir, "[sample]\nmethod = \"latin_hypercube\"\ncount = 20\nseed = 3\n[sample.bounds]\n"
                                     "\"p.a\" = [1.0, 3.0]\n\"p.b\" = [-1.0, 0.0]\n");
    ASSERT_EQ(d.points.size(), static_cast<std::size_t>(n));
    for (std::size_t k = 0; k < 2; ++k) {
        const double lo = k == 0 ? 1.0 : -1.0, hi = k == 0 ? 3.0 : 0.0;
        std::set<int> strata;
        for (const auto& p : d.points) {
            const double v = std::stod(p.values[k]);
            ASSERT_GE(v, lo);
            ASSERT_LT(v, hi);
            strata.insert(static_cast<int>(std::floor((v - lo) / (hi - lo) * n)));
        }
        EXPECT_EQ(strata.size(), static_cast<std::size_t>(n)) << "parameter " << d.parameters[k];
    }
    // The same seed gives the same sample; another seed another one.
    const SweepDef again = sweep_of(dir, "[sample]\nmethod = \"latin_hypercube\"\ncount = 20\nseed = 3\n[sample.bounds]\n"
                                         "\"p.a\" = [1.0, 3.0]\n\"p.b\" = [-1.0, 0.0]\n");
    EXPECT_EQ(again.points[7].values, d.points[7].values);
    const SweepDef other = sweep_of(dir, "[sample]\nmethod = \"random\"\ncount = 20\nseed = 4\n[sample.bounds]\n\"p.a\" = [1.0, 3.0]\n");
    EXPECT_NE(other.points[7].values[0], d.points[7].values[0]);
}

TEST(SweepDefinition, BadFilesAreRefusedWithTheirKey) {
    const test::ScratchDir dir("sweep");
    EXPECT_NE(error_of(dir, "[grid]\n\"a.b\" = [1]\n[list]\n\"a.c\" = [1]\n").find("give one of [grid], [list] or [sample]"),
              std::string::npos);
    EXPECT_NE(error_of(dir, "").find("missing: give [grid]"), std::string::npos);
    const std::string unequal = error_of(dir, "[list]\n\"a.b\" = [1, 2]\n\"a.c\" = [1]\n");
    EXPECT_NE(unequal.find("sweep.toml:4:"), std::string::npos) << unequal;
    EXPECT_NE(unequal.find("takes the lists together"), std::string::npos) << unequal;
    EXPECT_NE(error_of(dir, "seeds = [1, 1]\n").find("given twice"), std::string::npos);
    EXPECT_NE(error_of(dir, "seeds = [1.5]\n").find("integers"), std::string::npos);
    EXPECT_NE(error_of(dir, "[grid]\n\"simulation.seed\" = [1]\n").find("seeds = [...]"), std::string::npos);
    EXPECT_NE(error_of(dir, "[sample]\nmethod = \"lhs\"\ncount = 3\n").find("latin_hypercube"), std::string::npos);
    EXPECT_NE(error_of(dir, "[sample]\nmethod = \"random\"\ncount = 3\n[sample.bounds]\n\"a.b\" = [2.0, 1.0]\n").find("high > low"),
              std::string::npos);
    EXPECT_NE(error_of(dir, "seeds = [1]\n[plot]\nx = \"a.b\"\ny = \"ucs_Pa\"\n").find("[plot] x"), std::string::npos);
    EXPECT_NE(error_of(dir, "seeds = [1]\nfrobnicate = 1\n").find("unknown key"), std::string::npos);
    try {
        parse_sweep("base = \"nowhere.toml\"\nseeds = [1]\n", dir.path() / "sweep.toml");
        ADD_FAILURE() << "a missing base was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace creepdem

namespace creepdem {
namespace {

// `creepdem sweep --points`: a selection of the points by number, as the folders are numbered; bad
// selections name the flag; the runner then runs only those of them that have not run before.
TEST(SweepDefinition, APointSelectionIsReadAndOnlyItsPointsRun) {
    EXPECT_EQ(parse_point_selection("3", 10), (std::vector<std::size_t>{3}));
    EXPECT_EQ(parse_point_selection("6-8,2,7", 10), (std::vector<std::size_t>{2, 6, 7, 8}));
    for (const char* bad : {"0", "11", "3-1", "a", "1,,2", "-2", "1-"}) {
        try {
            parse_point_selection(bad, 10);
            ADD_FAILURE() << bad;
        } catch (const InputError& e) {
            EXPECT_EQ(std::string(e.what()).rfind(std::string("--points ") + bad + ":", 0), 0u) << e.what();
        }
    }
    const test::ScratchDir dir("sweep_points");
    std::vector<PreparedPoint> points(4);
    for (std::size_t k = 0; k < points.size(); ++k) {
        points[k].point.index = k + 1;
        points[k].dir = dir.path() / ("point_" + std::to_string(k + 1));  // never run: no summary there
    }
    points[2].invalid = "a refused input";
    std::vector<PointOutcome> outcomes(points.size());
    std::size_t done_before = 0;
    const auto todo = points_to_run(points, "", outcomes, done_before, {2, 3});
    ASSERT_EQ(todo.size(), 1u);  // point 3 is refused whether selected or not
    EXPECT_EQ(todo[0]->point.index, 2u);
    EXPECT_EQ(outcomes[2].status, "failed");
    EXPECT_EQ(outcomes[0].status, "");  // not selected: not_run in sweep.csv
    EXPECT_EQ(points_to_run(points, "", outcomes, done_before).size(), 3u);  // no selection: all that can run
}

}  // namespace
}  // namespace creepdem
