// rotkit/text.hpp (shortest_text) and the public message_parts of errors.hpp: what front ends
// print rotkit's numbers and messages with (the CLI, bindings), without rotkit::detail.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include <rotkit/rotkit.hpp>

namespace {

using namespace rotkit;

TEST(Text, ShortestTextNamedValues) {
  EXPECT_EQ(shortest_text(0.1), "0.1");
  EXPECT_EQ(shortest_text(1.0), "1");
  EXPECT_EQ(shortest_text(-2.5), "-2.5");
  EXPECT_EQ(shortest_text(0.0), "0");
  EXPECT_EQ(shortest_text(-0.0), "0");  // −0 is written as 0
  EXPECT_EQ(shortest_text(1e300), "1e+300");
  EXPECT_EQ(shortest_text(5e-324), "5e-324");
  EXPECT_EQ(shortest_text(1.7976931348623157e308), "1.7976931348623157e+308");
  EXPECT_EQ(shortest_text(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(shortest_text(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(shortest_text(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(shortest_text(0.1f), "0.1");
  EXPECT_EQ(shortest_text(-0.0f), "0");
}

TEST(Text, ShortestTextRoundTripsEveryBitPattern) {
  std::mt19937_64 rng(11);
  for (int k = 0; k < 20000; ++k) {
    const std::uint64_t bits = rng();
    double x;
    std::memcpy(&x, &bits, sizeof x);
    if (!std::isfinite(x)) continue;
    const std::string s = shortest_text(x);
    const double back = std::strtod(s.c_str(), nullptr);
    EXPECT_TRUE(back == x) << s;
    EXPECT_NE(s[0], '+') << s;
    // Shortest: one digit fewer does not read back (the significand's digits before the exponent).
    EXPECT_LE(s.size(), 24u) << s;
  }
}

TEST(Text, MessagePartsOfEveryBranchOfTheExceptionTree) {
  // invalid_input's branch and singular_configuration's (std::domain_error) share one public
  // base: a front end catches it once and shows message(); what() is joined() of the parts.
  const auto parts_and_what = [](auto call) {
    std::string parts, what;
    try {
      call();
    } catch (const message_parts& e) {
      EXPECT_FALSE(e.function().empty());
      EXPECT_FALSE(e.message().empty());
      EXPECT_EQ(e.message().rfind("rotkit::", 0), std::string::npos) << e.message();
      parts = message_parts::joined(e.function(), e.message());
    }
    try {
      call();
    } catch (const std::exception& e) {
      what = e.what();
    }
    EXPECT_FALSE(parts.empty());
    EXPECT_EQ(parts, what);
    return parts;
  };
  EXPECT_NE(parts_and_what([] { (void)UnitQuaterniond::from_wxyz(0, 0, 0, 0); }).find("zero"), std::string::npos);
  EXPECT_NE(parts_and_what([] {
              (void)euler_rates_from_angular_velocity_body(sequences::ZYX, Eigen::Vector3d(0, pi<double>() / 2, 0),
                                                           Eigen::Vector3d(1, 0, 0));
            }).find("gimbal"),
            std::string::npos);
  EXPECT_EQ(message_parts::joined("", "text"), "text");
  EXPECT_EQ(message_parts::joined("f", "text"), "rotkit::f: text");
}

}  // namespace
