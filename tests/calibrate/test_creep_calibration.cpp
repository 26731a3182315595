// The creep part of the DEM calibration (src/calibrate/creep_secant.hpp, creep_calibration.hpp) on a
// stand-in "specimen" whose creep is a closed form with a known answer, the BBM -> DEM mapping, the
// fit.json reader's errors, and the concurrent runner.

#include <gtest/gtest.h>

#include <cstring>

#include <atomic>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "calibrate/creep_calibration.hpp"
#include "calibrate/creep_secant.hpp"
#include "calibrate/parallel_runs.hpp"
#include "core/error.hpp"

namespace creepdem::calibrate {
namespace {

// The fit of examples/calibration/lab_synthetic.csv (its truth), and its first stage.
analytic::BbmParams example_fit() {
    analytic::BbmParams p;
    p.burgers = {.kelvin_modulus = 2e8, .kelvin_viscosity = 2.9e12, .maxwell_modulus = 1e8, .maxwell_viscosity = 8e12};
    p.bond_modulus = 9.5e8;
    return p;
}

CreepTargets example_targets(InitialJacobian jacobian) {
    CreepTargets t;
    t.fit = example_fit();
    t.stress = 2e6;
    t.duration = 86400.0;
    t.tolerance = 1e-9;  // far below the stand-in's exactness, so the test sees where the iteration lands
    t.max_iterations = 30;
    t.jacobian = jacobian;
    return t;
}

// Stand-in specimen: a BBM whose macro moduli are c_E times, and whose viscosities c_eta times, the
// share-weighted contact values the mapping proposes (c_E = 0.8, c_eta = 0.5: a packing that stiffens
// less than the contacts and creeps faster). With the mapping's a and v its macro BBM is the fit with
// moduli x c_E a and viscosities x c_eta a v, so its stage strains equal the fit's exactly at
// a = 1/c_E and v = c_E/c_eta (equal relaxation times eta/E): the answer the iteration must find.
constexpr double kCE = 0.8, kCEta = 0.5;
CreepMeasures stand_in(const analytic::BbmParams& fit, double a, double v, double stress, double duration) {
    return bbm_stage_measures(scaled_bbm(fit, kCE * a, kCEta * v / kCE), stress, duration);
}

class CreepSecantStandIn : public ::testing::TestWithParam<InitialJacobian> {};

TEST_P(CreepSecantStandIn, FindsTheExactFactorsAndReportsEveryRun) {
    const CreepTargets t = example_targets(GetParam());
    int reported = 0, calls = 0;
    std::size_t first_call_points = 0;
    const auto result = calibrate_creep_secant(
        t,
        [&](const std::vector<CreepPoint>& points) {
            if (calls++ == 0) first_call_points = points.size();
            std::vector<CreepMeasures> m;
            for (const auto& p : points) m.push_back(stand_in(t.fit, p.modulus_factor, p.viscosity_factor, t.stress, t.duration));
            return m;
        },
        [&](const CreepStep&) { ++reported; });
    ASSERT_TRUE(result.converged);
    EXPECT_EQ(reported, static_cast<int>(result.steps.size()));
    EXPECT_EQ(first_call_points, GetParam() == InitialJacobian::Runs ? 3u : 1u);  // Jacobian runs come together
    EXPECT_EQ(result.steps.front().modulus_factor, 1.0);  // the mapping's first guess comes first
    EXPECT_EQ(result.steps.front().viscosity_factor, 1.0);
    const CreepStep& best = result.best();
    // Strain errors below 1e-9 put ln a within ~1e-9 and ln v within 1e-9/|s| (s = -0.32 here): 1e-7 is generous.
    EXPECT_NEAR(best.modulus_factor, 1.0 / kCE, 1e-7 / kCE);
    EXPECT_NEAR(best.viscosity_factor, kCE / kCEta, 1e-7 * kCE / kCEta);
    // Broyden from a good B0 on a smooth 2-unknown map: well under 12 iterations.
    EXPECT_LE(result.steps.size(), 12u);
}

INSTANTIATE_TEST_SUITE_P(BothInitialJacobians, CreepSecantStandIn,
                         ::testing::Values(InitialJacobian::Analytic, InitialJacobian::Runs));

TEST(CreepSecant, AnalyticJacobianMatchesTheStandInsForwardDifferences) {
    // For c_E = c_eta = 1 the stand-in is the analytic BBM: its d ln(d_eps)/d ln v must be the analytic s,
    // and eps0 must not depend on v (only springs respond instantly). Forward difference h = 1e-3: O(h) error ~1e-3 s.
    const CreepTargets t = example_targets(InitialJacobian::Analytic);
    const double s = analytic_viscosity_sensitivity(t);
    const double h = 1e-3;
    const auto m0 = bbm_stage_measures(t.fit, t.stress, t.duration);
    const auto mv = bbm_stage_measures(scaled_bbm(t.fit, 1.0, std::exp(h)), t.stress, t.duration);
    EXPECT_NEAR((std::log(mv.creep_strain) - std::log(m0.creep_strain)) / h, s, 2e-3 * std::abs(s));
    EXPECT_DOUBLE_EQ(mv.instantaneous_strain, m0.instantaneous_strain);
    EXPECT_LT(s, 0.0);  // slower dashpots, less creep in the stage
    // eps0 = sigma/(E2 + E3) (corrected eq 13), independently.
    EXPECT_NEAR(m0.instantaneous_strain, 2e6 / (1e8 + 9.5e8), 1e-15);
}

TEST(CreepSecant, StopsAfterMaxIterationsWhenTheTargetIsUnreachable) {
    CreepTargets t = example_targets(InitialJacobian::Analytic);
    t.max_iterations = 3;
    // A specimen with no creep response to v at all: the creep strain is stuck at half the target.
    const auto result = calibrate_creep_secant(t, [&](const std::vector<CreepPoint>& points) {
        std::vector<CreepMeasures> m;
        for (const auto& p : points) {
            auto x = bbm_stage_measures(scaled_bbm(t.fit, p.modulus_factor, 1.0), t.stress, t.duration);
            x.creep_strain = 0.5 * bbm_stage_measures(t.fit, t.stress, t.duration).creep_strain;
            m.push_back(x);
        }
        return m;
    });
    EXPECT_FALSE(result.converged);
    EXPECT_EQ(result.steps.size(), 3u);
}

TEST(CreepSecant, RefusesBadTargetsAndFailedRuns) {
    CreepTargets t = example_targets(InitialJacobian::Analytic);
    const auto never = [](const std::vector<CreepPoint>&) -> std::vector<CreepMeasures> {
        throw std::logic_error("must not run");
    };
    auto bad = t;
    bad.tolerance = 0.0;
    EXPECT_THROW(calibrate_creep_secant(bad, never), InputError);
    bad = t;
    bad.fit.bond_modulus = -1.0;
    try {
        calibrate_creep_secant(bad, never);
        ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("E3"), std::string::npos) << e.what();
    }
    bad = t;
    bad.max_iterations = 0;
    EXPECT_THROW(calibrate_creep_secant(bad, never), InputError);
    // A run whose stage failed (no creep strain) stops the calibration with a SimulationError.
    EXPECT_THROW(calibrate_creep_secant(t, [](const std::vector<CreepPoint>& p) {
                     return std::vector<CreepMeasures>(p.size(), CreepMeasures{0.002, 0.0, -1.0});
                 }),
                 SimulationError);
}

TEST(CreepMapping, SplitsTheFittedModuliByTheShareOfBurgersContacts) {
    const auto f = example_fit();
    const double phi = 0.2, a = 1.5, v = 3.0;
    const DemCreepParameters p = map_bbm_to_dem(f, phi, a, v);
    // Read back: share x contact value / a gives the fitted macro value (the mapping's premise), to rounding.
    EXPECT_NEAR(p.bond_effective_modulus * (1 - phi) / a, f.bond_modulus, 1e-6);
    EXPECT_NEAR(p.kelvin_modulus * phi / a, f.burgers.kelvin_modulus, 1e-6);
    EXPECT_NEAR(p.maxwell_modulus * phi / a, f.burgers.maxwell_modulus, 1e-6);
    EXPECT_NEAR(p.kelvin_viscosity * phi / (a * v), f.burgers.kelvin_viscosity, 1e-2);
    EXPECT_NEAR(p.maxwell_viscosity * phi / (a * v), f.burgers.maxwell_viscosity, 1e-2);
    EXPECT_THROW(map_bbm_to_dem(f, 0.0, 1.0, 1.0), InputError);
    EXPECT_THROW(map_bbm_to_dem(f, 1.0, 1.0, 1.0), InputError);
}

TEST(CreepFitJson, ReadsValuesAndNamesTheMissingOrBadKey) {
    const auto fit = nlohmann::json::parse(R"({"E1": {"value": 2e8, "standard_error": 1e6}, "eta1": {"value": 2.9e12},
        "E2": 1e8, "eta2": {"value": 8e12}, "E3": {"value": 9.5e8}})");
    const auto p = read_bbm_fit(fit, "fit.json");
    EXPECT_EQ(p.burgers.kelvin_modulus, 2e8);
    EXPECT_EQ(p.burgers.maxwell_modulus, 1e8);
    EXPECT_EQ(p.bond_modulus, 9.5e8);
    auto burgers_fit = fit;
    burgers_fit.erase("E3");  // a Burgers fit has no E3
    try {
        read_bbm_fit(burgers_fit, "fit_burgers.json");
        ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("fit_burgers.json"), std::string::npos) << what;
        EXPECT_NE(what.find("\"E3\""), std::string::npos) << what;
    }
    auto negative = fit;
    negative["eta2"]["value"] = -8e12;
    try {
        read_bbm_fit(negative, "fit.json");
        ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("\"eta2\""), std::string::npos) << e.what();
    }
    auto text = fit;
    text["E1"] = "2e8";
    EXPECT_THROW(read_bbm_fit(text, "fit.json"), InputError);
}

TEST(ParallelRuns, ResultsFollowTheIndexNotTheFinishingOrder) {
    // Run 0 waits (up to 10 s, a guard, not a timing) until run 1 has started: it can only see that if
    // the two run at the same time, and then runs 1-3 finish before run 0. The results must still be
    // in index order.
    std::atomic<bool> started1{false}, overlapped{false};
    const auto results = run_concurrently<int>(4, 2, [&](std::size_t i) {
        if (i == 1) started1 = true;
        if (i == 0) {
            for (int w = 0; w < 10000 && !started1; ++w) std::this_thread::sleep_for(std::chrono::milliseconds(1));
            overlapped = started1.load();
        }
        return static_cast<int>(10 * i);
    });
    EXPECT_EQ(results, (std::vector<int>{0, 10, 20, 30}));
    EXPECT_TRUE(overlapped.load());
    // Errors: all runs finish, the lowest index's exception is the one rethrown.
    std::atomic<int> done{0};
    try {
        run_concurrently<int>(4, 2, [&](std::size_t i) -> int {
            ++done;
            if (i == 1) throw SimulationError("run 1");
            if (i == 3) throw InputError("run 3");
            return 0;
        });
        ADD_FAILURE() << "nothing thrown";
    } catch (const SimulationError& e) {
        EXPECT_STREQ(e.what(), "run 1");
    }
    EXPECT_EQ(done.load(), 4);
}

TEST(ParallelRuns, OutcomesCrossRanksWithTheirBitsAndTheirKind) {
    // What one rank sends the others (parallel_runs.hpp): a result's bytes, or an error with its kind
    // and message, read back as they were.
    struct Measures {
        double a, b;
    };
    const Measures m{0.1 + 0.2, -1e-300};
    Measures back{0.0, 0.0};
    std::exception_ptr error;
    detail::decode_outcome(detail::encode_outcome(&m, nullptr), back, error);
    EXPECT_FALSE(error);
    EXPECT_EQ(std::memcmp(&back, &m, sizeof m), 0);
    const auto kind_of = [&](std::exception_ptr thrown) -> std::string {
        std::exception_ptr e;
        detail::decode_outcome(detail::encode_outcome(&m, thrown), back, e);
        try {
            std::rethrow_exception(e);
        } catch (const InputError& x) {
            return std::string("input: ") + x.what();
        } catch (const SimulationError& x) {
            return std::string("simulation: ") + x.what();
        } catch (const std::exception& x) {
            return std::string("other: ") + x.what();
        }
    };
    EXPECT_EQ(kind_of(std::make_exception_ptr(InputError("bad key"))), "input: bad key");
    EXPECT_EQ(kind_of(std::make_exception_ptr(SimulationError("blew up"))), "simulation: blew up");
    EXPECT_EQ(kind_of(std::make_exception_ptr(std::logic_error("bug"))), "other: bug");
}

}  // namespace
}  // namespace creepdem::calibrate
