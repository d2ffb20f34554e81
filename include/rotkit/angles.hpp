// rotkit — angle helpers: degrees <-> radians and wrapping to (−π, π].
#pragma once

#include "detail/checks.hpp"
#include "detail/numeric.hpp"

namespace rotkit {

/// π in the scalar's precision (correctly rounded for float, double and long double).
template <typename T>
constexpr detail::real_t<T> pi() {
  return detail::pi_hi<detail::real_t<T>>();
}

/// Degrees to radians: deg · π/180, rounded once (computed in long double for float and
/// double, so e.g. 90° gives the correctly rounded π/2).
template <typename T>
T deg_to_rad(const T& deg) {
  constexpr long double k = 3.14159265358979323846264338327950288L / 180.0L;
  if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) {
    return static_cast<T>(static_cast<long double>(deg) * k);
  } else {
    return deg * static_cast<detail::real_t<T>>(k);
  }
}

/// Radians to degrees: rad · 180/π, rounded once (as deg_to_rad).
template <typename T>
T rad_to_deg(const T& rad) {
  constexpr long double k = 180.0L / 3.14159265358979323846264338327950288L;
  if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) {
    return static_cast<T>(static_cast<long double>(rad) * k);
  } else {
    return rad * static_cast<detail::real_t<T>>(k);
  }
}

/// The angle equal to `a` modulo 2π in (−π, π] (radians). Angles already in range are
/// returned unchanged; others are reduced as atan2(sin a, cos a), whose argument reduction
/// is exact, so even a = 1e300 gives the true residue to ~1 ulp.
/// @throws non_finite_input for NaN/Inf.
template <typename T>
T wrap_to_pi(const T& a) {
  using std::atan2;
  using std::cos;
  using std::sin;
  using R = detail::real_t<T>;
  detail::require_finite(a, "wrap_to_pi", "the angle");
  const R v = detail::value_of(a);
  if (v > -detail::pi_hi<R>() && v <= detail::pi_hi<R>()) return a + T(0);  // +0 for −0
  return detail::wrap_to_pi<T>(atan2(sin(a), cos(a)));
}

}  // namespace rotkit
