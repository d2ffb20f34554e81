// Short Euler and Davenport sequences (euler.hpp: EulerSequence::padded; davenport.hpp:
// davenport_padded_axes): the 1- and 2-axis forms scipy's from_euler / from_davenport take stand
// for a valid 3-axis sequence whose added rotations have angle 0 (CONVENTIONS §2, §5), so the
// rotation is the product of the given elementary rotations; a malformed short sequence is
// refused with EulerSequence's message about the string as given.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <rotkit/rotkit.hpp>

#include "reference.hpp"

namespace {

using ref::eps;
using rotkit::EulerSequence;
using rotkit::UnitQuaterniond;
using V3 = Eigen::Vector3d;

/// The product of the elementary rotations of the given letters (CONVENTIONS §2: intrinsic
/// a-b: q_a(α) ⊗ q_b(β); extrinsic a-b: q_b(β) ⊗ q_a(α)).
UnitQuaterniond elementary_product(const std::string& s, const std::vector<double>& angles) {
  UnitQuaterniond q;  // the identity
  for (std::size_t k = 0; k < s.size(); ++k) {
    const bool upper = s[k] >= 'X' && s[k] <= 'Z';
    const UnitQuaterniond e = UnitQuaterniond::from_axis_angle(V3::Unit(s[k] - (upper ? 'X' : 'x')), angles[k]);
    q = upper ? q * e : e * q;
  }
  return q;
}

/// Every string of 1 or 2 characters over `alphabet`.
std::vector<std::string> short_strings(const std::string& alphabet) {
  std::vector<std::string> out;
  for (const char a : alphabet) {
    out.emplace_back(1, a);
    for (const char b : alphabet) out.push_back(std::string{a, b});
  }
  return out;
}

bool is_valid_short(const std::string& s) {
  const auto lower = [](char c) { return c >= 'x' && c <= 'z'; };
  const auto upper = [](char c) { return c >= 'X' && c <= 'Z'; };
  for (const char c : s)
    if (!lower(c) && !upper(c)) return false;
  if (s.size() == 2 && (lower(s[0]) != lower(s[1]) || s[0] == s[1])) return false;
  return true;
}

TEST(ShortSequences, PaddedEulerSequenceIsTheGivenRotationsThenZeroAngles) {
  ref::Rng rng(2212);
  int valid = 0;
  for (const std::string& s : short_strings("xyzXYZ")) {
    if (!is_valid_short(s)) continue;
    ++valid;
    const EulerSequence p = EulerSequence::padded(s);
    const std::string full = p.to_string();
    ASSERT_EQ(full.substr(0, s.size()), s) << s;  // the given letters first, in their case
    EXPECT_EQ(p.is_intrinsic(), s[0] <= 'Z') << s;
    if (s.size() == 1) {
      EXPECT_EQ(full[2], s[0]) << s;  // a-b-a
    }
    for (int k = 0; k < 20; ++k) {
      const std::vector<double> a = {rng.angle(), rng.angle()};
      const V3 angles(a[0], s.size() == 2 ? a[1] : 0.0, 0.0);
      const UnitQuaterniond q = rotkit::euler_to_quaternion(p, angles);
      EXPECT_LE(q.angle_to(elementary_product(s, a)), 4 * eps) << s;
    }
  }
  EXPECT_EQ(valid, 6 + 12);  // x, y, z in either case; ordered pairs of different axes, either case
  // The documented examples, and three letters as the constructor parses them.
  EXPECT_EQ(EulerSequence::padded("x").to_string(), "xyx");
  EXPECT_EQ(EulerSequence::padded("Z").to_string(), "ZXZ");
  EXPECT_EQ(EulerSequence::padded("xy").to_string(), "xyx");
  EXPECT_EQ(EulerSequence::padded("ZX").to_string(), "ZXY");
  for (const EulerSequence& seq : EulerSequence::all()) EXPECT_EQ(EulerSequence::padded(seq.to_string()), seq);
  static_assert(EulerSequence::padded("y") == EulerSequence("yxy"), "usable in constant expressions");
}

TEST(ShortSequences, MalformedShortSequencesAreRefusedWithTheirOwnText) {
  // Every 1- or 2-character string over letters, neighbours of them, a NUL and a newline: the
  // malformed ones raise invalid_euler_sequence quoting the string as given (never the padded
  // one) and stating the 1-to-3-letter rule.
  const std::string alphabet = std::string("xyzXYZwaW") + '\0' + '\n';
  int refused = 0;
  for (const std::string& s : short_strings(alphabet)) {
    if (is_valid_short(s)) {
      EXPECT_NO_THROW(EulerSequence::padded(s)) << s;
      continue;
    }
    ++refused;
    try {
      (void)EulerSequence::padded(s);
      ADD_FAILURE() << "accepted " << s;
    } catch (const rotkit::invalid_euler_sequence& e) {
      std::string quoted;
      for (const char c : s)
        quoted += c == '\0' ? std::string("\\x00") : c == '\n' ? std::string("\\x0a") : std::string(1, c);
      EXPECT_EQ(e.message().rfind("\"" + quoted + "\" is not an Euler sequence: ", 0), 0u) << e.message();
      EXPECT_NE(e.message().find("1 to 3 axis letters"), std::string::npos) << e.message();
      EXPECT_EQ(e.function(), "EulerSequence");
    }
  }
  EXPECT_GT(refused, 100);
  const auto message = [](const std::string& s) {
    try {
      (void)EulerSequence::padded(s);
    } catch (const rotkit::invalid_euler_sequence& e) {
      return e.message();
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("xx").find("the axis 'x' appears at positions 1 and 2"), std::string::npos);
  EXPECT_NE(message("xY").find("mixes upper case (intrinsic) and lower case (extrinsic) letters"), std::string::npos);
  EXPECT_NE(message("w").find("character 1 ('w') is not one of x, y, z, X, Y, Z"), std::string::npos);
  EXPECT_NE(message("").find("it has 0 characters instead of 1 to 3"), std::string::npos);
  EXPECT_NE(message("xyzx").find("it has 4 characters instead of 1 to 3"), std::string::npos);
  // Three characters: the constructor's own message and rule.
  EXPECT_NE(message("xyy").find("appears at positions 2 and 3"), std::string::npos);
  EXPECT_NE(message("xyy").find("A sequence is three axis letters"), std::string::npos);
}

TEST(ShortSequences, PaddedDavenportAxesAreValidAndAddOnlyTheIdentity) {
  ref::Rng rng(2213);
  std::vector<V3> ones = {V3::UnitX(), V3::UnitY(), V3::UnitZ(), -V3::UnitZ(), V3(1, 1, 1).normalized(),
                          V3(0, 1e-300, 1).normalized(), V3(0.6, 0.8, 0)};
  for (int k = 0; k < 200; ++k) ones.push_back(rng.unit_vector());
  for (const V3& n1 : ones) {
    const auto ax = rotkit::davenport_padded_axes(&n1, 1);
    EXPECT_EQ(ax[0], n1);
    EXPECT_EQ(ax[2], n1);
    EXPECT_LE(std::abs(ax[1].norm() - 1), 2 * eps);
    EXPECT_LE(std::abs(ax[1].dot(n1)), 2 * eps);
    for (const bool intrinsic : {true, false}) {
      const rotkit::DavenportAxes<double> d(ax[0], ax[1], ax[2], intrinsic);  // accepted
      const double a = rng.angle();
      const UnitQuaterniond q = rotkit::davenport_to_quaternion(d, V3(a, 0, 0));
      EXPECT_LE(q.angle_to(UnitQuaterniond::from_axis_angle(n1, a)), 4 * eps);
    }
    // Two axes: (n1, n2, n1) for n2 ⟂ n1.
    const V3 n2 = n1.cross(rng.unit_vector()).normalized();
    const std::array<V3, 2> two = {n1, n2};
    const auto ax2 = rotkit::davenport_padded_axes(two.data(), 2);
    EXPECT_EQ(ax2[0], n1);
    EXPECT_EQ(ax2[1], n2);
    EXPECT_EQ(ax2[2], n1);
    const double a = rng.angle(), b = rng.angle();
    const UnitQuaterniond q = rotkit::davenport_to_quaternion(rotkit::DavenportAxes<double>(ax2[0], ax2[1], ax2[2]),
                                                              V3(a, b, 0));
    EXPECT_LE(q.angle_to(UnitQuaterniond::from_axis_angle(n1, a) * UnitQuaterniond::from_axis_angle(n2, b)),
              8 * eps);
  }
  // Three axes as given; other counts refused.
  const std::array<V3, 3> three = {V3::UnitZ(), V3::UnitY(), V3(1, 0, 1)};
  const auto ax3 = rotkit::davenport_padded_axes(three.data(), 3);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(ax3[static_cast<std::size_t>(k)], three[static_cast<std::size_t>(k)]);
  EXPECT_THROW(rotkit::davenport_padded_axes(three.data(), 0), rotkit::invalid_input);
  EXPECT_THROW(rotkit::davenport_padded_axes(three.data(), 4), rotkit::invalid_input);
  // A bad first axis is refused by DavenportAxes as the first axis (nothing NaN is made of it).
  for (const V3& bad : {V3(0, 0, 0), V3(2, 0, 0), V3(std::nan(""), 0, 1)}) {
    const auto ax = rotkit::davenport_padded_axes(&bad, 1);
    EXPECT_TRUE(ax[1].allFinite() || !bad.allFinite());
    try {
      const rotkit::DavenportAxes<double> d(ax[0], ax[1], ax[2]);
      ADD_FAILURE() << "accepted " << bad.transpose();
    } catch (const rotkit::invalid_input& e) {
      EXPECT_NE(e.message().find("the first axis"), std::string::npos) << e.message();
    }
  }
}

}  // namespace
