// rotkit batch engine: what the operations' element functions (ops.hpp) are made of — one
// element's inputs read and checked as the conversion engine reads them, and its outputs
// written through the public scalar types. Called only from element.cpp (compiled for the baseline instruction set): a
// tier's translation unit includes this header but instantiates none of it.
#pragma once

#include <cmath>
#include <cstddef>

#include "engine.hpp"
// (the scalar API: rotkit/batch.hpp, through engine.hpp; nothing else, so a tier unit includes no more)

namespace rotkit::batch::engine {

/// A quaternion input, as the conversion engine reads one: checked, or normalized.
inline ConversionStatus read_quat(const Job& j, const double* p, UnitQuaternion<double>& q) {
  const Quaterniond raw = j.order == QuatOrder::wxyz ? Quaterniond::from_wxyz(p[0], p[1], p[2], p[3])
                                                     : Quaterniond::from_xyzw(p[0], p[1], p[2], p[3]);
  for (int c = 0; c < 4; ++c)
    if (!std::isfinite(p[c])) return ConversionStatus::non_finite;
  try {
    q = j.normalize ? UnitQuaternion<double>::normalized(raw) : UnitQuaternion<double>::from_quaternion(raw);
  } catch (const invalid_quaternion&) {
    return raw.norm() == 0 ? ConversionStatus::zero_quaternion : ConversionStatus::non_unit_quaternion;
  }
  return ConversionStatus::ok;
}

/// A row-major matrix input: RotationMatrix's check; a refused matrix with det < 0 is a reflection.
inline ConversionStatus read_matrix(const double* p, RotationMatrix<double>& R) {
  Eigen::Matrix3d M;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) M(r, c) = p[3 * r + c];
  for (int c = 0; c < 9; ++c)
    if (!std::isfinite(p[c])) return ConversionStatus::non_finite;
  const RotationDefect<double> d = RotationMatrix<double>::measure(M);
  if (!d.is_rotation(orthonormality_tolerance<double>()))
    return d.determinant_sign < 0 ? ConversionStatus::reflection : ConversionStatus::not_a_rotation;
  R = RotationMatrix<double>(M);
  return ConversionStatus::ok;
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
