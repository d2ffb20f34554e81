// The bad-input contract (CONVENTIONS §6), one test per row of docs/bad-input.md.
//
// Each row either gets its documented error — the exact exception type, and a message that
// says what was wrong, by how much, and what to do — or its documented explicit repair,
// whose result is checked against an independent long double computation. Never a crash, a
// silent NaN, an identity, or a wrong rotation. The last tests state the contract as
// properties over arbitrary IEEE bit patterns (the fuzzers in fuzz/ check the same contract
// for much longer; these keep it in every test run, including the sanitizer build).
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <cstring>
#include <limits>
#include <string>

#include <rotkit/angles.hpp>
#include <rotkit/axis_angle.hpp>
#include <rotkit/errors.hpp>
#include <rotkit/euler.hpp>
#include <rotkit/quaternion.hpp>
#include <rotkit/rotation_matrix.hpp>

#include "reference.hpp"

namespace {

using ref::contains;
using ref::eps;
using ref::ld;
using ref::thrown_message;
using rotkit::EulerSequence;
using rotkit::RotationMatrixd;
using rotkit::UnitQuaterniond;
using V3 = Eigen::Vector3d;
using M3 = Eigen::Matrix3d;

const double nan_ = std::numeric_limits<double>::quiet_NaN();
const double inf_ = std::numeric_limits<double>::infinity();
const double dmax = std::numeric_limits<double>::max();
constexpr double tol = 128 * eps;  // orthonormality_tolerance = unit_norm_tolerance (tolerances.hpp)

// The number printed after `key` in a message (rotkit prints shortest round-trip numbers).
double number_after(const std::string& m, const std::string& key) {
  const auto p = m.find(key);
  if (p == std::string::npos) {
    ADD_FAILURE() << "\"" << key << "\" not in: " << m;
    return nan_;
  }
  return std::strtod(m.c_str() + p + key.size(), nullptr);
}

// A fixed rotation (ZYX 0.3, -0.7, 1.2 as a long double product, rounded).
const ref::Mat3 R_exact = ref::axis_matrix(2, 0.3L) * ref::axis_matrix(1, -0.7L) * ref::axis_matrix(0, 1.2L);
const M3 R_d = R_exact.cast<double>();

// The orthogonal polar factor of M by Newton's iteration X <- (X + X^-T)/2 in long double
// (converges quadratically for non-singular M; independent of rotkit's SVD).
ref::Mat3 polar_factor(const M3& M) {
  ref::Mat3 X = M.cast<ld>();
  for (int k = 0; k < 100; ++k) {
    const ref::Mat3 next = (X + X.inverse().transpose()) / 2;
    const ld change = (next - X).cwiseAbs().maxCoeff();
    X = next;
    if (change < 1e-30L) break;
  }
  return X;
}

// ======================================================================================
// Quaternions
// ======================================================================================

TEST(BadInput, ZeroQuaternion) {
  // Eigen and transforms3d turn a zero quaternion into the identity; rotkit refuses it.
  std::string m = thrown_message<rotkit::invalid_quaternion>([] { UnitQuaterniond::from_wxyz(0, 0, 0, 0); });
  EXPECT_TRUE(contains(m, "rotkit::UnitQuaternion::from_wxyz"));
  EXPECT_TRUE(contains(m, "the quaternion is zero; it represents no rotation"));
  EXPECT_TRUE(contains(m, "(1, 0, 0, 0)"));  // what the identity is, if that was meant
  // The repair cannot repair it either.
  m = thrown_message<rotkit::invalid_quaternion>([] { UnitQuaterniond::from_xyzw_normalized(0, 0, 0, 0); });
  EXPECT_TRUE(contains(m, "rotkit::UnitQuaternion::from_xyzw_normalized: the quaternion is zero"));
  // −0 is zero too.
  thrown_message<rotkit::invalid_quaternion>([] { UnitQuaterniond::from_wxyz_normalized(-0.0, 0, -0.0, 0); });
}

TEST(BadInput, NaNQuaternion) {
  for (int i = 0; i < 4; ++i) {
    Eigen::Vector4d c(0.5, 0.5, 0.5, 0.5);
    c[i] = nan_;
    std::string m = thrown_message<rotkit::invalid_quaternion>([&] { UnitQuaterniond::from_wxyz(c[0], c[1], c[2], c[3]); });
    EXPECT_TRUE(contains(m, "has a NaN or Inf component; it is not a rotation")) << i;
    m = thrown_message<rotkit::invalid_quaternion>(
        [&] { UnitQuaterniond::from_wxyz_normalized(c[0], c[1], c[2], c[3]); });
    EXPECT_TRUE(contains(m, "cannot be normalized")) << i;
  }
}

TEST(BadInput, InfQuaternion) {
  std::string m = thrown_message<rotkit::invalid_quaternion>([] { UnitQuaterniond::from_xyzw(0, -inf_, 0, 1); });
  EXPECT_TRUE(contains(m, "rotkit::UnitQuaternion::from_xyzw"));
  EXPECT_TRUE(contains(m, "(w, x, y, z) = (1, 0, -inf, 0)"));  // shown in named order
  EXPECT_TRUE(contains(m, "NaN or Inf component"));
  // Normalizing (inf, 0, 0, 0) would give a NaN: refused instead.
  thrown_message<rotkit::invalid_quaternion>([] { UnitQuaterniond::from_wxyz_normalized(inf_, 0, 0, 0); });
}

TEST(BadInput, NonUnitQuaternionNormTwo) {
  // Eigen turns a quaternion of norm 2 into a non-orthonormal matrix silently.
  const std::string m = thrown_message<rotkit::invalid_quaternion>([] { UnitQuaterniond::from_wxyz(2, 0, 0, 0); });
  EXPECT_TRUE(contains(m, "is not of unit norm: ‖q‖ = 2, |‖q‖ − 1| = 1 exceeds the tolerance " + ref::shortest(tol)));
  EXPECT_TRUE(contains(m, "Use UnitQuaternion::normalized()"));
  // The explicit repair: q / ‖q‖, exact for this q, compared with a long double division.
  const UnitQuaterniond q = UnitQuaterniond::from_wxyz_normalized(1, 2, 3, 4);
  const ref::Vec4 e = ref::Vec4(1, 2, 3, 4) / std::sqrt(30.0L);
  EXPECT_LE(ref::quat_error(e, q.coeffs_wxyz()), 2 * eps);
  EXPECT_LE(std::fabs(q.coeffs_wxyz().cast<ld>().norm() - 1), 2 * eps);
  EXPECT_EQ(UnitQuaterniond::from_wxyz_normalized(2, 0, 0, 0).coeffs_wxyz(), Eigen::Vector4d(1, 0, 0, 0));
}

TEST(BadInput, NonUnitQuaternionJustOutsideTolerance) {
  // |‖q‖ − 1| of 1e-12 (a quaternion typed to 12 digits) is refused with the measured defect;
  // within the tolerance it is accepted and its matrix passes the matrix check.
  const double w = 1 + 1e-12;
  const std::string m = thrown_message<rotkit::invalid_quaternion>([&] { UnitQuaterniond::from_wxyz(w, 0, 0, 0); });
  EXPECT_NEAR(number_after(m, "|‖q‖ − 1| = "), 1e-12, 1e-16);
  const UnitQuaterniond q = UnitQuaterniond::from_wxyz(1 + 100 * eps, 0, 0, 0);
  EXPECT_TRUE(RotationMatrixd::is_valid(q.to_rotation_matrix().matrix()));
  EXPECT_LE(ref::orthonormality_defect(q.to_rotation_matrix().matrix()), 4 * eps);
}

TEST(BadInput, SubnormalNormQuaternion) {
  // ‖q‖ ≈ 1.4e-310: refused as non-unit (not as zero: it has a direction) ...
  const double t = 1e-310;
  const std::string m = thrown_message<rotkit::invalid_quaternion>([&] { UnitQuaterniond::from_wxyz(t, 0, t, 0); });
  EXPECT_TRUE(contains(m, "is not of unit norm"));
  EXPECT_TRUE(contains(m, "|‖q‖ − 1| = 1 exceeds"));
  // ... and the repair scales it exactly by powers of two: the direction of (t, 0, t, 0) is
  // (1/√2, 0, 1/√2, 0), and (1, 2, 3, 4)·2^-1060 (exact subnormals) normalizes like (1, 2, 3, 4).
  const UnitQuaterniond q = UnitQuaterniond::from_wxyz_normalized(t, 0, t, 0);
  EXPECT_LE(ref::quat_error(ref::Vec4(1, 0, 1, 0) / std::sqrt(2.0L), q.coeffs_wxyz()), 2 * eps);
  const double s = std::ldexp(1.0, -1060);
  const UnitQuaterniond p = UnitQuaterniond::from_wxyz_normalized(s, 2 * s, 3 * s, 4 * s);
  EXPECT_EQ(p.coeffs_wxyz(), UnitQuaterniond::from_wxyz_normalized(1, 2, 3, 4).coeffs_wxyz());
  // The smallest subnormal has a direction too.
  EXPECT_EQ(UnitQuaterniond::from_wxyz_normalized(0, 0, -4.9e-324, 0).coeffs_wxyz(), Eigen::Vector4d(0, 0, -1, 0));
}

TEST(BadInput, HugeNormQuaternion) {
  thrown_message<rotkit::invalid_quaternion>([] { UnitQuaterniond::from_wxyz(1e300, 1e300, 0, 0); });
  // ‖q‖² overflows, ‖q‖ does not matter: the repair scales by a power of two first.
  const UnitQuaterniond q = UnitQuaterniond::from_wxyz_normalized(dmax, dmax, dmax, dmax);
  EXPECT_EQ(q.coeffs_wxyz(), Eigen::Vector4d(0.5, 0.5, 0.5, 0.5));
  const UnitQuaterniond p = UnitQuaterniond::from_wxyz_normalized(1e300, 1e300, 0, 0);
  EXPECT_LE(ref::quat_error(ref::Vec4(1, 1, 0, 0) / std::sqrt(2.0L), p.coeffs_wxyz()), 2 * eps);
}

// ======================================================================================
// Matrices
// ======================================================================================

TEST(BadInput, MatrixWithNaNEntry) {
  // KDL and transforms3d return finite Euler angles for such a matrix; in rotkit it never
  // becomes a RotationMatrix, so no conversion can see it.
  M3 M = R_d;
  M(1, 2) = nan_;
  std::string m = thrown_message<rotkit::not_a_rotation>([&] { RotationMatrixd R(M); });
  EXPECT_TRUE(contains(m, "rotkit::RotationMatrix: the matrix has a NaN or Inf entry; it is not a rotation"));
  EXPECT_FALSE(RotationMatrixd::is_valid(M));
  EXPECT_FALSE(RotationMatrixd::measure(M).finite);
  m = thrown_message<rotkit::not_a_rotation>([&] { RotationMatrixd::nearest(M); });
  EXPECT_TRUE(contains(m, "rotkit::RotationMatrix::nearest: the matrix has a NaN or Inf entry"));
  thrown_message<rotkit::not_a_rotation>([&] { RotationMatrixd::from_columns(M.col(0), M.col(1), M.col(2)); });
}

TEST(BadInput, MatrixWithInfEntry) {
  M3 M = R_d;
  M(2, 0) = -inf_;
  const std::string m = thrown_message<rotkit::not_a_rotation>([&] { RotationMatrixd R(M); });
  EXPECT_TRUE(contains(m, "NaN or Inf entry"));
  thrown_message<rotkit::not_a_rotation>([&] { RotationMatrixd::nearest(M); });
}

TEST(BadInput, Reflection) {
  // det = −1: orthonormal, but a reflection. Refused by the constructor and by nearest (the
  // nearest orthogonal matrix is the reflection itself).
  M3 M = R_d;
  M.col(1) = -M.col(1);
  std::string m = thrown_message<rotkit::not_a_rotation>([&] { RotationMatrixd R(M); });
  EXPECT_NEAR(number_after(m, "det = "), -1, 4 * eps);
  EXPECT_TRUE(contains(m, "is not +1: the matrix is a reflection (an improper rotation)"));
  EXPECT_TRUE(contains(m, "Check the handedness of its axes"));
  m = thrown_message<rotkit::not_a_rotation>([&] { RotationMatrixd::nearest(M); });
  EXPECT_NEAR(number_after(m, "det = "), -1, 8 * eps);
  EXPECT_TRUE(contains(m, "< 0: the matrix is (close to) a reflection"));
  // A left-handed triad of columns is the same case.
  thrown_message<rotkit::not_a_rotation>([] { RotationMatrixd::from_columns(V3::UnitX(), V3::UnitZ(), V3::UnitY()); });
}

TEST(BadInput, ReflectionAtHugeAndTinyScale) {
  // Regression (fuzz_matrix): with entries near 1e200, det M overflowed to NaN and nearest
  // returned the reflection U Vᵀ as a "rotation". Scale must not matter, in either direction.
  M3 Mr = R_d;
  Mr.col(0) = -Mr.col(0);
  for (const double s : {1e200, 1e300, dmax / 2, 1e-300, 1e-310}) {
    const std::string m = thrown_message<rotkit::not_a_rotation>([&] { RotationMatrixd::nearest(s * Mr); });
    EXPECT_TRUE(contains(m, "reflection")) << s;
    // And the same scales of a rotation project back to it.
    const RotationMatrixd Q = RotationMatrixd::nearest(s * R_d);
    EXPECT_LE(ref::rotation_error(R_exact, Q.matrix()), s > 1e-300 ? 4 * eps : 1e-8) << s;
  }
  // The matrix fuzz_matrix found: det M = inf − inf = NaN in double; det < 0 in fact.
  M3 F;
  F << -1.0217504042164644e+178, -1.0582140828342267e+178, -1.0583553036438193e+178,  //
      -1.0583553036438193e+178, -1.0583553036438193e+178, -1.0344135426501963e+178,   //
      -1.0583553036438193e+178, -1.0583553036438193e+178, 1.126e-321;
  ASSERT_LT((F.cast<ld>() / 1e178L).determinant(), 0);
  const std::string m = thrown_message<rotkit::not_a_rotation>([&] { RotationMatrixd::nearest(F); });
  EXPECT_TRUE(contains(m, "< 0: the matrix is (close to) a reflection"));
}

TEST(BadInput, ZeroMatrix) {
  std::string m = thrown_message<rotkit::not_a_rotation>([] { RotationMatrixd R(M3::Zero()); });
  EXPECT_TRUE(contains(m, "max|RᵀR − I| = 1 exceeds the tolerance " + ref::shortest(tol)));
  EXPECT_TRUE(contains(m, "Use RotationMatrix::nearest()"));
  m = thrown_message<rotkit::not_a_rotation>([] { RotationMatrixd::nearest(M3::Zero()); });
  EXPECT_TRUE(contains(m, "the matrix is zero; it has no nearest rotation"));
}

TEST(BadInput, RankDeficientMatrix) {
  // Rank 2 and rank 1: no unique nearest rotation.
  M3 M2 = R_d;
  M2.col(2) = M2.col(0);
  std::string m = thrown_message<rotkit::not_a_rotation>([&] { RotationMatrixd R(M2); });
  EXPECT_TRUE(contains(m, "is not orthonormal"));
  m = thrown_message<rotkit::not_a_rotation>([&] { RotationMatrixd::nearest(M2); });
  EXPECT_TRUE(contains(m, "the matrix is rank-deficient (singular values "));
  EXPECT_TRUE(contains(m, "so its nearest rotation is not unique"));
  EXPECT_NEAR(number_after(m, "singular values "), std::sqrt(2.0), 8 * eps);  // |2 c0| ... σ1 = √2
  EXPECT_LE(number_after(m, "smallest/largest = "), 16 * eps);
  m = thrown_message<rotkit::not_a_rotation>([] { RotationMatrixd::nearest(M3::Ones()); });
  EXPECT_NEAR(number_after(m, "singular values "), 3, 8 * eps);  // rank 1: σ = 3, 0, 0
}

TEST(BadInput, NonOrthonormalDefects1e12To1) {
  // Every defect from 1e-12 to 1 is refused, and the message shows the measured defect
  // (compared with a long double measurement) and both remedies.
  for (double d = 1e-12; d <= 1.01; d *= 10) {
    const M3 M = R_d * (M3::Identity() + d * M3::Identity().col(0) * M3::Identity().row(0));  // column 0 scaled by 1 + d
    const ld measured = ref::orthonormality_defect(M);
    const std::string m = thrown_message<rotkit::not_a_rotation>([&] { RotationMatrixd R(M); });
    EXPECT_NEAR(number_after(m, "max|RᵀR − I| = "), measured, 1e-3 * measured) << d;
    EXPECT_TRUE(contains(m, "exceeds the tolerance " + ref::shortest(tol))) << d;
    EXPECT_TRUE(contains(m, "Use RotationMatrix::nearest() to project it onto the nearest rotation")) << d;
    EXPECT_TRUE(contains(m, "RotationMatrix::make_unchecked() if it is trusted")) << d;
    EXPECT_FALSE(RotationMatrixd::is_valid(M)) << d;
    // The repair: nearest removes exactly the defect (M = R·diag(1 + d, 1, 1): polar factor R).
    EXPECT_LE(ref::rotation_error(R_exact, RotationMatrixd::nearest(M).matrix()), 4 * eps) << d;
  }
  // Below the tolerance (1e-14 < 2.8e-14) the matrix is accepted unchanged.
  const M3 ok = R_d * (M3::Identity() + 5e-15 * M3::Identity().col(0) * M3::Identity().row(0));
  ASSERT_LE(ref::orthonormality_defect(ok), tol);
  EXPECT_EQ(RotationMatrixd(ok).matrix(), ok);
}

TEST(BadInput, NoisyMatrixNearestIsThePolarFactor) {
  // All peers but transforms3d return a rotation 4e-3 rad from the nearest one for a matrix
  // with 1e-3 noise. rotkit refuses it in the constructor and repairs it exactly with
  // nearest(): within 2e-15 of the polar factor from an independent Newton iteration.
  ref::Rng rng(4004);
  ld worst = 0;
  for (int k = 0; k < 50; ++k) {
    const ref::RandomRotation R = ref::random_rotation(rng);
    M3 M = R.rounded;
    for (int i = 0; i < 9; ++i) M(i) += rng.uniform(-1e-3, 1e-3);
    const std::string m = thrown_message<rotkit::not_a_rotation>([&] { RotationMatrixd Rc(M); });
    EXPECT_TRUE(contains(m, "is not orthonormal"));
    const ref::Mat3 P = polar_factor(M);
    const RotationMatrixd Q = RotationMatrixd::nearest(M);
    const ld err = (Q.matrix().cast<ld>() - P).cwiseAbs().maxCoeff();
    EXPECT_LE(err, 2e-15L) << k;
    EXPECT_LE(ref::orthonormality_defect(Q.matrix()), 16 * eps);  // measured: up to 10 eps
    worst = std::fmax(worst, err);
  }
  std::printf("[ measured ] nearest(R + 1e-3 noise) vs long double polar factor: max entry error %.3Lg\n", worst);
}

// ======================================================================================
// Euler sequence strings
// ======================================================================================

TEST(BadInput, EulerSequenceWrongLength) {
  for (const char* s : {"", "Z", "ZY", "ZYXZ", "zyxzyx"}) {
    const std::string m = thrown_message<rotkit::invalid_euler_sequence>([&] { EulerSequence q(s); });
    EXPECT_TRUE(contains(m, "rotkit::EulerSequence: \"" + std::string(s) + "\" is not an Euler sequence: it has " +
                                std::to_string(std::strlen(s)) + " characters instead of 3"));
    EXPECT_TRUE(contains(m, "upper case for intrinsic rotations"));
  }
}

TEST(BadInput, EulerSequenceWrongLetter) {
  std::string m = thrown_message<rotkit::invalid_euler_sequence>([] { EulerSequence q("ZYA"); });
  EXPECT_TRUE(contains(m, "character 3 ('A') is not one of x, y, z, X, Y, Z"));
  m = thrown_message<rotkit::invalid_euler_sequence>([] { EulerSequence q("123"); });
  EXPECT_TRUE(contains(m, "character 1 ('1')"));
}

TEST(BadInput, EulerSequenceMixedCase) {
  const std::string m = thrown_message<rotkit::invalid_euler_sequence>([] { EulerSequence q("zYx"); });
  EXPECT_TRUE(contains(m, "mixes upper case (intrinsic) and lower case (extrinsic) letters; write all three in one case"));
}

TEST(BadInput, EulerSequenceRepeatedAxis) {
  std::string m = thrown_message<rotkit::invalid_euler_sequence>([] { EulerSequence q("ZZY"); });
  EXPECT_TRUE(contains(m, "the axis 'Z' appears at positions 1 and 2"));
  m = thrown_message<rotkit::invalid_euler_sequence>([] { EulerSequence q("xyy"); });
  EXPECT_TRUE(contains(m, "the axis 'y' appears at positions 2 and 3"));
}

TEST(BadInput, EulerSequenceControlBytesAndLongInput) {
  // Regression (fuzz_euler_sequence): an embedded NUL cut what() short. Control bytes are
  // now escaped, and long inputs shown by their first 32 bytes and their length.
  const std::string nul("Z\0X", 3);
  std::string m = thrown_message<rotkit::invalid_euler_sequence>([&] { EulerSequence q(nul); });
  EXPECT_TRUE(contains(m, "\"Z\\x00X\" is not an Euler sequence: character 2 ('\\x00')"));
  EXPECT_EQ(std::strlen(m.c_str()), m.size());
  m = thrown_message<rotkit::invalid_euler_sequence>([] { EulerSequence q("ZY\n"); });
  EXPECT_TRUE(contains(m, "\"ZY\\x0a\""));
  const std::string longs(1000, 'Z');
  m = thrown_message<rotkit::invalid_euler_sequence>([&] { EulerSequence q(longs); });
  EXPECT_TRUE(contains(m, "\"" + std::string(32, 'Z') + "\"... (1000 bytes) is not an Euler sequence: it has 1000 characters"));
  EXPECT_LT(m.size(), 400u);
}

// ======================================================================================
// Angles, axes, rotation vectors, interpolation parameters
// ======================================================================================

TEST(BadInput, NaNAngle) {
  const EulerSequence zyx("ZYX");
  std::string m = thrown_message<rotkit::non_finite_input>([&] { rotkit::euler_to_rotation_matrix(zyx, V3(0, nan_, 0)); });
  EXPECT_TRUE(contains(m, "rotkit::euler_to_rotation_matrix: the Euler angles has a NaN or Inf component"));
  thrown_message<rotkit::non_finite_input>([&] { rotkit::euler_to_quaternion(zyx, V3(nan_, 0, 0)); });
  thrown_message<rotkit::non_finite_input>([] { rotkit::rpy(0.0, 0.0, nan_); });
  m = thrown_message<rotkit::non_finite_input>([] { RotationMatrixd::Rx(nan_); });
  EXPECT_TRUE(contains(m, "the angle is NaN or Inf (nan); a finite value is required"));
  thrown_message<rotkit::non_finite_input>([] { UnitQuaterniond::Rz(nan_); });
  thrown_message<rotkit::non_finite_input>([] { UnitQuaterniond::from_axis_angle(V3::UnitX(), nan_); });
  thrown_message<rotkit::non_finite_input>([] { rotkit::wrap_to_pi(nan_); });
}

TEST(BadInput, InfAngle) {
  const std::string m = thrown_message<rotkit::non_finite_input>([] { RotationMatrixd::Ry(-inf_); });
  EXPECT_TRUE(contains(m, "(-inf)"));
  thrown_message<rotkit::non_finite_input>([] { rotkit::euler_to_quaternion(EulerSequence("zxz"), V3(0, 0, inf_)); });
  thrown_message<rotkit::non_finite_input>([] { rotkit::AxisAngled(V3::UnitZ(), inf_); });
  thrown_message<rotkit::non_finite_input>([] { UnitQuaterniond::from_rotation_vector(V3(inf_, 0, 0)); });
}

TEST(BadInput, HugeAngleIsExactModTwoPi) {
  // Documented: a finite angle, however large, is taken as the exact double it is; sin and
  // cos reduce it exactly mod 2π. Reference: glibc's long double sinl/cosl (their own exact
  // reduction), and the published value sin(1e22) = −0.8522008497671888017727...
  const ld sin1e22 = -0.8522008497671888017727L;
  EXPECT_NEAR(std::sin(1e22L), sin1e22, 1e-18L);
  EXPECT_NEAR(RotationMatrixd::Rz(1e22)(1, 0), static_cast<double>(sin1e22), eps);
  for (const double a : {1e22, 1e300, -1e300, dmax}) {
    const ref::Mat3 Rref = ref::axis_matrix(0, static_cast<ld>(a));
    const RotationMatrixd R = RotationMatrixd::Rx(a);
    EXPECT_LE((R.matrix().cast<ld>() - Rref).cwiseAbs().maxCoeff(), eps) << a;
    EXPECT_LE(ref::orthonormality_defect(R.matrix()), 2 * eps) << a;
    // The same rotation as the reduced angle in (−π, π].
    const double r = rotkit::wrap_to_pi(a);
    EXPECT_LE(std::fabs(r), ref::pi_d);
    EXPECT_LE(ref::rotation_error(Rref, RotationMatrixd::Rx(r).matrix()), 4 * eps) << a;
    // Euler angles and quaternions agree with it.
    const V3 angles(a, 0.25, -a);
    const ref::Mat3 E = ref::euler_matrix("ZYX", angles);
    EXPECT_LE(ref::rotation_error(E, rotkit::euler_to_rotation_matrix(EulerSequence("ZYX"), angles).matrix()), 8 * eps) << a;
    EXPECT_LE(ref::rotation_error(E, rotkit::euler_to_quaternion(EulerSequence("ZYX"), angles).to_rotation_matrix().matrix()),
              8 * eps)
        << a;
  }
}

TEST(BadInput, HugeRotationVector) {
  // A rotation vector's angle is |r| modulo 2π. Along a coordinate axis |r| is exact, so any
  // length is accepted and exact (libm reduces sin/cos exactly): (1e300, 0, 0) = Rx(1e300).
  const V3 rx(1e300, 0, 0);
  const ld half = static_cast<ld>(1e300) / 2;  // the double 1e300 (not the literal 1e300L), halved exactly
  const UnitQuaterniond qx = UnitQuaterniond::from_rotation_vector(rx);
  EXPECT_LE(std::fabs(std::fabs(qx.w()) - std::fabs(std::cos(half))), 4 * eps);
  EXPECT_LE(std::fabs(std::fabs(qx.x()) - std::fabs(std::sin(half))), 4 * eps);
  EXPECT_LE(ref::rotation_error(RotationMatrixd::from_rotation_vector(rx).matrix().cast<ld>(),
                                RotationMatrixd::Rx(1e300).matrix()),
            4 * eps);
  // In another direction |r| is irrational: beyond rotation_vector_length_limit (~9e21 rad
  // on x86) its residue modulo 2π cannot be computed from the components, which used to give
  // a rotation about the right axis by an arbitrary angle. Now a documented error naming the
  // remedy (axis-angle, whose angle is reduced exactly).
  const V3 r(1e300, -1e300, 1e300);
  for (const std::string& m :
       {thrown_message<rotkit::invalid_input>([&] { RotationMatrixd::from_rotation_vector(r); }),
        thrown_message<rotkit::invalid_input>([&] { UnitQuaterniond::from_rotation_vector(r); })}) {
    EXPECT_TRUE(contains(m, "its angle modulo 2π cannot be determined from three components")) << m;
    EXPECT_TRUE(contains(m, "Give the rotation as axis-angle")) << m;
  }
  const double limit = rotkit::detail::rotation_vector_length_limit<double>();
  EXPECT_GT(limit, 1e15);
  EXPECT_NO_THROW(UnitQuaterniond::from_rotation_vector(V3(limit / 2, limit / 2, 0)));
  EXPECT_THROW(UnitQuaterniond::from_rotation_vector(V3(limit, limit, 0)), rotkit::invalid_input);
  // The axis-angle form of the same rotation is accepted, for any finite angle.
  const UnitQuaterniond qa = UnitQuaterniond::from_axis_angle(V3(1, -1, 1) / std::sqrt(3.0), 1e300);
  EXPECT_LE(std::fabs(qa.coeffs_wxyz().cast<ld>().norm() - 1), 4 * eps);
  // Regression (fuzz_rotvec): components near the largest double have a length that
  // overflows; exp returned NaN. Now a documented error.
  const std::string m =
      thrown_message<rotkit::non_finite_input>([] { UnitQuaterniond::from_rotation_vector(V3(dmax, dmax, dmax)); });
  EXPECT_TRUE(contains(m, "has finite components but its length overflows to Inf"));
  thrown_message<rotkit::non_finite_input>([] { RotationMatrixd::from_rotation_vector(V3(dmax, -dmax, 0)); });
}

TEST(BadInput, SubnormalRotationVector) {
  // Regression (fuzz_rotvec): |r| of a subnormal vector was NaN. Now exact: exp(r) =
  // (1, r/2) and log(exp(r)) = r bit for bit at these sizes.
  // Components are exact multiples of powers of two, so that r/2 is exact too.
  const V3 r(3 * std::ldexp(1.0, -1030), -std::ldexp(1.0, -1040), std::ldexp(1.0, -1073));
  const UnitQuaterniond q = UnitQuaterniond::from_rotation_vector(r);
  EXPECT_EQ(q.w(), 1.0);
  EXPECT_TRUE((q.vec().array() == (r / 2).array()).all());
  EXPECT_TRUE((q.to_rotation_vector().array() == r.array()).all());
  EXPECT_TRUE((RotationMatrixd::from_rotation_vector(r).to_rotation_vector().array() == r.array()).all());
  // |(3, 4, 0)·2^-1040| = 5·2^-1040 exactly.
  EXPECT_EQ(rotkit::detail::norm3(3 * std::ldexp(1.0, -1040), 4 * std::ldexp(1.0, -1040), 0.0), 5 * std::ldexp(1.0, -1040));
}

TEST(BadInput, NonUnitOrZeroAxis) {
  std::string m = thrown_message<rotkit::invalid_input>([] { rotkit::AxisAngled(V3(0, 0, 2), 1.0); });
  EXPECT_TRUE(contains(m, "the axis is not a unit vector (‖axis‖ = 2, |‖axis‖ − 1| exceeds the tolerance"));
  EXPECT_TRUE(contains(m, "Normalize it first, or pass angle * axis.normalized() as a rotation vector"));
  m = thrown_message<rotkit::invalid_input>([] { UnitQuaterniond::from_axis_angle(V3::Zero(), 1.0); });
  EXPECT_TRUE(contains(m, "‖axis‖ = 0"));
  thrown_message<rotkit::invalid_input>([] { RotationMatrixd::from_axis_angle(V3(1 + 1e-12, 0, 0), 1.0); });
  thrown_message<rotkit::non_finite_input>([] { RotationMatrixd::from_axis_angle(V3(nan_, 0, 0), 1.0); });
}

TEST(BadInput, SlerpAndPowParameter) {
  const UnitQuaterniond q0 = UnitQuaterniond::Rx(0.1), q1 = UnitQuaterniond::Rx(3.0);
  std::string m = thrown_message<rotkit::non_finite_input>([&] { UnitQuaterniond::slerp(q0, q1, nan_); });
  EXPECT_TRUE(contains(m, "rotkit::UnitQuaternion::slerp: t is NaN or Inf"));
  thrown_message<rotkit::non_finite_input>([&] { q1.pow(inf_); });
  // Regression (fuzz_slerp): t·θ overflowing returned a NaN quaternion. Now refused.
  m = thrown_message<rotkit::non_finite_input>([&] { UnitQuaterniond::slerp(q0, q1, 1e308); });
  EXPECT_TRUE(contains(m, "t times the rotation vector from q0 to q1"));
  thrown_message<rotkit::non_finite_input>([&] { q1.pow(-1e308); });
  // Large but finite products are accepted and give a unit quaternion: the rotation by t·θ.
  const UnitQuaterniond s = UnitQuaterniond::slerp(q0, q1, 1e300);
  EXPECT_LE(std::fabs(s.coeffs_wxyz().cast<ld>().norm() - 1), 2 * eps);
  // (Along x, t·θ is exact. In a general direction, beyond rotation_vector_length_limit its
  // residue modulo 2π cannot be determined: refused there, accepted up to there.)
  const UnitQuaterniond g0 = UnitQuaterniond::from_rotation_vector(V3(0.1, -0.2, 0.3));
  const UnitQuaterniond g1 = UnitQuaterniond::from_rotation_vector(V3(-0.4, 0.5, 0.6));
  m = thrown_message<rotkit::invalid_input>([&] { UnitQuaterniond::slerp(g0, g1, 1e300); });
  EXPECT_TRUE(contains(m, "cannot be determined from three components")) << m;
  EXPECT_LE(std::fabs(UnitQuaterniond::slerp(g0, g1, 1e20).coeffs_wxyz().cast<ld>().norm() - 1), 2 * eps);
}

// ======================================================================================
// The contract as properties over arbitrary bit patterns
// ======================================================================================

// An arbitrary IEEE double: every bit pattern (NaN, Inf, subnormal, huge) equally likely,
// mixed with a few special values.
rc::Gen<double> any_double() {
  return rc::gen::oneOf(rc::gen::map(rc::gen::arbitrary<std::uint64_t>(),
                                     [](std::uint64_t b) {
                                       double d;
                                       std::memcpy(&d, &b, sizeof d);
                                       return d;
                                     }),
                        rc::gen::element(0.0, -0.0, 1.0, -1.0, 0.5, nan_, inf_, -inf_, dmax, 4.9e-324, 1e-310, 1e300));
}

bool finite4(const Eigen::Vector4d& v) { return v.allFinite(); }

RC_GTEST_PROP(BadInputContract, QuaternionFromAnyBitsIsUnitOrDocumentedError, ()) {
  const double w = *any_double(), x = *any_double(), y = *any_double(), z = *any_double();
  for (const bool repair : {false, true}) {
    try {
      const UnitQuaterniond q = repair ? UnitQuaterniond::from_wxyz_normalized(w, x, y, z) : UnitQuaterniond::from_wxyz(w, x, y, z);
      RC_ASSERT(finite4(q.coeffs_wxyz()));
      // (+4 eps: the check measures ‖q‖ in double, exact to ~1 ulp.)
      RC_ASSERT(std::fabs(q.coeffs_wxyz().cast<ld>().norm() - 1) <= (repair ? 4 * eps : tol + 4 * eps));
      RC_ASSERT(ref::orthonormality_defect(q.to_rotation_matrix().matrix()) <= tol);
    } catch (const rotkit::invalid_quaternion& e) {
      RC_ASSERT(std::string(e.what()).rfind("rotkit::UnitQuaternion::", 0) == 0);
    }
  }
}

RC_GTEST_PROP(BadInputContract, MatrixFromAnyBitsIsRotationOrDocumentedError, ()) {
  M3 M;
  for (int i = 0; i < 9; ++i) M(i) = *any_double();
  try {
    const RotationMatrixd R(M);
    RC_ASSERT(R.matrix() == M);
    RC_ASSERT(ref::orthonormality_defect(M) <= 1.1L * tol);
  } catch (const rotkit::not_a_rotation&) {
  }
  try {
    const RotationMatrixd Q = RotationMatrixd::nearest(M);
    RC_ASSERT(Q.matrix().allFinite());
    RC_ASSERT(ref::orthonormality_defect(Q.matrix()) <= 16 * eps);
    RC_ASSERT(Q.matrix().cast<ld>().determinant() > 0);
  } catch (const rotkit::not_a_rotation&) {
  }
}

RC_GTEST_PROP(BadInputContract, EulerFromAnyAnglesIsRotationOrNonFiniteError, ()) {
  const V3 a(*any_double(), *any_double(), *any_double());
  const std::string s = ref::all_sequences()[static_cast<size_t>(*rc::gen::inRange(0, 24))];
  try {
    const RotationMatrixd R = rotkit::euler_to_rotation_matrix(EulerSequence(s), a);
    const UnitQuaterniond q = rotkit::euler_to_quaternion(EulerSequence(s), a);
    RC_ASSERT(a.allFinite());
    RC_ASSERT(ref::orthonormality_defect(R.matrix()) <= 4 * eps);
    RC_ASSERT(ref::rotation_error(ref::euler_matrix(s, a), R.matrix()) <= 8 * eps);
    RC_ASSERT(ref::rotation_error(ref::euler_matrix(s, a), q.to_rotation_matrix().matrix()) <= 8 * eps);
    // And back: the extracted angles reproduce the rotation.
    const auto sol = rotkit::euler_from_quaternion(q, EulerSequence(s));
    RC_ASSERT(ref::rotation_error(ref::euler_matrix(s, sol.angles), q.to_rotation_matrix().matrix()) <= 8 * eps);
  } catch (const rotkit::non_finite_input&) {
    RC_ASSERT(!a.allFinite());
  }
}

RC_GTEST_PROP(BadInputContract, RotationVectorFromAnyBitsIsRotationOrNonFiniteError, ()) {
  const V3 r(*any_double(), *any_double(), *any_double());
  try {
    const UnitQuaterniond q = UnitQuaterniond::from_rotation_vector(r);
    RC_ASSERT(finite4(q.coeffs_wxyz()));
    RC_ASSERT(std::fabs(q.coeffs_wxyz().cast<ld>().norm() - 1) <= 4 * eps);
    const V3 back = q.to_rotation_vector();
    RC_ASSERT(back.allFinite());
    RC_ASSERT(back.cast<ld>().norm() <= ref::pi * (1 + eps));
  } catch (const rotkit::non_finite_input&) {
    RC_ASSERT(!(r.allFinite() && std::isfinite(rotkit::detail::norm3(r[0], r[1], r[2]))));
  } catch (const rotkit::invalid_input&) {  // too long to reduce modulo 2π, not along an axis
    RC_ASSERT(rotkit::detail::norm3(r[0], r[1], r[2]) > rotkit::detail::rotation_vector_length_limit<double>());
    RC_ASSERT((r[0] != 0) + (r[1] != 0) + (r[2] != 0) >= 2);
  }
}

}  // namespace
