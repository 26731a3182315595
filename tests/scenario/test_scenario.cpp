// Scenario files: a good file gives the expected definitions; each kind of bad input is rejected
// before anything runs, with file:line:column, the key and what was expected.
#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"
#include "scenario/scenario.hpp"

namespace creepdem {
namespace {

const std::string kGood = R"(name = "t"
[simulation]
gravity = [0.0, -9.81]
timestep = "auto"
[box]
width = 0.02
height = 0.04
[particles]
generator = "random"
count = 100
radius_min = 0.2e-3
radius_max = 0.5e-3
[contacts.ball_ball]
model = "linear"
effective_modulus = 1e8
friction = 0.4
[protocol]
kind = "settle"
max_steps = 100
)";

// Replaces the first occurrence of `from` in the good scenario.
std::string with(const std::string& from, const std::string& to) {
    std::string s = kGood;
    const auto pos = s.find(from);
    EXPECT_NE(pos, std::string::npos) << from;
    return s.replace(pos, from.size(), to);
}

std::string error_of(const std::string& text) {
    try {
        parse_scenario(text, "case.toml");
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(Scenario, GoodFileGivesTheDefinitions) {
    const Scenario s = parse_scenario(kGood, "case.toml");
    EXPECT_EQ(s.name, "t");
    EXPECT_DOUBLE_EQ(s.world.gravity.y, -9.81);
    EXPECT_EQ(s.world.timestep, 0.0);  // auto
    EXPECT_DOUBLE_EQ(s.world.local_damping, 0.7);
    ASSERT_EQ(s.walls.size(), 4u);
    EXPECT_EQ(s.walls[2].name, "top");
    EXPECT_DOUBLE_EQ(s.walls[2].p0.y, 0.04);
    ASSERT_TRUE(s.random_particles.has_value());
    EXPECT_EQ(s.random_particles->count, 100u);
    EXPECT_DOUBLE_EQ(s.random_particles->x_max, 0.02);  // region defaults to the box
    const auto& lp = std::get<LinearModel::Params>(s.ball_ball);
    EXPECT_DOUBLE_EQ(lp.effective_modulus, 1e8);
    EXPECT_DOUBLE_EQ(lp.friction, 0.4);
    EXPECT_DOUBLE_EQ(std::get<LinearModel::Params>(s.ball_wall).friction, 0.4);  // defaults to ball_ball
    EXPECT_EQ(std::get<SettleProtocolDef>(s.protocol).max_steps, 100u);
    EXPECT_EQ(s.output.dir, "out/t");
}

TEST(Scenario, UnknownKeyIsRejectedWithLineAndAllowedKeys) {
    const auto e = error_of(with("friction = 0.4", "frction = 0.4"));
    EXPECT_NE(e.find("case.toml:16:1"), std::string::npos) << e;
    EXPECT_NE(e.find("[contacts.ball_ball] frction: unknown key"), std::string::npos) << e;
    EXPECT_NE(e.find("friction"), std::string::npos) << e;  // listed among the allowed keys
}

TEST(Scenario, UnknownTopLevelTableIsRejected) {
    const auto e = error_of(kGood + "[outptu]\ndir = \"x\"\n");
    EXPECT_NE(e.find("outptu: unknown key"), std::string::npos) << e;
}

TEST(Scenario, WrongTypeIsRejected) {
    const auto e = error_of(with("count = 100", "count = \"many\""));
    EXPECT_NE(e.find("case.toml:10"), std::string::npos) << e;
    EXPECT_NE(e.find("[particles] count: expected an integer"), std::string::npos) << e;
    const auto e2 = error_of(with("friction = 0.4", "friction = \"high\""));
    EXPECT_NE(e2.find("expected a number >= 0, got a string"), std::string::npos) << e2;
}

TEST(Scenario, OutOfRangeValueIsRejected) {
    const auto e = error_of(with("friction = 0.4", "friction = -0.5"));
    EXPECT_NE(e.find("case.toml:16:12"), std::string::npos) << e;
    EXPECT_NE(e.find("friction: expected a number >= 0, got -0.5"), std::string::npos) << e;
    const auto e2 = error_of(with("gravity = [0.0, -9.81]", "gravity = [0.0, -9.81]\nlocal_damping = 1.5"));
    EXPECT_NE(e2.find("local_damping: expected a number in [0, 1), got 1.5"), std::string::npos) << e2;
    const auto e3 = error_of(with("timestep = \"auto\"", "timestep = \"fast\""));
    EXPECT_NE(e3.find("timestep: expected \"auto\" or a number > 0, got \"fast\""), std::string::npos) << e3;
}

TEST(Scenario, MissingRequiredKeyIsRejected) {
    const auto e = error_of(with("radius_min = 0.2e-3\n", ""));
    EXPECT_NE(e.find("[particles] radius_min: missing required key"), std::string::npos) << e;
    const auto e2 = error_of(with("[protocol]\nkind = \"settle\"\nmax_steps = 100\n", ""));
    EXPECT_NE(e2.find("protocol: missing required table"), std::string::npos) << e2;
}

TEST(Scenario, UnknownModelListsTheModels) {
    const auto e = error_of(with("model = \"linear\"", "model = \"burger\""));
    EXPECT_NE(e.find("'burger' is not allowed; expected one of: linear"), std::string::npos) << e;
}

TEST(Scenario, InconsistentValuesAreRejected) {
    EXPECT_NE(error_of(with("radius_max = 0.5e-3", "radius_max = 0.1e-3")).find("radius_max: must be >= radius_min"),
              std::string::npos);
    EXPECT_NE(error_of(with("max_steps = 100", "")).find("needs a limit"), std::string::npos);
    const auto e = error_of(with("effective_modulus = 1e8", "normal_stiffness = 1e6"));
    EXPECT_NE(e.find("shear_stiffness must be > 0"), std::string::npos) << e;
}

TEST(Scenario, TomlSyntaxErrorNamesLineAndColumn) {
    const auto e = error_of(with("count = 100", "count = = 100"));
    EXPECT_NE(e.find("case.toml:10:"), std::string::npos) << e;
    EXPECT_NE(e.find("TOML syntax error"), std::string::npos) << e;
}

TEST(Scenario, MissingFileIsAnInputError) {
    EXPECT_THROW(read_scenario("/nonexistent/scenario.toml"), InputError);
}

TEST(Scenario, ShippedExamplesParse) {
    for (const char* f : {"examples/gravity_deposit.toml"}) {
        EXPECT_NO_THROW(read_scenario(std::string(CREEPDEM_SOURCE_DIR) + "/" + f)) << f;
    }
}

}  // namespace
}  // namespace creepdem

namespace creepdem {
namespace {

// A creep protocol on a specimen file (not read while parsing) with the given duration lines.
std::string creep_with(const std::string& duration_lines) {
    return "name = \"c\"\n[simulation]\ntimestep = \"auto\"\n[specimen]\nfile = \"s.csv\"\n[contacts.ball_ball]\nmodel = \"linear\"\neffective_modulus = 1e8\n"
           "friction = 0.4\n[protocol]\nkind = \"creep\"\nstresses = [2e6, 4e6]\n" + duration_lines;
}

TEST(Scenario, CreepDurationsTakeUnits) {
    const Scenario a = parse_scenario(creep_with("duration = \"30 d\"\n"), "case.toml");
    const auto& p = std::get<CreepProtocolDef>(a.protocol);
    ASSERT_EQ(p.stages.size(), 2u);
    EXPECT_EQ(p.stages[0].duration, 30.0 * 86400.0);
    EXPECT_EQ(p.stages[1].duration, 30.0 * 86400.0);
    const Scenario b = parse_scenario(creep_with("durations = [3600.0, \"1 y\"]\n"), "case.toml");
    const auto& q = std::get<CreepProtocolDef>(b.protocol);
    EXPECT_EQ(q.stages[0].duration, 3600.0);
    EXPECT_EQ(q.stages[1].duration, 365.25 * 86400.0);
}

TEST(Scenario, ADurationWithAnUnknownUnitIsLocated) {
    const std::string e = error_of(creep_with("duration = \"30 days\"\n"));
    EXPECT_NE(e.find("case.toml:"), std::string::npos) << e;
    EXPECT_NE(e.find("[protocol] duration"), std::string::npos) << e;
    EXPECT_NE(e.find("\"30 days\""), std::string::npos) << e;
    EXPECT_NE(e.find("min, h, d"), std::string::npos) << e;
    const std::string z = error_of(creep_with("duration = \"0 h\"\n"));
    EXPECT_NE(z.find("expected a duration in seconds that is a number > 0"), std::string::npos) << z;
}

}  // namespace
}  // namespace creepdem

namespace creepdem {
namespace {

TEST(Scenario, CreepAtFractionsOfTheStrength) {
    std::string text = creep_with("duration = 3600.0\nstrength = 1e7\n");
    text.replace(text.find("stresses = [2e6, 4e6]"), 21, "stress_ratios = [0.8, 0.9]");
    const Scenario a = parse_scenario(text, "case.toml");
    const auto& p = std::get<CreepProtocolDef>(a.protocol);
    EXPECT_EQ(p.stress_ratios, (std::vector<double>{0.8, 0.9}));
    EXPECT_EQ(p.given_strength, 1e7);
    EXPECT_EQ(p.strength_strain_rate, 0.5);
    ASSERT_EQ(p.stages.size(), 2u);
    const std::string both = error_of(creep_with("stress_ratios = [0.8, 0.9]\nduration = 3600.0\n"));
    EXPECT_NE(both.find("give either stresses"), std::string::npos) << both;
    const std::string stray = error_of(creep_with("duration = 3600.0\nstrength = 1e7\n"));
    EXPECT_NE(stray.find("[protocol] strength: applies to stress_ratios only"), std::string::npos) << stray;
}

}  // namespace
}  // namespace creepdem

namespace creepdem {
namespace {

std::string uniaxial_with(const std::string& protocol_lines) {
    return "name = \"u\"\n[simulation]\ntimestep = \"auto\"\n[specimen]\nfile = \"s.csv\"\n[contacts.ball_ball]\nmodel = \"linear\"\n"
           "effective_modulus = 1e8\nfriction = 0.4\n[protocol]\nkind = \"uniaxial\"\nstrain_rate = 6.67e-6\n" + protocol_lines;
}

std::string uniaxial_error(const std::string& protocol_lines) {
    try {
        parse_scenario(uniaxial_with(protocol_lines), "case.toml");
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(Scenario, UniaxialInPhysicalTimeReadsItsKeysAndRefusesTheOthers) {
    const Scenario s = parse_scenario(uniaxial_with("solver = \"implicit\"\nstrain_increment = 1e-5\n"), "case.toml");
    const auto& p = std::get<UniaxialProtocolDef>(s.protocol);
    EXPECT_EQ(p.solver, "implicit");
    EXPECT_DOUBLE_EQ(p.strain_increment, 1e-5);
    EXPECT_DOUBLE_EQ(p.event_strain_tolerance, 1e-6);
    EXPECT_EQ(std::get<UniaxialProtocolDef>(parse_scenario(uniaxial_with(""), "case.toml").protocol).solver, "explicit");
    // The implicit solver's keys with the explicit one: unknown there, located.
    const std::string a = uniaxial_error("strain_increment = 1e-5\n");
    EXPECT_NE(a.find("case.toml:13:1"), std::string::npos) << a;
    EXPECT_NE(a.find("strain_increment: unknown key"), std::string::npos) << a;
    const std::string b = uniaxial_error("solver = \"implicit\"\nconfining_stress = 1e6\n");
    EXPECT_NE(b.find("confining_stress"), std::string::npos) << b;
    EXPECT_NE(b.find("unconfined"), std::string::npos) << b;
    const std::string c = uniaxial_error("solver = \"implicit\"\nstrain_increment = 0.5\n");
    EXPECT_NE(c.find("strain_increment"), std::string::npos) << c;
    EXPECT_NE(uniaxial_error("solver = \"fast\"\n").find("solver"), std::string::npos);
}

}  // namespace
}  // namespace creepdem

namespace creepdem {
namespace {

// An error found after parsing (KeyedInputError) is located as the parser locates its own: at the
// key's value, at its --set override, or at its table when the key was left to its default; a number
// in the key is an index into an array of tables.
TEST(Scenario, ErrorsFoundAfterParsingAreLocatedAtTheirKey) {
    const Scenario sc = parse_scenario(kGood, "case.toml", {"particles.radius_max=0.6e-3"});
    auto located = [&](const char* key) { return std::string(locate_key_error(sc, KeyedInputError(key, "why")).what()); };
    EXPECT_EQ(located("particles.count"), "case.toml:10:9: [particles] count: why");
    EXPECT_EQ(located("particles.radius_max"), "--set particles.radius_max=0.6e-3: [particles] radius_max: why");
    EXPECT_EQ(located("particles.density"), "case.toml:8:1: [particles] density: why");  // not in the file: its table
    EXPECT_EQ(located("output.dir"), "case.toml: [output] dir: why");  // neither the key nor its table
    Scenario two;  // only the text and the file name matter here
    two.file = "flaws.toml";
    two.text = "name = \"f\"\n[[flaws]]\nlength = 1\n[[flaws]]\nlength = 2\n";
    EXPECT_EQ(std::string(locate_key_error(two, KeyedInputError("flaws.1.length", "outside")).what()),
              "flaws.toml:5:10: [flaws.1] length: outside");
}

}  // namespace
}  // namespace creepdem
