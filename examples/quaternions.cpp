// Quaternions (lecture §9, CONVENTIONS §4): Hamilton's i² = j² = k² = ijk = −1, rotation
// v' = q v q*, the same matrix as R(q), composition R(q1 ⊗ q2) = R(q1) R(q2), q and −q the same
// rotation, and kinematics q̇ = ½ q ⊗ (0, ω_B).
#include <cmath>
#include <rotkit/rotkit.hpp>

#include "check.hpp"

using example::check;
using rotkit::Quaterniond;
using rotkit::UnitQuaterniond;
using Eigen::Vector3d;

bool equals(const Quaterniond& a, const Quaterniond& b) { return (a.coeffs_wxyz() - b.coeffs_wxyz()).norm() == 0; }

int main() {
  const Quaterniond one = Quaterniond::real(1), i = Quaterniond::from_wxyz(0, 1, 0, 0),
                    j = Quaterniond::from_wxyz(0, 0, 1, 0), k = Quaterniond::from_wxyz(0, 0, 0, 1);
  example::section("Hamilton's rules");
  check(equals(i * i, -one), "i² = −1");
  check(equals(j * j, -one), "j² = −1");
  check(equals(k * k, -one), "k² = −1");
  check(equals(i * j * k, -one), "ijk = −1");
  check(equals(i * j, k) && equals(j * i, -k), "ij = k, ji = −k (not commutative)");
  check(equals(j * k, i) && equals(k * i, j), "jk = i, ki = j");

  example::section("rotating a vector");
  // 90° about z: q = (cos 45°, 0, 0, sin 45°); it takes x̂ to ŷ.
  const UnitQuaterniond q = UnitQuaterniond::from_axis_angle(Vector3d::UnitZ(), M_PI / 2);
  std::printf("q = (w, x, y, z) = (%.6f, %.6f, %.6f, %.6f)\n", q.w(), q.x(), q.y(), q.z());
  const Quaterniond v = Quaterniond::pure(Vector3d::UnitX());
  const Quaterniond vr = q.quaternion() * v * q.quaternion().conjugate();
  std::printf("q (0, x̂) q* = (%.6f, %.6f, %.6f, %.6f)\n", vr.w(), vr.x(), vr.y(), vr.z());
  check((vr.vec() - Vector3d::UnitY()).norm() < 1e-15 && std::fabs(vr.w()) < 1e-15, "q x̂ q* = ŷ (a pure quaternion)");
  check((q * Vector3d::UnitX() - Vector3d::UnitY()).norm() < 1e-15, "q.rotate(x̂) = ŷ");
  const Vector3d p(0.3, -1.2, 2.0);
  const UnitQuaterniond q2 = UnitQuaterniond::from_rotation_vector(Vector3d(0.4, 1.0, -0.7));
  check((q2 * p - q2.to_rotation_matrix() * p).norm() < 1e-15, "q v q* = R(q) v");
  check((q * q2).to_rotation_matrix().angle_to(q.to_rotation_matrix() * q2.to_rotation_matrix()) < 1e-15,
        "R(q1 ⊗ q2) = R(q1) R(q2)");
  const UnitQuaterniond minus_q = UnitQuaterniond::from_wxyz(-q2.w(), -q2.x(), -q2.y(), -q2.z());
  check((minus_q * p - q2 * p).norm() < 1e-15, "−q is the same rotation as q");
  check(UnitQuaterniond::from_rotation_matrix(q2.to_rotation_matrix()).angle_to(q2) < 1e-15, "q → R → q round trip");

  example::section("kinematics: q̇ = ½ q ⊗ (0, ω_B)");
  const Vector3d w_B(0.2, -0.5, 1.0);
  const Quaterniond qd = rotkit::quaternion_derivative_body(q2, w_B);
  std::printf("q · q̇ = %.2g (the derivative is tangent to the unit sphere)\n", q2.quaternion().dot(qd));
  check(std::fabs(q2.quaternion().dot(qd)) < 1e-15, "q · q̇ = 0");
  check((rotkit::angular_velocity_body(q2, qd) - w_B).norm() < 1e-15, "ω_B = 2 vec(q* ⊗ q̇)");
  // One exact step: q(t + dt) = q ⊗ exp(ω_B dt / 2) agrees with the first-order prediction q + q̇ dt.
  const double dt = 1e-6;
  const UnitQuaterniond qn = rotkit::exp_step_body(q2, w_B, dt);
  check((qn.coeffs_wxyz() - (q2.coeffs_wxyz() + qd.coeffs_wxyz() * dt)).norm() < 1e-12, "q(t + dt) ≈ q + q̇ dt");
  return example::report();
}
