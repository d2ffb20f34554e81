// rotkit kernels: reductions of a single angle (radians) to its canonical range.
#pragma once

#include <cmath>
#include <type_traits>

#include "../numeric.hpp"

namespace rotkit::detail {

/// Reduces an angle known to lie in [-3pi, 3pi] into (-pi, pi], adding or subtracting 2pi in
/// two parts so that the result is as accurate as the input (the subtraction of the head is
/// exact by Sterbenz's lemma for |a| in [pi, 3pi]). No checks (the public, throwing
/// rotkit::wrap_to_pi takes any finite angle).
template <typename T>
T reduce_to_pi(T a) {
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

/// Any finite angle modulo 2π in (−π, π]: unchanged in range (+0 for −0), otherwise
/// atan2(sin a, cos a), whose argument reduction is exact (1e300 gives the residue to ~1 ulp).
template <typename T>
T wrap_angle(const T& a) {
  using std::atan2;
  using std::cos;
  using std::sin;
  using R = real_t<T>;
  const R v = value_of(a);
  if (v > -pi_hi<R>() && v <= pi_hi<R>()) return a + T(0);
  return reduce_to_pi<T>(atan2(sin(a), cos(a)));
}

/// a + π reduced to (−π, π], compensated.
template <typename T>
T add_pi(const T& a) {
  using R = real_t<T>;
  const R hi = pi_hi<R>(), lo = pi_lo<R>();
  return value_of(a) > 0 ? reduce_to_pi<T>((a - hi) - lo) : reduce_to_pi<T>((a + hi) + lo);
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

}  // namespace rotkit::detail
