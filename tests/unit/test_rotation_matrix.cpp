// RotationMatrix (CONVENTIONS §1, §6): closed forms, the lecture's facts about rotation
// matrices, construction paths, nearest (polar factor), composition and distances.
// Every expected value comes from reference.hpp (long double, independent of rotkit).
#include <gtest/gtest.h>

#include <limits>
#include <rotkit/rotkit.hpp>

#include "reference.hpp"

namespace {

using ref::eps;
using ref::ld;
using rotkit::RotationMatrixd;

ref::Mat3 to_ld(const RotationMatrixd& R) { return R.matrix().cast<ld>(); }

TEST(RotationMatrix, DefaultIsIdentity) {
  EXPECT_EQ(RotationMatrixd().matrix(), Eigen::Matrix3d::Identity());
  EXPECT_EQ(RotationMatrixd().angle(), 0.0);
}

// CONVENTIONS §1: Rx = [1 0 0; 0 c −s; 0 s c], Ry = [c 0 s; 0 1 0; −s 0 c],
// Rz = [c −s 0; s c 0; 0 0 1]; entries are the rounded cos and sin (<= 1/2 ulp of 1).
TEST(RotationMatrix, AxisRotationsClosedForms) {
  ref::Rng rng(301);
  for (int n = 0; n < 100; ++n) {
    const double t = rng.uniform(-7, 7);
    const double c = std::cos(t), s = std::sin(t);
    Eigen::Matrix3d X, Y, Z;
    X << 1, 0, 0, 0, c, -s, 0, s, c;
    Y << c, 0, s, 0, 1, 0, -s, 0, c;
    Z << c, -s, 0, s, c, 0, 0, 0, 1;
    EXPECT_EQ(RotationMatrixd::Rx(t).matrix(), X) << t;
    EXPECT_EQ(RotationMatrixd::Ry(t).matrix(), Y) << t;
    EXPECT_EQ(RotationMatrixd::Rz(t).matrix(), Z) << t;
    for (int axis = 0; axis < 3; ++axis) {
      const RotationMatrixd R = axis == 0 ? RotationMatrixd::Rx(t)
                                          : axis == 1 ? RotationMatrixd::Ry(t) : RotationMatrixd::Rz(t);
      EXPECT_LE((to_ld(R) - ref::axis_matrix(axis, t)).cwiseAbs().maxCoeff(), eps / 2);
    }
  }
}

// Positive angles turn counter-clockwise looking down the axis: x → y → z → x.
TEST(RotationMatrix, PositiveIsCounterClockwise) {
  const double q = ref::half_pi_d;
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(), z = Eigen::Vector3d::UnitZ();
  EXPECT_LE((RotationMatrixd::Rz(q) * x - y).norm(), eps);
  EXPECT_LE((RotationMatrixd::Rx(q) * y - z).norm(), eps);
  EXPECT_LE((RotationMatrixd::Ry(q) * z - x).norm(), eps);
}

// The lecture: RᵀR = I and det R = +1, for axis rotations and for their products.
TEST(RotationMatrix, OrthonormalWithDeterminantOne) {
  ref::Rng rng(302);
  for (int n = 0; n < 200; ++n) {
    const RotationMatrixd R =
        RotationMatrixd::Rz(rng.angle()) * RotationMatrixd::Ry(rng.angle()) * RotationMatrixd::Rx(rng.angle());
    EXPECT_LE(ref::orthonormality_defect(R.matrix()), 4 * eps);
    EXPECT_LE(std::fabs(R.matrix().cast<ld>().determinant() - 1), 4 * eps);
    EXPECT_NO_THROW(RotationMatrixd{R.matrix()});  // passes the checked constructor
  }
}

// Products of rotations are rotations: the defect of a chain grows by about eps per product
// (here 1000 products stay far inside the 128 eps tolerance).
TEST(RotationMatrix, ProductsOfRotationsAreRotations) {
  ref::Rng rng(303);
  RotationMatrixd R;
  ref::Mat3 E = ref::Mat3::Identity();
  for (int n = 0; n < 1000; ++n) {
    const auto A = ref::random_rotation(rng);
    R = R * RotationMatrixd(A.rounded);
    E = E * A.rounded.cast<ld>();
  }
  EXPECT_LE(ref::orthonormality_defect(R.matrix()), 64 * eps);
  EXPECT_GT(R.matrix().determinant(), 0.0);
  EXPECT_NO_THROW(RotationMatrixd{R.matrix()});
  // The chain tracks the long double product of the same factors.
  EXPECT_LE(ref::rotation_error(E, R.matrix()), 200 * eps);
}

// The lecture: rotations do not commute, R1 R2 ≠ R2 R1.
TEST(RotationMatrix, CompositionIsNotCommutative) {
  const RotationMatrixd A = RotationMatrixd::Rx(ref::half_pi_d), B = RotationMatrixd::Ry(ref::half_pi_d);
  // Rx(90°)Ry(90°) and Ry(90°)Rx(90°) differ by a rotation of 120°.
  const ld d = ref::rotation_error(to_ld(A * B), (B * A).matrix());
  EXPECT_NEAR(static_cast<double>(d), static_cast<double>(2 * ref::pi / 3), 4 * eps);
  EXPECT_NEAR((A * B).angle_to(B * A), static_cast<double>(2 * ref::pi / 3), 4 * eps);
}

// ᴬ_B R = (ᴮ_A R)ᵀ: the direction cosines read one way or the other.
TEST(RotationMatrix, InverseFrameIsTranspose) {
  ref::Rng rng(304);
  for (int n = 0; n < 50; ++n) {
    const auto CA = ref::random_rotation(rng), CB = ref::random_rotation(rng);
    const Eigen::Matrix3d& A = CA.rounded;  // columns: A's unit vectors in C
    const Eigen::Matrix3d& B = CB.rounded;
    const RotationMatrixd R_AB = RotationMatrixd::from_direction_cosines(A.col(0), A.col(1), A.col(2), B.col(0),
                                                                          B.col(1), B.col(2));
    const RotationMatrixd R_BA = RotationMatrixd::from_direction_cosines(B.col(0), B.col(1), B.col(2), A.col(0),
                                                                          A.col(1), A.col(2));
    // [R_AB]ᵢⱼ = Bⱼ · Aᵢ, [R_BA]ᵢⱼ = Aⱼ · Bᵢ: the same nine dot products.
    EXPECT_EQ(R_AB.matrix(), R_BA.matrix().transpose());
    EXPECT_EQ(R_BA.matrix(), R_AB.inverse().matrix());
    // And R_AB = R_CAᵀ R_CB.
    EXPECT_LE(ref::rotation_error(ref::Mat3(CA.exact.transpose() * CB.exact), R_AB.matrix()), 4 * eps);
    // Entry by entry (each a 3-term dot product of rounded unit vectors).
    const ref::Mat3 E = A.cast<ld>().transpose() * B.cast<ld>();
    EXPECT_LE((to_ld(R_AB) - E).cwiseAbs().maxCoeff(), 2 * eps);
  }
}

TEST(RotationMatrix, FromColumns) {
  ref::Rng rng(305);
  for (int n = 0; n < 50; ++n) {
    const auto Q = ref::random_rotation(rng);
    const RotationMatrixd R =
        RotationMatrixd::from_columns(Q.rounded.col(0), Q.rounded.col(1), Q.rounded.col(2));
    EXPECT_EQ(R.matrix(), Q.rounded);
    for (int j = 0; j < 3; ++j) {
      EXPECT_EQ(R.col(j), Q.rounded.col(j));
      // Column j is B's j-th unit vector expressed in A: R e_j.
      EXPECT_EQ(R * Eigen::Vector3d::Unit(j), Q.rounded.col(j));
    }
    EXPECT_EQ(R(1, 2), Q.rounded(1, 2));
  }
}

TEST(RotationMatrix, UncheckedKeepsTheMatrix) {
  Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
  M(0, 0) = 1.5;  // not a rotation: make_unchecked trusts the caller and stores it verbatim
  EXPECT_EQ(RotationMatrixd::make_unchecked(M).matrix(), M);
  EXPECT_FALSE(RotationMatrixd::is_valid(M));
  EXPECT_THROW(RotationMatrixd{M}, rotkit::not_a_rotation);
}

// Checked construction accepts up to the tolerance and no further; is_valid and measure agree.
TEST(RotationMatrix, CheckedConstructionTolerance) {
  const double tol = rotkit::orthonormality_tolerance<double>();
  EXPECT_EQ(tol, 128 * eps);
  Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
  M(2, 2) = 1 + 32 * eps;  // max|MᵀM − I| = 64 eps (+ rounding): accepted
  EXPECT_NO_THROW(RotationMatrixd{M});
  EXPECT_TRUE(RotationMatrixd::is_valid(M));
  const auto d = RotationMatrixd::measure(M);
  EXPECT_TRUE(d.finite);
  EXPECT_EQ(d.orthonormality, 64 * eps);
  EXPECT_EQ(d.determinant, 1 + 32 * eps);
  M(2, 2) = 1 + 128 * eps;  // defect 256 eps: refused
  EXPECT_THROW(RotationMatrixd{M}, rotkit::not_a_rotation);
  EXPECT_FALSE(RotationMatrixd::is_valid(M));
  EXPECT_TRUE(RotationMatrixd::is_valid(M, 512 * eps));
  // A reflection has defect 0 but det −1.
  EXPECT_FALSE(RotationMatrixd::is_valid(Eigen::Vector3d(1, 1, -1).asDiagonal().toDenseMatrix()));
  M(0, 0) = std::nan("");
  EXPECT_FALSE(RotationMatrixd::measure(M).finite);
  EXPECT_FALSE(RotationMatrixd::is_valid(M));
}

// ---------------------------------------------------------------------------------------
// nearest = the orthogonal polar factor U Vᵀ.

/// Polar factor by Newton's iteration X ← (X + X⁻ᵀ)/2 in long double (independent of SVD).
ref::Mat3 polar_factor(ref::Mat3 X) {
  for (int it = 0; it < 100; ++it) {
    const ref::Mat3 Y = (X + X.inverse().transpose()) / 2;
    const ld change = (Y - X).cwiseAbs().maxCoeff();
    X = Y;
    if (change < 1e-18L) break;
  }
  return X;
}

TEST(RotationMatrix, NearestIsPolarFactor) {
  ref::Rng rng(306);
  for (int n = 0; n < 100; ++n) {
    const auto Q = ref::random_rotation(rng);
    // M = Q S with S symmetric positive definite (eigenvalues in [0.5, 2]): its polar factor is Q.
    const auto P = ref::random_rotation(rng);
    const ref::Vec3 lambda(rng.uniform(0.5, 2), rng.uniform(0.5, 2), rng.uniform(0.5, 2));
    const ref::Mat3 S = P.exact * lambda.asDiagonal() * P.exact.transpose();
    const Eigen::Matrix3d M = (Q.exact * S).cast<double>();
    const RotationMatrixd R = RotationMatrixd::nearest(M);
    // The rounded M's own polar factor (Newton, long double) and the exact Q agree with R to
    // a few eps (the polar factor is well conditioned: σ_min >= 0.5).
    EXPECT_LE(ref::rotation_error(polar_factor(M.cast<ld>()), R.matrix()), 8 * eps);
    EXPECT_LE(ref::rotation_error(Q.exact, R.matrix()), 8 * eps);
    // U Vᵀ refined by one Björck step: orthonormal to rounding (measured 0.83 eps).
    EXPECT_LE(ref::orthonormality_defect(R.matrix()), 2 * eps);
    EXPECT_GT(R.matrix().determinant(), 0.0);
  }
}

// Regression (found by fuzz_matrix in CI): for a rotation plus noise of 2^-1 .. 2^-40 per
// entry, U Vᵀ of double Jacobi factors was up to 18.9 eps from orthonormal (max|QᵀQ − I|,
// measured over these inputs), beyond the 16 eps a rotation result promises.
TEST(RotationMatrix, NearestIsOrthonormalToRounding) {
  ref::Rng rng(316);
  ld worst = 0;
  for (int n = 0; n < 20000; ++n) {
    Eigen::Matrix3d M = ref::random_rotation(rng).rounded;
    const double size = std::ldexp(1.0, -1 - n % 40);
    for (int i = 0; i < 9; ++i) M(i) += rng.uniform(-size, size);
    worst = std::max(worst, ref::orthonormality_defect(RotationMatrixd::nearest(M).matrix()));
  }
  EXPECT_LE(worst, 2 * eps);
}

TEST(RotationMatrix, NearestIsScaleInvariant) {
  ref::Rng rng(307);
  for (int n = 0; n < 50; ++n) {
    Eigen::Matrix3d M = ref::random_rotation(rng).rounded;
    for (int i = 0; i < 9; ++i) M(i) += rng.uniform(-1e-3, 1e-3);
    const RotationMatrixd R = RotationMatrixd::nearest(M);
    // A power of two scales exactly, so the result is bit-identical.
    EXPECT_EQ(RotationMatrixd::nearest(2 * M).matrix(), R.matrix());
    EXPECT_EQ(RotationMatrixd::nearest(0x1p-40 * M).matrix(), R.matrix());
    // Any other positive scale agrees to rounding.
    EXPECT_LE(ref::rotation_error(to_ld(R), RotationMatrixd::nearest(3.7 * M).matrix()), 4 * eps);
    EXPECT_LE(ref::rotation_error(to_ld(R), RotationMatrixd::nearest(1e-150 * M).matrix()), 4 * eps);
  }
}

// The explicit repair for a matrix typed to 9 significant digits.
TEST(RotationMatrix, NearestRepairsRoundedInput) {
  ref::Rng rng(308);
  for (int n = 0; n < 50; ++n) {
    const auto Q = ref::random_rotation(rng);
    Eigen::Matrix3d M;
    for (int i = 0; i < 9; ++i) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.9g", Q.rounded(i));
      M(i) = std::strtod(buf, nullptr);
    }
    const RotationMatrixd R = RotationMatrixd::nearest(M);
    EXPECT_LE(ref::orthonormality_defect(R.matrix()), 2 * eps);  // as above
    EXPECT_LE(static_cast<double>(ref::rotation_error(Q.exact, R.matrix())), 1e-8);
    EXPECT_NO_THROW(RotationMatrixd{R.matrix()});
    // Already a rotation: nearest changes it by rounding only.
    EXPECT_LE(ref::rotation_error(Q.exact, RotationMatrixd::nearest(Q.rounded).matrix()), 4 * eps);
  }
}

// from_drifted (CONVENTIONS §6): a matrix integrated step by step without re-projection
// drifts off orthonormality by ~eps per step; that defect is repaired (nearest), anything
// beyond the drift tolerance, a reflection or a singular matrix is refused.
TEST(RotationMatrix, FromDriftedRepairsIntegrationDrift) {
  ref::Rng rng(318);
  const Eigen::Vector3d w = 1e-3 * rng.unit_vector();  // 1e-3 rad per step
  const Eigen::Matrix3d step = RotationMatrixd::from_rotation_vector(w).matrix();
  Eigen::Matrix3d M = ref::random_rotation(rng).rounded;
  for (int k = 0; k < 20000; ++k) M = M * step;  // the integration, never re-projected
  const double defect = ref::orthonormality_defect(M);
  ASSERT_GT(defect, rotkit::orthonormality_tolerance<double>());  // the strict constructor's case
  EXPECT_THROW(RotationMatrixd{M}, rotkit::not_a_rotation);
  const RotationMatrixd R = RotationMatrixd::from_drifted(M);
  EXPECT_EQ(R.matrix(), RotationMatrixd::nearest(M).matrix());
  EXPECT_LE(ref::orthonormality_defect(R.matrix()), 2 * eps);
  EXPECT_LE((R.matrix() - M).cwiseAbs().maxCoeff(), 2 * defect);
  // Within 128 eps: the checked constructor's result, bit for bit (no projection).
  const Eigen::Matrix3d Q = ref::random_rotation(rng).rounded;
  EXPECT_EQ(RotationMatrixd::from_drifted(Q).matrix(), Q);
}

TEST(RotationMatrix, FromDriftedTolerance) {
  const double tol = rotkit::drift_tolerance<double>();
  EXPECT_EQ(tol, 1e-6);
  EXPECT_EQ(rotkit::drift_tolerance<float>(), 16 * rotkit::orthonormality_tolerance<float>());
  ref::Rng rng(319);
  for (int n = 0; n < 20; ++n) {
    const Eigen::Matrix3d Q = ref::random_rotation(rng).rounded;
    // M = Q (I + S), S symmetric with |S| = s: max|MᵀM − I| ≈ 2s.
    Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
    for (int i = 0; i < 3; ++i)
      for (int j = i; j < 3; ++j) S(i, j) = S(j, i) = rng.uniform(-1, 1);
    S /= S.cwiseAbs().maxCoeff();
    const Eigen::Matrix3d inside = Q * (Eigen::Matrix3d::Identity() + 0.4 * tol * S);
    const Eigen::Matrix3d outside = Q * (Eigen::Matrix3d::Identity() + 0.6 * tol * S);
    ASSERT_LE(ref::orthonormality_defect(inside), tol);
    ASSERT_GT(ref::orthonormality_defect(outside), tol);
    EXPECT_LE(ref::rotation_error(Q.cast<ld>(), RotationMatrixd::from_drifted(inside).matrix()), 2 * tol);
    try {
      (void)RotationMatrixd::from_drifted(outside, tol, "rotkit.native.nearest_rotation");
      ADD_FAILURE() << "accepted a defect beyond the drift tolerance";
    } catch (const rotkit::not_a_rotation& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("RotationMatrix::from_drifted"), std::string::npos) << m;
      EXPECT_NE(m.find("exceeds the drift tolerance 1e-06"), std::string::npos) << m;
      EXPECT_NE(m.find("project it explicitly with rotkit.native.nearest_rotation"), std::string::npos) << m;
    }
    // A wider tolerance accepts it; a zero one keeps only the checked constructor's matrices.
    EXPECT_NO_THROW((void)RotationMatrixd::from_drifted(outside, 2 * tol));
    EXPECT_THROW((void)RotationMatrixd::from_drifted(inside, 0.0), rotkit::not_a_rotation);
    EXPECT_EQ(RotationMatrixd::from_drifted(Q, 0.0).matrix(), Q);
    // A drifted reflection is refused as a reflection, however small its defect.
    const Eigen::Matrix3d F = -inside;
    try {
      (void)RotationMatrixd::from_drifted(F);
      ADD_FAILURE() << "accepted a reflection";
    } catch (const rotkit::not_a_rotation& e) {
      EXPECT_NE(std::string(e.what()).find("reflection"), std::string::npos) << e.what();
    }
  }
}

TEST(RotationMatrix, FromDriftedRefusesWhatDriftCannotProduce) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
  M(1, 2) = nan;
  EXPECT_THROW((void)RotationMatrixd::from_drifted(M), rotkit::not_a_rotation);
  EXPECT_THROW((void)RotationMatrixd::from_drifted(Eigen::Matrix3d::Zero()), rotkit::not_a_rotation);
  EXPECT_THROW((void)RotationMatrixd::from_drifted(Eigen::Matrix3d(Eigen::Vector3d(1, 1, 0).asDiagonal())), rotkit::not_a_rotation);
  EXPECT_THROW((void)RotationMatrixd::from_drifted(1.001 * Eigen::Matrix3d::Identity()), rotkit::not_a_rotation);
  EXPECT_THROW((void)RotationMatrixd::from_drifted(Eigen::Matrix3d::Ones()), rotkit::not_a_rotation);
  EXPECT_THROW((void)RotationMatrixd::from_drifted(Eigen::Matrix3d::Identity(), nan), rotkit::invalid_input);
  EXPECT_THROW((void)RotationMatrixd::from_drifted(Eigen::Matrix3d::Identity(), -1.0), rotkit::invalid_input);
  // float: the same contract at its own tolerance.
  Eigen::Matrix3f Mf = Eigen::Matrix3f::Identity();
  Mf(0, 1) = 1e-4f;
  EXPECT_THROW(rotkit::RotationMatrixf{Mf}, rotkit::not_a_rotation);
  EXPECT_LE((rotkit::RotationMatrixf::from_drifted(Mf).matrix().transpose() *
                 rotkit::RotationMatrixf::from_drifted(Mf).matrix() -
             Eigen::Matrix3f::Identity())
                .cwiseAbs()
                .maxCoeff(),
            1e-6f);
}

// ---------------------------------------------------------------------------------------
// Arbitrary axis, composition, inverse, application, distance.

TEST(RotationMatrix, FromAxisAngleMatchesRodrigues) {
  ref::Rng rng(309);
  const double angles[] = {0.0, 1e-300, 1e-12, 1e-5, 0.3, 1.0, 2.0, 3.0, ref::pi_d - 1e-8, ref::pi_d, -2.5, 7.0};
  for (int n = 0; n < 30; ++n) {
    const Eigen::Vector3d axis = rng.unit_vector();
    for (double t : angles) {
      const RotationMatrixd R = RotationMatrixd::from_axis_angle(axis, t);
      // The angle itself is known to ~1 ulp (|r| = |t| rounded): (2 + 1.5|t|) eps.
      EXPECT_LE(ref::rotation_error(ref::rodrigues(axis.cast<ld>(), t), R.matrix()), (2 + 1.5 * std::fabs(t)) * eps)
          << "angle " << t;
      EXPECT_LE(ref::orthonormality_defect(R.matrix()), 8 * eps);
    }
  }
  // About a coordinate axis it is Rx, Ry, Rz.
  for (int a = 0; a < 3; ++a) {
    const RotationMatrixd R = RotationMatrixd::from_axis_angle(Eigen::Vector3d::Unit(a), 0.7);
    EXPECT_LE(ref::rotation_error(ref::axis_matrix(a, 0.7), R.matrix()), 2 * eps);
  }
}

TEST(RotationMatrix, ComposeInverseApply) {
  ref::Rng rng(310);
  for (int n = 0; n < 200; ++n) {
    const auto A = ref::random_rotation(rng), B = ref::random_rotation(rng);
    const RotationMatrixd R_AB(A.rounded), R_BC(B.rounded);
    // R_AC = R_AB R_BC, each entry a 3-term dot product: <= 2 eps (plus the inputs' rounding).
    const RotationMatrixd R_AC = R_AB * R_BC;
    EXPECT_LE(ref::rotation_error(ref::Mat3(A.exact * B.exact), R_AC.matrix()), 4 * eps);
    RotationMatrixd R = R_AB;
    R *= R_BC;
    EXPECT_EQ(R.matrix(), R_AC.matrix());
    // Inverse = transpose, exactly; R Rᵀ = I to rounding.
    EXPECT_EQ(R_AB.inverse().matrix(), A.rounded.transpose());
    EXPECT_EQ(R_AB.transpose().matrix(), A.rounded.transpose());
    EXPECT_LE(((R_AB * R_AB.inverse()).matrix() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 4 * eps);
    // p_A = R_AB p_B, norm preserved.
    const Eigen::Vector3d p_B(rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10));
    const Eigen::Vector3d p_A = R_AB * p_B;
    EXPECT_LE((p_A.cast<ld>() - A.exact * p_B.cast<ld>()).norm(), 4 * eps * p_B.norm());
    EXPECT_LE(std::fabs(p_A.norm() - p_B.norm()), 4 * eps * p_B.norm());
    EXPECT_LE((R_AB.inverse() * p_A - p_B).norm(), 8 * eps * p_B.norm());
  }
}

TEST(RotationMatrix, AngularDistance) {
  ref::Rng rng(311);
  for (int n = 0; n < 200; ++n) {
    const auto A = ref::random_rotation(rng), B = ref::random_rotation(rng);
    const RotationMatrixd RA(A.rounded), RB(B.rounded);
    const ld expected = ref::rotation_error(A.exact, B.exact);
    EXPECT_LE(std::fabs(RA.angle_to(RB) - expected), 4 * eps);
    EXPECT_LE(std::fabs(RB.angle_to(RA) - expected), 4 * eps);
    EXPECT_LE(RA.angle_to(RA), 2 * eps);
    EXPECT_LE(std::fabs(RA.angle() - ref::rotation_angle(A.exact)), 4 * eps);
  }
  // Along one axis the distance is the angle difference: accurate for tiny and for
  // nearly-π differences (relative to the angle).
  for (int k = 1; k <= 300; k += 7) {
    const double t = std::pow(10.0, -k);
    const double d = RotationMatrixd().angle_to(RotationMatrixd::Rz(t));
    EXPECT_LE(std::fabs(d - t), 2 * eps * t) << t;
    const double big = ref::pi_d - t;
    EXPECT_LE(std::fabs(RotationMatrixd::Rx(big).angle() - big), 4 * eps) << big;
  }
  EXPECT_NEAR(RotationMatrixd::Rz(0.25).angle_to(RotationMatrixd::Rz(-0.5)), 0.75, 2 * eps);
}

TEST(RotationMatrix, ApproximateEquality) {
  const RotationMatrixd I;
  // Default tolerance: 1000 eps of rotation angle.
  EXPECT_TRUE(I.is_approx(RotationMatrixd::Rz(500 * eps)));
  EXPECT_FALSE(I.is_approx(RotationMatrixd::Rz(2000 * eps)));
  EXPECT_TRUE(I.is_approx(RotationMatrixd::Ry(1e-6), 2e-6));
  EXPECT_FALSE(I.is_approx(RotationMatrixd::Ry(1e-6), 0.5e-6));
  EXPECT_TRUE(RotationMatrixd::Rx(1.0).is_approx(RotationMatrixd::Rx(1.0)));
  EXPECT_FALSE(RotationMatrixd::Rx(1.0).is_approx(RotationMatrixd::Ry(1.0)));
}

// Casting keeps the rotation; to a finer scalar it re-projects so the finer check passes.
TEST(RotationMatrix, Cast) {
  const RotationMatrixd R = RotationMatrixd::Rz(0.4) * RotationMatrixd::Rx(-1.1);
  const rotkit::RotationMatrixf Rf = R.cast<float>();
  const float ef = std::numeric_limits<float>::epsilon();
  EXPECT_LE(static_cast<float>(ref::rotation_error(to_ld(R), Rf.matrix())), 2 * ef);
  const RotationMatrixd back = Rf.cast<double>();
  EXPECT_NO_THROW(RotationMatrixd{back.matrix()});
  EXPECT_LE(ref::orthonormality_defect(back.matrix()), 4 * eps);
  EXPECT_EQ(R.cast<double>().matrix(), R.matrix());
}

}  // namespace
