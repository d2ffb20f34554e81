// Roll–pitch–yaw (lecture §7, CONVENTIONS §2): rpy(roll, pitch, yaw) = Rz(yaw) Ry(pitch) Rx(roll),
// i.e. intrinsic "ZYX" with the angles (yaw, pitch, roll) — or, read the other way, roll about
// the fixed x, then pitch about the fixed y, then yaw about the fixed z (extrinsic "xyz").
#include <cmath>
#include <rotkit/rotkit.hpp>

#include "check.hpp"

using example::check;
using rotkit::RotationMatrixd;
using Eigen::Vector3d;

int main() {
  const double roll = rotkit::deg_to_rad(10.0), pitch = rotkit::deg_to_rad(20.0), yaw = rotkit::deg_to_rad(30.0);
  const RotationMatrixd R = rotkit::rpy(roll, pitch, yaw);
  example::print("rpy(10°, 20°, 30°)", R.matrix());
  check(R.angle_to(RotationMatrixd::Rz(yaw) * RotationMatrixd::Ry(pitch) * RotationMatrixd::Rx(roll)) < 1e-15,
        "rpy(r, p, y) = Rz(y) Ry(p) Rx(r)");
  check(R.angle_to(rotkit::euler_to_rotation_matrix(rotkit::EulerSequence("xyz"), Vector3d(roll, pitch, yaw))) < 1e-15,
        "= extrinsic \"xyz\" (roll, pitch, yaw): about the fixed axes x, y, z in that order");
  check(R.angle_to(rotkit::euler_to_rotation_matrix(rotkit::EulerSequence("ZYX"), Vector3d(yaw, pitch, roll))) < 1e-15,
        "= intrinsic \"ZYX\" (yaw, pitch, roll)");

  // The body's forward axis (x) in the world: (cos y cos p, sin y cos p, −sin p).
  const Vector3d fwd = R * Vector3d::UnitX();
  std::printf("nose direction: (%.6f, %.6f, %.6f)\n", fwd[0], fwd[1], fwd[2]);
  check((fwd - Vector3d(std::cos(yaw) * std::cos(pitch), std::sin(yaw) * std::cos(pitch), -std::sin(pitch))).norm() < 1e-15,
        "the nose points at (cos y cos p, sin y cos p, −sin p): roll does not move it");

  const rotkit::RollPitchYaw<double> back = rotkit::to_rpy(R);  // named fields: roll, pitch, yaw
  std::printf("to_rpy: roll = %.6f°, pitch = %.6f°, yaw = %.6f°\n", rotkit::rad_to_deg(back.roll),
              rotkit::rad_to_deg(back.pitch), rotkit::rad_to_deg(back.yaw));
  check((back.vector() - Vector3d(roll, pitch, yaw)).norm() < 1e-15, "to_rpy recovers (10°, 20°, 30°)");
  check(rotkit::rpy(back).angle_to(R) < 1e-15, "rpy(to_rpy(R)) = R");
  const auto back_q = rotkit::to_rpy(rotkit::UnitQuaterniond::from_rotation_matrix(R));
  check((back_q.vector() - Vector3d(roll, pitch, yaw)).norm() < 1e-15, "to_rpy of the quaternion gives the same angles");

  // Pitch ±90° is the lock: roll and yaw are no longer separable; yaw is set to 0.
  const auto lock = rotkit::to_rpy(rotkit::rpy(0.3, M_PI / 2, 0.2));
  std::printf("at pitch = 90°: roll = %.6f, yaw = %.6f, lock reported: %s\n", lock.roll, lock.yaw,
              lock.gimbal_lock ? "yes" : "no");
  check(lock.gimbal_lock && lock.yaw == 0.0 && std::fabs(lock.roll - (0.3 - 0.2)) < 1e-15,
        "at pitch = 90° only roll − yaw is defined: yaw = 0, roll = 0.1");
  return example::report();
}
