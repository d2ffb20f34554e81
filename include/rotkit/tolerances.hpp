// rotkit — the named tolerances, scaled to the scalar type.
//
// Each is a small multiple of the scalar's machine epsilon (eps = 2.2e-16 for double,
// 1.2e-7 for float, 1.1e-19 for x86 long double), chosen from the measured error of
// rotkit's own conversions: rotkit's outputs pass its own checks with a wide margin, while
// matrices typed to 9 significant digits or computed in float do not pass a double check
// (project them with RotationMatrix::nearest). Conventions: docs/CONVENTIONS.md §6.
#pragma once

#include "detail/numeric.hpp"

namespace rotkit {

/// Largest max|RᵀR − I| (over all nine entries) that the checked RotationMatrix constructor
/// accepts: 128 eps (2.8e-14 for double, 1.5e-5 for float). The same value is used by
/// RotationMatrix::is_valid, so the predicate and the constructor always agree.
template <typename T>
constexpr detail::real_t<T> orthonormality_tolerance() {
  return 128 * detail::eps<T>();
}

/// Largest |‖q‖ − 1| that UnitQuaternion::from_wxyz / from_xyzw accept: 128 eps.
template <typename T>
constexpr detail::real_t<T> unit_norm_tolerance() {
  return 128 * detail::eps<T>();
}

/// Euler extraction reports gimbal lock when sin(d) <= this value, d being the distance of
/// the middle angle from its singular value (±π/2 Tait–Bryan, 0 or π proper Euler): 1 eps.
/// Below it the outer angles are not separable in the scalar's precision, and applying the
/// lock policy changes the reconstructed rotation by at most ~2·eps rad.
template <typename T>
constexpr detail::real_t<T> gimbal_lock_tolerance() {
  return detail::eps<T>();
}

/// `RotationMatrix::nearest` refuses matrices whose smallest singular value is below this
/// fraction of the largest (rank-deficient: no unique nearest rotation): 16 eps.
template <typename T>
constexpr detail::real_t<T> rank_tolerance() {
  return 16 * detail::eps<T>();
}

}  // namespace rotkit
