// ============================================================================================
// TEMPORARY — engine branch only. Stand-ins for library functions that the lead's issue-7
// branch adds (rotkit/angles.hpp: deg_to_rad_linear, rotation_vector_deg_to_rad,
// rotation_vector_rad_to_deg; rotkit/axis_angle.hpp: AxisAngle<T>::normalized; and throw sites
// that pass function and message apart, so that message() has no "rotkit::" prefix).
// conversion.hpp is written against the final names; delete this file, its #include in
// conversion.hpp and the two detail::pending:: calls there once main has those functions.
// ============================================================================================
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>

#include "../angles.hpp"
#include "../axis_angle.hpp"
#include "../errors.hpp"
#include "kernels.hpp"
#include "numeric.hpp"

namespace rotkit {

/// Stand-in: rates in deg/s → rad/s, x·π/180 with no reduction (today's deg_to_rad).
template <typename T>
T deg_to_rad_linear(const T& deg) {
  return deg_to_rad(deg);
}

/// Stand-in: a rotation vector in degrees → radians, its length reduced modulo 360°.
template <typename T>
Eigen::Matrix<T, 3, 1> rotation_vector_deg_to_rad(const Eigen::Matrix<T, 3, 1>& r_deg) {
  Eigen::Matrix<T, 3, 1> r = r_deg;
  const T len = detail::norm3(r[0], r[1], r[2]);
  if (detail::is_finite(len) && len > T(360)) r *= std::fmod(len, T(360)) / len;
  return Eigen::Matrix<T, 3, 1>(deg_to_rad(r[0]), deg_to_rad(r[1]), deg_to_rad(r[2]));
}

/// Stand-in: a rotation vector in radians → degrees with |r| <= 180° exactly.
template <typename T>
Eigen::Matrix<T, 3, 1> rotation_vector_rad_to_deg(const Eigen::Matrix<T, 3, 1>& r_rad) {
  Eigen::Matrix<T, 3, 1> d(rad_to_deg(r_rad[0]), rad_to_deg(r_rad[1]), rad_to_deg(r_rad[2]));
  const auto too_long = [&d] {
    long double s = 0;
    for (int i = 0; i < 3; ++i) s += static_cast<long double>(d[i]) * static_cast<long double>(d[i]);
    return s > 32400.0L;
  };
  for (int k = 0; k < 8 && too_long(); ++k)
    for (int i = 0; i < 3; ++i) d[i] = std::nextafter(d[i], T(0));
  return d;
}

namespace detail::pending {

/// Stand-in for AxisAngle<T>::normalized(axis, angle): axis/‖axis‖ (exact for tiny and huge
/// axes). @throws non_finite_input, invalid_input (zero axis).
template <typename T>
AxisAngle<T> axis_angle_normalized(const Eigen::Matrix<T, 3, 1>& axis, const T& angle) {
  require_finite_vector(axis, "AxisAngle::normalized", "the axis");
  require_finite(angle, "AxisAngle::normalized", "the angle");
  if (value_of(norm3(axis[0], axis[1], axis[2])) == 0)
    throw invalid_input("rotkit::AxisAngle::normalized: the axis is zero; it has no direction");
  const Eigen::Matrix<T, 3, 1> n = quat_normalized<T>(Vec4<T>(T(0), axis[0], axis[1], axis[2])).template tail<3>();
  return AxisAngle<T>(n, angle);
}

/// Stand-in for e.message() once every throw site passes function and message apart.
inline std::string message_of(const message_parts& e) {
  const std::string& m = e.message();
  if (!e.function().empty() || m.rfind("rotkit::", 0) != 0) return m;
  const auto colon = m.find(": ");
  return colon == std::string::npos ? m : m.substr(colon + 2);
}

}  // namespace detail::pending
}  // namespace rotkit
