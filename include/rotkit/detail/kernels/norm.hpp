// rotkit kernels: Euclidean norms and normalization without overflow or underflow, and the
// double-length helpers (error-free products and sums) the accurate kernels share.
//
// One scaling rule for every length in the library, lane-generic (kernels/lane.hpp): the
// vector is multiplied by a power of two chosen from its largest magnitude by two compares
// and two selects (norm_scale), so that the squares and the error terms of their exact
// products are normal and finite; measured there and scaled back. Scaling by a power of two
// is exact, so in the range where no scaling is needed (the usual case) the results are
// bit for bit those of the unscaled formula.
#pragma once

#include <cmath>
#include <limits>
#include <type_traits>

#include "../numeric.hpp"
#include "angle.hpp"  // lane_real_t
#include "inline.hpp"
#include "lane.hpp"
#include "types.hpp"

namespace rotkit::detail {

/// 2^k as a constant expression (k within the type's range).
template <typename R>
constexpr R pow2(int k) {
  R r = 1, b = k >= 0 ? R(2) : R(0.5);
  for (int n = k >= 0 ? k : -k; n > 0; n >>= 1) {
    if (n & 1) r *= b;
    if (n > 1) b *= b;
  }
  return r;
}

/// The power of two f that brings a vector whose largest magnitude is m into the range where
/// its squares (and the error terms of their exact products) are normal and their sum of
/// three or four cannot overflow: f = 1 for m in [2^lo, 2^hi] (lo = −483, hi = 510 for
/// double), else the factor that moves the whole finite range below or above into it.
template <typename L>
ROTKIT_KERNEL_INLINE L norm_scale(const L& m) {
  using R = lane_real_t<L>;
  using O = lane_ops<L>;
  constexpr int p = std::numeric_limits<R>::digits, emin = std::numeric_limits<R>::min_exponent,
                emax = std::numeric_limits<R>::max_exponent;
  constexpr int lo = (emin - 1 + p) / 2 + 2, hi = emax / 2 - 2;
  constexpr R small = pow2<R>(lo), up = pow2<R>(lo - (emin - p)), big = pow2<R>(hi), down = pow2<R>(hi - emax);
  return O::select(m < L(small), L(up), O::select(m > L(big), L(down), L(R(1))));
}

/// The answer of the `_needs_scalar` predicates of kernels that have no out-of-range inputs:
/// "no lane", as a type of its own, so that the batch engine drops the test at compile time
/// (engine::and_not); it converts to false.
struct NoLane {
  constexpr operator bool() const { return false; }  // NOLINT: a predicate's answer, used as one
};
template <typename L>
constexpr NoLane no_lane() {
  return {};
}

template <typename L>
ROTKIT_KERNEL_INLINE L max_abs3(const L& a, const L& b, const L& c) {
  using O = lane_ops<L>;
  return O::fmax(O::abs(a), O::fmax(O::abs(b), O::abs(c)));
}

/// Sum of squares in a fixed order: a² + b² + c² for 3-vectors (left to right),
/// (w² + x²) + (y² + z²) for 4-vectors.
template <typename L>
ROTKIT_KERNEL_INLINE L sum_of_squares(const Vec3<L>& v) {
  return v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
}
template <typename L>
ROTKIT_KERNEL_INLINE L sum_of_squares(const Vec4<L>& v) {
  return (v[0] * v[0] + v[1] * v[1]) + (v[2] * v[2] + v[3] * v[3]);
}

/// Euclidean norm of (a, b, c) without overflow or underflow.
template <typename T>
ROTKIT_KERNEL_INLINE T norm3(const T& a, const T& b, const T& c) {
  using O = lane_ops<T>;
  const T f = norm_scale(max_abs3(a, b, c));
  return O::sqrt(sum_of_squares(Vec3<T>(a * f, b * f, c * f))) / f;
}

/// Euclidean norm of a 4-vector without overflow or underflow.
template <typename T>
ROTKIT_KERNEL_INLINE T norm4(const Vec4<T>& q) {
  using O = lane_ops<T>;
  const T f = norm_scale(O::fmax(O::abs(q[0]), max_abs3(q[1], q[2], q[3])));
  return O::sqrt(sum_of_squares(Vec4<T>(q * f))) / f;
}

/// q / ‖q‖ for a non-zero finite q, exact in range (tiny and huge quaternions included).
template <typename T>
ROTKIT_KERNEL_INLINE Vec4<T> quat_normalized(const Vec4<T>& q) {
  using O = lane_ops<T>;
  const Vec4<T> s = q * norm_scale(O::fmax(O::abs(q[0]), max_abs3(q[1], q[2], q[3])));
  return s / O::sqrt(sum_of_squares(s));
}

/// v / ‖v‖ for a non-zero finite 3-vector (tiny, subnormal and huge vectors included).
template <typename T>
ROTKIT_KERNEL_INLINE void normalize3(T& a, T& b, T& c) {
  using O = lane_ops<T>;
  const T f = norm_scale(max_abs3(a, b, c));
  const Vec3<T> s(a * f, b * f, c * f);
  const T n = O::sqrt(sum_of_squares(s));
  a = s[0] / n;
  b = s[1] / n;
  c = s[2] / n;
}

// ---- double-length arithmetic on lanes ----------------------------------------------------
//
// A value hi + lo with |lo| <= ~ulp(hi) (not always renormalized: a sum hi + lo that is
// rounded once at the end is all the kernels need). For jets two_prod returns lo = 0, so the
// derivatives ride on the hi parts and stay exact to first order.

template <typename L>
struct DD {
  L hi, lo;
};

/// a·b exactly.
template <typename L>
ROTKIT_KERNEL_INLINE DD<L> dd_prod(const L& a, const L& b) {
  DD<L> r;
  lane_ops<L>::two_prod(a, b, r.hi, r.lo);
  return r;
}

/// a + b exactly.
template <typename L>
ROTKIT_KERNEL_INLINE DD<L> dd_sum(const L& a, const L& b) {
  DD<L> r;
  lane_two_sum(a, b, r.hi, r.lo);
  return r;
}

/// x + y, double-length (errors ~2^-2p relative).
template <typename L>
ROTKIT_KERNEL_INLINE DD<L> dd_add(const DD<L>& x, const DD<L>& y) {
  DD<L> s = dd_sum(x.hi, y.hi);
  s.lo += x.lo + y.lo;
  return s;
}

/// x + b for a plain b.
template <typename L>
ROTKIT_KERNEL_INLINE DD<L> dd_add(const DD<L>& x, const L& b) {
  DD<L> s = dd_sum(x.hi, b);
  s.lo += x.lo;
  return s;
}

/// −x.
template <typename L>
ROTKIT_KERNEL_INLINE DD<L> dd_neg(const DD<L>& x) {
  return {L(-x.hi), L(-x.lo)};
}

/// m ? a : b, lane by lane.
template <typename L, typename M>
ROTKIT_KERNEL_INLINE DD<L> dd_select(const M& m, const DD<L>& a, const DD<L>& b) {
  return {lane_ops<L>::select(m, a.hi, b.hi), lane_ops<L>::select(m, a.lo, b.lo)};
}

/// x·b for a plain b (relative error ~2^-2p).
template <typename L>
ROTKIT_KERNEL_INLINE DD<L> dd_mul(const DD<L>& x, const L& b) {
  DD<L> p = dd_prod(x.hi, b);
  p.lo += x.lo * b;
  return p;
}

/// x·y (relative error ~2^-2p).
template <typename L>
ROTKIT_KERNEL_INLINE DD<L> dd_mul(const DD<L>& x, const DD<L>& y) {
  DD<L> p = dd_prod(x.hi, y.hi);
  p.lo += x.hi * y.lo + x.lo * y.hi;
  return p;
}

/// x / y (relative error ~2^-2p): the quotient of the heads, corrected by the exact residual
/// x.hi − q·y.hi (Sterbenz: q·y.hi is within a factor 2 of x.hi).
template <typename L>
ROTKIT_KERNEL_INLINE DD<L> dd_div(const DD<L>& x, const DD<L>& y) {
  const L q = x.hi / y.hi;
  const DD<L> p = dd_prod(q, y.hi);
  return {q, (((x.hi - p.hi) - p.lo) + x.lo - q * y.lo) / y.hi};
}

/// x / y with inv = 1/y.hi precomputed (several quotients by one divisor): q = x.hi·inv need
/// not be the rounded quotient, the exact residual x.hi − q·y.hi corrects it all the same.
template <typename L>
ROTKIT_KERNEL_INLINE DD<L> dd_div_inv(const DD<L>& x, const DD<L>& y, const L& inv) {
  const L q = x.hi * inv;
  const DD<L> p = dd_prod(q, y.hi);
  return {q, ((((x.hi - p.hi) - p.lo) + x.lo) - q * y.lo) * inv};
}

/// sqrt(x) (relative error ~2^-2p) for x > 0: h = sqrt(x.hi) and one Newton correction
/// (x − h²)/(2h) with h² exact.
template <typename L>
ROTKIT_KERNEL_INLINE DD<L> dd_sqrt(const DD<L>& x) {
  const L h = lane_ops<L>::sqrt(x.hi);
  const DD<L> h2 = dd_prod(h, h);
  return {h, (((x.hi - h2.hi) - h2.lo) + x.lo) / (L(2) * h)};
}

/// Renormalized: hi = fl(hi + lo), for comparisons.
template <typename L>
ROTKIT_KERNEL_INLINE DD<L> dd_renorm(const DD<L>& x) {
  DD<L> r;
  lane_fast_two_sum(x.hi, x.lo, r.hi, r.lo);
  return r;
}

/// The rounded value hi + lo.
template <typename L>
ROTKIT_KERNEL_INLINE L dd_value(const DD<L>& x) {
  return x.hi + x.lo;
}

/// The sum of squares of n double-length values, double-length. Valid in the range where no
/// scaling is needed (norm_scale = 1).
template <typename L, int N>
ROTKIT_KERNEL_INLINE DD<L> dd_sum_of_squares(const DD<L> (&v)[N]) {
  DD<L> s = dd_prod(v[0].hi, v[0].hi);
  s.lo += L(2) * v[0].hi * v[0].lo;
  for (int i = 1; i < N; ++i) {
    const DD<L> p = dd_prod(v[i].hi, v[i].hi);
    s = dd_add(s, p);
    s.lo += L(2) * v[i].hi * v[i].lo;
  }
  return s;
}

// ---- long rotation vectors (built-in scalars only, never on SIMD lanes) -------------------

/// The length of (a, b, c) as an unevaluated sum hi + mid + lo, relative error below
/// 2^(6 − 3p) (p the significand bits of R: ~2^-153 for double), for lengths far beyond what
/// one rounded norm can reduce modulo a full turn: at 2^73 rad the residue is still exact to
/// ~2^-80 rad. Components are scaled by a power of two first (exact), so any finite vector
/// works; hi is ±Inf only when the length itself overflows. Built-in R only.
///
/// The six parts of the three exact squares (TwoProd) are summed exactly as an expansion
/// (TwoSum), h = sqrt of its leading part, and two Newton corrections, each from the residual
/// S − (h + h1)² formed exactly as an expansion again.
template <typename R>
void norm3_long(R a, R b, R c, R& hi, R& mid, R& lo) {
  const R m = std::fmax(std::fabs(a), std::fmax(std::fabs(b), std::fabs(c)));
  hi = m;
  mid = lo = 0;
  if (m == 0 || !std::isfinite(m)) return;
  int e = 0;
  std::frexp(m, &e);
  const R x[3] = {std::ldexp(a, -e), std::ldexp(b, -e), std::ldexp(c, -e)};
  // Exact expansion arithmetic (Shewchuk's grow-expansion), at most 12 parts here.
  R ex[16];
  int n = 0;
  const auto grow = [&](R v) {
    for (int i = 0; i < n; ++i) {
      R s, t;
      two_sum(ex[i], v, s, t);
      ex[i] = t;
      v = s;
    }
    ex[n++] = v;
    int k = 0;  // drop zeros, keep the order (increasing magnitude, largest last)
    for (int i = 0; i < n; ++i)
      if (ex[i] != 0) ex[k++] = ex[i];
    n = k;
  };
  const auto value = [&] {
    R s = 0;
    for (int i = 0; i < n; ++i) s += ex[i];
    return s;
  };
  for (const R v : x) {
    R p, pe;
    two_prod(v, v, p, pe);
    grow(p);
    grow(pe);
  }
  const R S0 = value();
  const R h = std::sqrt(S0);
  R p, pe;
  two_prod(h, h, p, pe);
  grow(-p);
  grow(-pe);
  const R h1 = value() / (2 * h);  // S − h², exact as an expansion, then rounded once
  R q, qe, u, ue;
  two_prod(2 * h, h1, q, qe);
  two_prod(h1, h1, u, ue);
  grow(-q);
  grow(-qe);
  grow(-u);
  grow(-ue);
  const R h2 = value() / (2 * h);  // S − (h + h1)²
  hi = std::ldexp(h, e);
  mid = std::ldexp(h1, e);
  lo = std::ldexp(h2, e);
}

/// The relative error bound of norm3_long that the rotation-vector length limits are built
/// on (detail/checks.hpp): 2^-125, the bound the limits were established with (x86's
/// long double double-length norm of the first implementation). norm3_long is well inside it for double
/// (~2^-153) and for long double.
template <typename R>
constexpr R long_length_relative_error() {
  return pow2<R>(-125);
}

}  // namespace rotkit::detail
