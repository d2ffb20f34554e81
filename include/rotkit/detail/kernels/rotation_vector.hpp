// rotkit kernels: exp and log of SO(3) — rotation vectors and axis-angle (CONVENTIONS §5).
//
// Lane-generic (kernels/lane.hpp): the regimes (tiny angles, near π) are masks and blends.
// The one regime that stays scalar is a rotation vector longer than 1024 rad, whose length
// needs a triple-length norm to be reduced modulo 2π (rotvec_is_long; the built-in scalars take
// that path themselves, and rotvec_needs_scalar sends such vectors off the batch engine's lanes).
#pragma once

#include <cmath>
#include <limits>
#include <type_traits>

#include "../numeric.hpp"
#include "degrees.hpp"
#include "inline.hpp"
#include "lane.hpp"
#include "norm.hpp"
#include "precision.hpp"
#include "quaternion.hpp"
#include "types.hpp"

namespace rotkit::detail {

/// Rotation vectors of the long regime: longer than 1024 rad (or with an overflowing length).
/// NaN compares false.
template <typename L>
ROTKIT_KERNEL_INLINE auto rotvec_is_long(const Vec3<L>& r) {
  return sum_of_squares(r) > L(1024.0 * 1024.0);
}

/// Rotation vectors that the lanes do not take (the batch engine's element path does): not
/// finite, of the long regime (rotvec_is_long: scalar only), or non-zero with a squared length
/// below 1e-280 — the lanes take a squared length only where it is normal, so no rescaling is
/// needed. NaN lanes need the scalar path.
template <typename L>
ROTKIT_KERNEL_INLINE auto rotvec_needs_scalar(const Vec3<L>& r) {
  using O = lane_ops<L>;
  const L n2 = sum_of_squares(r);
  const auto zero = O::land(O::land(r[0] == L(0), r[1] == L(0)), r[2] == L(0));
  return O::lnot(O::land(n2 <= L(1024.0 * 1024.0), O::lor(n2 > L(1e-280), zero)));
}

/// exp of a long rotation vector (|r| > 1024, built-in scalars): θ modulo 2π needs θ to more
/// than T's precision (one rounding of θ costs eps·θ rad). θ = hi + mid + lo (norm3_long) and
/// the half-angle sine and cosine by the angle-sum formulas, with libm's exact argument
/// reduction of each part.
template <typename T>
Vec4<T> rotvec_to_quat_long(const Vec3<T>& r) {
  T hi, mid, lo;
  norm3_long<T>(r[0], r[1], r[2], hi, mid, lo);
  const T sm = std::sin(mid / 2), cm = std::cos(mid / 2), sl = std::sin(lo / 2), cl = std::cos(lo / 2);
  const T s2 = sm * cl + cm * sl, c2 = cm * cl - sm * sl;  // of (mid + lo)/2
  const T sh = std::sin(hi / 2), ch = std::cos(hi / 2);
  const T k = (sh * c2 + ch * s2) / hi;
  return Vec4<T>(ch * c2 - sh * s2, k * r[0], k * r[1], k * r[2]);
}

/// exp: rotation vector r = θ n (radians) -> unit quaternion (cos(θ/2), sin(θ/2) r/θ).
///
/// Regimes: θ² < 1e-8 (θ < 1e-4): the Taylor series of cos(θ/2) and sin(θ/2)/θ in θ² (their
/// error < θ⁴/1920 < eps² relative), written as 1 + δ and ½ + δ' so that each component is
/// rounded once; θ² may underflow there (it only enters the corrections), so tiny and
/// subnormal vectors keep full relative precision. θ > 1024: rotvec_to_quat_long (scalar
/// only). Otherwise θ is a double-length norm (exact squares, corrected root) and sin, cos of
/// its head are corrected by its tail, so the quaternion's errors are those of sin/cos (<= 1
/// ulp) and one rounding per component.
template <typename T>
ROTKIT_KERNEL_INLINE Vec4<T> rotvec_to_quat(const Vec3<T>& r) {
  using O = lane_ops<T>;
  if constexpr (std::is_floating_point_v<T>) {
    if (rotvec_is_long(r)) return rotvec_to_quat_long(r);
  }
  const DD<T> parts[3] = {{r[0], T(0)}, {r[1], T(0)}, {r[2], T(0)}};
  const DD<T> t2 = dd_sum_of_squares(parts);
  const auto tiny = t2.hi < T(1e-8);
  Vec4<T> q_tiny, q;
  if (O::any(tiny)) {
    const T u = t2.hi;
    const T dw = u * (u / T(384) - T(0.125)), dk = u * (u / T(3840) - T(1) / T(48));
    q_tiny = Vec4<T>(T(1) + dw, T(0.5) * r[0] + dk * r[0], T(0.5) * r[1] + dk * r[1], T(0.5) * r[2] + dk * r[2]);
    if (O::all(tiny)) return q_tiny;
  }
  const DD<T> theta = dd_sqrt(DD<T>{O::select(tiny, T(1), t2.hi), O::select(tiny, T(0), t2.lo)});
  const DD<T> half{theta.hi * T(0.5), theta.lo * T(0.5)};
  T sh, ch;
  O::sincos(half.hi, sh, ch);
  const DD<T> k = dd_div(DD<T>{sh, ch * half.lo}, theta);  // sin(θ/2)/θ
  q = Vec4<T>(ch - sh * half.lo, dd_value(dd_mul(k, r[0])), dd_value(dd_mul(k, r[1])), dd_value(dd_mul(k, r[2])));
  if (O::any(tiny))
    for (int i = 0; i < 4; ++i) q[i] = O::select(tiny, q_tiny[i], q[i]);
  return q;
}

/// Axis-angle -> unit quaternion (cos(θ/2), sin(θ/2) n) for a unit axis n (the public types
/// divide an accepted axis by its norm) and any finite angle θ (radians). No product θ·n is
/// formed, so θ = 1e308 or 1e20 is reduced exactly by sin and cos. Lane-generic.
template <typename T>
ROTKIT_KERNEL_INLINE Vec4<T> axis_angle_to_quat(const Vec3<T>& axis, const T& angle) {
  using O = lane_ops<T>;
  T a = axis[0], b = axis[1], c = axis[2];
  normalize3(a, b, c);
  T s, co;
  O::sincos(T(angle * T(0.5)), s, co);
  return Vec4<T>(co, s * a, s * b, s * c);
}

/// π − pi_hi, exact to below its own last bit for double and float (pi_lo of numeric.hpp is
/// formed as a long double difference: 11 bits of the double tail on x86, 0 where long
/// double is double); long double keeps pi_lo.
template <typename R>
constexpr R pi_tail() {
  if constexpr (std::is_same_v<R, double>) {
    return 0x1.1a62633145c07p-53;
  } else if constexpr (std::is_same_v<R, float>) {
    return static_cast<float>(-0x1.777a5cf72cecep-24);
  } else {
    return pi_lo<R>();
  }
}

/// The parts of the log of a quaternion (w, v): s = |v|, φ = atan2(s, w) (half the angle)
/// and k = 2φ/s (so that r = k v), all double-length.
template <typename L>
struct LogParts {
  DD<L> s, phi, k;
};

/// log of a quaternion given as double-length components (w, v), of any positive scale
/// (the log does not depend on it) with w >= 0 up to rounding; the scale must keep w² + |v|²
/// in the normal range (callers scale by norm_scale).
///
/// |v| is a double-length norm of v scaled by its own power of two (so a tiny v next to
/// w ≈ 1 keeps it). φ comes from one atan2 per regime: atan2(s, w) where s <= w (φ <= π/4),
/// and π/2 − atan2(w, s) otherwise with π/2 double-length, so near π the angle is exact up
/// to the small atan2 (whose error, <= 1 ulp, is then ~1e-17 rad instead of ulp(π/2)); the
/// tails of s and w enter through the derivatives of atan2. k = 2φ/s by a corrected
/// quotient. For s < 1e-4 w, k = (2/w)(1 − u²/3 + u⁴/5), u = s/w (error < u⁶/7 < eps²), so
/// no 0/0 and subnormal vectors stay exact (u² may underflow there: it is a correction).
template <typename L>
ROTKIT_KERNEL_INLINE LogParts<L> quat_log_parts(const DD<L>& w, const DD<L> (&v)[3]) {
  using O = lane_ops<L>;
  using R = lane_real_t<L>;
  const L fv = norm_scale(max_abs3(v[0].hi, v[1].hi, v[2].hi));
  const DD<L> vs[3] = {{v[0].hi * fv, v[0].lo * fv}, {v[1].hi * fv, v[1].lo * fv}, {v[2].hi * fv, v[2].lo * fv}};
  const DD<L> s2 = dd_sum_of_squares(vs);
  const auto zero = s2.hi == L(0);
  const DD<L> ss = dd_sqrt(DD<L>{O::select(zero, L(1), s2.hi), O::select(zero, L(0), s2.lo)});
  const DD<L> s{O::select(zero, L(0), L(ss.hi / fv)), O::select(zero, L(0), L(ss.lo / fv))};
  const auto tiny = s.hi < L(1e-4) * w.hi;
  LogParts<L> out;
  out.s = s;
  // φ, both regimes from one atan2.
  const auto far = s.hi > w.hi;  // beyond a quarter turn: φ = π/2 − atan2(w, s)
  const L a = O::atan2(O::select(far, w.hi, s.hi), O::select(far, s.hi, w.hi));
  const L n2 = w.hi * w.hi + s.hi * s.hi;
  const L d = (w.hi * s.lo - s.hi * w.lo) / n2;  // dφ from the tails: (w ds − s dw)/(w² + s²)
  DD<L> phi_far = dd_sum(L(pi_hi<R>() / 2), L(-a));
  phi_far.lo += L(pi_tail<R>() / 2) + d;
  out.phi = dd_select(far, phi_far, DD<L>{a, d});
  // k = 2φ/s, or its series.
  const DD<L> two_phi{L(2) * out.phi.hi, L(2) * out.phi.lo};
  out.k = dd_div(two_phi, DD<L>{O::select(tiny, L(1), s.hi), s.lo});
  if (O::any(tiny)) {
    const L u = s.hi / w.hi, u2 = u * u;
    const DD<L> c = dd_div(DD<L>{L(2), L(0)}, w);
    const DD<L> k_tiny{c.hi, c.lo + c.hi * (u2 * (u2 / L(5) - L(1) / L(3)))};
    out.k = dd_select(tiny, k_tiny, out.k);
  }
  return out;
}

/// r = k v of the log parts, rounded once per component, with |r| kept <= π exactly and as
/// evaluated in the scalar type. Where w < 1e-6 |v| (within ~2e-6 rad of π): an angle
/// 2φ beyond pi_hi (π rounded down) is replaced by pi_hi (costs <= 1.2e-16 rad); then the
/// exact length (double-length sum of exact squares) and the rounded norm are checked
/// against pi_hi, and where rounding the components made either exceed it, one component
/// is stepped 1 ulp towards zero: the one whose step shortens |r| least but enough (else the
/// largest one), repeated until it fits. Off π this is rounding to nearest; at π it costs
/// ~2e-16 rad (a blanket (1 − eps) scaling would cost 7e-16).
template <typename L>
ROTKIT_KERNEL_INLINE Vec3<L> rotvec_from_log(LogParts<L> lp, const DD<L>& w, const DD<L> (&v)[3]) {
  using O = lane_ops<L>;
  using R = lane_real_t<L>;
  const L pi(pi_hi<R>());
  const auto near_pi = w.hi < L(1e-6) * max_abs3(v[0].hi, v[1].hi, v[2].hi);
  const bool any_near = O::any(near_pi);
  if (any_near) {
    const DD<L> theta = dd_renorm(DD<L>{L(2) * lp.phi.hi, L(2) * lp.phi.lo});
    const auto over = O::land(near_pi, O::lor(theta.hi > pi, O::land(theta.hi == pi, theta.lo > L(0))));
    // The clamped k keeps the derivative of the unclamped one (jets; a no-op for values):
    // the clamp moves the value by ~1e-16 rad, the derivative belongs to the formula.
    DD<L> k_pi = dd_div(DD<L>{pi, L(0)}, lp.s);
    k_pi.hi = lane_value(k_pi.hi) + (lp.k.hi - lane_value(lp.k.hi));
    lp.k = dd_select(over, k_pi, lp.k);
  }
  Vec3<L> r(dd_value(dd_mul(lp.k, v[0])), dd_value(dd_mul(lp.k, v[1])), dd_value(dd_mul(lp.k, v[2])));
  if (!any_near) return r;
  const DD<L> pi2 = dd_prod(pi, pi);
  for (int it = 0; it < 6; ++it) {
    const DD<L> parts[3] = {{r[0], L(0)}, {r[1], L(0)}, {r[2], L(0)}};
    const DD<L> l2 = dd_renorm(dd_sum_of_squares(parts));
    const auto exact_over = O::lor(l2.hi > pi2.hi, O::land(l2.hi == pi2.hi, l2.lo > pi2.lo));
    const auto m = O::land(near_pi, O::lor(exact_over, norm3(r[0], r[1], r[2]) > pi));
    if (!O::any(m)) break;
    // The shortening needed (exact length), or "any" when only the rounded norm is too long.
    const L needed = O::select(exact_over, L(((l2.hi - pi2.hi) + (l2.lo - pi2.lo)) / (L(2) * pi)),
                               L(std::numeric_limits<R>::infinity()));
    Vec3<L> down, eff;
    for (int i = 0; i < 3; ++i) {
      down[i] = r[i] - r[i] * L(R(0.75) * eps<R>());  // 1 ulp towards zero
      eff[i] = (r[i] - down[i]) * r[i] / pi;           // how much that shortens |r|
    }
    const auto ok0 = O::land(eff[0] >= needed, eff[0] > L(0)), ok1 = O::land(eff[1] >= needed, eff[1] > L(0)),
               ok2 = O::land(eff[2] >= needed, eff[2] > L(0));
    const auto p0 = O::land(ok0, O::land(O::lor(O::lnot(ok1), eff[0] <= eff[1]), O::lor(O::lnot(ok2), eff[0] <= eff[2])));
    const auto p1 = O::land(O::lnot(p0), O::land(ok1, O::lor(O::lnot(ok2), eff[1] <= eff[2])));
    const auto p2 = O::land(O::lnot(O::lor(p0, p1)), ok2);
    const auto none = O::lnot(O::lor(O::lor(ok0, ok1), ok2));
    const auto g0 = O::land(eff[0] >= eff[1], eff[0] >= eff[2]);
    const auto g1 = O::land(O::lnot(g0), eff[1] >= eff[2]);
    const auto g2 = O::lnot(O::lor(g0, g1));
    const decltype(p0) step[3] = {O::lor(p0, O::land(none, g0)), O::lor(p1, O::land(none, g1)),
                                  O::lor(p2, O::land(none, g2))};
    for (int i = 0; i < 3; ++i) r[i] = O::select(O::land(m, step[i]), down[i], r[i]);
  }
  return r;
}

/// log: unit quaternion -> rotation vector of length in [0, π] (θ = 2 atan2(|v|, |w|), see
/// quat_log_parts for the regimes and rotvec_from_log for the length clamp at π). At exactly
/// π (w = 0) the sign follows the canonical quaternion. Lane-generic, branch-free; any finite
/// non-zero scale of q works (it is brought to the unit range by a power of two first).
template <typename T>
ROTKIT_KERNEL_INLINE RotationVector<T> quat_to_rotvec(const Vec4<T>& q_in) {
  using O = lane_ops<T>;
  const Vec4<T> c = quat_canonical(q_in);
  const T f = norm_scale(O::fmax(O::abs(c[0]), max_abs3(c[1], c[2], c[3])));
  const DD<T> w{c[0] * f, T(0)};
  const DD<T> v[3] = {{c[1] * f, T(0)}, {c[2] * f, T(0)}, {c[3] * f, T(0)}};
  return {rotvec_from_log(quat_log_parts(w, v), w, v)};
}

/// The rotation angle θ = 2 atan2(‖v‖, |w|) ∈ [0, π] of a quaternion (any finite non-zero
/// scale): 2φ of quat_log_parts (φ double-length, one atan2 per regime), rounded once and
/// kept <= pi_hi, so it is the length of quat_to_rotvec's vector to within its rounding.
/// Only |w| and ‖v‖ enter, so no canonical sign is needed. Lane-generic, branch-free.
template <typename T>
ROTKIT_KERNEL_INLINE T quat_to_angle(const Vec4<T>& q) {
  using O = lane_ops<T>;
  using R = lane_real_t<T>;
  const T f = norm_scale(O::fmax(O::abs(q[0]), max_abs3(q[1], q[2], q[3])));
  const DD<T> w{O::abs(q[0]) * f, T(0)};
  const DD<T> v[3] = {{q[1] * f, T(0)}, {q[2] * f, T(0)}, {q[3] * f, T(0)}};
  const DD<T> phi = quat_log_parts(w, v).phi;
  return O::fmin(T(T(2) * phi.hi + T(2) * phi.lo), T(pi_hi<R>()));
}

/// quat_to_rotvec has no input that needs the scalar path.
template <typename L>
constexpr NoLane quat_to_rotvec_needs_scalar(const Vec4<L>& q) {
  (void)q;
  return no_lane<L>();
}

/// exp to a matrix. θ < 1e-4: Rodrigues' R = I + a [r]× + b [r]×² with a = sin θ/θ = 1 + c,
/// b = (1 − cos θ)/θ² by their series, each off-diagonal entry written as ±r_k + (b r_i r_j
/// ∓ c r_k) so it is rounded once (through a quaternion, the tiny vector part would be
/// rounded twice: 4.6e-16 relative against the 2.5e-16 target). Otherwise
/// quat_to_matrix(rotvec_to_quat(r)), both accurate to ~0.5 ulp. Lane-generic.
template <typename T>
ROTKIT_KERNEL_INLINE Mat3<T> rotvec_to_matrix(const Vec3<T>& r) {
  using O = lane_ops<T>;
  if constexpr (std::is_floating_point_v<T>) {
    if (rotvec_is_long(r)) return quat_to_matrix<T>(rotvec_to_quat_long(r));
  }
  const T x = r[0], y = r[1], z = r[2];
  const T xx = x * x, yy = y * y, zz = z * z, t2 = xx + yy + zz;
  const auto tiny = t2 < T(1e-8);
  Mat3<T> Rt;
  if (O::any(tiny)) {
    const T c = t2 * (t2 / T(120) - T(1) / T(6)), b = T(0.5) + t2 * (t2 / T(720) - T(1) / T(24));
    const T bxy = b * x * y, bxz = b * x * z, byz = b * y * z;
    Rt(0, 0) = T(1) - b * (yy + zz);
    Rt(1, 1) = T(1) - b * (xx + zz);
    Rt(2, 2) = T(1) - b * (xx + yy);
    Rt(0, 1) = -z + (bxy - c * z);
    Rt(1, 0) = z + (bxy + c * z);
    Rt(0, 2) = y + (bxz + c * y);
    Rt(2, 0) = -y + (bxz - c * y);
    Rt(1, 2) = -x + (byz - c * x);
    Rt(2, 1) = x + (byz + c * x);
    if (O::all(tiny)) return Rt;
  }
  Mat3<T> R = quat_to_matrix<T>(rotvec_to_quat<T>(r));
  if (O::any(tiny))
    for (int i = 0; i < 9; ++i) R(i) = O::select(tiny, Rt(i), R(i));
  return R;
}

/// Axis-angle to a matrix (Rodrigues through the half-angle quaternion).
template <typename T>
Mat3<T> axis_angle_to_matrix(const Vec3<T>& axis, const T& angle) {
  return quat_to_matrix<T>(axis_angle_to_quat<T>(axis, angle));
}

/// log of a matrix: the log parts of Shepperd's unnormalized double-length Q (quaternion.hpp)
/// directly, so no rounded quaternion lies in between (through matrix_to_quat and
/// quat_to_rotvec: 8.3e-16 rad against the 7e-16 target). Canonical sign from Q's heads
/// (Q's zero components are exact zeros). Lane-generic, branch-free.
template <typename T>
ROTKIT_KERNEL_INLINE RotationVector<T> matrix_to_rotvec(const Mat3<T>& R) {
  DD<T> Q[4];
  shepperd_quat(R, Q);
  const auto flip = quat_canonical_flips(Vec4<T>(Q[0].hi, Q[1].hi, Q[2].hi, Q[3].hi));
  for (int i = 0; i < 4; ++i) Q[i] = dd_select(flip, dd_neg(Q[i]), Q[i]);
  const DD<T> v[3] = {Q[1], Q[2], Q[3]};
  return {rotvec_from_log(quat_log_parts(Q[0], v), Q[0], v)};
}

/// matrix_to_rotvec has no input that needs the scalar path.
template <typename L>
constexpr NoLane matrix_to_rotvec_needs_scalar(const Mat3<L>& R) {
  (void)R;
  return no_lane<L>();
}

/// A rotation vector in degrees reduced by its *length* modulo 360° (never per component,
/// which would change the rotation), converted to radians with length in [0, π]. The length
/// is a triple-length norm (norm3_long: within long_length_relative_error·|r| of the true
/// length), so the reduction is exact to that; `too_long` reports when that error exceeds
/// `max_error_deg` and the vector is not along a coordinate axis (whose length is exact).
/// `overflow`: the length itself is not finite. Called through compute<T> (T = the working
/// type; built-in scalars only); `length_deg` is the rounded length, for messages.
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
  T hi, mid, lo;
  norm3_long<T>(r_deg[0], r_deg[1], r_deg[2], hi, mid, lo);
  out.length_deg = hi;
  if (!std::isfinite(hi)) {
    out.overflow = true;
    return out;
  }
  const int zeros = (r_deg[0] == 0) + (r_deg[1] == 0) + (r_deg[2] == 0);
  const T err = hi * long_length_relative_error<T>();
  if (zeros < 2 && !(err <= max_error_deg)) {
    out.too_long = true;
    return out;
  }
  // Each part reduced exactly (fmod); their sum is in (−1080, 1080) and exact to ~ulp(1080).
  T rem = (std::fmod(hi, T(360)) + std::fmod(mid, T(360))) + std::fmod(lo, T(360));
  while (rem > 180) rem -= 360;
  while (rem <= -180) rem += 360;
  // rem may be negative: the direction then flips, and the length stays <= 180°.
  // rem·(π/180)/|r| with π/180 double-length, so the scale factor is rounded about once.
  const DD<T> k = dd_div(dd_mul(DD<T>{rad_per_deg_hi<T>(), rad_per_deg_lo<T>()}, rem), DD<T>{hi, mid});
  out.r = Vec3<T>(dd_value(dd_mul(k, r_deg[0])), dd_value(dd_mul(k, r_deg[1])), dd_value(dd_mul(k, r_deg[2])));
  return out;
}

/// The length beyond which rotvec_deg_to_rad_reduced reports too_long for an error bound.
template <typename W>
W rotvec_deg_length_limit(W max_error_deg) {
  return max_error_deg / long_length_relative_error<W>();
}

}  // namespace rotkit::detail
