// rotkit kernels: degree <-> radian scaling, rounded (nearly) once without a wider type.
#pragma once

#include <limits>
#include <type_traits>

#include "../numeric.hpp"
#include "inline.hpp"
#include "lane.hpp"
#include "norm.hpp"

namespace rotkit::detail {

// π/180 and 180/π as double-length constants k = hi + lo (|lo| <= ulp(hi)/2; from a
// 300-bit evaluation), one pair per format of R: binary64, x87's 64-bit long double and
// binary128 long double (aarch64 Linux), so that 90° gives the correctly rounded π/2 in each.
// float computes in double (work_t<float>).
template <typename R>
constexpr R rad_per_deg_hi() {
  constexpr int digits = std::numeric_limits<R>::digits;
  static_assert(digits == 53 || digits == 64 || digits == 113, "rad_per_deg: a format without its constant");
  if constexpr (digits == 53) return static_cast<R>(0x1.1df46a2529d39p-6);
  else if constexpr (digits == 64) return static_cast<R>(0x1.1df46a2529d3915cp-6L);
  else return static_cast<R>(0x1.1df46a2529d3915c1d8becdd290cp-6L);
}
template <typename R>
constexpr R rad_per_deg_lo() {
  constexpr int digits = std::numeric_limits<R>::digits;
  if constexpr (digits == 53) return static_cast<R>(0x1.5c1d8becdd291p-62);
  else if constexpr (digits == 64) return static_cast<R>(0x1.d8becdd290b89b2p-74L);
  else return static_cast<R>(-0x1.d937fa428857f250ca38d7eab25ap-120L);
}
template <typename R>
constexpr R deg_per_rad_hi() {
  constexpr int digits = std::numeric_limits<R>::digits;
  static_assert(digits == 53 || digits == 64 || digits == 113, "deg_per_rad: a format without its constant");
  if constexpr (digits == 53) return static_cast<R>(0x1.ca5dc1a63c1f8p+5);
  else if constexpr (digits == 64) return static_cast<R>(0x1.ca5dc1a63c1f7b86p+5L);
  else return static_cast<R>(0x1.ca5dc1a63c1f7b86152ea6fe81a5p+5L);
}
template <typename R>
constexpr R deg_per_rad_lo() {
  constexpr int digits = std::numeric_limits<R>::digits;
  if constexpr (digits == 53) return static_cast<R>(-0x1.1e7ab456405f9p-49);
  else if constexpr (digits == 64) return static_cast<R>(0x1.52ea6fe81a4afae6p-63L);
  else return static_cast<R>(-0x1.41465beaed041a07e91992ec5eb2p-109L);
}

/// x·(k_hi + k_lo): x·k_hi exactly (TwoProd) plus x·k_lo, rounded once. The result is the
/// correctly rounded x·k except when x·k lies within ~2^-100 relative of a rounding
/// boundary (e.g. 90° gives the correctly rounded π/2). Lane-generic; jets get k as the
/// derivative factor (two_prod's tail is 0 for them, k_lo still enters).
/// Beyond 2^900 x is scaled by 2^-600 first and the product scaled back (both exact): the
/// TwoProd of lanes without FMA (Dekker's split) overflows to NaN beyond ~2^996.
template <typename L>
ROTKIT_KERNEL_INLINE L scale_dd(const L& x, lane_real_t<L> k_hi, lane_real_t<L> k_lo) {
  using O = lane_ops<L>;
  const auto huge = O::abs(x) > L(0x1p900);
  const L xs = x * O::select(huge, L(0x1p-600), L(1));
  L p, e;
  O::two_prod(xs, L(k_hi), p, e);
  return (p + (e + xs * L(k_lo))) * O::select(huge, L(0x1p600), L(1));
}

}  // namespace rotkit::detail
