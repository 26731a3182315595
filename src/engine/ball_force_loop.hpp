#pragma once
// The ball-ball force loop of one model table (World::compute_forces, world_step.inl): the kinematics
// of each contact from its grains, the model's kernel, the contact's force slot. Contact by contact
// (ball_contact_force), or four at a time where the model has a batched kernel and the processor AVX2
// (batched_ball_force_loop; docs/dev/batched-kernels.md), with the same bits either way.

#include <cstddef>
#include <cstdint>

#include "engine/batched_kernel.hpp"
#include "engine/broad_phase.hpp"
#include "engine/contact_kinematics.hpp"
#include "engine/contact_table.hpp"
#include "engine/models/contact_model.hpp"
#include "engine/parallel.hpp"

namespace creepdem {

/// The grains' arrays a ball-ball force loop reads.
struct GrainArrays {
    const double *x, *y, *vx, *vy, *omega, *radius;
};

/// Contact k of a table: its kinematics, the model's update and its force slot. Returns whether it
/// left a crack to log (crack.hpp).
template <class M>
[[gnu::always_inline]] inline bool ball_contact_force(std::ptrdiff_t k, const ContactPair* pairs, typename M::State* states,
                                                      ColdStateOf<M>* colds, ForceSlot* out, const GrainArrays g,
                                                      double dt, bool may_break, TrialStep trial) {
    const std::uint32_t i = pairs[k].i, j = pairs[k].j;
    const PairGeometry geo = pair_geometry(g.x[i], g.y[i], g.radius[i], g.x[j], g.y[j], g.radius[j]);
    const double nx = geo.nx, ny = geo.ny;  // t = (-ny, nx)
    const double ai = geo.arm1, aj = geo.arm2;
    const double dvx = g.vx[j] - g.vx[i], dvy = g.vy[j] - g.vy[i];
    ContactKinematics kin;
    kin.nx = nx;
    kin.ny = ny;
    kin.overlap = geo.overlap;
    kin.vn = dvx * nx + dvy * ny;
    kin.vs = -dvx * ny + dvy * nx - (g.omega[j] * aj + g.omega[i] * ai);
    kin.dun = -kin.vn * dt;
    kin.dus = kin.vs * dt;
    kin.dtheta = (g.omega[j] - g.omega[i]) * dt;
    kin.bonds_may_break = may_break;
    kin.trial = trial;
    const ContactForce f = update_contact<M>(states[k], colds[k], kin, dt);
    // Force on j = fn n + fs t; moments from the arms: M_i = -a_i fs, M_j = -a_j fs.
    out[k] = {f.fn * nx - f.fs * ny, f.fn * ny + f.fs * nx, {-ai * f.fs - f.moment, -aj * f.fs + f.moment}};
    if constexpr (ReportsCracks<M>) return M::crack_pending(states[k]);
    else return false;
}

#if CREEPDEM_HAVE_AVX2_KERNELS
/// The whole table four contacts at a time (its last count % 4 contact by contact), on `threads`
/// threads; returns whether any contact left a crack to log. Only on a processor with AVX2.
template <HasBatchKernel M>
CREEPDEM_AVX2 int batched_ball_force_loop(std::ptrdiff_t count, const ContactPair* pairs, typename M::State* states,
                                          ColdStateOf<M>* colds, ForceSlot* out, const GrainArrays g, double dt,
                                          bool may_break, TrialStep trial, int threads) {
    using namespace simd;
    int broke = 0;
    const std::ptrdiff_t blocks = count / 4;
#pragma omp parallel for num_threads(threads) schedule(static) if (count > kMinParallelItems) reduction(| : broke) \
    firstprivate(pairs, states, colds, out, g, dt, may_break, trial)
    for (std::ptrdiff_t b = 0; b < blocks; ++b) {
        const std::ptrdiff_t k = 4 * b;
        for (std::ptrdiff_t ahead = 0; ahead < 4; ++ahead) prefetch_lines(states, k + kStatePrefetchDistance + ahead);
        const std::uint32_t bi[4] = {pairs[k].i, pairs[k + 1].i, pairs[k + 2].i, pairs[k + 3].i};
        const std::uint32_t bj[4] = {pairs[k].j, pairs[k + 1].j, pairs[k + 2].j, pairs[k + 3].j};
        // pair_geometry and the kinematics of ball_contact_force, in its order.
        const f64x4 dx = gather(g.x, bj) - gather(g.x, bi), dy = gather(g.y, bj) - gather(g.y, bi);
        const f64x4 dist = simd::sqrt(dx * dx + dy * dy);
        const f64x4 ri = gather(g.radius, bi), rj = gather(g.radius, bj);
        const f64x4 overlap = ri + rj - dist;
        const f64x4 nx = dx / dist, ny = dy / dist;
        const f64x4 ai = ri - broadcast(0.5) * overlap, aj = rj - broadcast(0.5) * overlap;
        const f64x4 dvx = gather(g.vx, bj) - gather(g.vx, bi), dvy = gather(g.vy, bj) - gather(g.vy, bi);
        const f64x4 wi = gather(g.omega, bi), wj = gather(g.omega, bj);
        const f64x4 vdt = broadcast(dt);
        ContactKinematics4 kin;
        kin.nx = nx;
        kin.ny = ny;
        kin.overlap = overlap;
        kin.vn = dvx * nx + dvy * ny;
        const f64x4 vs = -dvx * ny + dvy * nx - (wj * aj + wi * ai);
        kin.dun = -kin.vn * vdt;
        kin.dus = vs * vdt;
        kin.dtheta = (wj - wi) * vdt;
        kin.dt = dt;
        kin.return_mapping = trial == TrialStep::ReturnMapping;
        ContactForce4 f;
        if (BatchKernel<M>::update(states + k, colds + k, kin, may_break, f)) {
            f64x4 rows[4];
            transpose(f.fn * nx - f.fs * ny, f.fn * ny + f.fs * nx, -ai * f.fs - f.moment, -aj * f.fs + f.moment, rows);
            static_assert(sizeof(ForceSlot) == sizeof(f64x4));
            for (int l = 0; l < 4; ++l) std::memcpy(&out[k + l], &rows[l], sizeof(ForceSlot));
        } else {
            for (std::ptrdiff_t l = 0; l < 4; ++l)
                broke |= ball_contact_force<M>(k + l, pairs, states, colds, out, g, dt, may_break, trial) ? 1 : 0;
        }
    }
    for (std::ptrdiff_t k = 4 * blocks; k < count; ++k)
        broke |= ball_contact_force<M>(k, pairs, states, colds, out, g, dt, may_break, trial) ? 1 : 0;
    return broke;
}
#endif

}  // namespace creepdem
