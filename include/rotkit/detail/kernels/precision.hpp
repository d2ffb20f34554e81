// rotkit kernels: the one precision mechanism at the kernel boundary.
//
// Every kernel is written once, on its working scalar W, and knows nothing about rounding.
// A public function that wants the result for scalar T calls
//
//     detail::compute<T>(kernel, args...)
//
// which (1) widens each argument to W = work_t<T> (plain casts: exact), (2) calls the kernel
// on the W arguments, and (3) narrows the result to T with the rounding that belongs to the
// kind of result (narrow<T>, below). The kernel's return type says the kind:
//
//   scalar, Vec3/Vec4/Mat3 ........ rounded to nearest, entry by entry (a plain cast);
//   CanonicalQuat<W> .............. rounded, then given the canonical sign (CONVENTIONS §4)
//                                   in T, so a component that rounds to zero cannot leave
//                                   the sign undecided;
//   RotationVector<W> ............. round_rotvec: rounded keeping the length <= π;
//   EulerResult<W> ................ rounded, outer angles kept in (−π, π] (reduce_to_pi);
//   PolarResult<W> ................ its matrix and singular values rounded, status kept.
//
// work_t<T> is double for float and T itself otherwise (double, long double, jets): the
// double path uses no wider type, its kernels get their accuracy from error-free
// transformations (lane.hpp, norm.hpp's double-length helpers), so for double compute<T> is a
// plain call and the narrowings are the identity (round_rotvec included: the kernels keep
// |r| <= π themselves). This is the only place the library changes precision. Kernels that
// are exact (sign changes, power-of-two scaling, permutations) are called directly on T.
#pragma once

#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>

#include "../numeric.hpp"
#include "inline.hpp"
#include "lane.hpp"
#include "norm.hpp"
#include "types.hpp"

namespace rotkit::detail {

/// The working scalar of the kernels for a caller's scalar T.
/// double for float (float may compute in double); T itself for double (the double path uses
/// no long double: its accuracy comes from error-free transformations, lane.hpp), long double
/// and jets.
template <typename T>
using work_t = std::conditional_t<std::is_same_v<T, float>, double, T>;

/// A canonical unit quaternion (w, x, y, z): narrowed by rounding, then canonical sign.
template <typename T>
struct CanonicalQuat {
  Vec4<T> q;
};

/// A rotation vector of length <= π: narrowed by round_rotvec.
template <typename T>
struct RotationVector {
  Vec3<T> r;
};

/// Canonical sign (CONVENTIONS §4): w >= 0; if w == 0, the first non-zero of x, y, z > 0.
/// Lane-generic: the sign flips where the first non-zero component is negative (NaN
/// components compare false and never flip).
template <typename T>
ROTKIT_KERNEL_INLINE auto quat_canonical_flips(const Vec4<T>& q) {
  using O = lane_ops<T>;
  const T zero(0);
  auto flip = q[3] < zero;
  for (int i = 2; i >= 0; --i) flip = O::lor(q[i] < zero, O::land(q[i] == zero, flip));
  return flip;
}
template <typename T>
ROTKIT_KERNEL_INLINE Vec4<T> quat_canonical(const Vec4<T>& q) {
  using O = lane_ops<T>;
  const auto flip = quat_canonical_flips(q);
  return Vec4<T>(O::select(flip, T(-q[0]), q[0]), O::select(flip, T(-q[1]), q[1]), O::select(flip, T(-q[2]), q[2]),
                 O::select(flip, T(-q[3]), q[3]));
}

/// Rounds a rotation vector computed in the wider type W (length <= π in W) to T, keeping
/// its length <= π (float computed in double; for T = W it is the identity). Rounding the three components to nearest may lengthen the vector by up
/// to ~ulp(π)/2, so of the nearby roundings (each component up to 2 ulp shorter or 1 ulp
/// longer than nearest) the one closest to rw is taken whose exact length (evaluated in W) is
/// <= pi_hi<T>() (the T nearest below π) and whose length evaluated in T (norm3, and Eigen's
/// norm() that callers use) does not round above it either. If none qualifies, components are
/// stepped one ulp towards zero (the smallest step that suffices, else the largest) until one
/// does. Off π this is plain rounding to nearest; at π it costs ~2e-16 rad.
template <typename T, typename W>
Vec3<T> round_rotvec(const Vec3<W>& rw) {
  if constexpr (std::is_same_v<T, W>) {
    return rw;  // no wider type: nothing to round
  } else {
    const W limit = pi_hi<T>();
    const auto fits = [&](const Vec3<T>& r, W& len) {
      const Vec3<W> c = r.template cast<W>();
      len = norm3(c[0], c[1], c[2]);
      return len <= limit && norm3(r[0], r[1], r[2]) <= pi_hi<T>() && r.norm() <= pi_hi<T>();
    };
    Vec3<T> r = rw.template cast<T>();
    W len = 0;
    if (fits(r, len)) return r;
    // Nearby roundings: each component moved 0, 1 or 2 ulp towards zero or 1 ulp away from
    // it; the closest one to rw that fits wins.
    bool found = false;
    W best_d = 0;
    Vec3<T> best = r;
    const auto moved = [](T v, int k) {  // k > 0: k ulp towards zero; k < 0: away from it
      if (v == 0) return v;
      const T away = v > 0 ? std::numeric_limits<T>::infinity() : -std::numeric_limits<T>::infinity();
      for (; k > 0; --k) v = std::nextafter(v, T(0));
      for (; k < 0; ++k) v = std::nextafter(v, away);
      return v;
    };
    for (int mask = 0; mask < 64; ++mask) {
      Vec3<T> c;
      for (int i = 0; i < 3; ++i) c[i] = moved(r[i], ((mask >> (2 * i)) & 3) - 1);
      W l = 0;
      if (!fits(c, l)) continue;
      const W d = (c.template cast<W>() - rw).squaredNorm();
      if (!found || d < best_d) found = true, best_d = d, best = c;
    }
    if (found) return best;
    for (int it = 0; it < 32 && !fits(r, len); ++it) {
      // Needed shortening; when only the length evaluated in T is too long, a step of the
      // largest component (which moves that evaluation by ~1 ulp) is what helps.
      const W needed = len > limit ? len - limit : std::numeric_limits<W>::infinity();
      int pick = -1, largest = -1;
      W pick_eff = 0, largest_eff = 0;
      for (int i = 0; i < 3; ++i) {
        if (r[i] == 0) continue;
        const W a = std::fabs(W(r[i]));
        const W eff = a * (a - std::fabs(W(std::nextafter(r[i], T(0))))) / len;  // shortening of |r|
        if (eff >= needed && (pick < 0 || eff < pick_eff)) pick = i, pick_eff = eff;
        if (largest < 0 || eff > largest_eff) largest = i, largest_eff = eff;
      }
      const int m = pick >= 0 ? pick : largest;
      if (m < 0) break;
      r[m] = std::nextafter(r[m], T(0));
    }
    return r;
  }
}

// ---- widening (exact) --------------------------------------------------------------------

/// A unit quaternion (w, x, y, z) as a kernel input: widened by a cast and, when the working
/// type is wider, renormalized there (so its norm is 1 to the working precision).
template <typename T>
struct UnitQuatIn {
  Vec4<T> q;
};

/// Marks a kernel input as a unit quaternion (see UnitQuatIn).
template <typename T>
UnitQuatIn<T> unit_quat_in(const Vec4<T>& q) {
  return {q};
}

template <typename X>
struct is_unit_quat_in : std::false_type {};
template <typename T>
struct is_unit_quat_in<UnitQuatIn<T>> : std::true_type {
  using scalar = T;
};

template <typename W, typename X>
decltype(auto) widen(const X& x) {
  if constexpr (std::is_base_of_v<Eigen::MatrixBase<X>, X>) {
    if constexpr (std::is_same_v<typename X::Scalar, W>) {
      return (x);
    } else {
      using Plain = Eigen::Matrix<W, X::RowsAtCompileTime, X::ColsAtCompileTime>;
      return Plain(x.template cast<W>());
    }
  } else if constexpr (is_unit_quat_in<X>::value) {
    if constexpr (std::is_same_v<typename is_unit_quat_in<X>::scalar, W>) {
      return Vec4<W>(x.q);
    } else {
      return quat_normalized<W>(x.q.template cast<W>());
    }
  } else if constexpr (std::is_floating_point_v<X> && std::is_floating_point_v<W>) {
    return W(x);
  } else {
    return (x);  // axes, flags, jets: passed through
  }
}

// ---- narrowing: one overload per kind of result --------------------------------------------

template <typename T, typename W>
auto narrow(const W& x) -> std::enable_if_t<!std::is_base_of_v<Eigen::MatrixBase<W>, W>, T> {
  return T(x);
}
template <typename T, typename W, int R, int C>
Eigen::Matrix<T, R, C> narrow(const Eigen::Matrix<W, R, C>& x) {
  if constexpr (std::is_same_v<T, W>) {
    return x;
  } else {
    return x.template cast<T>();
  }
}
template <typename T, typename W>
Vec4<T> narrow(const CanonicalQuat<W>& x) {
  return quat_canonical<T>(narrow<T>(x.q));
}
template <typename T, typename W>
Vec3<T> narrow(const RotationVector<W>& x) {
  return round_rotvec<T, W>(x.r);
}

/// Calls `kernel` on the arguments widened to work_t<T> and narrows its result to T (see
/// the file comment). Result kinds are those with a narrow<T> overload.
template <typename T, typename Kernel, typename... Args>
auto compute(Kernel&& kernel, const Args&... args) {
  using W = work_t<T>;
  return narrow<T>(std::forward<Kernel>(kernel)(widen<W>(args)...));
}

/// Calls `kernel` on the arguments as they are, in the caller's scalar T (no widening; the
/// result kinds unwrap as with compute). For the operations whose accuracy target is met in
/// T (products, rotating a vector, the rate maps, exp/log of general quaternions).
template <typename T, typename Kernel, typename... Args>
auto compute_plain(Kernel&& kernel, const Args&... args) {
  return narrow<T>(std::forward<Kernel>(kernel)(args...));
}

}  // namespace rotkit::detail
