// rotkit internals: scalar plumbing shared by every header (not part of the public API).
//
// - value_of(x): the plain floating-point value of a scalar (itself for float/double/long
//   double, the value part for autodiff jets such as ceres::Jet), used for validation and
//   messages only, never for the math itself.
// - pi constants split into a head and a tail (pi = hi + lo exactly to ~2^-64 relative), so
//   that range reductions such as a - 2*pi lose no accuracy.
// - exact power-of-two scaling and error-free transformations (TwoProd, TwoSum).
// Rotation math (norms included) lives in kernels/ (see kernels/kernels.hpp).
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

// pi = pi_hi + pi_lo. The tail is exact to well below the head's last bit for every type.
// Each format has its own tail, written out: one computed as literal − pi_hi in long double
// would be 0 wherever long double is no wider than R (binary64 long double: MSVC, Apple arm64,
// -mlong-double-64; binary128's own tail on aarch64 Linux).
template <typename R>
constexpr R pi_hi() {
  return static_cast<R>(3.14159265358979323846264338327950288L);
}
template <typename R>
constexpr R pi_lo() {
  constexpr int digits = std::numeric_limits<R>::digits;
  static_assert(digits == 24 || digits == 53 || digits == 64 || digits == 113, "pi_lo: a format without its tail");
  if constexpr (digits == 24) {
    return static_cast<R>(-8.74227800037248566167204971158028306e-8L);
  } else if constexpr (digits == 53) {
    return static_cast<R>(1.22464679914735317722606593227500106e-16L);
  } else if constexpr (digits == 64) {
    return static_cast<R>(-5.01655761266833202355732708033075701e-20L);
  } else {
    return static_cast<R>(8.67181013012378102479704402604335197e-35L);
  }
}

/// Is x finite? ADL-friendly so that jets use their own isfinite.
template <typename T>
bool is_finite(const T& x) {
  using std::isfinite;
  return isfinite(value_of(x));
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
