// rotkit kernels: the Jacobians of SO(3) (CONVENTIONS §5) — the right and left Jacobians of
// Exp and their inverses. Exp and Log themselves are rotation_vector.hpp's kernels (one
// source of math per conversion); this file adds what the Lie-group API needs beyond them.
//
// With S = hat(τ), θ = |τ|:
//
//   J_r(τ)  = I − a(θ) S + b(θ) S²          J_l(τ)  = I + a(θ) S + b(θ) S²  = J_r(−τ)
//   J_r⁻¹(τ) = I + ½ S + c(θ) S²            J_l⁻¹(τ) = I − ½ S + c(θ) S²
//
//   a(θ) = (1 − cos θ)/θ²,   b(θ) = (θ − sin θ)/θ³,   c(θ) = (1 − (θ/2) cot(θ/2))/θ²
//                                                        = 1/θ² − (1 + cos θ)/(2θ sin θ)
//
// (Barfoot, "State Estimation for Robotics", §7.1.3; Solà et al., "A micro Lie theory for state
// estimation in robotics", 2018, eqs. 143–146.) Lane-generic (lane.hpp) and jet-safe.
//
// Regimes and why (error analysis, ε = the unit roundoff of the working type):
// - The closed forms cancel for small θ: b's θ − sin θ ≈ θ³/6 is formed from terms of size θ
//   (relative error ~6ε/θ²), c's 1 − (θ/2)cot(θ/2) ≈ θ²/12 from terms of size 1 (~12ε/θ²);
//   a, written ½ (sin(θ/2)/(θ/2))², has no cancellation in its value, but a jet differentiates
//   the quotient as written, and (cos h − sin h / h)/h loses ~12ε/θ² relative the same way.
// - So each coefficient is its Taylor series in θ² (Horner) for θ² < 1 and the closed form for
//   θ² >= 1, where the closed forms' relative errors are at most ~6ε (a's derivative, b) and
//   ~12ε (c). The series have as many terms as reach 2^-66 relative at θ = 1 (long double's
//   ε is 2^-63; scripts/so3_series.py generates them), and no term is larger than the sum, so
//   their rounding is a few ε. The series never use θ itself (only θ²), so at τ = 0 values
//   and derivatives are finite (no √0 in a jet).
// - In the Jacobians, a coefficient's relative error δ contributes δ·a·θ (a), δ·b·θ² or δ·c·θ²
//   to an entry, which for θ >= 1 and the bounds above is ~ε absolute: every entry of the four
//   matrices is within a few ε (times max(1, θ²c)) of the exact one for every θ.
// - c has a pole at θ = 2π (J_r is singular there, sin(θ/2) = 0): so3.hpp refuses |τ| >= 2π.
// - Huge θ (θ² >= 2^512, i.e. θ >= 2^256): a ~ 1/θ² and b ~ 1/θ² head for the subnormals and
//   τ's squares for +Inf (θ² overflows from θ ≈ 1.34e154), so b·x² became 0·Inf = NaN. There
//   J_r and J_l are evaluated in the unit direction n = τ/θ (found by scaling τ by its largest
//   component, so θ itself may exceed the largest double):
//       J = (sin θ/θ) I + (1 − sin θ/θ) n nᵀ ∓ ((1 − cos θ)/θ) hat(n)     (− right, + left)
//   the same matrix as I ∓ a S + b S² with S = θ hat(n), S² = θ²(n nᵀ − I). Each entry is a
//   sum of at most two terms of different size, so it keeps its relative accuracy (sin θ/θ
//   itself on the diagonal, not 1 − (1 − sin θ/θ)). θ is the double nearest |τ| (to a few ulp):
//   at such θ one ulp is far beyond 2π, so sin θ and cos θ are those of that double, the only
//   meaning they can have; their terms are below 2/θ absolute either way. Beyond the largest
//   double (three components near it) the terms in 1/θ are 0 to within 2/1.8e308. The
//   inverses never get here (so3.hpp refuses |τ| >= 2π before calling).
#pragma once

#include <limits>
#include <type_traits>

#include "../numeric.hpp"
#include "angle.hpp"
#include "inline.hpp"
#include "lane.hpp"
#include "norm.hpp"
#include "types.hpp"

namespace rotkit::detail {

/// The coefficients a, b, c of the SO(3) Jacobians (file comment) at θ = |τ|.
template <typename T>
struct So3Coefficients {
  T a, b, c;
};

/// Σ coef[k] u^k by Horner's rule, coefficients rounded to the lane's real type.
template <typename T, int N>
ROTKIT_KERNEL_INLINE T so3_horner(const long double (&coef)[N], const T& u) {
  using R = lane_real_t<T>;
  T s(static_cast<R>(coef[N - 1]));
  for (int k = N - 2; k >= 0; --k) s = s * u + T(static_cast<R>(coef[k]));
  return s;
}

/// The series of a, b and c in u = θ² (scripts/so3_series.py; valid for θ² < 1 to 2^-66).
inline constexpr long double so3_series_a[10] = {
    0x1.0000000000000000p-1L,  -0x1.5555555555555556p-5L,  0x1.6c16c16c16c16c16p-10L, -0x1.a01a01a01a01a01ap-16L,
    0x1.27e4fb7789f5c72ep-22L, -0x1.1eed8eff8d897b54p-29L, 0x1.93974a8c07c9d20cp-37L, -0x1.ae7f3e733b81f11ep-45L,
    0x1.6827863b97d977bcp-53L, -0x1.e542ba402022507ap-62L};
inline constexpr long double so3_series_b[10] = {
    0x1.5555555555555556p-3L,  -0x1.1111111111111112p-7L,  0x1.a01a01a01a01a01ap-13L, -0x1.71de3a556c7338fap-19L,
    0x1.ae64567f544e38fep-26L, -0x1.6124613a86d097cap-33L, 0x1.ae7f3e733b81f11ep-41L, -0x1.952c77030ad4a6b2p-49L,
    0x1.2f49b4681415724cp-57L, -0x1.71b8ef6dcf5718bep-66L};
inline constexpr long double so3_series_c[13] = {
    0x1.5555555555555556p-4L,  0x1.6c16c16c16c16c16p-10L, 0x1.1566abc011566abcp-15L, 0x1.bbd779334ef0aac6p-21L,
    0x1.66a8f2bf70ebda2ap-26L, 0x1.22805d644267ef74p-31L, 0x1.d6db2c4e09161fb8p-37L, 0x1.7da4e1f79955c4c0p-42L,
    0x1.355871d652e9d9dcp-47L, 0x1.f57d968caacf0cc8p-53L, 0x1.967e1f09c376efb0p-58L, 0x1.497d9033a2b5c6e2p-63L,
    0x1.0b132d7c6ad06408p-68L};

/// The threshold of the series branch, on θ² (file comment).
template <typename T>
constexpr lane_real_t<T> so3_series_limit() {
  return lane_real_t<T>(1);
}

/// a, b, c at θ = |τ| (file comment for the regimes). c is infinite or meaningless at
/// θ = 2kπ, k >= 1; the public functions refuse |τ| >= 2π before calling.
template <typename T>
ROTKIT_KERNEL_INLINE So3Coefficients<T> so3_coefficients(const Vec3<T>& tau) {
  using O = lane_ops<T>;
  const T u = sum_of_squares(tau);
  const auto series = u < T(so3_series_limit<T>());
  So3Coefficients<T> s{}, out{};
  if (O::any(series)) {
    s = {so3_horner(so3_series_a, u), so3_horner(so3_series_b, u), so3_horner(so3_series_c, u)};
    if (O::all(series)) return s;
  }
  // Closed forms on θ >= 1 (θ² is replaced by 1 in series lanes, so nothing divides by 0).
  const Vec3<T> t(O::select(series, T(1), tau[0]), O::select(series, T(0), tau[1]), O::select(series, T(0), tau[2]));
  const T theta = norm3(t[0], t[1], t[2]), h = theta * T(0.5);
  T sh, ch;
  O::sincos(h, sh, ch);
  const T st = O::sin(theta);
  const T sinc_h = sh / h;
  out.a = T(0.5) * (sinc_h * sinc_h);
  out.b = ((T(1) - st / theta) / theta) / theta;
  out.c = ((T(1) - h * ch / sh) / theta) / theta;
  if (O::any(series)) {
    out.a = O::select(series, s.a, out.a);
    out.b = O::select(series, s.b, out.b);
    out.c = O::select(series, s.c, out.c);
  }
  return out;
}

/// I + α S + β S² for S = hat(τ), with S² = ττᵀ − |τ|² I written out (no matrix product).
template <typename T>
ROTKIT_KERNEL_INLINE Mat3<T> so3_i_plus(const Vec3<T>& tau, const T& alpha, const T& beta) {
  const T x = tau[0], y = tau[1], z = tau[2];
  const T xx = x * x, yy = y * y, zz = z * z;
  Mat3<T> J;
  J(0, 0) = T(1) - beta * (yy + zz);
  J(1, 1) = T(1) - beta * (xx + zz);
  J(2, 2) = T(1) - beta * (xx + yy);
  const T bxy = beta * (x * y), bxz = beta * (x * z), byz = beta * (y * z);
  const T az = alpha * z, ay = alpha * y, ax = alpha * x;
  J(0, 1) = bxy - az;
  J(1, 0) = bxy + az;
  J(0, 2) = bxz + ay;
  J(2, 0) = bxz - ay;
  J(1, 2) = byz - ax;
  J(2, 1) = byz + ax;
  return J;
}

/// The threshold of the huge-θ regime of J_r and J_l, on θ² (file comment): 2^512.
template <typename T>
constexpr lane_real_t<T> so3_huge_limit() {
  return lane_real_t<T>(0x1p512);
}

/// J_r (sign = −1) or J_l (sign = +1) in the huge-θ form of the file comment:
/// (sin θ/θ) I + (1 − sin θ/θ) n nᵀ + sign ((1 − cos θ)/θ) hat(n), n = τ/θ, for θ >= 2^256
/// (any finite τ; θ beyond the largest double included). Lanes with a smaller θ are computed
/// on a stand-in (1, 0, 0) and must be discarded by the caller.
template <typename T>
ROTKIT_KERNEL_INLINE Mat3<T> so3_jacobian_huge(const Vec3<T>& tau, const typename lane_ops<T>::mask& huge,
                                               lane_real_t<T> sign) {
  using O = lane_ops<T>;
  const Vec3<T> t(O::select(huge, tau[0], T(1)), O::select(huge, tau[1], T(0)), O::select(huge, tau[2], T(0)));
  const T m = max_abs3(t[0], t[1], t[2]);
  Vec3<T> n(t[0] / m, t[1] / m, t[2] / m);  // largest component ±1: no overflow below
  const T r = O::sqrt(sum_of_squares(n));    // in [1, √3]
  n = Vec3<T>(n[0] / r, n[1] / r, n[2] / r);
  const T theta = m * r;
  const auto finite = theta <= T(std::numeric_limits<lane_real_t<T>>::max());
  const T th = O::select(finite, theta, T(1));
  T st, ct;
  O::sincos(th, st, ct);
  const T D = O::select(finite, st / th, T(0));                           // sin θ / θ
  const T A = O::select(finite, T(sign) * ((T(1) - ct) / th), T(0));     // ±(1 − cos θ)/θ
  const T B = T(1) - D;                                                   // 1 − sin θ/θ
  const T x = n[0], y = n[1], z = n[2];
  Mat3<T> J;
  J(0, 0) = D + B * (x * x);
  J(1, 1) = D + B * (y * y);
  J(2, 2) = D + B * (z * z);
  const T bxy = B * (x * y), bxz = B * (x * z), byz = B * (y * z);
  J(0, 1) = bxy - A * z;
  J(1, 0) = bxy + A * z;
  J(0, 2) = bxz + A * y;
  J(2, 0) = bxz - A * y;
  J(1, 2) = byz - A * x;
  J(2, 1) = byz + A * x;
  return J;
}

/// I + sign a S + b S² (J_r for sign = −1, J_l for +1), with the huge-θ form where θ² >= 2^512.
template <typename T>
ROTKIT_KERNEL_INLINE Mat3<T> so3_exp_jacobian(const Vec3<T>& tau, lane_real_t<T> sign) {
  using O = lane_ops<T>;
  const auto huge = O::lnot(sum_of_squares(tau) < T(so3_huge_limit<T>()));  // +Inf (overflowed θ²) included
  if (!O::any(huge)) {
    const So3Coefficients<T> k = so3_coefficients(tau);
    return so3_i_plus<T>(tau, T(sign) * k.a, k.b);
  }
  const Mat3<T> H = so3_jacobian_huge<T>(tau, huge, sign);
  if (O::all(huge)) return H;
  // Mixed lanes: the ordinary form on the others, with the huge lanes' τ replaced by 0 there.
  const Vec3<T> t(O::select(huge, T(0), tau[0]), O::select(huge, T(0), tau[1]), O::select(huge, T(0), tau[2]));
  const So3Coefficients<T> k = so3_coefficients(t);
  const Mat3<T> J = so3_i_plus<T>(t, T(sign) * k.a, k.b);
  Mat3<T> out;
  for (int i = 0; i < 9; ++i) out(i) = O::select(huge, H(i), J(i));
  return out;
}

/// J_r(τ) = I − a S + b S² (right Jacobian: Exp(τ + δ) ≈ Exp(τ) Exp(J_r(τ) δ)); any finite τ.
template <typename T>
ROTKIT_KERNEL_INLINE Mat3<T> so3_right_jacobian(const Vec3<T>& tau) {
  return so3_exp_jacobian<T>(tau, lane_real_t<T>(-1));
}
/// J_l(τ) = I + a S + b S² (left Jacobian: Exp(τ + δ) ≈ Exp(J_l(τ) δ) Exp(τ)); any finite τ.
template <typename T>
ROTKIT_KERNEL_INLINE Mat3<T> so3_left_jacobian(const Vec3<T>& tau) {
  return so3_exp_jacobian<T>(tau, lane_real_t<T>(1));
}
/// J_r⁻¹(τ) = I + ½ S + c S².
template <typename T>
ROTKIT_KERNEL_INLINE Mat3<T> so3_right_jacobian_inverse(const Vec3<T>& tau) {
  const So3Coefficients<T> k = so3_coefficients(tau);
  return so3_i_plus<T>(tau, T(0.5), k.c);
}
/// J_l⁻¹(τ) = I − ½ S + c S².
template <typename T>
ROTKIT_KERNEL_INLINE Mat3<T> so3_left_jacobian_inverse(const Vec3<T>& tau) {
  const So3Coefficients<T> k = so3_coefficients(tau);
  return so3_i_plus<T>(tau, T(-0.5), k.c);
}

}  // namespace rotkit::detail
