// rotkit — the Rodrigues family of three-parameter vectors: modified Rodrigues parameters (MRP)
// and Gibbs (classical Rodrigues) vectors.
//
// Conventions: docs/CONVENTIONS.md §5. For a rotation by θ about the unit axis n, with unit
// quaternion q = (w, v) = (cos θ/2, sin θ/2 n):
//   MRP     p = n tan(θ/4) = v / (1 + w).  q and −q give p and its "shadow" −p/‖p‖² (the same
//           rotation, θ − 2π). On output the canonical quaternion (w >= 0) is used, so ‖p‖ <= 1
//           (θ ∈ [0, π]; ‖p‖ = 1 exactly at θ = π, where p and −p both describe the rotation and
//           the sign follows the canonical quaternion). On input any finite p is accepted:
//           q = ((1 − ‖p‖²), 2p) / (1 + ‖p‖²).
//   Gibbs   g = n tan(θ/2) = v / w. Infinite at θ = π (w = 0): refused with
//           singular_configuration, never returned as Inf. On input any finite g is accepted:
//           q = (1, g) / √(1 + ‖g‖²).
// Matrices go through the canonical quaternion (UnitQuaternion::from_rotation_matrix, accurate
// at every angle). Same conventions as scipy's Rotation.as_mrp / from_mrp (scipy >= 1.6).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>

#include "detail/checks.hpp"
#include "detail/kernels/norm.hpp"
#include "detail/kernels/rodrigues.hpp"
#include "detail/numeric.hpp"
#include "errors.hpp"
#include "quaternion.hpp"
#include "rotation_matrix.hpp"

namespace rotkit {

/// The MRP of a unit quaternion: p = v / (1 + w) of the canonical representative (w >= 0),
/// so ‖p‖ = tan(θ/4) <= 1 with θ ∈ [0, π] the rotation angle. No cancellation (1 + w >= 1).
template <typename T>
Eigen::Matrix<T, 3, 1> mrp_from_quaternion(const UnitQuaternion<T>& q_AB) {
  return detail::compute<T>([](const auto& q) { return detail::quat_to_mrp(q); }, q_AB.coeffs_wxyz());
}

/// The MRP of a rotation matrix (‖p‖ <= 1), through its canonical quaternion.
template <typename T>
Eigen::Matrix<T, 3, 1> mrp_from_rotation_matrix(const RotationMatrix<T>& R_AB) {
  return mrp_from_quaternion(UnitQuaternion<T>::from_rotation_matrix(R_AB));
}

/// The shadow MRP −p/‖p‖² (the same rotation, from −q). @throws non_finite_input for NaN/Inf;
///   invalid_input for p = 0 (the identity's shadow is at infinity).
template <typename T>
Eigen::Matrix<T, 3, 1> mrp_shadow(const Eigen::Matrix<T, 3, 1>& p) {
  const char* who = "mrp_shadow";
  detail::require_finite_vector(p, who, "the MRP");
  const T n = detail::norm3(p[0], p[1], p[2]);
  if (detail::value_of(n) == 0)
    throw invalid_input(who, "the MRP is zero (the identity); its shadow −p/‖p‖² is at infinity");
  return detail::mrp_shadow_of<T>(p, n);
}

/// The rotation of any finite MRP p (‖p‖ > 1 included: it is first replaced by its shadow, the
/// same rotation with ‖p‖ < 1, which also keeps huge p from overflowing):
/// q = ((1 − ‖p‖²), 2p) / (1 + ‖p‖²), canonical (w >= 0).
/// @throws non_finite_input for NaN/Inf components.
template <typename T>
UnitQuaternion<T> mrp_to_quaternion(const Eigen::Matrix<T, 3, 1>& p) {
  detail::require_finite_vector(p, "mrp_to_quaternion", "the MRP");
  const Eigen::Matrix<T, 4, 1> q = detail::compute<T>([](const auto& v) { return detail::mrp_to_quat(v); }, p);
  return UnitQuaternion<T>::make_unchecked(Quaternion<T>::from_wxyz(q[0], q[1], q[2], q[3]));
}

/// The rotation matrix of any finite MRP (mrp_to_quaternion's rotation).
/// @throws non_finite_input for NaN/Inf components.
template <typename T>
RotationMatrix<T> mrp_to_rotation_matrix(const Eigen::Matrix<T, 3, 1>& p) {
  detail::require_finite_vector(p, "mrp_to_rotation_matrix", "the MRP");
  return mrp_to_quaternion(p).to_rotation_matrix();
}

namespace detail {
/// gibbs_from_quaternion's body, with `who` (the public function called) named in the message.
template <typename T>
Eigen::Matrix<T, 3, 1> gibbs_of(const UnitQuaternion<T>& q_AB, const char* who) {
  const Eigen::Matrix<T, 3, 1> g = q_AB.vec() / q_AB.w();
  if (detail::value_of(q_AB.w()) == 0 || !detail::all_finite(g)) {
    using std::atan2;
    using std::abs;
    const T v = q_AB.vec().norm();
    const auto gap = T(2) * atan2(abs(q_AB.w()), v);  // π − θ
    throw singular_configuration(
        who,
        "the rotation angle is π − " + detail::fmt(gap) + " rad (180° − " + detail::fmt(T(gap * T(57.29577951308232))) +
            "°, |w| = " + detail::fmt(abs(q_AB.w())) +
            "): the Gibbs vector g = tan(θ/2) n is infinite at θ = π" +
            (detail::value_of(q_AB.w()) == 0 ? std::string() : std::string(" and overflows this close to it")) +
            ". Use the MRP (|p| <= 1 there), the rotation vector or the quaternion instead");
  }
  return g;
}
}  // namespace detail

/// The Gibbs vector g = v / w = n tan(θ/2) of a unit quaternion (either sign of q gives the same g).
/// @throws singular_configuration at θ = π (w = 0), and where tan(θ/2) overflows (θ within
///   ~1e-308 rad of π): the message gives how far the angle is from π and names the
///   representations that stay finite there (MRP, rotation vector, quaternion).
template <typename T>
Eigen::Matrix<T, 3, 1> gibbs_from_quaternion(const UnitQuaternion<T>& q_AB) {
  return detail::gibbs_of(q_AB, "gibbs_from_quaternion");
}

/// The Gibbs vector of a rotation matrix (through its quaternion). @throws as gibbs_from_quaternion.
template <typename T>
Eigen::Matrix<T, 3, 1> gibbs_from_rotation_matrix(const RotationMatrix<T>& R_AB) {
  return detail::gibbs_of(UnitQuaternion<T>::from_rotation_matrix(R_AB), "gibbs_from_rotation_matrix");
}

/// The rotation of any finite Gibbs vector: q = (1, g)/√(1 + ‖g‖²) (normalized without overflow,
/// so g of any finite size works: huge g approach the half turn about g), canonical (w > 0).
/// @throws non_finite_input for NaN/Inf components.
template <typename T>
UnitQuaternion<T> gibbs_to_quaternion(const Eigen::Matrix<T, 3, 1>& g) {
  detail::require_finite_vector(g, "gibbs_to_quaternion", "the Gibbs vector");
  return UnitQuaternion<T>::normalized(Quaternion<T>::from_wxyz(T(1), g[0], g[1], g[2]));
}

/// The rotation matrix of any finite Gibbs vector. @throws non_finite_input for NaN/Inf.
template <typename T>
RotationMatrix<T> gibbs_to_rotation_matrix(const Eigen::Matrix<T, 3, 1>& g) {
  detail::require_finite_vector(g, "gibbs_to_rotation_matrix", "the Gibbs vector");
  return gibbs_to_quaternion(g).to_rotation_matrix();
}

}  // namespace rotkit
