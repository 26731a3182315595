// The physical-time creep solver (solver = "implicit") against the explicit time-scaled scheme
// (docs/theory/physical-time-creep.md §8, T3): a tiny bonded BBM specimen (10 mm x 20 mm, ~400
// grains, strong bonds: none breaks), one stage of 5 shortest viscous times. The explicit runs at
// separations S = tau_min/(k t_wave) = 100, 200, 400 (t_wave = H/c_p, §6) are extrapolated to
// S -> infinity assuming an error ~ 1/S (Richardson on the two finest); the implicit creep curve must
// lie on the extrapolated one. Twice: with the grain friction of Table 7, and without friction.
//
// Alignment of the two schemes (measured while writing this test; docs/creep-physical-time.md, Tests):
//  - The load. The implicit solver applies the stage stress with the clock frozen; the explicit one
//    ramps it with the platen servo. With the default servo (servo_relaxation 0.5) the ramp is dynamic:
//    its overshoot leaves a permanent extra strain of 1.6e-5 (13 % of this stage's creep) that does not
//    depend on S, so the explicit error did not shrink with S. The explicit runs here use
//    servo_relaxation 0.05: no overshoot (an offset below 5e-7 at S = 1e5).
//  - The separations. That quasi-static ramp settles (stress error 1e-3) in ~65 transit times, 0.65
//    tau_min at S = 100, so the reference plan's S = 100, 200, 400 can be used. (Until 2026-12-17 t_wave
//    was estimated 7x too short, and the test needed S = 400, 800, 1600 of that estimate, about the same
//    real separations as today's 56 .. 225.)
//  - The samples. The curves are compared at the implicit run's own step times (no interpolation of
//    its steps, which grow to 0.2 of the stage), the explicit histories interpolated linearly there
//    (>= 180 rows in the stage, spacing <= 30 s: error < 1e-4 of the creep), from t = tau_min on, when
//    the S = 200 run's load ramp is over; before, the S = 200 and 400 runs are still ramping.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/csv_reader.hpp"
#include "io/text_file.hpp"
#include "protocols/creep.hpp"
#include "rock_scenario.hpp"
#include "scratch_dir.hpp"

namespace creepdem {
namespace {

// tau_min of this specimen's Burgers contacts (checked against the implicit run's summary below): the
// stage is 5 of them.
constexpr double kTauMin = 1053.0;       // [s]
constexpr double kStage = 5.0 * kTauMin; // [s]

std::string scenario(const std::string& protocol, int history_every = 10) {
    // Cohesion 1 GPa: no bond breaks (the tensile strength, 30 MPa, is never reached at 4 MPa).
    std::string s = test::rock_scenario_head("creep_t3", 1e9, "creep_group_radius = 0.48e-3\n");
    s += test::table7_creep_table();
    s += "[protocol]\nkind = \"creep\"\nstresses = [4e6]\nduration = " + std::to_string(kStage) + "\n" + protocol +
         "[output]\nvtk = false\nhistory_every = " + std::to_string(history_every) + "\n";
    return s;
}

// One run's stage: time since the stage start [s], axial strain, stress error; and its summary.
struct StageCurve {
    std::vector<double> t, strain, stress_error;
    nlohmann::json results;
};

StageCurve run(const std::string& text, const Specimen& sp, const std::string& tag) {
    const Scenario sc = parse_scenario(text, tag + ".toml");
    const test::ScratchDir scratch("protocols");
    const auto dir = scratch / tag;
    RecorderOptions o{dir, 10.0, false, false, false, std::nullopt, nullptr};
    EXPECT_EQ(run_creep(sc, sp, o), 0);
    StageCurve c;
    c.results = nlohmann::json::parse(read_text_file(dir / "summary.json"))["results"];
    const double t0 = c.results["stages"][0]["start_time_s"].get<double>();
    const CsvTable h = read_csv(dir / "history.csv");
    const auto tp = h.column("physical_time"), e = h.column("axial_strain"), err = h.column("stress_error"),
               stage = h.column("stage");
    for (std::size_t i = 0; i < tp.size(); ++i) {
        if (stage[i] != 1.0) continue;
        c.t.push_back(tp[i] - t0);
        c.strain.push_back(e[i]);
        c.stress_error.push_back(err[i]);
    }
    return c;
}

// Linear interpolation of the curve at time x (inside its range).
double strain_at(const StageCurve& c, double x) {
    const auto it = std::lower_bound(c.t.begin(), c.t.end(), x);
    if (it == c.t.begin()) return c.strain.front();
    if (it == c.t.end()) return c.strain.back();
    const std::size_t i = static_cast<std::size_t>(it - c.t.begin());
    return c.strain[i - 1] + (c.strain[i] - c.strain[i - 1]) * (x - c.t[i - 1]) / (c.t[i] - c.t[i - 1]);
}

// T3 at one grain friction coefficient (the Table 7 tables' 0.5, or 0 for every grain contact: the
// linear part of the bonds, the unbonded grains and the Burgers contacts).
struct T3Result {
    double end_error = 0.0;       // extrapolated explicit - implicit at the stage end [creep]
    double worst = 0.0;           // the largest |extrapolated - implicit| from tau_min on [creep]
    double convergence[2] = {0.0, 0.0};  // (d(S) - d(2S)) / (d(2S) - d(4S)) at the end: 2 for an error ~ 1/S
};

T3Result t3(bool frictionless) {
    auto text = [&](const std::string& protocol, int history_every) {
        std::string t = scenario(protocol, history_every);
        if (frictionless) {
            const std::string with = "\nfriction = 0.5\n", without = "\nfriction = 0.0\n";
            for (std::size_t at; (at = t.find(with)) != std::string::npos;) t.replace(at, with.size(), without);
        }
        return t;
    };
    const std::string tag = frictionless ? "frictionless_" : "";
    const Specimen sp = test::tiny_rock_specimen();
    // The implicit run at its default tolerances.
    const StageCurve im = run(text("solver = \"implicit\"\n", 10), sp, tag + "implicit");
    const double tau_min = im.results["shortest_viscous_time_s"].get<double>();
    const double t_wave = im.results["wave_transit_time_s"].get<double>();
    EXPECT_NEAR(tau_min / kTauMin, 1.0, 0.01);  // the stage is 5 tau_min
    EXPECT_EQ(im.results["stages"][0]["cracks_formed"].get<int>(), 0);
    const double creep = im.strain.back() - im.strain.front();  // the stage's creep (instantaneous state to end)
    EXPECT_GT(creep, 0.0);

    const double separations[3] = {100.0, 200.0, 400.0};
    std::vector<StageCurve> ex;
    for (double s : separations) {
        const double k = tau_min / (s * t_wave);
        // history_every S/2: ~180 rows in the stage at every S (spacing <= 30 s).
        ex.push_back(run(text("time_scale = " + std::to_string(k) + "\nservo_relaxation = 0.05\n", static_cast<int>(s / 2)), sp,
                         tag + "explicit_S" + std::to_string(static_cast<int>(s))));
        EXPECT_EQ(ex.back().results["stages"][0]["cracks_formed"].get<int>(), 0);
    }

    // Common samples from t = tau_min on: by then the S = 200 run's load ramp is over (its stress error
    // is down to ~1e-3 and falling as the servo's lag behind the creep, which is ~1/S and extrapolated
    // away with the rest).
    const double from = kTauMin;
    EXPECT_LT(std::abs(ex[1].stress_error[std::lower_bound(ex[1].t.begin(), ex[1].t.end(), from) - ex[1].t.begin()]), 2e-3);
    T3Result out;
    double worst_at = 0.0;
    double d_end[3] = {0.0, 0.0, 0.0};
    int samples = 0;
    for (std::size_t j = 0; j < im.t.size(); ++j) {
        const double x = im.t[j];
        if (x < from) continue;
        ++samples;
        const double e_im = im.strain[j];
        double d[3];  // explicit - implicit, in units of the stage creep
        for (int s = 0; s < 3; ++s) d[s] = (strain_at(ex[s], x) - e_im) / creep;
        // The explicit curves converge at every sample: each doubling of S moves them less than the last
        // (the extrapolation is meaningful; this holds whatever the implicit curve is).
        EXPECT_GT(std::abs(d[0] - d[1]), std::abs(d[1] - d[2])) << "t = " << x;
        // Richardson, error ~ 1/S: e(inf) = 2 e(2S) - e(S), on the two finest.
        const double extrapolated = 2.0 * d[2] - d[1];
        if (std::abs(extrapolated) > out.worst) {
            out.worst = std::abs(extrapolated);
            worst_at = x;
        }
        if (j + 1 == im.t.size()) {
            out.end_error = extrapolated;
            for (int s = 0; s < 3; ++s) d_end[s] = d[s];
        }
    }
    EXPECT_GE(samples, 10);
    out.convergence[0] = (d_end[0] - d_end[1]) / (d_end[1] - d_end[2]);
    std::printf("[ measured ] T3%s: tau_min %.4g s, t_wave %.4g s, stage creep %.4g (instantaneous %.4g); "
                "explicit - implicit at the stage end, S = 100 / 200 / 400: %+.3f / %+.3f / %+.3f %% of the creep "
                "(convergence ratio %.2f); extrapolated: %+.3f %% at the end, worst %.3f %% (t = %.0f s) over %d samples "
                "from t = %.0f s\n",
                frictionless ? " frictionless" : "", tau_min, t_wave, creep, im.strain.front(), 100 * d_end[0],
                100 * d_end[1], 100 * d_end[2], out.convergence[0], 100 * out.end_error, 100 * out.worst, worst_at, samples,
                from);
    return out;
}

TEST(CreepImplicitVsExplicit, CreepCurveEqualsTheExplicitSchemeExtrapolatedToFullSeparation) {
    const T3Result r = t3(false);
    // The explicit error is ~1/S: each doubling of S halves the change (ratio 2 for a pure 1/S error;
    // measured 1.47; [1.3, 3] also admits a small 1/S^2 part and the servo's own path).
    EXPECT_GT(r.convergence[0], 1.3);
    EXPECT_LT(r.convergence[0], 3.0);
    // Reference section 8, T3: within 1 % of the stage creep at every sample.
    EXPECT_LT(r.worst, 0.01);
    // At the stage end the reference asks 0.2 %; measured -0.029 % (worst 0.38 %). With friction the
    // reference itself depends on the load path: the explicit curve extrapolated from the servo's
    // quasi-static ramps moved by -0.56 .. +0.35 % of the creep with the servo's settings, and the
    // implicit one by up to 0.5 % with how its load change is solved (docs/creep-physical-time.md,
    // "Friction in the solves"). The check is at 0.5 %, the half-width of the reference's spread.
    EXPECT_LT(std::abs(r.end_error), 0.005);
}

// Without friction nothing in the problem depends on the load path: the explicit scheme converges as a
// pure 1/S error and the implicit curve lies on its extrapolation to much better than the frictional
// case's load-path spread (measured: convergence ratio 2.1, extrapolated -0.017 % at the end, worst
// 0.11 %; bounds at 5x and 2x). Once a "3 % gap" was reported here; with the solver of today it is not
// there at any separation tried (100 .. 1600).
TEST(CreepImplicitVsExplicit, WithoutFrictionTheExplicitSchemeConvergesAsOneOverSOntoTheImplicitCurve) {
    const T3Result r = t3(true);
    EXPECT_GT(r.convergence[0], 1.7);
    EXPECT_LT(r.convergence[0], 2.3);
    EXPECT_LT(std::abs(r.end_error), 0.001);
    EXPECT_LT(r.worst, 0.002);
}

}  // namespace
}  // namespace creepdem
