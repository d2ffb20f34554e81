// rotkit internals: the plain value types every kernel works on (not part of the API).
//
// Quaternions are plain 4-vectors in (w, x, y, z) order, matrices plain Eigen 3x3, vectors
// plain Eigen 3-vectors; every kernel is a template on their scalar.
#pragma once

#include <Eigen/Core>

namespace rotkit::detail {

template <typename T>
using Vec3 = Eigen::Matrix<T, 3, 1>;
template <typename T>
using Vec4 = Eigen::Matrix<T, 4, 1>;
template <typename T>
using Mat3 = Eigen::Matrix<T, 3, 3>;

}  // namespace rotkit::detail
