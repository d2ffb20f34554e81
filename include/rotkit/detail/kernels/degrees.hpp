// rotkit kernels: degree <-> radian scaling, rounded (nearly) once without a wider type.
#pragma once

#include <type_traits>

#include "../numeric.hpp"
#include "lane.hpp"
#include "norm.hpp"

namespace rotkit::detail {

// π/180 and 180/π as double-length constants k = hi + lo (|lo| <= ulp(hi)/2; from a
// 300-bit evaluation). For long double the head is the long double constant and the tail 0
// (a long double product rounded to long double is the old behaviour there); float computes
// in double (work_t<float>).
template <typename R>
constexpr R rad_per_deg_hi() {
  if constexpr (std::is_same_v<R, long double>) {
    return 3.14159265358979323846264338327950288L / 180;
  } else {
    return static_cast<R>(0x1.1df46a2529d39p-6);
  }
}
template <typename R>
constexpr R rad_per_deg_lo() {
  return std::is_same_v<R, long double> ? R(0) : static_cast<R>(0x1.5c1d8becdd291p-62);
}
template <typename R>
constexpr R deg_per_rad_hi() {
  if constexpr (std::is_same_v<R, long double>) {
    return 180 / 3.14159265358979323846264338327950288L;
  } else {
    return static_cast<R>(0x1.ca5dc1a63c1f8p+5);
  }
}
template <typename R>
constexpr R deg_per_rad_lo() {
  return std::is_same_v<R, long double> ? R(0) : static_cast<R>(-0x1.1e7ab456405f9p-49);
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
