// Inputs that parse but cannot run (docs/scenario.md): too many disks for their region is refused at
// once with how many fit; values out of scale for rock (a MPa/Pa slip) give located warnings; a fixed
// timestep above the critical one and an overflowing stiffness are refused before the first step;
// a grain whose mass is not a usable number is refused.
#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"
#include "engine/world.hpp"
#include "loose_disks_scenario.hpp"
#include "scenario/scenario.hpp"

namespace creepdem {
namespace {

const std::string& kDisks = test::kLooseDisks;

std::string refusal(const std::vector<std::string>& overrides) {
    try {
        parse_scenario(kDisks, "disks.toml", overrides);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(RunnableChecks, TooManyDisksForTheRegionAreRefusedSayingHowManyFit) {
    // 0.01 x 0.015 m at a covered fraction <= 0.547 holds about 0.547 * 1.5e-4 / (pi * 6.33e-8) = 412 disks.
    EXPECT_EQ(refusal({"particles.count=400"}), "(no error)");
    const std::string e = refusal({"particles.count=50000000"});
    EXPECT_NE(e.find("--set particles.count=50000000"), std::string::npos) << e;
    EXPECT_NE(e.find("about 412 fit"), std::string::npos) << e;
}

TEST(RunnableChecks, AGenesisBoxThatHoldsNoGrainIsRefusedAtItsKey) {
    // Before: the packing failed with "the box is smaller than one disk" (exit 1, no key, no place).
    const std::string specimen = R"(name = "g"
[simulation]
timestep = "auto"
[specimen]
file = "g.csv"
[specimen.genesis]
width = 0.0009
height = 0.02
radius_min = 0.2e-3
radius_max = 0.5e-3
[contacts.ball_ball]
model = "linear"
effective_modulus = 1.45e9
[protocol]
kind = "uniaxial"
strain_rate = 0.5
)";
    try {
        parse_scenario(specimen, "g.toml");
        ADD_FAILURE() << "a 0.9 mm box for 1 mm grains was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("g.toml:7:9: [specimen.genesis] width: 0.0009 m holds no grain: expected more "
                                             "than 2 x radius_max = 0.001 m"),
                  std::string::npos) << e.what();
    }
    EXPECT_NO_THROW(parse_scenario(specimen, "g.toml", {"specimen.genesis.width=0.002"}));
}

TEST(RunnableChecks, ValuesOutOfScaleForRockGiveLocatedWarnings) {
    EXPECT_TRUE(parse_scenario(kDisks, "disks.toml").warnings.empty());
    const Scenario s = parse_scenario(kDisks, "disks.toml", {"contacts.ball_ball.effective_modulus=1450"});
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_NE(s.warnings[0].find("--set contacts.ball_ball.effective_modulus=1450"), std::string::npos) << s.warnings[0];
    EXPECT_NE(s.warnings[0].find("write 1.45e+09"), std::string::npos) << s.warnings[0];
    const Scenario high = parse_scenario(kDisks, "disks.toml", {"contacts.ball_ball.effective_modulus=1e15"});
    EXPECT_EQ(high.warnings.size(), 1u);
}

TEST(RunnableChecks, FixedTimestepAboveTheCriticalOneIsRefusedUnlessUnchecked) {
    Scenario s = parse_scenario(kDisks, "disks.toml", {"simulation.timestep=1.0"});
    World w(s.world);
    w.set_default_models(s.ball_ball, s.ball_wall);
    w.add_particle(0.0, 0.0, 0.3e-3, 2600.0);
    w.add_particle(0.0005, 0.0, 0.3e-3, 2600.0);
    try {
        check_runnable(w, s);
        ADD_FAILURE() << "a 1 s timestep was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("--set simulation.timestep=1.0: [simulation] timestep: 1 s is above the critical"),
                  std::string::npos) << e.what();
    }
    s.timestep_unchecked = true;
    EXPECT_NO_THROW(check_runnable(w, s));
}

TEST(RunnableChecks, OverflowingStiffnessAndUnusableMassAreRefused) {
    const Scenario s = parse_scenario(kDisks, "disks.toml", {"contacts.ball_ball.effective_modulus=1e308"});
    World w(s.world);
    w.set_default_models(s.ball_ball, s.ball_wall);
    w.add_particle(0.0, 0.0, 0.3e-3, 2600.0);
    w.add_particle(0.0005, 0.0, 0.3e-3, 2600.0);
    EXPECT_THROW(check_runnable(w, s), InputError);  // k = inf gives a critical timestep of 0
    World heavy(s.world);
    EXPECT_THROW(heavy.add_particle(0.0, 0.0, 1.0, 1e308), InputError);  // m = inf would read as a fixed grain
    EXPECT_THROW(heavy.add_particle(0.0, 0.0, 1e-200, 1.0), InputError); // 1/m overflows
}

}  // namespace
}  // namespace creepdem
