// Prints the intrinsic ZYX angles of Rz(0.3) Ry(0.2) Rx(0.1), once from the scalar API and once
// from the batch engine: "0.3 0.2 0.1" twice. Then holds the header-only scalar API, compiled
// here with the consumer's own flags, to the batch engine's scalar tier (compiled inside the
// library) bit for bit: they differ if this translation unit contracted a·b + c into FMAs,
// which the rotkit target's interface forbids (-ffp-contract=off).
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <rotkit/batch.hpp>
#include <rotkit/rotkit.hpp>

int main() {
  setenv("ROTKIT_SIMD", "scalar", 1);  // before the first batch call, which chooses the tier
  const rotkit::RotationMatrixd R_AB = rotkit::rpy(0.1, 0.2, 0.3);
  const auto zyx = rotkit::euler_from_rotation_matrix(R_AB, rotkit::EulerSequence("ZYX"));
  std::cout << zyx.angles[0] << " " << zyx.angles[1] << " " << zyx.angles[2] << "\n";
  const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> M = R_AB.matrix();
  double angles[3];
  rotkit::batch::matrix_to_euler(M.data(), rotkit::EulerSequence("ZYX"), angles, 1);
  std::cout << angles[0] << " " << angles[1] << " " << angles[2] << "\n";

  // Euler -> quaternion -> matrix -> Euler on a grid, scalar API against the batch engine.
  const rotkit::EulerSequence seq("ZYX");
  constexpr int n = 1000;
  static double e_in[3 * n], q[4 * n], R[9 * n], e_out[3 * n];
  for (int i = 0; i < n; ++i) {
    e_in[3 * i] = -3.1 + 0.0062 * i;
    e_in[3 * i + 1] = -1.55 + 0.0031 * i;
    e_in[3 * i + 2] = 3.0 - 0.0059 * i;
  }
  rotkit::batch::euler_to_quat(seq, e_in, q, rotkit::batch::QuatOrder::wxyz, n);
  rotkit::batch::quat_to_matrix(q, rotkit::batch::QuatOrder::wxyz, R, n);
  rotkit::batch::matrix_to_euler(R, seq, e_out, n);
  int same = 0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d a(e_in[3 * i], e_in[3 * i + 1], e_in[3 * i + 2]);
    const auto q_s = rotkit::euler_to_quaternion(seq, a);
    const rotkit::RotationMatrixd R_s = q_s.to_rotation_matrix();
    const auto e_s = rotkit::euler_from_rotation_matrix(R_s, seq);
    bool eq = std::memcmp(q_s.coeffs_wxyz().data(), q + 4 * i, 4 * sizeof(double)) == 0;
    for (int k = 0; k < 9; ++k) eq = eq && R_s.matrix()(k / 3, k % 3) == R[9 * i + k];
    for (int k = 0; k < 3; ++k) eq = eq && e_s.angles[k] == e_out[3 * i + k];
    same += eq;
  }
  std::cout << "scalar API = batch scalar tier (" << rotkit::batch::simd_level() << "): " << same << " of " << n
            << " identical\n";
  return same == n ? 0 : 1;
}
