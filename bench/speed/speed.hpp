// rotkit speed benchmark (bench/README.md): the shared vocabulary of the operations, their array
// layouts, and the one loop every per-element variant runs.
//
// Layouts are the batch engine's (CONVENTIONS §5a, include/rotkit/batch.hpp): quaternions
// n × 4 scalar first (w x y z), matrices n × 9 row-major R_AB, Euler angles n × 3 intrinsic
// ZYX (ψ, θ, φ) in radians, rotation vectors and points n × 3; element after element. Every
// variant reads and writes exactly these arrays, so a peer whose own storage differs (GLM's
// column-major matrices, KDL's x y z w quaternion arguments) pays its mapping, as a user
// holding such arrays would.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

namespace rotkit_speed {

/// The operations of the speed table, in the order the table lists them.
enum class Op {
  quat_to_matrix,
  matrix_to_quat,
  euler_to_matrix,
  matrix_to_euler,
  quat_to_euler,
  euler_to_quat,
  rotate,
  multiply,
  slerp,
  rotvec_to_quat,
  quat_to_rotvec,
  rotvec_to_matrix,
  matrix_to_rotvec,
};
inline constexpr std::size_t op_count = 13;

/// What one element of an array is: its width in doubles, and how two values are compared
/// (workload.cpp compares rotations, not coefficients, so q/−q and the two Euler solutions of
/// one rotation agree).
enum class Kind { none, quat, matrix, euler, rotvec, point };

constexpr std::size_t width(Kind k) {
  switch (k) {
    case Kind::none: return 0;
    case Kind::quat: return 4;
    case Kind::matrix: return 9;
    case Kind::euler:
    case Kind::rotvec:
    case Kind::point: return 3;
  }
  return 0;
}

/// One operation: its name (the benchmark's and rotkit::batch's), its inputs and its output.
struct OpInfo {
  const char* name;
  Kind in0, in1, out;
};

constexpr OpInfo op_info(Op op) {
  switch (op) {
    case Op::quat_to_matrix: return {"quat_to_matrix", Kind::quat, Kind::none, Kind::matrix};
    case Op::matrix_to_quat: return {"matrix_to_quat", Kind::matrix, Kind::none, Kind::quat};
    case Op::euler_to_matrix: return {"euler_to_matrix", Kind::euler, Kind::none, Kind::matrix};
    case Op::matrix_to_euler: return {"matrix_to_euler", Kind::matrix, Kind::none, Kind::euler};
    case Op::quat_to_euler: return {"quat_to_euler", Kind::quat, Kind::none, Kind::euler};
    case Op::euler_to_quat: return {"euler_to_quat", Kind::euler, Kind::none, Kind::quat};
    case Op::rotate: return {"rotate", Kind::quat, Kind::point, Kind::point};
    case Op::multiply: return {"multiply", Kind::quat, Kind::quat, Kind::quat};
    case Op::slerp: return {"slerp", Kind::quat, Kind::quat, Kind::quat};
    case Op::rotvec_to_quat: return {"rotvec_to_quat", Kind::rotvec, Kind::none, Kind::quat};
    case Op::quat_to_rotvec: return {"quat_to_rotvec", Kind::quat, Kind::none, Kind::rotvec};
    case Op::rotvec_to_matrix: return {"rotvec_to_matrix", Kind::rotvec, Kind::none, Kind::matrix};
    case Op::matrix_to_rotvec: return {"matrix_to_rotvec", Kind::matrix, Kind::none, Kind::rotvec};
  }
  return {"", Kind::none, Kind::none, Kind::none};
}

/// Doubles one element reads and writes (the copy baseline moves exactly this many).
constexpr std::size_t doubles_per_element(Op op) {
  const OpInfo i = op_info(op);
  return width(i.in0) + width(i.in1) + width(i.out);
}

/// The interpolation parameter of every slerp variant.
inline constexpr double slerp_t = 0.3;

/// The arrays one call works on: n elements of in0 (and in1 for rotate, multiply, slerp;
/// else null), written to out. `block` is the start of the one allocation holding in0, in1
/// and out, and `scratch` a second buffer of the same size (only for the copy baseline).
struct Arrays {
  const double* in0 = nullptr;
  const double* in1 = nullptr;
  double* out = nullptr;
  std::size_t n = 0;
  const double* block = nullptr;
  double* scratch = nullptr;
};

/// A variant's implementation of one operation over all n elements. Refused input is an
/// exception (rotkit's checked types throw; the batch wrappers throw on a non-empty Report).
using Kernel = void (*)(const Arrays&);

/// One benchmark: an operation, the variant's name (a column of the table), its kernel.
struct Case {
  Op op;
  const char* variant;
  Kernel kernel;
  bool needs_scratch = false;
};

/// The per-element form most variants have: one element's inputs in, its output out.
using ElementFn = void (*)(const double* in0, const double* in1, double* out);

/// The plain loop a user writes over arrays; `f` is a template argument, so it is inlined
/// and each variant's loop is compiled as if written by hand.
template <Op op, ElementFn f>
void each(const Arrays& a) {
  constexpr OpInfo info = op_info(op);
  constexpr std::size_t w0 = width(info.in0), w1 = width(info.in1), wo = width(info.out);
  for (std::size_t i = 0; i < a.n; ++i) f(a.in0 + w0 * i, a.in1 == nullptr ? nullptr : a.in1 + w1 * i, a.out + wo * i);
}

/// An operation with its per-element function, before the variant name is attached.
struct Entry {
  Op op;
  Kernel kernel;
};
template <Op op, ElementFn f>
constexpr Entry per_element() {
  return {op, &each<op, f>};
}
/// The cases of one variant from its entries.
std::vector<Case> variant_cases(const char* variant, const std::vector<Entry>& entries);

// ---- array element I/O shared by rotkit and Eigen (rotkit's types hold Eigen values) -------
using RowMajor3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
inline Eigen::Matrix3d load_matrix(const double* R) { return Eigen::Map<const RowMajor3>(R); }
inline Eigen::Vector3d load_vector(const double* v) { return Eigen::Map<const Eigen::Vector3d>(v); }
inline void store(const Eigen::Matrix3d& M, double* out) { Eigen::Map<RowMajor3>{out} = M; }
inline void store(const Eigen::Vector3d& v, double* out) { Eigen::Map<Eigen::Vector3d>{out} = v; }
inline void store(const Eigen::Vector4d& q_wxyz, double* out) { Eigen::Map<Eigen::Vector4d>{out} = q_wxyz; }

// ---- the variants (rotkit_cases.cpp, peer_cases.cpp) ---------------------------------------
/// copy, rotkit_scalar, rotkit_batch, rotkit_batch_threads.
std::vector<Case> rotkit_cases();
/// eigen, and glm, kdl, ceres where found at configure time.
std::vector<Case> peer_cases();
/// Names and versions of the peers compiled in, e.g. "Eigen 3.4.0, GLM 0.9.9.8".
std::string peer_versions();
/// rotkit's scalar API on one operation: the reference every variant's output is checked against.
Kernel rotkit_scalar_kernel(Op op);

// ---- inputs and checks (workload.cpp) ------------------------------------------------------
/// The arrays of one operation at n elements: random valid inputs from a fixed seed, an
/// output array, and rotkit's scalar result to check each variant's output against.
class Workload {
 public:
  Workload(Op op, std::size_t n);
  Op op() const { return op_; }
  std::size_t n() const { return n_; }
  /// The arrays, with the output set to NaN (nothing a previous variant wrote survives);
  /// with `scratch`, also the copy baseline's destination buffer.
  Arrays prepare(bool scratch);
  /// Empty when every output element is the reference rotation (within 1e-6), else a
  /// message naming the first element that is not. For the copy baseline: the copy is exact.
  std::string check(const Case& c) const;

 private:
  Op op_;
  std::size_t n_;
  std::size_t off1_, offo_;  // offsets of in1 and out in block_ (64-byte aligned)
  std::vector<double> block_, scratch_, reference_;
};

/// The workload of `op`, built on first use and kept while consecutive benchmarks share
/// the operation (only one is alive at a time: at n = 10⁶ one takes ~100 MB).
Workload& workload(Op op, std::size_t n);

}  // namespace rotkit_speed
