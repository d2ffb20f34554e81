// Axis–angle and rotation vectors (CONVENTIONS §5), to and from matrices and quaternions:
// exp/log of SO(3), tiny angles down to 1e-300 (relative error, never rounded to zero) and
// angles at and near π. References: Rodrigues' formula and half-angle quaternions in long double.
#include <gtest/gtest.h>

#include <rotkit/rotkit.hpp>

#include "reference.hpp"

namespace {

using ref::eps;
using ref::ld;
using rotkit::AxisAngled;
using rotkit::RotationMatrixd;
using rotkit::UnitQuaterniond;

ref::Vec4 half_angle_quat(const Eigen::Vector3d& axis, ld theta) {
  const ref::Vec3 n = axis.cast<ld>() / axis.cast<ld>().norm();
  return ref::Vec4(std::cos(theta / 2), std::sin(theta / 2) * n[0], std::sin(theta / 2) * n[1],
                   std::sin(theta / 2) * n[2]);
}

TEST(AxisAngle, DefaultAndAccessors) {
  const AxisAngled a;
  EXPECT_EQ(a.axis(), Eigen::Vector3d::UnitX());
  EXPECT_EQ(a.angle(), 0.0);
  const AxisAngled b(Eigen::Vector3d(0, 0.6, 0.8), -1.5);
  EXPECT_EQ(b.axis(), Eigen::Vector3d(0, 0.6, 0.8));
  EXPECT_EQ(b.angle(), -1.5);
  EXPECT_EQ(b.to_rotation_vector(), Eigen::Vector3d(0, 0.6 * -1.5, 0.8 * -1.5));
  // A constructed angle is kept as given (not wrapped): 3π stays 3π.
  EXPECT_EQ(AxisAngled(Eigen::Vector3d::UnitZ(), 3 * ref::pi_d).to_rotation_vector().norm(), 3 * ref::pi_d);
}

// AxisAngle → matrix and quaternion, against Rodrigues and (cos θ/2, sin θ/2 n).
TEST(AxisAngle, ToMatrixAndQuaternion) {
  ref::Rng rng(501);
  for (int n = 0; n < 300; ++n) {
    const Eigen::Vector3d axis = rng.unit_vector();
    const double theta = rng.uniform(-2 * ref::pi_d, 2 * ref::pi_d);
    const AxisAngled aa(axis, theta);
    const double bound = (2 + 1.5 * std::fabs(theta)) * eps;  // |r| is itself rounded
    EXPECT_LE(ref::rotation_error(ref::rodrigues(axis.cast<ld>(), theta), aa.to_rotation_matrix().matrix()), bound);
    EXPECT_LE(ref::quat_error(half_angle_quat(axis, theta), aa.to_quaternion().coeffs_wxyz()), bound);
    EXPECT_LE(ref::rotation_error(ref::rodrigues(axis.cast<ld>(), theta),
                                  RotationMatrixd::from_axis_angle(axis, theta).matrix()), bound);
    EXPECT_LE(ref::quat_error(half_angle_quat(axis, theta), UnitQuaterniond::from_axis_angle(axis, theta).coeffs_wxyz()),
              bound);
  }
}

// Rotation vector → AxisAngle: θ = |r|, n = r/|r|; r = 0 gives (x, 0).
TEST(AxisAngle, FromRotationVector) {
  ref::Rng rng(502);
  for (int n = 0; n < 200; ++n) {
    const Eigen::Vector3d r = rng.unit_vector() * rng.uniform(0, 10);
    const AxisAngled aa = AxisAngled::from_rotation_vector(r);
    EXPECT_LE(std::fabs(aa.angle() - r.cast<ld>().norm()), eps * r.norm());
    EXPECT_LE((aa.axis().cast<ld>() - r.cast<ld>() / r.cast<ld>().norm()).norm(), 2 * eps);
    EXPECT_LE((aa.to_rotation_vector().cast<ld>() - r.cast<ld>()).norm(), 2 * eps * r.norm());
  }
  const AxisAngled z = AxisAngled::from_rotation_vector(Eigen::Vector3d::Zero());
  EXPECT_EQ(z.axis(), Eigen::Vector3d::UnitX());
  EXPECT_EQ(z.angle(), 0.0);
}

// Matrix / quaternion → AxisAngle: θ in [0, π], and the same rotation back.
TEST(AxisAngle, FromMatrixAndQuaternion) {
  ref::Rng rng(503);
  for (int n = 0; n < 300; ++n) {
    const auto Q = ref::random_rotation(rng);
    const RotationMatrixd R(Q.rounded);
    const AxisAngled a = AxisAngled::from_rotation_matrix(R);
    EXPECT_GE(a.angle(), 0.0);
    EXPECT_LE(a.angle(), ref::pi_d);
    EXPECT_LE(std::fabs(a.angle() - ref::rotation_angle(Q.exact)), 4 * eps);
    EXPECT_LE(ref::rotation_error(Q.exact, a.to_rotation_matrix().matrix()), 8 * eps);
    EXPECT_LE(std::fabs(a.axis().norm() - 1), 2 * eps);
    const UnitQuaterniond q = UnitQuaterniond::from_rotation_matrix(R);
    const AxisAngled b = AxisAngled::from_quaternion(q);
    EXPECT_LE(std::fabs(b.angle() - a.angle()), 4 * eps);
    EXPECT_LE((b.axis() - a.axis()).norm(), 8 * eps / std::sin(a.angle() / 2));
    // −q gives the same axis–angle (θ in [0, π] from the canonical sign).
    const UnitQuaterniond nq = UnitQuaterniond::from_wxyz(-q.w(), -q.x(), -q.y(), -q.z());
    EXPECT_EQ(AxisAngled::from_quaternion(nq).angle(), b.angle());
  }
}

// log ∘ exp = id for |r| < π, exp ∘ log = id, matrix and quaternion paths agreeing.
TEST(RotationVector, ExpLogRoundTrips) {
  ref::Rng rng(504);
  for (int n = 0; n < 300; ++n) {
    const Eigen::Vector3d axis = rng.unit_vector();
    const double theta = rng.uniform(0, 3.1);
    const Eigen::Vector3d r = axis * theta;
    const RotationMatrixd R = RotationMatrixd::from_rotation_vector(r);
    const UnitQuaterniond q = UnitQuaterniond::from_rotation_vector(r);
    EXPECT_LE(ref::rotation_error(ref::rodrigues(axis.cast<ld>(), r.cast<ld>().norm()), R.matrix()), 6 * eps);
    EXPECT_LE(ref::quat_error(half_angle_quat(axis, r.cast<ld>().norm()), q.coeffs_wxyz()), 6 * eps);
    // The inverse maps: θ n back, to rounding of the rotation (absolute ~eps; near π the axis
    // of a rotation is as well conditioned as the rotation itself).
    EXPECT_LE((R.to_rotation_vector().cast<ld>() - r.cast<ld>()).norm(), 12 * eps) << theta;
    EXPECT_LE((q.to_rotation_vector().cast<ld>() - r.cast<ld>()).norm(), 8 * eps) << theta;
    // And the matrix of the quaternion is the matrix.
    EXPECT_LE(R.angle_to(q.to_rotation_matrix()), 6 * eps);
  }
}

// Angles beyond π come back as the equivalent rotation with |r| <= π.
TEST(RotationVector, LogReturnsAtMostPi) {
  const Eigen::Vector3d r(0, 0, 1.5 * ref::pi_d);
  const Eigen::Vector3d back = RotationMatrixd::from_rotation_vector(r).to_rotation_vector();
  EXPECT_NEAR(back[2], -0.5 * ref::pi_d, 4 * eps);
  EXPECT_EQ(back[0], 0.0);
  const Eigen::Vector3d bq = UnitQuaterniond::from_rotation_vector(r).to_rotation_vector();
  EXPECT_NEAR(bq[2], -0.5 * ref::pi_d, 4 * eps);
  ref::Rng rng(505);
  for (int n = 0; n < 200; ++n) {
    const Eigen::Vector3d v = rng.unit_vector() * rng.uniform(0, 20);
    EXPECT_LE(RotationMatrixd::from_rotation_vector(v).to_rotation_vector().norm(), ref::pi_d);
    EXPECT_LE(UnitQuaterniond::from_rotation_vector(v).to_rotation_vector().norm(), ref::pi_d);
    EXPECT_LE(AxisAngled::from_quaternion(UnitQuaterniond::from_rotation_vector(v)).angle(), ref::pi_d);
  }
}

// Tiny angles: exp and log keep full *relative* precision down to 1e-300, through both the
// quaternion and the matrix, and never round to zero.
TEST(RotationVector, TinyAnglesRelativeAccuracy) {
  ref::Rng rng(506);
  ld worst = 0;
  for (int k = 1; k <= 300; ++k) {
    const double theta = std::pow(10.0, -k);
    const Eigen::Vector3d axis = rng.unit_vector();
    const Eigen::Vector3d r = axis * theta;  // components are normal doubles (>= ~1e-301)
    const UnitQuaterniond q = UnitQuaterniond::from_rotation_vector(r);
    // q = (cos θ/2, sin θ/2 n): the vector part relative to θ/2.
    const ref::Vec3 half = r.cast<ld>() * (std::sin(r.cast<ld>().norm() / 2) / r.cast<ld>().norm());
    EXPECT_LE(ref::relative_error(q.vec(), half), 2 * eps) << theta;
    const Eigen::Vector3d rq = q.to_rotation_vector();
    const Eigen::Vector3d rm = RotationMatrixd::from_rotation_vector(r).to_rotation_vector();
    const Eigen::Vector3d ra = AxisAngled::from_rotation_vector(r).to_rotation_vector();
    const ld eq = ref::relative_error(rq, r), em = ref::relative_error(rm, r), ea = ref::relative_error(ra, r);
    EXPECT_LE(eq, 4 * eps) << theta;
    EXPECT_LE(em, 4 * eps) << theta;
    EXPECT_LE(ea, 4 * eps) << theta;
    EXPECT_GT(rq.cwiseAbs().maxCoeff(), 0.0);  // (norm() would underflow)
    EXPECT_GT(rm.cwiseAbs().maxCoeff(), 0.0);
    worst = std::fmax(worst, std::fmax(eq, std::fmax(em, ea)));
    // Angles of tiny rotations, relative.
    EXPECT_LE(std::fabs(q.angle() - r.cast<ld>().norm()), 2 * eps * theta);
    EXPECT_LE(std::fabs(RotationMatrixd::from_rotation_vector(r).angle() - r.cast<ld>().norm()), 4 * eps * theta);
    const AxisAngled aa = AxisAngled::from_quaternion(q);
    EXPECT_LE(std::fabs(aa.angle() - r.cast<ld>().norm()), 4 * eps * theta);
    EXPECT_LE((aa.axis().cast<ld>() - axis.cast<ld>()).norm(), 4 * eps);
  }
  RecordProperty("tiny_angle_worst_relative_error_eps", std::to_string(static_cast<double>(worst / eps)));
}

// At exactly π (and just below): the axis is recovered, |r| <= π, the sign is canonical.
TEST(RotationVector, AtAndNearPi) {
  // Exact half turns.
  const Eigen::Matrix3d X = Eigen::Vector3d(1, -1, -1).asDiagonal();
  EXPECT_EQ(RotationMatrixd(X).to_rotation_vector(), Eigen::Vector3d(ref::pi_d, 0, 0));
  const Eigen::Matrix3d Y = Eigen::Vector3d(-1, 1, -1).asDiagonal();
  EXPECT_EQ(RotationMatrixd(Y).to_rotation_vector(), Eigen::Vector3d(0, ref::pi_d, 0));
  Eigen::Matrix3d D;
  D << 0, -1, 0, -1, 0, 0, 0, 0, -1;  // π about (1, −1, 0)/√2; canonical: first non-zero > 0
  const Eigen::Vector3d rd = RotationMatrixd(D).to_rotation_vector();
  EXPECT_NEAR(rd[0], static_cast<double>(ref::pi / std::sqrt(2.0L)), 2 * eps);
  EXPECT_NEAR(rd[1], static_cast<double>(-ref::pi / std::sqrt(2.0L)), 2 * eps);
  EXPECT_EQ(rd[2], 0.0);
  EXPECT_LE(rd.norm(), ref::pi_d);
  const AxisAngled ad = AxisAngled::from_rotation_matrix(RotationMatrixd(D));
  EXPECT_NEAR(ad.angle(), ref::pi_d, 2 * eps);
  EXPECT_LE(ad.angle(), ref::pi_d);
  EXPECT_GT(ad.axis()[0], 0.0);

  // θ = π_double and π − 10^-k about random axes, through both representations.
  ref::Rng rng(507);
  for (int n = 0; n < 40; ++n) {
    const Eigen::Vector3d axis = rng.unit_vector();
    for (int k = 0; k <= 16; ++k) {
      const double theta = k == 0 ? ref::pi_d : ref::pi_d - std::pow(10.0, -k);
      const AxisAngled aa(axis, theta);
      const ref::Mat3 E = ref::rodrigues(axis.cast<ld>(), theta);
      const RotationMatrixd R = aa.to_rotation_matrix();
      const UnitQuaterniond q = aa.to_quaternion();
      EXPECT_LE(ref::rotation_error(E, R.matrix()), 8 * eps) << theta;
      EXPECT_LE(ref::quat_error(half_angle_quat(axis, theta), q.coeffs_wxyz()), 8 * eps) << theta;
      for (const Eigen::Vector3d& r : {R.to_rotation_vector(), q.to_rotation_vector()}) {
        EXPECT_LE(r.norm(), ref::pi_d);
        EXPECT_LE(ref::rotation_error(E, RotationMatrixd::from_rotation_vector(r).matrix()), 12 * eps) << theta;
        // The axis is ±axis (the sign is free only at exactly π).
        const ld c = std::fabs(r.cast<ld>().normalized().dot(axis.cast<ld>()));
        EXPECT_LE(1 - c, 8 * eps);
      }
      const AxisAngled back = AxisAngled::from_rotation_matrix(R);
      EXPECT_LE(back.angle(), ref::pi_d);
      EXPECT_LE(std::fabs(back.angle() - static_cast<ld>(theta)), 8 * eps);
    }
  }
}

// Cross-representation consistency for random rotations: all paths give one rotation.
TEST(RotationVector, CrossRepresentationConsistency) {
  ref::Rng rng(508);
  for (int n = 0; n < 300; ++n) {
    const ref::Vec4 e = rng.quat();
    const Eigen::Vector4d d = e.cast<double>();
    const UnitQuaterniond q = UnitQuaterniond::from_wxyz(d[0], d[1], d[2], d[3]);
    const ref::Mat3 E = ref::quat_matrix(e);
    const RotationMatrixd R = q.to_rotation_matrix();
    const AxisAngled a1 = AxisAngled::from_quaternion(q), a2 = AxisAngled::from_rotation_matrix(R);
    EXPECT_LE(ref::rotation_error(E, a1.to_rotation_matrix().matrix()), 8 * eps);
    EXPECT_LE(ref::rotation_error(E, a2.to_rotation_matrix().matrix()), 8 * eps);
    EXPECT_LE(ref::quat_error(e, a1.to_quaternion().coeffs_wxyz()), 8 * eps);
    EXPECT_LE(ref::quat_error(e, a2.to_quaternion().coeffs_wxyz()), 8 * eps);
    EXPECT_LE(ref::quat_error(e, UnitQuaterniond::from_rotation_vector(R.to_rotation_vector()).coeffs_wxyz()), 8 * eps);
    EXPECT_LE(ref::rotation_error(E, RotationMatrixd::from_rotation_vector(q.to_rotation_vector()).matrix()), 8 * eps);
  }
}

TEST(AxisAngle, FloatAndLongDouble) {
  const float ef = std::numeric_limits<float>::epsilon();
  const rotkit::AxisAnglef af(Eigen::Vector3f(0, 0.6f, 0.8f), 1.0f);
  EXPECT_LE(static_cast<float>(ref::rotation_error(ref::rodrigues(ref::Vec3(0, 0.6L, 0.8L), 1.0L),
                                                  af.to_rotation_matrix().matrix())), 4 * ef);
  EXPECT_NEAR(rotkit::AxisAnglef::from_quaternion(af.to_quaternion()).angle(), 1.0f, 4 * ef);
  EXPECT_NEAR(rotkit::AxisAnglef::from_rotation_vector(Eigen::Vector3f(1e-30f, 0, 0)).angle(), 1e-30f, 1e-30f * ef);
  const ld el = std::numeric_limits<ld>::epsilon();
  const rotkit::AxisAngleld al(ref::Vec3(0, 0.6L, 0.8L), 1.0L);
  EXPECT_LE(ref::rotation_error(ref::rodrigues(ref::Vec3(0, 0.6L, 0.8L), 1.0L), al.to_rotation_matrix().matrix()), 8 * el);
  EXPECT_NEAR(rotkit::AxisAngleld::from_rotation_matrix(al.to_rotation_matrix()).angle(), 1.0L, 8 * el);
  EXPECT_NEAR(rotkit::AxisAngleld::from_rotation_vector(ref::Vec3(0, 1e-4000L, 0)).angle(), 1e-4000L, 1e-4000L * el);
}

}  // namespace
