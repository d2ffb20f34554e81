// rotkit kernels: Euler angles in all 24 conventions (CONVENTIONS §2) — composition to a
// matrix or quaternion, and extraction from either.
//
// A sequence is given as plain data (EulerAxes: three axes 0..2 and intrinsic or not). It is
// reduced to intrinsic form R = R_i(α) R_j(β) R_l(γ) with l = i (proper Euler) or l = k
// (Tait–Bryan), k = 3 − i − j (IntrinsicAxes; the batch engine computes it once per call and
// passes it to the overloads that take it).
//
// Every kernel is a template on the lane type L (lane.hpp): the scalar API runs it on one
// double (float computes in double), the batch engine on SIMD batches. The sequence is the
// same for every lane, so branching on it (proper or Tait–Bryan, the axis permutation, eps) is
// plain `if`; everything that depends on a value (gimbal lock, which half of the lock, the
// octant of an atan2) is a mask and a blend.
//
// Extraction from a quaternion uses the direct method of Bernardes & Viollet, "Quaternion to
// Euler angles conversion: a direct, general and computationally efficient method", PLoS ONE
// 17(11), 2022: a Tait–Bryan sequence i-j-k is turned into the proper sequence i-j-i by a
// quarter turn about j, and the outer angles come from the half-sum and half-difference
// angles, so they stay accurate arbitrarily close to the lock. Extraction from a matrix
// computes the first angle from one column and the third from the residual rotation
// R_i(α)ᵀ R, so the rotation is reproduced exactly even where the angles are ill-conditioned.
// Both end in euler_solution / euler_lock_solution (the one place the lock policy is applied).
//
// Accuracy without a wider type: every extraction angle is one atan2_compensated (angle.hpp:
// within ~2^-60 rad of the atan2 of its arguments), rounded once, of arguments that carry
// their own rounding error where it matters (quaternion path: error-free sums and products),
// so each angle is within ~0.5 ulp of the exact angle of its input plus what the arguments'
// errors contribute; the middle angle near π (target 2.5e-16 rad = 0.56 ulp) needs exactly
// that. The lock test is made against the tolerance of the caller's scalar, so which inputs
// count as locked does not depend on the working type.
#pragma once

#include <cmath>
#include <type_traits>

#include "../numeric.hpp"
#include "angle.hpp"
#include "axis.hpp"
#include "lane.hpp"
#include "precision.hpp"
#include "types.hpp"

namespace rotkit::detail {

/// An Euler sequence as plain data: axis[n] of the n-th rotation as written (0 = x, 1 = y,
/// 2 = z), and whether the rotations are about the moving axes.
struct EulerAxes {
  int axis[3];
  bool intrinsic;
};

// The sequence in intrinsic form, eps = +1 if (i, j, k) is cyclic.
struct IntrinsicAxes {
  int i, j, k, eps;
  bool proper;
  bool reversed;  // extrinsic input: user angles are (γ, β, α)
};

inline IntrinsicAxes intrinsic_axes(const EulerAxes& s) {
  IntrinsicAxes a{};
  a.i = s.intrinsic ? s.axis[0] : s.axis[2];
  a.j = s.axis[1];
  a.k = 3 - a.i - a.j;
  a.eps = ((a.j - a.i + 3) % 3 == 1) ? 1 : -1;
  a.proper = s.axis[0] == s.axis[2];
  a.reversed = !s.intrinsic;
  return a;
}

template <typename L>
Vec3<L> user_order(const IntrinsicAxes& ax, const L& alpha, const L& beta, const L& gamma) {
  return ax.reversed ? Vec3<L>(gamma, beta, alpha) : Vec3<L>(alpha, beta, gamma);
}

/// Angles (in the order the sequence is written), the other solution, and the lock flag
/// (a bool for one element, a mask for a SIMD batch).
template <typename L>
struct EulerResult {
  Vec3<L> angles;
  Vec3<L> alternate;
  lane_mask_t<L> gimbal_lock{};
};

/// Narrowing of an extraction: rounded, outer angles kept in (−π, π] (−pi_hi, the rounding
/// of −π + tiny, is reported as +pi_hi exactly as reduce_to_pi does).
template <typename T, typename W>
EulerResult<T> narrow(const EulerResult<W>& s) {
  if constexpr (std::is_same_v<T, W>) {
    return s;
  } else {
    const auto round = [](const Vec3<W>& a) {
      const Vec3<T> r = a.template cast<T>();
      return Vec3<T>(reduce_to_pi<T>(r[0]), r[1] + T(0), reduce_to_pi<T>(r[2]));
    };
    EulerResult<T> out;
    out.angles = round(s.angles);
    out.alternate = round(s.alternate);
    out.gimbal_lock = s.gimbal_lock;
    return out;
  }
}

/// The other solution (α + π, π − β, γ + π) (Tait–Bryan) or (α + π, −β, γ + π) (proper), from
/// intrinsic-order angles.
template <typename L>
Vec3<L> alternate_solution(bool proper, const L& alpha, const L& beta, const L& gamma) {
  using O = lane_ops<L>;
  L b = -beta;
  if (!proper) {
    const L m = quarter_turns_minus<L>(2, O::abs(beta));
    b = blend<L>(L(0) <= beta, m, -m);
  }
  return Vec3<L>(add_pi<L>(alpha), b + L(0), add_pi<L>(gamma));
}

/// The ending of an extraction away from the lock: α, γ already in (−π, π].
template <typename L>
EulerResult<L> euler_solution(const IntrinsicAxes& ax, const L& alpha, const L& beta, const L& gamma) {
  EulerResult<L> out;
  out.gimbal_lock = L(0) < L(0);  // false on every lane
  out.angles = user_order<L>(ax, alpha, beta + L(0), gamma);
  const Vec3<L> alt = alternate_solution<L>(ax.proper, alpha, beta, gamma);
  out.alternate = user_order<L>(ax, alt[0], alt[1], alt[2]);
  return out;
}

/// The ending at gimbal lock: the solution with α = 0 (γ = gamma_if_alpha0) and the one with
/// γ = 0 (α = alpha_if_gamma0), both in (−π, π]; the policy picks which is the answer (zeroing
/// the user's first angle means zeroing the intrinsic third one for extrinsic input).
template <typename L>
EulerResult<L> euler_lock_solution(const IntrinsicAxes& ax, bool zero_first, const L& beta,
                                   const L& gamma_if_alpha0, const L& alpha_if_gamma0) {
  const Vec3<L> s_alpha0 = user_order<L>(ax, L(0), beta + L(0), gamma_if_alpha0);
  const Vec3<L> s_gamma0 = user_order<L>(ax, alpha_if_gamma0, beta + L(0), L(0));
  const bool zero_alpha = zero_first != ax.reversed;
  EulerResult<L> out;
  out.gimbal_lock = L(0) == L(0);  // true on every lane
  out.angles = zero_alpha ? s_alpha0 : s_gamma0;
  out.alternate = zero_alpha ? s_gamma0 : s_alpha0;
  return out;
}

/// `locked` where the mask is set, `free` elsewhere.
template <typename L>
EulerResult<L> blend_solutions(const lane_mask_t<L>& lock, const EulerResult<L>& locked, const EulerResult<L>& free) {
  using O = lane_ops<L>;
  EulerResult<L> out;
  for (int n = 0; n < 3; ++n) {
    out.angles[n] = O::select(lock, locked.angles[n], free.angles[n]);
    out.alternate[n] = O::select(lock, locked.alternate[n], free.alternate[n]);
  }
  out.gimbal_lock = lock;
  return out;
}

/// The rotation matrix of Euler angles (radians, in the order written): intrinsic a-b-c gives
/// R_a(α) R_b(β) R_c(γ), extrinsic R_c(γ) R_b(β) R_a(α). Closed form: one permutation of the
/// xyz / xyx products (three sincos, products rounded as they come: each entry is within
/// ~2 ulp, which the E→R→E targets leave room for).
template <typename L>
Mat3<L> euler_to_matrix(const IntrinsicAxes& ax, const Vec3<L>& angles) {
  using O = lane_ops<L>;
  const L a = ax.reversed ? angles[2] : angles[0];
  const L b = angles[1];
  const L g = ax.reversed ? angles[0] : angles[2];
  const L e(ax.eps);
  // R = P M Pᵀ with P e_x = e_i, P e_y = e_j, P e_z = e_k, and the angles' signs flipped
  // when P is a reflection (eps = −1): rotations conjugated by P turn the other way.
  L ca, sa, cb, sb, cg, sg;
  O::sincos(a, sa, ca);
  O::sincos(b, sb, cb);
  O::sincos(g, sg, cg);
  sa = e * sa;
  sb = e * sb;
  sg = e * sg;
  Mat3<L> M;
  if (ax.proper) {  // Rx(a) Ry(b) Rx(g)
    const L sacb = sa * cb, cacb = ca * cb;
    M(0, 0) = cb;
    M(0, 1) = sb * sg;
    M(0, 2) = sb * cg;
    M(1, 0) = sa * sb;
    M(1, 1) = ca * cg - sacb * sg;
    M(1, 2) = -ca * sg - sacb * cg;
    M(2, 0) = -ca * sb;
    M(2, 1) = sa * cg + cacb * sg;
    M(2, 2) = cacb * cg - sa * sg;
  } else {  // Rx(a) Ry(b) Rz(g)
    const L sasb = sa * sb, casb = ca * sb;
    M(0, 0) = cb * cg;
    M(0, 1) = -cb * sg;
    M(0, 2) = sb;
    M(1, 0) = ca * sg + sasb * cg;
    M(1, 1) = ca * cg - sasb * sg;
    M(1, 2) = -sa * cb;
    M(2, 0) = sa * sg - casb * cg;
    M(2, 1) = sa * cg + casb * sg;
    M(2, 2) = ca * cb;
  }
  const int p[3] = {ax.i, ax.j, ax.k};
  Mat3<L> R;
  for (int m = 0; m < 3; ++m)
    for (int n = 0; n < 3; ++n) R(p[m], p[n]) = M(m, n);
  return R;
}

template <typename L>
Mat3<L> euler_to_matrix(const EulerAxes& seq, const Vec3<L>& angles) {
  return euler_to_matrix<L>(intrinsic_axes(seq), angles);
}

/// Euler angles the lanes do not compose (the batch engine's element path does): an angle
/// beyond 1e9 rad in magnitude, or NaN/Inf — beyond, the C library's exact argument reduction
/// of the scalar sin and cos is used.
template <typename L>
ROTKIT_KERNEL_INLINE auto euler_angles_need_scalar(const Vec3<L>& a) {
  using O = lane_ops<L>;
  return O::lnot(O::land(O::land(O::abs(a[0]) <= L(1e9), O::abs(a[1]) <= L(1e9)), O::abs(a[2]) <= L(1e9)));
}

/// The unit quaternion (w, x, y, z) of Euler angles: the product of the three axis
/// quaternions q_i(α) q_j(β) q_l(γ) in closed form, with c, s the cosines and sines of the
/// half angles (sines signed by eps as in euler_to_matrix, the vector part too):
///   Tait–Bryan: w = ca cb cg − e sa sb sg,  v_i = sa cb cg + e ca sb sg,
///               v_j = ca sb cg − e sa cb sg, v_k = ca cb sg + e sa sb cg;
///   proper:     w = cb (ca cg − sa sg),  v_i = cb (ca sg + sa cg),
///               v_j = sb (ca cg + sa sg), v_k = e sb (sa cg − ca sg).
/// Each component is within ~2 ulp (no accuracy target rests on it beyond the unit tests').
template <typename L>
ROTKIT_KERNEL_INLINE Vec4<L> euler_to_quat(const IntrinsicAxes& ax, const Vec3<L>& angles) {
  using O = lane_ops<L>;
  const L half(0.5);
  const L a = half * (ax.reversed ? angles[2] : angles[0]);
  const L b = half * angles[1];
  const L g = half * (ax.reversed ? angles[0] : angles[2]);
  const L e(ax.eps);
  L ca, sa, cb, sb, cg, sg;
  O::sincos(a, sa, ca);
  O::sincos(b, sb, cb);
  O::sincos(g, sg, cg);
  L w, vi, vj, vk;
  if (ax.proper) {
    w = cb * (ca * cg - sa * sg);
    vi = cb * (ca * sg + sa * cg);
    vj = sb * (ca * cg + sa * sg);
    vk = e * (sb * (sa * cg - ca * sg));
  } else {
    const L cacb = ca * cb, sasb = sa * sb, casb = ca * sb, sacb = sa * cb;
    w = cacb * cg - e * (sasb * sg);
    vi = sacb * cg + e * (casb * sg);
    vj = casb * cg - e * (sacb * sg);
    vk = cacb * sg + e * (sasb * cg);
  }
  Vec4<L> q;
  q[0] = w;
  q[1 + ax.i] = vi;
  q[1 + ax.j] = vj;
  q[1 + ax.k] = vk;
  return q;
}

template <typename L>
Vec4<L> euler_to_quat(const EulerAxes& seq, const Vec3<L>& angles) {
  return euler_to_quat<L>(intrinsic_axes(seq), angles);
}

// Error-free building blocks of the extractions (values hi + lo, see Compensated).
template <typename L>
Compensated<L> exact_sum(const L& a, const L& b) {
  Compensated<L> s;
  lane_two_sum<L>(a, b, s.hi, s.lo);
  return s;
}
template <typename L>
Compensated<L> sum_c(const Compensated<L>& a, const Compensated<L>& b) {
  Compensated<L> s = exact_sum<L>(a.hi, b.hi);
  s.lo = s.lo + (a.lo + b.lo);
  return s;
}
template <typename L>
Compensated<L> neg_c(const Compensated<L>& a) {
  return {-a.hi, -a.lo};
}
template <typename L>
Compensated<L> mul_c(const Compensated<L>& a, const Compensated<L>& b) {
  Compensated<L> p;
  lane_ops<L>::two_prod(a.hi, b.hi, p.hi, p.lo);
  p.lo = p.lo + (a.hi * b.lo + a.lo * b.hi);
  return p;
}
template <typename L>
Compensated<L> twice_c(const Compensated<L>& a) {
  return {a.hi + a.hi, a.lo + a.lo};
}
/// √a of a >= 0, one correction step (exact residual by TwoProd): relative error ~2^-100.
template <typename L>
Compensated<L> sqrt_c(const Compensated<L>& a) {
  using O = lane_ops<L>;
  Compensated<L> r;
  r.hi = O::sqrt(a.hi);
  L p, e;
  O::two_prod(r.hi, r.hi, p, e);
  const L twice = O::select(r.hi == L(0), L(1), r.hi + r.hi);
  r.lo = (((a.hi - p) - e) + a.lo) / twice;  // a.hi − p exact (p within an ulp of a.hi)
  return r;
}

/// √(x² + y²) of plain x, y, compensated (no overflow: matrix entries are <= 1 + tolerance).
template <typename L>
Compensated<L> hypot_c(const L& x, const L& y) {
  const Compensated<L> cx{x, L(0)}, cy{y, L(0)};
  return sqrt_c<L>(sum_c<L>(mul_c<L>(cx, cx), mul_c<L>(cy, cy)));
}

/// Euler angles of a rotation matrix; locked when the lock measure (sin or cos of the middle
/// angle, from the row or column of R that holds it) is <= lock_tol.
///
/// β = atan2(sin, cos) of matrix entries, α from column i (row i for γ after it), γ from the
/// residual rotation R_i(α)ᵀ R (one sincos of the rounded α, so γ absorbs α's rounding and
/// the rotation is reproduced). Near the lock the entries that give β's distance from it are
/// small and exact to their own rounding, so β is within ~0.5 ulp there; at the lock α = 0
/// (or γ = 0) and the other outer angle comes from the residual. The sin (cos) of β is a
/// compensated √ of two squares: rounded, it would move β by up to 0.4 ulp where |sin 2β| ≈ 1,
/// which rounds E→R→E middle angles to the wrong neighbour (measured: 2.2e-16 rad misses);
/// the α and γ arguments are plain products, their ~1 ulp direction error staying within the
/// outer-angle and rotation targets (the rounding of the input entries dominates there).
template <typename L>
EulerResult<L> euler_from_matrix(const Mat3<L>& M, const IntrinsicAxes& ax, bool zero_first, lane_real_t<L> lock_tol) {
  using O = lane_ops<L>;
  const int i = ax.i, j = ax.j, k = ax.k;
  const L e(ax.eps);
  const auto r = [&M](int row, int col) { return M(row, col); };

  Compensated<L> lock_measure, beta_c, alpha_c, rho;
  L alpha_y, alpha_x;  // α = atan2(alpha_y, alpha_x), ρ = √(alpha_y² + alpha_x²)
  if (ax.proper) {
    lock_measure = hypot_c<L>(r(i, j), r(i, k));  // sin β
    beta_c = atan2_compensated<L>(lock_measure, Compensated<L>{r(i, i), L(0)});
    alpha_y = r(j, i), alpha_x = -e * r(k, i);
    rho = hypot_c<L>(r(j, i), r(k, i));
  } else {
    lock_measure = hypot_c<L>(r(j, k), r(k, k));  // cos β
    beta_c = atan2_compensated<L>(Compensated<L>{e * r(i, k), L(0)}, lock_measure);
    alpha_y = -e * r(j, k), alpha_x = r(k, k);
    rho = lock_measure;  // the same squares
  }
  alpha_c = atan2_compensated<L>(alpha_y, alpha_x);
  const L beta = rounded(beta_c) + L(0);
  const auto lock = lock_measure.hi <= L(lock_tol);
  // At the lock α = 0 and γ comes from the residual with it (sin 0 = 0, cos 0 = 1).
  const L alpha_r = rounded(alpha_c);
  const L alpha = O::select(lock, L(0), canonical_pi(alpha_r));
  // sin α and cos α of the rounded α without a library sine: (alpha_y, alpha_x)/ρ is the
  // direction of the exact atan2, and the rounded α differs from it by δ = α − (hi + lo)
  // (minus 2π where canonical_pi turned −π into +π), |δ| <= ~ulp(π)/2, so
  // sin α = s0 + c0 δ and cos α = c0 − s0 δ to ~2^-100 (the δ² terms), with s0, c0 the
  // quotients by ρ = ρ.hi + ρ.lo corrected to first order. + − × ÷ √ only: the same bits on
  // every lane type, so γ's atan2 arguments — and the sign of its y near ±π, the wrap of γ —
  // are the same on every tier (a library sincos differs by an ulp between glibc and SLEEF).
  using R = lane_real_t<L>;
  const auto wrapped = alpha_r <= L(-pi_hi<R>());  // canonical_pi made it +pi_hi
  const L base = O::select(wrapped, L(-pi_hi<R>()), alpha);
  const L delta = ((base - alpha_c.hi) - alpha_c.lo) - O::select(wrapped, L(2 * pi_lo<R>()), L(0));
  const auto degenerate = O::lor(lock, rho.hi == L(0));
  const L inv_rho = L(1) / O::select(degenerate, L(1), rho.hi);
  const L s0 = alpha_y * inv_rho, c0 = alpha_x * inv_rho, rel = rho.lo * inv_rho;
  const L sa = O::select(degenerate, L(0), s0 + (c0 * delta - s0 * rel));
  const L ca = O::select(degenerate, L(1), c0 - (s0 * delta + c0 * rel));
  // γ from row j of R_i(α)ᵀ R (docs/derivations.md).
  const Compensated<L> gamma_c =
      ax.proper ? atan2_compensated<L>(-e * ca * r(j, k) - sa * r(k, k), ca * r(j, j) + e * sa * r(k, j))
                : atan2_compensated<L>(e * ca * r(j, i) + sa * r(k, i), ca * r(j, j) + e * sa * r(k, j));
  const L gamma = canonical_pi(rounded(gamma_c));
  EulerResult<L> out = euler_solution<L>(ax, alpha, beta, gamma);
  if (O::any(lock)) {
    // γ = 0: α from column j of R R_l(0)ᵀ = R, the same formula for both kinds.
    const L alpha_if_gamma0 = canonical_pi(rounded(atan2_compensated<L>(e * r(k, j), r(j, j))));
    out = blend_solutions<L>(lock, euler_lock_solution<L>(ax, zero_first, beta, gamma, alpha_if_gamma0), out);
  }
  return out;
}

template <typename L>
EulerResult<L> euler_from_matrix(const Mat3<L>& M, const EulerAxes& seq, bool zero_first, lane_real_t<L> lock_tol) {
  return euler_from_matrix<L>(M, intrinsic_axes(seq), zero_first, lock_tol);
}

/// Euler angles of a unit quaternion (w, x, y, z), by the direct method (file comment).
///
/// Proper form: with p = a + ib = C e^{iσ}, q = c + id = S e^{iδ}, C = ρ cos(β'/2),
/// S = ρ sin(β'/2), the outer angles are α = σ + δ = arg(p q) and γ' = σ − δ = arg(p q̄), and
///   proper:      β = β' = atan2(2SC, C² − S²)  (C² − S² = w² + vi² − vj² − vk²),
///   Tait–Bryan:  β = β' − π/2 = atan2(S² − C², 2SC)  (S² − C² = 4 (w vj + eps vi vk)),
/// Tait–Bryan input being first multiplied by (1 + e_j) (a quarter turn about j,
/// unnormalized), which gives γ = −eps γ'. a..d, their squares and the products in p q, p q̄
/// are carried with their rounding errors (TwoSum, TwoProd), so the three atan2 arguments are
/// known to ~2^-100 relative to ρ², which makes each angle its atan2_compensated rounded once:
/// within 0.5 ulp + ~0.02 ulp of the exact angle of q (measured: middle angle 2.2e-16 rad near
/// π, where half an ulp is 2.2e-16). At the lock only α + γ' = 2σ = arg(p²) (β' ≈ 0) or
/// α − γ' = 2δ = arg(q²) (β' ≈ π) is defined: those lanes take the first atan2 of p² or q².
template <typename L>
EulerResult<L> euler_from_quat(const Vec4<L>& q, const IntrinsicAxes& ax, bool zero_first, lane_real_t<L> lock_tol) {
  using O = lane_ops<L>;
  const L e(ax.eps);
  const L w = q[0], vi = q[1 + ax.i], vj = q[1 + ax.j], vk = q[1 + ax.k];
  Compensated<L> a, b, c, d;
  if (ax.proper) {
    a = {w, L(0)};
    b = {vi, L(0)};
    c = {vj, L(0)};
    d = {e * vk, L(0)};
  } else {
    a = exact_sum<L>(w, -vj);
    b = exact_sum<L>(vi, -e * vk);
    c = exact_sum<L>(vj, w);
    d = exact_sum<L>(vi, e * vk);
  }
  const Compensated<L> aa = mul_c(a, a), bb = mul_c(b, b), cc = mul_c(c, c), dd = mul_c(d, d);
  const Compensated<L> C2 = sum_c(aa, bb), S2 = sum_c(cc, dd);
  const Compensated<L> two_sc = twice_c(sqrt_c(mul_c(C2, S2)));
  const Compensated<L> c2_minus_s2 = sum_c(C2, neg_c(S2));
  const L beta = rounded(ax.proper ? atan2_compensated<L>(two_sc, c2_minus_s2)
                                   : atan2_compensated<L>(neg_c(c2_minus_s2), two_sc)) +
                 L(0);

  // p q = (ac − bd) + i (ad + bc),  p q̄ = (ac + bd) + i (bc − ad).
  const Compensated<L> ac = mul_c(a, c), bd = mul_c(b, d), ad = mul_c(a, d), bc = mul_c(b, c);
  Compensated<L> re1 = sum_c(ac, neg_c(bd)), im1 = sum_c(ad, bc);
  const Compensated<L> re2 = sum_c(ac, bd), im2 = sum_c(bc, neg_c(ad));

  // Lock measure sin β' = 2SC / (C² + S²) (sin β proper, cos β Tait–Bryan) <= lock_tol.
  const auto lock = two_sc.hi <= L(lock_tol) * (C2.hi + S2.hi);
  const auto near_zero = S2.hi <= C2.hi;  // β' <= π/2
  if (O::any(lock)) {
    const Compensated<L> ab = twice_c(mul_c(a, b)), cd = twice_c(mul_c(c, d));
    const Compensated<L> p2_re = sum_c(aa, neg_c(bb)), q2_re = sum_c(cc, neg_c(dd));
    const auto pick = [&](const L& locked_near_zero, const L& locked_near_pi, const L& free) {
      return O::select(lock, O::select(near_zero, locked_near_zero, locked_near_pi), free);
    };
    re1 = {pick(p2_re.hi, q2_re.hi, re1.hi), pick(p2_re.lo, q2_re.lo, re1.lo)};
    im1 = {pick(ab.hi, cd.hi, im1.hi), pick(ab.lo, cd.lo, im1.lo)};
  }
  const L alpha = canonical_pi(rounded(atan2_compensated<L>(im1, re1)));  // at the lock: 2σ or 2δ
  const L gamma_p = canonical_pi(rounded(atan2_compensated<L>(im2, re2)));
  const auto third = [&](const L& g_proper) { return ax.proper ? g_proper : canonical_pi(-e * g_proper); };
  EulerResult<L> out = euler_solution<L>(ax, alpha, beta, third(gamma_p));
  if (O::any(lock)) {
    const L free_angle = alpha;
    const L gamma_if_alpha0 = third(O::select(near_zero, free_angle, canonical_pi(-free_angle)));
    out = blend_solutions<L>(lock, euler_lock_solution<L>(ax, zero_first, beta, gamma_if_alpha0, free_angle), out);
  }
  return out;
}

template <typename L>
EulerResult<L> euler_from_quat(const Vec4<L>& q, const EulerAxes& seq, bool zero_first, lane_real_t<L> lock_tol) {
  return euler_from_quat<L>(q, intrinsic_axes(seq), zero_first, lock_tol);
}

/// Distance (radians, >= 0) of the middle angle from the nearest lock value: ±π/2 for
/// Tait–Bryan, 0 or π (mod 2π) for proper Euler.
template <typename L>
L euler_lock_distance(bool proper, const L& middle) {
  using O = lane_ops<L>;
  using R = lane_real_t<L>;
  const L ab = O::abs(wrap_angle<L>(middle));
  const auto below = ab <= L(pi_hi<R>() / 2);
  if (proper) return O::select(below, ab, quarter_turns_minus<L>(2, ab));
  // Beyond π/2: ab − π/2 = (ab − hi/2) − lo/2, the first difference exact (Sterbenz), so the
  // distance keeps its relative accuracy on this side of the lock too.
  return O::select(below, quarter_turns_minus<L>(1, ab), (ab - L(pi_hi<R>() / 2)) - L(pi_lo<R>() / 2));
}

}  // namespace rotkit::detail
