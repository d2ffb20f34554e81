// rotkit — Ceres Solver manifolds for rotations, built on rotkit/so3.hpp's ⊕ and ⊖.
//
// Optional: this header needs Ceres (Debian libceres-dev, Ceres >= 2.1 for ceres::Manifold);
// the umbrella rotkit.hpp does not include it. Link your target with Ceres::ceres.
//
// A parameter block is a unit quaternion stored scalar first, (w, x, y, z) — the order of
// Ceres's own QuaternionManifold and of UnitQuaternion::coeffs_wxyz (CONVENTIONS §4: Hamilton,
// q_AB with R(q) = R_AB). The tangent is a rotation vector δ (radians) in one of two frames,
// named in the class (CONVENTIONS §5):
//
//   RightQuaternionManifold:  Plus(q, δ) = q ⊗ Exp(δ)   (δ in the body/local frame B)
//                             Minus(p, q) = Log(q* ⊗ p) (so3::plus_right / minus_right)
//   LeftQuaternionManifold:   Plus(q, δ) = Exp(δ) ⊗ q   (δ in the fixed/global frame A;
//                             Minus(p, q) = Log(p ⊗ q*)  ceres::QuaternionManifold's side, but
//                             Ceres's tangent is half the rotation vector: its δ is our δ/2)
//
// The Jacobians Ceres asks for are at δ = 0 / p = q, with respect to the four stored
// coefficients, row-major: PlusJacobian (4×3) = ∂(q ⊕ δ)/∂δ = ½ q ⊗ (0, e_i) (right) or
// ½ (0, e_i) ⊗ q (left), column i; MinusJacobian (3×4) = ∂(p ⊖ q)/∂p at p = q = 2 × the
// vector rows of p ↦ q* ⊗ p (right) or p ↦ p ⊗ q* (left) — the tangent Jacobians of so3.hpp
// there (J_r(0) = J_r⁻¹(0) = I) composed with the derivative of Exp at 0, ½ (0, δ).
//
// Plus normalizes q before using it (a block set by the user may be off unit by rounding; the
// sign of q is kept) and returns false, as Ceres expects, for a non-finite or zero block.
#pragma once

#include <ceres/manifold.h>

#include <Eigen/Core>
#include <cmath>

#include "quaternion.hpp"
#include "so3.hpp"

namespace rotkit {

namespace detail {

/// The Hamilton product's matrices: a ⊗ b = quat_left(a) b = quat_right(b) a (wxyz).
inline Eigen::Matrix4d quat_left(const Eigen::Vector4d& a) {
  Eigen::Matrix4d L;
  L << a[0], -a[1], -a[2], -a[3],  //
      a[1], a[0], -a[3], a[2],     //
      a[2], a[3], a[0], -a[1],     //
      a[3], -a[2], a[1], a[0];
  return L;
}
inline Eigen::Matrix4d quat_right(const Eigen::Vector4d& b) {
  Eigen::Matrix4d R;
  R << b[0], -b[1], -b[2], -b[3],  //
      b[1], b[0], b[3], -b[2],     //
      b[2], -b[3], b[0], b[1],     //
      b[3], b[2], -b[1], b[0];
  return R;
}

inline bool quat_block(const double* p, UnitQuaterniond& q) {
  const Eigen::Vector4d c(p[0], p[1], p[2], p[3]);
  if (!c.allFinite() || c.squaredNorm() == 0) return false;
  q = UnitQuaterniond::from_wxyz_normalized(c[0], c[1], c[2], c[3]);
  return true;
}

/// The two manifolds differ only in the side of the increment.
template <bool Right>
class QuaternionManifoldImpl : public ceres::Manifold {
 public:
  int AmbientSize() const override { return 4; }
  int TangentSize() const override { return 3; }

  bool Plus(const double* x, const double* delta, double* x_plus_delta) const override {
    UnitQuaterniond q;
    const Eigen::Vector3d d(delta[0], delta[1], delta[2]);
    if (!quat_block(x, q) || !d.allFinite()) return false;
    const UnitQuaterniond out = Right ? so3::plus_right(q, d) : so3::plus_left(q, d);
    Eigen::Map<Eigen::Vector4d> result(x_plus_delta);
    result = out.coeffs_wxyz();
    return true;
  }

  bool PlusJacobian(const double* x, double* jacobian) const override {
    UnitQuaterniond q;
    if (!quat_block(x, q)) return false;
    // ∂(q ⊕ δ)/∂δ at 0 = ∂(q ⊗ Exp(δ))/∂δ = quat_left(q) · ½ [0; I] (right), and with
    // quat_right(q) for Exp(δ) ⊗ q (left).
    const Eigen::Matrix4d M = Right ? quat_left(q.coeffs_wxyz()) : quat_right(q.coeffs_wxyz());
    Eigen::Map<Eigen::Matrix<double, 4, 3, Eigen::RowMajor>> J(jacobian);
    J = 0.5 * M.rightCols<3>();
    return true;
  }

  bool Minus(const double* y, const double* x, double* y_minus_x) const override {
    UnitQuaterniond p, q;
    if (!quat_block(y, p) || !quat_block(x, q)) return false;
    Eigen::Map<Eigen::Vector3d> result(y_minus_x);
    result = Right ? so3::minus_right(p, q) : so3::minus_left(p, q);
    return true;
  }

  bool MinusJacobian(const double* x, double* jacobian) const override {
    UnitQuaterniond q;
    if (!quat_block(x, q)) return false;
    // Log(q* ⊗ p) ≈ 2 vec(q* ⊗ p) near p = q (J_r⁻¹(0) = I): p ↦ q* ⊗ p is quat_left(q*)
    // (right), p ↦ p ⊗ q* is quat_right(q*) (left).
    const Eigen::Vector4d c = q.conjugate().coeffs_wxyz();
    const Eigen::Matrix4d M = Right ? quat_left(c) : quat_right(c);
    Eigen::Map<Eigen::Matrix<double, 3, 4, Eigen::RowMajor>> J(jacobian);
    J = 2.0 * M.bottomRows<3>();
    return true;
  }
};

}  // namespace detail

/// Unit quaternions (w, x, y, z) with the right (body-frame) increment: Plus(q, δ) = q ⊗ Exp(δ),
/// Minus(p, q) = Log(q* ⊗ p) (so3::plus_right, so3::minus_right).
class RightQuaternionManifold : public detail::QuaternionManifoldImpl<true> {};

/// Unit quaternions (w, x, y, z) with the left (fixed-frame) increment: Plus(q, δ) = Exp(δ) ⊗ q,
/// Minus(p, q) = Log(p ⊗ q*) (so3::plus_left, so3::minus_left; the side of
/// ceres::QuaternionManifold, whose tangent is half of this one's: its δ is a rotation of 2|δ|).
class LeftQuaternionManifold : public detail::QuaternionManifoldImpl<false> {};

}  // namespace rotkit
