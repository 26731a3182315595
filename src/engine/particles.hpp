#pragma once
// Particle state as a structure of arrays (SoA): every hot loop streams the few arrays it needs.
//
// Hot per-particle data (read or written every step): x, y, vx, vy, omega, theta (6 doubles),
// radius, inv_mass, inv_inertia (3): 72 bytes per particle. The integration loop gathers each
// particle's force and moment from the contact force slots and also stores them (fx, fy, moment:
// written every step, read only by outputs and the Python API).
// Cold data (group id, user id) sits in separate arrays that only set-up and output read.

#include <cstdint>
#include <vector>

namespace creepdem {

struct ParticleStore {
    // Hot state, SI units.
    std::vector<double> x, y;          ///< centre position [m]
    std::vector<double> vx, vy;        ///< velocity [m/s] (mid-step, leapfrog)
    std::vector<double> theta;         ///< rotation [rad]
    std::vector<double> omega;         ///< angular velocity [rad/s]
    std::vector<double> radius;        ///< [m]
    std::vector<double> inv_mass;      ///< 1/m [1/kg]; 0 = fixed particle
    std::vector<double> inv_inertia;   ///< 1/I [1/(kg m^2)]; disk: I = m R^2 / 2
    // Written by the law of motion, read by nobody in the step: the last step's unbalanced force [N]
    // and moment [N m] on each particle, contacts + gravity, before local damping (PFC's
    // ball.force.unbal; a fixed particle: its contacts only); 0 before the first step.
    std::vector<double> fx, fy, moment;
    // Cold data.
    std::vector<double> density;       ///< [kg/m^3]
    std::vector<std::uint32_t> group;  ///< user group id (e.g. radius class of the BBM)
    std::vector<std::uint32_t> id;     ///< stable user id (survives reordering)

    std::size_t size() const { return x.size(); }
};

}  // namespace creepdem
