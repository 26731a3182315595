#pragma once
// Four lanes of doubles for the batched force loops (docs/dev/batched-kernels.md): GCC/Clang vector
// extensions, compiled for AVX2 only inside functions marked CREEPDEM_AVX2, which the World calls when
// the processor has AVX2 (cpu_has_avx2), so the binary still runs on any x86-64.
//
// Every arithmetic operation here is the IEEE operation the scalar kernel performs, lane by lane: +, -,
// *, / and sqrt are correctly rounded in both, negation, |x| and select are bit operations, and
// -ffp-contract=off keeps fused multiply-adds out. A lane written in the scalar kernel's order therefore
// has the scalar kernel's bits: batching is an optimisation, never a change of results (tested against
// the scalar kernel, tests/engine/test_batched_kernels.cpp, and by every result hash).

#include <cstddef>
#include <cstdint>
#include <cstring>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define CREEPDEM_HAVE_AVX2_KERNELS 1
#include <immintrin.h>
/// A function compiled for AVX2 (with its inlined helpers); call it only when cpu_has_avx2().
#define CREEPDEM_AVX2 __attribute__((target("avx2")))
#define CREEPDEM_AVX2_INLINE __attribute__((target("avx2"), always_inline)) inline
#else
#define CREEPDEM_HAVE_AVX2_KERNELS 0
#endif

namespace creepdem {

/// Whether this processor (and its operating system) runs AVX2 code: the batched kernels' condition.
inline bool cpu_has_avx2() {
#if CREEPDEM_HAVE_AVX2_KERNELS
    static const bool has = __builtin_cpu_supports("avx2");
    return has;
#else
    return false;
#endif
}

#if CREEPDEM_HAVE_AVX2_KERNELS
namespace simd {

using f64x4 = double __attribute__((vector_size(32)));
using m64x4 = std::int64_t __attribute__((vector_size(32)));  ///< lane masks: all bits set or none

CREEPDEM_AVX2_INLINE f64x4 broadcast(double v) { return f64x4{v, v, v, v}; }

/// Field f of four consecutive structs: first = &s[0].f, stride = sizeof s[0] (an array-of-structs table).
CREEPDEM_AVX2_INLINE f64x4 strided(const double* first, std::size_t stride) {
    const char* p = reinterpret_cast<const char*>(first);
    double v[4];
    for (int l = 0; l < 4; ++l) std::memcpy(&v[l], p + static_cast<std::size_t>(l) * stride, sizeof(double));
    return f64x4{v[0], v[1], v[2], v[3]};
}
CREEPDEM_AVX2_INLINE void set_strided(double* first, std::size_t stride, f64x4 x) {
    char* p = reinterpret_cast<char*>(first);
    for (int l = 0; l < 4; ++l) {
        const double v = x[l];
        std::memcpy(p + static_cast<std::size_t>(l) * stride, &v, sizeof(double));
    }
}
/// Byte field f of four consecutive structs, as a mask: the lanes where it is not zero.
CREEPDEM_AVX2_INLINE m64x4 nonzero_strided(const void* first, std::size_t stride) {
    const unsigned char* p = static_cast<const unsigned char*>(first);
    const m64x4 v{p[0], p[stride], p[2 * stride], p[3 * stride]};
    return v != 0;
}
/// a[idx[l]] for the four lanes (the grains of four contacts).
CREEPDEM_AVX2_INLINE f64x4 gather(const double* a, const std::uint32_t* idx) {
    return f64x4{a[idx[0]], a[idx[1]], a[idx[2]], a[idx[3]]};
}

CREEPDEM_AVX2_INLINE f64x4 select(m64x4 m, f64x4 a, f64x4 b) {  ///< m ? a : b, lane by lane, by bits
    return reinterpret_cast<f64x4>((m & reinterpret_cast<m64x4>(a)) | (~m & reinterpret_cast<m64x4>(b)));
}
CREEPDEM_AVX2_INLINE f64x4 abs(f64x4 x) {  ///< std::abs: the sign bit cleared
    return reinterpret_cast<f64x4>(reinterpret_cast<m64x4>(x) & INT64_MAX);
}
CREEPDEM_AVX2_INLINE f64x4 sqrt(f64x4 x) { return _mm256_sqrt_pd(x); }  ///< correctly rounded, as std::sqrt
CREEPDEM_AVX2_INLINE bool any(m64x4 m) { return _mm256_movemask_pd(reinterpret_cast<__m256d>(m)) != 0; }

/// Rows r0..r3 of a 4 x 4 block from its columns a, b, c, d: r_l = (a[l], b[l], c[l], d[l]).
CREEPDEM_AVX2_INLINE void transpose(f64x4 a, f64x4 b, f64x4 c, f64x4 d, f64x4 rows[4]) {
    const __m256d ab_lo = _mm256_unpacklo_pd(a, b), ab_hi = _mm256_unpackhi_pd(a, b);  // (a0 b0 a2 b2), (a1 b1 a3 b3)
    const __m256d cd_lo = _mm256_unpacklo_pd(c, d), cd_hi = _mm256_unpackhi_pd(c, d);
    rows[0] = _mm256_permute2f128_pd(ab_lo, cd_lo, 0x20);
    rows[1] = _mm256_permute2f128_pd(ab_hi, cd_hi, 0x20);
    rows[2] = _mm256_permute2f128_pd(ab_lo, cd_lo, 0x31);
    rows[3] = _mm256_permute2f128_pd(ab_hi, cd_hi, 0x31);
}

}  // namespace simd
#endif

}  // namespace creepdem
