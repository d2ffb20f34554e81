// rotkit accuracy report: what the families ask of a library, and the C++ peers' adapters.
//
// Each sample is a double input in a fixed layout; a library turns it into a double output
// (or says it does not have the operation for that convention). The errors are computed
// afterwards, in quad, from input and output only (main.cpp), so rotkit and every peer are
// judged by the same code.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <vector>

#include "reference.hpp"

namespace rotkit_accuracy {

/// The operations measured. Input / output layouts (all doubles):
///   quaternion (w, x, y, z); matrix row-major r00 r01 ... r22; rotation vector (x, y, z);
///   axis-angle (nx, ny, nz, θ); Euler angles (a, b, c) in the order the convention is
///   written; slerp (q0 wxyz, q1 wxyz, t).
enum class Op {
  q2m,      // quaternion -> matrix
  m2q,      // matrix -> quaternion
  q2m2q,    // quaternion -> matrix -> quaternion
  rv2q,     // rotation vector -> quaternion
  rv2m,     // rotation vector -> matrix
  aa2m,     // axis-angle -> matrix
  q2rv,     // quaternion -> rotation vector
  m2rv,     // matrix -> rotation vector
  e2m2e,    // Euler -> matrix -> Euler (the library's own forward and inverse)
  q2e,      // quaternion -> Euler
  m2e,      // matrix -> Euler
  slerp,    // slerp(q0, q1, t) -> quaternion
  nearest,  // matrix -> nearest rotation matrix
};

/// Short name of an operation (manifest for the Python peers).
const char* op_name(Op op);
int in_size(Op op);
int out_size(Op op);

/// A library's answer for one sample. `lock` is rotkit's gimbal-lock flag (peers: false).
struct Output {
  std::array<double, 9> v{};
  bool lock = false;
};

// The layouts as Eigen types, shared by every C++ adapter (rotkit's and the peers').
/// A row-major matrix input (r00 r01 ... r22).
inline Eigen::Matrix3d mat_in(const double* in) {
  Eigen::Matrix3d M;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) M(i, j) = in[3 * i + j];
  return M;
}
/// A matrix into the row-major output layout.
inline void mat_out(const Eigen::Matrix3d& M, Output& out) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out.v[static_cast<std::size_t>(3 * i + j)] = M(i, j);
}
/// A quaternion (rotkit's or Eigen's: anything with w(), x(), y(), z()) into (w, x, y, z).
template <typename Q>
void quat_out(const Q& q, Output& out) {
  out.v[0] = q.w();
  out.v[1] = q.x();
  out.v[2] = q.y();
  out.v[3] = q.z();
}

/// Evaluates one sample; returns false if the library lacks the operation or convention.
/// May throw (counted as a failure of that sample).
using EvalFn = bool (*)(Op op, const Convention& conv, const double* in, Output& out);

struct CppLib {
  const char* name;
  EvalFn eval;
};

/// rotkit itself (rotkit_lib.cpp), and its batch engine (rotkit_batch_lib.cpp): both judged.
CppLib rotkit_library();
CppLib rotkit_batch_library();
/// The C++ peers found at configure time (peers_cpp.cpp): Eigen always, KDL / Ceres / GLM
/// when their headers were found.
std::vector<CppLib> cpp_peers();

}  // namespace rotkit_accuracy
