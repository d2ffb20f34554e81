// Kinematic chains (lecture §6, CONVENTIONS §1): composing rotations along a chain of frames,
// ᴼ_n R = ᴼ₁R ¹₂R ... with rotkit::FrameGraph.
//  1. The two-link planar arm: both joints turn about z, so ᴼ₂R = Rz(θ1) Rz(θ2) = Rz(θ1 + θ2).
//  2. The lecture's "constrained object" with four frames:
//     0→1 Rz(θ1), 1→2 Rx(θ2), 2→3 Rz(45°) (fixed), 3→4 Rx(θ3).
#include <cmath>
#include <rotkit/rotkit.hpp>

#include "check.hpp"

using example::check;
using rotkit::RotationMatrixd;
using Eigen::Vector3d;

int main() {
  example::section("two-link planar arm");
  rotkit::FrameGraphd arm("0");
  arm.add_joint_frame("1", "0", Vector3d::UnitZ());
  arm.add_joint_frame("2", "1", Vector3d::UnitZ());
  const double t1 = rotkit::deg_to_rad(30.0), t2 = rotkit::deg_to_rad(45.0);
  arm.set_joint("1", t1);
  arm.set_joint("2", t2);
  const RotationMatrixd R_02 = arm.rotation("0", "2");
  example::print("R_02 at θ1 = 30°, θ2 = 45°", R_02.matrix());
  check(R_02.angle_to(RotationMatrixd::Rz(t1 + t2)) < 1e-15, "R_02 = Rz(θ1 + θ2) = Rz(75°)");
  // The tip direction of link 2 (its x axis) seen from the base: (cos 75°, sin 75°, 0).
  const Vector3d tip_dir = arm.express(Vector3d::UnitX(), "2", "0");
  std::printf("link 2's x axis in frame 0: (%.6f, %.6f, %.6f)\n", tip_dir[0], tip_dir[1], tip_dir[2]);
  check((tip_dir - Vector3d(std::cos(t1 + t2), std::sin(t1 + t2), 0)).norm() < 1e-15,
        "link 2 points at θ1 + θ2 = 75° in the base frame");

  example::section("four-frame constrained object");
  rotkit::FrameGraphd obj("0");
  obj.add_joint_frame("1", "0", Vector3d::UnitZ());                        // Rz(θ1)
  obj.add_joint_frame("2", "1", Vector3d::UnitX());                        // Rx(θ2)
  obj.add_fixed_frame("3", "2", RotationMatrixd::Rz(rotkit::deg_to_rad(45.0)));  // Rz(45°)
  obj.add_joint_frame("4", "3", Vector3d::UnitX());                        // Rx(θ3)
  const double q1 = rotkit::deg_to_rad(20.0), q2 = rotkit::deg_to_rad(-35.0), q3 = rotkit::deg_to_rad(60.0);
  obj.set_joint("1", q1);
  obj.set_joint("2", q2);
  obj.set_joint("4", q3);
  const RotationMatrixd R_04 = obj.rotation("0", "4");
  const RotationMatrixd expected = RotationMatrixd::Rz(q1) * RotationMatrixd::Rx(q2) *
                                   RotationMatrixd::Rz(rotkit::deg_to_rad(45.0)) * RotationMatrixd::Rx(q3);
  example::print("R_04 at θ1 = 20°, θ2 = −35°, θ3 = 60°", R_04.matrix());
  check(R_04.angle_to(expected) < 1e-15, "R_04 = Rz(θ1) Rx(θ2) Rz(45°) Rx(θ3)");
  check(obj.rotation("4", "0").angle_to(expected.inverse()) < 1e-15, "R_40 = R_04ᵀ");
  check(obj.rotation("1", "3").angle_to(RotationMatrixd::Rx(q2) * RotationMatrixd::Rz(rotkit::deg_to_rad(45.0))) < 1e-15,
        "R_13 = Rx(θ2) Rz(45°): only the edges between frames 1 and 3 are multiplied");
  // Moving joint 3 leaves R_03 unchanged.
  const RotationMatrixd R_03_before = obj.rotation("0", "3");
  obj.set_joint("4", 1.0);
  check(obj.rotation("0", "3").angle_to(R_03_before) == 0, "setting θ3 does not move frame 3");

  example::section("clear errors");
  try {
    obj.rotation("0", "5");
  } catch (const rotkit::unknown_frame& e) {
    std::printf("%s\n", e.what());
    check(true, "unknown frame refused");
  }
  try {
    obj.add_fixed_frame("3", "0", RotationMatrixd());
  } catch (const rotkit::duplicate_frame& e) {
    std::printf("%s\n", e.what());
    check(true, "duplicate name refused");
  }
  try {
    obj.reparent("1", "4", RotationMatrixd());
  } catch (const rotkit::frame_cycle& e) {
    std::printf("%s\n", e.what());
    check(true, "cycle refused");
  }
  return example::report();
}
