// rotkit batch engine: moving W elements of K doubles between the arrays (element after
// element, "AoS") and lanes (one register per component, "SoA").
//
// The generic way goes through a stack buffer; for the AVX-512 cases (quaternions, K = 4,
// 3-vectors, K = 3, and matrices, K = 9) register permutes do the same in 8 (K = 4), 6 (K = 3)
// or 24 + 8 masked moves (K = 9) instructions per 8 elements (AVX2: the 4 × 4 transpose of
// quaternions), which is what keeps the memory-bound operations (product, rotate, quaternion
// <-> matrix) near the cost of copying their bytes. Only whole groups of W elements take the
// permutes; a range's tail uses the buffer with padding.
#pragma once

#include <cstddef>
#include <type_traits>

#include "lane_simd.hpp"
#include "rotkit/detail/kernels/inline.hpp"

namespace rotkit::batch::engine {

using detail::lane_ops;

#if defined(__AVX512F__)
/// Permute tables for 8 three-vectors (24 doubles in three registers r0 r1 r2).
struct Perm3 {
  // load: component c of element e is double 3e + c, in r0/r1 (index < 16) or r2.
  long long load01[3][8], load2[3][8];
  unsigned load_from2[3];
  // store: double 8r + k is component (8r + k) % 3 of element (8r + k) / 3.
  long long store01[3][8], store2[3][8];
  unsigned store_from2[3];
};
constexpr Perm3 perm3() {
  Perm3 t{};
  for (int c = 0; c < 3; ++c)
    for (int e = 0; e < 8; ++e) {
      const int d = 3 * e + c;
      t.load01[c][e] = d < 16 ? d : 0;
      t.load2[c][e] = d >= 16 ? d - 16 : 0;
      if (d >= 16) t.load_from2[c] |= 1u << e;
    }
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 8; ++k) {
      const int d = 8 * r + k, c = d % 3, e = d / 3;
      t.store01[r][k] = c == 0 ? e : c == 1 ? 8 + e : 0;
      t.store2[r][k] = e;
      if (c == 2) t.store_from2[r] |= 1u << k;
    }
  return t;
}
alignas(64) inline constexpr Perm3 k_perm3 = perm3();

/// The 8 × 8 transpose of doubles, in place (its own inverse): pairs of rows interleaved,
/// then pairs of pairs, then the 256-bit halves, 24 permutes in all.
inline void transpose8x8(__m512d (&x)[8]) {
  // (Permutes rather than unpacklo/hi, whose _mm512_undefined_pd g++ 12 warns about.)
  __m512d a[8], b[8];
  const __m512i even = _mm512_set_epi64(14, 6, 12, 4, 10, 2, 8, 0), odd = _mm512_set_epi64(15, 7, 13, 5, 11, 3, 9, 1);
  for (int k = 0; k < 8; k += 2) {
    a[k] = _mm512_permutex2var_pd(x[k], even, x[k + 1]);     // even columns of rows k, k + 1
    a[k + 1] = _mm512_permutex2var_pd(x[k], odd, x[k + 1]);  // odd columns
  }
  const __m512i lo4 = _mm512_set_epi64(13, 12, 5, 4, 9, 8, 1, 0), hi4 = _mm512_set_epi64(15, 14, 7, 6, 11, 10, 3, 2);
  for (int k = 0; k < 8; k += 4)
    for (int j = 0; j < 2; ++j) {
      b[k + j] = _mm512_permutex2var_pd(a[k + j], lo4, a[k + 2 + j]);
      b[k + 2 + j] = _mm512_permutex2var_pd(a[k + j], hi4, a[k + 2 + j]);
    }
  // b[0] = columns 0 and 4 of rows 0-3, b[1] = 1 and 5, b[2] = 2 and 6, b[3] = 3 and 7; b[4..7]
  // the same of rows 4-7.
  const __m512i lo = _mm512_set_epi64(11, 10, 9, 8, 3, 2, 1, 0), hi = _mm512_set_epi64(15, 14, 13, 12, 7, 6, 5, 4);
  for (int c = 0; c < 4; ++c) {
    x[c] = _mm512_permutex2var_pd(b[c], lo, b[c + 4]);
    x[c + 4] = _mm512_permutex2var_pd(b[c], hi, b[c + 4]);
  }
}
#endif

/// The padding element of load_lanes. A plain aggregate, not std::array: a compiler that does
/// not inline std::array::operator[] (clang at -O1) would emit it as a weak function in every
/// tier, and the linker could then give the SSE2 tier the AVX-512 copy (check-tier-symbols.sh).
template <int K>
struct Pad {
  double v[K];
};

/// Elements 0 .. m − 1 at p (m <= W), component c of each, as one lane per component. Lanes
/// beyond m hold `pad` (a valid input: the identity or zero).
template <typename L, int K>
ROTKIT_KERNEL_INLINE void load_lanes(const double* p, int m, const Pad<K>& pad, L (&v)[K]) {
  constexpr int W = lane_ops<L>::width;
  if constexpr (W == 1) {
    (void)m, (void)pad;
    for (int c = 0; c < K; ++c) v[c] = p[c];
  } else {
#if defined(__AVX512F__)
    if constexpr (std::is_same_v<L, xsimd::batch<double, xsimd::avx512f>> && (K == 3 || K == 4)) {
      if (m == W) {
        if constexpr (K == 4) {
          // r_k = elements 2k, 2k + 1. First w/x and y/z of four elements per register, then
          // the two halves of each component joined.
          const __m512d r0 = _mm512_loadu_pd(p), r1 = _mm512_loadu_pd(p + 8), r2 = _mm512_loadu_pd(p + 16),
                        r3 = _mm512_loadu_pd(p + 24);
          const __m512i c01 = _mm512_set_epi64(13, 9, 5, 1, 12, 8, 4, 0), c23 = _mm512_set_epi64(15, 11, 7, 3, 14, 10, 6, 2);
          const __m512d a01 = _mm512_permutex2var_pd(r0, c01, r1), a23 = _mm512_permutex2var_pd(r0, c23, r1);
          const __m512d b01 = _mm512_permutex2var_pd(r2, c01, r3), b23 = _mm512_permutex2var_pd(r2, c23, r3);
          const __m512i lo = _mm512_set_epi64(11, 10, 9, 8, 3, 2, 1, 0), hi = _mm512_set_epi64(15, 14, 13, 12, 7, 6, 5, 4);
          v[0] = L(_mm512_permutex2var_pd(a01, lo, b01));
          v[1] = L(_mm512_permutex2var_pd(a01, hi, b01));
          v[2] = L(_mm512_permutex2var_pd(a23, lo, b23));
          v[3] = L(_mm512_permutex2var_pd(a23, hi, b23));
        } else {
          // Component c of element e is double 3e + c of the 24: in register (3e + c) / 8.
          const __m512d r0 = _mm512_loadu_pd(p), r1 = _mm512_loadu_pd(p + 8), r2 = _mm512_loadu_pd(p + 16);
          for (int c = 0; c < 3; ++c) {
            const __m512d x = _mm512_permutex2var_pd(r0, _mm512_loadu_si512(k_perm3.load01[c]), r1);
            v[c] = L(_mm512_mask_permutexvar_pd(x, static_cast<__mmask8>(k_perm3.load_from2[c]),
                                                _mm512_loadu_si512(k_perm3.load2[c]), r2));
          }
        }
        return;
      }
    }
    if constexpr (std::is_same_v<L, xsimd::batch<double, xsimd::avx512f>> && K == 9) {
      if (m == W) {
        // Components 0-7 of element e are the 8 doubles at 9e: an 8 × 8 transpose. Component 8
        // is lane e of a masked load at 8e + 8 (lane e reads 8e + 8 + e = 9e + 8).
        __m512d x[8];
        for (int e = 0; e < 8; ++e) x[e] = _mm512_loadu_pd(p + 9 * e);
        transpose8x8(x);
        for (int c = 0; c < 8; ++c) v[c] = L(x[c]);
        __m512d last = _mm512_setzero_pd();
        for (int e = 0; e < 8; ++e) last = _mm512_mask_loadu_pd(last, static_cast<__mmask8>(1u << e), p + 8 * e + 8);
        v[8] = L(last);
        return;
      }
    }
#endif
#if defined(__AVX2__) && defined(__FMA__)
    if constexpr (std::is_same_v<L, xsimd::batch<double, xsimd::fma3<xsimd::avx2>>> && K == 4) {
      if (m == W) {  // the 4 × 4 transpose: pairs interleaved, then 128-bit halves exchanged
        const __m256d r0 = _mm256_loadu_pd(p), r1 = _mm256_loadu_pd(p + 4), r2 = _mm256_loadu_pd(p + 8),
                      r3 = _mm256_loadu_pd(p + 12);
        const __m256d t0 = _mm256_unpacklo_pd(r0, r1), t1 = _mm256_unpackhi_pd(r0, r1);
        const __m256d t2 = _mm256_unpacklo_pd(r2, r3), t3 = _mm256_unpackhi_pd(r2, r3);
        v[0] = L(_mm256_permute2f128_pd(t0, t2, 0x20));
        v[1] = L(_mm256_permute2f128_pd(t1, t3, 0x20));
        v[2] = L(_mm256_permute2f128_pd(t0, t2, 0x31));
        v[3] = L(_mm256_permute2f128_pd(t1, t3, 0x31));
        return;
      }
    }
#endif
    if constexpr (K == 1) {  // one component: the elements are the lane already
      if (m == W) {
        v[0] = L::load_unaligned(p);
        return;
      }
    }
    alignas(64) double buf[K][W];
    for (int e = 0; e < W; ++e)
      for (int c = 0; c < K; ++c) buf[c][e] = e < m ? p[e * K + c] : pad.v[c];
    for (int c = 0; c < K; ++c) v[c] = L::load_aligned(buf[c]);
  }
}

/// The inverse of load_lanes for the first m elements.
template <typename L, int K>
ROTKIT_KERNEL_INLINE void store_lanes(double* p, int m, const L (&v)[K]) {
  constexpr int W = lane_ops<L>::width;
  if constexpr (W == 1) {
    (void)m;
    for (int c = 0; c < K; ++c) p[c] = v[c];
  } else {
#if defined(__AVX512F__)
    if constexpr (std::is_same_v<L, xsimd::batch<double, xsimd::avx512f>> && (K == 3 || K == 4)) {
      if (m == W) {
        if constexpr (K == 4) {
          const __m512i il = _mm512_set_epi64(11, 3, 10, 2, 9, 1, 8, 0), ih = _mm512_set_epi64(15, 7, 14, 6, 13, 5, 12, 4);
          const __m512d t0 = _mm512_permutex2var_pd(v[0], il, v[1]), t1 = _mm512_permutex2var_pd(v[0], ih, v[1]);
          const __m512d t2 = _mm512_permutex2var_pd(v[2], il, v[3]), t3 = _mm512_permutex2var_pd(v[2], ih, v[3]);
          const __m512i a = _mm512_set_epi64(11, 10, 3, 2, 9, 8, 1, 0), b = _mm512_set_epi64(15, 14, 7, 6, 13, 12, 5, 4);
          _mm512_storeu_pd(p, _mm512_permutex2var_pd(t0, a, t2));
          _mm512_storeu_pd(p + 8, _mm512_permutex2var_pd(t0, b, t2));
          _mm512_storeu_pd(p + 16, _mm512_permutex2var_pd(t1, a, t3));
          _mm512_storeu_pd(p + 24, _mm512_permutex2var_pd(t1, b, t3));
        } else {
          // Double d of the 24 is component d % 3 of element d / 3.
          const __m512d v0 = v[0], v1 = v[1], v2 = v[2];
          for (int r = 0; r < 3; ++r) {
            const __m512d x = _mm512_permutex2var_pd(v0, _mm512_loadu_si512(k_perm3.store01[r]), v1);
            _mm512_storeu_pd(p + 8 * r, _mm512_mask_permutexvar_pd(x, static_cast<__mmask8>(k_perm3.store_from2[r]),
                                                                  _mm512_loadu_si512(k_perm3.store2[r]), v2));
          }
        }
        return;
      }
    }
    if constexpr (std::is_same_v<L, xsimd::batch<double, xsimd::avx512f>> && K == 9) {
      if (m == W) {  // load_lanes's K = 9 case backwards, element after element
        __m512d x[8];
        for (int c = 0; c < 8; ++c) x[c] = v[c];
        transpose8x8(x);
        const __m512d last = v[8];
        for (int e = 0; e < 8; ++e) {
          _mm512_storeu_pd(p + 9 * e, x[e]);
          _mm512_mask_storeu_pd(p + 8 * e + 8, static_cast<__mmask8>(1u << e), last);
        }
        return;
      }
    }
#endif
#if defined(__AVX2__) && defined(__FMA__)
    if constexpr (std::is_same_v<L, xsimd::batch<double, xsimd::fma3<xsimd::avx2>>> && K == 4) {
      if (m == W) {  // the 4 × 4 transpose is its own inverse
        const __m256d t0 = _mm256_unpacklo_pd(v[0], v[1]), t1 = _mm256_unpackhi_pd(v[0], v[1]);
        const __m256d t2 = _mm256_unpacklo_pd(v[2], v[3]), t3 = _mm256_unpackhi_pd(v[2], v[3]);
        _mm256_storeu_pd(p, _mm256_permute2f128_pd(t0, t2, 0x20));
        _mm256_storeu_pd(p + 4, _mm256_permute2f128_pd(t1, t3, 0x20));
        _mm256_storeu_pd(p + 8, _mm256_permute2f128_pd(t0, t2, 0x31));
        _mm256_storeu_pd(p + 12, _mm256_permute2f128_pd(t1, t3, 0x31));
        return;
      }
    }
#endif
    if constexpr (K == 1) {
      if (m == W) {
        v[0].store_unaligned(p);
        return;
      }
    }
    alignas(64) double buf[K][W];
    for (int c = 0; c < K; ++c) v[c].store_aligned(buf[c]);
    for (int e = 0; e < m; ++e)
      for (int c = 0; c < K; ++c) p[e * K + c] = buf[c][e];
  }
}

}  // namespace rotkit::batch::engine
