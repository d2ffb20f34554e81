// rotkit internals: input checks shared by the public types, so that every entry point
// refuses the same inputs with the same message (not part of the API).
#pragma once

#include <Eigen/Core>
#include <string>

#include "../errors.hpp"
#include "../tolerances.hpp"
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
    throw non_finite_input(std::string("rotkit::") + who + ": " + what + " is NaN or Inf (" + fmt(x) +
                           "); a finite value is required");
}

/// @throws non_finite_input naming `who` and `what` if a component of v is NaN or Inf.
template <typename Derived>
void require_finite_vector(const Eigen::MatrixBase<Derived>& v, const char* who, const char* what) {
  if (!all_finite(v))
    throw non_finite_input(std::string("rotkit::") + who + ": " + what +
                           " has a NaN or Inf component; finite values are required");
}

/// Rotation-vector input: finite components and a finite length (components near the
/// largest double can have a length that overflows; exp would then return NaN).
/// @throws non_finite_input naming `who` and `what`.
template <typename Derived>
void require_rotation_vector(const Eigen::MatrixBase<Derived>& r, const char* who, const char* what) {
  require_finite_vector(r, who, what);
  if (!is_finite(norm3(r[0], r[1], r[2])))
    throw non_finite_input(std::string("rotkit::") + who + ": " + what + " (" + fmt(r[0]) + ", " + fmt(r[1]) +
                           ", " + fmt(r[2]) + ") has finite components but its length overflows to Inf; "
                           "no rotation angle can be formed from it");
}

/// Axis-angle input: finite, and the axis of unit length within unit_norm_tolerance.
/// @throws non_finite_input, invalid_input (non-unit axis, with its measured norm).
template <typename T>
void require_axis_angle(const Eigen::Matrix<T, 3, 1>& axis, const T& angle, const char* who) {
  require_finite_vector(axis, who, "the axis");
  require_finite(angle, who, "the angle");
  const T n = norm3(axis[0], axis[1], axis[2]);
  if (!(std::fabs(value_of(n) - 1) <= unit_norm_tolerance<T>()))
    throw invalid_input(std::string("rotkit::") + who + ": the axis is not a unit vector (‖axis‖ = " +
                        fmt(n) + ", |‖axis‖ − 1| exceeds the tolerance " +
                        fmt(unit_norm_tolerance<T>()) +
                        "). Normalize it first, or pass angle * axis.normalized() as a rotation vector");
}

}  // namespace rotkit::detail
