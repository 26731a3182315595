#pragma once
// The optional four-contact kernel of a contact model (docs/dev/batched-kernels.md): what a model's
// BatchKernel specialisation sees of four consecutive contacts of its table, and what it returns.
// A model without one is updated contact by contact (world_step.inl); one with one is updated four at a
// time on processors with AVX2, with the scalar kernel's bits (engine/simd4.hpp).

#include "engine/contact_kinematics.hpp"
#include "engine/models/cold_state.hpp"
#include "engine/simd4.hpp"

namespace creepdem {

/// A model's four-contact kernel; the primary template says "none". A specialisation has
///   static constexpr bool available = true;
///   static bool update(typename M::State* s, ColdStateOf<M>* c, const ContactKinematics4& k, bool bonds_may_break,
///                      ContactForce4& f);
/// which updates s[0..3] (and c[0..3]) and returns true, or, when any of the four needs what only the
/// scalar kernel does (a break, a pending crack, ...), changes nothing and returns false: the caller then
/// runs the scalar kernel on the four, so the result is the same either way.
template <class M>
struct BatchKernel {
    static constexpr bool available = false;
};

template <class M>
concept HasBatchKernel = BatchKernel<M>::available;

#if CREEPDEM_HAVE_AVX2_KERNELS
/// ContactKinematics of four ball-ball contacts, lane by lane.
struct ContactKinematics4 {
    simd::f64x4 nx, ny, overlap, vn, dun, dus, dtheta;
    double dt;
    bool return_mapping;  ///< ContactKinematics::trial == TrialStep::ReturnMapping (a creep step's solve)
};

struct ContactForce4 {
    simd::f64x4 fn, fs, moment;  ///< as ContactForce, lane by lane
};
#endif

}  // namespace creepdem
