// Planar rotations (CONVENTIONS §1, 2-D): R(θ) = [c −s; s c], ¹p = ¹₂R ²p.
// References are long double closed forms; bounds are multiples of eps = 2^-52.
#include <gtest/gtest.h>

#include <rotkit/rotkit.hpp>

#include "reference.hpp"

namespace {

using ref::eps;
using ref::ld;
using Mat2 = Eigen::Matrix<ld, 2, 2>;

Mat2 ref_matrix(ld t) {
  Mat2 R;
  R << std::cos(t), -std::sin(t), std::sin(t), std::cos(t);
  return R;
}

TEST(Rotation2, DefaultIsIdentity) {
  const rotkit::Rotation2d R;
  EXPECT_EQ(R.matrix(), Eigen::Matrix2d::Identity());
  EXPECT_EQ(R.angle(), 0.0);
}

TEST(Rotation2, AngleToMatrixClosedForm) {
  ref::Rng rng(201);
  for (int n = 0; n < 200; ++n) {
    const double t = rng.uniform(-10, 10);
    const Eigen::Matrix2d M = rotkit::Rotation2d(t).matrix();
    // Structure [c −s; s c] exactly, with c and s the correctly rounded cos and sin (to 1 ulp).
    EXPECT_EQ(M(0, 0), M(1, 1));
    EXPECT_EQ(M(0, 1), -M(1, 0));
    const Mat2 E = ref_matrix(t);
    EXPECT_LE((M.cast<ld>() - E).cwiseAbs().maxCoeff(), eps / 2) << "t = " << t;
  }
}

TEST(Rotation2, CounterClockwise) {
  const Eigen::Vector2d y = rotkit::Rotation2d(ref::half_pi_d) * Eigen::Vector2d(1, 0);
  EXPECT_NEAR(y[0], 0.0, eps);
  EXPECT_EQ(y[1], 1.0);
}

TEST(Rotation2, MatrixToAngleRoundTrip) {
  ref::Rng rng(202);
  for (int n = 0; n < 200; ++n) {
    const double t = rng.uniform(-ref::pi_d, ref::pi_d);
    const double back = rotkit::Rotation2d::from_matrix(rotkit::Rotation2d(t).matrix()).angle();
    // atan2 of the rounded (cos, sin): |error| <= eps/2 (rounding of c, s) + 1 ulp of t.
    EXPECT_LE(std::fabs(static_cast<ld>(back) - t), eps * (0.5 + std::fabs(t))) << "t = " << t;
  }
  // Angles outside (−π, π] come back wrapped.
  EXPECT_NEAR(rotkit::Rotation2d(4.0).angle(), static_cast<double>(4.0L - 2 * ref::pi), 4 * eps);
  EXPECT_EQ(rotkit::Rotation2d(ref::pi_d).angle(), ref::pi_d);
  EXPECT_EQ(rotkit::Rotation2d(-ref::pi_d).angle(), ref::pi_d);  // −π and π: the same; (−π, π]
}

TEST(Rotation2, ComposeInverseApply) {
  ref::Rng rng(203);
  for (int n = 0; n < 200; ++n) {
    const double a = rng.angle(), b = rng.angle();
    const rotkit::Rotation2d Ra(a), Rb(b);
    // R(a) R(b) = R(a + b).
    const Eigen::Matrix2d M = (Ra * Rb).matrix();
    EXPECT_LE((M.cast<ld>() - ref_matrix(static_cast<ld>(a) + b)).cwiseAbs().maxCoeff(), 2 * eps);
    EXPECT_LE(ref::angle_diff((Ra * Rb).angle(), static_cast<ld>(a) + b), 3 * eps);
    // Inverse: R(a)⁻¹ = R(a)ᵀ = R(−a), exactly.
    EXPECT_EQ(Ra.inverse().matrix(), Ra.matrix().transpose());
    EXPECT_EQ(Ra.inverse().angle(), rotkit::Rotation2d(-a).angle());
    EXPECT_LE(((Ra * Ra.inverse()).matrix() - Eigen::Matrix2d::Identity()).cwiseAbs().maxCoeff(), eps);
    // Apply: p_1 = R_12 p_2.
    const Eigen::Vector2d p(rng.uniform(-5, 5), rng.uniform(-5, 5));
    const Eigen::Matrix<ld, 2, 1> e = ref_matrix(a) * p.cast<ld>();
    EXPECT_LE(((Ra * p).cast<ld>() - e).norm(), 2 * eps * p.norm());
    // Rotation preserves length.
    EXPECT_LE(std::fabs((Ra * p).norm() - p.norm()), 2 * eps * p.norm());
  }
}

TEST(Rotation2, FromMatrixAcceptsRotations) {
  Eigen::Matrix2d M;
  M << 0.6, -0.8, 0.8, 0.6;  // det 1, orthonormal to rounding
  const rotkit::Rotation2d R = rotkit::Rotation2d::from_matrix(M);
  EXPECT_EQ(R.matrix(), M);
  EXPECT_NEAR(R.angle(), static_cast<double>(std::atan2(0.8L, 0.6L)), eps);
}

TEST(Rotation2, FloatAndLongDouble) {
  const rotkit::Rotation2<float> Rf(0.5f);
  EXPECT_NEAR(Rf.angle(), 0.5f, 2 * std::numeric_limits<float>::epsilon());
  EXPECT_NEAR((Rf * Rf.inverse()).matrix()(0, 0), 1.0f, std::numeric_limits<float>::epsilon());
  const rotkit::Rotation2<long double> Rl(0.5L);
  const ld el = std::numeric_limits<ld>::epsilon();
  EXPECT_NEAR(Rl.angle(), 0.5L, 2 * el);
  EXPECT_NEAR((Rl * Rl).angle(), 1.0L, 4 * el);
  EXPECT_NO_THROW(rotkit::Rotation2<long double>::from_matrix(Rl.matrix()));
}

}  // namespace
