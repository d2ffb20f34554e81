// rotkit kernels: exp and log of SO(3) — rotation vectors and axis-angle (CONVENTIONS §5).
#pragma once

#include <cmath>
#include <limits>
#include <type_traits>

#include "../numeric.hpp"
#include "norm.hpp"
#include "precision.hpp"
#include "quaternion.hpp"
#include "types.hpp"

namespace rotkit::detail {

/// exp: rotation vector r = θ n (radians) -> unit quaternion (cos(θ/2), sin(θ/2) n).
/// sin(θ/2)/θ switches to its Taylor series below θ = 1e-4 (series error < θ⁴/1920 < eps²),
/// so tiny and subnormal rotation vectors keep full relative precision. Beyond θ = 1024 the
/// length is taken as a double-length norm, so θ modulo 2π keeps T's precision.
template <typename T>
Vec4<T> rotvec_to_quat(const Vec3<T>& r) {
  using std::cos;
  using std::sin;
  const T theta = norm3(r[0], r[1], r[2]);
  if constexpr (std::is_floating_point_v<T>) {
    if (theta > T(1024)) {
      // A long vector: θ modulo 2π needs θ to more than T's precision (one rounding of θ costs
      // eps·θ rad). θ = hi + lo as a double-length norm, and the half-angle sine and cosine by
      // the angle-sum formulas, with libm's exact argument reduction of each part.
      T hi, lo;
      norm3_dd<T>(r[0], r[1], r[2], hi, lo);
      const T sh = sin(hi / 2), ch = cos(hi / 2), sl = sin(lo / 2), cl = cos(lo / 2);
      const T k = (sh * cl + ch * sl) / hi;
      return Vec4<T>(ch * cl - sh * sl, k * r[0], k * r[1], k * r[2]);
    }
  }
  T k;  // sin(θ/2)/θ
  if (value_of(theta) < 1e-4) {
    const T t2 = theta * theta;
    k = T(0.5) - t2 / T(48) + t2 * t2 / T(3840);
  } else {
    k = sin(theta / 2) / theta;
  }
  return Vec4<T>(cos(theta / 2), k * r[0], k * r[1], k * r[2]);
}

/// Axis-angle -> unit quaternion (cos(θ/2), sin(θ/2) n) for a unit axis n (the public types
/// divide an accepted axis by its norm) and any finite angle θ (radians). No product θ·n is
/// formed, so θ = 1e308 or 1e20 is reduced exactly by sin and cos.
template <typename T>
Vec4<T> axis_angle_to_quat(const Vec3<T>& axis, const T& angle) {
  using std::cos;
  using std::sin;
  T a = axis[0], b = axis[1], c = axis[2];
  normalize3(a, b, c);
  const T s = sin(angle / 2);
  return Vec4<T>(cos(angle / 2), s * a, s * b, s * c);
}

/// log: unit quaternion -> rotation vector of length in [0, π] (θ = 2 atan2(|v|, |w|)).
/// atan2 keeps full accuracy at every angle; 2 atan2(s, w)/s switches to its series
/// (2/w)(1 − (s/w)²/3) for s/w < 1e-4 so that subnormal vectors stay exact.
/// At exactly π (w = 0) the sign follows the canonical quaternion. The length is clamped
/// so that rounding never makes it exceed π (and narrowing keeps it: round_rotvec).
template <typename T>
RotationVector<T> quat_to_rotvec(const Vec4<T>& q_in) {
  using std::atan2;
  using R = real_t<T>;
  const Vec4<T> q = quat_canonical(q_in);
  const T w = q[0];
  const T s = norm3(q[1], q[2], q[3]);
  if (value_of(s) == 0) return {Vec3<T>::Zero()};
  T k;  // θ / s
  if (value_of(s) < 1e-4 * value_of(w)) {
    const T u = s / w;
    k = (T(2) / w) * (1 - u * u / T(3) + u * u * u * u / T(5));
  } else {
    k = 2 * atan2(s, w) / s;
  }
  Vec3<T> r(k * q[1], k * q[2], k * q[3]);
  if (value_of(w) < R(1e-6)) {
    // Within ~2e-6 rad of π: make sure rounding left |r| <= π.
    const T len = norm3(r[0], r[1], r[2]);
    if (value_of(len) > pi_hi<R>()) r *= T(pi_hi<R>()) / len;
    for (int i = 0; i < 3 && value_of(norm3(r[0], r[1], r[2])) > pi_hi<R>(); ++i) {
      r *= T(1 - eps<T>());
    }
  }
  return {r};
}

/// exp to a matrix: R(rotvec_to_quat(r)), both steps in the working type.
template <typename T>
Mat3<T> rotvec_to_matrix(const Vec3<T>& r) {
  return quat_to_matrix<T>(rotvec_to_quat<T>(r));
}

/// Axis-angle to a matrix (Rodrigues through the half-angle quaternion).
template <typename T>
Mat3<T> axis_angle_to_matrix(const Vec3<T>& axis, const T& angle) {
  return quat_to_matrix<T>(axis_angle_to_quat<T>(axis, angle));
}

/// log of a matrix: quat_to_rotvec(matrix_to_quat(R)), both steps in the working type.
template <typename T>
RotationVector<T> matrix_to_rotvec(const Mat3<T>& R) {
  return quat_to_rotvec<T>(matrix_to_quat<T>(R).q);
}

/// A rotation vector in degrees reduced by its *length* modulo 360° (never per component,
/// which would change the rotation), converted to radians with length in [0, π]. The length
/// is a double-length norm (norm3_dd: within ~2^(3 − 2p)·|r| of the true length, p = T's
/// digits), so the reduction is exact to that; `too_long` reports when that error exceeds
/// `max_error_deg` and the vector is not along a coordinate axis (whose length is exact).
/// `overflow`: the length itself is not finite. Called through compute<T> (T = the working
/// type); `length_deg` is the rounded length, for messages.
template <typename T>
struct RotvecDegToRad {
  Vec3<T> r;
  T length_deg{0};
  bool too_long = false;
  bool overflow = false;
};

template <typename T, typename W>
RotvecDegToRad<T> narrow(const RotvecDegToRad<W>& x) {
  return {x.r.template cast<T>(), T(x.length_deg), x.too_long, x.overflow};
}

template <typename T>
RotvecDegToRad<T> rotvec_deg_to_rad_reduced(const Vec3<T>& r_deg, const T& max_error_deg) {
  RotvecDegToRad<T> out;
  T hi, lo;
  norm3_dd<T>(r_deg[0], r_deg[1], r_deg[2], hi, lo);
  out.length_deg = hi;
  if (!std::isfinite(hi)) {
    out.overflow = true;
    return out;
  }
  const int zeros = (r_deg[0] == 0) + (r_deg[1] == 0) + (r_deg[2] == 0);
  const T err = std::ldexp(hi, 3 - 2 * std::numeric_limits<T>::digits);
  if (zeros < 2 && !(err <= max_error_deg)) {
    out.too_long = true;
    return out;
  }
  T rem = std::fmod(hi, T(360)) + std::fmod(lo, T(360));  // in (−360, 720)
  if (rem > 180) rem -= 360;
  if (rem > 180) rem -= 360;
  if (rem <= -180) rem += 360;
  // rem may be negative: the direction then flips, and the length stays <= 180°.
  const T k = rem * T(3.14159265358979323846264338327950288L / 180.0L) / hi;
  out.r = Vec3<T>(r_deg[0] * k, r_deg[1] * k, r_deg[2] * k);
  return out;
}

/// The length beyond which rotvec_deg_to_rad_reduced reports too_long for an error bound.
template <typename W>
W rotvec_deg_length_limit(W max_error_deg) {
  return max_error_deg / std::ldexp(W(1), 3 - 2 * std::numeric_limits<W>::digits);
}

}  // namespace rotkit::detail
