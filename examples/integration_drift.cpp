// Integrating orientation under a time-varying angular velocity (kinematics.hpp):
// 10^6 steps of RKMK4 (4th-order Runge–Kutta–Munthe-Kaas, exact exponential update) stay on
// SO(3) to machine precision and track the exact solution, while naive Euler-forward on the
// matrix, R ← R + R S(ω) dt, leaves SO(3) at first order.
//
// Reference motion: R(t) = Rz(a(t)) Ry(b(t)), a = 0.8 t + 0.5 sin 0.7t, b = 0.9 sin 1.3t, whose
// body angular velocity is ω_B = Ry(b)ᵀ ẑ ȧ + ŷ ḃ = (−sin b · ȧ, ḃ, cos b · ȧ).
#include <chrono>
#include <cmath>
#include <rotkit/rotkit.hpp>

#include "check.hpp"

using example::check;
using rotkit::RotationMatrixd;
using rotkit::UnitQuaterniond;
using Eigen::Matrix3d;
using Eigen::Vector3d;

double a_of(double t) { return 0.8 * t + 0.5 * std::sin(0.7 * t); }
double b_of(double t) { return 0.9 * std::sin(1.3 * t); }
RotationMatrixd exact(double t) { return RotationMatrixd::Rz(a_of(t)) * RotationMatrixd::Ry(b_of(t)); }
Vector3d w_B(double t) {
  const double ad = 0.8 + 0.35 * std::cos(0.7 * t), b = b_of(t), bd = 1.17 * std::cos(1.3 * t);
  return Vector3d(-std::sin(b) * ad, bd, std::cos(b) * ad);
}

int main() {
  const long N = 1000000;
  const double h = 1e-3, T = N * h;
  std::printf("integrating Ṙ = R S(ω_B(t)) over %.0f s in %ld steps of %.0e s\n", T, N, h);

  const auto t0 = std::chrono::steady_clock::now();
  const RotationMatrixd R = rotkit::integrate_body(exact(0), w_B, 0.0, T, N);
  const auto t1 = std::chrono::steady_clock::now();
  const UnitQuaterniond q = rotkit::integrate_body(UnitQuaterniond::from_rotation_matrix(exact(0)), w_B, 0.0, T, N);
  const auto t2 = std::chrono::steady_clock::now();

  const double defect_R = RotationMatrixd::measure(R.matrix()).orthonormality;
  const double defect_q = std::fabs(q.quaternion().norm() - 1);
  const double err_R = R.angle_to(exact(T)), err_q = q.to_rotation_matrix().angle_to(exact(T));
  example::section("RKMK4 after 10^6 steps");
  std::printf("  matrix:     SO(3) drift max|RᵀR − I| = %.3g, error vs exact = %.3g rad  (%.2f s)\n", defect_R, err_R,
              std::chrono::duration<double>(t1 - t0).count());
  std::printf("  quaternion: unit-norm drift |‖q‖ − 1|  = %.3g, error vs exact = %.3g rad  (%.2f s)\n", defect_q, err_q,
              std::chrono::duration<double>(t2 - t1).count());
  check(defect_R < 1e-15, "the matrix stays on SO(3) to machine precision (max|RᵀR − I| < 1e-15)");
  check(defect_q < 1e-15, "the quaternion stays of unit norm to machine precision");
  check(err_R < 1e-9 && err_q < 1e-9, "both track the exact solution to better than 1e-9 rad after 1000 s");

  example::section("without re-orthonormalization: exact steps multiplied as raw matrices");
  Matrix3d raw = exact(0).matrix();
  for (long n = 0; n < N; ++n) raw = raw * RotationMatrixd::from_rotation_vector(w_B(n * h) * h).matrix();
  const double defect_raw = RotationMatrixd::measure(raw).orthonormality;
  std::printf("  max|RᵀR − I| = %.3g after 10^6 products (rounding accumulates, ~eps √N to eps N)\n", defect_raw);
  check(defect_raw > defect_R, "rounding drift grows when nothing restores orthonormality");

  example::section("naive Euler forward on the matrix, R ← R + R S(ω) dt, |ω| = 1 rad/s");
  Matrix3d fe = Matrix3d::Identity();
  const Matrix3d S = rotkit::hat(Vector3d(0, 0, 1));
  for (long n = 0; n < N; ++n) fe = fe + fe * S * h;
  const double defect_fe = RotationMatrixd::measure(fe).orthonormality;
  const double stretch = (fe * Vector3d::UnitX()).norm();
  std::printf("  max|RᵀR − I| = %.4f, a unit vector now has length %.4f\n", defect_fe, stretch);
  // Each step multiplies RᵀR by (1 + (|ω| dt)²) in the plane normal to ω: (1 + 1e-6)^(10^6) = e.
  check(std::fabs(defect_fe - (std::exp(1.0) - 1)) < 1e-5, "Euler forward: max|RᵀR − I| = (1 + (ω dt)²)^N − 1 ≈ e − 1 = 1.718");
  check(std::fabs(stretch - std::exp(0.5)) < 1e-5, "vectors are stretched by √e ≈ 1.65: it is no longer a rotation");
  return example::report();
}
