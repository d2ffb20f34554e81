// rotkit kernels: modified Rodrigues parameters (MRP) <-> unit quaternions (CONVENTIONS §5).
//
// p = n tan(θ/4) = v / (1 + w) for the canonical quaternion q = (w, v), w >= 0, so ‖p‖ <= 1;
// back, q = (1 − ‖p‖², 2p) / (1 + ‖p‖²). One kernel per direction, lane-generic and
// branch-free (regimes blended), shared by rodrigues.hpp's scalar functions and the batch
// engine (src/batch/), so the two give the same bits.
#pragma once

#include <limits>

#include "inline.hpp"
#include "lane.hpp"
#include "norm.hpp"
#include "precision.hpp"
#include "types.hpp"

namespace rotkit::detail {

/// The MRP of the unit quaternion q = (w, x, y, z), taken of its canonical representative
/// (w >= 0; at w = 0 the sign of quat_canonical): p = v / (1 + w), ‖p‖ = tan(θ/4) <= 1. The
/// denominator is >= 1, so nothing cancels: each component is one product by ±1 and one
/// quotient (~0.5 ulp beyond the input's own error).
template <typename T>
ROTKIT_KERNEL_INLINE Vec3<T> quat_to_mrp(const Vec4<T>& q) {
  using O = lane_ops<T>;
  const T s = O::select(quat_canonical_flips(q), T(-1), T(1));
  const T d = T(1) + s * q[0];
  return Vec3<T>(s * q[1] / d, s * q[2] / d, s * q[3] / d);
}

/// The shadow −p/‖p‖² of an MRP p ≠ 0 of norm n = ‖p‖ (the same rotation, from −q), formed as
/// −(p/‖p‖)/‖p‖ so that no square over- or underflows.
template <typename T>
ROTKIT_KERNEL_INLINE Vec3<T> mrp_shadow_of(const Vec3<T>& p, const T& n) {
  Vec3<T> u = p;
  normalize3(u[0], u[1], u[2]);
  return Vec3<T>(-u[0] / n, -u[1] / n, -u[2] / n);
}

/// The canonical unit quaternion of any finite MRP p: p with ‖p‖ > 1 is first replaced by its
/// shadow s (the same rotation, ‖s‖ < 1), then q = (1 − ‖s‖², 2s) normalized (the quotient by
/// 1 + ‖s‖² is a normalization, so it is done once, by quat_normalized). ‖p‖ beyond the
/// largest double (the rotation by 4 atan ∞ = 2π) gives the identity.
template <typename T>
ROTKIT_KERNEL_INLINE CanonicalQuat<T> mrp_to_quat(const Vec3<T>& p) {
  using O = lane_ops<T>;
  using R = lane_real_t<T>;
  const T n = norm3(p[0], p[1], p[2]);
  const auto shadow = n > T(1);
  Vec3<T> s = p;
  if (O::any(shadow)) {
    const Vec3<T> t = mrp_shadow_of<T>(p, n);  // NaN for p = 0 in a lane that is no shadow: blended away
    for (int k = 0; k < 3; ++k) s[k] = O::select(shadow, t[k], p[k]);
  }
  const T s2 = sum_of_squares(s);
  Vec4<T> q = quat_normalized<T>(Vec4<T>(T(1) - s2, T(2) * s[0], T(2) * s[1], T(2) * s[2]));
  const auto unbounded = n == T(std::numeric_limits<R>::infinity());
  if (O::any(unbounded))
    for (int k = 0; k < 4; ++k) q[k] = O::select(unbounded, T(k == 0 ? 1 : 0), q[k]);
  return {quat_canonical<T>(q)};
}

}  // namespace rotkit::detail
