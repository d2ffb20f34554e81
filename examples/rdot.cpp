// Ṙ = S(ω)R checked numerically (lecture §8, CONVENTIONS §3). For a rotation R_AB(t) with
// angular velocity ω expressed in the FIXED frame A, Ṙ = S(ω_A) R; expressed in the moving
// frame B, Ṙ = R S(ω_B), ω_A = R ω_B. (The lecture calls ω in Ṙ = S(ω)R the body velocity;
// the formula holds for ω expressed in the fixed frame.) S(ω) is the skew matrix: S(a)b = a × b.
#include <cmath>
#include <rotkit/rotkit.hpp>

#include "check.hpp"

using example::check;
using rotkit::RotationMatrixd;
using Eigen::Matrix3d;
using Eigen::Vector3d;

// A rotation that changes in time: R(t) = Rz(0.5 t²) Ry(sin t) Rx(0.3 t).
RotationMatrixd R_of(double t) {
  return RotationMatrixd::Rz(0.5 * t * t) * RotationMatrixd::Ry(std::sin(t)) * RotationMatrixd::Rx(0.3 * t);
}

int main() {
  const Vector3d a(1, 2, 3), b(-0.5, 0.25, 2);
  example::print("S((1, 2, 3))", rotkit::hat(a));
  check((rotkit::hat(a) * b - a.cross(b)).norm() < 1e-15, "S(a) b = a × b");
  check(rotkit::vee(rotkit::hat(a)) == a, "vee(S(a)) = a");

  const double t = 0.8, h = 1e-5;
  const RotationMatrixd R = R_of(t);
  const Matrix3d Rdot = (R_of(t + h).matrix() - R_of(t - h).matrix()) / (2 * h);  // central difference
  example::print("Ṙ by finite differences at t = 0.8", Rdot);

  // ω from the definition: S(ω_A) = Ṙ Rᵀ, S(ω_B) = Rᵀ Ṙ (both skew).
  const Vector3d w_A = rotkit::angular_velocity_fixed(R, Rdot), w_B = rotkit::angular_velocity_body(R, Rdot);
  std::printf("ω_A = (%.8f, %.8f, %.8f) rad/s (fixed frame)\n", w_A[0], w_A[1], w_A[2]);
  std::printf("ω_B = (%.8f, %.8f, %.8f) rad/s (body frame)\n", w_B[0], w_B[1], w_B[2]);
  check(rotkit::skew_defect<double>(Rdot * R.matrix().transpose()) < 1e-9, "Ṙ Rᵀ is skew-symmetric");
  check((rotkit::rotation_derivative_fixed(R, w_A) - Rdot).cwiseAbs().maxCoeff() < 1e-9, "Ṙ = S(ω_A) R");
  check((rotkit::rotation_derivative_body(R, w_B) - Rdot).cwiseAbs().maxCoeff() < 1e-9, "Ṙ = R S(ω_B)");
  check((w_A - R * w_B).norm() < 1e-9, "ω_A = R ω_B");
  // Independent check with the Euler-rate map: R(t) is intrinsic ZYX with
  // Θ = (0.5 t², sin t, 0.3 t), Θ̇ = (t, cos t, 0.3).
  const Vector3d w_B_euler = rotkit::angular_velocity_from_euler_rates_body(
      rotkit::EulerSequence("ZYX"), Vector3d(0.5 * t * t, std::sin(t), 0.3 * t), Vector3d(t, std::cos(t), 0.3));
  std::printf("ω_B from the Euler rates: (%.8f, %.8f, %.8f); difference %.2g\n", w_B_euler[0], w_B_euler[1],
              w_B_euler[2], (w_B_euler - w_B).norm());
  check((w_B_euler - w_B).norm() < 1e-9, "agrees with ω_B = E(Θ) Θ̇");
  // And the naming trap: S(ω_B) R is NOT Ṙ (unless ω_A = ω_B).
  const double trap = (rotkit::hat(w_B) * R.matrix() - Rdot).cwiseAbs().maxCoeff();
  std::printf("|S(ω_B) R − Ṙ| = %.3g: using the body ω in the fixed-frame formula is wrong\n", trap);
  check(trap > 0.1, "S(ω_B) R ≠ Ṙ");
  return example::report();
}
