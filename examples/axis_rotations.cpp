// The standard axis rotations and their properties (lecture §3, CONVENTIONS §1):
//   Rx(θ) = [1 0 0; 0 c −s; 0 s c], Ry(θ) = [c 0 s; 0 1 0; −s 0 c], Rz(θ) = [c −s 0; s c 0; 0 0 1]
// transpose = inverse, det = +1, closure under products, and non-commutativity.
#include <cmath>
#include <rotkit/rotkit.hpp>

#include "check.hpp"

using example::check;
using rotkit::RotationMatrixd;
using Eigen::Matrix3d;

int main() {
  const double t = rotkit::deg_to_rad(30.0), c = std::cos(t), s = std::sin(t);
  Matrix3d Rx, Ry, Rz;
  Rx << 1, 0, 0, 0, c, -s, 0, s, c;
  Ry << c, 0, s, 0, 1, 0, -s, 0, c;
  Rz << c, -s, 0, s, c, 0, 0, 0, 1;
  example::section("the three axis rotations at 30°");
  example::print("Rx(30°)", RotationMatrixd::Rx(t).matrix());
  example::print("Ry(30°)", RotationMatrixd::Ry(t).matrix());
  example::print("Rz(30°)", RotationMatrixd::Rz(t).matrix());
  check((RotationMatrixd::Rx(t).matrix() - Rx).norm() == 0, "Rx matches [1 0 0; 0 c −s; 0 s c]");
  check((RotationMatrixd::Ry(t).matrix() - Ry).norm() == 0, "Ry matches [c 0 s; 0 1 0; −s 0 c]");
  check((RotationMatrixd::Rz(t).matrix() - Rz).norm() == 0, "Rz matches [c −s 0; s c 0; 0 0 1]");

  example::section("properties");
  for (const RotationMatrixd& R : {RotationMatrixd::Rx(t), RotationMatrixd::Ry(t), RotationMatrixd::Rz(t)}) {
    check((R.matrix().transpose() * R.matrix() - Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-15, "RᵀR = I: transpose = inverse");
    check(std::fabs(R.matrix().determinant() - 1) < 1e-15, "det R = +1");
  }
  // Closure: the product of rotations is a rotation.
  const RotationMatrixd P = RotationMatrixd::Rx(0.3) * RotationMatrixd::Ry(-1.2) * RotationMatrixd::Rz(2.0);
  const auto d = RotationMatrixd::measure(P.matrix());
  std::printf("Rx(0.3) Ry(−1.2) Rz(2.0): max|RᵀR − I| = %.2g, det = %.17g\n", d.orthonormality, d.determinant);
  check(d.is_rotation(rotkit::orthonormality_tolerance<double>()), "closure: a product of rotations is a rotation");
  check(RotationMatrixd::is_valid(P.matrix()), "and it passes the checked constructor");

  // Non-commutativity: Rx(90°) Rz(90°) ≠ Rz(90°) Rx(90°).
  const double q = rotkit::deg_to_rad(90.0);
  const RotationMatrixd XZ = RotationMatrixd::Rx(q) * RotationMatrixd::Rz(q), ZX = RotationMatrixd::Rz(q) * RotationMatrixd::Rx(q);
  example::print("Rx(90°) Rz(90°)", XZ.matrix());
  example::print("Rz(90°) Rx(90°)", ZX.matrix());
  std::printf("angle between them: %.6f° (order matters)\n", rotkit::rad_to_deg(XZ.angle_to(ZX)));
  check(std::fabs(rotkit::rad_to_deg(XZ.angle_to(ZX)) - 120.0) < 1e-9, "non-commutative: the two orders differ by 120°");
  // Rotations about the same axis do commute and add.
  check((RotationMatrixd::Rz(0.3) * RotationMatrixd::Rz(0.5)).angle_to(RotationMatrixd::Rz(0.8)) < 1e-15,
        "Rz(a) Rz(b) = Rz(a + b)");
  // A non-rotation is refused, with the measured defect and the remedy.
  try {
    RotationMatrixd bad(2 * Matrix3d::Identity());
    check(false, "2I refused");
  } catch (const rotkit::not_a_rotation& e) {
    std::printf("2I refused: %s\n", e.what());
    check(true, "2I is refused (not orthonormal)");
  }
  return example::report();
}
