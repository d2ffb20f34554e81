// rotkit — the Lie group SO(3): Exp and Log, ⊕ and ⊖ in the right (local, body) and the left
// (global, fixed) form, the adjoint, the right and left Jacobians and their inverses, and
// optional Jacobian outputs for compose, inverse, act, Exp, Log, ⊕ and ⊖.
//
// Conventions: docs/CONVENTIONS.md §5 (and §1, §3, §4 for R_AB, hat and quaternions).
//
//   Exp(τ) = the rotation by |τ| radians about τ/|τ| (rotation vector τ, radians);
//   Log(R) = its inverse, |Log R| <= π (at exactly π the sign follows the canonical quaternion).
//   Right ⊕:  R ⊕ τ = R Exp(τ)       (τ in the body/local frame)      plus_right
//   Right ⊖:  S ⊖ R = Log(Rᵀ S)                                        minus_right(S, R)
//   Left ⊕:   τ ⊕ R = Exp(τ) R       (τ in the fixed/global frame)    plus_left(R, τ)
//   Left ⊖:   S ⊖ R = Log(S Rᵀ)                                        minus_left(S, R)
//   Adjoint:  R Exp(τ) = Exp(Ad_R τ) R, Ad_R = R.
//
// The four Jacobians of Exp, always named (libraries disagree on which is "the" Jacobian:
// Sophus's leftJacobian, manif's rjac/ljac, GTSAM's ExpmapDerivative = J_r):
//
//   right_jacobian(τ) = J_r(τ):  Exp(τ + δ) ≈ Exp(τ) Exp(J_r(τ) δ)
//                                 J_r = I − (1 − cos θ)/θ² S + (θ − sin θ)/θ³ S²
//   left_jacobian(τ)  = J_l(τ) = J_r(−τ):  Exp(τ + δ) ≈ Exp(J_l(τ) δ) Exp(τ)
//                                 J_l = I + (1 − cos θ)/θ² S + (θ − sin θ)/θ³ S²
//   right_jacobian_inverse(τ) = J_r(τ)⁻¹ = I + ½ S + (1/θ² − (1 + cos θ)/(2θ sin θ)) S²
//   left_jacobian_inverse(τ)  = J_l(τ)⁻¹ = I − ½ S + (1/θ² − (1 + cos θ)/(2θ sin θ)) S²
//
// with S = hat(τ), θ = |τ| (Barfoot, State Estimation for Robotics, §7.1.3; Solà, Deray and
// Atchuthan, A micro Lie theory for state estimation in robotics, 2018, eqs. 143–146). The
// identities J_l(τ) = Exp(τ) J_r(τ) and J_l(τ) = J_r(τ)ᵀ hold.
//
// Optional Jacobian outputs (manif-style: a pointer defaulting to nullptr, filled only when
// given) all use ONE convention, the right (local) one: the Jacobian of Y = f(X) with respect
// to a group argument X is the 3×3 matrix J with
//
//   f(X Exp(δ)) ≈ f(X) Exp(J δ)      (for a group-valued f),     f(X Exp(δ)) ≈ f(X) + J δ
//
// (a vector-valued f), perturbations in the body frame of each argument and of the result;
// with respect to a vector argument (τ, a point p) it is the ordinary derivative. Hence the
// Jacobian of Exp is J_r and that of Log is J_r⁻¹. Names follow manif's J_out_in: J_XY_X is
// ∂(X·Y)/∂X. All functions work for RotationMatrix<T> and UnitQuaternion<T> (the same
// Jacobians: both are R_AB, CONVENTIONS §4) and any scalar T of the core, ceres::Jet included.
//
// Accuracy: Exp and Log are the kernels of from_rotation_vector and to_rotation_vector
// (detail/kernels/rotation_vector.hpp: series below θ = 1e-4, exact at π). The Jacobians'
// coefficients switch from their series in θ² to the closed forms at θ = 1 (detail/kernels/
// so3.hpp gives the error analysis): every entry is within a few ε of the exact value, and
// values and derivatives (jets) are finite at τ = 0. J_r and J_l stay finite and exact for any
// finite τ: from |τ| = 2^256 on (θ² overflows from 1.3e154) they are evaluated in the unit
// direction, (sin θ/θ) I + (1 − sin θ/θ) n nᵀ ∓ ((1 − cos θ)/θ) hat(n).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <type_traits>

#include "angles.hpp"
#include "detail/checks.hpp"
#include "detail/kernels/kernels.hpp"
#include "detail/numeric.hpp"
#include "errors.hpp"
#include "kinematics.hpp"
#include "quaternion.hpp"
#include "rotation_matrix.hpp"

namespace rotkit::so3 {

template <typename T>
using Tangent = Eigen::Matrix<T, 3, 1>;
template <typename T>
using Jacobian = Eigen::Matrix<T, 3, 3>;

namespace detail {
using namespace rotkit::detail;

/// The group types: RotationMatrix<T> and UnitQuaternion<T>, through one interface.
template <typename G>
struct group;
template <typename T>
struct group<RotationMatrix<T>> {
  using Scalar = T;
  static RotationMatrix<T> exp(const Tangent<T>& tau, const char* who) {
    require_rotation_vector(tau, who, "the tangent vector τ");
    return RotationMatrix<T>::make_unchecked(
        compute<T>([](const auto& v) { return rotvec_to_matrix(v); }, tau));
  }
  static Tangent<T> log(const RotationMatrix<T>& R) { return R.to_rotation_vector(); }
  static Jacobian<T> matrix(const RotationMatrix<T>& R) { return R.matrix(); }
};
template <typename T>
struct group<UnitQuaternion<T>> {
  using Scalar = T;
  static UnitQuaternion<T> exp(const Tangent<T>& tau, const char* who) {
    require_rotation_vector(tau, who, "the tangent vector τ");
    const Eigen::Matrix<T, 4, 1> q = compute<T>([](const auto& v) { return rotvec_to_quat(v); }, tau);
    return UnitQuaternion<T>::make_unchecked(Quaternion<T>::from_wxyz(q[0], q[1], q[2], q[3]));
  }
  static Tangent<T> log(const UnitQuaternion<T>& q) { return q.to_rotation_vector(); }
  static Jacobian<T> matrix(const UnitQuaternion<T>& q) { return q.to_rotation_matrix().matrix(); }
};

template <typename G>
using scalar_of = typename group<G>::Scalar;

template <typename T>
void require_tangent(const Tangent<T>& tau, const char* who) {
  require_finite_vector(tau, who, "the tangent vector τ");
}

/// The inverse Jacobians' coefficient has a pole at |τ| = 2π (J_r, J_l singular there).
template <typename T>
void require_invertible(const Tangent<T>& tau, const char* who) {
  require_tangent(tau, who);
  const T theta = norm3(tau[0], tau[1], tau[2]);
  if (!(value_of(theta) < 2 * pi<T>()))
    throw singular_configuration(
        who, "|τ| = " + fmt(theta) + " rad is not below 2π: J_r(τ) and J_l(τ) are singular at |τ| = 2π and "
                                     "Log never returns |τ| > π; reduce τ first (Log(Exp(τ)))");
}

template <typename T>
Jacobian<T> right_jacobian_unchecked(const Tangent<T>& tau) {
  return compute<T>([](const auto& v) { return so3_right_jacobian(v); }, tau);
}
template <typename T>
Jacobian<T> right_jacobian_inverse_unchecked(const Tangent<T>& tau) {
  return compute<T>([](const auto& v) { return so3_right_jacobian_inverse(v); }, tau);
}
template <typename T>
Jacobian<T> left_jacobian_inverse_unchecked(const Tangent<T>& tau) {
  return compute<T>([](const auto& v) { return so3_left_jacobian_inverse(v); }, tau);
}
}  // namespace detail

// ---------------------------------------------------------------------------------------------
// The Jacobians of Exp (all four named; see the file comment for the formulas)
// ---------------------------------------------------------------------------------------------

/// Right Jacobian J_r(τ) = I − (1 − cos θ)/θ² S + (θ − sin θ)/θ³ S² (S = hat(τ), θ = |τ|):
/// Exp(τ + δ) ≈ Exp(τ) Exp(J_r(τ) δ) (CONVENTIONS §5). J_r(0) = I. Any finite τ (radians).
/// @throws non_finite_input for NaN/Inf components.
template <typename T>
Jacobian<T> right_jacobian(const Tangent<T>& tau) {
  detail::require_tangent(tau, "so3::right_jacobian");
  return detail::right_jacobian_unchecked(tau);
}

/// Left Jacobian J_l(τ) = J_r(−τ) = I + (1 − cos θ)/θ² S + (θ − sin θ)/θ³ S²:
/// Exp(τ + δ) ≈ Exp(J_l(τ) δ) Exp(τ) (CONVENTIONS §5). Any finite τ.
/// @throws non_finite_input for NaN/Inf components.
template <typename T>
Jacobian<T> left_jacobian(const Tangent<T>& tau) {
  detail::require_tangent(tau, "so3::left_jacobian");
  return rotkit::detail::compute<T>([](const auto& v) { return rotkit::detail::so3_left_jacobian(v); }, tau);
}

/// J_r(τ)⁻¹ = I + ½ S + (1/θ² − (1 + cos θ)/(2θ sin θ)) S²: Log(Exp(τ) Exp(δ)) ≈ τ + J_r⁻¹ δ.
/// @pre |τ| < 2π (J_r is singular at 2π). @throws non_finite_input for NaN/Inf;
///   singular_configuration for |τ| >= 2π.
template <typename T>
Jacobian<T> right_jacobian_inverse(const Tangent<T>& tau) {
  detail::require_invertible(tau, "so3::right_jacobian_inverse");
  return detail::right_jacobian_inverse_unchecked(tau);
}

/// J_l(τ)⁻¹ = I − ½ S + (1/θ² − (1 + cos θ)/(2θ sin θ)) S²: Log(Exp(δ) Exp(τ)) ≈ τ + J_l⁻¹ δ.
/// @pre |τ| < 2π. @throws as right_jacobian_inverse.
template <typename T>
Jacobian<T> left_jacobian_inverse(const Tangent<T>& tau) {
  detail::require_invertible(tau, "so3::left_jacobian_inverse");
  return detail::left_jacobian_inverse_unchecked(tau);
}

// ---------------------------------------------------------------------------------------------
// Exp and Log
// ---------------------------------------------------------------------------------------------

/// Exp(τ) as a rotation matrix: the rotation by |τ| radians about τ/|τ| (identity at 0; any
/// finite τ, reduced modulo 2π exactly). @param[out] J_R_tau optional: J_r(τ).
/// @throws non_finite_input for NaN/Inf (or a length that overflows); invalid_input beyond
///   the length limit of RotationMatrix::from_rotation_vector.
template <typename T>
RotationMatrix<T> exp_matrix(const Tangent<T>& tau, Jacobian<T>* J_R_tau = nullptr) {
  const RotationMatrix<T> R = detail::group<RotationMatrix<T>>::exp(tau, "so3::exp_matrix");
  if (J_R_tau) *J_R_tau = detail::right_jacobian_unchecked(tau);
  return R;
}

/// Exp(τ) as a unit quaternion (cos(θ/2), sin(θ/2) τ/θ). @param[out] J_q_tau optional: J_r(τ).
/// @throws as exp_matrix.
template <typename T>
UnitQuaternion<T> exp_quaternion(const Tangent<T>& tau, Jacobian<T>* J_q_tau = nullptr) {
  const UnitQuaternion<T> q = detail::group<UnitQuaternion<T>>::exp(tau, "so3::exp_quaternion");
  if (J_q_tau) *J_q_tau = detail::right_jacobian_unchecked(tau);
  return q;
}

/// Log(X): the rotation vector τ, |τ| in [0, π] radians (at exactly π the sign follows the
/// canonical quaternion, CONVENTIONS §4; Log is discontinuous there). X is a RotationMatrix
/// or a UnitQuaternion. @param[out] J_tau_X optional: J_r(τ)⁻¹ (Log(X Exp(δ)) ≈ τ + J δ).
template <typename G, typename T = detail::scalar_of<G>>
Tangent<T> log(const G& X, Jacobian<T>* J_tau_X = nullptr) {
  const Tangent<T> tau = detail::group<G>::log(X);
  if (J_tau_X) *J_tau_X = detail::right_jacobian_inverse_unchecked(tau);
  return tau;
}

// ---------------------------------------------------------------------------------------------
// Group operations with Jacobians
// ---------------------------------------------------------------------------------------------

/// X·Y (R_AC = R_AB R_BC). @param[out] J_XY_X optional: R(Y)ᵀ (= Ad of Y⁻¹);
/// @param[out] J_XY_Y optional: I.
template <typename G, typename T = detail::scalar_of<G>>
G compose(const G& X, const G& Y, Jacobian<T>* J_XY_X = nullptr, Jacobian<T>* J_XY_Y = nullptr) {
  if (J_XY_X) *J_XY_X = detail::group<G>::matrix(Y).transpose();
  if (J_XY_Y) J_XY_Y->setIdentity();
  return X * Y;
}

/// X⁻¹ (R_BA = R_ABᵀ). @param[out] J_Xinv_X optional: −R(X) (= −Ad_X).
template <typename G, typename T = detail::scalar_of<G>>
G inverse(const G& X, Jacobian<T>* J_Xinv_X = nullptr) {
  if (J_Xinv_X) *J_Xinv_X = -detail::group<G>::matrix(X);
  return X.inverse();
}

/// The action on a point: p_A = X p_B. @param[out] J_pA_X optional: −R hat(p_B);
/// @param[out] J_pA_p optional: R.
template <typename G, typename T = detail::scalar_of<G>>
Tangent<T> act(const G& X, const rotkit::detail::nondeduced_t<Tangent<T>>& p_B, Jacobian<T>* J_pA_X = nullptr,
               Jacobian<T>* J_pA_p = nullptr) {
  if (J_pA_X || J_pA_p) {
    const Jacobian<T> R = detail::group<G>::matrix(X);
    if (J_pA_X) *J_pA_X = -R * hat(p_B);
    if (J_pA_p) *J_pA_p = R;
  }
  return X * p_B;
}

/// The adjoint Ad_X = R(X): X Exp(τ) X⁻¹ = Exp(Ad_X τ), so X ⊕ τ (right) = Ad_X τ ⊕ X (left).
template <typename G, typename T = detail::scalar_of<G>>
Jacobian<T> adjoint(const G& X) {
  return detail::group<G>::matrix(X);
}

/// Right plus X ⊕ τ = X Exp(τ), τ in X's body (local) frame (radians).
/// @param[out] J_out_X optional: Exp(τ)ᵀ; @param[out] J_out_tau optional: J_r(τ).
/// @throws as exp_matrix for τ.
template <typename G, typename T = detail::scalar_of<G>>
G plus_right(const G& X, const rotkit::detail::nondeduced_t<Tangent<T>>& tau, Jacobian<T>* J_out_X = nullptr,
             Jacobian<T>* J_out_tau = nullptr) {
  const G E = detail::group<G>::exp(tau, "so3::plus_right");
  if (J_out_X) *J_out_X = detail::group<G>::matrix(E).transpose();
  if (J_out_tau) *J_out_tau = detail::right_jacobian_unchecked(tau);
  return X * E;
}

/// Right minus Y ⊖ X = Log(X⁻¹ Y): the body-frame tangent τ (|τ| <= π) with X ⊕ τ = Y.
/// @param[out] J_tau_Y optional: J_r(τ)⁻¹; @param[out] J_tau_X optional: −J_l(τ)⁻¹.
template <typename G, typename T = detail::scalar_of<G>>
Tangent<T> minus_right(const G& Y, const G& X, Jacobian<T>* J_tau_Y = nullptr, Jacobian<T>* J_tau_X = nullptr) {
  const Tangent<T> tau = detail::group<G>::log(X.inverse() * Y);
  if (J_tau_Y) *J_tau_Y = detail::right_jacobian_inverse_unchecked(tau);
  if (J_tau_X) *J_tau_X = -detail::left_jacobian_inverse_unchecked(tau);
  return tau;
}

/// Left plus τ ⊕ X = Exp(τ) X, τ in the fixed (global) frame (radians).
/// @param[out] J_out_X optional: I; @param[out] J_out_tau optional: R(X)ᵀ J_r(τ).
/// @throws as exp_matrix for τ.
template <typename G, typename T = detail::scalar_of<G>>
G plus_left(const G& X, const rotkit::detail::nondeduced_t<Tangent<T>>& tau, Jacobian<T>* J_out_X = nullptr,
            Jacobian<T>* J_out_tau = nullptr) {
  const G E = detail::group<G>::exp(tau, "so3::plus_left");
  if (J_out_X) J_out_X->setIdentity();
  if (J_out_tau) *J_out_tau = detail::group<G>::matrix(X).transpose() * detail::right_jacobian_unchecked(tau);
  return E * X;
}

/// Left minus Y ⊖ X = Log(Y X⁻¹): the fixed-frame tangent τ (|τ| <= π) with Exp(τ) X = Y.
/// @param[out] J_tau_Y optional: J_r(τ)⁻¹ R(X); @param[out] J_tau_X optional: −J_r(τ)⁻¹ R(X).
template <typename G, typename T = detail::scalar_of<G>>
Tangent<T> minus_left(const G& Y, const G& X, Jacobian<T>* J_tau_Y = nullptr, Jacobian<T>* J_tau_X = nullptr) {
  const Tangent<T> tau = detail::group<G>::log(Y * X.inverse());
  if (J_tau_Y || J_tau_X) {
    const Jacobian<T> J = detail::right_jacobian_inverse_unchecked(tau) * detail::group<G>::matrix(X);
    if (J_tau_Y) *J_tau_Y = J;
    if (J_tau_X) *J_tau_X = -J;
  }
  return tau;
}

}  // namespace rotkit::so3
