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
// status with the _status variants); they never return inf or NaN.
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
#include "detail/numeric.hpp"
#include "errors.hpp"
#include "euler.hpp"
#include "kinematics.hpp"
#include "rotation_matrix.hpp"

namespace rotkit {

/// Which frame an angular velocity is expressed in (CONVENTIONS §3).
enum class VelocityFrame {
  body,   ///< the moving frame B (w_B: what a body-mounted gyro measures)
  fixed,  ///< the fixed frame A (w_A = R_AB w_B)
};

/// Default tolerance of the inverse maps Θ̇ = E⁻¹ ω: the configuration is refused when the
/// middle angle is within sqrt(eps) radians (1.5e-8 for double, 3.5e-4 for float) of gimbal
/// lock (euler_lock_distance <= tol). |det E| = sin(distance), and the relative error of the
/// computed rates grows like eps / sin(distance), so beyond this point at least half of the
/// digits would be noise and the rates themselves exceed |ω| / sqrt(eps). Pass a larger
/// tolerance to keep further away (Drake refuses |cos pitch| < 0.008, i.e. 0.46°).
template <typename T>
detail::real_t<T> euler_rate_lock_tolerance() {
  using std::sqrt;
  return sqrt(detail::eps<T>());
}

namespace detail {

template <typename T>
void check_rate_input(const Vec3<T>& angles, const Vec3<T>* v, const char* who, const char* what) {
  require_finite_vector(angles, who, "the Euler angles");
  if (v) require_finite_vector(*v, who, what);
}

inline const char* frame_name(VelocityFrame f) { return f == VelocityFrame::body ? "body" : "fixed"; }

/// Ė without input checks (the public functions check, each under its own name).
template <typename T>
Mat3<T> rate_matrix_derivative(const EulerSequence& seq, const Vec3<T>& angles, const Vec3<T>& rates,
                               VelocityFrame frame) {
  const EulerAxes ax = euler_axes(seq);
  const bool fixed = frame == VelocityFrame::fixed;
  return compute_plain<T>(
      [&](const auto& a, const auto& r) { return euler_rate_matrix_derivative(ax, a, r, fixed); }, angles, rates);
}

/// Results of finite input can still overflow (rates near the largest double): refused as
/// invalid input, never returned as Inf or NaN.
/// @throws invalid_input naming `who`, `what` and the input's size.
template <typename Derived>
void require_finite_result(const Eigen::MatrixBase<Derived>& v, const char* who, const char* what,
                           const char* input) {
  if (!all_finite(v))
    throw invalid_input(who, std::string(what) + " overflows the range of the scalar type (" +
                                 shortest(std::numeric_limits<real_t<typename Derived::Scalar>>::max()) +
                                 ") for these " + input + "; rescale them (e.g. to a larger time unit)");
}

}  // namespace detail

/// E(Θ) with w = E(Θ) Θ̇ (see the file comment for the derivation), for the angular velocity
/// expressed in `frame`. Angles in radians in the order the sequence is written; every
/// sequence, intrinsic and extrinsic. Defined everywhere (also at gimbal lock, where it is
/// singular).
/// @throws non_finite_input for NaN/Inf angles.
template <typename T>
Eigen::Matrix<T, 3, 3> euler_rate_matrix(const EulerSequence& seq, const Eigen::Matrix<T, 3, 1>& angles,
                                         VelocityFrame frame) {
  detail::check_rate_input<T>(angles, nullptr, "euler_rate_matrix", "");
  const detail::EulerAxes ax = detail::euler_axes(seq);
  const bool fixed = frame == VelocityFrame::fixed;
  return detail::compute_plain<T>([&](const auto& a) { return detail::euler_rate_matrix(ax, a, fixed); }, angles);
}

/// Ė = dE/dt along a trajectory with angles Θ and rates Θ̇ (rad, rad/s), for `frame`.
/// Used for the second-order map α = Ė Θ̇ + E Θ̈.
/// @throws non_finite_input for NaN/Inf.
template <typename T>
Eigen::Matrix<T, 3, 3> euler_rate_matrix_derivative(const EulerSequence& seq, const Eigen::Matrix<T, 3, 1>& angles,
                                                    const detail::nondeduced_t<Eigen::Matrix<T, 3, 1>>& rates, VelocityFrame frame) {
  const char* who = "euler_rate_matrix_derivative";
  detail::check_rate_input<T>(angles, &rates, who, "the Euler rates");
  const Eigen::Matrix<T, 3, 3> Edot = detail::rate_matrix_derivative<T>(seq, angles, rates, frame);
  detail::require_finite_result(Edot, who, "Ė", "Euler rates");
  return Edot;
}

/// Angular velocity from Euler rates: w = E(Θ) Θ̇ in `frame` (rad/s). Defined everywhere.
/// @throws non_finite_input for NaN/Inf.
template <typename T>
Eigen::Matrix<T, 3, 1> angular_velocity_from_euler_rates(const EulerSequence& seq, const Eigen::Matrix<T, 3, 1>& angles,
                                                         const detail::nondeduced_t<Eigen::Matrix<T, 3, 1>>& rates, VelocityFrame frame) {
  const char* who = "angular_velocity_from_euler_rates";
  detail::check_rate_input<T>(angles, &rates, who, "the Euler rates");
  const Eigen::Matrix<T, 3, 1> w = euler_rate_matrix<T>(seq, angles, frame) * rates;
  detail::require_finite_result(w, who, "the angular velocity", "Euler rates");
  return w;
}

/// Angular acceleration from Euler angles, rates and accelerations: α = Ė Θ̇ + E Θ̈ in `frame`.
/// @throws non_finite_input for NaN/Inf.
template <typename T>
Eigen::Matrix<T, 3, 1> angular_acceleration_from_euler(const EulerSequence& seq, const Eigen::Matrix<T, 3, 1>& angles,
                                                       const detail::nondeduced_t<Eigen::Matrix<T, 3, 1>>& rates,
                                                       const detail::nondeduced_t<Eigen::Matrix<T, 3, 1>>& accelerations, VelocityFrame frame) {
  const char* who = "angular_acceleration_from_euler";
  detail::check_rate_input<T>(angles, &rates, who, "the Euler rates");
  detail::require_finite_vector(accelerations, who, "the Euler accelerations");
  const Eigen::Matrix<T, 3, 1> alpha = detail::rate_matrix_derivative<T>(seq, angles, rates, frame) * rates + euler_rate_matrix<T>(seq, angles, frame) * accelerations;
  detail::require_finite_result(alpha, who, "the angular acceleration", "Euler rates and accelerations");
  return alpha;
}

/// How close Θ is to gimbal lock for the rate maps: the distance of the middle angle from its
/// singular value (radians, >= 0; the same as euler_lock_distance), with |det E| = sin(distance).
/// @throws non_finite_input for NaN/Inf angles.
template <typename T>
T euler_rate_lock_distance(const EulerSequence& seq, const Eigen::Matrix<T, 3, 1>& angles) {
  return euler_lock_distance<T>(seq, angles);
}

/// True when the inverse rate maps refuse Θ: euler_rate_lock_distance <= tol.
/// @throws non_finite_input for NaN/Inf angles.
template <typename T>
bool is_euler_rate_singular(const EulerSequence& seq, const Eigen::Matrix<T, 3, 1>& angles,
                            detail::real_t<T> tol = euler_rate_lock_tolerance<T>()) {
  return detail::value_of(euler_lock_distance<T>(seq, angles)) <= tol;
}

/// Outcome of an inverse rate map that reports the singularity as a status.
template <typename T>
struct EulerRateResult {
  using Vector3 = Eigen::Matrix<T, 3, 1>;
  bool ok = false;          ///< false at (or within `tolerance` of) gimbal lock
  Vector3 value = Vector3::Zero();  ///< the rates or accelerations when ok; zero otherwise (never inf/NaN)
  T lock_distance{0};       ///< distance of the middle angle from the lock (radians)
  detail::real_t<T> tolerance{0};  ///< the tolerance that was applied (radians)
};

namespace detail {

template <typename T>
EulerRateResult<T> rates_status(const EulerSequence& seq, const Vec3<T>& angles, const Vec3<T>& rhs,
                                VelocityFrame frame, real_t<T> tol) {
  const EulerAxes ax = euler_axes(seq);
  const bool fixed = frame == VelocityFrame::fixed;
  const RateSolve<T> s = compute_plain<T>(
      [&](const auto& a, const auto& b) { return euler_rates_solve(ax, a, b, fixed, tol); }, angles, rhs);
  EulerRateResult<T> r;
  r.tolerance = tol;
  r.lock_distance = s.lock_distance;
  r.ok = s.status == RateStatus::ok;
  r.value = s.value;
  return r;
}

template <typename T>
void throw_singular(const EulerSequence& seq, const Vec3<T>& angles, const EulerRateResult<T>& r, const char* who,
                    VelocityFrame frame) {
  if (value_of(r.lock_distance) > r.tolerance)
    throw singular_configuration(std::string("rotkit::") + who + ": sequence \"" + seq.to_string() +
                                 "\": the Euler rates overflow the scalar type (the input is too large for "
                                 "the distance " + fmt(r.lock_distance) + " rad from gimbal lock); rescale it");
  const std::string middle = seq.is_tait_bryan() ? "±90°" : "0° or 180°";
  throw singular_configuration(
      std::string("rotkit::") + who + ": sequence \"" + seq.to_string() + "\" at angles (" + fmt(angles[0]) + ", " +
      fmt(angles[1]) + ", " + fmt(angles[2]) + ") rad is at gimbal lock (middle angle " + middle +
      "): its distance from the lock, " + fmt(r.lock_distance) + " rad, is within the tolerance " +
      shortest(r.tolerance) + " rad, so E(Θ) (" + frame_name(frame) +
      " frame) is singular and the Euler rates are undefined or unbounded. Use quaternion kinematics "
      "(quaternion_derivative_" + frame_name(frame) + ", rkmk4_step_" + frame_name(frame) +
      ") or another Euler sequence whose lock is elsewhere");
}

}  // namespace detail

/// Euler rates from an angular velocity: Θ̇ = E(Θ)⁻¹ w (rad/s), w expressed in `frame`.
/// @param tol refuse when euler_rate_lock_distance(seq, Θ) <= tol (radians; default
///   euler_rate_lock_tolerance<T>() = sqrt(eps)).
/// @throws singular_configuration at or near gimbal lock (the message gives the distance to the
///   lock, the tolerance and the alternatives); non_finite_input for NaN/Inf.
template <typename T>
Eigen::Matrix<T, 3, 1> euler_rates_from_angular_velocity(const EulerSequence& seq, const Eigen::Matrix<T, 3, 1>& angles,
                                                         const detail::nondeduced_t<Eigen::Matrix<T, 3, 1>>& w, VelocityFrame frame,
                                                         detail::real_t<T> tol = euler_rate_lock_tolerance<T>()) {
  const char* who = "euler_rates_from_angular_velocity";
  detail::check_rate_input<T>(angles, &w, who, "the angular velocity");
  const EulerRateResult<T> r = detail::rates_status<T>(seq, angles, w, frame, tol);
  if (!r.ok) detail::throw_singular<T>(seq, angles, r, who, frame);
  return r.value;
}

/// As euler_rates_from_angular_velocity, but reports the singularity as a status instead of
/// throwing: result.ok is false (and result.value zero) within `tol` of gimbal lock.
/// @throws non_finite_input for NaN/Inf (bad input is not a status).
template <typename T>
EulerRateResult<T> euler_rates_from_angular_velocity_status(const EulerSequence& seq,
                                                            const Eigen::Matrix<T, 3, 1>& angles,
                                                            const detail::nondeduced_t<Eigen::Matrix<T, 3, 1>>& w, VelocityFrame frame,
                                                            detail::real_t<T> tol = euler_rate_lock_tolerance<T>()) {
  detail::check_rate_input<T>(angles, &w, "euler_rates_from_angular_velocity_status", "the angular velocity");
  return detail::rates_status<T>(seq, angles, w, frame, tol);
}

/// Euler accelerations from an angular acceleration: Θ̈ = E⁻¹ (α − Ė Θ̇) (rad/s²), α expressed
/// in `frame` (the derivative of w in that frame's coordinates).
/// @throws singular_configuration near gimbal lock (as euler_rates_from_angular_velocity);
///   non_finite_input for NaN/Inf.
template <typename T>
Eigen::Matrix<T, 3, 1> euler_accelerations_from_angular_acceleration(
    const EulerSequence& seq, const Eigen::Matrix<T, 3, 1>& angles, const detail::nondeduced_t<Eigen::Matrix<T, 3, 1>>& rates,
    const detail::nondeduced_t<Eigen::Matrix<T, 3, 1>>& alpha, VelocityFrame frame, detail::real_t<T> tol = euler_rate_lock_tolerance<T>()) {
  const char* who = "euler_accelerations_from_angular_acceleration";
  detail::check_rate_input<T>(angles, &rates, who, "the Euler rates");
  detail::require_finite_vector(alpha, who, "the angular acceleration");
  const Eigen::Matrix<T, 3, 1> rhs = alpha - detail::rate_matrix_derivative<T>(seq, angles, rates, frame) * rates;
  const EulerRateResult<T> r = detail::rates_status<T>(seq, angles, rhs, frame, tol);
  if (!r.ok) detail::throw_singular<T>(seq, angles, r, who, frame);
  return r.value;
}

/// Status variant of euler_accelerations_from_angular_acceleration (never throws for the
/// singularity). @throws non_finite_input for NaN/Inf.
template <typename T>
EulerRateResult<T> euler_accelerations_from_angular_acceleration_status(
    const EulerSequence& seq, const Eigen::Matrix<T, 3, 1>& angles, const detail::nondeduced_t<Eigen::Matrix<T, 3, 1>>& rates,
    const detail::nondeduced_t<Eigen::Matrix<T, 3, 1>>& alpha, VelocityFrame frame, detail::real_t<T> tol = euler_rate_lock_tolerance<T>()) {
  const char* who = "euler_accelerations_from_angular_acceleration_status";
  detail::check_rate_input<T>(angles, &rates, who, "the Euler rates");
  detail::require_finite_vector(alpha, who, "the angular acceleration");
  const Eigen::Matrix<T, 3, 1> rhs = alpha - detail::rate_matrix_derivative<T>(seq, angles, rates, frame) * rates;
  return detail::rates_status<T>(seq, angles, rhs, frame, tol);
}

}  // namespace rotkit
