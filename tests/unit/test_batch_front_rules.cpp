// The library's rules that the front ends (the Python Slerp and RotationSpline, Rotation.apply)
// apply by calling them instead of writing their own: check_key_times (spline.hpp), the rule
// for key times, with its messages; and RotationSpline, which applies the same rule;
// batch::require_finite_vector, the message of a refused vector operand.
// Conventions: CONVENTIONS.md §6 (bad input: refused with a message naming the entry).
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include <rotkit/batch.hpp>
#include <rotkit/spline.hpp>

#include "reference.hpp"

namespace {

using rotkit::invalid_input;
using rotkit::non_finite_input;

constexpr double inf = std::numeric_limits<double>::infinity();
const double qnan = std::numeric_limits<double>::quiet_NaN();

TEST(FrontRulesKeyTimes, IncreasingFiniteTimesPass) {
  const std::vector<double> t = {-1e300, -1.0, 0.0, 5e-324, 1e-300, 2.0, 1e300};
  EXPECT_NO_THROW(rotkit::check_key_times(t.data(), t.size(), "Slerp"));
  EXPECT_NO_THROW(rotkit::check_key_times(t.data(), 1, "Slerp"));
  EXPECT_NO_THROW(rotkit::check_key_times(t.data(), 0, "Slerp"));
}

TEST(FrontRulesKeyTimes, NonFiniteTimeIsNamedAtEveryPosition) {
  for (const double bad : {qnan, inf, -inf})
    for (std::size_t k = 0; k < 4; ++k) {
      std::vector<double> t = {0.0, 1.0, 2.0, 3.0};
      t[k] = bad;
      const std::string msg =
          ref::thrown_message<non_finite_input>([&] { rotkit::check_key_times(t.data(), t.size(), "Slerp"); });
      EXPECT_TRUE(ref::contains(msg, "Slerp: times[" + std::to_string(k) + "] is NaN or Inf (")) << msg;
      EXPECT_TRUE(ref::contains(msg, "key times must be finite")) << msg;
    }
}

TEST(FrontRulesKeyTimes, NaNIsNamedBeforeAnEarlierOrderError) {
  // times[1] <= times[0] comes first, but the NaN later is the one named: a NaN compares false
  // with everything, so an order message about it would mislead.
  const std::vector<double> t = {1.0, 0.0, qnan};
  const std::string msg =
      ref::thrown_message<non_finite_input>([&] { rotkit::check_key_times(t.data(), t.size(), "w"); });
  EXPECT_TRUE(ref::contains(msg, "times[2] is NaN or Inf")) << msg;
}

TEST(FrontRulesKeyTimes, NotIncreasingIsNamedAtEveryPosition) {
  for (const double step : {0.0, -1.0})  // equal, or decreasing
    for (std::size_t k = 1; k < 4; ++k) {
      std::vector<double> t = {0.0, 1.0, 2.0, 3.0};
      t[k] = t[k - 1] + step;
      const std::string msg = ref::thrown_message<invalid_input>(
          [&] { rotkit::check_key_times(t.data(), t.size(), "RotationSpline"); });
      EXPECT_TRUE(ref::contains(msg, "RotationSpline: times are not strictly increasing: times[" +
                                         std::to_string(k) + "] = ")) << msg;
      EXPECT_TRUE(ref::contains(msg, " <= times[" + std::to_string(k - 1) + "] = ")) << msg;
      EXPECT_TRUE(ref::contains(msg, "sort the keys and drop duplicates")) << msg;
    }
}

TEST(FrontRulesKeyTimes, SignedZerosAreEqualTimes) {
  const std::vector<double> t = {0.0, -0.0, 1.0};
  EXPECT_THROW(rotkit::check_key_times(t.data(), t.size(), "Slerp"), invalid_input);
}

TEST(FrontRulesKeyTimes, RotationSplineAppliesTheSameRule) {
  const std::vector<rotkit::UnitQuaternion<double>> q(3);  // identities
  const std::vector<double> flat = {0.0, 1.0, 1.0}, nan_time = {0.0, qnan, 2.0};
  ref::expect_throw<invalid_input>([&] { rotkit::RotationSpline<double> s(flat, q); }, "RotationSpline",
                                          "times are not strictly increasing: times[2] = 1 <= times[1] = 1");
  ref::expect_throw<non_finite_input>([&] { rotkit::RotationSpline<double> s(nan_time, q); },
                                             "RotationSpline", "times[1] is NaN or Inf");
}

TEST(FrontRulesVectors, FiniteVectorPasses) {
  const double v[] = {1e308, -5e-324, 0.0};
  EXPECT_NO_THROW(rotkit::batch::require_finite_vector(v, 0, "vectors"));
}

TEST(FrontRulesVectors, NonFiniteComponentIsNamedAtEveryPosition) {
  for (const double bad : {qnan, inf, -inf})
    for (int c = 0; c < 3; ++c) {
      double v[] = {1.0, 2.0, 3.0};
      v[c] = bad;
      const std::string msg =
          ref::thrown_message<non_finite_input>([&] { rotkit::batch::require_finite_vector(v, 7, "vectors"); });
      std::string parts[] = {"1", "2", "3"};
      parts[c] = std::isnan(bad) ? "nan" : bad > 0 ? "inf" : "-inf";
      EXPECT_EQ(msg, "vectors[7]: vector (" + parts[0] + ", " + parts[1] + ", " + parts[2] +
                         ") has a NaN or Inf component; finite values are required");
    }
}

}  // namespace
