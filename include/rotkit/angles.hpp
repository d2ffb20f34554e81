// rotkit — angle helpers: degrees <-> radians and wrapping to (−π, π].
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>

#include "detail/checks.hpp"
#include "detail/kernels/angle.hpp"
#include "detail/kernels/precision.hpp"
#include "detail/kernels/rotation_vector.hpp"
#include "detail/numeric.hpp"
#include "errors.hpp"

namespace rotkit {

/// π in the scalar's precision (correctly rounded for float, double and long double).
template <typename T>
constexpr detail::real_t<T> pi() {
  return detail::pi_hi<detail::real_t<T>>();
}

namespace detail {
/// x·k rounded (nearly) once, k = π/180 or 180/π as a double-length constant
/// (kernels/degrees.hpp: scale_dd, which also keeps x near the largest double away from
/// the overflow of Dekker's split), in the kernels' working type (compute<T>), so e.g. 90°
/// gives the correctly rounded π/2 without a wider type. The kernel is lane-generic, so
/// jets and the batch engine's lanes scale the same way.
enum class DegScale { rad_per_deg, deg_per_rad };
template <typename T>
T scale_by(const T& x, DegScale k) {
  return compute<T>(
      [k](const auto& v) {
        using R = real_t<std::decay_t<decltype(v)>>;
        return k == DegScale::rad_per_deg ? scale_dd(v, rad_per_deg_hi<R>(), rad_per_deg_lo<R>())
                                          : scale_dd(v, deg_per_rad_hi<R>(), deg_per_rad_lo<R>());
      },
      x);
}

/// `deg` reduced modulo 360 into (−360, 360), exactly (fmod is exact; jets keep their
/// derivative). Angles already in that range are returned unchanged.
template <typename T>
T reduce_deg(const T& deg) {
  const auto v = value_of(deg);
  if (!(std::fabs(v) >= 360)) return deg;
  const auto r = std::fmod(v, static_cast<decltype(v)>(360));
  if constexpr (std::is_floating_point_v<T>) {
    return r;
  } else {
    return deg - T(v - r);
  }
}
}  // namespace detail

/// A rotation angle in degrees to radians: `deg` is first reduced modulo 360° exactly (fmod),
/// then multiplied by π/180 and rounded once. The reduction makes huge angles exact: 1e20° is
/// 280° modulo 360 and gives the radian value of 280° (multiplying first would lose the
/// residue: 1e20·π/180 is off by ~1e4 rad). Results are in (−2π, 2π); angles in (−360°, 360°)
/// are converted unreduced, e.g. 90° gives the correctly rounded π/2.
/// For quantities that are not rotation angles (rates in deg/s, accelerations) use
/// deg_to_rad_linear, which does not reduce. NaN and Inf propagate (callers validate).
template <typename T>
T deg_to_rad(const T& deg) {
  return detail::scale_by(detail::reduce_deg(deg), detail::DegScale::rad_per_deg);
}

/// x · π/180 rounded once, without reduction: for angular rates (deg/s → rad/s) and
/// accelerations, where 720°/s is not 0. NaN and Inf propagate.
template <typename T>
T deg_to_rad_linear(const T& x) {
  return detail::scale_by(x, detail::DegScale::rad_per_deg);
}

/// Radians to degrees: rad · 180/π, rounded (nearly) once (a double-length constant). No reduction: rates convert as they are, and rotkit's angles are already in range.
template <typename T>
T rad_to_deg(const T& rad) {
  return detail::scale_by(rad, detail::DegScale::deg_per_rad);
}

/// A rotation vector in degrees (length = angle in degrees, as scipy's degrees=True) to
/// radians. Vectors up to 360° long are scaled component by component (π/180, rounded once).
/// Longer ones are reduced by their *length* modulo 360° — never component by component,
/// which would change the rotation — and returned with length in [0°, 180°] converted to
/// radians (the same rotation): the length is computed as a triple-length sum
/// (detail::norm3_long), so e.g. (1e20, 0, 0)° becomes Rx(280°) = Rx(−80°) exactly, and a
/// general direction keeps ~2^-150 relative accuracy in its length before the reduction. Jets
/// are scaled unreduced.
/// @throws invalid_input when the vector is so long (beyond ~1.7e24° for double) that its length
///   modulo 360° cannot be determined from three components, unless it lies along a coordinate
///   axis (then any length is exact); give such rotations as axis-angle, whose angle is reduced
///   exactly. NaN and Inf propagate (callers validate).
template <typename T>
Eigen::Matrix<T, 3, 1> rotation_vector_deg_to_rad(const Eigen::Matrix<T, 3, 1>& r_deg);

/// rotation_vector_deg_to_rad without throwing: true where it returns (then `r_rad` is its
/// result, bit for bit), false where it throws (a vector too long to reduce; then `r_rad` is
/// left as it was and `message`, when given, receives the message it throws).
template <typename T>
bool try_rotation_vector_deg_to_rad(const Eigen::Matrix<T, 3, 1>& r_deg, Eigen::Matrix<T, 3, 1>& r_rad,
                                    std::string* message = nullptr) {
  using V = Eigen::Matrix<T, 3, 1>;
  const V linear(deg_to_rad_linear(r_deg[0]), deg_to_rad_linear(r_deg[1]), deg_to_rad_linear(r_deg[2]));
  if constexpr (!std::is_floating_point_v<T>) {
    r_rad = linear;
    return true;
  } else {
    if (!detail::all_finite(r_deg) || !(detail::norm3(r_deg[0], r_deg[1], r_deg[2]) > 360)) {
      r_rad = linear;
      return true;
    }
    const T max_error = detail::eps<T>() * 180;
    const detail::RotvecDegToRad<T> red = detail::compute<T>(
        [](const auto& r, const auto& tol) { return detail::rotvec_deg_to_rad_reduced(r, tol); }, r_deg, max_error);
    if (red.overflow) {  // the length overflows: the caller refuses it
      r_rad = linear;
      return true;
    }
    if (red.too_long) {
      if (message)
        *message = "the rotation vector (" + detail::fmt(r_deg[0]) + ", " + detail::fmt(r_deg[1]) + ", " +
                   detail::fmt(r_deg[2]) + ")° is " + detail::fmt(red.length_deg) + "° long: beyond ~" +
                   detail::fmt(T(detail::rotvec_deg_length_limit<detail::work_t<T>>(max_error))) +
                   "° its length modulo 360° cannot be determined from three components. "
                   "Give the rotation as axis-angle (its angle is reduced exactly), or reduce the length first";
      return false;
    }
    r_rad = red.r;
    return true;
  }
}

template <typename T>
Eigen::Matrix<T, 3, 1> rotation_vector_deg_to_rad(const Eigen::Matrix<T, 3, 1>& r_deg) {
  Eigen::Matrix<T, 3, 1> r;
  std::string message;
  if (!try_rotation_vector_deg_to_rad(r_deg, r, &message)) throw invalid_input("rotation_vector_deg_to_rad", message);
  return r;
}

/// A rotation vector in radians to degrees, component by component (180/π, rounded once),
/// keeping its length <= 180° exactly when the input's length is <= π (as rotkit's outputs
/// are): where rounding would make it longer, it is shortened by the fewest ulps.
template <typename T>
Eigen::Matrix<T, 3, 1> rotation_vector_rad_to_deg(const Eigen::Matrix<T, 3, 1>& r_rad) {
  using V = Eigen::Matrix<T, 3, 1>;
  V d(rad_to_deg(r_rad[0]), rad_to_deg(r_rad[1]), rad_to_deg(r_rad[2]));
  if constexpr (std::is_floating_point_v<T>) {
    using W = detail::work_t<T>;
    if (!(detail::norm3(r_rad[0], r_rad[1], r_rad[2]) <= detail::pi_hi<T>())) return d;
    const auto too_long = [](const V& v) {
      // The exact length: exact squares summed double-length (norm.hpp), against 180² = 32400.
      const detail::DD<W> parts[3] = {{W(v[0]), W(0)}, {W(v[1]), W(0)}, {W(v[2]), W(0)}};
      const detail::DD<W> l2 = detail::dd_renorm(detail::dd_sum_of_squares(parts));
      const bool exact = l2.hi > W(32400) || (l2.hi == W(32400) && l2.lo > W(0));
      return exact || detail::norm3(v[0], v[1], v[2]) > 180 || v.norm() > 180;
    };
    for (int it = 0; it < 16 && too_long(d); ++it) d *= T(1 - detail::eps<T>());
  }
  return d;
}

/// The angle equal to `a` modulo 2π in (−π, π] (radians). Angles already in range are
/// returned unchanged; others are reduced as atan2(sin a, cos a), whose argument reduction
/// is exact, so even a = 1e300 gives the true residue to ~1 ulp.
/// @throws non_finite_input for NaN/Inf.
template <typename T>
T wrap_to_pi(const T& a) {
  detail::require_finite(a, "wrap_to_pi", "the angle");
  return detail::compute_plain<T>([](const auto& x) { return detail::wrap_angle(x); }, a);
}

}  // namespace rotkit
