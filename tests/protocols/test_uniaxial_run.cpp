// A small bonded specimen (~1,600 grains, 20 mm x 40 mm) broken in uniaxial compression through the
// whole protocol: a linear stage, a peak and softening, both crack types logged, tension dominant.
// Bond strengths follow Potyondy & Cundall (2004): cohesion equal to the tensile strength, so that a
// bond pulled apart fails in tension (with the paper's c = 11 MPa < sigma_c = 30 MPa and phi = 30 deg,
// Mohr-Coulomb shear strength c + sigma_n tan(phi) vanishes at 19 MPa of tension and shear cracks
// dominate instead -- see docs/paper-parameters.md).
#include <cmath>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "io/csv_reader.hpp"
#include "io/text_file.hpp"
#include "protocols/uniaxial.hpp"
#include "rock_scenario.hpp"
#include "scratch_dir.hpp"
#include "specimen/genesis.hpp"

namespace creepdem {
namespace {

const std::string kScenario = test::rock_scenario_head("ucs_test", 30e6) + R"([protocol]
kind = "uniaxial"
strain_rate = 0.5
stop_fraction = 0.7
[output]
history_every = 200
vtk = false
)";

TEST(UniaxialRun, SmallSpecimenHasLinearStagePeakSofteningAndTensionDominantCracks) {
    GenesisDef g;
    g.width = 0.02;
    g.height = 0.04;
    g.effective_modulus = 1.45e9;
    g.stiffness_ratio = 1.5;
    g.seed = 3;
    const Specimen sp = make_specimen(g, 1);
    ASSERT_GT(sp.size(), 1000u);
    ASSERT_LT(sp.size(), 2000u);

    const Scenario sc = parse_scenario(kScenario, "ucs_test.toml");
    const test::ScratchDir scratch("protocols");
    const auto dir = scratch / "out";
    RecorderOptions o{dir, 10.0, false, false, false, std::nullopt, nullptr};
    ASSERT_EQ(run_uniaxial(sc, sp, o), 0);

    const auto summary = nlohmann::json::parse(read_text_file(dir / "summary.json"));
    const auto& r = summary["results"];
    const CsvTable h = read_csv(dir / "history.csv");
    const auto e = h.column("axial_strain"), s = h.column("axial_stress");
    const double ucs = r["ucs_Pa"].get<double>();
    // Linear stage: up to 40 % of the peak the secant modulus varies by less than 25 %
    // (the first rows, before the platens seat, are skipped).
    double e_min = 1e300, e_max = 0.0;
    for (std::size_t k = 0; k < h.num_rows(); ++k) {
        if (s[k] < 0.1 * ucs || e[k] > r["strain_at_peak"].get<double>()) continue;
        if (s[k] > 0.4 * ucs) break;
        const double secant = s[k] / e[k];
        e_min = std::min(e_min, secant);
        e_max = std::max(e_max, secant);
    }
    ASSERT_GT(e_min, 0.0);
    EXPECT_LT(e_max / e_min, 1.25);
    // A peak of the order of the bond strengths, then softening below 70 % of it.
    EXPECT_GT(ucs, 5e6);
    EXPECT_LT(ucs, 100e6);
    EXPECT_EQ(r["stop_reason"], "post_peak");
    EXPECT_LT(s[h.num_rows() - 1], 0.75 * ucs);
    // Both crack types, tension dominant; no bond broke before loading (genesis stress is low).
    const auto tension = r["cracks_tension"].get<int>(), shear = r["cracks_shear"].get<int>();
    EXPECT_GT(tension, 0);
    EXPECT_GT(shear, 0);
    EXPECT_GT(tension, shear);
    EXPECT_GT(r["young_modulus_Pa"].get<double>(), 0.3e9);
    EXPECT_GT(r["poisson_ratio"].get<double>(), 0.0);
    EXPECT_LT(r["poisson_ratio"].get<double>(), 0.5);
    // The energy balance of an explicit run closes: the platens' work is stored, dissipated (friction,
    // dashpots, local damping) or released by the broken bonds, up to the integration error of the
    // velocity-Verlet step, second order in dt; 1 % of the work (measured 0.1 % on the tiny specimen).
    // Without the bonds' released energy it would miss by ~3.5 %.
    const auto& energy = summary["energy_J"];
    const double work = energy["boundary_work"].get<double>();
    EXPECT_GT(work, 0.0);
    EXPECT_GT(energy["fracture_released"].get<double>(), 0.0);
    EXPECT_LT(std::abs(energy["unaccounted"].get<double>()), 0.01 * work) << energy;
}

}  // namespace
}  // namespace creepdem
