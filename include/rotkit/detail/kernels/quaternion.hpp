// rotkit kernels: quaternion algebra and quaternion <-> matrix (CONVENTIONS §4).
//
// Quaternions are (w, x, y, z) 4-vectors; the functions assume valid input (the public
// types validate) and are written for accuracy first.
#pragma once

#include <cmath>

#include "../numeric.hpp"
#include "norm.hpp"
#include "precision.hpp"
#include "types.hpp"

namespace rotkit::detail {

/// Hamilton product of (w, x, y, z) quaternions.
template <typename T>
Vec4<T> quat_mul(const Vec4<T>& a, const Vec4<T>& b) {
  return Vec4<T>(a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
                 a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
                 a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
                 a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]);
}

/// Product of two unit quaternions, renormalized when rounding has moved its norm more than
/// 8 eps from 1 (so long chains keep the unit invariant).
template <typename T>
Vec4<T> unit_quat_mul(const Vec4<T>& a, const Vec4<T>& b) {
  using std::sqrt;
  Vec4<T> p = quat_mul<T>(a, b);
  const T n2 = p.squaredNorm();
  if (std::fabs(value_of(n2) - 1) > 8 * eps<T>()) p /= sqrt(n2);
  return p;
}

/// The conjugate (w, −x, −y, −z).
template <typename T>
Vec4<T> quat_conjugate(const Vec4<T>& q) {
  return Vec4<T>(q[0], -q[1], -q[2], -q[3]);
}

/// Rotates a vector by a unit quaternion: v + 2w (u × v) + 2 u × (u × v), u = (x, y, z).
template <typename T>
Vec3<T> quat_rotate(const Vec4<T>& q, const Vec3<T>& v) {
  const Vec3<T> u = q.template tail<3>();
  const Vec3<T> t = 2 * u.cross(v);
  return v + q[0] * t + u.cross(t);
}

/// Rotation angle of a unit quaternion in [0, π]: 2 atan2(‖v‖, |w|).
template <typename T>
T quat_angle(const Vec4<T>& q) {
  using std::abs;
  using std::atan2;
  return 2 * atan2(norm3(q[1], q[2], q[3]), abs(q[0]));
}

/// exp(q) = e^w (cos‖v‖ + sin‖v‖ v/‖v‖) of a general quaternion; sin(a)/a by its series
/// below a = 1e-4, so tiny vector parts stay exact.
template <typename T>
Vec4<T> quat_exp(const Vec4<T>& q) {
  using std::cos;
  using std::exp;
  using std::sin;
  const T a = norm3(q[1], q[2], q[3]);
  const T k = value_of(a) < 1e-4 ? T(1) - a * a / T(6) + a * a * a * a / T(120) : sin(a) / a;
  const T ew = exp(q[0]);
  return Vec4<T>(ew * cos(a), ew * k * q[1], ew * k * q[2], ew * k * q[3]);
}

/// Principal logarithm ln‖q‖ + atan2(‖v‖, w) v/‖v‖ of a non-zero finite quaternion (vector
/// part of length in [0, π]; for a negative real q the axis x is used).
template <typename T>
Vec4<T> quat_log(const Vec4<T>& q) {
  using std::atan2;
  using std::log;
  const T n = norm4<T>(q);
  const T a = norm3(q[1], q[2], q[3]);
  if (value_of(a) == 0) {
    if (value_of(q[0]) > 0) return Vec4<T>(log(n), T(0), T(0), T(0));
    return Vec4<T>(log(n), T(pi_hi<real_t<T>>()), T(0), T(0));
  }
  const T k = atan2(a, q[0]) / a;
  return Vec4<T>(log(n), k * q[1], k * q[2], k * q[3]);
}

/// R(q) for a unit quaternion (Hamilton, active: R v = q v q*). CONVENTIONS §4.
/// The factor is 2/‖q‖² rather than 2, so the result is the rotation of q/‖q‖: a unit
/// quaternion is only unit to within unit_norm_tolerance (128 eps), and with the factor 2 the
/// matrix's defect max|RᵀR − I| would be 4(‖q‖ − 1), beyond orthonormality_tolerance.
/// Called through compute<T>, so every entry is within ~0.5 ulp of the exact R(q/‖q‖).
template <typename T>
Mat3<T> quat_to_matrix(const Vec4<T>& q) {
  const T w = q[0], x = q[1], y = q[2], z = q[3];
  const T xx = x * x, yy = y * y, zz = z * z;
  const T xy = x * y, xz = x * z, yz = y * z, wx = w * x, wy = w * y, wz = w * z;
  const T s = T(2) / (w * w + xx + yy + zz);
  Mat3<T> R;
  R(0, 0) = 1 - s * (yy + zz);
  R(0, 1) = s * (xy - wz);
  R(0, 2) = s * (xz + wy);
  R(1, 0) = s * (xy + wz);
  R(1, 1) = 1 - s * (xx + zz);
  R(1, 2) = s * (yz - wx);
  R(2, 0) = s * (xz - wy);
  R(2, 1) = s * (yz + wx);
  R(2, 2) = 1 - s * (xx + yy);
  return R;
}

/// Unit quaternion of a rotation matrix (Shepperd's four-branch method): the branch is the
/// largest of 4w², 4x², 4y², 4z², so the square root is taken of a number >= 1 and the
/// three other components come from off-diagonal sums or differences divided by it. This is
/// accurate for every angle, including exactly π. Result normalized, canonical sign.
template <typename T>
CanonicalQuat<T> matrix_to_quat(const Mat3<T>& R) {
  using std::sqrt;
  const auto r = [&R](int i, int j) { return R(i, j); };
  const T t = r(0, 0) + r(1, 1) + r(2, 2);
  const auto tv = value_of(t);
  const auto d0 = value_of(R(0, 0)), d1 = value_of(R(1, 1)), d2 = value_of(R(2, 2));
  T w, x, y, z;
  if (tv >= d0 && tv >= d1 && tv >= d2) {
    const T h = sqrt(1 + t);  // 2|w|
    const T s = T(0.5) / h;
    w = T(0.5) * h, x = (r(2, 1) - r(1, 2)) * s, y = (r(0, 2) - r(2, 0)) * s, z = (r(1, 0) - r(0, 1)) * s;
  } else if (d0 >= d1 && d0 >= d2) {
    const T h = sqrt((1 + r(0, 0)) - (r(1, 1) + r(2, 2)));  // 2|x|
    const T s = T(0.5) / h;
    w = (r(2, 1) - r(1, 2)) * s, x = T(0.5) * h, y = (r(0, 1) + r(1, 0)) * s, z = (r(0, 2) + r(2, 0)) * s;
  } else if (d1 >= d2) {
    const T h = sqrt((1 + r(1, 1)) - (r(0, 0) + r(2, 2)));  // 2|y|
    const T s = T(0.5) / h;
    w = (r(0, 2) - r(2, 0)) * s, x = (r(0, 1) + r(1, 0)) * s, y = T(0.5) * h, z = (r(1, 2) + r(2, 1)) * s;
  } else {
    const T h = sqrt((1 + r(2, 2)) - (r(0, 0) + r(1, 1)));  // 2|z|
    const T s = T(0.5) / h;
    w = (r(1, 0) - r(0, 1)) * s, x = (r(0, 2) + r(2, 0)) * s, y = (r(1, 2) + r(2, 1)) * s, z = T(0.5) * h;
  }
  // The chosen component is >= 1/2, so the norm needs no rescaling.
  const T n = sqrt(w * w + x * x + y * y + z * z);
  return {quat_canonical<T>(Vec4<T>(w / n, x / n, y / n, z / n))};
}

}  // namespace rotkit::detail
