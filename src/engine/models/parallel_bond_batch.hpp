#pragma once
// ParallelBondModel::update (parallel_bond.hpp) for four contacts at once (engine/batched_kernel.hpp):
// the linear part with its slip (linear_batch.hpp), the bond's increments and its strength test, in the
// scalar kernel's order lane by lane, so with its bits. Four contacts in which no bond breaks (almost
// every four of a bonded specimen's step) are updated here; any other four go to the scalar kernel,
// unchanged.

#include <cstddef>

#include "engine/batched_kernel.hpp"
#include "engine/models/linear_batch.hpp"
#include "engine/models/parallel_bond.hpp"

namespace creepdem {

#if CREEPDEM_HAVE_AVX2_KERNELS
template <>
struct BatchKernel<ParallelBondModel> {
    static constexpr bool available = true;
    using State = ParallelBondModel::State;

    using Cold = ParallelBondModel::Cold;

    CREEPDEM_AVX2_INLINE static bool update(State* s, Cold* c, const ContactKinematics4& k, bool bonds_may_break,
                                            ContactForce4& f) {
        using namespace simd;
        constexpr std::size_t stride = sizeof(State);
        const LinearLanes lin = linear_lanes(&s->linear, stride, &c->linear, sizeof(Cold), k);
        const m64x4 bonded = nonzero_strided(&s->bonded, stride);
        // The bond's increments (parallel_bond.hpp: compression > 0), applied to bonded lanes only.
        const f64x4 fn0 = strided(&s->bond_fn, stride), fs0 = strided(&s->bond_fs, stride), m0 = strided(&s->bond_moment, stride);
        const f64x4 bond_fn = select(bonded, fn0 + strided(&s->kn_area, stride) * k.dun, fn0);
        const f64x4 bond_fs = select(bonded, fs0 - strided(&s->ks_area, stride) * k.dus, fs0);
        const f64x4 bond_moment = select(bonded, m0 - strided(&s->kn_inertia, stride) * k.dtheta, m0);
        m64x4 scalar = nonzero_strided(&s->pending_crack, stride);
        if (bonds_may_break) {
            // P&C 2004 eq. 9 and the shear-strength laws of bond_failure.hpp (tensile_stress,
            // shear_stress, shear_strength), each as the scalar kernel writes it.
            const f64x4 area = strided(&s->area, stride);
            const f64x4 sigma_n = bond_fn / area;  // compression > 0; -sigma_n has the bits of -bond_fn / area
            const f64x4 sigma = -sigma_n + strided(&s->moment_contribution, stride) * abs(bond_moment) *
                                               strided(&s->radius, stride) / strided(&s->inertia, stride);
            const f64x4 tau = abs(bond_fs) / area;
            const f64x4 cohesion = strided(&s->cohesion, stride), tan_phi = strided(&s->tan_friction, stride);
            const m64x4 law{static_cast<std::int64_t>(s[0].shear_law), static_cast<std::int64_t>(s[1].shear_law),
                            static_cast<std::int64_t>(s[2].shear_law), static_cast<std::int64_t>(s[3].shear_law)};
            const f64x4 tau_c_pfc = cohesion + sigma_n * tan_phi;
            // std::max(sigma_n, 0.0) is (sigma_n < 0.0 ? 0.0 : sigma_n)
            const f64x4 tau_c_cutoff = cohesion + select(sigma_n < broadcast(0.0), broadcast(0.0), sigma_n) * tan_phi;
            const f64x4 tau_c_printed = cohesion - sigma_n * tan_phi;
            const f64x4 tau_c =
                select(law == static_cast<std::int64_t>(ShearStrengthLaw::TensionCutoff), tau_c_cutoff,
                       select(law == static_cast<std::int64_t>(ShearStrengthLaw::AsPrinted), tau_c_printed, tau_c_pfc));
            scalar |= bonded & ((sigma >= strided(&s->tensile_strength, stride)) | (tau >= tau_c));
        }
        if (any(scalar)) return false;  // a break or a crack to log: the scalar kernel's work
        store_linear_lanes(&s->linear, stride, &c->linear, sizeof(Cold), k, lin);
        set_strided(&s->bond_fn, stride, bond_fn);
        set_strided(&s->bond_fs, stride, bond_fs);
        set_strided(&s->bond_moment, stride, bond_moment);
        f = {lin.fn + bond_fn, lin.fs + bond_fs, bond_moment};  // = normal_force, shear_force, bond_moment
        return true;
    }
};
#endif

}  // namespace creepdem
