// rotkit batch engine: the element path — one element through the public scalar API, its
// exceptions turned into the element's status (see engine.hpp). Compiled for the baseline
// instruction set only.

#include <cstdint>
#include <limits>

#include "engine.hpp"
#include "rotkit/rotkit.hpp"

namespace rotkit::batch::engine {
namespace {

using V3 = Eigen::Vector3d;
using M3 = Eigen::Matrix3d;

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

bool finite_values(const double* p, int k) {
  for (int c = 0; c < k; ++c)
    if (!std::isfinite(p[c])) return false;
  return true;
}

/// A quaternion input, as the conversion engine reads one: checked, or normalized.
ConversionStatus read_quat(const double* p, QuatOrder order, bool normalize, UnitQuaternion<double>& q) {
  if (!finite_values(p, 4)) return ConversionStatus::non_finite;
  const Quaterniond raw = order == QuatOrder::wxyz ? Quaterniond::from_wxyz(p[0], p[1], p[2], p[3])
                                                   : Quaterniond::from_xyzw(p[0], p[1], p[2], p[3]);
  try {
    q = normalize ? UnitQuaternion<double>::normalized(raw) : UnitQuaternion<double>::from_quaternion(raw);
  } catch (const invalid_quaternion&) {
    return raw.norm() == 0 ? ConversionStatus::zero_quaternion : ConversionStatus::non_unit_quaternion;
  }
  return ConversionStatus::ok;
}

/// A row-major matrix input: RotationMatrix's check; a refused matrix with det < 0 is a reflection.
ConversionStatus read_matrix(const double* p, RotationMatrix<double>& R) {
  if (!finite_values(p, 9)) return ConversionStatus::non_finite;
  M3 M;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) M(r, c) = p[3 * r + c];
  const RotationDefect<double> d = RotationMatrix<double>::measure(M);
  if (!d.is_rotation(orthonormality_tolerance<double>()))
    return d.determinant_sign < 0 ? ConversionStatus::reflection : ConversionStatus::not_a_rotation;
  R = RotationMatrix<double>(M);
  return ConversionStatus::ok;
}

ConversionStatus read_vec(const double* p, V3& v) {
  if (!finite_values(p, 3)) return ConversionStatus::non_finite;
  v = V3(p[0], p[1], p[2]);
  return ConversionStatus::ok;
}

void write_quat(double* p, QuatOrder order, const UnitQuaternion<double>& q) {
  const Eigen::Vector4d c = order == QuatOrder::wxyz ? q.coeffs_wxyz() : q.coeffs_xyzw();
  for (int k = 0; k < 4; ++k) p[k] = c[k];
}
void write_matrix(double* p, const RotationMatrix<double>& R) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) p[3 * r + c] = R.matrix()(r, c);
}
void write_vec(double* p, const V3& v) {
  for (int k = 0; k < 3; ++k) p[k] = v[k];
}

}  // namespace

ConversionStatus run_element(const Job& j, std::size_t i, double* out, bool& lock) {
  lock = false;
  const int wi = in_width(j.op, 0), wo = out_width(j.op);
  const double* a = j.a + i * static_cast<std::size_t>(wi);
  const double* b = j.b ? j.b + i * static_cast<std::size_t>(in_width(j.op, 1)) : nullptr;
  ConversionStatus s = ConversionStatus::ok;
  UnitQuaternion<double> q, q1;
  RotationMatrix<double> R;
  V3 v;
  try {
    switch (j.op) {
      case Op::quat_to_matrix:
        if ((s = read_quat(a, j.order, j.normalize, q)) == ConversionStatus::ok) write_matrix(out, q.to_rotation_matrix());
        break;
      case Op::matrix_to_quat:
        if ((s = read_matrix(a, R)) == ConversionStatus::ok) write_quat(out, j.order, UnitQuaternion<double>::from_rotation_matrix(R));
        break;
      case Op::euler_to_matrix:
        if ((s = read_vec(a, v)) == ConversionStatus::ok) write_matrix(out, euler_to_rotation_matrix(*j.seq, v));
        break;
      case Op::euler_to_quat:
        if ((s = read_vec(a, v)) == ConversionStatus::ok) write_quat(out, j.order, euler_to_quaternion(*j.seq, v));
        break;
      case Op::matrix_to_euler:
        if ((s = read_matrix(a, R)) == ConversionStatus::ok) {
          const EulerSolution<double> e = euler_from_rotation_matrix(R, *j.seq, j.policy);
          write_vec(out, e.angles);
          lock = e.gimbal_lock;
        }
        break;
      case Op::quat_to_euler:
        if ((s = read_quat(a, j.order, j.normalize, q)) == ConversionStatus::ok) {
          const EulerSolution<double> e = euler_from_quaternion(q, *j.seq, j.policy);
          write_vec(out, e.angles);
          lock = e.gimbal_lock;
        }
        break;
      case Op::rotvec_to_quat:
        if ((s = read_vec(a, v)) == ConversionStatus::ok) write_quat(out, j.order, UnitQuaternion<double>::from_rotation_vector(v));
        break;
      case Op::quat_to_rotvec:
        if ((s = read_quat(a, j.order, j.normalize, q)) == ConversionStatus::ok) write_vec(out, q.to_rotation_vector());
        break;
      case Op::rotvec_to_matrix:
        if ((s = read_vec(a, v)) == ConversionStatus::ok) write_matrix(out, RotationMatrix<double>::from_rotation_vector(v));
        break;
      case Op::matrix_to_rotvec:
        if ((s = read_matrix(a, R)) == ConversionStatus::ok) write_vec(out, R.to_rotation_vector());
        break;
      case Op::multiply:
        if ((s = read_quat(a, j.order, j.normalize, q)) == ConversionStatus::ok &&
            (s = read_quat(b, j.order, j.normalize, q1)) == ConversionStatus::ok)
          write_quat(out, j.order, q * q1);
        break;
      case Op::rotate:
        if ((s = read_quat(a, j.order, j.normalize, q)) == ConversionStatus::ok &&
            (s = read_vec(b, v)) == ConversionStatus::ok)
          write_vec(out, q.rotate(v));
        break;
      case Op::slerp:
        if ((s = read_quat(a, j.order, j.normalize, q)) == ConversionStatus::ok &&
            (s = read_quat(b, j.order, j.normalize, q1)) == ConversionStatus::ok)
          write_quat(out, j.order, UnitQuaternion<double>::slerp(q, q1, j.t));
        break;
      case Op::quat_to_mrp:
        if ((s = read_quat(a, j.order, j.normalize, q)) == ConversionStatus::ok) write_vec(out, mrp_from_quaternion(q));
        break;
      case Op::normalize_quat:  // the job normalizes (batch::normalize_quat)
        if ((s = read_quat(a, j.order, j.normalize, q)) == ConversionStatus::ok) write_quat(out, j.order, q);
        break;
      case Op::canonical_quat:
        if ((s = read_quat(a, j.order, j.normalize, q)) == ConversionStatus::ok) write_quat(out, j.order, q.canonical());
        break;
      case Op::quat_to_angle:
        if ((s = read_quat(a, j.order, j.normalize, q)) == ConversionStatus::ok) out[0] = q.angle();
        break;
      case Op::uniform_to_quat: {  // not reached: the lanes clear every element
        const Eigen::Vector4d c = detail::shoemake_quat<double>(V3(a[0], a[1], a[2]));
        write_quat(out, j.order, UnitQuaternion<double>::make_unchecked(Quaterniond::from_wxyz(c[0], c[1], c[2], c[3])));
        break;
      }
      case Op::mrp_to_quat:
        if ((s = read_vec(a, v)) == ConversionStatus::ok) write_quat(out, j.order, mrp_to_quaternion(v));
        break;
    }
  } catch (const invalid_input&) {
    // What remains after the checks above: a rotation vector (or slerp's t times the angle)
    // whose length overflows or is too long to reduce modulo 2π.
    s = ConversionStatus::overflow;
  }
  if (s != ConversionStatus::ok)
    for (int k = 0; k < wo; ++k) out[k] = nan;
  return s;
}

}  // namespace rotkit::batch::engine
