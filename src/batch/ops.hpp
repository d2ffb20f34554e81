// rotkit batch engine: the list of operations. Each operation is one descriptor in
// descriptors.hpp (its layouts, its lane function, its element function); this list names them
// once, and the Op enum, the lane dispatch (run.hpp) and the element dispatch (element.cpp) are
// generated from it. Adding an operation: docs/architecture.md, "Adding a batch operation".
#pragma once

#include <cstdint>

namespace rotkit::batch::engine {

// X(name): the descriptor ops::name and the enumerator Op::name.
#define ROTKIT_BATCH_OPS(X)                                                                                   \
  X(quat_to_matrix) X(matrix_to_quat) X(euler_to_matrix) X(euler_to_quat) X(matrix_to_euler) X(quat_to_euler) \
  X(rotvec_to_quat) X(quat_to_rotvec) X(rotvec_to_matrix) X(matrix_to_rotvec) X(multiply) X(rotate)           \
  X(slerp) X(quat_to_mrp) X(mrp_to_quat) X(quat_to_angle) X(uniform_to_quat) X(normalize_quat)                \
  X(canonical_quat) X(slerp_at)

enum class Op : std::uint8_t {
#define ROTKIT_BATCH_OP_ENUMERATOR(name) name,
  ROTKIT_BATCH_OPS(ROTKIT_BATCH_OP_ENUMERATOR)
#undef ROTKIT_BATCH_OP_ENUMERATOR
};

/// What an operation reads and writes per element.
enum class Kind : std::uint8_t { none, quat, matrix, angles, rotvec, point, mrp, angle, uniform, time };

constexpr int width_of(Kind k) {
  return k == Kind::quat ? 4 : k == Kind::matrix ? 9 : k == Kind::none ? 0 : k == Kind::angle || k == Kind::time ? 1 : 3;
}

}  // namespace rotkit::batch::engine
