// rotkit kernels: Euler angles in all 24 conventions (CONVENTIONS §2) — composition to a
// matrix or quaternion, and extraction from either.
//
// A sequence is given as plain data (EulerAxes: three axes 0..2 and intrinsic or not). It is
// reduced to intrinsic form R = R_i(α) R_j(β) R_l(γ) with l = i (proper Euler) or l = k
// (Tait–Bryan), k = 3 − i − j.
//
// Extraction from a quaternion uses the direct method of Bernardes & Viollet, "Quaternion to
// Euler angles conversion: a direct, general and computationally efficient method", PLoS ONE
// 17(11), 2022: a Tait–Bryan sequence i-j-k is turned into the proper sequence i-j-i by a
// quarter turn about j, and the half-sum and half-difference of the outer angles come out
// of atan2 directly, so they stay accurate arbitrarily close to the lock. Extraction from a
// matrix computes the first angle from one column and the third from the residual rotation
// R_i(α)ᵀ R, so the rotation is reproduced exactly even where the angles are ill-conditioned.
// Both end in euler_solution / euler_lock_solution (the one place the lock policy is applied).
//
// Extraction is called through compute<T>: in T, the atan2 and the half-norms the middle angle
// is formed from cost up to 1.5 ulp (3.4e-16 rad in double); in the working type and rounded
// once it is within ~0.5 ulp. The lock test is made against the tolerance of the caller's
// scalar, so which inputs count as locked does not depend on the working type.
#pragma once

#include <cmath>
#include <type_traits>

#include "../numeric.hpp"
#include "angle.hpp"
#include "axis.hpp"
#include "precision.hpp"
#include "quaternion.hpp"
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

template <typename T>
Vec3<T> user_order(const IntrinsicAxes& ax, const T& alpha, const T& beta, const T& gamma) {
  return ax.reversed ? Vec3<T>(gamma, beta, alpha) : Vec3<T>(alpha, beta, gamma);
}

/// Angles (in the order the sequence is written), the other solution, and the lock flag.
template <typename T>
struct EulerResult {
  Vec3<T> angles;
  Vec3<T> alternate;
  bool gimbal_lock = false;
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
template <typename T>
Vec3<T> alternate_solution(bool proper, const T& alpha, const T& beta, const T& gamma) {
  T b;
  if (proper) {
    b = -beta;
  } else {
    b = value_of(beta) >= 0 ? quarter_turns_minus<T>(2, beta) : -quarter_turns_minus<T>(2, -beta);
  }
  return Vec3<T>(add_pi<T>(alpha), b + T(0), add_pi<T>(gamma));
}

/// The ending of an extraction away from the lock: α, γ already in (−π, π].
template <typename T>
EulerResult<T> euler_solution(const IntrinsicAxes& ax, const T& alpha, const T& beta, const T& gamma) {
  EulerResult<T> out;
  out.gimbal_lock = false;
  out.angles = user_order<T>(ax, alpha, beta + T(0), gamma);
  const Vec3<T> alt = alternate_solution<T>(ax.proper, alpha, beta, gamma);
  out.alternate = user_order<T>(ax, alt[0], alt[1], alt[2]);
  return out;
}

/// The ending at gimbal lock: the solution with α = 0 (γ = gamma_if_alpha0) and the one with
/// γ = 0 (α = alpha_if_gamma0), both in (−π, π]; the policy picks which is the answer (zeroing
/// the user's first angle means zeroing the intrinsic third one for extrinsic input).
template <typename T>
EulerResult<T> euler_lock_solution(const IntrinsicAxes& ax, bool zero_first, const T& beta,
                                   const T& gamma_if_alpha0, const T& alpha_if_gamma0) {
  const Vec3<T> s_alpha0 = user_order<T>(ax, T(0), beta + T(0), gamma_if_alpha0);
  const Vec3<T> s_gamma0 = user_order<T>(ax, alpha_if_gamma0, beta + T(0), T(0));
  const bool zero_alpha = zero_first != ax.reversed;
  EulerResult<T> out;
  out.gimbal_lock = true;
  out.angles = zero_alpha ? s_alpha0 : s_gamma0;
  out.alternate = zero_alpha ? s_gamma0 : s_alpha0;
  return out;
}

/// The rotation matrix of Euler angles (radians, in the order written): intrinsic a-b-c gives
/// R_a(α) R_b(β) R_c(γ), extrinsic R_c(γ) R_b(β) R_a(α). Closed form: one permutation of the
/// xyz / xyx products.
template <typename T>
Mat3<T> euler_to_matrix(const EulerAxes& seq, const Vec3<T>& angles) {
  using std::cos;
  using std::sin;
  const IntrinsicAxes ax = intrinsic_axes(seq);
  const T a = ax.reversed ? angles[2] : angles[0];
  const T b = angles[1];
  const T g = ax.reversed ? angles[0] : angles[2];
  const T e(ax.eps);
  // R = P M Pᵀ with P e_x = e_i, P e_y = e_j, P e_z = e_k, and the angles' signs flipped
  // when P is a reflection (eps = −1): rotations conjugated by P turn the other way.
  const T ca = cos(a), sa = e * sin(a), cb = cos(b), sb = e * sin(b), cg = cos(g), sg = e * sin(g);
  Mat3<T> M;
  if (ax.proper) {  // Rx(a) Ry(b) Rx(g)
    M << cb, sb * sg, sb * cg,                                 //
        sa * sb, ca * cg - sa * cb * sg, -ca * sg - sa * cb * cg,  //
        -ca * sb, sa * cg + ca * cb * sg, ca * cb * cg - sa * sg;
  } else {  // Rx(a) Ry(b) Rz(g)
    M << cb * cg, -cb * sg, sb,                                //
        ca * sg + sa * sb * cg, ca * cg - sa * sb * sg, -sa * cb,  //
        sa * sg - ca * sb * cg, sa * cg + ca * sb * sg, ca * cb;
  }
  const int p[3] = {ax.i, ax.j, ax.k};
  Mat3<T> R;
  for (int m = 0; m < 3; ++m)
    for (int n = 0; n < 3; ++n) R(p[m], p[n]) = M(m, n);
  return R;
}

/// The unit quaternion of Euler angles: the product of the three axis quaternions in the
/// same order as the matrices.
template <typename T>
Vec4<T> euler_to_quat(const EulerAxes& seq, const Vec3<T>& angles) {
  Vec4<T> q(T(1), T(0), T(0), T(0));
  for (int n = 0; n < 3; ++n) {
    const Vec4<T> qn = axis_quat<T>(seq.axis[n], angles[n]);
    q = seq.intrinsic ? unit_quat_mul<T>(q, qn) : unit_quat_mul<T>(qn, q);
  }
  return q;
}

/// Euler angles of a rotation matrix; locked when the lock measure (sin or cos of the middle
/// angle) is <= lock_tol.
template <typename T>
EulerResult<T> euler_from_matrix(const Mat3<T>& M, const EulerAxes& seq, bool zero_first, real_t<T> lock_tol) {
  using std::atan2;
  using std::cos;
  using std::hypot;
  using std::sin;
  const IntrinsicAxes ax = intrinsic_axes(seq);
  const int i = ax.i, j = ax.j, k = ax.k;
  const T e(ax.eps);
  const auto r = [&M](int row, int col) { return M(row, col); };

  // γ from α through row j of R_i(α)ᵀ R, and α from γ through column j of R R_l(γ)ᵀ
  // (the residual rotations; see docs/derivations.md).
  const auto gamma_of = [&](const T& a) {
    const T ca = cos(a), sa = sin(a);
    return ax.proper ? atan2(-e * ca * r(j, k) - sa * r(k, k), ca * r(j, j) + e * sa * r(k, j))
                     : atan2(e * ca * r(j, i) + sa * r(k, i), ca * r(j, j) + e * sa * r(k, j));
  };
  const auto alpha_of = [&](const T& g) {
    const T cg = cos(g), sg = sin(g);
    return ax.proper ? atan2(e * cg * r(k, j) - sg * r(k, k), cg * r(j, j) - e * sg * r(j, k))
                     : atan2(sg * r(k, i) + e * cg * r(k, j), e * sg * r(j, i) + cg * r(j, j));
  };
  T alpha, beta, lock_measure;
  if (ax.proper) {
    lock_measure = hypot(r(i, j), r(i, k));  // sin β
    beta = atan2(lock_measure, r(i, i));
    alpha = atan2(r(j, i), -e * r(k, i));
  } else {
    lock_measure = hypot(r(j, k), r(k, k));  // cos β
    beta = atan2(e * r(i, k), lock_measure);
    alpha = atan2(-e * r(j, k), r(k, k));
  }
  if (!(value_of(lock_measure) <= lock_tol)) {
    alpha = reduce_to_pi<T>(alpha);
    return euler_solution<T>(ax, alpha, beta, reduce_to_pi<T>(gamma_of(alpha)));
  }
  return euler_lock_solution<T>(ax, zero_first, beta, reduce_to_pi<T>(gamma_of(T(0))),
                                reduce_to_pi<T>(alpha_of(T(0))));
}

/// Euler angles of a unit quaternion (w, x, y, z), by the direct method (file comment).
template <typename T>
EulerResult<T> euler_from_quat(const Vec4<T>& q, const EulerAxes& seq, bool zero_first, real_t<T> lock_tol) {
  using std::atan2;
  using std::hypot;
  const IntrinsicAxes ax = intrinsic_axes(seq);
  const T e(ax.eps);
  const T w = q[0];
  const Vec3<T> v = q.template tail<3>();
  const T vi = v[ax.i], vj = v[ax.j], vk = v[ax.k];
  // Proper form: w = C cos σ, b = C sin σ, c = S cos δ, d = S sin δ with C = cos(β'/2),
  // S = sin(β'/2), σ = (α + γ')/2, δ = (α − γ')/2. Tait–Bryan input is first multiplied by
  // (1 + e_j) (a quarter turn about j, unnormalized), giving β' = β + π/2 and γ' = −eps γ.
  T a, b, c, d;
  if (ax.proper) {
    a = w;
    b = vi;
    c = vj;
    d = e * vk;
  } else {
    a = w - vj;
    b = vi - e * vk;
    c = vj + w;
    d = vi + e * vk;
  }
  const T h_ab = hypot(a, b), h_cd = hypot(c, d);
  const T sigma = atan2(b, a), delta = atan2(d, c);
  const bool near_zero = value_of(h_cd) <= value_of(h_ab);  // β' <= π/2
  T beta;
  if (ax.proper) {
    beta = near_zero ? 2 * atan2(h_cd, h_ab) : quarter_turns_minus<T>(2, 2 * atan2(h_ab, h_cd));
  } else {
    // β = β' − π/2 = 2 atan2(h_cd − h_ab, h_cd + h_ab) = 2 atan2(h_cd² − h_ab², (h_ab + h_cd)²)
    // with h_cd² − h_ab² = 4 (w vj + eps vi vk) free of cancellation; near ±π/2 use the
    // complement of the small half-angle instead.
    const T num = 4 * (w * vj + e * vi * vk);
    const T den = (h_ab + h_cd) * (h_ab + h_cd);
    if (2 * std::fabs(value_of(num)) <= value_of(den)) {
      beta = 2 * atan2(num, den);
    } else if (value_of(num) > 0) {
      beta = quarter_turns_minus<T>(1, 2 * atan2(h_ab, h_cd));
    } else {
      beta = -quarter_turns_minus<T>(1, 2 * atan2(h_cd, h_ab));
    }
  }
  // Lock measure: sin β' = 2 h_ab h_cd / (h_ab² + h_cd²), i.e. sin β (proper) or cos β (TB).
  const T lock_measure = 2 * (h_ab / (h_ab * h_ab + h_cd * h_cd)) * h_cd;
  const auto third = [&](const T& g_proper) { return ax.proper ? g_proper : -e * g_proper; };
  if (!(value_of(lock_measure) <= lock_tol)) {
    return euler_solution<T>(ax, reduce_to_pi<T>(sigma + delta), beta, reduce_to_pi<T>(third(sigma - delta)));
  }
  // Near β' = 0 only α + γ' = 2σ is defined; near β' = π only α − γ' = 2δ.
  const T free_angle = reduce_to_pi<T>(near_zero ? 2 * sigma : 2 * delta);
  return euler_lock_solution<T>(ax, zero_first, beta, reduce_to_pi<T>(third(near_zero ? free_angle : -free_angle)),
                                free_angle);
}

/// Distance (radians, >= 0) of the middle angle from the nearest lock value: ±π/2 for
/// Tait–Bryan, 0 or π (mod 2π) for proper Euler.
template <typename T>
T euler_lock_distance(bool proper, const T& middle) {
  using std::abs;
  const T b = wrap_angle<T>(middle);
  const real_t<T> half_pi = pi_hi<real_t<T>>() / 2;
  const T ab = abs(b);
  if (proper) return value_of(ab) <= half_pi ? ab : quarter_turns_minus<T>(2, ab);
  // Beyond π/2: ab − π/2 = (ab − hi/2) − lo/2, the first difference exact (Sterbenz), so the
  // distance keeps its relative accuracy on this side of the lock too.
  return value_of(ab) <= half_pi ? quarter_turns_minus<T>(1, ab) : (ab - T(half_pi)) - T(pi_lo<real_t<T>>() / 2);
}

}  // namespace rotkit::detail
