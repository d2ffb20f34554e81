// rotkit kernels: Euclidean norms and normalization without overflow or underflow.
//
// One scaling rule for every length in the library: when the squared norm would leave the
// normal range, the vector is scaled by the power of two that brings its largest component
// into [0.5, 1) (exact), measured there and scaled back.
#pragma once

#include <cmath>
#include <limits>

#include "../numeric.hpp"
#include "types.hpp"

namespace rotkit::detail {

/// Sum of squares in a fixed order: a² + b² + c² for 3-vectors (left to right), Eigen's
/// squaredNorm() for 4-vectors (its pairwise order; the quaternion norms were always that).
template <typename T>
T sum_of_squares(const Vec3<T>& v) {
  return v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
}
template <typename T>
T sum_of_squares(const Vec4<T>& v) {
  return v.squaredNorm();
}

/// Is a squared norm safely inside the normal range (so sqrt of it needs no rescaling)?
template <typename T>
bool squared_norm_in_range(const T& n2) {
  using R = real_t<T>;
  const R v = value_of(n2);
  return v > std::numeric_limits<R>::min() / eps<T>() && v < std::numeric_limits<R>::max() / 8;
}

/// The exponent e with max|v_i| in [2^(e−1), 2^e) (frexp of the largest magnitude); 0 for a
/// zero vector. `finite` is false when the largest magnitude is not finite.
template <typename V>
int max_exponent(const V& v, bool* nonzero_finite = nullptr) {
  real_t<typename V::Scalar> m = 0;
  for (Eigen::Index i = 0; i < v.size(); ++i) m = std::fmax(m, std::fabs(value_of(v(i))));
  if (nonzero_finite) *nonzero_finite = m != 0 && std::isfinite(m);
  int e = 0;
  if (m > 0) std::frexp(m, &e);
  return e;
}

/// v · 2^k, component by component (exact in the normal range).
template <typename V>
V scaled_pow2(const V& v, int k) {
  V s;
  for (Eigen::Index i = 0; i < v.size(); ++i) s(i) = times_pow2(v(i), k);
  return s;
}

/// ‖v‖ of a 3- or 4-vector without overflow or underflow.
template <typename V>
typename V::Scalar norm_of(const V& v) {
  using std::sqrt;
  using T = typename V::Scalar;
  const T n2 = sum_of_squares(v);
  if (squared_norm_in_range(n2)) return sqrt(n2);
  bool ok = false;
  const int e = max_exponent(v, &ok);
  if (!ok) return sqrt(n2);
  return times_pow2(T(sqrt(sum_of_squares(scaled_pow2(v, -e)))), e);  // largest component in [0.5, 1)
}

/// Euclidean norm of (a, b, c) without overflow or underflow.
template <typename T>
T norm3(const T& a, const T& b, const T& c) {
  return norm_of(Vec3<T>(a, b, c));
}

/// Euclidean norm of a 4-vector without overflow or underflow.
template <typename T>
T norm4(const Vec4<T>& q) {
  return norm_of(q);
}

/// q / ‖q‖ for a non-zero finite q, exact in range (tiny and huge quaternions included).
template <typename T>
Vec4<T> quat_normalized(const Vec4<T>& q) {
  using std::sqrt;
  const T n2 = sum_of_squares(q);
  if (squared_norm_in_range(n2)) return q / sqrt(n2);
  const Vec4<T> s = scaled_pow2(q, -max_exponent(q));  // largest component in [0.5, 1)
  return s / sqrt(sum_of_squares(s));
}

/// v / ‖v‖ for a non-zero finite 3-vector, exact in range (tiny, subnormal and huge vectors
/// included: the vector is always scaled so its largest component is in [0.5, 1) first).
template <typename T>
void normalize3(T& a, T& b, T& c) {
  using std::sqrt;
  const Vec3<T> s = scaled_pow2(Vec3<T>(a, b, c), -max_exponent(Vec3<T>(a, b, c)));
  const T n = sqrt(sum_of_squares(s));
  a = s[0] / n;
  b = s[1] / n;
  c = s[2] / n;
}

/// The length of (a, b, c) as an unevaluated sum hi + lo, accurate to ~2^-2p relative (p the
/// significand bits of R), for lengths far beyond what one rounded norm can reduce modulo a
/// full turn accurately. Components are scaled by a power of two first (exact), so any finite
/// vector works; hi is ±Inf only when the length itself overflows. Built-in R only.
template <typename R>
void norm3_dd(R a, R b, R c, R& hi, R& lo) {
  const R m = std::fmax(std::fabs(a), std::fmax(std::fabs(b), std::fabs(c)));
  hi = m;
  lo = 0;
  if (m == 0 || !std::isfinite(m)) return;
  int e = 0;
  std::frexp(m, &e);
  const R x[3] = {std::ldexp(a, -e), std::ldexp(b, -e), std::ldexp(c, -e)};
  // Sum of squares in double-length arithmetic: each square exact as p + err (TwoProd), the
  // three heads added with TwoSum, the tails added plainly (they are 2^-p smaller).
  R s = 0, t = 0;
  for (const R v : x) {
    R p, pe, q, qe;
    two_prod(v, v, p, pe);
    two_sum(s, p, q, qe);
    s = q;
    t += pe + qe;
  }
  // sqrt(s + t) = h + (s − h² + t) / (2h), h = sqrt(s) rounded, h² − s computed exactly.
  const R h = std::sqrt(s);
  const R r = (std::fma(-h, h, s) + t) / (2 * h);
  two_sum(h, r, hi, lo);
  hi = std::ldexp(hi, e);
  lo = std::ldexp(lo, e);
}

}  // namespace rotkit::detail
