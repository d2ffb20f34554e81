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
// (1) is the right Jacobian of SO(3) (Exp(θ + δ) ≈ Exp(θ) Exp(J_r(θ) δ), CONVENTIONS §5); (2)
// is the time derivative of (1), written out: d/dt k(x) = k'(x) (θ·θ̇)/x. The closed forms
// cancel catastrophically for small x (d2's numerator is ~x⁵/60 made of terms of size 3x), so
// below x = 1 every coefficient comes from its Taylor series in u = x², summed to below eps
// relative (the terms fall at least 12-fold each step at x < 1): every coefficient is then
// accurate to a few eps at every x in [0, π], and the spline's rates to a few eps relative.
// The series have exact rational coefficients, formed by recurrence in T (no decimal tables).
// Scalar-generic (jets included: the branch is taken on the value of u, and the series is
// smooth in u, so derivatives stay finite at θ = 0).
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "numeric.hpp"

namespace rotkit::detail {

template <typename T>
struct SplineCoefficients {
  T k1, k2, d1, d2, kinv;
};

/// The five coefficients of (1)–(3) at u = |θ|² (radians²).
template <typename T>
SplineCoefficients<T> spline_coefficients(const T& u) {
  SplineCoefficients<T> c;
  if (value_of(u) < 1) {
    // k1 = Σ (−1)^n u^n/(2n+2)!, k2 = Σ (−1)^n u^n/(2n+3)!, n = 0..11: the last term is below
    // 1/25! ≈ 6e-26, far below eps relative to k1 = ½, k2 = 1/6.
    // d1 = Σ_{m>=2} (−1)^m (2m−2) u^{m−2}/(2m)!, d2 = Σ_{m>=2} (−1)^m (2−2m) u^{m−2}/(2m+1)!.
    T f = T(1) / T(2);  // (−1)^n/(2n+2)!, then its successors
    T up = T(1);        // u^n
    c.k1 = T(0);
    c.k2 = T(0);
    c.d1 = T(0);
    c.d2 = T(0);
    for (int n = 0; n < 12; ++n) {
      // f = (−1)^n/(2n+2)!: k1's term; (−1)^n/(2n+3)! = f/(2n+3): k2's term. With m = n+2:
      // (−1)^m/(2m)! = f/((2n+3)(2n+4)), (−1)^m/(2m+1)! = that/(2n+5).
      const T g = f / T(2 * n + 3);
      const T h = g / T(2 * n + 4);
      const T hh = h / T(2 * n + 5);
      c.k1 += f * up;
      c.k2 += g * up;
      c.d1 += h * T(2 * (n + 2) - 2) * up;
      c.d2 += hh * T(2 - 2 * (n + 2)) * up;
      f = -h;  // (−1)^(n+1)/(2n+4)!
      up *= u;
    }
    // kinv = Σ_{n>=1} |B_2n| u^(n−1)/(2n)! (Bernoulli numbers; radius of convergence x = 2π,
    // terms fall ~40-fold per step at x = 1: 12 terms reach 1e-19 relative).
    static constexpr double bern_num[12] = {1, 1, 1, 1, 5, 691, 7, 3617, 43867, 174611, 854513, 236364091};
    static constexpr double bern_den[12] = {6, 30, 42, 30, 66, 2730, 6, 510, 798, 330, 138, 2730};
    T fact = T(1);
    up = T(1);
    c.kinv = T(0);
    for (int n = 1; n <= 12; ++n) {
      fact *= T(2 * n - 1) * T(2 * n);
      c.kinv += (T(bern_num[n - 1]) / T(bern_den[n - 1])) / fact * up;
      up *= u;
    }
  } else {
    using std::cos;
    using std::sin;
    using std::sqrt;
    using std::tan;
    const T x = sqrt(u);
    const T s = sin(x), co = cos(x);
    c.k1 = (T(1) - co) / u;
    c.k2 = (x - s) / (u * x);
    c.d1 = (T(2) - T(2) * co - x * s) / (u * u);
    c.d2 = (T(3) * s - x * co - T(2) * x) / (u * u * x);
    c.kinv = (T(1) - (x / T(2)) / tan(x / T(2))) / u;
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

/// The matrices of the two maps (for the spline's linear system).
template <typename T>
Eigen::Matrix<T, 3, 3> hat3(const Eigen::Matrix<T, 3, 1>& v) {
  Eigen::Matrix<T, 3, 3> S;
  S << T(0), -v[2], v[1], v[2], T(0), -v[0], -v[1], v[0], T(0);
  return S;
}
template <typename T>
Eigen::Matrix<T, 3, 3> right_jacobian_matrix(const Eigen::Matrix<T, 3, 1>& theta, const SplineCoefficients<T>& c) {
  const Eigen::Matrix<T, 3, 3> S = hat3(theta);
  return Eigen::Matrix<T, 3, 3>::Identity() - S * c.k1 + (S * S) * c.k2;
}
template <typename T>
Eigen::Matrix<T, 3, 3> right_jacobian_inverse_matrix(const Eigen::Matrix<T, 3, 1>& theta,
                                                     const SplineCoefficients<T>& c) {
  const Eigen::Matrix<T, 3, 3> S = hat3(theta);
  return Eigen::Matrix<T, 3, 3>::Identity() + S * T(0.5) + (S * S) * c.kinv;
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
