// Tests for include/rotkit/kinematics.hpp: hat/vee, Ṙ ↔ ω in both frames (CONVENTIONS §3),
// quaternion kinematics (CONVENTIONS §4), exact exponential steps and the RKMK4 integrator.
//
// References are independent of the code under test: closed forms written out here,
// finite differences of explicitly constructed rotation trajectories, and a trajectory
// R(t) = Rz(a(t)) Ry(b(t)) whose body angular velocity is derived by hand below.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <rotkit/kinematics.hpp>
#include <rotkit/rotkit.hpp>

namespace {

using rotkit::RotationMatrixd;
using rotkit::UnitQuaterniond;
using Eigen::Matrix3d;
using Eigen::Vector3d;

Vector3d random_vector(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return Vector3d(u(rng), u(rng), u(rng));
}

RotationMatrixd random_rotation(std::mt19937& rng) {
  return RotationMatrixd::from_rotation_vector(random_vector(rng, 1.8));
}

// Central 4th-order finite difference of a matrix-valued function.
template <typename F>
Matrix3d fd_matrix(F&& f, double t, double h) {
  return (-f(t + 2 * h) + 8 * f(t + h) - 8 * f(t - h) + f(t - 2 * h)) / (12 * h);
}

// ----------------------------------------------------------------------------------------
// hat / vee (CONVENTIONS §3)

TEST(Hat, MatchesTheConventionEntryByEntry) {
  const Matrix3d S = rotkit::hat(Vector3d(1.5, -2.0, 0.25));
  Matrix3d expected;
  expected << 0, -0.25, -2.0,  //
      0.25, 0, -1.5,           //
      2.0, 1.5, 0;
  EXPECT_EQ(S, expected);
}

TEST(Hat, TimesVectorIsCrossProductAndIsSkew) {
  std::mt19937 rng(1);
  for (int n = 0; n < 100; ++n) {
    const Vector3d a = random_vector(rng, 3), b = random_vector(rng, 3);
    const Matrix3d S = rotkit::hat(a);
    EXPECT_LE((S * b - a.cross(b)).norm(), 1e-14);
    EXPECT_EQ(S + S.transpose(), Matrix3d::Zero());
    EXPECT_EQ(rotkit::vee(S), a);  // exact: vee reads the entries back
  }
}

TEST(Vee, RefusesANonSkewMatrixWithTheMeasuredDefect) {
  Matrix3d M = rotkit::hat(Vector3d(1, 2, 3));
  M(0, 1) += 0.01;  // symmetric part 0.01 relative to max entry 3
  try {
    rotkit::vee(M);
    FAIL() << "vee accepted a non-skew matrix";
  } catch (const rotkit::invalid_input& e) {
    EXPECT_NE(std::string(e.what()).find("not skew-symmetric"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("0.0033333"), std::string::npos) << e.what();  // 0.01 / 3
  }
  // The same matrix passes with a looser tolerance, and returns the skew part's vector.
  const Vector3d w = rotkit::vee(M, 0.01);
  EXPECT_NEAR(w[2], 3 - 0.005, 1e-15);
  M(1, 1) = NAN;
  EXPECT_THROW(rotkit::vee(M), rotkit::non_finite_input);
}

// ----------------------------------------------------------------------------------------
// Ṙ ↔ ω (CONVENTIONS §3)

TEST(RotationDerivative, FixedFrameFormMatchesFiniteDifferenceOfSpatialMotion) {
  // R(t) = exp(S(w_A) t) R0 moves with constant angular velocity w_A expressed in A,
  // so Ṙ(0) = S(w_A) R0 — the lecture's Ṙ = S(ω)R.
  std::mt19937 rng(2);
  for (int n = 0; n < 50; ++n) {
    const RotationMatrixd R0 = random_rotation(rng);
    const Vector3d w_A = random_vector(rng, 2);
    const auto R = [&](double t) { return Matrix3d((RotationMatrixd::from_rotation_vector(w_A * t) * R0).matrix()); };
    const Matrix3d fd = fd_matrix(R, 0.0, 1e-3);
    EXPECT_LE((rotkit::rotation_derivative_fixed(R0, w_A) - fd).cwiseAbs().maxCoeff(), 1e-11);
  }
}

TEST(RotationDerivative, BodyFrameFormMatchesFiniteDifferenceOfBodyMotion) {
  std::mt19937 rng(3);
  for (int n = 0; n < 50; ++n) {
    const RotationMatrixd R0 = random_rotation(rng);
    const Vector3d w_B = random_vector(rng, 2);
    const auto R = [&](double t) { return Matrix3d((R0 * RotationMatrixd::from_rotation_vector(w_B * t)).matrix()); };
    const Matrix3d fd = fd_matrix(R, 0.0, 1e-3);
    EXPECT_LE((rotkit::rotation_derivative_body(R0, w_B) - fd).cwiseAbs().maxCoeff(), 1e-11);
    // Both forms describe the same motion when w_A = R w_B.
    EXPECT_LE((rotkit::rotation_derivative_fixed(R0, Vector3d(R0 * w_B)) - rotkit::rotation_derivative_body(R0, w_B))
                  .cwiseAbs()
                  .maxCoeff(),
              1e-14);
  }
}

TEST(AngularVelocity, RecoveredFromRAndRdotInBothFrames) {
  std::mt19937 rng(4);
  for (int n = 0; n < 100; ++n) {
    const RotationMatrixd R = random_rotation(rng);
    const Vector3d w_B = random_vector(rng, 5);
    const Matrix3d Rdot = rotkit::rotation_derivative_body(R, w_B);
    EXPECT_LE((rotkit::angular_velocity_body(R, Rdot) - w_B).norm(), 1e-14 * 5);
    EXPECT_LE((rotkit::angular_velocity_fixed(R, Rdot) - R * w_B).norm(), 1e-14 * 5);
  }
}

TEST(AngularVelocity, RefusesADerivativeThatIsNotTangentToSO3) {
  const RotationMatrixd R = rotkit::rpy(0.1, 0.2, 0.3);
  // d/dt (s R) at s = 1 is R itself: a scaling, RᵀṘ = I is symmetric.
  try {
    rotkit::angular_velocity_body(R, R.matrix());
    FAIL() << "accepted Ṙ = R";
  } catch (const rotkit::invalid_input& e) {
    EXPECT_NE(std::string(e.what()).find("angular_velocity_body"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not tangent to SO(3)"), std::string::npos) << e.what();
  }
  EXPECT_THROW(rotkit::angular_velocity_fixed(R, R.matrix()), rotkit::invalid_input);
  Matrix3d bad = rotkit::rotation_derivative_body(R, Vector3d(1, 0, 0));
  bad(2, 2) = INFINITY;
  EXPECT_THROW(rotkit::angular_velocity_body(R, bad), rotkit::non_finite_input);
  // Ṙ = 0 (at rest) is tangent: ω = 0.
  EXPECT_EQ(rotkit::angular_velocity_body(R, Matrix3d::Zero()), Vector3d::Zero());
}

TEST(AngularVelocity, AcceptsAFiniteDifferenceDerivativeAtTheDefaultTolerance) {
  const RotationMatrixd R0 = rotkit::rpy(0.4, -0.3, 1.2);
  const Vector3d w_B(0.7, -1.1, 0.4);
  const auto R = [&](double t) { return Matrix3d((R0 * RotationMatrixd::from_rotation_vector(w_B * t)).matrix()); };
  const Matrix3d fd2 = (R(1e-5) - R(-1e-5)) / 2e-5;  // plain central difference
  EXPECT_LE((rotkit::angular_velocity_body(R0, fd2) - w_B).norm(), 1e-9);
}

// ----------------------------------------------------------------------------------------
// q̇ ↔ ω (CONVENTIONS §4)

TEST(QuaternionKinematics, DerivativeMatchesMatrixKinematics) {
  // R(q) with q̇ = ½ q ⊗ (0, w_B) must satisfy Ṙ = R S(w_B): differentiate R(q) = quat_to_matrix
  // along q(t) = q + t q̇ (first order is enough for the derivative at t = 0).
  std::mt19937 rng(5);
  for (int n = 0; n < 50; ++n) {
    const UnitQuaterniond q = UnitQuaterniond::from_rotation_vector(random_vector(rng, 1.8));
    const Vector3d w_B = random_vector(rng, 2);
    const rotkit::Quaterniond qd = rotkit::quaternion_derivative_body(q, w_B);
    const auto R_of = [&](double t) {
      const Eigen::Vector4d c = q.coeffs_wxyz() + t * qd.coeffs_wxyz();
      return Matrix3d(UnitQuaterniond::from_wxyz_normalized(c[0], c[1], c[2], c[3]).to_rotation_matrix().matrix());
    };
    const Matrix3d fd = fd_matrix(R_of, 0.0, 1e-3);
    EXPECT_LE((fd - rotkit::rotation_derivative_body(q.to_rotation_matrix(), w_B)).cwiseAbs().maxCoeff(), 1e-10);
    // Tangent to the unit sphere: q · q̇ = 0.
    EXPECT_LE(std::fabs(q.quaternion().dot(qd)), 1e-15);
    // Fixed-frame form with w_A = R w_B is the same q̇.
    const rotkit::Quaterniond qd_A = rotkit::quaternion_derivative_fixed(q, Vector3d(q * w_B));
    EXPECT_LE((qd_A.coeffs_wxyz() - qd.coeffs_wxyz()).norm(), 1e-14);
  }
}

TEST(QuaternionKinematics, AngularVelocityRoundTripsAndRefusesNonTangentRates) {
  std::mt19937 rng(6);
  for (int n = 0; n < 100; ++n) {
    const UnitQuaterniond q = UnitQuaterniond::from_rotation_vector(random_vector(rng, 3));
    const Vector3d w = random_vector(rng, 4);
    EXPECT_LE((rotkit::angular_velocity_body(q, rotkit::quaternion_derivative_body(q, w)) - w).norm(), 1e-14 * 4);
    EXPECT_LE((rotkit::angular_velocity_fixed(q, rotkit::quaternion_derivative_fixed(q, w)) - w).norm(), 1e-14 * 4);
  }
  const UnitQuaterniond q = UnitQuaterniond::Rz(0.3);
  try {
    rotkit::angular_velocity_body(q, q.quaternion());  // radial: changes the norm
    FAIL() << "accepted q̇ = q";
  } catch (const rotkit::invalid_input& e) {
    EXPECT_NE(std::string(e.what()).find("not tangent to the unit sphere"), std::string::npos) << e.what();
  }
  EXPECT_THROW(rotkit::angular_velocity_fixed(q, rotkit::Quaterniond::from_wxyz(0, NAN, 0, 0)),
               rotkit::non_finite_input);
}

// ----------------------------------------------------------------------------------------
// Exact exponential steps

TEST(ExpStep, ConstantRateAboutZIsRz) {
  const double w = 0.75, dt = 0.4;
  const RotationMatrixd R = rotkit::exp_step_body(RotationMatrixd(), Vector3d(0, 0, w), dt);
  EXPECT_LE(R.angle_to(RotationMatrixd::Rz(w * dt)), 1e-16);
  const UnitQuaterniond q = rotkit::exp_step_fixed(UnitQuaterniond(), Vector3d(0, 0, w), dt);
  EXPECT_NEAR(q.w(), std::cos(w * dt / 2), 1e-16);
  EXPECT_NEAR(q.z(), std::sin(w * dt / 2), 1e-16);
}

TEST(ExpStep, BodyAndFixedFormsAndBothStatesAgree) {
  std::mt19937 rng(7);
  for (int n = 0; n < 50; ++n) {
    const RotationMatrixd R = random_rotation(rng);
    const UnitQuaterniond q = UnitQuaterniond::from_rotation_matrix(R);
    const Vector3d w_B = random_vector(rng, 3);
    const double dt = 0.37;
    const RotationMatrixd Rb = rotkit::exp_step_body(R, w_B, dt);
    // The fixed-frame step with w_A = R w_B is the same motion: R exp(S(w_B) dt) Rᵀ =
    // exp(S(R w_B) dt), and the axis R w_B is fixed by the rotation about itself.
    const RotationMatrixd Rf = rotkit::exp_step_fixed(R, Vector3d(R * w_B), dt);
    EXPECT_LE(Rb.angle_to(Rf), 1e-14);
    EXPECT_LE(Rb.angle_to(rotkit::exp_step_body(q, w_B, dt).to_rotation_matrix()), 1e-14);
    // Reference: R times Rodrigues' formula, written out.
    const double th = (w_B * dt).norm();
    const Matrix3d K = rotkit::hat(Vector3d(w_B.normalized()));
    const Matrix3d expS = Matrix3d::Identity() + std::sin(th) * K + (1 - std::cos(th)) * K * K;
    EXPECT_LE((Rb.matrix() - R.matrix() * expS).cwiseAbs().maxCoeff(), 1e-14);
  }
  EXPECT_THROW(rotkit::exp_step_body(RotationMatrixd(), Vector3d(0, NAN, 0), 0.1), rotkit::non_finite_input);
  EXPECT_THROW(rotkit::exp_step_fixed(UnitQuaterniond(), Vector3d(0, 1, 0), INFINITY), rotkit::non_finite_input);
}

// ----------------------------------------------------------------------------------------
// RKMK4 for time-varying ω(t)
//
// Reference trajectory R(t) = Rz(a(t)) Ry(b(t)), a = 0.8 t + 0.3 t², b = 0.9 sin(1.3 t).
// Ṙ = Rz' ȧ Ry + Rz Ry' ḃ = R (Ryᵀ S(e_z) Ry ȧ + S(e_y) ḃ), so
// w_B(t) = Ry(b)ᵀ e_z ȧ + e_y ḃ = (−sin b · ȧ, ḃ, cos b · ȧ).

double traj_a(double t) { return 0.8 * t + 0.3 * t * t; }
double traj_b(double t) { return 0.9 * std::sin(1.3 * t); }
RotationMatrixd traj_R(double t) { return RotationMatrixd::Rz(traj_a(t)) * RotationMatrixd::Ry(traj_b(t)); }
Vector3d traj_w_B(double t) {
  const double ad = 0.8 + 0.6 * t, bd = 0.9 * 1.3 * std::cos(1.3 * t), b = traj_b(t);
  return Vector3d(-std::sin(b) * ad, bd, std::cos(b) * ad);
}

TEST(Rkmk4, ReferenceTrajectoryIsConsistent) {
  // Guard the hand derivation above with a finite difference, so the tests below cannot pass
  // against a wrong reference.
  for (double t : {0.0, 0.7, 1.9}) {
    const auto R = [](double s) { return Matrix3d(traj_R(s).matrix()); };
    EXPECT_LE((rotkit::angular_velocity_body(traj_R(t), fd_matrix(R, t, 1e-3)) - traj_w_B(t)).norm(), 1e-10);
  }
}

TEST(Rkmk4, IsFourthOrderInBothFramesAndBothStates) {
  const double T = 2.0;
  const RotationMatrixd R0 = traj_R(0), RT = traj_R(T);
  const auto w_A = [](double t) { return Vector3d(traj_R(t) * traj_w_B(t)); };
  double prev_b = 0, prev_f = 0;
  for (long N : {20, 40, 80}) {
    const double eb = rotkit::integrate_body(R0, traj_w_B, 0.0, T, N).angle_to(RT);
    const double ef = rotkit::integrate_fixed(R0, w_A, 0.0, T, N).angle_to(RT);
    const double eq =
        rotkit::integrate_body(UnitQuaterniond::from_rotation_matrix(R0), traj_w_B, 0.0, T, N).to_rotation_matrix().angle_to(RT);
    EXPECT_NEAR(eq, eb, 1e-13) << "quaternion and matrix states follow the same method";
    if (prev_b > 0) {
      EXPECT_GT(prev_b / eb, 13.0) << "N = " << N << ": halving h must divide the error by ~16";
      EXPECT_LT(prev_b / eb, 19.0) << "N = " << N;
      EXPECT_GT(prev_f / ef, 13.0) << "N = " << N;
      EXPECT_LT(prev_f / ef, 19.0) << "N = " << N;
    }
    prev_b = eb;
    prev_f = ef;
  }
  EXPECT_LT(prev_b, 1e-7);
  EXPECT_LT(prev_f, 1e-7);
}

TEST(Rkmk4, StaysOnSO3Over100kSteps) {
  // (The 10^6-step measurement is examples/integration_drift.cpp; this keeps the suite fast.)
  const auto w = [](double t) { return Vector3d(std::sin(t), std::cos(2 * t), 0.3 + 0.1 * std::sin(0.5 * t)); };
  RotationMatrixd R;
  UnitQuaterniond q;
  const double h = 1e-3;
  for (long n = 0; n < 100000; ++n) {
    R = rotkit::rkmk4_step_body(R, w, n * h, h);
    q = rotkit::rkmk4_step_body(q, w, n * h, h);
  }
  EXPECT_LE(RotationMatrixd::measure(R.matrix()).orthonormality, 4 * 2.3e-16);
  EXPECT_LE(std::fabs(q.quaternion().norm() - 1), 4 * 2.3e-16);
  EXPECT_LE(R.angle_to(q.to_rotation_matrix()), 1e-12);
}

TEST(Rkmk4, RefusesBadInput) {
  const auto w = [](double) { return Vector3d(0, 0, 1); };
  EXPECT_THROW(rotkit::integrate_body(RotationMatrixd(), w, 0.0, 1.0, 0), rotkit::invalid_input);
  EXPECT_THROW(rotkit::integrate_fixed(RotationMatrixd(), w, 0.0, NAN, 10), rotkit::non_finite_input);
  const auto w_nan = [](double t) { return Vector3d(0, t > 0.5 ? NAN : 0.0, 1); };
  EXPECT_THROW(rotkit::integrate_body(UnitQuaterniond(), w_nan, 0.0, 1.0, 10), rotkit::non_finite_input);
  // Constant ω: RKMK4 is exact (all stages equal, all brackets vanish).
  EXPECT_LE(rotkit::integrate_body(RotationMatrixd(), w, 0.0, 1.0, 3).angle_to(RotationMatrixd::Rz(1.0)), 1e-15);
}

// ----------------------------------------------------------------------------------------
// Other scalars (STYLE §6: compile every template for float and long double)

TEST(KinematicsScalars, FloatAndLongDoubleInstantiateAndAgreeWithDouble) {
  using Vector3f = Eigen::Matrix<float, 3, 1>;
  using Vector3ld = Eigen::Matrix<long double, 3, 1>;
  const Vector3f wf(0.3f, -0.2f, 0.5f);
  const rotkit::RotationMatrixf Rf = rotkit::RotationMatrixf::from_rotation_vector(Vector3f(0.1f, 0.7f, -0.4f));
  EXPECT_LE((rotkit::angular_velocity_body(Rf, rotkit::rotation_derivative_body(Rf, wf)) - wf).norm(), 1e-6f);
  EXPECT_LE((rotkit::angular_velocity_fixed(Rf, rotkit::rotation_derivative_fixed(Rf, wf)) - wf).norm(), 1e-6f);
  EXPECT_EQ(rotkit::vee(rotkit::hat(wf)), wf);
  const rotkit::UnitQuaternionf qf = rotkit::UnitQuaternionf::from_rotation_matrix(Rf);
  EXPECT_LE((rotkit::angular_velocity_body(qf, rotkit::quaternion_derivative_body(qf, wf)) - wf).norm(), 1e-6f);
  EXPECT_LE((rotkit::angular_velocity_fixed(qf, rotkit::quaternion_derivative_fixed(qf, wf)) - wf).norm(), 1e-6f);
  const auto w_of_t_f = [](float t) { return Vector3f(std::sin(t), 0.5f, std::cos(t)); };
  const rotkit::RotationMatrixf Rf1 = rotkit::integrate_body(Rf, w_of_t_f, 0.0f, 1.0f, 100);
  const rotkit::UnitQuaternionf qf1 = rotkit::integrate_fixed(qf, w_of_t_f, 0.0f, 1.0f, 100);
  EXPECT_LE(rotkit::RotationMatrixf::measure(Rf1.matrix()).orthonormality, 4 * 1.2e-7f);
  EXPECT_LE(std::fabs(qf1.quaternion().norm() - 1), 4 * 1.2e-7f);
  EXPECT_TRUE(rotkit::exp_step_fixed(Rf, wf, 0.1f).matrix().allFinite());

  // long double: RKMK4 on the reference trajectory converges further than double can.
  const auto w_ld = [](long double t) {
    const long double ad = 0.8L + 0.6L * t, bd = 0.9L * 1.3L * std::cos(1.3L * t), b = 0.9L * std::sin(1.3L * t);
    return Vector3ld(-std::sin(b) * ad, bd, std::cos(b) * ad);
  };
  const auto R_ld = [](long double t) {
    return rotkit::RotationMatrixld::Rz(0.8L * t + 0.3L * t * t) * rotkit::RotationMatrixld::Ry(0.9L * std::sin(1.3L * t));
  };
  const rotkit::RotationMatrixld Rl = rotkit::integrate_body(R_ld(0), w_ld, 0.0L, 2.0L, 4000);
  EXPECT_LE(Rl.angle_to(R_ld(2.0L)), 1e-14L);  // O(h⁴) = ~1e-15 at h = 5e-4
  const rotkit::UnitQuaternionld ql = rotkit::exp_step_body(rotkit::UnitQuaternionld(), Vector3ld(0, 0, 1), 0.5L);
  EXPECT_NEAR(static_cast<double>(ql.z()), std::sin(0.25), 1e-16);
}

}  // namespace
