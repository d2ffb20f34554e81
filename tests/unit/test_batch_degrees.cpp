// batch.hpp's degrees by the double factor (numpy's deg2rad / rad2deg, scipy's degrees=True):
// x · d with d = π/180 (180/π) rounded to the nearest double, one rounding. The reference is
// independent of the library: d from a binary128 π, and the exact product x · d (106 bits, exact
// in binary128) rounded once to double; plus values numpy 1.24 gives (np.deg2rad(30.0).hex(), ...).
// Also: not rotkit's own deg_to_rad_linear, in place, threads, statuses, NaN/Inf, null arrays.
// Conventions: CONVENTIONS.md §6 (bad input: NaN and Inf propagate here, as in numpy).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <rotkit/angles.hpp>
#include <rotkit/batch.hpp>

#include "binary128.hpp"

namespace {

namespace batch = rotkit::batch;

std::uint64_t bits(double x) {
  std::uint64_t u;
  std::memcpy(&u, &x, sizeof u);
  return u;
}

// π to 50 digits, parsed in binary128 (eps 1.9e-34): the factors rounded once to double.
binary128 pi128() {
  return strtoflt128("3.14159265358979323846264338327950288419716939937510", nullptr);
}
double rad_per_deg_reference() { return static_cast<double>(pi128() / 180); }
double deg_per_rad_reference() { return static_cast<double>(180 / pi128()); }

/// x · d rounded once: the product of two doubles is exact in binary128's 113 bits.
double exact_product_rounded(double x, double d) {
  return static_cast<double>(static_cast<binary128>(x) * static_cast<binary128>(d));
}

/// Values of every kind: degrees of every size, subnormal products, overflow, zeros of both
/// signs, NaN and Inf.
std::vector<double> inputs() {
  std::vector<double> x = {0.0, -0.0, 1.0, 30.0, 45.0, 60.0, 90.0, -120.0, 180.0, 270.0, 360.0, 720.0, 0.1, 1e-300,
                           5e-324, 1e-310, 1e20, 1e300, 1.7976931348623157e308, -1.7976931348623157e308,
                           std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::quiet_NaN()};
  std::mt19937_64 rng(20261222);
  std::uniform_real_distribution<double> u(-720, 720), e(-320, 308);
  for (int i = 0; i < 4000; ++i) x.push_back(u(rng));
  for (int i = 0; i < 1000; ++i) x.push_back((i % 2 ? -1 : 1) * std::pow(10.0, e(rng)));
  return x;
}

void expect_same_bits(const std::vector<double>& got, const std::vector<double>& want, const std::vector<double>& x) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    if (std::isnan(want[i])) {
      EXPECT_TRUE(std::isnan(got[i])) << "x = " << x[i];
    } else {
      EXPECT_EQ(bits(got[i]), bits(want[i])) << "x = " << x[i] << ": got " << got[i] << ", want " << want[i];
    }
  }
}

TEST(BatchDegrees, TheFactorIsTheDoubleNearestPiOver180) {
  // The factor the functions use is what they give for 1 (1 · d is exact).
  double one = 1.0, d = 0.0, k = 0.0;
  batch::deg_to_rad_by_double_factor(&one, &d, 1);
  batch::rad_to_deg_by_double_factor(&one, &k, 1);
  EXPECT_EQ(bits(d), bits(rad_per_deg_reference()));
  EXPECT_EQ(bits(k), bits(deg_per_rad_reference()));
  // numpy's constants, NPY_PI/180.0 and 180.0/NPY_PI, are those doubles too.
  EXPECT_EQ(bits(d), bits(rotkit::pi<double>() / 180.0));
  EXPECT_EQ(bits(k), bits(180.0 / rotkit::pi<double>()));
}

TEST(BatchDegrees, EveryValueIsTheExactProductRoundedOnce) {
  const std::vector<double> x = inputs();
  std::vector<double> rad(x.size()), deg(x.size()), want_rad(x.size()), want_deg(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    want_rad[i] = exact_product_rounded(x[i], rad_per_deg_reference());
    want_deg[i] = exact_product_rounded(x[i], deg_per_rad_reference());
  }
  const batch::Report r1 = batch::deg_to_rad_by_double_factor(x.data(), rad.data(), x.size());
  const batch::Report r2 = batch::rad_to_deg_by_double_factor(x.data(), deg.data(), x.size());
  expect_same_bits(rad, want_rad, x);
  expect_same_bits(deg, want_deg, x);
  EXPECT_EQ(r1.invalid, 0u);  // NaN and Inf propagate (numpy's), nothing is refused
  EXPECT_EQ(r2.invalid, 0u);
  EXPECT_EQ(r1.first_invalid, SIZE_MAX);
}

// np.deg2rad(x).hex() and np.rad2deg(x).hex() (numpy 1.24): where the double factor's rounding
// shows, one ulp off the correctly rounded value that rotkit's own deg_to_rad_linear gives.
TEST(BatchDegrees, NumpysBitsNotRotkitsCorrectlyRoundedOnes) {
  struct Case {
    double x, numpy, correctly_rounded;
  };
  const Case to_rad[] = {{30.0, 0x1.0c152382d7365p-1, 0x1.0c152382d7366p-1},
                         {60.0, 0x1.0c152382d7365p+0, 0x1.0c152382d7366p+0},
                         {120.0, 0x1.0c152382d7365p+1, 0x1.0c152382d7366p+1},
                         {90.0, 0x1.921fb54442d18p+0, 0x1.921fb54442d18p+0}};
  for (const Case& c : to_rad) {
    double out = 0;
    batch::deg_to_rad_by_double_factor(&c.x, &out, 1);
    EXPECT_EQ(bits(out), bits(c.numpy)) << c.x;
    EXPECT_EQ(bits(rotkit::deg_to_rad_linear(c.x)), bits(c.correctly_rounded)) << c.x;
  }
  const double x = 0.1;
  double out = 0;
  batch::rad_to_deg_by_double_factor(&x, &out, 1);
  EXPECT_EQ(bits(out), bits(0x1.6eb167b830194p+2));                        // numpy
  EXPECT_EQ(bits(rotkit::rad_to_deg(x)), bits(0x1.6eb167b830193p+2));      // correctly rounded
}

TEST(BatchDegrees, InPlaceThreadsAndStatuses) {
  std::vector<double> x(40000);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1e4, 1e4);
  for (double& v : x) v = u(rng);
  x[123] = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> one(x.size()), many(x.size()), in_place = x;
  std::vector<std::uint8_t> status(x.size(), 99);
  batch::Options o;
  o.status = status.data();
  batch::deg_to_rad_by_double_factor(x.data(), one.data(), x.size(), o);
  o.threads = 0;
  o.status = nullptr;
  batch::deg_to_rad_by_double_factor(x.data(), many.data(), x.size(), o);
  batch::deg_to_rad_by_double_factor(in_place.data(), in_place.data(), x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_EQ(bits(many[i]), bits(one[i])) << i;
    EXPECT_EQ(bits(in_place[i]), bits(one[i])) << i;
    EXPECT_EQ(status[i], 0) << i;
  }
  EXPECT_TRUE(std::isnan(one[123]));
}

TEST(BatchDegrees, NullArraysAreRefusedBeforeAnyWork) {
  double x = 1.0;
  try {
    batch::deg_to_rad_by_double_factor(nullptr, &x, 1);
    ADD_FAILURE() << "no throw";
  } catch (const rotkit::invalid_input& e) {
    EXPECT_NE(std::string(e.what()).find("batch::deg_to_rad_by_double_factor"), std::string::npos) << e.what();
  }
  EXPECT_THROW(batch::rad_to_deg_by_double_factor(&x, nullptr, 1), rotkit::invalid_input);
  EXPECT_EQ(batch::rad_to_deg_by_double_factor(nullptr, nullptr, 0).invalid, 0u);  // n = 0: nothing to read
  EXPECT_EQ(x, 1.0);
}

}  // namespace
