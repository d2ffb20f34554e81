// rotkit kernels: the lane type. Every kernel is one template on a lane type L, instantiated
// with a scalar (double, float, long double, autodiff jets: one element) by the scalar API and
// with a SIMD batch of doubles (xsimd::batch, 2/4/8 elements) by the batch engine (src/batch).
// Kernels never branch on values: a regime switch (Shepperd's four cases, gimbal lock, small
// angles, near π) computes a mask and blends, so one kernel serves both.
//
// Everything a kernel needs beyond + − × ÷ goes through lane_ops<L>:
//
//   mask                  the type of a comparison (bool for scalars)
//   select(m, a, b)       m ? a : b, lane by lane
//   any(m), all(m)        reductions of a mask (for skipping work no lane needs)
//   land, lor, lnot       mask logic
//   sqrt, abs, sin, cos, sincos, atan2, fmin, fmax
//   two_prod(a, b, p, e)  p + e = a·b exactly (FMA where the lane has it, else Dekker's split):
//                         the only way a kernel may rely on an exact product. Both ways give
//                         the same bits wherever the error is representable; the scalar split
//                         (dekker_error) also where it is not, so two_prod_is_fma is true for
//                         it; SSE2's lane split is not (the batch engine sends inputs with
//                         values below 2^-480 down its element path there)
//   fma(a, b, c)          a·b + c: one fused rounding on the FMA tiers of the batch engine (AVX2,
//                         AVX-512, NEON) and on scalar builds with FMA, two roundings on SSE2
//                         lanes, portable scalar builds and jets. So it rounds differently per
//                         tier: a kernel whose bits must not depend on the tier (all of them,
//                         today; docs/accuracy.md, "The same bits on every machine") writes
//                         a * b + c instead. Kept for kernels that may trade that for speed.
//
// The error analyses in the kernels are of the expressions as written. rotkit's own targets are
// built with -ffp-contract=off (g++ and clang otherwise fuse a·b + c into an FMA wherever the
// instruction set has one), so every tier rounds as the scalar API of a portable build does,
// except in sin/cos/atan2 (the C library on the scalar tier, SLEEF's deterministic families on
// the SIMD tiers: src/batch/lane_simd.hpp).
//
// The batch specialization lives in src/batch/lane_simd.hpp (xsimd for the arithmetic, SLEEF's
// deterministic 1-ulp functions for sin/cos/atan2); the library's header-only core needs only
// this file.
#pragma once

#include <cmath>
#include <limits>
#include <type_traits>

#include "../numeric.hpp"

namespace rotkit::detail {

/// Lane operations of a scalar (one element per lane). Built-in types use <cmath>; jets and
/// other scalars find their functions by ADL (ceres::Jet has sqrt, sin, cos, atan2, abs).
template <typename L, typename Enable = void>
struct lane_ops {
  using mask = bool;
  static constexpr int width = 1;
  static constexpr bool two_prod_is_fma = true;  // std::fma, or dekker_error: the FMA's bits

  static L select(mask m, const L& a, const L& b) { return m ? a : b; }
  static bool any(mask m) { return m; }
  static bool all(mask m) { return m; }
  static mask land(mask a, mask b) { return a && b; }
  static mask lor(mask a, mask b) { return a || b; }
  static mask lnot(mask a) { return !a; }

  static L sqrt(const L& x) {
    using std::sqrt;
    return sqrt(x);
  }
  static L abs(const L& x) {
    using std::abs;
    return abs(x);
  }
  static L sin(const L& x) {
    using std::sin;
    return sin(x);
  }
  static L cos(const L& x) {
    using std::cos;
    return cos(x);
  }
  static void sincos(const L& x, L& s, L& c) {
    s = sin(x);
    c = cos(x);
  }
  static L atan2(const L& y, const L& x) {
    using std::atan2;
    return atan2(y, x);
  }
  static L fmin(const L& a, const L& b) { return value_of(b) < value_of(a) ? b : a; }
  static L fmax(const L& a, const L& b) { return value_of(a) < value_of(b) ? b : a; }

  static void two_prod(const L& a, const L& b, L& p, L& e) {
    p = a * b;
    if constexpr (std::is_floating_point_v<L>) {
#if defined(__FMA__) || defined(__aarch64__) || defined(__ARM_FEATURE_FMA)
      e = std::fma(a, b, -p);  // one instruction
#else
      e = dekker_error(a, b, p);
#endif
    } else {
      e = L(0);  // jets: the derivative parts carry no rounding error to recover
    }
  }
  /// Dekker's product error (Veltkamp split into halves), inline where std::fma without the
  /// instruction is a library call: bit for bit what the FMA a·b − p gives, in every range, so
  /// that a build without FMA (x86-64's portable baseline) computes what one with it (aarch64,
  /// the FMA tiers) computes.
  /// - A factor beyond 2^995 would overflow the split (NaN for 1e308): it is split scaled by
  ///   2^-53 and the error scaled back, exact since a·b is then at least 2^-132 in magnitude,
  ///   so the scaled error is normal.
  /// - Below |p| = 2^(emin + digits + 1) (2^-967 for double) the error, or the split's partial
  ///   products, fall below the normal range and would lose bits: the smaller factor is scaled
  ///   up by 2^K (K = (emax − 1)/2; it cannot overflow, being below 2^-483), the scaled product's
  ///   error taken exactly, and scaled back, which rounds once, as the FMA rounds a·b − p. With
  ///   ps = fl(a_s·b), ps − p·2^K is exact (p·2^K lies within a factor 2 of ps, or p = 0), so
  ///   (ps − p·2^K) + es is a·b − p scaled, rounded once more only where the result is below
  ///   half the smallest subnormal and so scales back to the same signed zero. A product below
  ///   even the scaled range (|ps| < 2^-967) has p = 0 and the FMA's error is a·b rounded to 0,
  ///   with its sign.
  static L dekker_error(const L& a, const L& b, const L& p) {
    using lim = std::numeric_limits<L>;
    constexpr L split = L((1ull << ((lim::digits + 1) / 2)) + 1);
    constexpr int K = (lim::max_exponent - 1) / 2;
    const L tiny = std::ldexp(L(1), lim::min_exponent + lim::digits + 1);
    if (abs(p) < tiny) {
      if (a == 0 || b == 0 || !std::isfinite(a) || !std::isfinite(b)) return a * b - p;  // exact (0) or NaN, as an FMA
      const L up = std::ldexp(L(1), K), down = std::ldexp(L(1), -K);
      const bool a_smaller = abs(a) <= abs(b);
      const L as = a_smaller ? a * up : a, bs = a_smaller ? b : b * up;
      const L ps = as * bs;
      if (abs(ps) < tiny) return L(0) * a * b;
      return ((ps - p * up) + split_error(as, bs, ps, split)) * down;
    }
    const L big(0x1p995), big_down(0x1p-53), big_up(0x1p53);
    const bool big_a = abs(a) > big, big_b = abs(b) > big;
    const L as = big_a ? a * big_down : a, bs = big_b ? b * big_down : b;
    return split_error(as, bs, as * bs, split) * (big_a ? big_up : L(1)) * (big_b ? big_up : L(1));
  }
  /// a·b − ps exactly, for ps = fl(a·b) and no partial product outside the normal range.
  static L split_error(const L& a, const L& b, const L& ps, const L& split) {
    const L ca = split * a, cb = split * b;
    const L ah = ca - (ca - a), al = a - ah, bh = cb - (cb - b), bl = b - bh;
    return ((ah * bh - ps) + ah * bl + al * bh) + al * bl;
  }
  static L fma(const L& a, const L& b, const L& c) {
    if constexpr (std::is_floating_point_v<L>) {
#if defined(__FMA__) || defined(__aarch64__) || defined(__ARM_FEATURE_FMA)
      return std::fma(a, b, c);
#else
      return a * b + c;
#endif
    } else {
      return a * b + c;
    }
  }
};

/// Autodiff jets (ceres::Jet and any scalar with a value member `a` and a derivative member
/// `v`, as numeric.hpp's value_of recognizes): the generic operations, with two changes that
/// keep the kernels' error-free transformations meaningful on a jet.
///
/// - two_prod: the product error is that of the *values* (the built-in TwoProd of a.a and
///   b.a, bit for bit the double kernel's) with a zero derivative, so hi + lo carries the
///   exact value of a·b and the derivative of a·b rides on hi alone. (Error terms of the
///   derivative parts mean nothing: a derivative is not a rounded quantity to recover.)
///   Where the jet's value type is not a built-in float (nested jets), the error is 0, as
///   before.
/// - sqrt at exactly 0: value 0 and derivative 0 instead of 0·∞ = NaN. Every kernel takes
///   square roots of sums of squares (norms); at the zero vector the norm has no derivative
///   (a cone) and 0 is its minimum-norm subgradient. The kernels' own regimes (series for
///   tiny angles) never use such a derivative, but a NaN in one lane of a blend would still
///   poison a jet through 0·NaN in the selected formula's neighbours.
/// TwoSum needs no change: on a jet it is exact for the values and its derivative error
/// term is rounding noise (~eps times the derivative), not a bias.
template <typename L, typename = void>
struct is_jet_like : std::false_type {};
template <typename L>
struct is_jet_like<L, std::void_t<decltype(std::declval<const L&>().a), decltype(std::declval<const L&>().v)>>
    : std::bool_constant<!std::is_floating_point_v<L>> {};

template <typename L>
struct lane_ops<L, std::enable_if_t<is_jet_like<L>::value>> : lane_ops<L, int> {
  using Value = std::decay_t<decltype(std::declval<const L&>().a)>;
  static L sqrt(const L& x) {
    using std::sqrt;
    if (value_of(x) == 0) return x * L(0);  // (0, 0): see the struct comment
    return sqrt(x);
  }
  static void two_prod(const L& a, const L& b, L& p, L& e) {
    p = a * b;
    if constexpr (std::is_floating_point_v<Value>) {
      Value pv, ev;
      lane_ops<Value>::two_prod(a.a, b.a, pv, ev);
      e = L(ev);
      (void)pv;  // equals p.a: the same rounded product
    } else {
      e = L(0);
    }
  }
};

/// The value of x without its derivative: x itself for built-in scalars and SIMD lanes, the
/// jet (x.a, 0) for jets. For a kernel that replaces a value by a nearby exact one (a clamp
/// to π) and must keep the derivative of the formula it replaced:
/// lane_value(clamped) + (x − lane_value(x)) has the clamped value (x − lane_value(x) is an
/// exact 0 in value) and x's derivative.
template <typename L>
L lane_value(const L& x) {
  if constexpr (is_jet_like<L>::value) {
    return L(x.a);
  } else {
    return x;
  }
}

/// s + e = a + b exactly (Knuth's TwoSum, no precondition on the magnitudes), for any lane.
template <typename L>
void lane_two_sum(const L& a, const L& b, L& s, L& e) {
  s = a + b;
  const L bb = s - a;
  e = (a - (s - bb)) + (b - bb);
}

/// s + e = a + b exactly when |a| >= |b| or a == 0 (Dekker's FastTwoSum).
template <typename L>
void lane_fast_two_sum(const L& a, const L& b, L& s, L& e) {
  s = a + b;
  e = b - (s - a);
}

}  // namespace rotkit::detail
