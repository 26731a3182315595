// A small pre-flawed specimen (12 mm x 24 mm, ~600 grains) against the same specimen intact, in
// uniaxial compression: a closed smooth-jointed flaw (friction 0.1, no strength), half the width long
// at 45 deg through the centre (the paper's 25 mm in 50 mm, scaled), makes it weaker, and its first
// cracks start near the flaw tips (the stress concentration at the tips of a sliding flaw, where wing
// cracks start: Horii & Nemat-Nasser 1985; PFC studies such as Zhang & Wong 2012).
// Bonds: Table 7 with Potyondy & Cundall's cohesion c = sigma_c = 30 MPa, so that bonds pulled apart
// fail in tension, the mechanism of wing cracks. With the paper's c = 11 MPa shear cracks dominate
// everywhere (docs/paper-parameters.md) and the first cracks are scattered: in this small specimen the
// flaw then changes the UCS by 0.1 % and 1 of the first 5 cracks is near a tip (measured), which is also
// what the paper reports for its stage 2 ("the new developed micro-cracks are distributed randomly").
// Two runs, ~8 s on 1 thread in release.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/text_file.hpp"
#include "protocols/uniaxial.hpp"
#include "rock_scenario.hpp"
#include "scratch_dir.hpp"
#include "specimen/genesis.hpp"

namespace creepdem {
namespace {

struct Result {
    double ucs = 0.0;
    std::vector<double> x, y;  ///< crack positions, in log order (cracks.csv columns x, y)
};

// cracks.csv has text columns (type, model), so it is split by hand: step,time,x,y,...
void read_crack_positions(const std::filesystem::path& file, Result& r) {
    std::istringstream in(read_text_file(file));
    std::string line;
    std::getline(in, line);  // header
    EXPECT_EQ(line.rfind("step,time,x,y,", 0), 0u);
    while (std::getline(in, line)) {
        std::istringstream row(line);
        std::string field;
        for (int c = 0; c < 4 && std::getline(row, field, ','); ++c) {
            if (c == 2) r.x.push_back(std::stod(field));
            if (c == 3) r.y.push_back(std::stod(field));
        }
    }
}

Result run(const Specimen& sp, const std::string& flaw, const std::string& name) {
    // The joint: the bond's stiffness per area, friction 0.1, no strength (docs/paper-parameters.md).
    const std::string joint = flaw.empty() ? "" : R"([contacts.joint]
model = "smooth_joint"
effective_modulus = 1.45e9
stiffness_ratio = 1.5
friction = 0.1
)";
    const std::string text = test::rock_scenario_head(name, 30e6) + joint + R"([protocol]
kind = "uniaxial"
strain_rate = 2.0
stop_fraction = 0.9
[output]
history_every = 100
vtk = false
)" + flaw;
    const Scenario sc = parse_scenario(text, name + ".toml");
    const test::ScratchDir scratch("protocols");
    const auto dir = scratch / name;
    RecorderOptions o{dir, 10.0, false, false, false, std::nullopt, nullptr};
    EXPECT_EQ(run_uniaxial(sc, sp, o), 0);
    const auto summary = nlohmann::json::parse(read_text_file(dir / "summary.json"));
    Result r;
    r.ucs = summary["results"]["ucs_Pa"].get<double>();
    read_crack_positions(dir / "cracks.csv", r);
    return r;
}

TEST(FlawedUcs, PreFlawedSpecimenIsWeakerAndCracksStartAtTheFlawTips) {
    GenesisDef g;
    g.width = 0.012;
    g.height = 0.024;
    g.effective_modulus = 1.45e9;
    g.stiffness_ratio = 1.5;
    g.seed = 11;
    const Specimen sp = make_specimen(g, 1);
    const double cx = 0.5 * (sp.x_min + sp.x_max), cy = 0.5 * (sp.y_min + sp.y_max), half = 0.003;
    const double a = 45.0 * std::numbers::pi / 180.0;
    const Result intact = run(sp, "", "intact");
    const Result flawed = run(sp, fmt::format("[[flaws]]\ncentre = [{}, {}]\nlength = {}\nangle_deg = 45\n", cx, cy, 2 * half),
                              "flawed");
    EXPECT_LT(flawed.ucs, 0.95 * intact.ucs);  // clearly weaker, not within the scatter of a re-run (bit-identical)

    // The first five cracks: most within 2 mm (~3 mean grain diameters) of a tip. Two discs of 2 mm are
    // 9 % of the specimen's area, so a crack placed at random would pass with p ~ 0.09, and three of five
    // with p < 1 %.
    const auto& x = flawed.x;
    const auto& y = flawed.y;
    ASSERT_GE(x.size(), 5u);
    int near_tip = 0;
    for (std::size_t k = 0; k < 5; ++k) {
        const double d1 = std::hypot(x[k] - (cx + half * std::cos(a)), y[k] - (cy + half * std::sin(a)));
        const double d2 = std::hypot(x[k] - (cx - half * std::cos(a)), y[k] - (cy - half * std::sin(a)));
        if (std::min(d1, d2) < 2e-3) ++near_tip;
    }
    EXPECT_GE(near_tip, 3);
}

}  // namespace
}  // namespace creepdem
