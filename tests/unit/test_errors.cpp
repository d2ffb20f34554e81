// Bad input (CONVENTIONS §6): every refused input throws the exact documented type, and the
// message says what was wrong, by how much, and what to do instead. The measured numbers are
// recomputed here and must appear in the message in shortest round-trip form.
#include <gtest/gtest.h>

#include <limits>
#include <rotkit/rotkit.hpp>

#include "reference.hpp"

namespace {

using ref::contains;
using ref::eps;
using ref::shortest;
using ref::thrown_message;
using namespace rotkit;

const double nan = std::numeric_limits<double>::quiet_NaN();
const double inf = std::numeric_limits<double>::infinity();
const std::string tol_text = shortest(128 * eps);  // "2.842170943040401e-14"

TEST(Errors, Hierarchy) {
  static_assert(std::is_base_of_v<std::invalid_argument, invalid_input>);
  static_assert(std::is_base_of_v<invalid_input, not_a_rotation>);
  static_assert(std::is_base_of_v<invalid_input, invalid_quaternion>);
  static_assert(std::is_base_of_v<invalid_input, invalid_euler_sequence>);
  static_assert(std::is_base_of_v<invalid_input, non_finite_input>);
  static_assert(std::is_base_of_v<std::domain_error, singular_configuration>);
  static_assert(!std::is_base_of_v<invalid_input, singular_configuration>);
  // Catchable through the bases.
  EXPECT_THROW(RotationMatrixd{Eigen::Matrix3d::Zero()}, invalid_input);
  EXPECT_THROW(RotationMatrixd{Eigen::Matrix3d::Zero()}, std::invalid_argument);
  EXPECT_THROW(EulerSequence("ab"), invalid_input);
}

// ---------------------------------------------------------------------------------------
// Rotation2

TEST(Errors, Rotation2) {
  std::string m = thrown_message<non_finite_input>([] { Rotation2d r(nan); });
  EXPECT_TRUE(contains(m, "Rotation2"));
  EXPECT_TRUE(contains(m, "NaN or Inf"));

  Eigen::Matrix2d M;
  M << 1.1, 0, 0, 1;
  const double defect = 1.1 * 1.1 - 1;
  m = thrown_message<not_a_rotation>([&] { Rotation2d::from_matrix(M); });
  EXPECT_TRUE(contains(m, "not orthonormal"));
  EXPECT_TRUE(contains(m, shortest(defect)));  // by how much
  EXPECT_TRUE(contains(m, tol_text));          // against what
  EXPECT_TRUE(contains(m, "det = 1.1"));

  M << 1, 0, 0, -1;
  m = thrown_message<not_a_rotation>([&] { Rotation2d::from_matrix(M); });
  EXPECT_TRUE(contains(m, "det = -1"));
  EXPECT_TRUE(contains(m, "reflection"));

  M << 1, 0, inf, 1;
  m = thrown_message<not_a_rotation>([&] { Rotation2d::from_matrix(M); });
  EXPECT_TRUE(contains(m, "NaN or Inf"));
}

// ---------------------------------------------------------------------------------------
// RotationMatrix

TEST(Errors, RotationMatrixNotOrthonormal) {
  // An off-diagonal error of 1e-6: max|MᵀM − I| = 1e-6 exactly.
  Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
  M(0, 1) = 1e-6;
  std::string m = thrown_message<not_a_rotation>([&] { RotationMatrixd R(M); });
  EXPECT_TRUE(contains(m, "rotkit::RotationMatrix"));
  EXPECT_TRUE(contains(m, "not orthonormal"));
  EXPECT_TRUE(contains(m, "max|RᵀR − I| = 1e-06"));
  EXPECT_TRUE(contains(m, "exceeds the tolerance " + tol_text));
  EXPECT_TRUE(contains(m, "det = 1"));
  EXPECT_TRUE(contains(m, "nearest"));  // the remedy
  EXPECT_TRUE(contains(m, "make_unchecked"));

  // A rotation scaled by 1 + 1e-9 (as typed with too few digits): the defect ≈ 2e-9 and the
  // determinant ≈ 1 + 3e-9, recomputed here exactly as the message reports them.
  ref::Rng rng(701);
  const Eigen::Matrix3d Q = ref::random_rotation(rng).rounded * (1 + 1e-9);
  const double defect = (Q.transpose() * Q - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  EXPECT_NEAR(defect, 2e-9, 1e-15);
  m = thrown_message<not_a_rotation>([&] { RotationMatrixd R(Q); });
  EXPECT_TRUE(contains(m, "= " + shortest(defect)));
  EXPECT_TRUE(contains(m, "det = 1.000000003"));
  // The same through from_columns and from_direction_cosines.
  m = thrown_message<not_a_rotation>([&] { RotationMatrixd::from_columns(Q.col(0), Q.col(1), Q.col(2)); });
  EXPECT_TRUE(contains(m, shortest(defect)));
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(), z = Eigen::Vector3d::UnitZ();
  m = thrown_message<not_a_rotation>(
      [&] { RotationMatrixd::from_direction_cosines(x, y, z, Q.col(0), Q.col(1), Q.col(2)); });
  EXPECT_TRUE(contains(m, "not orthonormal"));
}

TEST(Errors, RotationMatrixReflectionAndNonFinite) {
  const Eigen::Matrix3d F = Eigen::Vector3d(1, 1, -1).asDiagonal();
  std::string m = thrown_message<not_a_rotation>([&] { RotationMatrixd R(F); });
  EXPECT_TRUE(contains(m, "det = -1"));
  EXPECT_TRUE(contains(m, "reflection"));
  // A left-handed triad.
  m = thrown_message<not_a_rotation>([] {
    RotationMatrixd::from_columns(Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitZ());
  });
  EXPECT_TRUE(contains(m, "det = -1"));
  EXPECT_TRUE(contains(m, "handedness"));
  Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
  M(1, 2) = nan;
  m = thrown_message<not_a_rotation>([&] { RotationMatrixd R(M); });
  EXPECT_TRUE(contains(m, "NaN or Inf"));
  M(1, 2) = -inf;
  m = thrown_message<not_a_rotation>([&] { RotationMatrixd R(M); });
  EXPECT_TRUE(contains(m, "NaN or Inf"));
}

TEST(Errors, RotationMatrixNearest) {
  // Non-finite.
  Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
  M(2, 0) = nan;
  std::string m = thrown_message<not_a_rotation>([&] { RotationMatrixd::nearest(M); });
  EXPECT_TRUE(contains(m, "nearest"));
  EXPECT_TRUE(contains(m, "NaN or Inf"));
  // Zero.
  m = thrown_message<not_a_rotation>([] { RotationMatrixd::nearest(Eigen::Matrix3d::Zero()); });
  EXPECT_TRUE(contains(m, "zero"));
  // Rank-deficient: singular values (2, 1, 0).
  M = Eigen::Vector3d(2, 1, 0).asDiagonal();
  m = thrown_message<not_a_rotation>([&] { RotationMatrixd::nearest(M); });
  EXPECT_TRUE(contains(m, "rank-deficient"));
  EXPECT_TRUE(contains(m, "singular values 2, 1, 0"));
  EXPECT_TRUE(contains(m, "not unique"));
  // Rank-deficient to rounding: a rank-2 matrix with rounding noise.
  M << 1, 2, 3, 4, 5, 6, 7, 8, 9;
  m = thrown_message<not_a_rotation>([&] { RotationMatrixd::nearest(M); });
  EXPECT_TRUE(contains(m, "rank-deficient"));
  EXPECT_TRUE(contains(m, shortest(rank_tolerance<double>())));
  // Just above the rank tolerance it is accepted.
  M = Eigen::Vector3d(1, 1, 1e-10).asDiagonal();
  EXPECT_EQ(RotationMatrixd::nearest(M).matrix(), Eigen::Matrix3d::Identity());
  // A reflection (det < 0): the nearest orthogonal matrix is not a rotation.
  M = Eigen::Vector3d(2, 2, -2).asDiagonal();
  m = thrown_message<not_a_rotation>([&] { RotationMatrixd::nearest(M); });
  EXPECT_TRUE(contains(m, "det = -8"));
  EXPECT_TRUE(contains(m, "reflection"));
  // A noisy reflection of a random rotation.
  ref::Rng rng(702);
  Eigen::Matrix3d Q = ref::random_rotation(rng).rounded;
  Q.col(1) = -Q.col(1);
  Q(0, 0) += 1e-3;
  m = thrown_message<not_a_rotation>([&] { RotationMatrixd::nearest(Q); });
  EXPECT_TRUE(contains(m, "reflection"));
}

TEST(Errors, RotationMatrixFactories) {
  std::string m = thrown_message<non_finite_input>([] { RotationMatrixd::Rx(nan); });
  EXPECT_TRUE(contains(m, "NaN or Inf"));
  EXPECT_TRUE(contains(m, "angle"));
  thrown_message<non_finite_input>([] { RotationMatrixd::Ry(inf); });
  thrown_message<non_finite_input>([] { RotationMatrixd::Rz(-inf); });
  // Non-unit axis: says the norm, and how to proceed.
  m = thrown_message<invalid_input>([] { RotationMatrixd::from_axis_angle(Eigen::Vector3d(0, 2, 0), 0.5); });
  EXPECT_TRUE(contains(m, "from_axis_angle"));
  EXPECT_TRUE(contains(m, "not a unit vector"));
  EXPECT_TRUE(contains(m, "‖axis‖ = 2"));
  EXPECT_TRUE(contains(m, tol_text));
  EXPECT_TRUE(contains(m, "Normalize"));
  m = thrown_message<invalid_input>([] { RotationMatrixd::from_axis_angle(Eigen::Vector3d(0, 1 + 1e-12, 0), 0.5); });
  EXPECT_TRUE(contains(m, "‖axis‖ = " + shortest(1 + 1e-12)));
  thrown_message<invalid_input>([] { RotationMatrixd::from_axis_angle(Eigen::Vector3d::Zero(), 0.5); });
  m = thrown_message<non_finite_input>([] { RotationMatrixd::from_axis_angle(Eigen::Vector3d(nan, 0, 0), 0.5); });
  EXPECT_TRUE(contains(m, "axis"));
  m = thrown_message<non_finite_input>([] { RotationMatrixd::from_axis_angle(Eigen::Vector3d::UnitX(), inf); });
  EXPECT_TRUE(contains(m, "angle"));
  m = thrown_message<non_finite_input>([] { RotationMatrixd::from_rotation_vector(Eigen::Vector3d(0, nan, 0)); });
  EXPECT_TRUE(contains(m, "rotation vector"));
}

// ---------------------------------------------------------------------------------------
// Quaternion and UnitQuaternion

TEST(Errors, QuaternionAlgebra) {
  std::string m = thrown_message<invalid_quaternion>([] { Quaterniond().inverse(); });
  EXPECT_TRUE(contains(m, "inverse"));
  EXPECT_TRUE(contains(m, "zero"));
  m = thrown_message<invalid_quaternion>([] { Quaterniond::from_wxyz(1, nan, 0, 0).inverse(); });
  EXPECT_TRUE(contains(m, "NaN or Inf"));
  m = thrown_message<invalid_quaternion>([] { Quaterniond().log(); });
  EXPECT_TRUE(contains(m, "log"));
  EXPECT_TRUE(contains(m, "zero"));
  thrown_message<invalid_quaternion>([] { Quaterniond::from_wxyz(inf, 0, 0, 0).log(); });
  m = thrown_message<invalid_quaternion>([] { Quaterniond::from_wxyz(0, 0, inf, 0).exp(); });
  EXPECT_TRUE(contains(m, "exp"));
  thrown_message<invalid_quaternion>([] { Quaterniond().pow(2.0); });
  m = thrown_message<non_finite_input>([] { Quaterniond::real(1).pow(nan); });
  EXPECT_TRUE(contains(m, "exponent"));
}

TEST(Errors, UnitQuaternionZero) {
  std::string m = thrown_message<invalid_quaternion>([] { UnitQuaterniond::from_wxyz(0, 0, 0, 0); });
  EXPECT_TRUE(contains(m, "from_wxyz"));
  EXPECT_TRUE(contains(m, "zero"));
  EXPECT_TRUE(contains(m, "(1, 0, 0, 0)"));  // what the identity looks like
  m = thrown_message<invalid_quaternion>([] { UnitQuaterniond::from_xyzw(0, 0, 0, 0); });
  EXPECT_TRUE(contains(m, "from_xyzw"));
  m = thrown_message<invalid_quaternion>([] { UnitQuaterniond::normalized(Quaterniond()); });
  EXPECT_TRUE(contains(m, "zero"));
  thrown_message<invalid_quaternion>([] { UnitQuaterniond::from_wxyz_normalized(0, 0, 0, 0); });
  thrown_message<invalid_quaternion>([] { UnitQuaterniond::from_xyzw_normalized(0, 0, 0, 0); });
}

TEST(Errors, UnitQuaternionNonFinite) {
  for (double bad : {nan, inf, -inf}) {
    std::string m = thrown_message<invalid_quaternion>([&] { UnitQuaterniond::from_wxyz(1, 0, bad, 0); });
    EXPECT_TRUE(contains(m, "NaN or Inf"));
    thrown_message<invalid_quaternion>([&] { UnitQuaterniond::from_xyzw(bad, 0, 0, 1); });
    m = thrown_message<invalid_quaternion>([&] { UnitQuaterniond::normalized(Quaterniond::from_wxyz(bad, 1, 0, 0)); });
    EXPECT_TRUE(contains(m, "cannot be normalized"));
    thrown_message<invalid_quaternion>([&] { UnitQuaterniond::from_wxyz_normalized(1, bad, 0, 0); });
    thrown_message<non_finite_input>([&] { UnitQuaterniond::Rx(bad); });
    thrown_message<non_finite_input>([&] { UnitQuaterniond::from_rotation_vector(Eigen::Vector3d(bad, 0, 0)); });
    thrown_message<non_finite_input>([&] { UnitQuaterniond::from_axis_angle(Eigen::Vector3d::UnitZ(), bad); });
    thrown_message<non_finite_input>([&] { UnitQuaterniond().pow(bad); });
    m = thrown_message<non_finite_input>([&] { UnitQuaterniond::slerp(UnitQuaterniond(), UnitQuaterniond::Rx(1), bad); });
    EXPECT_TRUE(contains(m, "slerp"));
  }
}

TEST(Errors, UnitQuaternionNotUnit) {
  std::string m = thrown_message<invalid_quaternion>([] { UnitQuaterniond::from_wxyz(2, 0, 0, 0); });
  EXPECT_TRUE(contains(m, "not of unit norm"));
  EXPECT_TRUE(contains(m, "‖q‖ = 2"));
  EXPECT_TRUE(contains(m, "|‖q‖ − 1| = 1 "));
  EXPECT_TRUE(contains(m, tol_text));
  EXPECT_TRUE(contains(m, "normalized"));  // the remedy
  EXPECT_TRUE(contains(m, "(w, x, y, z) = (2, 0, 0, 0)"));
  // Slightly off: ‖q‖ = 1 + 1e-9 (the numbers are measured, not restated).
  const double w = 1 + 1e-9;
  m = thrown_message<invalid_quaternion>([&] { UnitQuaterniond::from_xyzw(0, 0, 0, w); });
  EXPECT_TRUE(contains(m, "from_xyzw"));
  EXPECT_TRUE(contains(m, "‖q‖ = " + shortest(w)));
  EXPECT_TRUE(contains(m, "|‖q‖ − 1| = " + shortest(w - 1)));
  m = thrown_message<invalid_quaternion>([] { UnitQuaterniond::from_quaternion(Quaterniond::from_wxyz(0.5, 0.5, 0.5, 0)); });
  EXPECT_TRUE(contains(m, "from_quaternion"));
  EXPECT_TRUE(contains(m, "‖q‖ = " + shortest(std::sqrt(0.75))));
  // Just inside the tolerance is accepted; just outside is not.
  EXPECT_NO_THROW(UnitQuaterniond::from_wxyz(1 - 100 * eps, 0, 0, 0));
  thrown_message<invalid_quaternion>([] { UnitQuaterniond::from_wxyz(1 - 200 * eps, 0, 0, 0); });
  // Non-unit axes for from_axis_angle.
  m = thrown_message<invalid_input>([] { UnitQuaterniond::from_axis_angle(Eigen::Vector3d(1, 1, 0), 0.3); });
  EXPECT_TRUE(contains(m, "‖axis‖ = " + shortest(std::sqrt(2.0))));
}

// ---------------------------------------------------------------------------------------
// AxisAngle

TEST(Errors, AxisAngle) {
  std::string m = thrown_message<invalid_input>([] { AxisAngled a(Eigen::Vector3d(0, 0, 0.5), 1.0); });
  EXPECT_TRUE(contains(m, "AxisAngle"));
  EXPECT_TRUE(contains(m, "‖axis‖ = 0.5"));
  EXPECT_TRUE(contains(m, "Normalize"));
  m = thrown_message<non_finite_input>([] { AxisAngled a(Eigen::Vector3d(0, 0, nan), 1.0); });
  EXPECT_TRUE(contains(m, "axis"));
  m = thrown_message<non_finite_input>([] { AxisAngled a(Eigen::Vector3d::UnitZ(), nan); });
  EXPECT_TRUE(contains(m, "angle"));
  thrown_message<non_finite_input>([] { AxisAngled::from_rotation_vector(Eigen::Vector3d(inf, 0, 0)); });
}

// ---------------------------------------------------------------------------------------
// Euler sequences: every kind of malformed string, with a message naming the problem.

TEST(Errors, EulerSequenceWrongLength) {
  for (const char* s : {"", "Z", "ZY", "ZYXZ", "zyxzyx", "ZYX "}) {
    const std::string m = thrown_message<invalid_euler_sequence>([&] { EulerSequence q(s); });
    EXPECT_TRUE(contains(m, "\"" + std::string(s) + "\"")) << s;
    EXPECT_TRUE(contains(m, "has " + std::to_string(std::string(s).size()) + " characters instead of 3")) << s;
    EXPECT_TRUE(contains(m, "three axis letters")) << s;  // how to write one
  }
  // A multi-byte character is not a letter of the alphabet either.
  thrown_message<invalid_euler_sequence>([] { EulerSequence q("ZYΧ"); });
}

TEST(Errors, EulerSequenceWrongLetters) {
  const struct {
    const char* s;
    int position;
    char c;
  } cases[] = {{"ZYA", 3, 'A'}, {"abc", 1, 'a'}, {"xw z", 0, 0}, {"x1z", 2, '1'}, {"XY ", 3, ' '},
               {"uvw", 1, 'u'}, {"WXY", 1, 'W'}, {"x-y", 2, '-'}};
  for (const auto& c : cases) {
    if (c.position == 0) {
      thrown_message<invalid_euler_sequence>([&] { EulerSequence q(c.s); });
      continue;
    }
    const std::string m = thrown_message<invalid_euler_sequence>([&] { EulerSequence q(c.s); });
    EXPECT_TRUE(contains(m, "character " + std::to_string(c.position))) << c.s;
    EXPECT_TRUE(contains(m, std::string(1, c.c))) << c.s;
    EXPECT_TRUE(contains(m, "is not one of x, y, z, X, Y, Z")) << c.s;
  }
}

TEST(Errors, EulerSequenceMixedCase) {
  for (const char* s : {"ZyX", "zYx", "Zyx", "xyZ", "XYz", "zXz"}) {
    const std::string m = thrown_message<invalid_euler_sequence>([&] { EulerSequence q(s); });
    EXPECT_TRUE(contains(m, "mixes upper case (intrinsic) and lower case (extrinsic)")) << s;
    EXPECT_TRUE(contains(m, "upper case for intrinsic")) << s;
  }
}

TEST(Errors, EulerSequenceRepeatedConsecutiveAxes) {
  const struct {
    const char* s;
    const char* what;
  } cases[] = {{"ZZX", "'Z' appears at positions 1 and 2"}, {"XYY", "'Y' appears at positions 2 and 3"},
               {"zzx", "'z' appears at positions 1 and 2"}, {"xyy", "'y' appears at positions 2 and 3"},
               {"XXX", "'X' appears at positions 1 and 2"}, {"yzz", "'z' appears at positions 2 and 3"}};
  for (const auto& c : cases) {
    const std::string m = thrown_message<invalid_euler_sequence>([&] { EulerSequence q(c.s); });
    EXPECT_TRUE(contains(m, c.what)) << c.s;
    EXPECT_TRUE(contains(m, "merge into one")) << c.s;
  }
  // First and third equal is a proper Euler sequence, not an error.
  EXPECT_NO_THROW(EulerSequence("ZXZ"));
  EXPECT_NO_THROW(EulerSequence("yxy"));
}

TEST(Errors, EulerConversionsNonFinite) {
  const EulerSequence zyx("ZYX");
  for (double bad : {nan, inf, -inf}) {
    std::string m = thrown_message<non_finite_input>([&] { euler_to_rotation_matrix(zyx, Eigen::Vector3d(0, bad, 0)); });
    EXPECT_TRUE(contains(m, "euler_to_rotation_matrix"));
    EXPECT_TRUE(contains(m, "Euler angles"));
    m = thrown_message<non_finite_input>([&] { euler_to_quaternion(zyx, Eigen::Vector3d(bad, 0, 0)); });
    EXPECT_TRUE(contains(m, "euler_to_quaternion"));
    thrown_message<non_finite_input>([&] { euler_lock_distance(zyx, Eigen::Vector3d(0, 0, bad)); });
    thrown_message<non_finite_input>([&] { rpy(bad, 0.0, 0.0); });
    m = thrown_message<non_finite_input>([&] { wrap_to_pi(bad); });
    EXPECT_TRUE(contains(m, "wrap_to_pi"));
  }
}

// The float tolerance is float's 128 eps, and the message says so.
TEST(Errors, FloatAndLongDoubleMessages) {
  Eigen::Matrix3f M = Eigen::Matrix3f::Identity();
  M(0, 1) = 1e-3f;
  std::string m = thrown_message<not_a_rotation>([&] { RotationMatrixf R(M); });
  EXPECT_TRUE(contains(m, "exceeds the tolerance 1.5258789e-05"));
  EXPECT_NO_THROW(RotationMatrixf{Eigen::Matrix3f::Identity()});
  m = thrown_message<invalid_quaternion>([] { UnitQuaternionf::from_wxyz(1.001f, 0, 0, 0); });
  EXPECT_TRUE(contains(m, "‖q‖ = 1.001"));
  thrown_message<invalid_quaternion>([] { UnitQuaternionld::from_wxyz(0, 0, 0, 0); });
  Eigen::Matrix<long double, 3, 3> L = Eigen::Matrix<long double, 3, 3>::Identity();
  L(2, 2) = -1;
  thrown_message<not_a_rotation>([&] { RotationMatrixld R(L); });
  thrown_message<not_a_rotation>([&] { RotationMatrixld::nearest(L); });
}

}  // namespace
