// rotkit — angular velocity, derivatives of rotations, and integration on SO(3).
//
// Conventions: docs/CONVENTIONS.md §1 (R_AB), §3 (hat/vee, Ṙ = S(ω_A) R = R S(ω_B)) and §4
// (q̇ = ½ q ⊗ (0, ω_B) = ½ (0, ω_A) ⊗ q). Derivations and measured accuracy:
// docs/kinematics.md.
//
// Frames and names (Drake's monogram style, STYLE §3). R_AB(t) is the orientation of a moving
// frame B in a fixed frame A. Its angular velocity has one physical meaning and two sets of
// coordinates:
//   w_A  — expressed in the fixed frame A ("space" / "spatial" angular velocity),
//   w_B  — expressed in the moving frame B ("body" angular velocity, what a gyro measures),
//   w_A = R_AB w_B.
// Every function below says in its name which one it takes or returns (…_fixed / …_body).
// The lecture writes Ṙ = S(ω)R and calls ω the body velocity; that formula holds for ω
// expressed in the fixed frame (CONVENTIONS §3), i.e. rotation_derivative_fixed.
//
// Units: angular velocities in rad/s (any consistent time unit), times in the same unit.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <type_traits>

#include "detail/checks.hpp"
#include "detail/kernels/kinematics.hpp"
#include "detail/numeric.hpp"
#include "errors.hpp"
#include "quaternion.hpp"
#include "rotation_matrix.hpp"
#include "tolerances.hpp"

namespace rotkit {

namespace detail {
/// Blocks template argument deduction (so Eigen expressions convert to the parameter type).
template <typename X>
struct nondeduced {
  using type = X;
};
template <typename X>
using nondeduced_t = typename nondeduced<X>::type;
}  // namespace detail

// ---------------------------------------------------------------------------------------------
// hat / vee
// ---------------------------------------------------------------------------------------------

/// The skew-symmetric matrix of w (CONVENTIONS §3):
///
///            ⎡  0  −wz   wy ⎤
///   S(w)  =  ⎢  wz   0  −wx ⎥ ,     S(a) b = a × b.
///            ⎣ −wy   wx   0 ⎦
///
/// No check (any vector, NaN propagates); see vee for the inverse.
template <typename Derived>
Eigen::Matrix<typename Derived::Scalar, 3, 3> hat(const Eigen::MatrixBase<Derived>& w) {
  using T = typename Derived::Scalar;
  static_assert(Derived::RowsAtCompileTime == 3 && Derived::ColsAtCompileTime == 1, "rotkit::hat takes a 3-vector");
  Eigen::Matrix<T, 3, 3> S;
  S << T(0), -w[2], w[1],  //
      w[2], T(0), -w[0],   //
      -w[1], w[0], T(0);
  return S;
}

/// Relative asymmetry defect of M: max|M + Mᵀ| / max|M| (0 for M = 0). A skew matrix gives 0.
template <typename T>
detail::real_t<T> skew_defect(const Eigen::Matrix<T, 3, 3>& M) {
  using R = detail::real_t<T>;
  R sym = 0, mag = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      sym = std::fmax(sym, std::fabs(detail::value_of(M(i, j) + M(j, i))));
      mag = std::fmax(mag, std::fabs(detail::value_of(M(i, j))));
    }
  return mag == 0 ? R(0) : sym / mag;
}

namespace detail {

/// vee of the skew part ½(M − Mᵀ), after checking M is skew within `tol` (relative).
template <typename T>
Vec3<T> checked_vee(const Mat3<T>& M, real_t<T> tol, const char* who, const char* what) {
  if (!all_finite(M))
    throw non_finite_input(who, std::string(what) + " has a NaN or Inf entry; finite values are required");
  const real_t<T> d = skew_defect<T>(M);
  if (!(d <= tol))
    throw invalid_input(who, std::string(what) + " is not skew-symmetric: max|M + Mᵀ| / max|M| = " + shortest(d) +
                        " exceeds the tolerance " + shortest(tol) +
                        ". The derivative is not tangent to SO(3) at the given rotation (check that "
                        "Ṙ belongs to this R, and its units), or pass a larger tolerance");
  return Vec3<T>((M(2, 1) - M(1, 2)) / T(2), (M(0, 2) - M(2, 0)) / T(2), (M(1, 0) - M(0, 1)) / T(2));
}

}  // namespace detail

/// The inverse of hat: w with S(w) = M, i.e. w = (m32, m13, m21), computed from the skew part
/// ½(M − Mᵀ) of M.
/// @param tol relative tolerance on the asymmetry (see skew_defect, skew_tolerance).
/// @throws non_finite_input for NaN/Inf entries; invalid_input if M is not skew-symmetric
///   within `tol` (the message gives the measured defect).
template <typename Derived>
Eigen::Matrix<typename Derived::Scalar, 3, 1> vee(const Eigen::MatrixBase<Derived>& M,
                                                  detail::real_t<typename Derived::Scalar> tol =
                                                      skew_tolerance<typename Derived::Scalar>()) {
  using T = typename Derived::Scalar;
  static_assert(Derived::RowsAtCompileTime == 3 && Derived::ColsAtCompileTime == 3, "rotkit::vee takes a 3x3 matrix");
  return detail::checked_vee<T>(detail::Mat3<T>(M), tol, "vee", "the matrix");
}

// ---------------------------------------------------------------------------------------------
// Ṙ ↔ ω
// ---------------------------------------------------------------------------------------------

/// Ṙ_AB from the angular velocity expressed in the FIXED frame A: Ṙ = S(w_A) R_AB
/// (CONVENTIONS §3; the lecture's Ṙ = S(ω)R). Units: those of w_A (1/s).
template <typename T>
Eigen::Matrix<T, 3, 3> rotation_derivative_fixed(const RotationMatrix<T>& R_AB, const detail::nondeduced_t<Eigen::Matrix<T, 3, 1>>& w_A) {
  return hat(w_A) * R_AB.matrix();
}

/// Ṙ_AB from the angular velocity expressed in the MOVING frame B: Ṙ = R_AB S(w_B)
/// (CONVENTIONS §3). Equal to rotation_derivative_fixed(R_AB, R_AB * w_B).
template <typename T>
Eigen::Matrix<T, 3, 3> rotation_derivative_body(const RotationMatrix<T>& R_AB, const detail::nondeduced_t<Eigen::Matrix<T, 3, 1>>& w_B) {
  return R_AB.matrix() * hat(w_B);
}

/// The angular velocity expressed in the fixed frame A from R_AB and its derivative:
/// w_A = vee(Ṙ R_ABᵀ).
/// @param tol relative skew tolerance for Ṙ Rᵀ (default skew_tolerance<T>()).
/// @throws non_finite_input if Ṙ has NaN/Inf; invalid_input if Ṙ Rᵀ is not skew within tol
///   (Ṙ is not a derivative of a rotation at R_AB).
template <typename T>
Eigen::Matrix<T, 3, 1> angular_velocity_fixed(const RotationMatrix<T>& R_AB, const detail::nondeduced_t<Eigen::Matrix<T, 3, 3>>& Rdot_AB,
                                              detail::real_t<T> tol = skew_tolerance<T>()) {
  const Eigen::Matrix<T, 3, 3> M = Rdot_AB * R_AB.matrix().transpose();
  return detail::checked_vee<T>(M, tol, "angular_velocity_fixed", "Ṙ Rᵀ");
}

/// The angular velocity expressed in the moving frame B from R_AB and its derivative:
/// w_B = vee(R_ABᵀ Ṙ).
/// @throws as angular_velocity_fixed (for RᵀṘ).
template <typename T>
Eigen::Matrix<T, 3, 1> angular_velocity_body(const RotationMatrix<T>& R_AB, const detail::nondeduced_t<Eigen::Matrix<T, 3, 3>>& Rdot_AB,
                                             detail::real_t<T> tol = skew_tolerance<T>()) {
  const Eigen::Matrix<T, 3, 3> M = R_AB.matrix().transpose() * Rdot_AB;
  return detail::checked_vee<T>(M, tol, "angular_velocity_body", "Rᵀ Ṙ");
}

// ---------------------------------------------------------------------------------------------
// q̇ ↔ ω (Hamilton, CONVENTIONS §4)
// ---------------------------------------------------------------------------------------------

/// q̇_AB = ½ q_AB ⊗ (0, w_B) for the angular velocity expressed in the moving frame B.
/// The result is a general quaternion (tangent: q · q̇ = 0).
template <typename T>
Quaternion<T> quaternion_derivative_body(const UnitQuaternion<T>& q_AB, const detail::nondeduced_t<Eigen::Matrix<T, 3, 1>>& w_B) {
  return (q_AB.quaternion() * Quaternion<T>::pure(w_B)) * T(0.5);
}

/// q̇_AB = ½ (0, w_A) ⊗ q_AB for the angular velocity expressed in the fixed frame A.
template <typename T>
Quaternion<T> quaternion_derivative_fixed(const UnitQuaternion<T>& q_AB, const detail::nondeduced_t<Eigen::Matrix<T, 3, 1>>& w_A) {
  return (Quaternion<T>::pure(w_A) * q_AB.quaternion()) * T(0.5);
}

namespace detail {

template <typename T>
Vec3<T> quat_rate_to_omega(const Quaternion<T>& p, real_t<T> tol, const char* who) {
  // p = q* ⊗ q̇ (body) or q̇ ⊗ q* (fixed); its scalar part is q · q̇ = ½ d‖q‖²/dt, zero for
  // a derivative along the unit sphere.
  if (!p.is_finite())
    throw non_finite_input(who, "q̇ has a NaN or Inf component");
  const real_t<T> s = std::fabs(value_of(p.w()));
  const real_t<T> mag = std::fmax(s, value_of(p.norm()));
  if (mag != 0 && !(s <= tol * mag))
    throw invalid_input(who, "q̇ is not tangent to the unit sphere at q: |q · q̇| / ‖q̇‖ = " + shortest(s / mag) +
                                 " exceeds the tolerance " + shortest(tol) +
                        ". q̇ = ½ q ⊗ (0, ω) must satisfy q · q̇ = 0; check that q̇ belongs to this q, or pass "
                        "a larger tolerance");
  return p.vec() * T(2);
}

}  // namespace detail

/// w_B = 2 vec(q* ⊗ q̇), the inverse of quaternion_derivative_body.
/// @param tol relative tolerance for the tangency check |q · q̇| <= tol ‖q̇‖.
/// @throws non_finite_input for NaN/Inf; invalid_input if q̇ is not tangent at q.
template <typename T>
Eigen::Matrix<T, 3, 1> angular_velocity_body(const UnitQuaternion<T>& q_AB, const detail::nondeduced_t<Quaternion<T>>& qdot_AB,
                                             detail::real_t<T> tol = skew_tolerance<T>()) {
  return detail::quat_rate_to_omega<T>(q_AB.quaternion().conjugate() * qdot_AB, tol, "angular_velocity_body");
}

/// w_A = 2 vec(q̇ ⊗ q*), the inverse of quaternion_derivative_fixed. @throws as the body form.
template <typename T>
Eigen::Matrix<T, 3, 1> angular_velocity_fixed(const UnitQuaternion<T>& q_AB, const detail::nondeduced_t<Quaternion<T>>& qdot_AB,
                                              detail::real_t<T> tol = skew_tolerance<T>()) {
  return detail::quat_rate_to_omega<T>(qdot_AB * q_AB.quaternion().conjugate(), tol, "angular_velocity_fixed");
}

// ---------------------------------------------------------------------------------------------
// Integration
// ---------------------------------------------------------------------------------------------
//
// The state may be a RotationMatrix<T> or a UnitQuaternion<T>. Every update is a product with
// an exact exponential, so the result is a rotation by construction; the only departure from
// SO(3) is rounding. UnitQuaternion's product renormalizes when its norm drifts by 8 eps; for
// RotationMatrix the integrators below apply one Newton–Schulz step X ← ½ X (3I − XᵀX) after
// each update, which keeps max|RᵀR − I| at a few eps for any number of steps (measured: see
// docs/kinematics.md and examples/integration_drift.cpp).
//
// Measured over 10^6 steps of h = 1e-3 s with a time-varying ω(t) of known solution
// (examples/integration_drift.cpp): RKMK4 on a RotationMatrix ends with max|RᵀR − I| = 3.3e-16,
// on a UnitQuaternion with |‖q‖ − 1| = 0, both 2.6e-12 rad from the exact orientation; the same
// exact steps multiplied as raw matrices without the repair drift to 8e-14.
//
// Do NOT integrate with Euler forward on the matrix, R ← R + Ṙ dt: every step multiplies RᵀR
// by (1 + (|ω| dt)²) in the plane normal to ω, so the matrix leaves SO(3) at first order —
// measured with |ω| = 1 rad/s, dt = 1e-3 for 10^6 steps, max|RᵀR − I| = (1 + 1e-6)^(10^6) − 1
// = e − 1 ≈ 1.718, and the "rotation" stretches vectors by √e ≈ 1.65. Integrating Euler angles
// with the body rates plugged in as if they were Euler rates is the other classic mistake:
// Θ̇ = E(Θ)⁻¹ ω_B (euler_rates.hpp) is the correct map, and it is singular at gimbal lock.

namespace detail {

template <typename S>
struct is_rotation_state : std::false_type {};
template <typename T>
struct is_rotation_state<RotationMatrix<T>> : std::true_type {};
template <typename T>
struct is_rotation_state<UnitQuaternion<T>> : std::true_type {};

/// One Newton–Schulz step towards the orthogonal polar factor (quadratic convergence):
/// X (3I − XᵀX) / 2. For a matrix at distance δ from SO(3) the result is at ~(3/2)δ² + eps.
template <typename T>
RotationMatrix<T> renormalize(const RotationMatrix<T>& R) {
  return RotationMatrix<T>::make_unchecked(
      compute_plain<T>([](const auto& X) { return newton_schulz_step(X); }, R.matrix()));
}
template <typename T>
UnitQuaternion<T> renormalize(const UnitQuaternion<T>& q) {
  return q;  // the quaternion product already keeps |‖q‖ − 1| <= 8 eps
}

/// Truncated inverse of the differential of exp, right (body) form: for R = R0 exp(S(θ)),
/// Ṙ = R S(w) ⇔ θ̇ = J_r(θ)⁻¹ w ≈ w + ½ θ × w + (1/12) θ × (θ × w). The truncation error is
/// O(|θ|³|w|) = O(h³), which keeps RKMK4 of order 4 (Munthe-Kaas 1999; Iserles et al., "Lie-group
/// methods", Acta Numerica 2000, §4). The fixed (left) form flips the sign of the ½ term.
/// X exp(S(θ)) (body) or exp(S(θ)) X (fixed); refuses θ as from_rotation_vector would, naming `who`.
template <typename State, typename T>
State exp_update(const State& X, const Vec3<T>& theta, bool body, const char* who) {
  require_rotation_vector(theta, who, "the rotation vector");  // what from_rotation_vector refuses
  const State D = State::from_rotation_vector(theta);
  return body ? X * D : D * X;
}

template <typename State, typename Fn>
State rkmk4_step(const State& X, Fn&& w_of_t, const typename State::Scalar& t, const typename State::Scalar& h,
                 bool body, const char* who) {
  using T = typename State::Scalar;
  static_assert(is_rotation_state<State>::value,
                "rotkit: the integrators take a RotationMatrix<T> or a UnitQuaternion<T> as the state");
  require_finite(t, who, "the time t");
  require_finite(h, who, "the step h");
  const auto w = [&](const T& s) {
    const Vec3<T> v = w_of_t(s);
    require_finite_vector(v, who, "the angular velocity returned by w(t)");
    return v;
  };
  const Vec3<T> theta = compute_plain<T>(
      [&](const auto& t0, const auto& step) { return rkmk4_increment<T>(w, t0, step, body); }, t, h);
  return renormalize(exp_update<State, T>(X, theta, body, who));
}

/// integrate_body / integrate_fixed: `steps` equal RKMK4 steps from t0 to t1, checked and
/// named as `who`.
template <typename State, typename Fn>
State integrate_rkmk4(const State& X0, Fn&& w_of_t, const typename State::Scalar& t0,
                      const typename State::Scalar& t1, long steps, bool body, const char* who) {
  using T = typename State::Scalar;
  if (steps < 1) throw invalid_input(who, "steps = " + std::to_string(steps) + " must be >= 1");
  require_finite(t0, who, "t0");
  require_finite(t1, who, "t1");
  const T h = (t1 - t0) / T(steps);
  State X = X0;
  for (long n = 0; n < steps; ++n) X = rkmk4_step(X, w_of_t, t0 + T(n) * h, h, body, who);
  return X;
}

}  // namespace detail

/// Exact step for an angular velocity w_B (moving frame) held constant over dt:
/// R_AB(t + dt) = R_AB(t) exp(S(w_B) dt). Works for RotationMatrix<T> and UnitQuaternion<T>
/// (q ⊗ exp(w_B dt / 2)). Any finite dt, negative dt integrates backwards.
/// @throws non_finite_input for NaN/Inf in w_B or dt.
template <typename State>
State exp_step_body(const State& X_AB, const Eigen::Matrix<typename State::Scalar, 3, 1>& w_B,
                    const typename State::Scalar& dt) {
  static_assert(detail::is_rotation_state<State>::value, "rotkit: exp_step_body takes a RotationMatrix or UnitQuaternion");
  detail::require_finite(dt, "exp_step_body", "dt");
  detail::require_finite_vector(w_B, "exp_step_body", "w_B");
  return detail::renormalize(detail::exp_update<State, typename State::Scalar>(X_AB, w_B * dt, true, "exp_step_body"));
}

/// Exact step for an angular velocity w_A (fixed frame) held constant over dt:
/// R_AB(t + dt) = exp(S(w_A) dt) R_AB(t).
/// @throws non_finite_input for NaN/Inf in w_A or dt.
template <typename State>
State exp_step_fixed(const State& X_AB, const Eigen::Matrix<typename State::Scalar, 3, 1>& w_A,
                     const typename State::Scalar& dt) {
  static_assert(detail::is_rotation_state<State>::value, "rotkit: exp_step_fixed takes a RotationMatrix or UnitQuaternion");
  detail::require_finite(dt, "exp_step_fixed", "dt");
  detail::require_finite_vector(w_A, "exp_step_fixed", "w_A");
  return detail::renormalize(detail::exp_update<State, typename State::Scalar>(X_AB, w_A * dt, false, "exp_step_fixed"));
}

/// One step of the fourth-order Runge–Kutta–Munthe-Kaas method (RKMK4) for Ṙ = R S(w_B(t)),
/// with w_B(t) expressed in the moving frame. The Runge–Kutta stages act on the rotation
/// vector θ of the increment R(t)ᵀR(t + h) = exp(S(θ)) and the update is exact on SO(3):
///
///   k1 = w(t)
///   k2 = dexpinv(h/2 k1, w(t + h/2))       dexpinv(θ, w) = w + ½ θ×w + (1/12) θ×(θ×w)
///   k3 = dexpinv(h/2 k2, w(t + h/2))
///   k4 = dexpinv(h k3,   w(t + h))
///   R(t + h) = R(t) exp(S(h/6 (k1 + 2k2 + 2k3 + k4)))
///
/// Global error O(h⁴) (see tests/unit/test_kinematics.cpp for the measured order). The state
/// is a RotationMatrix<T> or UnitQuaternion<T>; a matrix is re-orthonormalized by one
/// Newton–Schulz step, so either stays on SO(3) to a few eps over any number of steps.
/// @param w_B_of_t callable T -> Eigen::Matrix<T,3,1> (rad per time unit).
/// @throws non_finite_input if t, h or a returned w is NaN/Inf.
template <typename State, typename Fn>
State rkmk4_step_body(const State& X_AB, Fn&& w_B_of_t, const typename State::Scalar& t,
                      const typename State::Scalar& h) {
  return detail::rkmk4_step(X_AB, w_B_of_t, t, h, true, "rkmk4_step_body");
}

/// RKMK4 step for Ṙ = S(w_A(t)) R with w_A(t) expressed in the fixed frame (left form:
/// R(t + h) = exp(S(θ)) R(t), dexpinv with −½ θ×w). Otherwise as rkmk4_step_body.
template <typename State, typename Fn>
State rkmk4_step_fixed(const State& X_AB, Fn&& w_A_of_t, const typename State::Scalar& t,
                       const typename State::Scalar& h) {
  return detail::rkmk4_step(X_AB, w_A_of_t, t, h, false, "rkmk4_step_fixed");
}

/// Integrates Ṙ = R S(w_B(t)) from t0 to t1 with `steps` equal RKMK4 steps and returns R(t1).
/// @throws invalid_input if steps < 1; non_finite_input for NaN/Inf times or velocities.
template <typename State, typename Fn>
State integrate_body(const State& X0_AB, Fn&& w_B_of_t, const typename State::Scalar& t0,
                     const typename State::Scalar& t1, long steps) {
  return detail::integrate_rkmk4(X0_AB, w_B_of_t, t0, t1, steps, true, "integrate_body");
}

/// Integrates Ṙ = S(w_A(t)) R from t0 to t1 with `steps` RKMK4 steps. @throws as integrate_body.
template <typename State, typename Fn>
State integrate_fixed(const State& X0_AB, Fn&& w_A_of_t, const typename State::Scalar& t0,
                      const typename State::Scalar& t1, long steps) {
  return detail::integrate_rkmk4(X0_AB, w_A_of_t, t0, t1, steps, false, "integrate_fixed");
}

}  // namespace rotkit
