#pragma once
// LinearModel::update (linear.hpp) for four contacts at once, its Coulomb slip and a creep step's return
// mapping included (the linear model's BatchKernel, and the linear part of the parallel bond's):
// the same operations in the same order, lane by lane (engine/simd4.hpp), so the same bits. Used by the
// models built on the linear part (parallel_bond_batch.hpp).

#include "engine/batched_kernel.hpp"
#include "engine/models/linear.hpp"

namespace creepdem {

#if CREEPDEM_HAVE_AVX2_KERNELS
/// The linear part's new values for four contacts, not yet stored; `slip` marks the lanes whose
/// shear force reached the Coulomb limit, `slip_work` their frictional work of the step (>= 0).
struct LinearLanes {
    simd::m64x4 touching, slip;
    simd::f64x4 fn, fs, dashpot_energy, slip_work;
    simd::f64x4 dus_step;  ///< a creep step's return mapping: the Cold parts' new shear path
};

/// first: &states[0] of four consecutive contacts; stride: the size of one state (the linear part may
/// be a member of a larger state); cold_first, cold_stride: their Cold parts (read in a creep step's
/// return mapping only).
CREEPDEM_AVX2_INLINE LinearLanes linear_lanes(const LinearModel::State* first, std::size_t stride,
                                              const LinearModel::Cold* cold_first, std::size_t cold_stride,
                                              const ContactKinematics4& k) {
    using namespace simd;
    LinearLanes r;
    r.slip = m64x4{0, 0, 0, 0};
    r.slip_work = broadcast(0.0);
    r.dus_step = broadcast(0.0);
    // Open (overlap <= 0): no force and the dashpot energy unchanged; the negation of the scalar
    // test, so that a NaN overlap takes the same branch in both.
    r.touching = ~(k.overlap <= broadcast(0.0));
    const f64x4 fn_spring = strided(&first->kn, stride) * k.overlap;
    const f64x4 fn_dashpot = -strided(&first->cn, stride) * k.vn;
    const f64x4 energy = strided(&first->dashpot_energy, stride);
    r.dashpot_energy = select(r.touching, energy + fn_dashpot * (-k.vn) * k.dt, energy);
    const f64x4 ks = strided(&first->ks, stride);
    const f64x4 limit = strided(&first->mu, stride) * fn_spring;
    r.fn = select(r.touching, fn_spring + fn_dashpot, broadcast(0.0));
    if (k.return_mapping) {
        // From the force committed when the creep step began, its slip booked at the step's end
        // (linear.hpp): fs = clamp(fs_start - ks dus_step, -limit, limit), clamp as libstdc++'s
        // min(max(v, lo), hi). An open contact keeps its path only if it touched when the step began.
        const f64x4 dus_step = strided(&cold_first->dus_step, cold_stride);
        const m64x4 closed_at_start = nonzero_strided(&cold_first->closed_at_start, cold_stride);
        r.dus_step = select(r.touching | closed_at_start, dus_step + k.dus, broadcast(0.0));
        const f64x4 v = strided(&cold_first->fs_start, cold_stride) - ks * r.dus_step;
        const f64x4 at_least = select(v < -limit, -limit, v);
        r.fs = select(r.touching, select(limit < at_least, limit, at_least), broadcast(0.0));
        return r;
    }
    const f64x4 fs_old = strided(&first->fs, stride);
    const f64x4 fs = fs_old - ks * k.dus;
    r.slip = r.touching & ((fs > limit) | (fs < -limit));
    r.fs = select(r.touching, fs, broadcast(0.0));
    if (any(r.slip)) {  // the slip of linear.hpp: the force capped at the limit, the mean force's work over the slip
        const f64x4 capped = select(fs > broadcast(0.0), limit, -limit);
        const f64x4 elastic_dus = -(capped - fs_old) / ks;
        const f64x4 work = broadcast(0.5) * (fs_old + capped) * (k.dus - elastic_dus);
        r.slip_work = select(work < broadcast(0.0), -work, work);
        r.fs = select(r.slip, capped, r.fs);
    }
    return r;
}

/// cold_first, cold_stride: the Cold parts of the same four contacts (their slip energy, or in a return
/// mapping their shear path).
CREEPDEM_AVX2_INLINE void store_linear_lanes(LinearModel::State* first, std::size_t stride, LinearModel::Cold* cold_first,
                                             std::size_t cold_stride, const ContactKinematics4& k, const LinearLanes& r) {
    simd::set_strided(&first->fn, stride, r.fn);
    simd::set_strided(&first->fs, stride, r.fs);
    simd::set_strided(&first->dashpot_energy, stride, r.dashpot_energy);
    if (k.return_mapping) {
        simd::set_strided(&cold_first->dus_step, cold_stride, r.dus_step);
        return;
    }
    for (int l = 0; l < 4; ++l) {  // the Cold column only where a contact slipped, as the scalar kernel
        if (!r.slip[l]) continue;
        auto* cold = reinterpret_cast<LinearModel::Cold*>(reinterpret_cast<char*>(cold_first) + static_cast<std::size_t>(l) * cold_stride);
        cold->slip_energy += r.slip_work[l];
    }
}

/// The linear model's own table (the unbonded contacts: a specimen's genesis, the dense bench).
template <>
struct BatchKernel<LinearModel> {
    static constexpr bool available = true;
    CREEPDEM_AVX2_INLINE static bool update(LinearModel::State* s, LinearModel::Cold* c, const ContactKinematics4& k, bool,
                                            ContactForce4& f) {
        const LinearLanes lin = linear_lanes(s, sizeof(LinearModel::State), c, sizeof(LinearModel::Cold), k);
        store_linear_lanes(s, sizeof(LinearModel::State), c, sizeof(LinearModel::Cold), k, lin);
        f = {lin.fn, lin.fs, simd::broadcast(0.0)};  // the scalar kernel returns {fn, fs, 0.0}, or {} when open
        return true;
    }
};
#endif

}  // namespace creepdem
