// rotkit kernels: rotation about a coordinate axis (0 = x, 1 = y, 2 = z), CONVENTIONS §1.
//
//   Rx(θ) = [1 0 0; 0 c −s; 0 s c],  Ry(θ) = [c 0 s; 0 1 0; −s 0 c],  Rz(θ) = [c −s 0; s c 0; 0 0 1]
//
// and its quaternion (cos(θ/2), sin(θ/2) e_axis). Every axis rotation of the library (the
// public Rx/Ry/Rz of both types, Euler composition, the rate maps) is built here.
#pragma once

#include <cmath>

#include "lane.hpp"
#include "types.hpp"

namespace rotkit::detail {

/// The matrix of the rotation by θ about coordinate axis `axis` (any lane type, lane.hpp).
template <typename L>
Mat3<L> axis_matrix(int axis, const L& theta) {
  L s, c;
  lane_ops<L>::sincos(theta, s, c);
  const int j = (axis + 1) % 3, k = (axis + 2) % 3;
  Mat3<L> M;
  for (int r = 0; r < 3; ++r)
    for (int q = 0; q < 3; ++q) M(r, q) = L(0);
  M(axis, axis) = L(1);
  M(j, j) = c;
  M(k, k) = c;
  M(j, k) = -s;
  M(k, j) = s;
  return M;
}

/// The unit quaternion (w, x, y, z) of the rotation by θ about coordinate axis `axis`.
template <typename L>
Vec4<L> axis_quat(int axis, const L& theta) {
  L s, c;
  lane_ops<L>::sincos(theta * L(0.5), s, c);
  Vec4<L> q(c, L(0), L(0), L(0));
  q[1 + axis] = s;
  return q;
}

/// The unit vector e_axis.
template <typename T>
Vec3<T> axis_unit(int axis) {
  Vec3<T> e = Vec3<T>::Zero();
  e[axis] = T(1);
  return e;
}

}  // namespace rotkit::detail
