// The 2-D example (lecture §1, CONVENTIONS §1): frame 2 is frame 1 turned by θ
// counter-clockwise, so a point known in frame 2 has coordinates ¹p = ¹₂R ²p in frame 1, with
// ¹₂R = [cos θ  −sin θ; sin θ  cos θ] — its columns are frame 2's unit vectors seen from 1.
#include <cmath>
#include <rotkit/rotkit.hpp>

#include "check.hpp"

using example::check;

int main() {
  const double theta = rotkit::deg_to_rad(30.0);
  const rotkit::Rotation2d R_12(theta);
  example::section("frame 2 is frame 1 rotated by 30°");
  example::print("R_12", R_12.matrix());

  // Columns = the unit vectors of frame 2 expressed in frame 1.
  const Eigen::Vector2d x2_in_1(std::cos(theta), std::sin(theta)), y2_in_1(-std::sin(theta), std::cos(theta));
  check((R_12.matrix().col(0) - x2_in_1).norm() < 1e-15, "column 1 of R_12 is x̂₂ seen from frame 1: (cos θ, sin θ)");
  check((R_12.matrix().col(1) - y2_in_1).norm() < 1e-15, "column 2 of R_12 is ŷ₂ seen from frame 1: (−sin θ, cos θ)");

  // A point 2 units along x̂₂: in frame 1 it lies at 2 (cos 30°, sin 30°) = (√3, 1).
  const Eigen::Vector2d p_2(2.0, 0.0);
  const Eigen::Vector2d p_1 = R_12 * p_2;
  std::printf("p_2 = (%.6f, %.6f)  ->  p_1 = R_12 p_2 = (%.6f, %.6f)\n", p_2[0], p_2[1], p_1[0], p_1[1]);
  check((p_1 - Eigen::Vector2d(std::sqrt(3.0), 1.0)).norm() < 1e-15, "p_1 = (√3, 1)");

  // Back: ²p = ¹₂Rᵀ ¹p, and the inverse is the transpose.
  check((R_12.inverse() * p_1 - p_2).norm() < 1e-15, "p_2 = R_12ᵀ p_1 (inverse = transpose)");
  check((R_12.inverse().matrix() - R_12.matrix().transpose()).norm() == 0, "R_21 = R_12ᵀ exactly");

  // Plane rotations commute and their angles add: R(θ1) R(θ2) = R(θ1 + θ2).
  const rotkit::Rotation2d A(0.4), B(-1.3);
  check(std::fabs((A * B).angle() - (0.4 - 1.3)) < 1e-15, "R(0.4) R(−1.3) = R(−0.9): angles add");
  check(((A * B).matrix() - (B * A).matrix()).norm() < 1e-15, "in 2-D, rotations commute");
  check(std::fabs(R_12.matrix().determinant() - 1) < 1e-15, "det R = 1");
  return example::report();
}
