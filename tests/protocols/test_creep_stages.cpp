// Stage analysis of creep records with known shapes.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "protocols/creep_stages.hpp"

namespace creepdem {
namespace {

struct Record {
    std::vector<double> t, e;
};

// An elastic jump at sample 1, then strain(t) = f(t).
template <class F>
Record make(F f, double jump, int n = 400, double T = 100.0) {
    Record r;
    r.t.push_back(0.0);
    r.e.push_back(0.0);
    for (int k = 1; k <= n; ++k) {
        const double t = T * k / n;
        r.t.push_back(t);
        r.e.push_back(jump + f(t - T / n));
    }
    return r;
}

TEST(CreepStages, WindowedRateIsExactOnStraightLines) {
    std::vector<double> t, e;
    for (int k = 0; k < 50; ++k) {
        t.push_back(0.1 * k);
        e.push_back(3e-6 * 0.1 * k + 1e-3);
    }
    for (double r : windowed_rate(t, e, 4)) EXPECT_NEAR(r, 3e-6, 1e-15);
}

TEST(CreepStages, KelvinCreepIsAttenuatedOnly) {
    // Bounded exponential creep (Kelvin element, tau = 10 s over 100 s): rate falls by e^10.
    const auto r = make([](double t) { return 1e-4 * (1.0 - std::exp(-t / 10.0)); }, 1e-3);
    const auto a = analyse_stage(r.t, r.e, 1);
    EXPECT_NEAR(a.instantaneous_strain, 1e-3, 1e-15);
    EXPECT_NEAR(a.creep_strain, 1e-4 * (1.0 - std::exp(-(100.0 - 0.25) / 10.0)), 1e-12);
    EXPECT_TRUE(a.phases.attenuated);
    EXPECT_FALSE(a.phases.accelerated);
    EXPECT_GT(a.min_strain_rate, 0.0);
}

TEST(CreepStages, BurgersCreepIsAttenuatedThenSteady) {
    // Kelvin (tau = 5 s) plus a constant rate: the rate falls to the steady value and stays there.
    const auto r = make([](double t) { return 1e-4 * (1.0 - std::exp(-t / 5.0)) + 2e-7 * t; }, 1e-3);
    const auto a = analyse_stage(r.t, r.e, 1);
    EXPECT_TRUE(a.phases.attenuated);
    EXPECT_TRUE(a.phases.steady);
    EXPECT_FALSE(a.phases.accelerated);
    EXPECT_NEAR(a.min_strain_rate, 2e-7, 0.05 * 2e-7);
    EXPECT_EQ(a.phases.describe(), "attenuated+steady");
}

TEST(CreepStages, TertiaryCreepIsAccelerated) {
    // Steady creep then a runaway in the last fifth of the stage.
    const auto r = make([](double t) { return 2e-7 * t + (t > 80.0 ? 1e-6 * std::pow(t - 80.0, 2.0) : 0.0); }, 1e-3);
    const auto a = analyse_stage(r.t, r.e, 1);
    EXPECT_TRUE(a.phases.accelerated);
    EXPECT_GT(a.final_strain_rate, 3.0 * a.min_strain_rate);
}

TEST(CreepStages, AServoOvershootIsInstantaneousStrainNotNegativeCreep) {
    // A load step whose servo reaches the stress while the specimen still moves: the strain overshoots its
    // elastic value e_eq by a and comes back, a damped oscillation of period P = 4 s decaying on P/8
    // (strong damping, as local damping 0.7): e = e_eq + a exp(-8t/P) cos(2 pi t/P) from the held sample.
    // Its first minimum is at t = (P/2pi)(pi - atan(4/pi)) = 0.355 P, undershooting by
    // a exp(-2.84) |cos(2.23)| = 0.035 a. Without creep (a bond-only specimen) the stage's creep must
    // therefore be that small rebound, not the -a of reading the strain inside the overshoot.
    const double e_eq = 1e-3, a = 2e-5, P = 4.0;
    auto overshoot = [&](double t) { return a * std::exp(-t / (P / 8)) * std::cos(2 * std::numbers::pi * t / P); };
    const auto elastic = make([&](double t) { return overshoot(t); }, e_eq);
    const auto pbm = analyse_stage(elastic.t, elastic.e, 1);
    EXPECT_GT(pbm.settled_index, 1u);
    EXPECT_NEAR(pbm.instantaneous_strain, e_eq, 0.04 * a);
    EXPECT_LT(std::abs(pbm.creep_strain), 0.04 * a);
    // With Kelvin creep on top (1e-4 (1 - exp(-t/10 s)), as fast as the decaying overshoot early on) the
    // minimum comes earlier, where part of the overshoot is left: the creep of the stage is then within
    // a/2 of the whole Kelvin creep, where reading inside the overshoot misses it by a.
    auto kelvin = [](double t) { return 1e-4 * (1.0 - std::exp(-t / 10.0)); };
    const auto bbm = make([&](double t) { return overshoot(t) + kelvin(t); }, e_eq);
    const auto an = analyse_stage(bbm.t, bbm.e, 1);
    EXPECT_GT(an.settled_index, 1u);
    EXPECT_LT(std::abs(an.creep_strain - kelvin(100.0 - 0.25)), 0.5 * a);
    EXPECT_GT(std::abs((bbm.e.back() - bbm.e[1]) - kelvin(100.0 - 0.25)), 0.99 * a);  // the held sample's reading
}

TEST(CreepStages, CreepWithSamplingNoiseHasNoOvershoot) {
    // Monotone creep with a deterministic +-1e-9 wobble on every sample: no overshoot, so the
    // instantaneous part ends at the held sample itself.
    auto wobble = [](double t) { return 1e-9 * std::sin(37.0 * t); };
    const auto r = make([&](double t) { return 1e-4 * (1.0 - std::exp(-t / 10.0)) + wobble(t); }, 1e-3);
    EXPECT_EQ(settled_index(r.e, 1, 5), 1u);
    const auto a = analyse_stage(r.t, r.e, 1);
    EXPECT_EQ(a.settled_index, 1u);
    EXPECT_NEAR(a.instantaneous_strain, 1e-3 + wobble(0.0), 1e-15);
}

}  // namespace
}  // namespace creepdem
