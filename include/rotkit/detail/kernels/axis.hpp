// rotkit kernels: rotation about a coordinate axis (0 = x, 1 = y, 2 = z), CONVENTIONS §1.
//
//   Rx(θ) = [1 0 0; 0 c −s; 0 s c],  Ry(θ) = [c 0 s; 0 1 0; −s 0 c],  Rz(θ) = [c −s 0; s c 0; 0 0 1]
//
// and its quaternion (cos(θ/2), sin(θ/2) e_axis). Every axis rotation of the library (the
// public Rx/Ry/Rz of both types, Euler composition, the rate maps) is built here.
#pragma once

#include <cmath>

#include "types.hpp"

namespace rotkit::detail {

/// The matrix of the rotation by θ about coordinate axis `axis`.
template <typename T>
Mat3<T> axis_matrix(int axis, const T& theta) {
  using std::cos;
  using std::sin;
  const T c = cos(theta), s = sin(theta);
  const int j = (axis + 1) % 3, k = (axis + 2) % 3;
  Mat3<T> M = Mat3<T>::Zero();
  M(axis, axis) = T(1);
  M(j, j) = c;
  M(k, k) = c;
  M(j, k) = -s;
  M(k, j) = s;
  return M;
}

/// The unit quaternion (w, x, y, z) of the rotation by θ about coordinate axis `axis`.
template <typename T>
Vec4<T> axis_quat(int axis, const T& theta) {
  using std::cos;
  using std::sin;
  Vec4<T> c(cos(theta / 2), T(0), T(0), T(0));
  c[1 + axis] = sin(theta / 2);
  return c;
}

/// The unit vector e_axis.
template <typename T>
Vec3<T> axis_unit(int axis) {
  Vec3<T> e = Vec3<T>::Zero();
  e[axis] = T(1);
  return e;
}

}  // namespace rotkit::detail
