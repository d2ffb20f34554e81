// Prints the intrinsic ZYX angles of Rz(0.3) Ry(0.2) Rx(0.1): "0.3 0.2 0.1".
#include <iostream>
#include <rotkit/rotkit.hpp>

int main() {
  const rotkit::RotationMatrixd R_AB = rotkit::rpy(0.1, 0.2, 0.3);
  const auto zyx = rotkit::euler_from_rotation_matrix(R_AB, rotkit::EulerSequence("ZYX"));
  std::cout << zyx.angles[0] << " " << zyx.angles[1] << " " << zyx.angles[2] << "\n";
  return 0;
}
