#pragma once
// What a contact model sees of a contact, and what it returns. Computed once per contact per step by
// the engine (world_step.inl); the models are pure functions of these (the LAMMPS *_kernel.h idea).
//
// Frame: n points from body 1 (ball i, or the wall) to body 2 (ball j); t = (-n.y, n.x).
// Sign conventions (PFC): overlap > 0 when touching; the normal force fn > 0 is compressive (it pushes
// body 2 along +n); fs is the shear force on body 2 along +t; moment is a moment on body 2 (body 1 gets
// -moment), used by bonds only.

#include <cmath>
#include <limits>

namespace creepdem {

/// Where two disks meet (docs/engine.md "One cycle"): the unit normal from body 1 to body 2, the
/// overlap R1 + R2 - d (> 0 when touching) and the arms R - overlap/2 from each centre to the contact
/// point, from their distance d. The one place this is computed: the force loop and the crack log use
/// pair_geometry (d by sqrt), so a crack sits where its bond's forces acted, to the bit; the contact
/// views use pair_geometry_hypot.
struct PairGeometry {
    double nx, ny;      ///< unit normal, body 1 -> body 2
    double overlap;     ///< [m]
    double arm1, arm2;  ///< centre of body 1 (2) to the contact point [m]
};

inline PairGeometry pair_geometry_at(double dx, double dy, double dist, double r1, double r2) {
    const double overlap = r1 + r2 - dist;
    return {dx / dist, dy / dist, overlap, r1 - 0.5 * overlap, r2 - 0.5 * overlap};
}

inline PairGeometry pair_geometry(double x1, double y1, double r1, double x2, double y2, double r2) {
    const double dx = x2 - x1, dy = y2 - y1;
    return pair_geometry_at(dx, dy, std::sqrt(dx * dx + dy * dy), r1, r2);
}

/// The same with d = hypot(dx, dy), which differs from the force loop's sqrt in the last bit: the
/// rounding of the contact views and the energies. Every recorded specimen was made with it (genesis
/// reads the views' overlaps), and with the views on sqrt the paper's 10,282-grain specimen came out
/// another packing (ResultHash.PaperSpecimenGenesis).
inline PairGeometry pair_geometry_hypot(double x1, double y1, double r1, double x2, double y2, double r2) {
    const double dx = x2 - x1, dy = y2 - y1;
    return pair_geometry_at(dx, dy, std::hypot(dx, dy), r1, r2);
}

/// A disk of radius r centred at (cx, cy) on a wall whose closest point to the centre is (qx, qy): the
/// unit normal from the wall to the disk, the overlap r - d and the disk's arm to the contact point.
struct WallGeometry {
    double nx, ny;   ///< unit normal, wall -> disk
    double overlap;  ///< [m]
    double arm;      ///< [m]
};

inline WallGeometry wall_geometry(double cx, double cy, double r, double qx, double qy) {
    const double dx = cx - qx, dy = cy - qy;
    const double dist = std::sqrt(dx * dx + dy * dy);
    const double overlap = r - dist;
    return {dx / dist, dy / dist, overlap, r - 0.5 * overlap};
}

/// Fixed geometry of a contact when it is created (used to derive per-contact constants such as
/// kn = A E*/L of the deformability method).
struct ContactGeometry {
    double radius1;       ///< [m]; +infinity for a wall
    double radius2;       ///< [m]
    double mass_eff;      ///< m1 m2 / (m1 + m2) [kg]; m2 for a wall
    double thickness;     ///< out-of-plane thickness t [m]
    bool with_wall;       ///< body 1 is a wall
    double gap;           ///< surface gap at creation [m] (< 0 when overlapping)
};

/// How the contact laws are evaluated in a solve of the physical-time solver (World::set_trial_step;
/// docs/creep-physical-time.md, "Friction in the solves").
enum class TrialStep : unsigned char {
    None,           ///< explicit cycling: every law cycle by cycle
    Cascade,        ///< a load change or a cascade, clock frozen: the Burgers networks elastic from the
                    ///< committed state (dashpots locked); friction follows the solve's path, cycle by cycle
    ReturnMapping,  ///< a creep step: every path-dependent law (friction, the Burgers networks) from the
                    ///< state committed when the step began plus the total increment
};

struct ContactKinematics {
    double nx, ny;        ///< unit normal, body 1 -> body 2
    double overlap;       ///< R1 + R2 - distance [m]; > 0 when touching
    double vn;            ///< relative normal velocity of the contact point [m/s], > 0 separating
    double vs;            ///< relative shear velocity of body 2 w.r.t. body 1 along t [m/s]
    double dun;           ///< overlap increment over the step [m] (= -vn dt)
    double dus;           ///< shear displacement increment along t [m] (= vs dt)
    double dtheta;        ///< relative rotation increment (omega2 - omega1) dt [rad]
    bool bonds_may_break = true;  ///< false while the World suspends parallel-bond failure (World::set_bond_failure)
    /// The solve of the physical-time solver this update is part of (World::set_trial_step); None in
    /// explicit cycling. With ReturnMapping the solver's pseudo-path does not enter the result
    /// (docs/theory/physical-time-creep.md §6, Pitfall 7).
    TrialStep trial = TrialStep::None;
};

struct ContactForce {
    double fn = 0.0;      ///< normal force on body 2 along +n [N] (> 0 compressive)
    double fs = 0.0;      ///< shear force on body 2 along +t [N]
    double moment = 0.0;  ///< extra moment on body 2 [N m] (body 1 gets -moment)
};

inline constexpr double kInfiniteRadius = std::numeric_limits<double>::infinity();

}  // namespace creepdem
