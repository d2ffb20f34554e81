// Intrinsic vs extrinsic rotations (lecture §4, CONVENTIONS §2).
//   Intrinsic a-b-c (about the new, moving axes):  R = R_a(α) R_b(β) R_c(γ)   (post-multiply)
//   Extrinsic a-b-c (about the fixed axes):        R = R_c(γ) R_b(β) R_a(α)   (pre-multiply)
// so intrinsic "ZYX" (ψ, θ, φ) ≡ extrinsic "xyz" (φ, θ, ψ). Uppercase = intrinsic.
#include <rotkit/rotkit.hpp>

#include "check.hpp"

using example::check;
using rotkit::EulerSequence;
using rotkit::RotationMatrixd;
using Eigen::Vector3d;

int main() {
  const double psi = 0.5, theta = -0.3, phi = 1.1;
  const RotationMatrixd Rz = RotationMatrixd::Rz(psi), Ry = RotationMatrixd::Ry(theta), Rx = RotationMatrixd::Rx(phi);

  example::section("intrinsic Z-Y-X: rotate about z, then the NEW y, then the NEWEST x");
  // Step by step: after Rz, the new y axis is Rz ŷ; rotating about it by θ is
  // R(Rz ŷ, θ) = Rz Ry Rzᵀ; composing gives R(Rz ŷ, θ) Rz = Rz Ry — post-multiplication.
  const RotationMatrixd about_new_y = RotationMatrixd::from_axis_angle(Rz.col(1), theta);
  const RotationMatrixd step2 = about_new_y * Rz;
  check(step2.angle_to(Rz * Ry) < 1e-15, "turning about the new y axis = post-multiplying by Ry");
  const RotationMatrixd about_newest_x = RotationMatrixd::from_axis_angle(step2.col(0), phi);
  const RotationMatrixd intrinsic_steps = about_newest_x * step2;
  const RotationMatrixd R_ZYX = rotkit::euler_to_rotation_matrix(EulerSequence("ZYX"), Vector3d(psi, theta, phi));
  example::print("R (intrinsic ZYX)", R_ZYX.matrix());
  check(intrinsic_steps.angle_to(R_ZYX) < 1e-15, "moving-axis steps = Rz(ψ) Ry(θ) Rx(φ) = euler_to_rotation_matrix(\"ZYX\")");

  example::section("extrinsic x-y-z: rotate about fixed x, then fixed y, then fixed z");
  // About fixed axes each new rotation multiplies from the left.
  const RotationMatrixd extrinsic_steps = Rz * (Ry * Rx);
  const RotationMatrixd R_xyz = rotkit::euler_to_rotation_matrix(EulerSequence("xyz"), Vector3d(phi, theta, psi));
  check(extrinsic_steps.angle_to(R_xyz) < 1e-15, "fixed-axis steps = Rz(ψ) Ry(θ) Rx(φ) = euler_to_rotation_matrix(\"xyz\")");
  check(R_xyz.angle_to(R_ZYX) < 1e-15, "intrinsic ZYX (ψ, θ, φ) ≡ extrinsic xyz (φ, θ, ψ)");

  example::section("same letters, other meaning");
  // Extrinsic "zyx" with the same angles is a different rotation: Rx(φ) Ry(θ) Rz(ψ).
  const RotationMatrixd R_zyx = rotkit::euler_to_rotation_matrix(EulerSequence("zyx"), Vector3d(psi, theta, phi));
  std::printf("angle between intrinsic ZYX and extrinsic zyx with the same angles: %.4f rad\n", R_ZYX.angle_to(R_zyx));
  check(R_ZYX.angle_to(R_zyx) > 0.1, "\"ZYX\" and \"zyx\" are different rotations");
  check(R_zyx.angle_to(Rx * Ry * Rz) < 1e-15, "extrinsic zyx = Rx(φ) Ry(θ) Rz(ψ) (pre-multiplied)");
  // Every sequence's reversal is the same rotation with the angles reversed.
  int same = 0;
  for (const EulerSequence& s : EulerSequence::all()) {
    const Vector3d a(0.2, 0.7, -0.4);
    same += rotkit::euler_to_rotation_matrix(s, a).angle_to(
                rotkit::euler_to_rotation_matrix(s.reversed(), Vector3d(a[2], a[1], a[0]))) < 1e-15;
  }
  check(same == 24, "for all 24 conventions: intrinsic abc (α, β, γ) = extrinsic cba (γ, β, α)");
  // Mixed case is refused.
  try {
    EulerSequence bad("ZyX");
    check(false, "mixed case refused");
  } catch (const rotkit::invalid_euler_sequence& e) {
    std::printf("\"ZyX\" refused: %s\n", e.what());
    check(true, "mixed case is refused");
  }
  return example::report();
}
