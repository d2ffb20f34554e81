// rotkit batch engine: what the operations' element functions (descriptors.hpp) are made of —
// one element's quaternion and matrix inputs read through the conversion engine's per-element
// readers (conversion.hpp: try_read_quaternion, try_read_rotation_matrix — the same checks and
// statuses as try_read_rotation, no exceptions), and its outputs written through the public
// scalar types. Called only from element.cpp (compiled for the baseline instruction set): a
// tier's translation unit includes this header but instantiates none of it.
#pragma once

#include <cmath>
#include <cstddef>

#include "engine.hpp"
// (the scalar API: rotkit/batch.hpp, through engine.hpp; nothing else, so a tier unit includes no more)

namespace rotkit::batch::engine {

/// A quaternion input in the job's order: checked, or normalized (Options::normalize).
inline ConversionStatus read_quat(const Job& j, const double* p, UnitQuaternion<double>& q) {
  const Quaterniond raw = j.order == QuatOrder::wxyz ? Quaterniond::from_wxyz(p[0], p[1], p[2], p[3])
                                                     : Quaterniond::from_xyzw(p[0], p[1], p[2], p[3]);
  return try_read_quaternion(raw, j.normalize, q);
}

/// A row-major matrix input.
inline ConversionStatus read_matrix(const double* p, RotationMatrix<double>& R) {
  Eigen::Matrix3d M;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) M(r, c) = p[3 * r + c];
  return try_read_rotation_matrix(M, R);
}

/// Three finite values (angles, vectors, points).
inline ConversionStatus read_vec(const double* p, Eigen::Vector3d& v) {
  for (int c = 0; c < 3; ++c)
    if (!std::isfinite(p[c])) return ConversionStatus::non_finite;
  v = Eigen::Vector3d(p[0], p[1], p[2]);
  return ConversionStatus::ok;
}

inline void write_quat(const Job& j, double* p, const UnitQuaternion<double>& q) {
  const Eigen::Vector4d c = j.order == QuatOrder::wxyz ? q.coeffs_wxyz() : q.coeffs_xyzw();
  for (int k = 0; k < 4; ++k) p[k] = c[k];
}
inline void write_matrix(double* p, const RotationMatrix<double>& R) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) p[3 * r + c] = R.matrix()(r, c);
}
inline void write_vec(double* p, const Eigen::Vector3d& v) {
  for (int k = 0; k < 3; ++k) p[k] = v[k];
}

}  // namespace rotkit::batch::engine
