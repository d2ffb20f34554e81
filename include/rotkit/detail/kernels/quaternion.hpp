// rotkit kernels: quaternion algebra and quaternion <-> matrix (CONVENTIONS §4).
//
// Quaternions are (w, x, y, z) 4-vectors; the functions assume valid input (the public
// types validate) and are written for accuracy first.
#pragma once

#include <cmath>

#include "../numeric.hpp"
#include "inline.hpp"
#include "lane.hpp"
#include "norm.hpp"
#include "precision.hpp"
#include "types.hpp"

namespace rotkit::detail {

/// Hamilton product of (w, x, y, z) quaternions. Lane-generic, branch-free; plain double
/// (each component a 4-term dot product, within ~2 ulp, the product's accuracy target).
template <typename T>
ROTKIT_KERNEL_INLINE Vec4<T> quat_mul(const Vec4<T>& a, const Vec4<T>& b) {
  return Vec4<T>(a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
                 a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
                 a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
                 a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]);
}

/// Product of two unit quaternions, renormalized when rounding has moved its norm more than
/// 8 eps from 1 (so long chains keep the unit invariant). Lane-generic (the renormalization
/// is blended in where a lane needs it).
template <typename T>
ROTKIT_KERNEL_INLINE Vec4<T> unit_quat_mul(const Vec4<T>& a, const Vec4<T>& b) {
  using O = lane_ops<T>;
  const Vec4<T> p = quat_mul<T>(a, b);
  const T n2 = sum_of_squares(p);
  const auto drift = O::abs(T(n2 - T(1))) > T(8 * eps<lane_real_t<T>>());
  if (!O::any(drift)) return p;
  const T n = O::sqrt(n2);
  return Vec4<T>(O::select(drift, T(p[0] / n), p[0]), O::select(drift, T(p[1] / n), p[1]),
                 O::select(drift, T(p[2] / n), p[2]), O::select(drift, T(p[3] / n), p[3]));
}

/// The conjugate (w, −x, −y, −z).
template <typename T>
Vec4<T> quat_conjugate(const Vec4<T>& q) {
  return Vec4<T>(q[0], -q[1], -q[2], -q[3]);
}

/// Rotates a vector by a unit quaternion: v + 2w (u × v) + 2 u × (u × v), u = (x, y, z).
/// Lane-generic, plain arithmetic (18 multiplications; the cross products written out in
/// Eigen's order, so scalar results are those of u.cross(v)). The intermediates reach ~5|v|,
/// so points with a component beyond 2^1019 are rotated scaled by 2^-4 and scaled back (both
/// exact): the result is finite whenever the rotated point is (1e308 components gave Inf).
template <typename T>
ROTKIT_KERNEL_INLINE Vec3<T> quat_rotate(const Vec4<T>& q, const Vec3<T>& v) {
  using O = lane_ops<T>;
  const auto rotate = [&q](const T& vx, const T& vy, const T& vz) {
    const T ux = q[1], uy = q[2], uz = q[3];
    const T tx = T(2) * (uy * vz - uz * vy), ty = T(2) * (uz * vx - ux * vz), tz = T(2) * (ux * vy - uy * vx);
    return Vec3<T>(vx + q[0] * tx + (uy * tz - uz * ty), vy + q[0] * ty + (uz * tx - ux * tz),
                   vz + q[0] * tz + (ux * ty - uy * tx));
  };
  const auto huge = max_abs3(v[0], v[1], v[2]) > T(0x1p1019);
  if (!O::any(huge)) return rotate(v[0], v[1], v[2]);
  const T down = O::select(huge, T(0x1p-4), T(1)), up = O::select(huge, T(0x1p4), T(1));
  const Vec3<T> r = rotate(v[0] * down, v[1] * down, v[2] * down);
  return Vec3<T>(r[0] * up, r[1] * up, r[2] * up);
}

/// No input of the product needs the scalar path.
template <typename L>
constexpr NoLane quat_mul_needs_scalar(const Vec4<L>& a) {
  (void)a;
  return no_lane<L>();
}

/// Points whose rotation the lanes do not take (the batch engine's element path does): a
/// component beyond 1e150 in magnitude, so that no product of the lanes overflows, or NaN/Inf.
template <typename L>
ROTKIT_KERNEL_INLINE auto quat_rotate_needs_scalar(const Vec3<L>& v) {
  using O = lane_ops<L>;
  return O::lnot(O::land(O::land(O::abs(v[0]) <= L(1e150), O::abs(v[1]) <= L(1e150)), O::abs(v[2]) <= L(1e150)));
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
///
///   R = I + s [[−(y²+z²), xy − wz, xz + wy], [xy + wz, −(x²+z²), yz − wx], [xz − wy, yz + wx, −(x²+y²)]],
///   s = 2/‖q‖².
///
/// The factor is 2/‖q‖² rather than 2, so the result is the rotation of q/‖q‖: a unit
/// quaternion is only unit to within unit_norm_tolerance (128 eps), and with the factor 2 the
/// matrix's defect max|RᵀR − I| would be 4(‖q‖ − 1), beyond orthonormality_tolerance.
///
/// Accuracy (each entry within ~0.5 ulp of the exact R(q/‖q‖)): evaluated plainly, every
/// entry rounds 3–4 times (two products, their sum, the product with s, the difference from
/// 1), which took the rotation error to 2.8e-16 against the 2e-16 target (the one-formula
/// variants of KDL/Ceres, and Kahan's FMA difference of products, still reach 2.1–2.3e-16
/// on the report's 10^5 samples). Here the ten products are exact (TwoProd), their sums and
/// differences double-length (TwoSum), and s is applied without a rounded product: with
/// ‖q‖² = 1 + δ (δ double-length, |δ| < 2^-26 for every quaternion the API accepts),
/// s·a = 2a(1 − δ + δ²) = 2a_hi + 2(a_lo − a_hi(δ − δ²)) (truncation δ³ < 2^-78), so each
/// entry is rounded once: errors ~2^-100 relative plus that final rounding. Quaternions
/// further from unit (batch inputs with Options::normalize) take s = 2/‖q‖² as a corrected
/// quotient and double-length products (quat_to_matrix_general, blended; the same accuracy).
/// Lane-generic, branch-free.
template <typename T>
Mat3<T> quat_to_matrix_general(const Vec4<T>& q);

template <typename T>
ROTKIT_KERNEL_INLINE Mat3<T> quat_to_matrix(const Vec4<T>& q) {
  using O = lane_ops<T>;
  const T w = q[0], x = q[1], y = q[2], z = q[3];
  const DD<T> ww = dd_prod(w, w), xx = dd_prod(x, x), yy = dd_prod(y, y), zz = dd_prod(z, z);
  const DD<T> n2 = dd_add(dd_add(ww, xx), dd_add(yy, zz));
  const T delta = (n2.hi - T(1)) + n2.lo;  // n2.hi − 1 is exact near 1 (Sterbenz)
  const auto near_unit = O::abs(delta) < T(0x1p-26);
  if (!O::any(near_unit)) return quat_to_matrix_general(q);
  const DD<T> xy = dd_prod(x, y), xz = dd_prod(x, z), yz = dd_prod(y, z);
  const DD<T> wx = dd_prod(w, x), wy = dd_prod(w, y), wz = dd_prod(w, z);
  const T e = delta - delta * delta;  // 1/(1 + δ) = 1 − e up to δ³
  const auto off = [e](const DD<T>& a) { return T(2) * a.hi + T(2) * (a.lo - a.hi * e); };  // s·a
  const auto diag = [e](const DD<T>& a) {  // 1 − s·a
    DD<T> d = dd_sum(T(1), T(T(-2) * a.hi));
    d.lo -= T(2) * (a.lo - a.hi * e);
    return dd_value(d);
  };
  Mat3<T> R;
  R(0, 0) = diag(dd_add(yy, zz));
  R(0, 1) = off(dd_add(xy, dd_neg(wz)));
  R(0, 2) = off(dd_add(xz, wy));
  R(1, 0) = off(dd_add(xy, wz));
  R(1, 1) = diag(dd_add(xx, zz));
  R(1, 2) = off(dd_add(yz, dd_neg(wx)));
  R(2, 0) = off(dd_add(xz, dd_neg(wy)));
  R(2, 1) = off(dd_add(yz, wx));
  R(2, 2) = diag(dd_add(xx, yy));
  if (O::all(near_unit)) return R;
  const Mat3<T> G = quat_to_matrix_general(q);
  for (int i = 0; i < 9; ++i) R(i) = O::select(near_unit, R(i), G(i));
  return R;
}

/// quat_to_matrix farther from unit norm (|‖q‖² − 1| >= 2^-26): q scaled by a power of two
/// (exact, so tiny and huge q work) and s = 2/‖q‖² as a corrected quotient, applied by
/// double-length products; the same accuracy.
template <typename T>
Mat3<T> quat_to_matrix_general(const Vec4<T>& q) {
  using O = lane_ops<T>;
  const T f = norm_scale(O::fmax(O::abs(q[0]), max_abs3(q[1], q[2], q[3])));
  const T w = q[0] * f, x = q[1] * f, y = q[2] * f, z = q[3] * f;
  const DD<T> ww = dd_prod(w, w), xx = dd_prod(x, x), yy = dd_prod(y, y), zz = dd_prod(z, z);
  const DD<T> xy = dd_prod(x, y), xz = dd_prod(x, z), yz = dd_prod(y, z);
  const DD<T> wx = dd_prod(w, x), wy = dd_prod(w, y), wz = dd_prod(w, z);
  const DD<T> n2 = dd_add(dd_add(ww, xx), dd_add(yy, zz));
  const T s_hi = T(2) / n2.hi;
  const DD<T> sn = dd_prod(s_hi, n2.hi);
  const DD<T> s{s_hi, (((T(2) - sn.hi) - sn.lo) - s_hi * n2.lo) / n2.hi};  // 2 − sn.hi is exact
  const auto off = [&s](const DD<T>& a) { return dd_value(dd_mul(a, s)); };
  const auto diag = [&s](const DD<T>& a) {
    const DD<T> u = dd_mul(a, s);
    DD<T> d = dd_sum(T(1), T(-u.hi));
    d.lo -= u.lo;
    return dd_value(d);
  };
  Mat3<T> R;
  R(0, 0) = diag(dd_add(yy, zz));
  R(0, 1) = off(dd_add(xy, dd_neg(wz)));
  R(0, 2) = off(dd_add(xz, wy));
  R(1, 0) = off(dd_add(xy, wz));
  R(1, 1) = diag(dd_add(xx, zz));
  R(1, 2) = off(dd_add(yz, dd_neg(wx)));
  R(2, 0) = off(dd_add(xz, dd_neg(wy)));
  R(2, 1) = off(dd_add(yz, wx));
  R(2, 2) = diag(dd_add(xx, yy));
  return R;
}

/// quat_to_matrix has no input that needs the scalar path (any finite non-zero q is scaled).
template <typename L>
constexpr NoLane quat_to_matrix_needs_scalar(const Vec4<L>& q) {
  return quat_mul_needs_scalar(q);
}

/// Shepperd's quaternion of a rotation matrix, unnormalized: Q = 4 q_k q, with k the branch
/// of the largest of 4w² = 1 + tr R, 4x² = 1 + R00 − R11 − R22, 4y², 4z² (ties: w first, then
/// x, y, z, as the trace and diagonal comparisons below). Q_k = 4 q_k² >= 1, and the three
/// other components are off-diagonal sums or differences (4 q_k q_j), so nothing cancels and
/// no square root or division is needed: Q is exact to ~2^-2p as double-length values (the
/// sums of four and of two matrix entries by TwoSum). The four branches are blended, so the
/// function is branch-free on lanes. Q/‖Q‖ is the quaternion; the log map uses Q directly.
template <typename T>
ROTKIT_KERNEL_INLINE void shepperd_quat(const Mat3<T>& R, DD<T> (&Q)[4]) {
  using O = lane_ops<T>;
  const T d0 = R(0, 0), d1 = R(1, 1), d2 = R(2, 2);
  const T t = d0 + d1 + d2;
  const auto m0 = O::land(O::land(t >= d0, t >= d1), t >= d2);
  const auto m1 = O::land(O::lnot(m0), O::land(d0 >= d1, d0 >= d2));
  const auto m2 = O::land(O::lnot(O::lor(m0, m1)), d1 >= d2);
  const auto m3 = O::lnot(O::lor(O::lor(m0, m1), m2));
  // 4 q_k² = 1 ± R00 ± R11 ± R22 (R_ii with + where i is the branch's axis, all + for w).
  const T e0 = O::select(O::lor(m0, m1), d0, T(-d0)), e1 = O::select(O::lor(m0, m2), d1, T(-d1)),
          e2 = O::select(O::lor(m0, m3), d2, T(-d2));
  const DD<T> h = dd_add(dd_add(dd_sum(T(1), e0), e1), e2);
  const DD<T> a0 = dd_sum(R(2, 1), T(-R(1, 2))), a1 = dd_sum(R(0, 2), T(-R(2, 0))), a2 = dd_sum(R(1, 0), T(-R(0, 1)));
  const DD<T> b0 = dd_sum(R(0, 1), R(1, 0)), b1 = dd_sum(R(0, 2), R(2, 0)), b2 = dd_sum(R(1, 2), R(2, 1));
  // 4 q_k q_j: (w, x) a0, (w, y) a1, (w, z) a2, (x, y) b0, (x, z) b1, (y, z) b2.
  Q[0] = dd_select(m0, h, dd_select(m1, a0, dd_select(m2, a1, a2)));
  Q[1] = dd_select(m1, h, dd_select(m0, a0, dd_select(m2, b0, b1)));
  Q[2] = dd_select(m2, h, dd_select(m0, a1, dd_select(m1, b0, b2)));
  Q[3] = dd_select(m3, h, dd_select(m0, a2, dd_select(m1, b1, b2)));
}

/// Unit quaternion of a rotation matrix: Shepperd's Q (above) divided by its norm. Accurate
/// for every angle, including exactly π; canonical sign.
///
/// Accuracy: plain Shepperd rounds the sum under the square root, the root, the reciprocal,
/// each off-diagonal sum and its product, and then the normalization (4.5e-16 rad against the
/// 4e-16 target). Q is exact here (double-length), ‖Q‖ is a double-length norm (exact squares,
/// one square root with its Newton correction), and each component Q_j/‖Q‖ is one quotient
/// corrected by its exact residual, so the only rounding is the final one of each component
/// (~0.5 ulp). Lane-generic, branch-free.
template <typename T>
ROTKIT_KERNEL_INLINE CanonicalQuat<T> matrix_to_quat(const Mat3<T>& R) {
  DD<T> Q[4];
  shepperd_quat(R, Q);
  const DD<T> n = dd_sqrt(dd_sum_of_squares(Q));
  const T inv = T(1) / n.hi;
  return {quat_canonical<T>(Vec4<T>(dd_value(dd_div_inv(Q[0], n, inv)), dd_value(dd_div_inv(Q[1], n, inv)),
                                    dd_value(dd_div_inv(Q[2], n, inv)), dd_value(dd_div_inv(Q[3], n, inv))))};
}

/// matrix_to_quat has no input that needs the scalar path.
template <typename L>
constexpr NoLane matrix_to_quat_needs_scalar(const Mat3<L>& R) {
  (void)R;
  return no_lane<L>();
}

}  // namespace rotkit::detail
