// rotkit internals: the SO(3) maps RotationSpline needs between a rotation vector's time
// derivatives and the body angular velocity and acceleration (not part of the API).
//
// For R(t) = R0 Exp(θ(t)) (CONVENTIONS §5, Exp of a rotation vector θ with |θ| = x):
//
//     w_B = J_r(θ) θ̇,            J_r(θ) = I − k1(x) S(θ) + k2(x) S(θ)²                  (1)
//     α_B = ẇ_B = J_r(θ) θ̈ + N(θ, θ̇),
//     N = (θ·θ̇) (d1(x) θ×θ̇ + d2(x) θ×(θ×θ̇)) + k2(x) θ̇×(θ×θ̇)                            (2)
//     θ̇ = J_r(θ)⁻¹ w_B,           J_r(θ)⁻¹ = I + ½ S(θ) + kinv(x) S(θ)²                    (3)
//
// with S = hat (CONVENTIONS §3) and
//
//     k1 = (1 − cos x)/x²,  k2 = (x − sin x)/x³,  kinv = (1 − (x/2) cot(x/2))/x²,
//     d1 = −k1'(x)/x = (2 − 2cos x − x sin x)/x⁴,  d2 = k2'(x)/x = (3 sin x − x cos x − 2x)/x⁵.
//
// (1) is the right Jacobian of SO(3) (Exp(θ + δ) ≈ Exp(θ) Exp(J_r(θ) δ), CONVENTIONS §5) and
// (3) its inverse: k1, k2, kinv are the a, b, c of so3.hpp's kernel (so3_coefficients: series
// below x = 1, closed forms above, each to a few eps relative), so the spline and the Lie
// tools share one source for them. (2) is the time derivative of (1), written out:
// d/dt k(x) = k'(x) (θ·θ̇)/x; only the spline needs d1 and d2. Their closed forms cancel
// catastrophically for small x (d2's numerator is ~x⁵/60 made of terms of size 3x), so below
// x = 1 they come from their Taylor series in u = x², summed to below eps relative (the terms
// fall at least 12-fold each step at x < 1), with exact rational coefficients formed by
// recurrence in T (no decimal tables). Scalar-generic (jets included: the branch is taken on
// the value of u, and the series is smooth in u, so derivatives stay finite at θ = 0).
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "kernels/so3.hpp"
#include "numeric.hpp"

namespace rotkit::detail {

template <typename T>
struct SplineCoefficients {
  T k1, k2, d1, d2, kinv;
};

/// The five coefficients of (1)–(3) at the rotation vector θ (radians).
template <typename T>
SplineCoefficients<T> spline_coefficients(const Eigen::Matrix<T, 3, 1>& theta) {
  const So3Coefficients<T> j = so3_coefficients<T>(theta);
  SplineCoefficients<T> c;
  c.k1 = j.a;
  c.k2 = j.b;
  c.kinv = j.c;
  const T u = sum_of_squares(theta);
  if (value_of(u) < 1) {
    // d1 = Σ_{m>=2} (−1)^m (2m−2) u^{m−2}/(2m)!, d2 = Σ_{m>=2} (−1)^m (2−2m) u^{m−2}/(2m+1)!,
    // n = m − 2 = 0..11: the last terms are below 1/27! ≈ 1e-28, far below eps relative to
    // d1 = 1/12, d2 = −1/60.
    T f = T(1) / T(24);  // (−1)^m/(2m)! at m = 2, then its successors
    T up = T(1);         // u^n
    c.d1 = T(0);
    c.d2 = T(0);
    for (int n = 0; n < 12; ++n) {
      const int m = n + 2;
      c.d1 += f * T(2 * m - 2) * up;
      c.d2 += f / T(2 * m + 1) * T(2 - 2 * m) * up;
      f = -f / (T(2 * m + 1) * T(2 * m + 2));  // (−1)^(m+1)/(2m+2)!
      up *= u;
    }
  } else {
    using std::cos;
    using std::sin;
    using std::sqrt;
    const T x = sqrt(u);
    const T s = sin(x), co = cos(x);
    c.d1 = (T(2) - T(2) * co - x * s) / (u * u);
    c.d2 = (T(3) * s - x * co - T(2) * x) / (u * u * x);
  }
  return c;
}

/// w = J_r(θ) v (right Jacobian applied to v): v − k1 θ×v + k2 θ×(θ×v).
template <typename T>
Eigen::Matrix<T, 3, 1> right_jacobian_times(const Eigen::Matrix<T, 3, 1>& theta, const Eigen::Matrix<T, 3, 1>& v,
                                            const SplineCoefficients<T>& c) {
  const Eigen::Matrix<T, 3, 1> cp = theta.cross(v);
  return v - cp * c.k1 + theta.cross(cp) * c.k2;
}

/// v = J_r(θ)⁻¹ w: w + ½ θ×w + kinv θ×(θ×w).
template <typename T>
Eigen::Matrix<T, 3, 1> right_jacobian_inverse_times(const Eigen::Matrix<T, 3, 1>& theta,
                                                    const Eigen::Matrix<T, 3, 1>& w, const SplineCoefficients<T>& c) {
  const Eigen::Matrix<T, 3, 1> cp = theta.cross(w);
  return w + cp * T(0.5) + theta.cross(cp) * c.kinv;
}

/// The matrices of the two maps (for the spline's linear system), I + α S + β S² as so3.hpp's.
template <typename T>
Eigen::Matrix<T, 3, 3> right_jacobian_matrix(const Eigen::Matrix<T, 3, 1>& theta, const SplineCoefficients<T>& c) {
  return so3_i_plus<T>(theta, T(-c.k1), c.k2);
}
template <typename T>
Eigen::Matrix<T, 3, 3> right_jacobian_inverse_matrix(const Eigen::Matrix<T, 3, 1>& theta,
                                                     const SplineCoefficients<T>& c) {
  return so3_i_plus<T>(theta, T(0.5), c.kinv);
}

/// N(θ, θ̇) of (2): the part of α_B quadratic in θ̇.
template <typename T>
Eigen::Matrix<T, 3, 1> angular_acceleration_quadratic_term(const Eigen::Matrix<T, 3, 1>& theta,
                                                           const Eigen::Matrix<T, 3, 1>& theta_dot,
                                                           const SplineCoefficients<T>& c) {
  const T dp = theta.dot(theta_dot);
  const Eigen::Matrix<T, 3, 1> cp = theta.cross(theta_dot);
  return (cp * c.d1 + theta.cross(cp) * c.d2) * dp + theta_dot.cross(cp) * c.k2;
}

}  // namespace rotkit::detail
