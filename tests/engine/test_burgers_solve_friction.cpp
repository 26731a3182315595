// Friction of a Burgers contact inside the physical-time solver's solves (engine/models/burgers.hpp,
// creep_step_update; docs/creep-physical-time.md, "Friction in the solves"), dashpots locked (h = 0):
// in a load change or cascade (TrialStep::Cascade) the shear force follows the solve's path, so a
// closed loop of displacements can only absorb energy; in a creep step (ReturnMapping) it is the Coulomb
// cap of the total increment, a function of the end state that is not conservative. All values below
// are worked out by hand for Km = 1e7 N/m in both directions and mu = 0.5.
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>

#include "engine/models/burgers.hpp"
#include "engine/models/burgers_creep_step.hpp"

namespace creepdem {
namespace burgers_solve_friction {  // named: the unity build puts this file beside others

constexpr double kKm = 1.0e7;  // Maxwell spring [N/m], both directions
constexpr BurgersDirection kNetwork{1.0e7, 6.0e4, kKm, 6.0e5};

struct Leg {
    double dun, dus;  // total normal and shear displacement of the leg [m]
};

struct LoopResult {
    BurgersModel::State state;
    double work = 0.0;  // done on the contact: sum of the trapezoidal force x increment, both directions [J]
};

// A contact touched at 1 um overlap (fn = 10 N, fs = 0), then a solve with the clock frozen driven
// along the legs in 1000 equal increments each.
LoopResult drive(TrialStep mode, std::initializer_list<Leg> legs) {
    BurgersModel::Params p;
    p.normal = kNetwork;
    p.shear = kNetwork;
    p.friction = 0.5;
    ContactGeometry g{1e-3, 1e-3, 1e-5, 1.0, false, -1e-6};
    LoopResult r{BurgersModel::create(p, g), 0.0};
    ContactKinematics k{1.0, 0.0, 1e-6, 0.0, 0.0, 0.0, 0.0, 0.0};
    BurgersModel::update(r.state, k, 1e-6);  // first touch: fn = Km overlap = 10 N
    burgers_begin_creep_step(r.state, 0.0);
    k.trial = mode;
    constexpr int kIncrements = 1000;
    for (const Leg& leg : legs) {
        k.dun = leg.dun / kIncrements;
        k.dus = leg.dus / kIncrements;
        for (int i = 0; i < kIncrements; ++i) {
            const double fn0 = r.state.fn, f0 = -r.state.fs;  // network shear force f = -fs, driven by dus
            BurgersModel::update(r.state, k, 1e-9);
            r.work += 0.5 * (fn0 + r.state.fn) * k.dun + 0.5 * (f0 - r.state.fs) * k.dus;
        }
    }
    return r;
}

// The loop: normal unloaded by 0.5 um (fn 10 -> 5 N, cap 2.5 N), sheared +1 um, normal reloaded (cap
// 5 N), sheared back -1 um. The normal network is elastic, so its legs cancel; the shear legs decide.
constexpr std::initializer_list<Leg> kLoop = {{-0.5e-6, 0.0}, {0.0, 1.0e-6}, {0.5e-6, 0.0}, {0.0, -1.0e-6}};

// One increment's kink at the cap is off the trapezoid by at most Km du^2 / 2 = 5e-12 J, against works
// of 1e-6 J: 1e-5 relative covers the few kinks and the rounding of 4,000 sums.
constexpr double kTolerance = 1e-5;

TEST(BurgersSolveFriction, InALoadChangeAClosedLoopAbsorbsEnergyAndTheSlipIsBooked) {
    const LoopResult r = drive(TrialStep::Cascade, kLoop);
    // Shear out at the low cap: elastic to 2.5 N over 0.25 um (0.3125 uJ), slip 0.75 um at 2.5 N
    // (1.875 uJ). Reloading the normal leaves f = 2.5 N (no shear increment) under a 5 N cap. Back:
    // elastic 2.5 -> -5 N over 0.75 um (0.9375 uJ), slip 0.25 um at -5 N (1.25 uJ). Work 4.375 uJ; the
    // shear spring keeps 5^2/(2 Km) = 1.25 uJ and the slip dissipated 3.125 uJ; fs = +5 N at the end.
    EXPECT_NEAR(r.state.fn, 10.0, 1e-9);
    EXPECT_NEAR(r.state.fs, 5.0, 1e-9);
    EXPECT_NEAR(r.work, 4.375e-6, kTolerance * 4.375e-6);
    EXPECT_NEAR(r.state.slip_energy, 3.125e-6, kTolerance * 3.125e-6);
    const double stored = 5.0 * 5.0 / (2.0 * kKm);
    EXPECT_NEAR(r.work, r.state.slip_energy + stored, kTolerance * r.work);  // energy balance
    BurgersModel::State ended = r.state;
    burgers_end_creep_step(ended);
    EXPECT_EQ(ended.slip_energy, r.state.slip_energy);  // booked once, in the solve
    EXPECT_EQ(ended.fs, r.state.fs);
}

TEST(BurgersSolveFriction, InACreepStepTheSameLoopGivesEnergyBack) {
    // The return mapping caps the total shear increment: back at 1 um with the normal reloaded,
    // f = min(Km 1 um, 5 N) = 5 N; the way back releases 5 N over 0.5 um and the elastic 0.5 um
    // (3.75 uJ) against 2.1875 uJ put in on the way out: -1.5625 uJ, energy made by the law. This is
    // why a load change does not use it (FIRE circulated a grain held by sliding contacts).
    const LoopResult r = drive(TrialStep::ReturnMapping, kLoop);
    EXPECT_NEAR(r.state.fs, 0.0, 1e-9);  // the total increment is zero: back to the start state
    EXPECT_NEAR(r.work, -1.5625e-6, kTolerance * 1.5625e-6);
}

TEST(BurgersSolveFriction, InALoadChangeAReversalUnloadsFromTheCap) {
    // Out by 2 um at fn = 10 N (cap 5 N), back by 0.75 um. Path: -f from the cap 5 - 7.5 = -2.5 N.
    // Mapped: the total 1.25 um puts the trial at 12.5 N, capped at 5 N: the reversal is lost.
    const LoopResult path = drive(TrialStep::Cascade, {{0.0, 2.0e-6}, {0.0, -0.75e-6}});
    const LoopResult mapped = drive(TrialStep::ReturnMapping, {{0.0, 2.0e-6}, {0.0, -0.75e-6}});
    EXPECT_NEAR(-path.state.fs, -2.5, 1e-9);
    EXPECT_NEAR(-mapped.state.fs, 5.0, 1e-9);
}

}  // namespace burgers_solve_friction
}  // namespace creepdem
