// Helpers of the tests of batch.hpp's element operations (tests/unit/test_batch_*.cpp): inputs,
// the scalar API's status of an element, bit comparisons, the Report's expected counts.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "rotkit/batch.hpp"
#include "rotkit/rotkit.hpp"

namespace batch_elements {

using rotkit::ConversionStatus;
using Status = ConversionStatus;
namespace batch = rotkit::batch;

constexpr double qnan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// k outputs at p are bit-identical to the k values at q.
inline ::testing::AssertionResult same_values(const double* p, const double* q, std::size_t k) {
  for (std::size_t c = 0; c < k; ++c)
    if (!same_bits(p[c], q[c]))
      return ::testing::AssertionFailure() << "component " << c << ": " << p[c] << " vs " << q[c];
  return ::testing::AssertionSuccess();
}

inline ::testing::AssertionResult all_nan(const double* p, std::size_t k) {
  for (std::size_t c = 0; c < k; ++c)
    if (!std::isnan(p[c])) return ::testing::AssertionFailure() << "component " << c << " = " << p[c] << ", not NaN";
  return ::testing::AssertionSuccess();
}

/// Uniform values in [lo, hi), from a fixed seed.
inline std::vector<double> uniform(std::size_t count, double lo, double hi, unsigned seed) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> d(lo, hi);
  std::vector<double> v(count);
  for (double& x : v) x = d(g);
  return v;
}

/// n random unit quaternions (any order: the four values are a unit vector).
inline std::vector<double> unit_quaternions(std::size_t n, unsigned seed) {
  std::vector<double> q = uniform(4 * n, -1, 1, seed);
  for (std::size_t i = 0; i < n; ++i) {
    double s = 0;
    for (int c = 0; c < 4; ++c) s += q[4 * i + c] * q[4 * i + c];
    s = std::sqrt(s);
    for (int c = 0; c < 4; ++c) q[4 * i + c] /= s;
  }
  return q;
}

/// The scalar API's reading of one quaternion in `order` (the checked constructors): its
/// status, as batch.hpp documents it (4 NaN/Inf, 8 zero, 9 non-unit).
inline Status scalar_quaternion(const double* p, batch::QuatOrder order, bool normalize,
                                rotkit::UnitQuaternion<double>& q) {
  for (int c = 0; c < 4; ++c)
    if (!std::isfinite(p[c])) return Status::non_finite;
  const rotkit::Quaterniond raw = order == batch::QuatOrder::wxyz
                                      ? rotkit::Quaterniond::from_wxyz(p[0], p[1], p[2], p[3])
                                      : rotkit::Quaterniond::from_xyzw(p[0], p[1], p[2], p[3]);
  try {
    q = normalize ? rotkit::UnitQuaternion<double>::normalized(raw) : rotkit::UnitQuaternion<double>::from_quaternion(raw);
  } catch (const rotkit::invalid_quaternion&) {
    return raw.norm() == 0 ? Status::zero_quaternion : Status::non_unit_quaternion;
  }
  return Status::ok;
}

inline Eigen::Vector3d vec(const double* p) { return Eigen::Vector3d(p[0], p[1], p[2]); }

inline Eigen::Matrix3d mat(const double* p) {
  Eigen::Matrix3d M;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) M(r, c) = p[3 * r + c];
  return M;
}

inline void put(double* p, const Eigen::Vector3d& v) {
  for (int k = 0; k < 3; ++k) p[k] = v[k];
}
inline void put(double* p, const Eigen::Matrix3d& M) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) p[3 * r + c] = M(r, c);
}
inline void put(double* p, batch::QuatOrder order, const rotkit::UnitQuaternion<double>& q) {
  const Eigen::Vector4d c = order == batch::QuatOrder::wxyz ? q.coeffs_wxyz() : q.coeffs_xyzw();
  for (int k = 0; k < 4; ++k) p[k] = c[k];
}

/// The Report a batch call must give for the expected statuses.
inline void expect_report(const batch::Report& r, const std::vector<Status>& expected) {
  std::size_t invalid = 0, first = SIZE_MAX;
  for (std::size_t i = 0; i < expected.size(); ++i)
    if (expected[i] != Status::ok) {
      if (invalid == 0) first = i;
      ++invalid;
    }
  EXPECT_EQ(r.invalid, invalid);
  EXPECT_EQ(r.first_invalid, first);
}

/// Element i's outputs (width w) and status against the expected: bits when ok, NaN when refused.
inline void expect_element(std::size_t i, Status expected, std::uint8_t status, const double* got,
                           const double* want, std::size_t w) {
  SCOPED_TRACE("element " + std::to_string(i));
  EXPECT_EQ(static_cast<int>(status), static_cast<int>(expected));
  if (expected == Status::ok)
    EXPECT_TRUE(same_values(got, want, w));
  else
    EXPECT_TRUE(all_nan(got, w));
}

}  // namespace batch_elements
