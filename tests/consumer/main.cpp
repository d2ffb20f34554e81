// Prints the intrinsic ZYX angles of Rz(0.3) Ry(0.2) Rx(0.1), once from the scalar API and once
// from the batch engine: "0.3 0.2 0.1" twice.
#include <iostream>
#include <rotkit/batch.hpp>
#include <rotkit/rotkit.hpp>

int main() {
  const rotkit::RotationMatrixd R_AB = rotkit::rpy(0.1, 0.2, 0.3);
  const auto zyx = rotkit::euler_from_rotation_matrix(R_AB, rotkit::EulerSequence("ZYX"));
  std::cout << zyx.angles[0] << " " << zyx.angles[1] << " " << zyx.angles[2] << "\n";
  const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> M = R_AB.matrix();
  double angles[3];
  rotkit::batch::matrix_to_euler(M.data(), rotkit::EulerSequence("ZYX"), angles, 1);
  std::cout << angles[0] << " " << angles[1] << " " << angles[2] << "\n";
  return 0;
}
