// rotkit internals: the numeric kernels behind the public types (not part of the API).
//
// Quaternions here are plain 4-vectors in (w, x, y, z) order, matrices plain Eigen 3x3.
// The public types validate; these functions assume valid input and are written for
// accuracy first (every formula avoids cancellation in the regime where it is used).
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "numeric.hpp"

namespace rotkit::detail {

template <typename T>
using Vec3 = Eigen::Matrix<T, 3, 1>;
template <typename T>
using Vec4 = Eigen::Matrix<T, 4, 1>;
template <typename T>
using Mat3 = Eigen::Matrix<T, 3, 3>;

/// Hamilton product of (w, x, y, z) quaternions.
template <typename T>
Vec4<T> quat_mul(const Vec4<T>& a, const Vec4<T>& b) {
  return Vec4<T>(a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
                 a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
                 a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
                 a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]);
}

/// R(q) for a unit quaternion (Hamilton, active: R v = q v q*). CONVENTIONS §4.
/// The factor is 2/‖q‖² rather than 2, so the result is the rotation of q/‖q‖: a unit
/// quaternion is only unit to within unit_norm_tolerance (128 eps), and with the factor 2 the
/// matrix's defect max|RᵀR − I| would be 4(‖q‖ − 1), beyond orthonormality_tolerance.
/// Built-in floating-point T is computed in wide_t<T> and rounded once (numeric.hpp), so
/// every entry is within ~0.5 ulp of the exact R(q/‖q‖).
template <typename T>
Mat3<T> quat_to_matrix(const Vec4<T>& q) {
  // Plain W scalars, each entry rounded to T once: going through Eigen matrices of long
  // double instead cost ~8x the time of this whole function.
  using W = wide_t<T>;
  const W w = q[0], x = q[1], y = q[2], z = q[3];
  const W xx = x * x, yy = y * y, zz = z * z;
  const W xy = x * y, xz = x * z, yz = y * z, wx = w * x, wy = w * y, wz = w * z;
  const W s = W(2) / (w * w + xx + yy + zz);
  Mat3<T> R;
  R(0, 0) = T(1 - s * (yy + zz));
  R(0, 1) = T(s * (xy - wz));
  R(0, 2) = T(s * (xz + wy));
  R(1, 0) = T(s * (xy + wz));
  R(1, 1) = T(1 - s * (xx + zz));
  R(1, 2) = T(s * (yz - wx));
  R(2, 0) = T(s * (xz - wy));
  R(2, 1) = T(s * (yz + wx));
  R(2, 2) = T(1 - s * (xx + yy));
  return R;
}

/// Canonical sign (CONVENTIONS §4): w >= 0; if w == 0, the first non-zero of x, y, z > 0.
template <typename T>
Vec4<T> quat_canonical(const Vec4<T>& q) {
  for (int i = 0; i < 4; ++i) {
    const auto v = value_of(q[i]);
    if (v > 0) return q;
    if (v < 0) return -q;
  }
  return q;
}

/// Euclidean norm of a 4-vector without overflow or underflow (exact power-of-two scaling
/// when the squared norm would leave the normal range).
template <typename T>
T norm4(const Vec4<T>& q) {
  using std::sqrt;
  using R = real_t<T>;
  const T n2 = q.squaredNorm();
  const R v = value_of(n2);
  if (v > std::numeric_limits<R>::min() / eps<T>() && v < std::numeric_limits<R>::max() / 8) {
    return sqrt(n2);
  }
  R m = 0;
  for (int i = 0; i < 4; ++i) m = std::fmax(m, std::fabs(value_of(q[i])));
  if (m == 0 || !std::isfinite(m)) return sqrt(n2);
  int e = 0;
  std::frexp(m, &e);
  Vec4<T> s;
  for (int i = 0; i < 4; ++i) s[i] = times_pow2(q[i], -e);  // largest component in [0.5, 1)
  return times_pow2(T(sqrt(s.squaredNorm())), e);
}

/// q / ‖q‖ for a non-zero finite q, exact in range (tiny and huge quaternions included).
template <typename T>
Vec4<T> quat_normalized(const Vec4<T>& q) {
  using std::sqrt;
  using R = real_t<T>;
  const T n2 = q.squaredNorm();
  const R v = value_of(n2);
  if (v > std::numeric_limits<R>::min() / eps<T>() && v < std::numeric_limits<R>::max() / 8) {
    return q / sqrt(n2);
  }
  R m = 0;
  for (int i = 0; i < 4; ++i) m = std::fmax(m, std::fabs(value_of(q[i])));
  int e = 0;
  std::frexp(m, &e);
  Vec4<T> s;
  for (int i = 0; i < 4; ++i) s[i] = times_pow2(q[i], -e);  // largest component in [0.5, 1)
  return s / sqrt(s.squaredNorm());
}

/// Unit quaternion of a rotation matrix (Shepperd's four-branch method): the branch is the
/// largest of 4w², 4x², 4y², 4z², so the square root is taken of a number >= 1 and the
/// three other components come from off-diagonal sums or differences divided by it. This is
/// accurate for every angle, including exactly π. Result is canonical and normalized.
/// Built-in floating-point T is computed in wide_t<T> and rounded once (numeric.hpp).
template <typename T>
Vec4<T> matrix_to_quat(const Mat3<T>& R) {
  using std::sqrt;
  // Plain W scalars (Eigen matrices of long double are several times slower), one rounding
  // of each component at the end.
  using W = wide_t<T>;
  const auto r = [&R](int i, int j) { return W(R(i, j)); };
  const W t = r(0, 0) + r(1, 1) + r(2, 2);
  const auto tv = value_of(t);  // W: its own declaration (clang rejects one auto deduced as two types)
  const auto d0 = value_of(R(0, 0)), d1 = value_of(R(1, 1)), d2 = value_of(R(2, 2));
  W w, x, y, z;
  if (tv >= d0 && tv >= d1 && tv >= d2) {
    const W h = sqrt(1 + t);  // 2|w|
    const W s = W(0.5) / h;
    w = W(0.5) * h, x = (r(2, 1) - r(1, 2)) * s, y = (r(0, 2) - r(2, 0)) * s, z = (r(1, 0) - r(0, 1)) * s;
  } else if (d0 >= d1 && d0 >= d2) {
    const W h = sqrt((1 + r(0, 0)) - (r(1, 1) + r(2, 2)));  // 2|x|
    const W s = W(0.5) / h;
    w = (r(2, 1) - r(1, 2)) * s, x = W(0.5) * h, y = (r(0, 1) + r(1, 0)) * s, z = (r(0, 2) + r(2, 0)) * s;
  } else if (d1 >= d2) {
    const W h = sqrt((1 + r(1, 1)) - (r(0, 0) + r(2, 2)));  // 2|y|
    const W s = W(0.5) / h;
    w = (r(0, 2) - r(2, 0)) * s, x = (r(0, 1) + r(1, 0)) * s, y = W(0.5) * h, z = (r(1, 2) + r(2, 1)) * s;
  } else {
    const W h = sqrt((1 + r(2, 2)) - (r(0, 0) + r(1, 1)));  // 2|z|
    const W s = W(0.5) / h;
    w = (r(1, 0) - r(0, 1)) * s, x = (r(0, 2) + r(2, 0)) * s, y = (r(1, 2) + r(2, 1)) * s, z = W(0.5) * h;
  }
  // The chosen component is >= 1/2, so the norm needs no rescaling.
  const W n = sqrt(w * w + x * x + y * y + z * z);
  return quat_canonical(Vec4<T>(T(w / n), T(x / n), T(y / n), T(z / n)));
}

/// exp: rotation vector r = θ n (radians) -> unit quaternion (cos(θ/2), sin(θ/2) n).
/// sin(θ/2)/θ switches to its Taylor series below θ = 1e-4 (series error < θ⁴/1920 < eps²),
/// so tiny and subnormal rotation vectors keep full relative precision. Built-in
/// floating-point T is computed in wide_t<T> and rounded once (numeric.hpp).
template <typename T>
Vec4<T> rotvec_to_quat(const Vec3<T>& r) {
  using std::cos;
  using std::sin;
  if constexpr (has_wider_v<T>) {
    using W = wide_t<T>;
    return rotvec_to_quat<W>(r.template cast<W>()).template cast<T>();
  }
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

/// Axis-angle -> unit quaternion (cos(θ/2), sin(θ/2) n/‖n‖) for a non-zero finite axis n and
/// any finite angle θ (radians). The axis is divided by its norm (detail::normalize3: exact
/// for tiny and huge axes), so an axis accepted within tolerance rotates by exactly θ, and no
/// product θ·n is formed, so θ = 1e308 or 1e20 is reduced exactly by sin and cos. Built-in
/// floating-point T is computed in wide_t<T> and rounded once (numeric.hpp).
template <typename T>
Vec4<T> axis_angle_to_quat(const Vec3<T>& axis, const T& angle) {
  using std::cos;
  using std::sin;
  if constexpr (has_wider_v<T>) {
    using W = wide_t<T>;
    return axis_angle_to_quat<W>(axis.template cast<W>(), W(angle)).template cast<T>();
  }
  T a = axis[0], b = axis[1], c = axis[2];
  normalize3(a, b, c);
  const T s = sin(angle / 2);
  return Vec4<T>(cos(angle / 2), s * a, s * b, s * c);
}

/// log: unit quaternion -> rotation vector of length in [0, π] (θ = 2 atan2(|v|, |w|)).
/// atan2 keeps full accuracy at every angle; 2 atan2(s, w)/s switches to its series
/// (2/w)(1 − (s/w)²/3) for s/w < 1e-4 so that subnormal vectors stay exact.
/// At exactly π (w = 0) the sign follows the canonical quaternion. The length is clamped
/// so that rounding never makes it exceed π. Built-in floating-point T is computed in
/// wide_t<T> and rounded once by round_rotvec, which keeps the exact length <= π.
template <typename T>
Vec3<T> quat_to_rotvec(const Vec4<T>& q_in);

/// Rounds a rotation vector computed in the wider type W (length <= π in W) to T, keeping
/// its length <= π. Rounding the three components to nearest may lengthen the vector by up
/// to ~ulp(π)/2, so of the nearby roundings (each component up to 2 ulp shorter or 1 ulp
/// longer than nearest) the
/// one closest to rw is taken whose exact length (evaluated in W) is <= pi_hi<T>() (the T
/// nearest below π) and whose length evaluated in T (norm3, and Eigen's norm() that callers
/// use) does not round above it either. If none qualifies, components are stepped one ulp
/// towards zero (the smallest step that suffices, else the largest) until one does. Off π
/// this is plain rounding to nearest; at π it costs ~2e-16 rad.
template <typename T, typename W>
Vec3<T> round_rotvec(const Vec3<W>& rw) {
  if constexpr (std::is_same_v<T, W>) {
    return rw;  // no wider type: nothing to round
  } else {
    const W limit = pi_hi<T>();
    const auto fits = [&](const Vec3<T>& r, W& len) {
      const Vec3<W> c = r.template cast<W>();
      len = norm3(c[0], c[1], c[2]);
      return len <= limit && norm3(r[0], r[1], r[2]) <= pi_hi<T>() && r.norm() <= pi_hi<T>();
    };
    Vec3<T> r = rw.template cast<T>();
    W len = 0;
    if (fits(r, len)) return r;
    // Nearby roundings: each component moved 0, 1 or 2 ulp towards zero or 1 ulp away from
    // it; the closest one to rw that fits wins.
    bool found = false;
    W best_d = 0;
    Vec3<T> best = r;
    const auto moved = [](T v, int k) {  // k > 0: k ulp towards zero; k < 0: away from it
      if (v == 0) return v;
      const T away = v > 0 ? std::numeric_limits<T>::infinity() : -std::numeric_limits<T>::infinity();
      for (; k > 0; --k) v = std::nextafter(v, T(0));
      for (; k < 0; ++k) v = std::nextafter(v, away);
      return v;
    };
    for (int mask = 0; mask < 64; ++mask) {
      Vec3<T> c;
      for (int i = 0; i < 3; ++i) c[i] = moved(r[i], ((mask >> (2 * i)) & 3) - 1);
      W l = 0;
      if (!fits(c, l)) continue;
      const W d = (c.template cast<W>() - rw).squaredNorm();
      if (!found || d < best_d) found = true, best_d = d, best = c;
    }
    if (found) return best;
    for (int it = 0; it < 32 && !fits(r, len); ++it) {
      // Needed shortening; when only the length evaluated in T is too long, a step of the
      // largest component (which moves that evaluation by ~1 ulp) is what helps.
      const W needed = len > limit ? len - limit : std::numeric_limits<W>::infinity();
      int pick = -1, largest = -1;
      W pick_eff = 0, largest_eff = 0;
      for (int i = 0; i < 3; ++i) {
        if (r[i] == 0) continue;
        const W a = std::fabs(W(r[i]));
        const W eff = a * (a - std::fabs(W(std::nextafter(r[i], T(0))))) / len;  // shortening of |r|
        if (eff >= needed && (pick < 0 || eff < pick_eff)) pick = i, pick_eff = eff;
        if (largest < 0 || eff > largest_eff) largest = i, largest_eff = eff;
      }
      const int m = pick >= 0 ? pick : largest;
      if (m < 0) break;
      r[m] = std::nextafter(r[m], T(0));
    }
    return r;
  }
}

template <typename T>
Vec3<T> quat_to_rotvec(const Vec4<T>& q_in) {
  using std::atan2;
  using std::sqrt;
  using R = real_t<T>;
  if constexpr (has_wider_v<T>) {
    using W = wide_t<T>;
    return round_rotvec<T, W>(quat_to_rotvec<W>(q_in.template cast<W>()));
  }
  const Vec4<T> q = quat_canonical(q_in);
  const T w = q[0];
  const T s = norm3(q[1], q[2], q[3]);
  if (value_of(s) == 0) return Vec3<T>::Zero();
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
  return r;
}

}  // namespace rotkit::detail
