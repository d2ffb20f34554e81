// rotkit batch engine: the operations, their layouts, and the lane path of each — the lane
// check that clears an element for the kernels and the call of the kernel itself (the same
// kernel, with the same arguments, as the public scalar function it mirrors).
#pragma once

#include <cstdint>

#include "rotkit/detail/kernels/kernels.hpp"
#include "rotkit/detail/kernels/lane.hpp"
#include "rotkit/tolerances.hpp"

namespace rotkit::batch::engine {

enum class Op : std::uint8_t {
  quat_to_matrix,
  matrix_to_quat,
  euler_to_matrix,
  euler_to_quat,
  matrix_to_euler,
  quat_to_euler,
  rotvec_to_quat,
  quat_to_rotvec,
  rotvec_to_matrix,
  matrix_to_rotvec,
  multiply,
  rotate,
  slerp,
  quat_to_mrp,
  mrp_to_quat,
  quat_to_angle,
  uniform_to_quat,
  normalize_quat,
  canonical_quat,
};

/// What an operation reads and writes per element.
enum class Kind : std::uint8_t { none, quat, matrix, angles, rotvec, point, mrp, angle, uniform };

constexpr Kind in_kind(Op op, int which) {
  switch (op) {
    case Op::quat_to_matrix:
    case Op::quat_to_euler:
    case Op::quat_to_rotvec:
    case Op::quat_to_mrp:
    case Op::quat_to_angle: return which == 0 ? Kind::quat : Kind::none;
    case Op::matrix_to_quat:
    case Op::matrix_to_euler:
    case Op::matrix_to_rotvec: return which == 0 ? Kind::matrix : Kind::none;
    case Op::euler_to_matrix:
    case Op::euler_to_quat: return which == 0 ? Kind::angles : Kind::none;
    case Op::rotvec_to_quat:
    case Op::rotvec_to_matrix: return which == 0 ? Kind::rotvec : Kind::none;
    case Op::multiply:
    case Op::slerp: return Kind::quat;
    case Op::normalize_quat:
    case Op::canonical_quat: return which == 0 ? Kind::quat : Kind::none;
    case Op::rotate: return which == 0 ? Kind::quat : Kind::point;
    case Op::mrp_to_quat: return which == 0 ? Kind::mrp : Kind::none;
    case Op::uniform_to_quat: return which == 0 ? Kind::uniform : Kind::none;
  }
  return Kind::none;
}

constexpr Kind out_kind(Op op) {
  switch (op) {
    case Op::quat_to_matrix:
    case Op::euler_to_matrix:
    case Op::rotvec_to_matrix: return Kind::matrix;
    case Op::matrix_to_quat:
    case Op::euler_to_quat:
    case Op::rotvec_to_quat:
    case Op::multiply:
    case Op::slerp:
    case Op::mrp_to_quat:
    case Op::uniform_to_quat:
    case Op::normalize_quat:
    case Op::canonical_quat: return Kind::quat;
    case Op::matrix_to_euler:
    case Op::quat_to_euler: return Kind::angles;
    case Op::quat_to_rotvec:
    case Op::matrix_to_rotvec: return Kind::rotvec;
    case Op::rotate: return Kind::point;
    case Op::quat_to_mrp: return Kind::mrp;
    case Op::quat_to_angle: return Kind::angle;
  }
  return Kind::none;
}

constexpr int width_of(Kind k) {
  return k == Kind::quat ? 4 : k == Kind::matrix ? 9 : k == Kind::none ? 0 : k == Kind::angle ? 1 : 3;
}
constexpr int in_width(Op op, int which) { return width_of(in_kind(op, which)); }
constexpr int out_width(Op op) { return width_of(out_kind(op)); }

}  // namespace rotkit::batch::engine
