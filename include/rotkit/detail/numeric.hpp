// rotkit internals: scalar plumbing shared by every header (not part of the public API).
//
// - value_of(x): the plain floating-point value of a scalar (itself for float/double/long
//   double, the value part for autodiff jets such as ceres::Jet), used for validation and
//   messages only, never for the math itself.
// - pi constants split into a head and a tail (pi = hi + lo exactly to ~2^-64 relative), so
//   that range reductions such as a - 2*pi lose no accuracy.
// - overflow/underflow-safe 3-vector norms (rotation vectors down to 1e-300 and below).
// - shortest round-trip formatting for error messages.
#pragma once

#include <charconv>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>

namespace rotkit::detail {

template <typename T, typename = void>
struct has_value_member : std::false_type {};
template <typename T>
struct has_value_member<T, std::void_t<decltype(std::declval<const T&>().a)>> : std::true_type {};

/// The floating-point value of `x`: `x` itself for built-in types, `x.a` (recursively) for
/// jets. Used only to validate inputs and format messages.
template <typename T>
auto value_of(const T& x) {
  if constexpr (std::is_floating_point_v<T>) {
    return x;
  } else if constexpr (std::is_arithmetic_v<T>) {
    return static_cast<double>(x);
  } else if constexpr (has_value_member<T>::value) {
    return value_of(x.a);
  } else {
    return static_cast<double>(x);
  }
}

/// The built-in floating-point type underlying scalar T.
template <typename T>
using real_t = std::decay_t<decltype(value_of(std::declval<T>()))>;

template <typename T>
constexpr real_t<T> eps() {
  return std::numeric_limits<real_t<T>>::epsilon();
}

// Wider working precision. A conversion computed in T and rounded at every step piles up
// several half-ulp errors (a product, a sum, an atan2, a division), which is why plain double
// code ends at 3–5e-16 rad; computed in a type with at least 8 more significand bits and
// rounded once at the end, each output is within ~0.5 ulp. wide_t<T> is that type when the
// platform has one: float -> double, double -> long double where it is wider (x86: 64-bit
// significand), otherwise T itself (then the T code path is used unchanged). Jets and other
// non-built-in scalars are never widened, so their derivatives are untouched.
template <typename T>
struct wider {
  using type = T;
};
template <>
struct wider<float> {
  using type = double;
};
template <>
struct wider<double> {
  using type = std::conditional_t<(std::numeric_limits<long double>::digits >=
                                   std::numeric_limits<double>::digits + 8),
                                  long double, double>;
};
template <typename T>
using wide_t = typename wider<T>::type;
template <typename T>
constexpr bool has_wider_v = !std::is_same_v<wide_t<T>, T>;

// pi = pi_hi + pi_lo. The tail is exact to well below the head's last bit for every type
// (long double gets its own tail: 64-bit significand on x86).
template <typename R>
constexpr R pi_hi() {
  return static_cast<R>(3.14159265358979323846264338327950288L);
}
template <typename R>
constexpr R pi_lo() {
  if constexpr (std::is_same_v<R, long double> && std::numeric_limits<long double>::digits == 64) {
    return -5.01655761266833202345e-20L;
  } else if constexpr (std::is_same_v<R, long double>) {
    return 0.0L;
  } else {
    return static_cast<R>(3.14159265358979323846264338327950288L -
                          static_cast<long double>(pi_hi<R>()));
  }
}

/// Is x finite? ADL-friendly so that jets use their own isfinite.
template <typename T>
bool is_finite(const T& x) {
  using std::isfinite;
  return isfinite(value_of(x));
}

/// Wraps an angle known to lie in [-3pi, 3pi] into (-pi, pi], adding or subtracting 2pi in
/// two parts so that the result is as accurate as the input (the subtraction of the head is
/// exact by Sterbenz's lemma for |a| in [pi, 3pi]).
template <typename T>
T wrap_to_pi(T a) {
  using R = real_t<T>;
  const R hi = pi_hi<R>(), lo = pi_lo<R>();
  const R v = value_of(a);
  if (v > hi) {
    a = (a - 2 * hi) - 2 * lo;
  } else if (v < -hi) {
    a = (a + 2 * hi) + 2 * lo;
  }
  // atan2(-0, -1) = -pi (rounded); the canonical range is (-pi, pi], so report +pi.
  if (value_of(a) == -hi) a = -a;
  return a + T(0);  // and +0 rather than −0
}

/// (k*pi/2) - t for k in {1, 2} and 0 <= t <= k*pi/2, with one rounding: the complement of an
/// accurately known small angle (middle Euler angles near the lock).
template <typename T>
T quarter_turns_minus(int k, const T& t) {
  using R = real_t<T>;
  const R hi = pi_hi<R>() * static_cast<R>(k) / 2;  // exact: k/2 is a power of two
  const R lo = pi_lo<R>() * static_cast<R>(k) / 2;
  const T s = hi - t;
  if constexpr (std::is_floating_point_v<T>) {
    const T err = (hi - s) - t;  // Fast2Sum, |hi| >= |t|: s + err == hi - t exactly
    return s + (err + lo);
  } else {
    return s + lo;
  }
}

/// x · 2^k for any k: exact whenever the result is normal, rounded once when it is subnormal,
/// ±Inf when it overflows (0 · 2^k is 0 for every k, never NaN). Built-in types use ldexp;
/// for jets the power of two is applied in two halves (a single 2^k overflows for k >= 1024,
/// which scaling a subnormal up to the unit range needs: 2^-1074 needs 2^1074).
template <typename T>
T times_pow2(const T& x, int k) {
  if constexpr (std::is_floating_point_v<T>) {
    return std::ldexp(x, k);
  } else {
    using R = real_t<T>;
    const int h = k / 2;
    return (x * std::ldexp(R(1), h)) * std::ldexp(R(1), k - h);
  }
}

/// Euclidean norm of a 3-vector without overflow or underflow (exact scaling by a power of
/// two when the squared norm would leave the normal range).
template <typename T>
T norm3(const T& a, const T& b, const T& c) {
  using std::abs;
  using std::sqrt;
  using R = real_t<T>;
  const T n2 = a * a + b * b + c * c;
  const R v = value_of(n2);
  constexpr R lo_ok = std::numeric_limits<R>::min() / std::numeric_limits<R>::epsilon();
  constexpr R hi_ok = std::numeric_limits<R>::max() / 4;
  if (v > lo_ok && v < hi_ok) return sqrt(n2);
  // Rescale by the largest magnitude, rounded to a power of two so scaling is exact.
  R m = std::fmax(std::fabs(value_of(a)), std::fmax(std::fabs(value_of(b)), std::fabs(value_of(c))));
  if (m == 0 || !std::isfinite(m)) return sqrt(n2);
  int e = 0;
  std::frexp(m, &e);
  const T sa = times_pow2(a, -e), sb = times_pow2(b, -e), sc = times_pow2(c, -e);
  return times_pow2(T(sqrt(sa * sa + sb * sb + sc * sc)), e);
}

/// The error-free product x·y = p + e exactly (TwoProd with one FMA), built-in R only.
template <typename R>
void two_prod(R x, R y, R& p, R& e) {
  p = x * y;
  e = std::fma(x, y, -p);
}

/// s + e = a + b exactly (Knuth's TwoSum, no precondition on the magnitudes).
template <typename R>
void two_sum(R a, R b, R& s, R& e) {
  s = a + b;
  const R bb = s - a;
  e = (a - (s - bb)) + (b - bb);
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

/// v / ‖v‖ for a non-zero finite 3-vector, exact in range (tiny, subnormal and huge vectors
/// included: the vector is scaled by a power of two so its largest component is in [0.5, 1)).
template <typename T>
void normalize3(T& a, T& b, T& c) {
  using std::sqrt;
  using R = real_t<T>;
  const R m = std::fmax(std::fabs(value_of(a)), std::fmax(std::fabs(value_of(b)), std::fabs(value_of(c))));
  int e = 0;
  std::frexp(m, &e);
  a = times_pow2(a, -e);
  b = times_pow2(b, -e);
  c = times_pow2(c, -e);
  const T n = sqrt(a * a + b * b + c * c);
  a = a / n;
  b = b / n;
  c = c / n;
}

/// Shortest decimal string that reads back to the same value (for messages and the CLI).
template <typename R>
std::string shortest(R x) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, res.ptr);
}

template <typename T>
std::string fmt(const T& x) {
  return shortest(value_of(x));
}

}  // namespace rotkit::detail
