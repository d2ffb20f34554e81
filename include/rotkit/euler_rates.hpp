// rotkit — Euler-angle rates ↔ angular velocity, for all 24 conventions, both frames.
//
// Conventions: docs/CONVENTIONS.md §2 (sequences, angle order) and §3 (angular velocity).
// Derivation and the closed forms: docs/kinematics.md.
//
// For Euler angles Θ = (α, β, γ) (radians, in the order the sequence is written) describing
// R_AB(Θ), the angular velocity is linear in the rates Θ̇:
//
//   w_B = E_B(Θ) Θ̇     (expressed in the moving frame B: "body" rates)
//   w_A = E_A(Θ) Θ̇     (expressed in the fixed frame A),   E_A = R_AB E_B.
//
// Names (docs/api-rules.md): as in kinematics.hpp, every function says its frame in its name,
// …_body for w_B (and alpha_B) or …_fixed for w_A (alpha_A); the inverse maps that report
// the singularity as a status instead of throwing add `_status` after the frame suffix
// (euler_rates_from_angular_velocity_body_status).
//
// Derivation (one formula for all 24). Write the rotation as a product of three axis
// rotations in multiplication order, R = P1(t1) P2(t2) P3(t3), P_k = R_{axis k}(t_k):
// intrinsic a-b-c is P1 = R_a(α), P2 = R_b(β), P3 = R_c(γ); extrinsic a-b-c is
// P1 = R_c(γ), P2 = R_b(β), P3 = R_a(α) (CONVENTIONS §2). Since d/dt R_u(t) = R_u(t) S(e_u) ṫ
// and Rᵀ Ṙ = S(w_B),
//
//   w_B = P3ᵀP2ᵀ e1 ṫ1 + P3ᵀ e2 ṫ2 + e3 ṫ3,           w_A = e1 ṫ1 + P1 e2 ṫ2 + P1P2 e3 ṫ3,
//
// e_k being the unit vector of the k-th axis. The columns of E are these vectors, placed in
// the column of the angle they multiply (for extrinsic input t1 = γ, t3 = α). For intrinsic
// "ZYX" (ψ, θ, φ), the lecture's case (CONVENTIONS §3):
//
//             ⎡ −sin θ          0       1 ⎤
//   E_B   =   ⎢  cos θ sin φ   cos φ    0 ⎥ ,   ωx = φ̇ − ψ̇ sin θ, ...
//             ⎣  cos θ cos φ  −sin φ    0 ⎦
//
// det E = ±cos β (Tait–Bryan) or ±sin β (proper Euler): E is singular exactly at gimbal lock
// (euler_lock_distance = 0), where two of its columns become parallel. The inverse maps below
// refuse a configuration closer to the lock than a tolerance (singular_configuration, or a
// status with the …_status variants); they never return inf or NaN.
//
// Second order: differentiating w = E(Θ) Θ̇ gives the angular acceleration
// α = Ė(Θ, Θ̇) Θ̇ + E(Θ) Θ̈, hence Θ̈ = E⁻¹ (α − Ė Θ̇). The angular acceleration is the same
// vector in both frames up to re-expression (α_A = R_AB α_B, because ω_A × ω_A = 0), so
// alpha_B = dw_B/dt and alpha_A = dw_A/dt.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <string>

#include "angles.hpp"
#include "detail/checks.hpp"
#include "detail/kernels/kernels.hpp"
#include "detail/numeric.hpp"
#include "errors.hpp"
#include "euler.hpp"
#include "kinematics.hpp"
#include "rotation_matrix.hpp"
#include "tolerances.hpp"

namespace rotkit {

namespace detail {

/// Which frame an angular velocity is expressed in (CONVENTIONS §3). Internal: the public
/// functions carry the frame in their names (…_body: the moving frame B, w_B, what a
/// body-mounted gyro measures; …_fixed: the fixed frame A, w_A = R_AB w_B).
enum class RateFrame { body, fixed };

template <typename T>
void check_rate_input(const Vec3<T>& angles, const Vec3<T>* v, const char* who, const char* what) {
  require_finite_vector(angles, who, "the Euler angles");
  if (v) require_finite_vector(*v, who, what);
}

inline const char* frame_name(RateFrame f) { return f == RateFrame::body ? "body" : "fixed"; }

/// The lock tolerance of the inverse rate maps must be a finite angle >= 0: a NaN would make
/// every distance compare false (the lock guard off), a negative one would refuse nothing.
/// @throws invalid_input naming `who` and the value.
template <typename R>
void require_rate_tolerance(R tol, const char* who) {
  if (!(tol >= 0 && tol <= std::numeric_limits<R>::max()))
    throw invalid_input(who, "the gimbal-lock tolerance tol = " + shortest(tol) +
                                 " rad must be a finite angle >= 0 (the default, euler_rate_lock_tolerance, is " +
                                 shortest(euler_rate_lock_tolerance<R>()) + " rad)");
}

// The shared bodies of the public functions below; `who` is the public name for messages.

template <typename T>
Mat3<T> rate_matrix(const EulerSequence& seq, const Vec3<T>& angles, RateFrame frame, const char* who) {
  check_rate_input<T>(angles, nullptr, who, "");
  const EulerAxes ax = euler_axes(seq);
  const bool fixed = frame == RateFrame::fixed;
  return compute_plain<T>([&](const auto& a) { return euler_rate_matrix(ax, a, fixed); }, angles);
}

template <typename T>
Mat3<T> rate_matrix_derivative(const EulerSequence& seq, const Vec3<T>& angles, const Vec3<T>& rates, RateFrame frame,
                               const char* who) {
  check_rate_input<T>(angles, &rates, who, "the Euler rates");
  const EulerAxes ax = euler_axes(seq);
  const bool fixed = frame == RateFrame::fixed;
  return compute_plain<T>(
      [&](const auto& a, const auto& r) { return euler_rate_matrix_derivative(ax, a, r, fixed); }, angles, rates);
}

/// Results of finite input can still overflow (rates near the largest double): refused as
/// invalid input, never returned as Inf or NaN.
/// @throws invalid_input naming `who`, `what` and the input.
template <typename Derived>
void require_finite_result(const Eigen::MatrixBase<Derived>& v, const char* who, const char* what,
                           const char* input) {
  if (!all_finite(v))
    throw invalid_input(who, std::string(what) + " overflows the range of the scalar type (" +
                                 shortest(std::numeric_limits<real_t<typename Derived::Scalar>>::max()) +
                                 ") for these " + input + "; rescale them (e.g. to a larger time unit)");
}

template <typename T>
Mat3<T> checked_rate_matrix_derivative(const EulerSequence& seq, const Vec3<T>& angles, const Vec3<T>& rates,
                                       RateFrame frame, const char* who) {
  const Mat3<T> Edot = rate_matrix_derivative<T>(seq, angles, rates, frame, who);
  require_finite_result(Edot, who, "Ė", "Euler rates");
  return Edot;
}

template <typename T>
Vec3<T> velocity_from_rates(const EulerSequence& seq, const Vec3<T>& angles, const Vec3<T>& rates, RateFrame frame,
                            const char* who) {
  check_rate_input<T>(angles, &rates, who, "the Euler rates");
  const Vec3<T> w = rate_matrix<T>(seq, angles, frame, who) * rates;
  require_finite_result(w, who, "the angular velocity", "Euler rates");
  return w;
}

template <typename T>
Vec3<T> acceleration_from_euler(const EulerSequence& seq, const Vec3<T>& angles, const Vec3<T>& rates,
                                const Vec3<T>& accelerations, RateFrame frame, const char* who) {
  check_rate_input<T>(angles, &accelerations, who, "the Euler accelerations");
  const Vec3<T> alpha = rate_matrix_derivative<T>(seq, angles, rates, frame, who) * rates +
                        rate_matrix<T>(seq, angles, frame, who) * accelerations;
  require_finite_result(alpha, who, "the angular acceleration", "Euler rates and accelerations");
  return alpha;
}

}  // namespace detail

/// E_B(Θ), the Euler-rate matrix for the angular velocity expressed in the moving frame B:
/// w_B = E_B(Θ) Θ̇ (see the file comment for the derivation; for intrinsic "ZYX" (ψ, θ, φ),
/// ωx = φ̇ − ψ̇ sin θ, ...). Angles Θ in radians in the order the sequence is written; every
/// sequence, intrinsic and extrinsic. Defined everywhere, also at gimbal lock, where it is
/// singular (det E = ±cos β Tait–Bryan, ±sin β proper Euler).
/// @throws non_finite_input for NaN/Inf angles.
template <typename T>
Eigen::Matrix<T, 3, 3> euler_rate_matrix_body(const EulerSequence& seq, const Eigen::Matrix<T, 3, 1>& angles) {
  return detail::rate_matrix<T>(seq, angles, detail::RateFrame::body, "euler_rate_matrix_body");
}

/// E_A(Θ) = R_AB(Θ) E_B(Θ), the Euler-rate matrix for the angular velocity expressed in the
/// fixed frame A: w_A = E_A(Θ) Θ̇. Otherwise as euler_rate_matrix_body.
/// @throws non_finite_input for NaN/Inf angles.
template <typename T>
Eigen::Matrix<T, 3, 3> euler_rate_matrix_fixed(const EulerSequence& seq, const Eigen::Matrix<T, 3, 1>& angles) {
  return detail::rate_matrix<T>(seq, angles, detail::RateFrame::fixed, "euler_rate_matrix_fixed");
}

/// Ė_B = dE_B/dt along a trajectory with angles Θ (rad) and rates Θ̇ (rad/s), in 1/s; used
/// for the second-order map alpha_B = Ė_B Θ̇ + E_B Θ̈. Defined everywhere.
/// @throws non_finite_input for NaN/Inf angles or rates.
template <typename T>
Eigen::Matrix<T, 3, 3> euler_rate_matrix_derivative_body(const EulerSequence& seq, const Eigen::Matrix<T, 3, 1>& angles,
                                                         const detail::nondeduced_t<Eigen::Matrix<T, 3, 1>>& rates) {
  return detail::checked_rate_matrix_derivative<T>(seq, angles, rates, detail::RateFrame::body,
                                                   "euler_rate_matrix_derivative_body");
}

/// Ė_A = dE_A/dt (1/s), for alpha_A = Ė_A Θ̇ + E_A Θ̈. Otherwise as the _body form.
/// @throws non_finite_input for NaN/Inf angles or rates.
template <typename T>
Eigen::Matrix<T, 3, 3> euler_rate_matrix_derivative_fixed(const EulerSequence& seq, const Eigen::Matrix<T, 3, 1>& angles,
                                                          const detail::nondeduced_t<Eigen::Matrix<T, 3, 1>>& rates) {
  return detail::checked_rate_matrix_derivative<T>(seq, angles, rates, detail::RateFrame::fixed,
                                                   "euler_rate_matrix_derivative_fixed");
}

/// The angular velocity in the moving frame B from Euler angles (rad) and rates (rad/s):
/// w_B = E_B(Θ) Θ̇ (rad/s, what a body-mounted gyro measures). Defined everywhere.
/// @throws non_finite_input for NaN/Inf angles or rates.
template <typename T>
Eigen::Matrix<T, 3, 1> angular_velocity_from_euler_rates_body(const EulerSequence& seq, const Eigen::Matrix<T, 3, 1>& angles,
                                                              const detail::nondeduced_t<Eigen::Matrix<T, 3, 1>>& rates) {
  return detail::velocity_from_rates<T>(seq, angles, rates, detail::RateFrame::body,
                                        "angular_velocity_from_euler_rates_body");
}

/// The angular velocity in the fixed frame A: w_A = E_A(Θ) Θ̇ = R_AB w_B (rad/s). Defined
/// everywhere. @throws non_finite_input for NaN/Inf angles or rates.
template <typename T>
Eigen::Matrix<T, 3, 1> angular_velocity_from_euler_rates_fixed(const EulerSequence& seq, const Eigen::Matrix<T, 3, 1>& angles,
                                                               const detail::nondeduced_t<Eigen::Matrix<T, 3, 1>>& rates) {
  return detail::velocity_from_rates<T>(seq, angles, rates, detail::RateFrame::fixed,
                                        "angular_velocity_from_euler_rates_fixed");
}

/// The angular acceleration in the moving frame B from Euler angles (rad), rates (rad/s) and
/// accelerations (rad/s²): alpha_B = dw_B/dt = Ė_B Θ̇ + E_B Θ̈ (rad/s²). Defined everywhere.
/// @throws non_finite_input for NaN/Inf angles, rates or accelerations.
template <typename T>
Eigen::Matrix<T, 3, 1> angular_acceleration_from_euler_body(const EulerSequence& seq, const Eigen::Matrix<T, 3, 1>& angles,
                                                            const detail::nondeduced_t<Eigen::Matrix<T, 3, 1>>& rates,
                                                            const detail::nondeduced_t<Eigen::Matrix<T, 3, 1>>& accelerations) {
  return detail::acceleration_from_euler<T>(seq, angles, rates, accelerations, detail::RateFrame::body,
                                            "angular_acceleration_from_euler_body");
}

/// The angular acceleration in the fixed frame A: alpha_A = dw_A/dt = Ė_A Θ̇ + E_A Θ̈
/// = R_AB alpha_B (rad/s²). Defined everywhere.
/// @throws non_finite_input for NaN/Inf angles, rates or accelerations.
template <typename T>
Eigen::Matrix<T, 3, 1> angular_acceleration_from_euler_fixed(const EulerSequence& seq, const Eigen::Matrix<T, 3, 1>& angles,
                                                             const detail::nondeduced_t<Eigen::Matrix<T, 3, 1>>& rates,
                                                             const detail::nondeduced_t<Eigen::Matrix<T, 3, 1>>& accelerations) {
  return detail::acceleration_from_euler<T>(seq, angles, rates, accelerations, detail::RateFrame::fixed,
                                            "angular_acceleration_from_euler_fixed");
}

/// How close Θ is to gimbal lock for the rate maps: the distance of the middle angle from its
/// singular value (radians, >= 0; the same as euler_lock_distance), with |det E| = sin(distance)
/// in either frame.
/// @throws non_finite_input for NaN/Inf angles.
template <typename T>
T euler_rate_lock_distance(const EulerSequence& seq, const Eigen::Matrix<T, 3, 1>& angles) {
  detail::check_angles(angles, "euler_rate_lock_distance");  // what euler_lock_distance refuses, named here
  return euler_lock_distance<T>(seq, angles);
}

/// True when the inverse rate maps (either frame) refuse Θ: euler_rate_lock_distance <= tol.
/// @throws non_finite_input for NaN/Inf angles.
template <typename T>
bool is_euler_rate_singular(const EulerSequence& seq, const Eigen::Matrix<T, 3, 1>& angles,
                            detail::real_t<T> tol = euler_rate_lock_tolerance<T>()) {
  detail::check_angles(angles, "is_euler_rate_singular");  // what euler_lock_distance refuses, named here
  detail::require_rate_tolerance(tol, "is_euler_rate_singular");
  return detail::value_of(euler_lock_distance<T>(seq, angles)) <= tol;
}

/// Outcome of an inverse rate map that reports the singularity as a status (the …_status
/// functions).
template <typename T>
struct EulerRateResult {
  using Vector3 = Eigen::Matrix<T, 3, 1>;
  bool ok = false;          ///< false at (or within `tolerance` of) gimbal lock, or when the result overflows
  bool overflow = false;    ///< not ok because the result overflows the scalar type (away from the lock)
  Vector3 value = Vector3::Zero();  ///< the rates or accelerations when ok; zero otherwise (never inf/NaN)
  T lock_distance{0};       ///< distance of the middle angle from the lock (radians)
  detail::real_t<T> tolerance{0};  ///< the tolerance that was applied (radians)
};

namespace detail {

template <typename T>
EulerRateResult<T> rates_status(const EulerSequence& seq, const Vec3<T>& angles, const Vec3<T>& rhs,
                                RateFrame frame, real_t<T> tol) {
  const EulerAxes ax = euler_axes(seq);
  const bool fixed = frame == RateFrame::fixed;
  const RateSolve<T> s = compute_plain<T>(
      [&](const auto& a, const auto& b) { return euler_rates_solve(ax, a, b, fixed, tol); }, angles, rhs);
  EulerRateResult<T> r;
  r.tolerance = tol;
  r.lock_distance = s.lock_distance;
  r.ok = s.status == RateStatus::ok;
  r.overflow = s.status == RateStatus::overflow;
  r.value = s.value;
  return r;
}

template <typename T>
[[noreturn]] ROTKIT_COLD void throw_singular(const EulerSequence& seq, const Vec3<T>& angles, const EulerRateResult<T>& r,
                                             const char* who, RateFrame frame) {
  if (r.overflow)
    throw singular_configuration(who, "sequence \"" + seq.to_string() +
                                          "\": the Euler rates overflow the scalar type (the input is too large for "
                                          "the distance " + fmt(r.lock_distance) + " rad from gimbal lock); rescale it");
  const std::string middle = seq.is_tait_bryan() ? "±90°" : "0° or 180°";
  throw singular_configuration(
      who, "sequence \"" + seq.to_string() + "\" at angles (" + fmt(angles[0]) + ", " + fmt(angles[1]) + ", " +
               fmt(angles[2]) + ") rad is at gimbal lock (middle angle " + middle + "): its distance from the lock, " +
               fmt(r.lock_distance) + " rad, is within the tolerance " + shortest(r.tolerance) + " rad, so E(Θ) (" +
               frame_name(frame) +
               " frame) is singular and the Euler rates are undefined or unbounded. Use quaternion kinematics "
               "(quaternion_derivative_" + frame_name(frame) + ", rkmk4_step_" + frame_name(frame) +
               ") or another Euler sequence whose lock is elsewhere");
}

template <typename T>
EulerRateResult<T> rates_from_velocity_status(const EulerSequence& seq, const Vec3<T>& angles, const Vec3<T>& w,
                                              RateFrame frame, real_t<T> tol, const char* who) {
  check_rate_input<T>(angles, &w, who, "the angular velocity");
  require_rate_tolerance(tol, who);
  return rates_status<T>(seq, angles, w, frame, tol);
}

template <typename T>
Vec3<T> rates_from_velocity(const EulerSequence& seq, const Vec3<T>& angles, const Vec3<T>& w, RateFrame frame,
                            real_t<T> tol, const char* who) {
  const EulerRateResult<T> r = rates_from_velocity_status<T>(seq, angles, w, frame, tol, who);
  if (!r.ok) throw_singular<T>(seq, angles, r, who, frame);
  return r.value;
}

template <typename T>
EulerRateResult<T> accelerations_from_acceleration_status(const EulerSequence& seq, const Vec3<T>& angles,
                                                          const Vec3<T>& rates, const Vec3<T>& alpha, RateFrame frame,
                                                          real_t<T> tol, const char* who) {
  check_rate_input<T>(angles, &rates, who, "the Euler rates");
  require_finite_vector(alpha, who, "the angular acceleration");
  require_rate_tolerance(tol, who);
  const Vec3<T> rhs = alpha - rate_matrix_derivative<T>(seq, angles, rates, frame, who) * rates;
  return rates_status<T>(seq, angles, rhs, frame, tol);
}

template <typename T>
Vec3<T> accelerations_from_acceleration(const EulerSequence& seq, const Vec3<T>& angles, const Vec3<T>& rates,
                                        const Vec3<T>& alpha, RateFrame frame, real_t<T> tol, const char* who) {
  const EulerRateResult<T> r = accelerations_from_acceleration_status<T>(seq, angles, rates, alpha, frame, tol, who);
  if (!r.ok) throw_singular<T>(seq, angles, r, who, frame);
  return r.value;
}

}  // namespace detail

/// Euler rates from the angular velocity in the moving frame B: Θ̇ = E_B(Θ)⁻¹ w_B (rad/s, in
/// the order the sequence is written). Angles in radians.
/// @param tol refuse when euler_rate_lock_distance(seq, Θ) <= tol (radians; default
///   euler_rate_lock_tolerance<T>() = sqrt(eps), 1.5e-8 for double).
/// @throws singular_configuration at or near gimbal lock (the message gives the distance to the
///   lock, the tolerance and the alternatives) or when the rates overflow; non_finite_input
///   for NaN/Inf; invalid_input for a tol that is NaN, Inf or negative.
template <typename T>
Eigen::Matrix<T, 3, 1> euler_rates_from_angular_velocity_body(const EulerSequence& seq, const Eigen::Matrix<T, 3, 1>& angles,
                                                              const detail::nondeduced_t<Eigen::Matrix<T, 3, 1>>& w_B,
                                                              detail::real_t<T> tol = euler_rate_lock_tolerance<T>()) {
  return detail::rates_from_velocity<T>(seq, angles, w_B, detail::RateFrame::body, tol,
                                        "euler_rates_from_angular_velocity_body");
}

/// Euler rates from the angular velocity in the fixed frame A: Θ̇ = E_A(Θ)⁻¹ w_A (rad/s).
/// @param tol as for euler_rates_from_angular_velocity_body.
/// @throws as euler_rates_from_angular_velocity_body.
template <typename T>
Eigen::Matrix<T, 3, 1> euler_rates_from_angular_velocity_fixed(const EulerSequence& seq, const Eigen::Matrix<T, 3, 1>& angles,
                                                               const detail::nondeduced_t<Eigen::Matrix<T, 3, 1>>& w_A,
                                                               detail::real_t<T> tol = euler_rate_lock_tolerance<T>()) {
  return detail::rates_from_velocity<T>(seq, angles, w_A, detail::RateFrame::fixed, tol,
                                        "euler_rates_from_angular_velocity_fixed");
}

/// As euler_rates_from_angular_velocity_body, but reports the singularity as a status instead
/// of throwing: result.ok is false (and result.value zero, never inf/NaN) within `tol` of
/// gimbal lock or when the rates overflow (result.overflow tells the two apart);
/// result.lock_distance and result.tolerance say why.
/// @throws non_finite_input for NaN/Inf (bad input is not a status); invalid_input for a tol
///   that is NaN, Inf or negative.
template <typename T>
EulerRateResult<T> euler_rates_from_angular_velocity_body_status(const EulerSequence& seq,
                                                                 const Eigen::Matrix<T, 3, 1>& angles,
                                                                 const detail::nondeduced_t<Eigen::Matrix<T, 3, 1>>& w_B,
                                                                 detail::real_t<T> tol = euler_rate_lock_tolerance<T>()) {
  return detail::rates_from_velocity_status<T>(seq, angles, w_B, detail::RateFrame::body, tol,
                                               "euler_rates_from_angular_velocity_body_status");
}

/// As euler_rates_from_angular_velocity_fixed, with the singularity reported as a status (see
/// euler_rates_from_angular_velocity_body_status). @throws non_finite_input for NaN/Inf.
template <typename T>
EulerRateResult<T> euler_rates_from_angular_velocity_fixed_status(const EulerSequence& seq,
                                                                  const Eigen::Matrix<T, 3, 1>& angles,
                                                                  const detail::nondeduced_t<Eigen::Matrix<T, 3, 1>>& w_A,
                                                                  detail::real_t<T> tol = euler_rate_lock_tolerance<T>()) {
  return detail::rates_from_velocity_status<T>(seq, angles, w_A, detail::RateFrame::fixed, tol,
                                               "euler_rates_from_angular_velocity_fixed_status");
}

/// Euler accelerations from the angular acceleration in the moving frame B (alpha_B = dw_B/dt,
/// rad/s²): Θ̈ = E_B⁻¹ (alpha_B − Ė_B Θ̇) (rad/s²). Angles in radians, rates in rad/s.
/// @param tol as for euler_rates_from_angular_velocity_body.
/// @throws singular_configuration near gimbal lock (as euler_rates_from_angular_velocity_body);
///   non_finite_input for NaN/Inf.
template <typename T>
Eigen::Matrix<T, 3, 1> euler_accelerations_from_angular_acceleration_body(
    const EulerSequence& seq, const Eigen::Matrix<T, 3, 1>& angles, const detail::nondeduced_t<Eigen::Matrix<T, 3, 1>>& rates,
    const detail::nondeduced_t<Eigen::Matrix<T, 3, 1>>& alpha_B, detail::real_t<T> tol = euler_rate_lock_tolerance<T>()) {
  return detail::accelerations_from_acceleration<T>(seq, angles, rates, alpha_B, detail::RateFrame::body, tol,
                                                    "euler_accelerations_from_angular_acceleration_body");
}

/// Euler accelerations from the angular acceleration in the fixed frame A (alpha_A = dw_A/dt):
/// Θ̈ = E_A⁻¹ (alpha_A − Ė_A Θ̇) (rad/s²). @throws as the _body form.
template <typename T>
Eigen::Matrix<T, 3, 1> euler_accelerations_from_angular_acceleration_fixed(
    const EulerSequence& seq, const Eigen::Matrix<T, 3, 1>& angles, const detail::nondeduced_t<Eigen::Matrix<T, 3, 1>>& rates,
    const detail::nondeduced_t<Eigen::Matrix<T, 3, 1>>& alpha_A, detail::real_t<T> tol = euler_rate_lock_tolerance<T>()) {
  return detail::accelerations_from_acceleration<T>(seq, angles, rates, alpha_A, detail::RateFrame::fixed, tol,
                                                    "euler_accelerations_from_angular_acceleration_fixed");
}

/// Status variant of euler_accelerations_from_angular_acceleration_body: never throws for the
/// singularity (result.ok false, value zero). @throws non_finite_input for NaN/Inf.
template <typename T>
EulerRateResult<T> euler_accelerations_from_angular_acceleration_body_status(
    const EulerSequence& seq, const Eigen::Matrix<T, 3, 1>& angles, const detail::nondeduced_t<Eigen::Matrix<T, 3, 1>>& rates,
    const detail::nondeduced_t<Eigen::Matrix<T, 3, 1>>& alpha_B, detail::real_t<T> tol = euler_rate_lock_tolerance<T>()) {
  return detail::accelerations_from_acceleration_status<T>(seq, angles, rates, alpha_B, detail::RateFrame::body, tol,
                                                           "euler_accelerations_from_angular_acceleration_body_status");
}

/// Status variant of euler_accelerations_from_angular_acceleration_fixed (never throws for the
/// singularity). @throws non_finite_input for NaN/Inf.
template <typename T>
EulerRateResult<T> euler_accelerations_from_angular_acceleration_fixed_status(
    const EulerSequence& seq, const Eigen::Matrix<T, 3, 1>& angles, const detail::nondeduced_t<Eigen::Matrix<T, 3, 1>>& rates,
    const detail::nondeduced_t<Eigen::Matrix<T, 3, 1>>& alpha_A, detail::real_t<T> tol = euler_rate_lock_tolerance<T>()) {
  return detail::accelerations_from_acceleration_status<T>(seq, angles, rates, alpha_A, detail::RateFrame::fixed, tol,
                                                           "euler_accelerations_from_angular_acceleration_fixed_status");
}

}  // namespace rotkit
