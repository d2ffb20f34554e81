// rotkit kernels: Shoemake's map from three uniform numbers to a uniform unit quaternion
// (random.hpp has the method and its references). Lane-generic, so UniformRotationSampler
// and the batch engine's sampler (batch::random_quaternions) compute it the same way.
#pragma once

#include "inline.hpp"
#include "lane.hpp"
#include "norm.hpp"
#include "precision.hpp"
#include "types.hpp"

namespace rotkit::detail {

/// q = (√(1−u₁) sin 2πu₂, √(1−u₁) cos 2πu₂, √u₁ sin 2πu₃, √u₁ cos 2πu₃) as (w, x, y, z) for
/// u₁, u₂, u₃ in [0, 1): normalized (a no-op to ~1 ulp, so the unit invariant holds whatever
/// the sine and cosine's rounding) and canonical (w >= 0).
template <typename T>
ROTKIT_KERNEL_INLINE Vec4<T> shoemake_quat(const Vec3<T>& u) {
  using O = lane_ops<T>;
  constexpr double two_pi = 6.283185307179586476925286766559;
  const T r1 = O::sqrt(T(1) - u[0]), r2 = O::sqrt(u[0]);
  T sa, ca, sb, cb;
  O::sincos(T(T(two_pi) * u[1]), sa, ca);
  O::sincos(T(T(two_pi) * u[2]), sb, cb);
  return quat_canonical<T>(quat_normalized<T>(Vec4<T>(r1 * sa, r1 * ca, r2 * sb, r2 * cb)));
}

}  // namespace rotkit::detail
