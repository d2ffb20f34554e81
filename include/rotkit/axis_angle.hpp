// rotkit — axis–angle and rotation vectors.
//
// Conventions: docs/CONVENTIONS.md §5. Axis–angle (n, θ) with unit axis n and θ in radians;
// the rotation vector is r = θ n, and exp/log of SO(3) map between rotation vectors and
// rotations. Outputs have θ in [0, π] (so |r| <= π); at θ = 0 the axis is reported as x.
// Accuracy: full relative precision for tiny angles (down to 1e-300 and subnormals, never
// rounded to zero) and at exactly π.
#pragma once

#include <Eigen/Core>

#include "detail/checks.hpp"
#include "detail/kernels/kernels.hpp"
#include "quaternion.hpp"
#include "rotation_matrix.hpp"

namespace rotkit {

/// A rotation by `angle()` radians about the unit vector `axis()` (right-hand rule).
/// Invariant: finite, ‖axis‖ = 1 within unit_norm_tolerance<T>(). Any finite angle is
/// accepted on construction; conversions *to* AxisAngle return angle in [0, π].
/// Default: the identity (axis x, angle 0).
template <typename T>
class AxisAngle {
 public:
  using Scalar = T;
  using Vector3 = Eigen::Matrix<T, 3, 1>;

  AxisAngle() : axis_(Vector3::UnitX()), angle_(0) {}

  /// Checked construction. The axis, accepted within unit_norm_tolerance, is stored divided
  /// by its norm, so the rotation is by exactly `angle` about its direction.
  /// @throws non_finite_input for NaN/Inf; invalid_input if the axis is not of unit length
  ///   (the message gives its norm and names AxisAngle::normalized as the repair).
  AxisAngle(const Vector3& axis, const T& angle)
      : axis_(detail::require_axis_angle<T>(axis, angle, "AxisAngle")), angle_(angle) {}

  /// Explicit repair: the rotation by `angle` (radians) about axis/‖axis‖, for any non-zero
  /// finite axis — tiny, subnormal (1e-312) and huge axes are normalized exactly (scaled by a
  /// power of two before dividing by the norm).
  /// @throws non_finite_input for NaN/Inf; invalid_input for a zero axis (it has no direction).
  static AxisAngle normalized(const Vector3& axis, const T& angle) {
    const char* who = "AxisAngle::normalized";
    detail::require_finite_vector(axis, who, "the axis");
    detail::require_finite(angle, who, "the angle");
    if (!measure_axis(axis).is_normalizable())
      throw invalid_input(who, "the axis is zero; it has no direction to normalize (for no rotation use the "
                               "axis (1, 0, 0) with angle 0)");
    Vector3 n = axis;
    detail::normalize3(n[0], n[1], n[2]);
    return AxisAngle(n, angle, Unchecked{});
  }

  /// The axis as the checked constructors measure it, without throwing: AxisAngle(axis, angle),
  /// UnitQuaternion::from_axis_angle and RotationMatrix::from_axis_angle accept it (with a
  /// finite angle) exactly when is_unit(unit_norm_tolerance<T>()), normalized() exactly when
  /// is_normalizable(); so a caller that must not throw (the conversion engine) asks it first.
  static AxisDefect<T> measure_axis(const Vector3& axis) { return detail::measure_axis(axis); }

  /// From a rotation vector r = θ n: θ = |r|, n = r/|r| (x for r = 0).
  /// @throws non_finite_input for NaN/Inf components or a length that overflows; invalid_input
  ///   beyond rotation_vector_length_limit (as UnitQuaternion::from_rotation_vector).
  static AxisAngle from_rotation_vector(const Vector3& r) {
    // A finite vector whose length overflows, or whose residue modulo 2π cannot be computed,
    // would give an infinite or meaningless angle: refused as by the other from_rotation_vector.
    detail::require_rotation_vector(r, "AxisAngle::from_rotation_vector", "the rotation vector");
    const T theta = detail::norm3(r[0], r[1], r[2]);
    if (detail::value_of(theta) == 0) return AxisAngle();
    Vector3 n = r;
    detail::normalize3(n[0], n[1], n[2]);  // exact for tiny vectors too
    return AxisAngle(n, theta, Unchecked{});
  }
  /// From a unit quaternion: θ in [0, π] (the canonical sign is used).
  static AxisAngle from_quaternion(const UnitQuaternion<T>& q_AB) {
    return from_rotation_vector(q_AB.to_rotation_vector());
  }
  /// From a rotation matrix: θ in [0, π].
  static AxisAngle from_rotation_matrix(const RotationMatrix<T>& R_AB) {
    return from_rotation_vector(R_AB.to_rotation_vector());
  }

  /// The unit axis (x for the identity).
  const Vector3& axis() const { return axis_; }
  /// The angle in radians, as constructed (in [0, π] when converted from another type).
  T angle() const { return angle_; }

  /// θ n (length |θ|; not wrapped, so a constructed angle of 3π gives length 3π).
  Vector3 to_rotation_vector() const { return axis_ * angle_; }
  /// The same rotation as a unit quaternion / a rotation matrix (from_axis_angle: any finite
  /// angle is reduced exactly; no product angle·axis is formed).
  /// @throws non_finite_input if the angle is Inf (from_rotation_vector of a vector whose
  ///   length overflows); the axis is always unit.
  UnitQuaternion<T> to_quaternion() const {
    return UnitQuaternion<T>::from_axis_angle(axis_, angle_);
  }
  RotationMatrix<T> to_rotation_matrix() const {
    return RotationMatrix<T>::from_axis_angle(axis_, angle_);
  }

 private:
  struct Unchecked {};
  AxisAngle(const Vector3& axis, const T& angle, Unchecked) : axis_(axis), angle_(angle) {}

  Vector3 axis_;
  T angle_;
};

using AxisAnglef = AxisAngle<float>;
using AxisAngled = AxisAngle<double>;
using AxisAngleld = AxisAngle<long double>;

}  // namespace rotkit
