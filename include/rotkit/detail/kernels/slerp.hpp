// rotkit kernels: spherical linear interpolation q0 ⊗ (q0* ⊗ q1)^t (CONVENTIONS §4).
#pragma once

#include "precision.hpp"
#include "quaternion.hpp"
#include "rotation_vector.hpp"
#include "types.hpp"

namespace rotkit::detail {

/// Does the shorter arc from q0 to q1 pass through −q1 (q0 · q1 < 0)? Decided in the caller's
/// scalar, before widening, so that the arc does not depend on the working type.
template <typename T>
bool slerp_flips(const Vec4<T>& q0, const Vec4<T>& q1) {
  return value_of(q0.dot(q1)) < 0;
}

/// The slerp result and the tangent t · log(q0* ⊗ q1) it was formed from (the caller checks
/// the tangent: t times the angle can overflow, or be too long to reduce modulo 2π).
template <typename T>
struct SlerpResult {
  Vec3<T> tangent;
  Vec4<T> q;
};

template <typename T, typename W>
SlerpResult<T> narrow(const SlerpResult<W>& s) {
  return {narrow<T>(s.tangent), narrow<T>(s.q)};
}

/// Slerp along the shorter arc (q1 replaced by −q1 when `flip`), computed through log/exp, so
/// it is exact for tiny angles (no 0/0) and for nearly antipodal inputs. Called through
/// compute<T>: done in T, the five roundings of log, scale, exp, product and normalization
/// added up to 1e-15 rad.
template <typename T>
SlerpResult<T> slerp(const Vec4<T>& a, const Vec4<T>& b_in, const T& t, bool flip) {
  const Vec4<T> b = flip ? Vec4<T>(-b_in) : b_in;
  const Vec4<T> d = quat_mul<T>(quat_conjugate<T>(a), b);
  const Vec3<T> r = quat_to_rotvec<T>(d).r * t;
  const Vec4<T> p = quat_mul<T>(a, rotvec_to_quat<T>(r));
  return {r, quat_normalized<T>(p)};
}

}  // namespace rotkit::detail
