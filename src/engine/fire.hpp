#pragma once
// FIRE relaxation to quasi-static equilibrium (Bitzek, Koskinen, Gaehler, Moseler & Gumbsch 2006,
// "Structural relaxation made simple", PRL 97, 170201; docs/theory/physical-time-creep.md §4).
//
// The World's own cycle (central differences, local damping switched off) is the MD integrator; after
// each cycle the velocities are mixed towards the force direction (and the cycle's move redone with
// the mixed velocity, so that the contacts' incremental laws see the displacement actually made),
//     v <- (1 - a) v + a |v| F/|F|,
// while the power P = F.v is positive; after N_min such cycles dt grows by f_inc (up to dt_max, the
// World's automatic timestep: in DEM the gain is near-critical damping, not a larger step) and a
// shrinks by f_a. When P <= 0 every velocity is zeroed, dt shrinks by f_dec and a is reset. Rotations
// are mixed with their own norms (they have other units); the power adds both.
//
// A platen can be force-controlled inside the solve: it follows a servo, v = 0.5 err/(k_w dt) (the
// PFC servo of engine/servo.hpp: half the force error removed per cycle, k_w its contact
// stiffness), outside FIRE's power and mixing. Measured on a bonded lattice: a platen given a
// fictitious mass and made a FIRE degree of freedom took 4-8x more cycles (its slow mode kept the power
// flipping sign). The grains keep their masses unless density_scaling is set: only the equilibrium
// matters, and FIRE's gain is near-critical damping at the World's timestep. The physical clock does
// not advance: world.time() is held, so cracks logged during a solve carry the physical time.
//
// Converged when the unbalanced ratio, mean over grains of (|F| + |M|/R) / mean contact force (PFC's
// "average ratio" with the moments added: bonded grains can balance their forces long before their
// moments), and the platen's relative force error are both below the tolerance: scale-free, so the
// same tolerance means the same thing for any stiffness or load. F and M are the net force and moment
// of the cycle's force evaluation (ParticleStore::fx, fy, moment, stored by the World's cycle).
// Results are bit-identical for any thread count: the World's cycle is, and the global sums are taken
// over fixed blocks in a fixed order.

#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "engine/world.hpp"

namespace creepdem {

struct FireSettings {
    double tolerance = 1e-6;             ///< unbalanced-force ratio and platen relative error [-]
    std::uint64_t max_cycles = 500000;   ///< give up after this many cycles
    std::uint64_t check_every = 10;      ///< cycles between convergence checks
    int n_min = 5;                       ///< FIRE N_min (Bitzek 2006)
    double f_inc = 1.1;                  ///< dt growth factor
    double f_dec = 0.5;                  ///< dt cut on an uphill step
    double alpha_start = 0.1;            ///< initial mixing a
    double f_alpha = 0.99;               ///< a shrink factor
    double dt_min_fraction = 0.02;       ///< dt never falls below this x dt_max
    /// The platen's (and side walls') relative force error at convergence; < 0: `tolerance`. +infinity
    /// converges on the grains alone (the platen still follows its servo).
    double platen_tolerance = -1.0;
    /// Fictitious masses (docs/theory/physical-time-creep.md §4: masses are fictitious in an
    /// equilibrium solve, so density scaling is legitimate there): every grain gets the mass and inertia
    /// that put its own critical timestep at the World's smallest one, m_i = k_i dt_c^2 (never more
    /// than its real mass), so large grains stop lagging behind the small ones that set dt.
    bool density_scaling = false;
};

/// A first guess for the solve (a predictor): every free grain starts displaced by (dx, dy, dtheta)
/// and the platen by platen_dy, at rest. The contacts see the move as an increment, as if the grains
/// had made it in one cycle.
struct FireWallMove {
    std::uint32_t wall = 0;
    double dy = 0.0;  ///< [m]
};
struct FireStart {
    std::vector<double> dx, dy, dtheta;  ///< per grain [m], [m], [rad]
    double platen_dy = 0.0;              ///< [m]
    /// Walls held fixed in the solve that move by dy inside its first cycle, as the platen does (a
    /// displacement-controlled load increment: the contacts see the move as an increment).
    std::vector<FireWallMove> wall_moves = {};
};

/// A side wall held by a horizontal force inside the solve (a confining stress): equilibrium is
/// wall.force.x + applied_force_x = 0, under the same servo as the platen.
struct FireSideWall {
    std::uint32_t wall = 0;
    double applied_force_x = 0.0;  ///< [N], e.g. +sigma_3 H t for a left wall pressing towards +x
};

/// A wall held by a force inside the solve: equilibrium is wall.force.y + applied_force_y = 0.
struct FirePlaten {
    std::uint32_t wall = 0;
    double applied_force_y = 0.0;  ///< [N], e.g. -sigma A for a top platen pressing down
    /// Coarse axial correction (fire.cpp), off when axial_stiffness = 0: the specimen's axial
    /// stiffness E A / H [N/m] between this platen and the base wall, applied coarse_interval cycles
    /// after the last correction, or as soon as the grains have settled with the platen's error left,
    /// with this gain.
    double axial_stiffness = 0.0;
    std::uint32_t base_wall = 0;
    std::uint64_t coarse_interval = 0;
    double coarse_gain = 1.0;
    /// Also correct as soon as a check finds the grains settled with the platen's error above its
    /// tolerance (fire.cpp). Always on in the solvers (so not in checkpoints); off only to compare.
    bool coarse_when_settled = true;
    /// The solve stops (FireResult::collapsed) once the platen has moved below this height [m]: a
    /// specimen that collapses has no equilibrium to find.
    double collapse_y = -std::numeric_limits<double>::infinity();
    /// Side walls held by forces too (a confined specimen); their relative force errors count in the
    /// convergence test like the platen's.
    std::vector<FireSideWall> side_walls = {};
};

struct FireResult {
    bool converged = false;
    std::uint64_t cycles = 0;
    double ratio = 0.0;          ///< unbalanced ratio (forces and moments) at the last check [-]
    double platen_error = 0.0;   ///< |wall.force.y + applied| / |applied| at the end (the worst of the walls) [-]
    bool collapsed = false;      ///< stopped because the platen passed FirePlaten::collapse_y
};

/// Relaxes the World to equilibrium from rest (velocities are zeroed first and at the end), from the
/// current positions or, with `start`, from the positions displaced by it. The World's damping,
/// timestep setting, masses and time are restored afterwards.
FireResult fire_relax(World& world, const FireSettings& settings, std::optional<FirePlaten> platen = std::nullopt,
                      const FireStart* start = nullptr);

}  // namespace creepdem
