// rotkit kernels: angles — reduction of an angle to its canonical range, quarter-turn
// complements, and an atan2 accurate to ~2^-60 rad for the Euler extractions.
//
// Every function is a template on the lane type L (lane.hpp): one element (double, float,
// long double, jets) or a SIMD batch of doubles. No branch depends on a value: regimes are
// blended with lane_ops<L>::select.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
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

/// m ? a : b, lane by lane, for a condition that depends on the data (an octant, a sign):
/// lane_ops<L>::select, except for a double, where compilers turn the plain conditional into
/// a jump that mispredicts on such conditions and costs more than the arithmetic; there it is
/// a bit blend. Rare conditions (the lock, −π) use lane_ops<L>::select directly.
template <typename L>
L blend(const lane_mask_t<L>& m, const L& a, const L& b) {
  if constexpr (std::is_same_v<L, double>) {
    std::uint64_t ia, ib;
    std::memcpy(&ia, &a, sizeof ia);
    std::memcpy(&ib, &b, sizeof ib);
    const std::uint64_t all = std::uint64_t(0) - static_cast<std::uint64_t>(m);
    const std::uint64_t r = (ia & all) | (ib & ~all);
    double out;
    std::memcpy(&out, &r, sizeof out);
    return out;
  } else {
    return lane_ops<L>::select(m, a, b);
  }
}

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

/// An angle in [−π, π] (an atan2) made canonical: −π (rounded) reported as +π, −0 as +0. A
/// compensated atan2 within an ulp of ±π may round to the double beyond ±pi_hi (found by
/// fuzz_to_euler: 3.1415926535897936): every such value is the rotation by π, so it is pi_hi.
template <typename L>
L canonical_pi(const L& a) {
  using O = lane_ops<L>;
  using R = lane_real_t<L>;
  const L hi(pi_hi<R>());
  return O::select(O::lor(a <= -hi, hi < a), hi, a) + L(0);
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

/// a + π in (−π, π] for a in (−π, π], compensated: a − π for a > 0, a + π otherwise, both
/// already in range (only −π, from a tiny positive a, is reported as +π).
template <typename L>
L add_pi(const L& a) {
  using R = lane_real_t<L>;
  const L hi(pi_hi<R>()), lo(pi_lo<R>());
  return canonical_pi<L>(blend<L>(L(0) < a, (a - hi) - lo, (a + hi) + lo));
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
/// on every lane type alike. No library atan2 is used: SLEEF's (SIMD lanes) and glibc's are
/// up to 0.82 and 0.52 ulp, too much for the middle Euler angle near π, whose target is 2.5e-16
/// rad = 0.56 ulp.
///
/// Method: the octant reduction θ = ±(K ± θ'), θ' = atan(n/m) ∈ [0, π/4] with n <= m the
/// magnitudes of y and x; then θ' = atan(c) + atan(u) with the anchor c ∈ {0, 1/4, 1/2, 1}
/// nearest to n/m (powers of two, so c·m and c·n are exact), atan(c) a stored double-double,
/// and u = (n − c m)/(m + c n), |u| <= 0.164. n − c m is exact (Sterbenz: n/m lies in
/// [c/2, 2c] for the chosen c), m + c n is carried double-double (FastTwoSum), u too (one
/// division and its residual by TwoProd), and atan(u) = u + u³ P(u²) by its Taylor series
/// (10 terms: truncation u^23/23 < 2^-61; 12 for a wider R). The error terms not kept (u_lo·u²,
/// the rounding of u³ P and of the lo sums) are below 2^-61 each.
template <typename L>
Compensated<L> atan2_compensated(const Compensated<L>& y, const Compensated<L>& x) {
  using O = lane_ops<L>;
  using R = lane_real_t<L>;
  if constexpr (std::numeric_limits<R>::digits > 64) {
    // binary128 (long double on aarch64 Linux; no SIMD lanes): the double-double anchors and π
    // below would cap the result at ~2^-106 and the series would need twice the terms, while
    // the library's atan2 of this format is within 1 ulp (2^-112 relative). The low part is 0;
    // the conventions at y = ±0 are the method's (+π for x < 0, +0 for x = ±0).
    const L a = O::atan2(y.hi + y.lo, x.hi + x.lo);
    const auto on_axis = y.hi == L(0), left = x.hi < L(0);
    return {O::select(on_axis, O::select(left, L(pi_hi<R>()), L(0)), a),
            O::select(O::land(on_axis, left), L(pi_lo<R>()), L(0))};
  }
  const auto neg_y = y.hi < L(0), neg_x = x.hi < L(0);
  const L sign_y = blend<L>(neg_y, L(-1), L(1)), sign_x = blend<L>(neg_x, L(-1), L(1));
  const L ay_hi = sign_y * y.hi, ay_lo = sign_y * y.lo, ax_hi = sign_x * x.hi, ax_lo = sign_x * x.lo;
  const auto swap = ax_hi < ay_hi;
  const L n_hi = blend<L>(swap, ax_hi, ay_hi), n_lo = blend<L>(swap, ax_lo, ay_lo);
  const L m_max = blend<L>(swap, ay_hi, ax_hi);
  const L m_hi = O::select(m_max == L(0), L(1), m_max);  // atan2(0, 0): n = 0, any m > 0 gives 0
  const L m_lo = blend<L>(swap, ay_lo, ax_lo);

  // The anchor c for n/m in (1/8, 3/8] (c = 1/4), (3/8, 23/32] (1/2), (23/32, 1] (1); else 0.
  static constexpr double anchor[4] = {0, 0.25, 0.5, 1.0}, above_ratio[3] = {0.125, 0.375, 0.71875};
  static constexpr double atan_anchor[4][2] = {{0, 0},
                                               {0x1.f5b75f92c80ddp-3, 0x1.8ab6e3cf7afbdp-57},
                                               {0x1.dac670561bb4fp-2, 0x1.a2b7f222f65e2p-56},
                                               {0x1.921fb54442d18p-1, 0x1.1a62633145c07p-55}};
  L c, a_hi, a_lo;
  if constexpr (std::is_same_v<L, double>) {  // one element: an index, no blends
    const int k = int(above_ratio[0] * m_hi < n_hi) + int(above_ratio[1] * m_hi < n_hi) +
                  int(above_ratio[2] * m_hi < n_hi);
    c = anchor[k];
    a_hi = atan_anchor[k][0];
    a_lo = atan_anchor[k][1];
  } else {
    c = L(0), a_hi = L(0), a_lo = L(0);
    for (int k = 1; k <= 3; ++k) {
      const auto above = L(R(above_ratio[k - 1])) * m_hi < n_hi;
      const Compensated<L> a = constant_pair<L>(atan_anchor[k][0], atan_anchor[k][1]);
      c = blend<L>(above, L(R(anchor[k])), c);
      a_hi = blend<L>(above, a.hi, a_hi);
      a_lo = blend<L>(above, a.lo, a_lo);
    }
  }

  // u = (n − c m) / (m + c n) = tan(θ' − atan c), double-double.
  const L num_hi = n_hi - c * m_hi;  // exact: c·m exact, then Sterbenz
  const L num_lo = n_lo - c * m_lo;
  L den_hi, den_lo;
  lane_fast_two_sum<L>(m_hi, c * n_hi, den_hi, den_lo);  // m >= c n
  den_lo = den_lo + (m_lo + c * n_lo);
  const L inv = L(1) / den_hi;
  const L u_hi = num_hi * inv;
  L p, e;
  O::two_prod(u_hi, den_hi, p, e);
  const L u_lo = (((num_hi - p) - e) + (num_lo - u_hi * den_lo)) * inv;  // num_hi − p exact

  // atan(u) − u = u³ P(u²), P the Taylor series −1/3 + s/5 − s²/7 + ... (more terms for a
  // wider R: the truncation must stay below R's precision).
  // Evaluated by Estrin's scheme (pairs, then pairs of pairs in s², ...): a short dependency
  // chain for the scalar path, the same operation count for SIMD lanes. Products and sums as
  // written, not lane_ops::fma: fused on some lanes and not on others, it would round the tail
  // differently per tier, and the tail decides the last bit (and at ±π the sign) of the
  // angle, so every lane type (scalar, SSE2, AVX2, AVX-512, NEON) must get the same bits here.
  constexpr bool wide = std::numeric_limits<R>::digits > 53;
  const auto coef = [](int t) { return L(R(t % 2 ? 1 : -1) / R(2 * t + 3)); };
  const auto mad = [](const L& a, const L& b, const L& c) { return a * b + c; };
  const auto pair = [&](int t, const L& x) { return mad(coef(t + 1), x, coef(t)); };
  const L s = u_hi * u_hi, s2 = s * s, s4 = s2 * s2, s8 = s4 * s4;
  const L p0 = mad(pair(2, s), s2, pair(0, s)), p4 = mad(pair(6, s), s2, pair(4, s));
  const L p8 = wide ? mad(pair(10, s), s2, pair(8, s)) : pair(8, s);
  const L tail = u_hi * s * mad(p8, s8, mad(p4, s4, p0));

  // θ' = atan c + atan u, then the octant: θ = sign(y) (K ± θ').
  L t_hi, t_lo;
  lane_fast_two_sum<L>(a_hi, u_hi, t_hi, t_lo);  // |atan c| >= |u| unless c = 0
  t_lo = t_lo + (a_lo + (u_lo + tail));
  const auto flip = O::lor(O::land(swap, O::lnot(neg_x)), O::land(O::lnot(swap), neg_x));
  const L sign_t = blend<L>(flip, L(-1), L(1));
  t_hi = sign_t * t_hi;
  t_lo = sign_t * t_lo;
  const Compensated<L> half_pi = constant_pair<L>(0x1.921fb54442d18p+0, 0x1.1a62633145c07p-54);
  const Compensated<L> pi = constant_pair<L>(0x1.921fb54442d18p+1, 0x1.1a62633145c07p-53);
  const L k_hi = blend<L>(swap, half_pi.hi, blend<L>(neg_x, pi.hi, L(0)));
  const L k_lo = blend<L>(swap, half_pi.lo, blend<L>(neg_x, pi.lo, L(0)));
  L r_hi, r_lo;
  lane_fast_two_sum<L>(k_hi, t_hi, r_hi, r_lo);  // K >= π/2 > |θ'| unless K = 0
  r_lo = r_lo + (k_lo + t_lo);
  return {sign_y * r_hi, sign_y * r_lo};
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
