// rotkit — planar rotations (the lecture's 2-D example).
//
// Conventions: docs/CONVENTIONS.md §1. R(θ) = [c −s; s c] rotates counter-clockwise by θ
// radians, and maps coordinates ¹p = ¹₂R ²p (written p_1 = R_12 * p_2).
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <cmath>

#include "detail/checks.hpp"
#include "detail/kernels/angle.hpp"
#include "detail/numeric.hpp"
#include "errors.hpp"
#include "tolerances.hpp"

namespace rotkit {

/// A rotation of the plane, stored as the unit complex number (cos θ, sin θ).
/// Default: the identity.
template <typename T>
class Rotation2 {
 public:
  using Scalar = T;
  using Matrix2 = Eigen::Matrix<T, 2, 2>;
  using Vector2 = Eigen::Matrix<T, 2, 1>;

  Rotation2() : c_(1), s_(0) {}

  /// Counter-clockwise rotation by `theta` radians (any finite value).
  /// @throws non_finite_input for NaN/Inf.
  explicit Rotation2(const T& theta) {
    using std::cos;
    using std::sin;
    detail::require_finite(theta, "Rotation2", "the angle");
    c_ = cos(theta);
    s_ = sin(theta);
  }

  /// Checked construction from a 2x2 matrix [c −s; s c].
  /// @throws not_a_rotation if an entry is NaN/Inf, max|MᵀM − I| > orthonormality_tolerance,
  ///   or det M <= 0 (a reflection), with the measured defect.
  static Rotation2 from_matrix(const Matrix2& M) {
    using detail::fmt;
    if (!detail::all_finite(M))
      throw not_a_rotation("Rotation2::from_matrix", "the matrix has a NaN or Inf entry");
    const T defect = (M.transpose() * M - Matrix2::Identity()).cwiseAbs().maxCoeff();
    const T det = M.determinant();
    if (!(detail::value_of(defect) <= orthonormality_tolerance<T>()))
      throw not_a_rotation("Rotation2::from_matrix", "the matrix is not orthonormal: max|RᵀR − I| = " +
                           fmt(defect) + " exceeds the tolerance " + fmt(orthonormality_tolerance<T>()) +
                           " (det = " + fmt(det) + ")");
    if (!(detail::value_of(det) > 0))
      throw not_a_rotation("Rotation2::from_matrix", "det = " + fmt(det) +
                           ": the matrix is a reflection, not a rotation");
    return Rotation2(M(0, 0), M(1, 0));
  }

  /// The angle in (−π, π] radians.
  T angle() const {
    using std::atan2;
    return detail::reduce_to_pi<T>(atan2(s_, c_));
  }
  /// [c −s; s c].
  Matrix2 matrix() const {
    Matrix2 M;
    M << c_, -s_, s_, c_;
    return M;
  }

  /// R_13 = R_12 * R_23 (angles add).
  Rotation2 operator*(const Rotation2& o) const { return Rotation2(c_ * o.c_ - s_ * o.s_, s_ * o.c_ + c_ * o.s_); }
  /// p_1 = R_12 * p_2.
  Vector2 operator*(const Vector2& p) const { return Vector2(c_ * p[0] - s_ * p[1], s_ * p[0] + c_ * p[1]); }
  /// R_21 = R_12ᵀ (the angle negated).
  Rotation2 inverse() const { return Rotation2(c_, -s_); }

 private:
  Rotation2(const T& c, const T& s) : c_(c), s_(s) {}
  T c_, s_;
};

using Rotation2f = Rotation2<float>;
using Rotation2d = Rotation2<double>;

}  // namespace rotkit
