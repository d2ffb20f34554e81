// rotkit batch engine: lane_ops for SIMD batches of doubles (see
// include/rotkit/detail/kernels/lane.hpp for what a lane type provides).
//
// Why these libraries (measured on this project's machine: bench/simd_choice/; docs/architecture.md):
// - xsimd (header-only, Debian libxsimd-dev) for the lane type: arithmetic, comparisons,
//   masks and blends compile to the plain intrinsics of each instruction set, with one
//   C++ type per instruction set, which is what a kernel written once on a lane type needs.
// - SLEEF (Debian libsleef-dev) for sin, cos, sincos and atan2: its u10 functions are
//   evaluated in double-double internally and documented (and measured) within 1 ulp, so a
//   kernel loses no more to them than the scalar path loses to glibc; xsimd's own
//   trigonometry is a 2–4 ulp polynomial set, too loose for the accuracy targets.
//
// This header is included only by the per-instruction-set translation units of the engine,
// each compiled with its own -m flags (src/batch/CMakeLists.txt); nothing of it is public.
#pragma once

#include <sleef.h>

#include <Eigen/Core>
#include <xsimd/xsimd.hpp>

#include "rotkit/detail/kernels/lane.hpp"

#if defined(__AVX512F__)
namespace xsimd::kernel {
/// −x for AVX-512 lanes of doubles as a sign flip (IEEE negation, as the other instruction
/// sets do it): xsimd 8.1 computes it as 0 − x, which turns −(+0) into +0, so zeros would
/// leave the AVX-512 tier with another sign than on every other tier. An explicit
/// specialization of xsimd's kernel, declared before any use of the operator.
template <>
inline batch<double, avx512f> neg<avx512f, double>(batch<double, avx512f> const& self, requires_arch<avx512f>) noexcept {
  return _mm512_castsi512_pd(
      _mm512_xor_si512(_mm512_castpd_si512(self), _mm512_set1_epi64(static_cast<long long>(0x8000000000000000ull))));
}
}  // namespace xsimd::kernel
#endif

namespace rotkit::detail {

/// SLEEF's functions for one instruction set (the translation unit's -m flags decide which exist).
///
/// Always SLEEF's *deterministic* families (docs/accuracy.md, "The same bits on every machine"):
/// `finz` (FMA used, the same bits on every instruction set that has FMA: AVX2, AVX-512, NEON)
/// on the FMA tiers, `cinz` (no FMA, the same bits on every instruction set without it) on
/// SSE2. SLEEF's plain names may pick another algorithm per instruction set or library version.
/// `fused` says whether fma/fms are one fused instruction; it must be true on every FMA tier
/// (two_prod relies on it for speed, lane_ops::fma is fused there) and false where it is not.
/// A tier for another instruction set adds a specialization of this shape beside these.
template <typename A>
struct sleef_fns;

#if defined(__AVX512F__)
template <>
struct sleef_fns<xsimd::avx512f> {
  using reg = __m512d;
  static reg sin(reg x) { return Sleef_finz_sind8_u10avx512f(x); }
  static reg cos(reg x) { return Sleef_finz_cosd8_u10avx512f(x); }
  static Sleef___m512d_2 sincos(reg x) { return Sleef_finz_sincosd8_u10avx512f(x); }
  static reg atan2(reg y, reg x) { return Sleef_finz_atan2d8_u10avx512f(y, x); }
  // xsimd 8.1 has no fused fma/fms for avx512f (it falls back to x·y ± z, which would make
  // two_prod's error term 0): the intrinsics directly.
  static reg fma(reg a, reg b, reg c) { return _mm512_fmadd_pd(a, b, c); }
  static reg fms(reg a, reg b, reg c) { return _mm512_fmsub_pd(a, b, c); }
  static constexpr bool fused = true;
};
#endif
#if defined(__AVX2__) && defined(__FMA__)
template <>
struct sleef_fns<xsimd::fma3<xsimd::avx2>> {
  using reg = __m256d;
  static reg sin(reg x) { return Sleef_finz_sind4_u10avx2(x); }
  static reg cos(reg x) { return Sleef_finz_cosd4_u10avx2(x); }
  static Sleef___m256d_2 sincos(reg x) { return Sleef_finz_sincosd4_u10avx2(x); }
  static reg atan2(reg y, reg x) { return Sleef_finz_atan2d4_u10avx2(y, x); }
  static reg fma(reg a, reg b, reg c) { return _mm256_fmadd_pd(a, b, c); }
  static reg fms(reg a, reg b, reg c) { return _mm256_fmsub_pd(a, b, c); }
  static constexpr bool fused = true;
};
#endif
#if defined(__SSE2__)
template <>
struct sleef_fns<xsimd::sse2> {
  using reg = __m128d;
  static reg sin(reg x) { return Sleef_cinz_sind2_u10sse2(x); }
  static reg cos(reg x) { return Sleef_cinz_cosd2_u10sse2(x); }
  static Sleef___m128d_2 sincos(reg x) { return Sleef_cinz_sincosd2_u10sse2(x); }
  static reg atan2(reg y, reg x) { return Sleef_cinz_atan2d2_u10sse2(y, x); }
  static constexpr bool fused = false;
};
#endif
#if defined(__aarch64__)
template <>
struct sleef_fns<xsimd::neon64> {
  using reg = float64x2_t;
  static reg sin(reg x) { return Sleef_finz_sind2_u10advsimd(x); }
  static reg cos(reg x) { return Sleef_finz_cosd2_u10advsimd(x); }
  static Sleef_float64x2_t_2 sincos(reg x) { return Sleef_finz_sincosd2_u10advsimd(x); }
  static reg atan2(reg y, reg x) { return Sleef_finz_atan2d2_u10advsimd(y, x); }
  // vfmaq_f64(c, a, b) = c + a·b with one rounding (xsimd's fma on neon64 is the same
  // instruction; written out so that both fused operations are visibly the hardware's).
  static reg fma(reg a, reg b, reg c) { return vfmaq_f64(c, a, b); }
  static reg fms(reg a, reg b, reg c) { return vfmaq_f64(vnegq_f64(c), a, b); }
  static constexpr bool fused = true;
};
#endif

template <typename A>
struct lane_ops<xsimd::batch<double, A>> {
  using L = xsimd::batch<double, A>;
  using mask = xsimd::batch_bool<double, A>;
  using fns = sleef_fns<A>;
  static constexpr int width = static_cast<int>(L::size);
  // One fused instruction, or Dekker's split without the scalar one's handling of tiny products.
  static constexpr bool two_prod_is_fma = fns::fused;

  static L select(const mask& m, const L& a, const L& b) { return xsimd::select(m, a, b); }
  static bool any(const mask& m) { return xsimd::any(m); }
  static bool all(const mask& m) { return xsimd::all(m); }
  static mask land(const mask& a, const mask& b) { return a && b; }
  static mask lor(const mask& a, const mask& b) { return a || b; }
  static mask lnot(const mask& a) { return !a; }

  // g++ 12 warns (falsely) of an uninitialized value inside _mm512_sqrt_pd's own header.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
  static L sqrt(const L& x) { return xsimd::sqrt(x); }
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
  static L abs(const L& x) { return xsimd::abs(x); }
  static L sin(const L& x) { return L(fns::sin(x)); }
  static L cos(const L& x) { return L(fns::cos(x)); }
  static void sincos(const L& x, L& s, L& c) {
    const auto r = fns::sincos(x);
    s = L(r.x);
    c = L(r.y);
  }
  static L atan2(const L& y, const L& x) { return L(fns::atan2(y, x)); }
  static L fmin(const L& a, const L& b) { return xsimd::select(b < a, b, a); }
  static L fmax(const L& a, const L& b) { return xsimd::select(a < b, b, a); }

  static void two_prod(const L& a, const L& b, L& p, L& e) {
    p = a * b;
    if constexpr (fns::fused) {
      e = L(fns::fms(a, b, p));  // a·b − p, one fused instruction
    } else {
      // Dekker's product, factors beyond 2^995 split scaled by 2^-53 (as lane_ops<double>).
      const L split(134217729.0);  // 2^27 + 1: Veltkamp's split into 26-bit halves
      const auto big_a = xsimd::abs(a) > L(0x1p995), big_b = xsimd::abs(b) > L(0x1p995);
      const L as = xsimd::select(big_a, a * L(0x1p-53), a), bs = xsimd::select(big_b, b * L(0x1p-53), b);
      const L ps = as * bs;
      const L ca = split * as, cb = split * bs;
      const L ah = ca - (ca - as), al = as - ah, bh = cb - (cb - bs), bl = bs - bh;
      const L es = ((ah * bh - ps) + ah * bl + al * bh) + al * bl;
      e = es * xsimd::select(big_a, L(0x1p53), L(1)) * xsimd::select(big_b, L(0x1p53), L(1));
    }
  }
  static L fma(const L& a, const L& b, const L& c) {
    if constexpr (fns::fused) {
      return L(fns::fma(a, b, c));
    } else {
      return a * b + c;
    }
  }
};

}  // namespace rotkit::detail

namespace Eigen {
/// Lets Eigen's fixed-size containers hold lanes (element access and coefficient-wise
/// arithmetic only; kernels never call Eigen reductions on lanes).
template <typename A>
struct NumTraits<xsimd::batch<double, A>> : NumTraits<double> {
  using Real = xsimd::batch<double, A>;
  using NonInteger = Real;
  using Nested = Real;
  using Literal = double;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 1, ReadCost = 1, AddCost = 1, MulCost = 1 };
};
}  // namespace Eigen
