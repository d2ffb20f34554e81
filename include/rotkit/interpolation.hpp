// rotkit — interpolation of rotations: slerp (also at many times in one call), nlerp, squad
// (Shoemake's spherical cubic) and the principal fractional power q^t.
//
// Conventions: docs/CONVENTIONS.md §4 (Hamilton unit quaternions q_AB, q and −q the same
// rotation, canonical sign w >= 0) and §5 (rotation vectors r = θ n with θ in [0, π], Exp/Log
// of SO(3)). Every function here is built on the core's one exp/log of rotation vectors
// (UnitQuaternion::from_rotation_vector / to_rotation_vector) and the core's slerp kernel.
//
// All interpolants take the shorter arc: a key quaternion is used with the sign that puts it
// in the same hemisphere as its neighbour, so the result as a rotation does not depend on the
// signs of the inputs (the returned coefficients may be −q of what another sign choice gives).
// Interpolation parameters t are dimensionless (t = 0 at the first key, 1 at the second).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "detail/checks.hpp"
#include "errors.hpp"
#include "quaternion.hpp"

namespace rotkit {

namespace detail {
/// The parameter at index i of a many-times call: finite, or non_finite_input naming it.
template <typename T>
void require_finite_parameter(const T& t, std::size_t i, const char* who, const char* what) {
  if (!is_finite(t))
    throw non_finite_input(who, std::string(what) + "[" + std::to_string(i) + "] is NaN or Inf (" + fmt(t) +
                                    "); every parameter must be finite");
}
/// The rotation vector from q0 to the nearer sign of q1, Log(q0* ⊗ q1), |r| in [0, π].
template <typename T>
Eigen::Matrix<T, 3, 1> log_between(const UnitQuaternion<T>& q0, const UnitQuaternion<T>& q1) {
  return (q0.inverse() * q1).to_rotation_vector();
}
}  // namespace detail

/// Spherical linear interpolation along the shorter arc, q0 ⊗ (q0* ⊗ q1)^t: the geodesic of
/// SO(3) at constant angular rate, t = 0 giving q0 and t = 1 giving q1 (as rotations); t
/// outside [0, 1] extrapolates along the same great circle. The same function as
/// UnitQuaternion::slerp (one kernel), offered here beside the other interpolants.
/// @throws non_finite_input for non-finite t; invalid_input (non_finite_input if it overflows)
///   when t times the angle between q0 and q1 is too long to reduce modulo 2π (beyond
///   rotation_vector_length_limit, ~9e21 rad).
template <typename T>
UnitQuaternion<T> slerp(const UnitQuaternion<T>& q0, const UnitQuaternion<T>& q1, const T& t) {
  const char* who = "slerp";
  detail::require_finite(t, who, "t");
  detail::require_rotation_vector(Eigen::Matrix<T, 3, 1>(detail::log_between(q0, q1) * t), who,
                                  "t times the rotation vector from q0 to q1");
  return UnitQuaternion<T>::slerp(q0, q1, t);
}

/// Geodesic interpolation at many parameters in one call: out[i] = slerp(q0, q1, ts[i]),
/// bit for bit the value of the single-parameter slerp (the same kernel). Every parameter is
/// checked before any work is done, so a bad one leaves no half-computed result.
/// @throws non_finite_input naming the first non-finite ts[i]; invalid_input (non_finite_input
///   if it overflows) when ts[i] times the angle between q0 and q1 is too long to reduce modulo
///   2π (beyond rotation_vector_length_limit, ~9e21 rad).
template <typename T>
std::vector<UnitQuaternion<T>> slerp(const UnitQuaternion<T>& q0, const UnitQuaternion<T>& q1,
                                     const std::vector<T>& ts) {
  const char* who = "slerp";
  const Eigen::Matrix<T, 3, 1> r = detail::log_between(q0, q1);
  for (std::size_t i = 0; i < ts.size(); ++i) {
    detail::require_finite_parameter(ts[i], i, who, "ts");
    detail::require_rotation_vector(Eigen::Matrix<T, 3, 1>(r * ts[i]), who,
                                    "ts[i] times the rotation vector from q0 to q1");
  }
  std::vector<UnitQuaternion<T>> out;
  out.reserve(ts.size());
  for (const T& t : ts) out.push_back(UnitQuaternion<T>::slerp(q0, q1, t));
  return out;
}

/// Normalized linear interpolation along the shorter arc:
///
///     nlerp(q0, q1, t) = ((1 − t) q0 + t s q1) / ‖(1 − t) q0 + t s q1‖,  s = +1 if q0 · q1 >= 0, else −1
///
/// (the sign choice of slerp: same arc, same endpoints). It follows slerp's great circle but
/// not at constant rate; for q0 = identity and q1 a rotation by θ about n it is the rotation
/// about n by 2 atan2(t sin(θ/2), (1 − t) + t cos(θ/2)) — exactly θ t at t = 0, ½, 1, and
/// off by at most ~θ³/250 rad in between (measured: 4e-6 rad at θ = 0.1, 0.016 at π/2, 0.14
/// at π). Cheaper than slerp (no trigonometry); accurate to a few eps. The denominator is
/// never zero: for unit q0, q1 with c = s q0 · q1 in [0, 1], ‖(1 − t) q0 + t s q1‖² =
/// (1 − t)² + t² + 2t(1 − t) c >= ½ for t in [0, 1] and >= 1 outside; for |t| > 1 the sum is
/// formed divided by |t| (no overflow for any finite t; the limit for t -> ±∞ is the rotation
/// of (s q1 − q0)/‖·‖).
/// @throws non_finite_input for non-finite t.
template <typename T>
UnitQuaternion<T> nlerp(const UnitQuaternion<T>& q0, const UnitQuaternion<T>& q1, const T& t) {
  detail::require_finite(t, "nlerp", "t");
  const Eigen::Matrix<T, 4, 1> a = q0.coeffs_wxyz(), b_in = q1.coeffs_wxyz();
  const Eigen::Matrix<T, 4, 1> b = detail::slerp_flips<T>(a, b_in) ? Eigen::Matrix<T, 4, 1>(-b_in) : b_in;
  using std::abs;  // ADL finds ceres::abs for jets (ceres 2.1 has no fabs); std::abs(double) is fabs
  const bool far = detail::value_of(abs(t)) > 1;
  // (1 − t) and t, divided by |t| beyond |t| = 1 (a positive factor: the same direction).
  const T c0 = far ? T((T(1) - t) / abs(t)) : T(T(1) - t);
  const T c1 = far ? T(t / abs(t)) : t;
  const Eigen::Matrix<T, 4, 1> m = a * c0 + b * c1;
  return UnitQuaternion<T>::normalized(Quaternion<T>::from_wxyz(m[0], m[1], m[2], m[3]));
}

/// nlerp at many parameters in one call: out[i] = nlerp(q0, q1, ts[i]).
/// @throws non_finite_input naming the first non-finite ts[i] (before any work is done).
template <typename T>
std::vector<UnitQuaternion<T>> nlerp(const UnitQuaternion<T>& q0, const UnitQuaternion<T>& q1,
                                     const std::vector<T>& ts) {
  for (std::size_t i = 0; i < ts.size(); ++i) detail::require_finite_parameter(ts[i], i, "nlerp", "ts");
  std::vector<UnitQuaternion<T>> out;
  out.reserve(ts.size());
  for (const T& t : ts) out.push_back(nlerp(q0, q1, t));
  return out;
}

/// The principal power q^t: the rotation about q's axis n by t θ, where (n, θ) is the
/// axis–angle of the *canonical* quaternion of q (w >= 0), so θ in [0, π] — the principal
/// root: q^(1/2) is the rotation halfway along the shorter arc from the identity to q, and
/// (q^(1/2))² = q. Equal to Exp(t Log(q)) with Log's |r| <= π (CONVENTIONS §5), and to
/// slerp(identity, q, t).
///
/// At exactly θ = π the two axes ±n give the same rotation; the canonical form decides (w = 0:
/// the first non-zero of x, y, z positive), so Rx(π)^(1/2) = Rx(π/2) whatever the sign of
/// the input quaternion. Hence q^t is continuous in q except across θ = π, where the axis
/// flips: for rotations by just under π about n and about −n (neighbours on SO(3)) q^t are
/// rotations by about tπ about opposite axes, 2tπ apart (π apart for the square root). t may
/// be any finite real (t = −1 is the inverse, integers are repeated products). The same
/// function as UnitQuaternion::pow, bit for bit, under the name the literature uses.
/// @throws non_finite_input for non-finite t, or when t θ overflows; invalid_input when |t| θ
///   is too long to reduce modulo 2π (beyond rotation_vector_length_limit, ~9e21 rad).
template <typename T>
UnitQuaternion<T> principal_power(const UnitQuaternion<T>& q, const T& t) {
  const char* who = "principal_power";
  detail::require_finite(t, who, "the exponent");
  const Eigen::Matrix<T, 3, 1> r = q.to_rotation_vector() * t;
  detail::require_rotation_vector(r, who, "the exponent t times the rotation vector");
  return UnitQuaternion<T>::from_rotation_vector(r);  // what UnitQuaternion::pow computes
}

/// Shoemake's squad control point ("inner quadrangle point") of key q_i between its
/// neighbours q_prev and q_next, for uniformly spaced keys:
///
///     s_i = q_i ⊗ Exp(−(Log(q_i* ⊗ q_next) + Log(q_i* ⊗ q_prev)) / 4)
///
/// with Exp/Log of rotation vectors (|Log| <= π, the shorter arcs, so the signs of the three
/// inputs do not matter). In Shoemake's quaternion-log form this is s_i = q_i exp(−(log(q_i⁻¹
/// q_{i+1}) + log(q_i⁻¹ q_{i−1}))/4), the quaternion log being half the rotation vector. It
/// makes the squad curve's tangent continuous at q_i (Shoemake 1987; Dam, Koch, Lillholm
/// 1998, "Quaternions, interpolation and animation", §6.2.1). For the end keys of an open
/// path use s = q itself (squad_path does).
template <typename T>
UnitQuaternion<T> squad_control_point(const UnitQuaternion<T>& q_prev, const UnitQuaternion<T>& q_i,
                                      const UnitQuaternion<T>& q_next) {
  const Eigen::Matrix<T, 3, 1> r = (detail::log_between(q_i, q_next) + detail::log_between(q_i, q_prev)) * T(-0.25);
  return q_i * UnitQuaternion<T>::from_rotation_vector(r);
}

/// Shoemake's spherical cubic between keys q_i and q_next with control points s_i and s_next
/// (squad_control_point):
///
///     squad(q_i, q_next, s_i, s_next, t) = slerp(slerp(q_i, q_next, t), slerp(s_i, s_next, t), 2t(1 − t))
///
/// t in [0, 1] (dimensionless); squad(…, 0) = q_i and squad(…, 1) = q_next exactly as
/// rotations (the outer weight 2t(1 − t) vanishes there). Every slerp takes its shorter arc.
/// @throws non_finite_input for non-finite t; invalid_input for t outside [0, 1] (squad is an
///   interpolant between its two keys; the cubic weight does not extrapolate meaningfully).
template <typename T>
UnitQuaternion<T> squad(const UnitQuaternion<T>& q_i, const UnitQuaternion<T>& q_next, const UnitQuaternion<T>& s_i,
                        const UnitQuaternion<T>& s_next, const T& t) {
  detail::require_finite(t, "squad", "t");
  if (!(detail::value_of(t) >= 0 && detail::value_of(t) <= 1))
    throw invalid_input("squad", "t = " + detail::fmt(t) + " is outside [0, 1]; squad interpolates between its two "
                                 "keys only (for a whole key sequence use squad_path with u in [0, n − 1])");
  const T t2 = T(2) * t * (T(1) - t);
  return UnitQuaternion<T>::slerp(UnitQuaternion<T>::slerp(q_i, q_next, t), UnitQuaternion<T>::slerp(s_i, s_next, t),
                                  t2);
}

/// The squad path through keys q[0], …, q[n−1] (n >= 2) at uniformly spaced parameters,
/// evaluated at many parameters in one call: u in [0, n − 1] (dimensionless; u = k is key k
/// exactly), segment k = min(floor(u), n − 2), t = u − k, and
///
///     out = squad(q[k], q[k+1], s[k], s[k+1], t),  s[k] = squad_control_point(q[k−1], q[k], q[k+1]),
///     s[0] = q[0], s[n−1] = q[n−1].
///
/// The path passes through every key and its tangent is continuous at the interior keys
/// (C1; not C2 — for continuous angular acceleration and real key times use RotationSpline in
/// rotkit/spline.hpp). With n = 2 it is slerp.
/// @throws invalid_input for fewer than two keys or a parameter outside [0, n − 1];
///   non_finite_input naming the first non-finite us[i] (all checked before any work).
template <typename T>
std::vector<UnitQuaternion<T>> squad_path(const std::vector<UnitQuaternion<T>>& q, const std::vector<T>& us) {
  const char* who = "squad_path";
  const std::size_t n = q.size();
  if (n < 2)
    throw invalid_input(who, "got " + std::to_string(n) + " key rotation(s); a path needs at least two");
  for (std::size_t i = 0; i < us.size(); ++i) {
    detail::require_finite_parameter(us[i], i, who, "us");
    const auto u = detail::value_of(us[i]);
    if (!(u >= 0 && u <= static_cast<double>(n - 1)))
      throw invalid_input(who, "us[" + std::to_string(i) + "] = " + detail::fmt(us[i]) + " is outside [0, " +
                                   std::to_string(n - 1) + "] (the keys are at u = 0, 1, …, n − 1)");
  }
  std::vector<UnitQuaternion<T>> s(n);
  s[0] = q[0];
  s[n - 1] = q[n - 1];
  for (std::size_t k = 1; k + 1 < n; ++k) s[k] = squad_control_point(q[k - 1], q[k], q[k + 1]);
  std::vector<UnitQuaternion<T>> out;
  out.reserve(us.size());
  for (const T& u : us) {
    using std::floor;
    std::size_t k = static_cast<std::size_t>(detail::value_of(floor(u)));
    if (k > n - 2) k = n - 2;
    const T t = u - T(static_cast<double>(k));
    const T w = T(2) * t * (T(1) - t);
    out.push_back(UnitQuaternion<T>::slerp(UnitQuaternion<T>::slerp(q[k], q[k + 1], t),
                                           UnitQuaternion<T>::slerp(s[k], s[k + 1], t), w));
  }
  return out;
}

}  // namespace rotkit
