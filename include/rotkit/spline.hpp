// rotkit — a rotation spline through timed key rotations with continuous angular velocity
// and angular acceleration (C2), the behaviour of scipy's RotationSpline (scipy 1.10).
//
// Conventions: docs/CONVENTIONS.md §3 (angular velocity: Ṙ_AB = R_AB S(w_B), w_B expressed in
// the moving frame B), §4 (unit quaternions q_AB), §5 (rotation vectors, Exp/Log with |Log| <= π,
// the right Jacobian J_r). Times in seconds (any consistent unit: rates are then per that unit),
// angular velocity in rad/s, angular acceleration in rad/s².
//
// The construction (scipy's; Sola-style notation):
//
//   keys q_k at times t_0 < t_1 < … < t_{n−1}, n >= 2; segment k is [t_k, t_{k+1}], h_k = t_{k+1} − t_k,
//   r_k = Log(q_k* ⊗ q_{k+1}) (the shorter arc, |r_k| <= π).
//   On segment k:  q(t) = q_k ⊗ Exp(θ_k(τ)), τ = t − t_k, with θ_k a cubic in τ:
//       θ_k(0) = 0, θ_k(h_k) = r_k, θ̇_k(0) = ω_k, θ̇_k(h_k) = J_r(r_k)⁻¹ ω_{k+1},
//   where ω_k is the body angular velocity w_B at key k. Hence q(t_k) = q_k exactly (up to the
//   rounding of Exp/compose) and w_B is continuous at every key by construction (J_r(θ) θ̇ is
//   w_B, and θ̇(0) = ω_k since J_r(0) = I).
//   End conditions: ω_0 = r_0/h_0, ω_{n−1} = r_{n−2}/h_{n−2} (not the "natural" spline).
//   The interior ω_1 … ω_{n−2} make α_B continuous at the interior keys: with
//   α_B = J_r(θ) θ̈ + N(θ, θ̇) (detail/rotation_spline.hpp) the condition at key i is
//
//       (2/h_{i−1}) J_r(r_{i−1}) ω_{i−1} + 4 (1/h_{i−1} + 1/h_i) ω_i + (2/h_i) J_r(r_i)⁻¹ ω_{i+1}
//         = 6 r_{i−1}/h_{i−1}² + 6 r_i/h_i² − N(r_{i−1}, J_r(r_{i−1})⁻¹ ω_i),
//
//   block tridiagonal in the ω_i (3×3 blocks, block diagonally dominant: ‖J_r‖ <= 1 and
//   ‖J_r⁻¹‖ <= π/2 for |r| <= π, so block elimination without pivoting is stable). N makes it
//   nonlinear; it is solved by the fixed-point iteration "solve with N from the previous ω",
//   started from ω_i = r_{i−1}/h_{i−1}, as scipy does.
//
// Stopping rule (differs from scipy's): the iteration stops when every component of the change
// of every ω_i is at most `tolerance` · Ω, Ω = the largest |component| of all the ω (a
// unit-free rule: rescaling time changes nothing); default tolerance 64 eps (1.4e-14 for
// double), at most max_iterations (default 100) iterations. scipy stops when the change is below
// 1e-9 (1 + |ω|) or after 10 iterations, whichever comes first, silently; so its rates are
// converged only to ~1e-9 relative and rotkit's (converged to rounding) differ from scipy's by
// up to that much (tests/unit/test_spline.cpp measures both this and the agreement with a scipy
// run to full convergence). Non-convergence is reported (an exception), never returned.
// Outside [t_0, t_{n−1}] the first and last segments' cubics are extrapolated (as scipy's).
// A key-to-key rotation of exactly π has two shortest arcs; the canonical rotation vector is
// taken (CONVENTIONS §5), and scipy may take the other one: such a spline is not unique.
// Accuracy: the coefficients of J_r, J_r⁻¹ and N come from series below 1 rad (see
// detail/rotation_spline.hpp), so rates and accelerations are accurate to a few eps relative;
// against scipy 1.10 run to convergence the worst disagreement measured is 2.4e-15 rad in the
// rotation, 1.7e-15 (rates) and 1.0e-14 (accelerations) relative to the case's scale; with
// RotationSplineOptions::scipy_stopping_rule, against scipy as shipped, 4.5e-15 rad, 1.6e-15
// and 1.4e-15 (tests/unit/test_spline.cpp prints these).
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "detail/checks.hpp"
#include "detail/rotation_spline.hpp"
#include "errors.hpp"
#include "quaternion.hpp"

namespace rotkit {

/// Options of RotationSpline's solve for the key angular velocities (see spline.hpp's file
/// comment for the stopping rule).
template <typename T>
struct RotationSplineOptions {
  /// Largest change of an ω component, relative to the largest ω component, that ends the
  /// iteration. Default 64 eps.
  detail::real_t<T> tolerance = 64 * detail::eps<T>();
  /// Iteration cap; reaching it without meeting the tolerance throws.
  int max_iterations = 100;
  /// (Advanced) Use scipy 1.10's stopping rule instead: |Δω| < 1e-9 (1 + |ω|) for every
  /// component, at most 10 iterations, and no error when the cap is reached (tolerance and
  /// max_iterations are then ignored). For comparisons with scipy as shipped only (measured
  /// agreement 4.5e-15 rad): the key rates are then converged to ~1e-9, not to rounding.
  bool scipy_stopping_rule = false;
};

/// The rule for the key times of an interpolation between keys (RotationSpline, and the Python
/// Slerp and RotationSpline, which check them when built, before any evaluation): every
/// times[k] (seconds) finite and each after the one before (strictly increasing). Checks the
/// finiteness of all n times first, so that a NaN is named as such wherever it is.
/// @param who the name the message starts with (the caller's function or class).
/// @throws non_finite_input naming the first NaN or Inf times[k] and its value;
///   invalid_input naming the first pair times[k + 1] <= times[k] and both values.
template <typename T>
void check_key_times(const T* times, std::size_t n, const char* who) {
  for (std::size_t k = 0; k < n; ++k)
    if (!detail::is_finite(times[k]))
      throw non_finite_input(who, "times[" + std::to_string(k) + "] is NaN or Inf (" + detail::fmt(times[k]) +
                                      "); key times must be finite");
  for (std::size_t k = 0; k + 1 < n; ++k)
    if (!(detail::value_of(times[k + 1]) > detail::value_of(times[k])))
      throw invalid_input(who, "times are not strictly increasing: times[" + std::to_string(k + 1) + "] = " +
                                   detail::fmt(times[k + 1]) + " <= times[" + std::to_string(k) + "] = " +
                                   detail::fmt(times[k]) + "; sort the keys and drop duplicates");
}

/// A C2 rotation spline q_AB(t) through key rotations at key times (scipy's RotationSpline,
/// file comment above). Evaluates q_AB(t), the body angular velocity w_B(t) (rad/s) and the
/// body angular acceleration α_B(t) = d/dt w_B (rad/s²; equal to R_BA α_A), at one time or at
/// many times in one call.
template <typename T>
class RotationSpline {
 public:
  using Scalar = T;
  using Vector3 = Eigen::Matrix<T, 3, 1>;
  using Matrix3 = Eigen::Matrix<T, 3, 3>;

  /// Rotations and rates at many times.
  struct Samples {
    std::vector<UnitQuaternion<T>> q_AB;  ///< q_AB(t_i)
    std::vector<Vector3> w_B;             ///< body angular velocity, rad/s
    std::vector<Vector3> alpha_B;         ///< body angular acceleration, rad/s²
  };

  /// Builds the spline through q_AB_keys[k] at times[k].
  /// @param times strictly increasing finite key times (seconds), at least two.
  /// @param q_AB_keys one key rotation per time (any signs: each segment takes the shorter arc).
  /// @throws invalid_input if the sizes differ, there are fewer than two keys, the times are not
  ///   strictly increasing, a key interval overflows or is so short that the rates overflow, or
  ///   the solve for the key angular velocities does not converge within options.max_iterations
  ///   (the message says by how much, and what to do: more keys, or a higher cap);
  ///   non_finite_input naming the first non-finite time.
  RotationSpline(const std::vector<T>& times, const std::vector<UnitQuaternion<T>>& q_AB_keys,
                 const RotationSplineOptions<T>& options = {})
      : times_(times), keys_(q_AB_keys) {
    const char* who = "RotationSpline";
    const std::size_t n = times.size();
    if (n != q_AB_keys.size())
      throw invalid_input(who, "got " + std::to_string(n) + " times and " + std::to_string(q_AB_keys.size()) +
                                   " rotations; give one key time per key rotation");
    if (n < 2)
      throw invalid_input(who, "got " + std::to_string(n) + " key(s); a spline needs at least two");
    check_key_times(times.data(), n, who);
    if (!(options.max_iterations >= 1))
      throw invalid_input(who, "options.max_iterations = " + std::to_string(options.max_iterations) +
                                   " must be at least 1");
    if (!(options.tolerance > 0))
      throw invalid_input(who, "options.tolerance = " + detail::fmt(options.tolerance) + " must be positive");
    const std::size_t m = n - 1;  // segments
    h_.resize(m);
    std::vector<Vector3> r(m);
    for (std::size_t k = 0; k < m; ++k) {
      h_[k] = times[k + 1] - times[k];  // > 0: check_key_times (an overflow to Inf is refused next)
      if (!detail::is_finite(h_[k]))
        throw invalid_input(who, "the interval from times[" + std::to_string(k) + "] to times[" +
                                     std::to_string(k + 1) + "] overflows to Inf; shift or rescale the times");
      r[k] = (keys_[k].inverse() * keys_[k + 1]).to_rotation_vector();
    }
    // ω at every key: the end conditions, and as the iteration's start (scipy's) the interior
    // ω_i = r_{i−1}/h_{i−1}, the mean rate of the segment that ends at key i.
    std::vector<Vector3> w(n);
    w[0] = r[0] / h_[0];
    for (std::size_t i = 1; i < n; ++i) w[i] = r[i - 1] / h_[i - 1];
    std::vector<detail::SplineCoefficients<T>> cr(m);
    for (std::size_t k = 0; k < m; ++k) cr[k] = detail::spline_coefficients<T>(r[k]);
    if (n > 2) solve_rates(r, cr, w, options, who);
    // Segment cubics in s = τ/h in [0, 1]: θ = ((a s + b) s + c) s.
    seg_.resize(m);
    for (std::size_t k = 0; k < m; ++k) {
      const Vector3 hw0 = w[k] * h_[k];
      const Vector3 hrd = detail::right_jacobian_inverse_times(r[k], w[k + 1], cr[k]) * h_[k];
      seg_[k].a = -T(2) * r[k] + hw0 + hrd;
      seg_[k].b = T(3) * r[k] - T(2) * hw0 - hrd;
      seg_[k].c = hw0;
      if (!detail::all_finite(seg_[k].a) || !detail::all_finite(seg_[k].b) || !detail::all_finite(seg_[k].c))
        throw invalid_input(who, "the angular velocities at the keys overflow (key interval " + std::to_string(k) +
                                     " is " + detail::fmt(h_[k]) + " long); rescale the times");
    }
    w_keys_ = std::move(w);
  }

  /// q_AB(t) for any finite t (outside [t_0, t_{n−1}] the end cubics are extrapolated).
  /// @throws non_finite_input for non-finite t; invalid_input for a t so far outside the key
  ///   times that the extrapolated cubic overflows or its rotation vector is too long to
  ///   reduce modulo 2π (the same for every function below).
  UnitQuaternion<T> rotation(const T& t) const {
    const char* who = "RotationSpline::rotation";
    detail::require_finite(t, who, "t");
    const Local l = local(t, who);
    return rotation_at(l, who);
  }
  /// w_B(t) in rad/s: Ṙ_AB = R_AB S(w_B). @throws as rotation.
  Vector3 angular_velocity(const T& t) const {
    const char* who = "RotationSpline::angular_velocity";
    detail::require_finite(t, who, "t");
    return rate_at(local(t, who), who);
  }
  /// α_B(t) = d/dt w_B(t) in rad/s². @throws as rotation.
  Vector3 angular_acceleration(const T& t) const {
    const char* who = "RotationSpline::angular_acceleration";
    detail::require_finite(t, who, "t");
    return acceleration_at(local(t, who), who);
  }

  /// Rotations, angular velocities and accelerations at many times in one call (each equal to
  /// the single-time function). @throws non_finite_input naming the first non-finite ts[i]
  ///   (checked before any work); invalid_input as rotation.
  Samples evaluate(const std::vector<T>& ts) const {
    const char* who = "RotationSpline::evaluate";
    require_times(ts, who);
    Samples s;
    s.q_AB.reserve(ts.size());
    s.w_B.reserve(ts.size());
    s.alpha_B.reserve(ts.size());
    for (const T& t : ts) {
      const Local l = local(t, who);
      s.q_AB.push_back(rotation_at(l, who));
      s.w_B.push_back(rate_at(l, who));
      s.alpha_B.push_back(acceleration_at(l, who));
    }
    return s;
  }
  /// q_AB at many times. @throws as evaluate.
  std::vector<UnitQuaternion<T>> rotations(const std::vector<T>& ts) const {
    const char* who = "RotationSpline::rotations";
    require_times(ts, who);
    std::vector<UnitQuaternion<T>> out;
    out.reserve(ts.size());
    for (const T& t : ts) {
      const Local l = local(t, who);
      out.push_back(rotation_at(l, who));
    }
    return out;
  }
  /// w_B (rad/s) at many times. @throws as evaluate.
  std::vector<Vector3> angular_velocities(const std::vector<T>& ts) const {
    const char* who = "RotationSpline::angular_velocities";
    require_times(ts, who);
    std::vector<Vector3> out;
    out.reserve(ts.size());
    for (const T& t : ts) {
      out.push_back(rate_at(local(t, who), who));
    }
    return out;
  }
  /// α_B (rad/s²) at many times. @throws as evaluate.
  std::vector<Vector3> angular_accelerations(const std::vector<T>& ts) const {
    const char* who = "RotationSpline::angular_accelerations";
    require_times(ts, who);
    std::vector<Vector3> out;
    out.reserve(ts.size());
    for (const T& t : ts) {
      out.push_back(acceleration_at(local(t, who), who));
    }
    return out;
  }

  /// The key times and key rotations, as given.
  const std::vector<T>& times() const { return times_; }
  const std::vector<UnitQuaternion<T>>& keys() const { return keys_; }
  /// The body angular velocity ω_k at each key (rad/s), as solved.
  const std::vector<Vector3>& key_angular_velocities() const { return w_keys_; }
  /// Segment k's cubic exactly as the spline evaluates it: θ_k(τ) = ((a s + b) s + c) s, with
  /// s = τ/h, τ = t − t_k and h = t_{k+1} − t_k (θ a rotation vector in rad, q(t) = q_k ⊗ Exp(θ_k)).
  /// In powers of τ (scipy's PPoly coefficients c[0], c[1], c[2], with c[3] = 0):
  /// θ_k(τ) = (a/h³) τ³ + (b/h²) τ² + (c/h) τ.
  struct SegmentCubic {
    Vector3 a, b, c;
    T h;
  };
  /// The cubic of segment k, 0 <= k < n − 1. @throws invalid_input for k out of range.
  SegmentCubic segment_cubic(std::size_t k) const {
    if (k >= seg_.size())
      throw invalid_input("RotationSpline::segment_cubic", "segment " + std::to_string(k) + " does not exist; the " +
                                                               std::to_string(seg_.size()) + " segments are 0 to " +
                                                               std::to_string(seg_.size() - 1));
    return {seg_[k].a, seg_[k].b, seg_[k].c, h_[k]};
  }
  /// Every segment's cubic in powers of τ = t − t_k (scipy's PPoly coefficients): n − 1
  /// segments (n = times().size()) in the layout (4, n − 1, 3), row-major, where
  /// out[(p (n − 1) + k) 3 + j] is the coefficient of τ^(3−p) in component j of θ_k:
  /// a/h³, b/h², c/h and 0 (θ_k(0) = 0), from segment_cubic(k), each one division rounded
  /// once (h³ formed as (h·h)·h). So θ_k(τ) = c0 τ³ + c1 τ² + c2 τ (rad; τ in the key times'
  /// unit) and q(t) = q_k ⊗ Exp(θ_k(τ)): the spline's own cubic, to rounding (rotation()
  /// evaluates it as ((a s + b) s + c) s with s = τ/h, which rounds differently); c2 is the
  /// key's angular velocity ω_k (θ̇_k(0), key_angular_velocities()) to rounding.
  std::vector<T> power_coefficients() const {
    const std::size_t m = seg_.size();
    std::vector<T> out(12 * m);
    for (std::size_t k = 0; k < m; ++k) {
      const Segment& g = seg_[k];
      const T& h = h_[k];
      for (int j = 0; j < 3; ++j) {
        const auto col = static_cast<std::size_t>(j);
        out[(0 * m + k) * 3 + col] = g.a[j] / (h * h * h);
        out[(1 * m + k) * 3 + col] = g.b[j] / (h * h);
        out[(2 * m + k) * 3 + col] = g.c[j] / h;
        out[(3 * m + k) * 3 + col] = T(0);
      }
    }
    return out;
  }
  /// Iterations the solve took (0 for two keys: no interior key, nothing to solve).
  int iterations() const { return iterations_; }
  /// The last relative change of the solve (<= the tolerance; 0 for two keys).
  detail::real_t<T> last_relative_change() const { return last_change_; }

 private:
  struct Segment {
    Vector3 a, b, c;
  };
  struct Local {
    std::size_t k;
    T t;
    Vector3 theta, theta_dot, theta_ddot;
    detail::SplineCoefficients<T> c;
  };

  static void require_times(const std::vector<T>& ts, const char* who) {
    for (std::size_t i = 0; i < ts.size(); ++i)
      if (!detail::is_finite(ts[i]))
        throw non_finite_input(who, "ts[" + std::to_string(i) + "] is NaN or Inf (" + detail::fmt(ts[i]) +
                                        "); every time must be finite");
  }

  /// Segment k with t_k <= t < t_{k+1} (the last segment from t_{n−2} on, the first before
  /// t_1: scipy's choice, also at the keys), and θ, θ̇, θ̈ there.
  Local local(const T& t, const char* who) const {
    const std::size_t m = h_.size();
    std::size_t k = static_cast<std::size_t>(std::upper_bound(times_.begin(), times_.end(), t,
                                                              [](const T& a, const T& b) {
                                                                return detail::value_of(a) < detail::value_of(b);
                                                              }) -
                                             times_.begin());
    k = k == 0 ? 0 : k - 1;
    if (k > m - 1) k = m - 1;
    const Segment& g = seg_[k];
    const T h = h_[k];
    const T s = (t - times_[k]) / h;
    Local l;
    l.k = k;
    l.theta = ((g.a * s + g.b) * s + g.c) * s;
    l.theta_dot = ((g.a * (T(3) * s) + g.b * T(2)) * s + g.c) / h;
    l.theta_ddot = (g.a * (T(6) * s) + g.b * T(2)) / (h * h);
    l.t = t;
    const T u = l.theta.squaredNorm();
    if (!detail::is_finite(u) || !detail::all_finite(l.theta_dot) || !detail::all_finite(l.theta_ddot))
      throw_overflow(t, who);
    l.c = detail::spline_coefficients<T>(l.theta);
    return l;
  }

  ROTKIT_COLD void throw_overflow(const T& t, const char* who) const {
    throw invalid_input(who, "t = " + detail::fmt(t) + " is so far outside the key times [" +
                                 detail::fmt(times_.front()) + ", " + detail::fmt(times_.back()) +
                                 "] that the extrapolated cubic overflows; evaluate the spline within (or near) "
                                 "its key times");
  }
  Vector3 rate_at(const Local& l, const char* who) const {
    const Vector3 w = detail::right_jacobian_times(l.theta, l.theta_dot, l.c);
    if (!detail::all_finite(w)) throw_overflow(l.t, who);
    return w;
  }
  Vector3 acceleration_at(const Local& l, const char* who) const {
    const Vector3 a = detail::right_jacobian_times(l.theta, l.theta_ddot, l.c) +
                      detail::angular_acceleration_quadratic_term(l.theta, l.theta_dot, l.c);
    if (!detail::all_finite(a)) throw_overflow(l.t, who);
    return a;
  }

  UnitQuaternion<T> rotation_at(const Local& l, const char* who) const {
    detail::require_rotation_vector(l.theta, who, "the extrapolated rotation vector at t");
    return keys_[l.k] * UnitQuaternion<T>::from_rotation_vector(l.theta);
  }

  /// The interior key rates ω_1 … ω_{n−2} (w[0] and w[n−1] are the end conditions).
  void solve_rates(const std::vector<Vector3>& r, const std::vector<detail::SplineCoefficients<T>>& cr,
                   std::vector<Vector3>& w, const RotationSplineOptions<T>& options, const char* who) {
    const std::size_t n = w.size(), q = n - 2;  // q unknown blocks, key i = j + 1
    std::vector<Matrix3> L(q), U(q);           // sub- and super-diagonal blocks of row j
    std::vector<T> d(q);
    std::vector<Vector3> b0(q);
    for (std::size_t j = 0; j < q; ++j) {
      const std::size_t i = j + 1;
      d[j] = T(4) * (T(1) / h_[i - 1] + T(1) / h_[i]);
      L[j] = detail::right_jacobian_matrix(r[i - 1], cr[i - 1]) * (T(2) / h_[i - 1]);
      U[j] = detail::right_jacobian_inverse_matrix(r[i], cr[i]) * (T(2) / h_[i]);
      b0[j] = r[i - 1] * (T(6) / (h_[i - 1] * h_[i - 1])) + r[i] * (T(6) / (h_[i] * h_[i]));
    }
    b0[0] -= L[0] * w[0];
    b0[q - 1] -= U[q - 1] * w[n - 1];
    // Block elimination, factored once: D'_j = D_j − L_j C_{j−1}, C_j = D'_j⁻¹ U_j.
    std::vector<Eigen::PartialPivLU<Matrix3>> Dp(q);
    std::vector<Matrix3> C(q);
    for (std::size_t j = 0; j < q; ++j) {
      Matrix3 Dj = Matrix3::Identity() * d[j];
      if (j > 0) Dj -= L[j] * C[j - 1];
      Dp[j].compute(Dj);
      C[j] = Dp[j].solve(U[j]);
    }
    std::vector<Vector3> y(q), x(q);
    const int cap = options.scipy_stopping_rule ? 10 : options.max_iterations;
    for (int it = 1; it <= cap; ++it) {
      for (std::size_t j = 0; j < q; ++j) {
        const std::size_t i = j + 1;
        const Vector3 rdot = detail::right_jacobian_inverse_times(r[i - 1], w[i], cr[i - 1]);
        Vector3 bj = b0[j] - detail::angular_acceleration_quadratic_term(r[i - 1], rdot, cr[i - 1]);
        if (j > 0) bj -= L[j] * y[j - 1];
        y[j] = Dp[j].solve(bj);
      }
      x[q - 1] = y[q - 1];
      for (std::size_t j = q - 1; j-- > 0;) x[j] = y[j] - C[j] * x[j + 1];
      detail::real_t<T> change = 0, scale = 0;
      bool scipy_done = true;
      for (std::size_t j = 0; j < q; ++j)
        for (int c = 0; c < 3; ++c) {
          using std::fabs;
          const auto v = detail::value_of(x[j][c]);
          const auto dv = static_cast<detail::real_t<T>>(fabs(v - detail::value_of(w[j + 1][c])));
          change = std::max(change, dv);
          scale = std::max(scale, static_cast<detail::real_t<T>>(fabs(v)));
          scipy_done = scipy_done && dv < detail::real_t<T>(1e-9) * (1 + fabs(v));
        }
      for (int c = 0; c < 3; ++c) {
        using std::fabs;
        scale = std::max(scale, static_cast<detail::real_t<T>>(fabs(detail::value_of(w[0][c]))));
        scale = std::max(scale, static_cast<detail::real_t<T>>(fabs(detail::value_of(w[n - 1][c]))));
      }
      bool finite = true;
      for (std::size_t j = 0; j < q; ++j) {
        finite = finite && detail::all_finite(x[j]);
        w[j + 1] = x[j];
      }
      if (!finite)
        throw invalid_input(who, "the solve for the key angular velocities overflowed (iteration " +
                                     std::to_string(it) + "); the key times are too close for their rotations, or "
                                                          "too extreme in scale: rescale the times");
      last_change_ = scale > 0 ? change / scale : change;
      iterations_ = it;
      if (options.scipy_stopping_rule ? scipy_done || it == cap : change <= options.tolerance * scale) return;
    }
    throw invalid_input(who, "the solve for the key angular velocities did not converge in " +
                                 std::to_string(options.max_iterations) + " iterations: the last relative change " +
                                 detail::shortest(last_change_) + " exceeds the tolerance " +
                                 detail::shortest(options.tolerance) +
                                 ". The key rotations turn too far for their key intervals (the iteration "
                                 "diverges for large rotations between keys): insert keys between the large "
                                 "rotations, or raise options.max_iterations");
  }

  std::vector<T> times_;
  std::vector<UnitQuaternion<T>> keys_;
  std::vector<T> h_;
  std::vector<Segment> seg_;
  std::vector<Vector3> w_keys_;
  int iterations_ = 0;
  detail::real_t<T> last_change_ = 0;
};

using RotationSplined = RotationSpline<double>;

}  // namespace rotkit
