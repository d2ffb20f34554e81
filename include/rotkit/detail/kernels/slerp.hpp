// rotkit kernels: spherical linear interpolation q0 ⊗ (q0* ⊗ q1)^t (CONVENTIONS §4).
#pragma once

#include <limits>

#include "inline.hpp"
#include "lane.hpp"
#include "norm.hpp"
#include "precision.hpp"
#include "quaternion.hpp"
#include "rotation_vector.hpp"
#include "types.hpp"

namespace rotkit::detail {

/// Does the shorter arc from q0 to q1 pass through −q1 (q0 · q1 < 0)? Decided in the caller's
/// scalar, before widening, so that the arc does not depend on the working type; the dot
/// product in one written-out order, (w0w1 + x0x1) + (y0y1 + z0z1), so that the scalar API and
/// the batch engine's lanes take the same arc where q0 · q1 is within rounding of 0 (distance
/// π, where both arcs are shortest). Lane-generic (a mask; bool for scalars).
template <typename T>
ROTKIT_KERNEL_INLINE auto slerp_flips(const Vec4<T>& q0, const Vec4<T>& q1) {
  return (q0[0] * q1[0] + q0[1] * q1[1]) + (q0[2] * q1[2] + q0[3] * q1[3]) < T(0);
}

/// The slerp result and the tangent t · log(q0* ⊗ q1) it was formed from (the caller checks
/// the tangent: t times the angle can overflow, or be too long to reduce modulo 2π).
template <typename T>
struct SlerpResult {
  Vec3<T> tangent;
  Vec4<T> q;
};

template <typename T, typename W>
SlerpResult<T> narrow(const SlerpResult<W>& s) {
  return {narrow<T>(s.tangent), narrow<T>(s.q)};
}

/// Σ ± a_i b_i of four products with double-length b, double-length (Dot2: each product
/// exact by TwoProd, the heads summed by TwoSum, the tails added; error ~2^-2p·Σ|a_i b_i|).
template <typename L>
ROTKIT_KERNEL_INLINE DD<L> dot4_dd(const L (&a)[4], const DD<L> (&b)[4]) {
  DD<L> s = dd_mul(b[0], a[0]);
  for (int i = 1; i < 4; ++i) s = dd_add(s, dd_mul(b[i], a[i]));
  return s;
}

/// The Hamilton product a ⊗ b of a plain and a double-length quaternion, double-length.
template <typename L>
ROTKIT_KERNEL_INLINE void quat_mul_dd(const Vec4<L>& a, const DD<L> (&b)[4], DD<L> (&p)[4]) {
  const DD<L> nb[4] = {dd_neg(b[0]), dd_neg(b[1]), dd_neg(b[2]), dd_neg(b[3])};
  const L aw[4] = {a[0], a[1], a[2], a[3]};
  const DD<L> pw[4] = {b[0], nb[1], nb[2], nb[3]}, px[4] = {b[1], b[0], b[3], nb[2]}, py[4] = {b[2], nb[3], b[0], b[1]},
              pz[4] = {b[3], b[2], nb[1], b[0]};
  p[0] = dot4_dd(aw, pw);
  p[1] = dot4_dd(aw, px);
  p[2] = dot4_dd(aw, py);
  p[3] = dot4_dd(aw, pz);
}

/// Slerp along the shorter arc (q1 replaced by −q1 where `flip`): q0 ⊗ e with
/// e = exp(t log d) = (cos tφ, sin tφ · v/|v|), d = q0* ⊗ q1 = (w, v), φ = atan2(|v|, w).
///
/// Accuracy (target 5e-16 rad; done plainly, the roundings of d, log, the scaling by t, exp,
/// the product and the normalization added up to 1e-15): d is kept double-length (its
/// products exact), φ and 2φ/|v| come from quat_log_parts (double-length, the near-π regime
/// exact), tφ is double-length and sin, cos of its head are corrected by its tail, the
/// factor sin(tφ)/|v| is a corrected quotient, and q0 ⊗ e is formed with exact products and
/// normalized by a double-length correction, so the result is rounded once per component. What is
/// left is the error of sin/cos (<= 1 ulp) and that final rounding. For |v| < 1e-4 w the
/// factor is sinc(tφ)·t·k/2 with k = 2φ/|v| from its series (no 0/0 at q1 = ±q0).
/// Lane-generic: `flip` is the lane's mask (bool for scalars).
template <typename T, typename M>
ROTKIT_KERNEL_INLINE SlerpResult<T> slerp(const Vec4<T>& a, const Vec4<T>& b_in, const T& t, const M& flip) {
  using O = lane_ops<T>;
  const Vec4<T> b(O::select(flip, T(-b_in[0]), b_in[0]), O::select(flip, T(-b_in[1]), b_in[1]),
                  O::select(flip, T(-b_in[2]), b_in[2]), O::select(flip, T(-b_in[3]), b_in[3]));
  const DD<T> bd[4] = {{b[0], T(0)}, {b[1], T(0)}, {b[2], T(0)}, {b[3], T(0)}};
  DD<T> d[4];
  quat_mul_dd<T>(quat_conjugate<T>(a), bd, d);
  const DD<T> v[3] = {d[1], d[2], d[3]};
  const LogParts<T> lp = quat_log_parts(d[0], v);
  SlerpResult<T> out;
  for (int i = 0; i < 3; ++i) out.tangent[i] = (lp.k.hi * t) * v[i].hi;
  // sin and cos of tφ, from its head and corrected by its tail: to first order where the
  // tail is below 2^-30 (|tφ| < 2^22), else (extrapolation far beyond [0, 1]) by the
  // angle-sum formulas with the tail's own sine and cosine.
  const DD<T> tphi = dd_mul(lp.phi, t);
  T sn, cs;
  O::sincos(tphi.hi, sn, cs);
  DD<T> sin_t{sn, cs * tphi.lo}, cos_t{cs, T(-sn * tphi.lo)};
  const auto far = O::abs(tphi.hi) > T(0x1p22);
  if (O::any(far)) {
    T sl, cl;
    O::sincos(tphi.lo, sl, cl);
    sin_t = dd_select(far, DD<T>{T(sn * cl + cs * sl), T(0)}, sin_t);
    cos_t = dd_select(far, DD<T>{T(cs * cl - sn * sl), T(0)}, cos_t);
  }
  const DD<T>& e0 = cos_t;
  // K = sin(tφ)/|v|.
  const DD<T>& s = lp.s;
  const auto tiny = s.hi < T(1e-4) * d[0].hi;
  const auto zero = s.hi == T(0);
  DD<T> K = dd_div(sin_t, DD<T>{O::select(zero, T(1), s.hi), s.lo});
  if (O::any(tiny)) {
    const T x = tphi.hi, x2 = x * x;
    const auto small = O::abs(x) < T(1e-4);
    const T sinc = O::select(small, T(T(1) + x2 * (x2 / T(120) - T(1) / T(6))), T(sin_t.hi / O::select(small, T(1), x)));
    K = dd_select(tiny, dd_mul(dd_mul(lp.k, T(t * T(0.5))), sinc), K);
  }
  const DD<T> e[4] = {e0, dd_mul(K, v[0]), dd_mul(K, v[1]), dd_mul(K, v[2])};
  DD<T> p[4];
  quat_mul_dd<T>(a, e, p);
  // p/‖p‖ with ‖p‖² = 1 + δ (δ double-length; |δ| ~ the inputs' norm defects, < 2^-26 for
  // unit quaternions): p (1 − δ/2 + 3δ²/8), truncation < δ³, so each component is rounded
  // once with no quotient; farther from unit, a corrected quotient by the double-length norm.
  const DD<T> n2 = dd_sum_of_squares(p);
  const T delta = (n2.hi - T(1)) + n2.lo;
  const auto near_unit = O::abs(delta) < T(0x1p-26);
  const T c = delta * (T(0.5) - T(0.375) * delta);
  for (int i = 0; i < 4; ++i) out.q[i] = p[i].hi + (p[i].lo - p[i].hi * c);
  if (!O::all(near_unit)) {
    const DD<T> n = dd_sqrt(n2);
    const T inv = T(1) / n.hi;
    for (int i = 0; i < 4; ++i) out.q[i] = O::select(near_unit, out.q[i], dd_value(dd_div_inv(p[i], n, inv)));
  }
  return out;
}

/// Slerp results the lanes do not take (the batch engine's element path does, through
/// UnitQuaternion::slerp): a tangent t · log(q0* ⊗ q1) longer than 1024 rad (t times the angle
/// must stay in the kernels' single-length range; beyond, the scalar API checks and reduces it),
/// or a result whose squared norm is off 1 by more than 4 eps (the scalar API's safety net
/// renormalizes it). NaN lanes need the scalar path.
template <typename L>
ROTKIT_KERNEL_INLINE auto slerp_needs_scalar(const SlerpResult<L>& s) {
  using O = lane_ops<L>;
  const L len2 = sum_of_squares(s.tangent), n2 = sum_of_squares(s.q);
  return O::lnot(O::land(len2 <= L(1024.0 * 1024.0),
                         O::abs(n2 - L(1)) <= L(4 * std::numeric_limits<lane_real_t<L>>::epsilon())));
}

}  // namespace rotkit::detail
