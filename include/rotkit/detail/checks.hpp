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

}  // namespace rotkit::detail

namespace rotkit {

// The measurements behind the rotation-vector and axis checks below. They are public (the
// non-throwing checks UnitQuaternion::measure_rotation_vector and AxisAngle::measure_axis
// return them) but live here, beside the one check that decides by them, because
// UnitQuaternion, RotationMatrix and AxisAngle all refuse through that check.

/// What from_rotation_vector (UnitQuaternion, RotationMatrix, AxisAngle) checks of a rotation
/// vector r (radians), measured without throwing: it accepts r exactly when is_valid().
template <typename T>
struct RotationVectorDefect {
  bool finite = true;  ///< three finite components
  /// |r| (norm3: no overflow in the squares); +Inf when the length itself overflows. Only
  /// measured for finite components (0 otherwise).
  T length{0};
  /// Finite length beyond rotation_vector_length_limit, off the coordinate axes: its angle
  /// modulo 2π cannot be determined from the three components.
  bool too_long = false;
  /// Finite components whose length overflows the largest T.
  bool length_overflows() const { return finite && !detail::is_finite(length); }
  /// True when from_rotation_vector accepts r.
  bool is_valid() const { return finite && !length_overflows() && !too_long; }
};

/// An axis as the axis-angle constructors check it (AxisAngle::measure_axis), without throwing:
/// AxisAngle(axis, angle) and from_axis_angle accept it exactly when is_unit(unit_norm_tolerance<T>()),
/// AxisAngle::normalized when is_normalizable().
template <typename T>
struct AxisDefect {
  bool finite = true;  ///< three finite components
  T norm{1};           ///< ‖axis‖ (norm3: +Inf only where the norm exceeds the largest T)
  detail::real_t<T> defect{0};  ///< |‖axis‖ − 1| (of the value part, for jets)
  /// The zero axis (finite, norm 0): no direction, refused even by AxisAngle::normalized.
  bool is_zero() const { return finite && detail::value_of(norm) == 0; }
  /// True when AxisAngle::normalized accepts it: finite and not zero.
  bool is_normalizable() const { return finite && detail::value_of(norm) != 0; }
  /// True when the checked axis-angle constructors accept it at tolerance `tol`.
  bool is_unit(detail::real_t<T> tol) const { return finite && defect <= tol; }
};

}  // namespace rotkit

namespace rotkit::detail {

/// The measurement require_rotation_vector decides by (never throws).
template <typename Derived>
RotationVectorDefect<typename Derived::Scalar> measure_rotation_vector(const Eigen::MatrixBase<Derived>& r) {
  using T = typename Derived::Scalar;
  RotationVectorDefect<T> d;
  d.finite = all_finite(r);
  if (!d.finite) return d;
  d.length = norm3(r[0], r[1], r[2]);
  const int zeros = (value_of(r[0]) == 0) + (value_of(r[1]) == 0) + (value_of(r[2]) == 0);
  d.too_long = is_finite(d.length) && zeros < 2 && value_of(d.length) > rotation_vector_length_limit<T>();
  return d;
}

/// The message require_rotation_vector throws for a refused r (d = its measurement; `what`
/// names the vector, e.g. "the rotation vector"); "" when d.is_valid().
template <typename Derived>
std::string rotation_vector_message(const Eigen::MatrixBase<Derived>& r,
                                    const RotationVectorDefect<typename Derived::Scalar>& d, const char* what) {
  using T = typename Derived::Scalar;
  if (!d.finite) return std::string(what) + " has a NaN or Inf component; finite values are required";
  if (d.length_overflows())
    return std::string(what) + " (" + fmt(r[0]) + ", " + fmt(r[1]) + ", " + fmt(r[2]) +
           ") has finite components but its length overflows to Inf; no rotation angle can be formed from it";
  if (d.too_long)
    return std::string(what) + " (" + fmt(r[0]) + ", " + fmt(r[1]) + ", " + fmt(r[2]) + ") is " + fmt(d.length) +
           " rad long: beyond " + shortest(rotation_vector_length_limit<T>()) +
           " rad its angle modulo 2π cannot be determined from three components. Give the "
           "rotation as axis-angle (any finite angle is reduced exactly), or reduce the length first";
  return std::string();
}

/// Rotation-vector input: finite components and a finite length (components near the
/// largest double can have a length that overflows; exp would then return NaN), and a length
/// whose residue modulo 2π is computable (rotation_vector_length_limit): measure_rotation_vector
/// and a throw.
/// @throws non_finite_input naming `who` and `what`; invalid_input for a too long vector.
template <typename Derived>
void require_rotation_vector(const Eigen::MatrixBase<Derived>& r, const char* who, const char* what) {
  const auto d = measure_rotation_vector(r);
  if (d.is_valid()) return;
  if (d.too_long) throw invalid_input(who, rotation_vector_message(r, d, what));
  throw non_finite_input(who, rotation_vector_message(r, d, what));
}

/// The measurement require_axis_angle decides by (never throws).
template <typename T>
AxisDefect<T> measure_axis(const Eigen::Matrix<T, 3, 1>& axis) {
  AxisDefect<T> d;
  d.finite = all_finite(axis);
  d.norm = norm3(axis[0], axis[1], axis[2]);
  d.defect = std::fabs(value_of(d.norm) - 1);
  return d;
}

/// Axis-angle input: finite, and the axis of unit length within unit_norm_tolerance
/// (measure_axis). Returns the axis divided by its norm, so that an accepted axis gives the
/// rotation about its direction by exactly the angle (not by angle·‖axis‖).
/// @throws non_finite_input, invalid_input (non-unit axis, with its measured norm).
template <typename T>
Eigen::Matrix<T, 3, 1> require_axis_angle(const Eigen::Matrix<T, 3, 1>& axis, const T& angle, const char* who) {
  require_finite_vector(axis, who, "the axis");
  require_finite(angle, who, "the angle");
  const AxisDefect<T> d = measure_axis(axis);
  if (!d.is_unit(unit_norm_tolerance<T>()))
    throw invalid_input(who, "the axis is not a unit vector (‖axis‖ = " + fmt(d.norm) +
                                 ", |‖axis‖ − 1| exceeds the tolerance " + fmt(unit_norm_tolerance<T>()) +
                                 "). Normalize it first, or pass angle * axis.normalized() as a rotation vector "
                                 "(AxisAngle::normalized(axis, angle) is the explicit repair)");
  Eigen::Matrix<T, 3, 1> unit = axis;
  normalize3(unit[0], unit[1], unit[2]);
  return unit;
}

}  // namespace rotkit::detail
