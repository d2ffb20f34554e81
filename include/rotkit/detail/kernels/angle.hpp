// rotkit kernels: angles — reduction of an angle to its canonical range, quarter-turn
// complements, and an atan2 accurate to ~2^-60 rad for the Euler extractions.
//
// Every function is a template on the lane type L (lane.hpp): one element (double, float,
// long double, jets) or a SIMD batch of doubles. No branch depends on a value: regimes are
// blended with lane_ops<L>::select.
#pragma once

#include <cmath>
#include <limits>
#include <type_traits>

#include "../numeric.hpp"
#include "lane.hpp"

namespace rotkit::detail {

/// The built-in floating-point type of one element of lane type L (double for SIMD batches).
template <typename L, bool = (lane_ops<L>::width > 1)>
struct lane_real {
  using type = real_t<L>;
};
template <typename L>
struct lane_real<L, true> {
  using type = typename L::value_type;
};
template <typename L>
using lane_real_t = typename lane_real<L>::type;

template <typename L>
using lane_mask_t = typename lane_ops<L>::mask;

/// A value carried as an unevaluated sum hi + lo, lo holding (most of) the rounding error
/// of hi. For jets lo carries the rounding error of the value part only; derivatives are
/// those of the uncompensated formula.
template <typename L>
struct Compensated {
  L hi, lo;
};

/// The double-length constant c = hi + lo, from its two leading doubles (h + l, |l| <= ulp(h)/2).
template <typename L>
Compensated<L> constant_pair(double h, double l) {
  using R = lane_real_t<L>;
  const R hi = static_cast<R>(h) + static_cast<R>(l);  // h itself unless R is wider than double
  const R lo = (static_cast<R>(h) - hi) + static_cast<R>(l);
  return {L(hi), L(lo)};
}

/// Reduces an angle known to lie in [-3pi, 3pi] into (-pi, pi], adding or subtracting 2pi in
/// two parts so that the result is as accurate as the input (the subtraction of the head is
/// exact by Sterbenz's lemma for |a| in [pi, 3pi]). No checks (the public, throwing
/// rotkit::wrap_to_pi takes any finite angle).
template <typename L>
L reduce_to_pi(L a) {
  using O = lane_ops<L>;
  using R = lane_real_t<L>;
  const L hi(pi_hi<R>()), two_hi(2 * pi_hi<R>()), two_lo(2 * pi_lo<R>());
  a = O::select(hi < a, (a - two_hi) - two_lo, O::select(a < -hi, (a + two_hi) + two_lo, a));
  // atan2(-0, -1) = -pi (rounded); the canonical range is (-pi, pi], so report +pi.
  return O::select(a == -hi, -a, a) + L(0);  // and +0 rather than −0
}

/// An angle in [−π, π] (an atan2) made canonical: −π (rounded) reported as +π, −0 as +0.
template <typename L>
L canonical_pi(const L& a) {
  using R = lane_real_t<L>;
  return lane_ops<L>::select(a == L(-pi_hi<R>()), -a, a) + L(0);
}

/// Any finite angle modulo 2π in (−π, π]: unchanged in range (+0 for −0), otherwise
/// atan2(sin a, cos a), whose argument reduction is exact (1e300 gives the residue to ~1 ulp).
template <typename L>
L wrap_angle(const L& a) {
  using O = lane_ops<L>;
  using R = lane_real_t<L>;
  const auto in_range = O::land(L(-pi_hi<R>()) < a, a <= L(pi_hi<R>()));
  if (O::all(in_range)) return a + L(0);
  return O::select(in_range, a + L(0), reduce_to_pi<L>(O::atan2(O::sin(a), O::cos(a))));
}

/// a + π reduced to (−π, π], compensated.
template <typename L>
L add_pi(const L& a) {
  using R = lane_real_t<L>;
  const L hi(pi_hi<R>()), lo(pi_lo<R>());
  return reduce_to_pi<L>(lane_ops<L>::select(L(0) < a, (a - hi) - lo, (a + hi) + lo));
}

/// (k*pi/2) - t for k in {1, 2} and 0 <= t <= k*pi/2, with one rounding: the complement of an
/// accurately known small angle (middle Euler angles near the lock).
template <typename L>
L quarter_turns_minus(int k, const L& t) {
  using R = lane_real_t<L>;
  const L hi(pi_hi<R>() * static_cast<R>(k) / 2);  // exact: k/2 is a power of two
  const L lo(pi_lo<R>() * static_cast<R>(k) / 2);
  L s, err;
  lane_fast_two_sum<L>(hi, -t, s, err);  // |hi| >= |t|: s + err == hi - t exactly
  return s + (err + lo);
}

/// atan2(y, x) of y = y.hi + y.lo, x = x.hi + x.lo (finite), as hi + lo within ~2^-60 rad
/// (double; ~2^-66 for an x87 long double) of the exact value, in [−π, π]; atan2(±0, x < 0)
/// is +π and atan2(±0, ±0) is +0 (both only where the caller blends the angle away or
/// wants the canonical +π). Rounding hi + lo once gives the angle within 0.5 ulp + 0.01 ulp,
/// on every lane type alike (no library atan2: SLEEF's and glibc's are up to 0.84 and 0.52
/// ulp, too much for the middle Euler angle near π, whose target is 0.56 ulp).
///
/// Method: the octant reduction θ = ±(K ± θ'), θ' = atan(n/m) ∈ [0, π/4] with n <= m the
/// magnitudes of y and x; then θ' = atan(c) + atan(u) with the anchor c ∈ {0, 1/4, 1/2, 3/4, 1}
/// nearest to n/m, atan(c) a stored double-double, and u = (n − c m)/(m + c n), |u| <= 1/8.
/// n − c m is exact (Sterbenz: n/m is within 1/8 of c), m + c n and u are carried double-
/// double (TwoProd, FastTwoSum, one division with its residual), and atan(u) = u + u³ P(u²)
/// by its Taylor series (8 terms: truncation u¹⁹/19 < 2^-61). The error terms that are not
/// kept (u_lo·u², the rounding of u³ P and of the lo sums) are below 2^-61 each.
template <typename L>
Compensated<L> atan2_compensated(const Compensated<L>& y, const Compensated<L>& x) {
  using O = lane_ops<L>;
  using R = lane_real_t<L>;
  const auto neg_y = y.hi < L(0), neg_x = x.hi < L(0);
  const L ay_hi = O::select(neg_y, -y.hi, y.hi), ay_lo = O::select(neg_y, -y.lo, y.lo);
  const L ax_hi = O::select(neg_x, -x.hi, x.hi), ax_lo = O::select(neg_x, -x.lo, x.lo);
  const auto swap = ax_hi < ay_hi;
  const L n_hi = O::select(swap, ax_hi, ay_hi), n_lo = O::select(swap, ax_lo, ay_lo);
  L m_hi = O::select(swap, ay_hi, ax_hi);
  const L m_lo = O::select(swap, ay_lo, ax_lo);
  m_hi = O::select(m_hi == L(0), L(1), m_hi);  // atan2(0, 0): n = 0, any m > 0 gives 0

  // The anchor: c = k/4 for n/m in ((2k − 1)/8, (2k + 1)/8].
  static constexpr double atan_k4[4][2] = {{0x1.f5b75f92c80ddp-3, 0x1.8ab6e3cf7afbdp-57},
                                           {0x1.dac670561bb4fp-2, 0x1.a2b7f222f65e2p-56},
                                           {0x1.4978fa3269ee1p-1, 0x1.2419a87f2a458p-56},
                                           {0x1.921fb54442d18p-1, 0x1.1a62633145c07p-55}};
  L c(0), a_hi(0), a_lo(0);
  for (int k = 1; k <= 4; ++k) {
    const auto above = L(R(2 * k - 1) / 8) * m_hi < n_hi;
    const Compensated<L> a = constant_pair<L>(atan_k4[k - 1][0], atan_k4[k - 1][1]);
    c = O::select(above, L(R(k) / 4), c);
    a_hi = O::select(above, a.hi, a_hi);
    a_lo = O::select(above, a.lo, a_lo);
  }

  // u = (n − c m) / (m + c n) = tan(θ' − atan c), double-double.
  L p, e;
  O::two_prod(c, m_hi, p, e);
  const L num_hi = n_hi - p;  // exact (Sterbenz)
  const L num_lo = (n_lo - e) - c * m_lo;
  L q, f, den_hi, den_lo;
  O::two_prod(c, n_hi, q, f);
  lane_fast_two_sum<L>(m_hi, q, den_hi, den_lo);  // m >= c n
  den_lo = den_lo + ((f + m_lo) + c * n_lo);
  const L inv = L(1) / den_hi;
  const L u_hi = num_hi * inv;
  L p2, e2;
  O::two_prod(u_hi, den_hi, p2, e2);
  const L u_lo = (((num_hi - p2) - e2) + (num_lo - u_hi * den_lo)) * inv;  // num_hi − p2 exact

  // atan(u) − u = u³ P(u²), P the Taylor series −1/3 + s/5 − s²/7 + ... (more terms for
  // wider R: the truncation must stay below R's precision).
  constexpr int terms = std::numeric_limits<R>::digits > 53 ? 10 : 8;
  const L s = u_hi * u_hi;
  L poly(R((terms - 1) % 2 ? 1 : -1) / R(2 * terms + 1));
  for (int t = terms - 2; t >= 0; --t) poly = O::fma(poly, s, L(R(t % 2 ? 1 : -1) / R(2 * t + 3)));
  const L tail = u_hi * s * poly;

  // θ' = atan c + atan u, then the octant: θ = sign(y) (K ± θ').
  L t_hi, t_lo;
  lane_fast_two_sum<L>(a_hi, u_hi, t_hi, t_lo);  // |atan c| >= |u| unless c = 0
  t_lo = t_lo + (a_lo + (u_lo + tail));
  const auto flip = O::lor(O::land(swap, O::lnot(neg_x)), O::land(O::lnot(swap), neg_x));
  t_hi = O::select(flip, -t_hi, t_hi);
  t_lo = O::select(flip, -t_lo, t_lo);
  const Compensated<L> half_pi = constant_pair<L>(0x1.921fb54442d18p+0, 0x1.1a62633145c07p-54);
  const Compensated<L> pi = constant_pair<L>(0x1.921fb54442d18p+1, 0x1.1a62633145c07p-53);
  const L k_hi = O::select(swap, half_pi.hi, O::select(neg_x, pi.hi, L(0)));
  const L k_lo = O::select(swap, half_pi.lo, O::select(neg_x, pi.lo, L(0)));
  L r_hi, r_lo;
  lane_fast_two_sum<L>(k_hi, t_hi, r_hi, r_lo);  // K >= π/2 > |θ'| unless K = 0
  r_lo = r_lo + (k_lo + t_lo);
  return {O::select(neg_y, -r_hi, r_hi), O::select(neg_y, -r_lo, r_lo)};
}

/// atan2 of plain values (no low parts), compensated as above.
template <typename L>
Compensated<L> atan2_compensated(const L& y, const L& x) {
  return atan2_compensated<L>(Compensated<L>{y, L(0)}, Compensated<L>{x, L(0)});
}

/// hi + lo rounded once.
template <typename L>
L rounded(const Compensated<L>& v) {
  return v.hi + v.lo;
}

}  // namespace rotkit::detail
