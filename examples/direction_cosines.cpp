// Direction cosines (lecture §2, CONVENTIONS §1): the entries of ᴬ_B R are the cosines of the
// angles between the axes of the two frames, [ᴬ_B R]ᵢⱼ = ᴮêⱼ · ᴬêᵢ. Here both triads are
// given in a third frame C, and R_AB is assembled from the nine dot products.
#include <cmath>
#include <rotkit/rotkit.hpp>

#include "check.hpp"

using example::check;
using Eigen::Vector3d;

int main() {
  // Frame A: the standard axes of C. Frame B: C's axes turned 90° about z, then viewed
  // from a tilted C — we build both triads from known rotations so that we know the answer.
  const rotkit::RotationMatrixd R_CA = rotkit::RotationMatrixd::Rx(0.3);
  const rotkit::RotationMatrixd R_AB_true = rotkit::RotationMatrixd::Rz(rotkit::deg_to_rad(90.0));
  const rotkit::RotationMatrixd R_CB = R_CA * R_AB_true;
  const Vector3d xA = R_CA.col(0), yA = R_CA.col(1), zA = R_CA.col(2);
  const Vector3d xB = R_CB.col(0), yB = R_CB.col(1), zB = R_CB.col(2);

  example::section("nine direction cosines");
  const char* an[3] = {"x̂A", "ŷA", "ẑA"};
  const char* bn[3] = {"x̂B", "ŷB", "ẑB"};
  const Vector3d* A[3] = {&xA, &yA, &zA};
  const Vector3d* B[3] = {&xB, &yB, &zB};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      std::printf("  %s · %s = cos(%6.2f°) = %+.6f\n", bn[j], an[i],
                  rotkit::rad_to_deg(std::acos(std::fmin(1.0, std::fmax(-1.0, B[j]->dot(*A[i]))))), B[j]->dot(*A[i]));

  const auto R_AB = rotkit::RotationMatrixd::from_direction_cosines(xA, yA, zA, xB, yB, zB);
  example::print("R_AB", R_AB.matrix());
  check(R_AB.angle_to(R_AB_true) < 1e-15, "R_AB from direction cosines equals Rz(90°)");
  check((R_AB.col(0) - Vector3d(0, 1, 0)).norm() < 1e-15, "x̂B seen from A is ŷA (first column (0, 1, 0))");

  // The columns are B's axes in A; the rows are A's axes in B.
  check((R_AB.matrix().row(1).transpose() - R_AB.inverse().col(1)).norm() == 0, "rows of R_AB are A's axes seen from B");

  // A left-handed triad is refused: it is not a rotation (det = −1).
  bool refused = false;
  try {
    rotkit::RotationMatrixd::from_direction_cosines(xA, yA, zA, xB, yB, -zB);
  } catch (const rotkit::not_a_rotation& e) {
    refused = true;
    std::printf("left-handed B refused: %s\n", e.what());
  }
  check(refused, "a left-handed triad is refused with not_a_rotation");
  return example::report();
}
