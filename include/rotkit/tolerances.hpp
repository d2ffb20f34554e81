// rotkit — the named tolerances, scaled to the scalar type.
//
// Each is a small multiple of the scalar's machine epsilon (eps = 2.2e-16 for double,
// 1.2e-7 for float, 1.1e-19 for x86 long double), chosen from the measured error of
// rotkit's own conversions: rotkit's outputs pass its own checks with a wide margin, while
// matrices typed to 9 significant digits or computed in float do not pass a double check
// (project them with RotationMatrix::nearest). Conventions: docs/CONVENTIONS.md §6.
//
// Every tolerance rotkit uses as a default lives here, as a function template of the scalar:
// the eps multiples are constexpr; the sqrt(eps) ones cannot be in C++17 (std::sqrt is not
// constexpr) and are plain functions. This header includes nothing else of rotkit's public API.
#pragma once

#include <cmath>

#include "detail/numeric.hpp"

namespace rotkit {

/// Largest max|RᵀR − I| (over all nine entries) that the checked RotationMatrix constructor
/// accepts: 128 eps (2.8e-14 for double, 1.5e-5 for float). The same value is used by
/// RotationMatrix::is_valid, so the predicate and the constructor always agree.
template <typename T>
constexpr detail::real_t<T> orthonormality_tolerance() {
  return 128 * detail::eps<T>();
}

/// Largest max|RᵀR − I| that RotationMatrix::from_drifted (and Python's scipy-compatible
/// Rotation.from_matrix) treats as drift, i.e. repairs by projection instead of refusing:
/// 1e-6, but never below 16 × orthonormality_tolerance (float: 2.4e-4).
///
/// Why 1e-6 for double: a product of two rotations adds about one eps of defect, so a matrix
/// integrated step by step drifts by ~eps per step in the worst case (measured: 128 eps
/// after ~70 steps of 1e-3 rad, ~5e4 eps = 1.1e-11 after an hour at 100 Hz); 1e-6 is 4.5e9
/// eps, i.e. years of such integration, and 3.6e7 times orthonormality_tolerance. A matrix
/// that is no rotation (a scale error, a shear, a wrong sign, entries typed to five digits or fewer)
/// has a defect of 1e-5 and more: the ten decades between the two keep them apart.
template <typename T>
constexpr detail::real_t<T> drift_tolerance() {
  using R = detail::real_t<T>;
  return R(1e-6) > 16 * orthonormality_tolerance<T>() ? R(1e-6) : 16 * orthonormality_tolerance<T>();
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

/// Default tolerance of every `is_approx` (RotationMatrix, UnitQuaternion): two rotations
/// are "approximately equal" when their angular distance is <= 1000 eps radians (2.2e-13 for
/// double, 1.2e-4 for float). rotkit's conversions are accurate to a few eps (docs/accuracy.md:
/// worst 7e-16 rad) and a product adds about one eps, so a rotation carried through every
/// representation, or through hundreds of compositions, still compares equal, while any
/// physically different rotation (an error of a microradian, say) does not. Pass an explicit
/// tolerance for rotations read from text, computed in float, or integrated over many steps.
template <typename T>
constexpr detail::real_t<T> approx_tolerance() {
  return 1000 * detail::eps<T>();
}

/// Default relative tolerance of the skew-symmetry checks (vee, angular_velocity_*): a matrix
/// M is accepted as skew when max|M + Mᵀ| <= tol · max|M|. sqrt(eps) (1.5e-8 for double,
/// 3.5e-4 for float): products such as RᵀṘ computed by rotkit are skew to a few eps, and a
/// central finite difference with step h has a symmetric part of relative size ~ (h|ω|)²,
/// so this catches a wrong Ṙ (not tangent to SO(3) at R) without rejecting honest rounding.
template <typename T>
detail::real_t<T> skew_tolerance() {
  using std::sqrt;
  return sqrt(detail::eps<T>());
}

/// Default tolerance of the inverse maps Θ̇ = E⁻¹ ω: the configuration is refused when the
/// middle angle is within sqrt(eps) radians (1.5e-8 for double, 3.5e-4 for float) of gimbal
/// lock (euler_lock_distance <= tol). |det E| = sin(distance), and the relative error of the
/// computed rates grows like eps / sin(distance), so beyond this point at least half of the
/// digits would be noise and the rates themselves exceed |ω| / sqrt(eps). Pass a larger
/// tolerance to keep further away (Drake refuses |cos pitch| < 0.008, i.e. 0.46°).
template <typename T>
detail::real_t<T> euler_rate_lock_tolerance() {
  using std::sqrt;
  return sqrt(detail::eps<T>());
}

}  // namespace rotkit
