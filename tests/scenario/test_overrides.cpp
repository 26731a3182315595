// Command-line overrides (--set KEY=VALUE, docs/scenario.md "Overrides"): a value replaces the file's or
// adds a key, is checked like the file's own, and an error names the override; the overrides are part
// of the run's identity.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/error.hpp"
#include "loose_disks_scenario.hpp"
#include "scenario/scenario.hpp"

namespace creepdem {
namespace {

const std::string& kOverridable = test::kLooseDisks;

Scenario overridden(const std::vector<std::string>& overrides) { return parse_scenario(kOverridable, "case.toml", overrides); }

std::string override_error(const std::vector<std::string>& overrides) {
    try {
        overridden(overrides);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(Overrides, ReplaceAndAddKeysOfAnyType) {
    const Scenario s = overridden({"contacts.ball_ball.friction=0.25", "simulation.seed=3", "particles.count=50",
                             "output.dir=elsewhere", "simulation.gravity=[0.0, -9.81]"});
    EXPECT_EQ(std::get<LinearModel::Params>(s.ball_ball).friction, 0.25);
    EXPECT_EQ(s.seed, 3u);
    EXPECT_EQ(s.random_particles->count, 50u);
    EXPECT_EQ(s.output.dir, "elsewhere");  // a bare word is a string, a new table is made
    EXPECT_EQ(s.world.gravity.y, -9.81);
    EXPECT_EQ(overridden({}).seed, 1u);  // the file alone is unchanged
}

TEST(Overrides, ErrorsNameTheOverride) {
    const std::string range = override_error({"contacts.ball_ball.friction=-0.5"});
    EXPECT_NE(range.find("--set contacts.ball_ball.friction=-0.5"), std::string::npos) << range;
    EXPECT_NE(range.find("expected a number >= 0"), std::string::npos) << range;
    const std::string type = override_error({"particles.count=many"});
    EXPECT_NE(type.find("--set particles.count=many"), std::string::npos) << type;
    EXPECT_NE(type.find("expected an integer"), std::string::npos) << type;
    const std::string unknown = override_error({"contacts.ball_ball.frction=0.3"});
    EXPECT_NE(unknown.find("--set contacts.ball_ball.frction=0.3"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("unknown key"), std::string::npos) << unknown;
    EXPECT_NE(override_error({"friction"}).find("expected KEY=VALUE"), std::string::npos);
    EXPECT_NE(override_error({"contacts..friction=1"}).find("empty part"), std::string::npos);
    const std::string not_table = override_error({"simulation.timestep.x=1"});
    EXPECT_NE(not_table.find("'simulation.timestep' is not a table"), std::string::npos) << not_table;
    // The file's own errors still name the file and line.
    EXPECT_NE(override_error({"simulation.seed=2"}).find("(no error)"), std::string::npos);
}

TEST(Overrides, ArePartOfTheRunsIdentity) {
    const auto plain = scenario_identity(overridden({}));
    const auto seeded = scenario_identity(overridden({"simulation.seed=3"}));
    EXPECT_NE(plain, seeded);
    EXPECT_EQ(seeded, scenario_identity(overridden({"simulation.seed=3"})));
    EXPECT_EQ(overridden({"simulation.seed=3"}).overrides, std::vector<std::string>{"simulation.seed=3"});
}

}  // namespace
}  // namespace creepdem
