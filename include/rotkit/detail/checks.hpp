// rotkit internals: input checks shared by the public types, so that every entry point
// refuses the same inputs with the same message (not part of the API).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <string>

#include "../errors.hpp"
#include "../tolerances.hpp"
#include "kernels/norm.hpp"
#include "kernels/precision.hpp"
#include "numeric.hpp"

namespace rotkit::detail {

template <typename Derived>
bool all_finite(const Eigen::MatrixBase<Derived>& M) {
  for (Eigen::Index i = 0; i < M.size(); ++i)
    if (!is_finite(M(i))) return false;
  return true;
}

/// @throws non_finite_input naming `who` and `what` if x is NaN or Inf.
template <typename T>
void require_finite(const T& x, const char* who, const char* what) {
  if (!is_finite(x))
    throw non_finite_input(who, std::string(what) + " is NaN or Inf (" + fmt(x) + "); a finite value is required");
}

/// @throws non_finite_input naming `who` and `what` if a component of v is NaN or Inf.
template <typename Derived>
void require_finite_vector(const Eigen::MatrixBase<Derived>& v, const char* who, const char* what) {
  if (!all_finite(v))
    throw non_finite_input(who, std::string(what) + " has a NaN or Inf component; finite values are required");
}

/// Lengths of a rotation vector (radians) beyond which its angle modulo 2π cannot be
/// determined from its three components: the long-vector norm rotvec_to_quat uses
/// (norm3_long, triple-length) is within long_length_relative_error (2^-125) of the true
/// length, which must stay below eps: 2^73 ≈ 9.4e21 rad for double on every platform (the
/// value x86's long double double-length norm gave, kept without long double), 2^102 for float. A vector
/// along a coordinate axis has an exact length and no limit.
template <typename T>
real_t<T> rotation_vector_length_limit() {
  using W = real_t<work_t<T>>;
  return static_cast<real_t<T>>(W(eps<T>()) / long_length_relative_error<W>());
}

/// Rotation-vector input: finite components and a finite length (components near the
/// largest double can have a length that overflows; exp would then return NaN), and a length
/// whose residue modulo 2π is computable (rotation_vector_length_limit).
/// @throws non_finite_input naming `who` and `what`; invalid_input for a too long vector.
template <typename Derived>
void require_rotation_vector(const Eigen::MatrixBase<Derived>& r, const char* who, const char* what) {
  require_finite_vector(r, who, what);
  using T = typename Derived::Scalar;
  const T len = norm3(r[0], r[1], r[2]);
  if (!is_finite(len))
    throw non_finite_input(who, std::string(what) + " (" + fmt(r[0]) + ", " + fmt(r[1]) + ", " + fmt(r[2]) +
                                    ") has finite components but its length overflows to Inf; "
                                    "no rotation angle can be formed from it");
  const int zeros = (value_of(r[0]) == 0) + (value_of(r[1]) == 0) + (value_of(r[2]) == 0);
  if (zeros < 2 && value_of(len) > rotation_vector_length_limit<T>())
    throw invalid_input(who, std::string(what) + " (" + fmt(r[0]) + ", " + fmt(r[1]) + ", " + fmt(r[2]) + ") is " +
                                 fmt(len) + " rad long: beyond " + shortest(rotation_vector_length_limit<T>()) +
                                 " rad its angle modulo 2π cannot be determined from three components. Give the "
                                 "rotation as axis-angle (any finite angle is reduced exactly), or reduce the length first");
}

/// Axis-angle input: finite, and the axis of unit length within unit_norm_tolerance.
/// Returns the axis divided by its norm, so that an accepted axis gives the rotation about
/// its direction by exactly the angle (not by angle·‖axis‖).
/// @throws non_finite_input, invalid_input (non-unit axis, with its measured norm).
template <typename T>
Eigen::Matrix<T, 3, 1> require_axis_angle(const Eigen::Matrix<T, 3, 1>& axis, const T& angle, const char* who) {
  require_finite_vector(axis, who, "the axis");
  require_finite(angle, who, "the angle");
  const T n = norm3(axis[0], axis[1], axis[2]);
  if (!(std::fabs(value_of(n) - 1) <= unit_norm_tolerance<T>()))
    throw invalid_input(who, "the axis is not a unit vector (‖axis‖ = " + fmt(n) +
                                 ", |‖axis‖ − 1| exceeds the tolerance " + fmt(unit_norm_tolerance<T>()) +
                                 "). Normalize it first, or pass angle * axis.normalized() as a rotation vector "
                                 "(AxisAngle::normalized(axis, angle) is the explicit repair)");
  Eigen::Matrix<T, 3, 1> unit = axis;
  normalize3(unit[0], unit[1], unit[2]);
  return unit;
}

}  // namespace rotkit::detail
