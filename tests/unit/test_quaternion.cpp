// Quaternion algebra and unit quaternions as rotations (CONVENTIONS §4).
// Expected values: exact small-integer arithmetic, or the long double Hamilton product and
// R(q) of reference.hpp; bounds are multiples of eps = 2^-52.
#include <gtest/gtest.h>

#include <rotkit/rotkit.hpp>

#include "reference.hpp"

namespace {

using ref::eps;
using ref::ld;
using rotkit::Quaterniond;
using rotkit::UnitQuaterniond;

Quaterniond quat(const ref::Vec4& q) {
  const Eigen::Vector4d d = q.cast<double>();
  return Quaterniond::from_wxyz(d[0], d[1], d[2], d[3]);
}
ref::Vec4 to_ld(const Quaterniond& q) { return q.coeffs_wxyz().cast<ld>(); }
ref::Vec4 to_ld(const UnitQuaterniond& q) { return q.coeffs_wxyz().cast<ld>(); }
UnitQuaterniond unit(const ref::Vec4& q) {
  const Eigen::Vector4d d = q.cast<double>();
  return UnitQuaterniond::from_wxyz(d[0], d[1], d[2], d[3]);
}

// ---------------------------------------------------------------------------------------
// Quaternion<T>: the algebra.

TEST(Quaternion, HamiltonRules) {
  const Quaterniond one = Quaterniond::real(1), i = Quaterniond::from_wxyz(0, 1, 0, 0),
                    j = Quaterniond::from_wxyz(0, 0, 1, 0), k = Quaterniond::from_wxyz(0, 0, 0, 1);
  // i² = j² = k² = ijk = −1 (exactly).
  EXPECT_EQ(i * i, -one);
  EXPECT_EQ(j * j, -one);
  EXPECT_EQ(k * k, -one);
  EXPECT_EQ(i * j * k, -one);
  // ij = k, jk = i, ki = j and the reversed products change sign.
  EXPECT_EQ(i * j, k);
  EXPECT_EQ(j * k, i);
  EXPECT_EQ(k * i, j);
  EXPECT_EQ(j * i, -k);
  EXPECT_EQ(k * j, -i);
  EXPECT_EQ(i * k, -j);
  EXPECT_EQ(one * i, i);
  EXPECT_EQ(k * one, k);
}

TEST(Quaternion, ConstructionAndAccess) {
  const Quaterniond a = Quaterniond::from_wxyz(1, 2, 3, 4);
  EXPECT_EQ(a.w(), 1);
  EXPECT_EQ(a.x(), 2);
  EXPECT_EQ(a.y(), 3);
  EXPECT_EQ(a.z(), 4);
  EXPECT_EQ(Quaterniond::from_xyzw(2, 3, 4, 1), a);  // scalar last
  EXPECT_EQ(a.coeffs_wxyz(), Eigen::Vector4d(1, 2, 3, 4));
  EXPECT_EQ(a.coeffs_xyzw(), Eigen::Vector4d(2, 3, 4, 1));
  EXPECT_EQ(a.vec(), Eigen::Vector3d(2, 3, 4));
  EXPECT_EQ(Quaterniond::from_scalar_vector(1, Eigen::Vector3d(2, 3, 4)), a);
  EXPECT_EQ(Quaterniond::pure(Eigen::Vector3d(2, 3, 4)), Quaterniond::from_wxyz(0, 2, 3, 4));
  EXPECT_EQ(Quaterniond::real(5), Quaterniond::from_wxyz(5, 0, 0, 0));
  EXPECT_EQ(Quaterniond(), Quaterniond::from_wxyz(0, 0, 0, 0));
  EXPECT_NE(a, Quaterniond::from_wxyz(1, 2, 3, 5));
  EXPECT_TRUE(a.is_finite());
  EXPECT_FALSE(Quaterniond::from_wxyz(1, 0, std::nan(""), 0).is_finite());
  EXPECT_EQ(Quaterniond::from_wxyz(1, 0.5, -2, 0).to_string(), "(w, x, y, z) = (1, 0.5, -2, 0)");
}

TEST(Quaternion, SumScalingConjugate) {
  const Quaterniond a = Quaterniond::from_wxyz(1, 2, 3, 4), b = Quaterniond::from_wxyz(-0.5, 0.25, 8, -1);
  EXPECT_EQ(a + b, Quaterniond::from_wxyz(0.5, 2.25, 11, 3));
  EXPECT_EQ(a - b, Quaterniond::from_wxyz(1.5, 1.75, -5, 5));
  EXPECT_EQ(-a, Quaterniond::from_wxyz(-1, -2, -3, -4));
  EXPECT_EQ(a * 2.0, Quaterniond::from_wxyz(2, 4, 6, 8));
  EXPECT_EQ(2.0 * a, a * 2.0);
  EXPECT_EQ(a / 4.0, Quaterniond::from_wxyz(0.25, 0.5, 0.75, 1));
  EXPECT_EQ(a.conjugate(), Quaterniond::from_wxyz(1, -2, -3, -4));
  // q q* = ‖q‖² (real), and (ab)* = b* a*.
  EXPECT_EQ(a * a.conjugate(), Quaterniond::real(30));
  EXPECT_EQ((a * b).conjugate(), b.conjugate() * a.conjugate());
  EXPECT_EQ(a.squared_norm(), 30);
  EXPECT_EQ(a.dot(b), -0.5 + 0.5 + 24 - 4);
}

TEST(Quaternion, ProductMatchesReference) {
  ref::Rng rng(401);
  for (int n = 0; n < 300; ++n) {
    const ref::Vec4 a(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3));
    const ref::Vec4 b(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3));
    const Quaterniond qa = quat(a), qb = quat(b);
    const ref::Vec4 e = ref::qmul(to_ld(qa), to_ld(qb));
    // Each component is a 4-term sum of products: error <= 2 eps ‖a‖‖b‖.
    EXPECT_LE((to_ld(qa * qb) - e).norm(), 2 * eps * a.norm() * b.norm());
    // Norm is multiplicative.
    EXPECT_LE(std::fabs((qa * qb).norm() - to_ld(qa).norm() * to_ld(qb).norm()), 4 * eps * a.norm() * b.norm());
    // Associative to rounding, not commutative.
    const Quaterniond qc = quat(b.reverse());
    EXPECT_LE((to_ld((qa * qb) * qc) - to_ld(qa * (qb * qc))).norm(), 8 * eps * a.norm() * b.norm() * b.norm());
  }
  const Quaterniond a = Quaterniond::from_wxyz(1, 2, 3, 4), b = Quaterniond::from_wxyz(4, 3, 2, 1);
  EXPECT_NE(a * b, b * a);
}

TEST(Quaternion, NormWithoutOverflowOrUnderflow) {
  EXPECT_EQ(Quaterniond::from_wxyz(3, 4, 12, 84).norm(), 85);
  EXPECT_NEAR(Quaterniond::from_wxyz(0, 3e200, 4e200, 0).norm(), 5e200, eps * 5e200);  // ‖q‖² would overflow
  EXPECT_NEAR(Quaterniond::from_wxyz(3e-200, 0, 0, 4e-200).norm(), 5e-200, 2 * eps * 5e-200);  // would underflow
  const double a = std::ldexp(3.0, -1070), b = std::ldexp(4.0, -1070);                       // subnormal
  EXPECT_EQ(Quaterniond::from_wxyz(a, b, 0, 0).norm(), std::ldexp(5.0, -1070));
  EXPECT_EQ(Quaterniond().norm(), 0);
}

TEST(Quaternion, Inverse) {
  ref::Rng rng(402);
  for (int n = 0; n < 200; ++n) {
    const ref::Vec4 a(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3));
    const Quaterniond q = quat(a);
    const Quaterniond p = q * q.inverse(), r = q.inverse() * q;
    EXPECT_LE((to_ld(p) - ref::Vec4(1, 0, 0, 0)).norm(), 4 * eps);
    EXPECT_LE((to_ld(r) - ref::Vec4(1, 0, 0, 0)).norm(), 4 * eps);
  }
  EXPECT_EQ(Quaterniond::from_wxyz(0, 0, 0, 2).inverse(), Quaterniond::from_wxyz(0, -0, -0, -0.5));
  // Huge and tiny quaternions invert without overflow or underflow of ‖q‖².
  const Quaterniond big = Quaterniond::from_wxyz(3e200, 4e200, 0, 0);
  EXPECT_TRUE(big.inverse().is_finite());
  EXPECT_NEAR(big.inverse().w() * 1e200, 0.12, 2 * eps);
  EXPECT_NEAR(big.inverse().x() * 1e200, -0.16, 2 * eps);
  const Quaterniond tiny = Quaterniond::from_wxyz(0, 0, 1e-200, 0);
  EXPECT_NEAR(tiny.inverse().y() * 1e-200, -1.0, 2 * eps);
}

// exp and log, against the closed forms in long double.
TEST(Quaternion, ExpLog) {
  ref::Rng rng(403);
  for (int n = 0; n < 200; ++n) {
    const double w = rng.uniform(-2, 2);
    const Eigen::Vector3d n3 = rng.unit_vector() * rng.uniform(0, 3);  // |v| < π: principal log
    const Quaterniond q = Quaterniond::from_scalar_vector(w, n3);
    // exp(w + v) = e^w (cos|v| + sin|v| v/|v|).
    const ld a = n3.cast<ld>().norm();
    const ref::Vec4 e_ref(std::exp(static_cast<ld>(w)) * std::cos(a),
                          std::exp(static_cast<ld>(w)) * std::sin(a) / a * n3[0],
                          std::exp(static_cast<ld>(w)) * std::sin(a) / a * n3[1],
                          std::exp(static_cast<ld>(w)) * std::sin(a) / a * n3[2]);
    EXPECT_LE((to_ld(q.exp()) - e_ref).norm(), 4 * eps * e_ref.norm());
    // log(exp(q)) = q for |v| < π.
    EXPECT_LE((to_ld(q.exp().log()) - to_ld(q)).norm(), 8 * eps * std::fmax(1.0, to_ld(q).norm()));
    // exp(log(p)) = p for any non-zero p.
    const ref::Vec4 pr(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3));
    const Quaterniond p = quat(pr);
    EXPECT_LE((to_ld(p.log().exp()) - to_ld(p)).norm(), 8 * eps * pr.norm());
    // log(p) = ln‖p‖ + atan2(|v|, w) v/|v|.
    const ld pv = to_ld(p).tail<3>().norm();
    const ld k = std::atan2(pv, to_ld(p)[0]) / pv;
    const ref::Vec4 l_ref(std::log(to_ld(p).norm()), k * to_ld(p)[1], k * to_ld(p)[2], k * to_ld(p)[3]);
    EXPECT_LE((to_ld(p.log()) - l_ref).norm(), 4 * eps * std::fmax(1.0L, l_ref.norm()));
  }
  EXPECT_EQ(Quaterniond().exp(), Quaterniond::real(1));
  EXPECT_EQ(Quaterniond::real(1).log(), Quaterniond());
  // exp(i π/2) = i; exp of a tiny pure quaternion keeps relative precision.
  const Quaterniond e = Quaterniond::pure(Eigen::Vector3d(ref::half_pi_d, 0, 0)).exp();
  EXPECT_NEAR(e.w(), 0.0, eps);
  EXPECT_EQ(e.x(), 1.0);
  const Quaterniond t = Quaterniond::pure(Eigen::Vector3d(0, 1e-300, 0)).exp();
  EXPECT_EQ(t.w(), 1.0);
  EXPECT_EQ(t.y(), 1e-300);
  EXPECT_EQ(Quaterniond::from_wxyz(1, 0, 1e-300, 0).log().y(), 1e-300);
  // log of a negative real: ln|w| + π i (the axis is ambiguous; x is used).
  const Quaterniond ln = Quaterniond::real(-2).log();
  EXPECT_NEAR(ln.w(), static_cast<double>(std::log(2.0L)), eps);
  EXPECT_EQ(ln.x(), ref::pi_d);
  EXPECT_EQ(ln.y(), 0.0);
  EXPECT_NEAR(Quaterniond::real(std::exp(1.0)).log().w(), 1.0, eps);
}

TEST(Quaternion, Power) {
  ref::Rng rng(404);
  for (int n = 0; n < 200; ++n) {
    const ref::Vec4 a(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2));
    const Quaterniond q = quat(a);
    const ld s = to_ld(q).squaredNorm();
    EXPECT_LE((to_ld(q.pow(2)) - to_ld(q * q)).norm(), 16 * eps * s);
    EXPECT_LE((to_ld(q.pow(3)) - to_ld(q * q * q)).norm(), 32 * eps * s * std::sqrt(s));
    EXPECT_LE((to_ld(q.pow(1)) - to_ld(q)).norm(), 8 * eps * std::sqrt(s));
    EXPECT_LE((to_ld(q.pow(0)) - ref::Vec4(1, 0, 0, 0)).norm(), eps);
    const Quaterniond h = q.pow(0.5);
    EXPECT_LE((to_ld(h * h) - to_ld(q)).norm(), 8 * eps * std::sqrt(s));
    EXPECT_LE((to_ld(q.pow(-1)) - to_ld(q.inverse())).norm(), 8 * eps / std::sqrt(s));
  }
  EXPECT_NEAR(Quaterniond::real(2).pow(3).w(), 8.0, 16 * eps);
}

// ---------------------------------------------------------------------------------------
// UnitQuaternion<T>: rotations.

TEST(UnitQuaternion, NamedFactoriesAndDefault) {
  EXPECT_EQ(UnitQuaterniond().coeffs_wxyz(), Eigen::Vector4d(1, 0, 0, 0));
  const UnitQuaterniond a = UnitQuaterniond::from_wxyz(0.5, -0.5, 0.5, 0.5);
  const UnitQuaterniond b = UnitQuaterniond::from_xyzw(-0.5, 0.5, 0.5, 0.5);
  EXPECT_EQ(a.coeffs_wxyz(), b.coeffs_wxyz());
  EXPECT_EQ(a.w(), 0.5);
  EXPECT_EQ(a.x(), -0.5);
  EXPECT_EQ(a.coeffs_xyzw(), Eigen::Vector4d(-0.5, 0.5, 0.5, 0.5));
  EXPECT_EQ(a.vec(), Eigen::Vector3d(-0.5, 0.5, 0.5));
  EXPECT_EQ(a.quaternion(), Quaterniond::from_wxyz(0.5, -0.5, 0.5, 0.5));
  // Accepted within the tolerance (128 eps), as given (no silent normalization).
  const UnitQuaterniond c = UnitQuaterniond::from_wxyz(1 + 64 * eps, 0, 0, 0);
  EXPECT_EQ(c.w(), 1 + 64 * eps);
  EXPECT_EQ(UnitQuaterniond::from_quaternion(Quaterniond::from_wxyz(0, 0, 1, 0)).y(), 1);
  EXPECT_EQ(rotkit::unit_norm_tolerance<double>(), 128 * eps);
}

TEST(UnitQuaternion, AxisQuaternions) {
  ref::Rng rng(405);
  for (int n = 0; n < 100; ++n) {
    const double t = rng.uniform(-7, 7);
    const UnitQuaterniond q[3] = {UnitQuaterniond::Rx(t), UnitQuaterniond::Ry(t), UnitQuaterniond::Rz(t)};
    for (int a = 0; a < 3; ++a) {
      EXPECT_LE((to_ld(q[a]) - ref::axis_quat(a, t)).cwiseAbs().maxCoeff(), eps / 2);
      EXPECT_LE(ref::rotation_error(ref::axis_matrix(a, t), q[a].to_rotation_matrix().matrix()), 2 * eps);
    }
  }
}

TEST(UnitQuaternion, RotateVectorMatchesMatrix) {
  ref::Rng rng(406);
  for (int n = 0; n < 300; ++n) {
    const ref::Vec4 e = rng.quat();
    const UnitQuaterniond q = unit(e);
    const Eigen::Vector3d v(rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10));
    const ref::Vec3 expected = ref::quat_matrix(e) * v.cast<ld>();  // v' = q v q*
    EXPECT_LE((q.rotate(v).cast<ld>() - expected).norm(), 6 * eps * v.norm());
    EXPECT_EQ(q * v, q.rotate(v));
    // Norm preservation.
    EXPECT_LE(std::fabs(q.rotate(v).norm() - v.norm()), 6 * eps * v.norm());
    // Same as its matrix.
    EXPECT_LE((q.to_rotation_matrix() * v - q.rotate(v)).norm(), 8 * eps * v.norm());
  }
}

TEST(UnitQuaternion, ToAndFromMatrix) {
  ref::Rng rng(407);
  for (int n = 0; n < 300; ++n) {
    const ref::Vec4 e = rng.quat();
    const UnitQuaterniond q = unit(e);
    const rotkit::RotationMatrixd R = q.to_rotation_matrix();
    EXPECT_LE(ref::rotation_error(ref::quat_matrix(e), R.matrix()), 4 * eps);
    EXPECT_LE(ref::orthonormality_defect(R.matrix()), 8 * eps);
    EXPECT_NO_THROW(rotkit::RotationMatrixd{R.matrix()});
    // Back: canonical quaternion of the same rotation.
    const UnitQuaterniond p = UnitQuaterniond::from_rotation_matrix(R);
    EXPECT_LE(ref::quat_error(e, p.coeffs_wxyz()), 6 * eps);
    EXPECT_GE(p.w(), 0.0);
    EXPECT_LE(std::fabs(to_ld(p).norm() - 1), 2 * eps);
  }
}

// Shepperd's method near and at θ = π: the quaternion's error stays at rounding level.
TEST(UnitQuaternion, FromMatrixAccurateNearPi) {
  ref::Rng rng(408);
  for (int n = 0; n < 40; ++n) {
    const Eigen::Vector3d axis = rng.unit_vector();
    for (int k = 0; k <= 16; ++k) {
      const ld theta = ref::pi - (k == 0 ? 0.0L : std::pow(10.0L, -k));
      const ref::Mat3 E = ref::rodrigues(axis.cast<ld>(), theta);
      const ref::Vec4 qe(std::cos(theta / 2), std::sin(theta / 2) * axis[0], std::sin(theta / 2) * axis[1],
                         std::sin(theta / 2) * axis[2]);
      const auto R = rotkit::RotationMatrixd(E.cast<double>());
      const UnitQuaterniond q = UnitQuaterniond::from_rotation_matrix(R);
      EXPECT_LE(ref::quat_error(qe / qe.norm(), q.coeffs_wxyz()), 6 * eps) << "π − 1e-" << k;
      // Round trip through the matrix.
      EXPECT_LE(ref::rotation_error(E, q.to_rotation_matrix().matrix()), 6 * eps);
    }
  }
  // A half turn about x, y, z and about (1, 1, 0)/√2, given exactly.
  const Eigen::Matrix3d X = Eigen::Vector3d(1, -1, -1).asDiagonal();
  EXPECT_EQ(UnitQuaterniond::from_rotation_matrix(rotkit::RotationMatrixd(X)).coeffs_wxyz(), Eigen::Vector4d(0, 1, 0, 0));
  const Eigen::Matrix3d Z = Eigen::Vector3d(-1, -1, 1).asDiagonal();
  EXPECT_EQ(UnitQuaterniond::from_rotation_matrix(rotkit::RotationMatrixd(Z)).coeffs_wxyz(), Eigen::Vector4d(0, 0, 0, 1));
  Eigen::Matrix3d D;
  D << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  const UnitQuaterniond d = UnitQuaterniond::from_rotation_matrix(rotkit::RotationMatrixd(D));
  EXPECT_EQ(d.w(), 0.0);
  EXPECT_NEAR(d.x(), std::sqrt(0.5), eps / 2);
  EXPECT_NEAR(d.y(), std::sqrt(0.5), eps / 2);
  D << 0, -1, 0, -1, 0, 0, 0, 0, -1;  // about (1, −1, 0)/√2: canonical sign has x > 0
  const UnitQuaterniond d2 = UnitQuaterniond::from_rotation_matrix(rotkit::RotationMatrixd(D));
  EXPECT_NEAR(d2.x(), std::sqrt(0.5), eps / 2);
  EXPECT_NEAR(d2.y(), -std::sqrt(0.5), eps / 2);
}

// CONVENTIONS §4: w >= 0, and where w = 0 the first non-zero of (x, y, z) is positive.
TEST(UnitQuaternion, CanonicalForm) {
  EXPECT_EQ(UnitQuaterniond::from_wxyz(-0.6, 0, 0.8, 0).canonical().coeffs_wxyz(), Eigen::Vector4d(0.6, 0, -0.8, 0));
  EXPECT_EQ(UnitQuaterniond::from_wxyz(0.6, 0, -0.8, 0).canonical().coeffs_wxyz(), Eigen::Vector4d(0.6, 0, -0.8, 0));
  EXPECT_EQ(UnitQuaterniond::from_wxyz(0, -0.6, 0.8, 0).canonical().coeffs_wxyz(), Eigen::Vector4d(0, 0.6, -0.8, 0));
  EXPECT_EQ(UnitQuaterniond::from_wxyz(0, 0, -0.6, 0.8).canonical().coeffs_wxyz(), Eigen::Vector4d(0, 0, 0.6, -0.8));
  EXPECT_EQ(UnitQuaterniond::from_wxyz(0, 0, 0, -1).canonical().coeffs_wxyz(), Eigen::Vector4d(0, 0, 0, 1));
  EXPECT_EQ(UnitQuaterniond::from_wxyz(-1, 0, 0, 0).canonical().coeffs_wxyz(), Eigen::Vector4d(1, 0, 0, 0));
  // The canonical representative is the same rotation.
  const UnitQuaterniond q = UnitQuaterniond::from_wxyz(-0.5, 0.5, -0.5, 0.5);
  EXPECT_EQ(q.canonical().to_rotation_matrix().matrix(), q.to_rotation_matrix().matrix());
  EXPECT_EQ(q.angle_to(q.canonical()), 0.0);
}

TEST(UnitQuaternion, Normalization) {
  EXPECT_EQ(UnitQuaterniond::normalized(Quaterniond::from_wxyz(2, 0, 0, 0)).coeffs_wxyz(), Eigen::Vector4d(1, 0, 0, 0));
  EXPECT_EQ(UnitQuaterniond::from_wxyz_normalized(0, 3, 0, 4).coeffs_wxyz(), Eigen::Vector4d(0, 0.6, 0, 0.8));
  EXPECT_EQ(UnitQuaterniond::from_xyzw_normalized(3, 0, 4, 0).coeffs_wxyz(), Eigen::Vector4d(0, 0.6, 0, 0.8));
  // Huge, tiny and subnormal norms normalize exactly (power-of-two rescaling).
  EXPECT_EQ(UnitQuaterniond::from_wxyz_normalized(0, 3e300, 0, 4e300).coeffs_wxyz(), Eigen::Vector4d(0, 0.6, 0, 0.8));
  const UnitQuaterniond t = UnitQuaterniond::from_wxyz_normalized(0, 3e-300, 0, 4e-300);
  EXPECT_NEAR(t.x(), 0.6, eps);
  EXPECT_NEAR(t.z(), 0.8, eps);
  const UnitQuaterniond s = UnitQuaterniond::from_wxyz_normalized(std::ldexp(3.0, -1070), 0, std::ldexp(4.0, -1070), 0);
  EXPECT_EQ(s.coeffs_wxyz(), Eigen::Vector4d(0.6, 0, 0.8, 0));
  ref::Rng rng(409);
  for (int n = 0; n < 100; ++n) {
    const ref::Vec4 v(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-5, 5));
    const UnitQuaterniond u = UnitQuaterniond::normalized(quat(v));
    EXPECT_LE(std::fabs(to_ld(u).norm() - 1), eps);
    EXPECT_LE((to_ld(u) - to_ld(quat(v)) / to_ld(quat(v)).norm()).norm(), 2 * eps);
  }
}

// R(q1 ⊗ q2) = R(q1) R(q2) (CONVENTIONS §4); composition and inverse.
TEST(UnitQuaternion, CompositionMatchesMatrices) {
  ref::Rng rng(410);
  for (int n = 0; n < 300; ++n) {
    const ref::Vec4 a = rng.quat(), b = rng.quat();
    const UnitQuaterniond qa = unit(a), qb = unit(b);
    const UnitQuaterniond qab = qa * qb;
    EXPECT_LE(ref::rotation_error(ref::Mat3(ref::quat_matrix(a) * ref::quat_matrix(b)),
                                  qab.to_rotation_matrix().matrix()), 6 * eps);
    EXPECT_LE(ref::quat_error(ref::qmul(a, b), qab.coeffs_wxyz()), 4 * eps);
    UnitQuaterniond c = qa;
    c *= qb;
    EXPECT_EQ(c.coeffs_wxyz(), qab.coeffs_wxyz());
    // Inverse = conjugate.
    EXPECT_EQ(qa.inverse().coeffs_wxyz(), Eigen::Vector4d(qa.w(), -qa.x(), -qa.y(), -qa.z()));
    EXPECT_EQ(qa.conjugate().coeffs_wxyz(), qa.inverse().coeffs_wxyz());
    EXPECT_LE((qa * qa.inverse()).angle(), 4 * eps);
  }
}

// A long chain keeps ‖q‖ within the invariant (the product renormalizes when needed).
TEST(UnitQuaternion, LongChainStaysUnit) {
  ref::Rng rng(411);
  UnitQuaterniond q;
  ref::Vec4 e(1, 0, 0, 0);
  for (int n = 0; n < 20000; ++n) {
    const ref::Vec4 a = rng.quat();
    const UnitQuaterniond qa = unit(a);
    q = q * qa;
    e = ref::qmul(e, to_ld(qa));
  }
  EXPECT_LE(std::fabs(to_ld(q).norm() - 1), 12 * eps);
  EXPECT_LE(static_cast<double>(ref::quat_error(e / e.norm(), q.coeffs_wxyz())), 1e-12);
}

TEST(UnitQuaternion, AngleAndDistance) {
  ref::Rng rng(412);
  for (int n = 0; n < 200; ++n) {
    const ref::Vec4 a = rng.quat(), b = rng.quat();
    const UnitQuaterniond qa = unit(a), qb = unit(b);
    const ld expected = ref::rotation_error(ref::quat_matrix(a), ref::quat_matrix(b));
    EXPECT_LE(std::fabs(qa.angle_to(qb) - expected), 6 * eps);
    EXPECT_LE(std::fabs(qa.angle() - ref::rotation_angle(ref::quat_matrix(a))), 4 * eps);
    // q and −q are the same rotation.
    const UnitQuaterniond na = UnitQuaterniond::from_wxyz(-qa.w(), -qa.x(), -qa.y(), -qa.z());
    EXPECT_LE(qa.angle_to(na), 2 * eps);
    EXPECT_EQ(na.to_rotation_matrix().matrix(), qa.to_rotation_matrix().matrix());
    EXPECT_TRUE(qa.is_approx(na));
  }
  EXPECT_NEAR(UnitQuaterniond::Rz(1e-200).angle(), 1e-200, 1e-200 * eps);
  EXPECT_TRUE(UnitQuaterniond().is_approx(UnitQuaterniond::Rx(500 * eps)));
  EXPECT_FALSE(UnitQuaterniond().is_approx(UnitQuaterniond::Rx(2000 * eps)));
  EXPECT_TRUE(UnitQuaterniond().is_approx(UnitQuaterniond::Rx(1e-6), 2e-6));
}

TEST(UnitQuaternion, PowScalesTheAngle) {
  ref::Rng rng(413);
  for (int n = 0; n < 100; ++n) {
    const Eigen::Vector3d axis = rng.unit_vector();
    const double t = rng.uniform(0, 3);
    const UnitQuaterniond q = UnitQuaterniond::from_axis_angle(axis, t);
    for (double s : {0.0, 0.25, 0.5, 1.0, -1.0, 2.0}) {
      const ld a = static_cast<ld>(s) * t;
      const ref::Vec4 e(std::cos(a / 2), std::sin(a / 2) * axis[0], std::sin(a / 2) * axis[1], std::sin(a / 2) * axis[2]);
      // The angle s t is known to (1 + |s|)-ish ulp of t.
      EXPECT_LE(ref::quat_error(e, q.pow(s).coeffs_wxyz()), (4 + 3 * std::fabs(s)) * eps) << s;
    }
    const UnitQuaterniond h = q.pow(0.5);
    EXPECT_LE((h * h).angle_to(q), 6 * eps);
  }
}

// ---------------------------------------------------------------------------------------
// slerp: q0 ⊗ (q0* ⊗ q1)^t along the shorter arc.

ref::Vec4 axis_angle_quat(const Eigen::Vector3d& n, ld a) {
  return ref::Vec4(std::cos(a / 2), std::sin(a / 2) * n[0], std::sin(a / 2) * n[1], std::sin(a / 2) * n[2]);
}

TEST(UnitQuaternion, SlerpEndpointsAndMidpoints) {
  ref::Rng rng(414);
  for (int n = 0; n < 200; ++n) {
    const ref::Vec4 a = rng.quat(), b = rng.quat();
    const UnitQuaterniond q0 = unit(a), q1 = unit(b);
    EXPECT_LE(UnitQuaterniond::slerp(q0, q1, 0).angle_to(q0), 4 * eps);
    EXPECT_LE(UnitQuaterniond::slerp(q0, q1, 1).angle_to(q1), 6 * eps);
    // Against the long double definition: the relative rotation d = q0* q1 (shorter arc),
    // scaled in angle by t.
    ref::Vec4 d = ref::qmul(ref::qconj(to_ld(q0)), to_ld(q1));
    if (d[0] < 0) d = -d;
    const ld ang = 2 * std::atan2(d.tail<3>().norm(), d[0]);
    const Eigen::Vector3d axis = (d.tail<3>() / d.tail<3>().norm()).cast<double>();
    for (double t : {0.25, 0.5, 0.75, 1.5, -0.5}) {
      const ref::Vec4 e = ref::qmul(to_ld(q0), axis_angle_quat(axis, t * ang));
      EXPECT_LE(ref::quat_error(e, UnitQuaterniond::slerp(q0, q1, t).coeffs_wxyz()), 8 * eps) << t;
    }
  }
}

// Tiny angles: no 0/0, and the interpolated angle keeps *relative* precision. q0 is a basis
// quaternion (1, i, j or k) so that q0 ⊗ p is exact and the relative error is measurable.
TEST(UnitQuaternion, SlerpTinyAngles) {
  ref::Rng rng(415);
  const Eigen::Vector4d basis[4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
  for (int k = 1; k <= 300; k += 11) {
    const double delta = std::pow(10.0, -k);
    const Eigen::Vector3d axis = rng.unit_vector();
    const Eigen::Vector4d& b = basis[k % 4];
    const UnitQuaterniond q0 = UnitQuaterniond::from_wxyz(b[0], b[1], b[2], b[3]);
    const UnitQuaterniond q1 = q0 * UnitQuaterniond::from_rotation_vector(axis * delta);
    for (double t : {0.0, 0.3, 0.5, 1.0}) {
      const UnitQuaterniond s = UnitQuaterniond::slerp(q0, q1, t);
      // The rotation from q0 to s, in long double: angle t δ about axis.
      const ref::Vec4 d = ref::qmul(ref::qconj(to_ld(q0)), to_ld(s));
      const ref::Vec4 dc = d[0] < 0 ? ref::Vec4(-d) : d;
      const ld vn = dc.tail<3>().norm();
      const ref::Vec3 r = vn == 0 ? ref::Vec3(0, 0, 0) : ref::Vec3(dc.tail<3>() * (2 * std::atan2(vn, dc[0]) / vn));
      const ref::Vec3 expected = axis.cast<ld>() * (static_cast<ld>(t) * delta);
      if (t == 0) {
        EXPECT_EQ(r.norm(), 0) << delta;
      } else {
        EXPECT_LE((r - expected).norm(), 4 * eps * expected.norm()) << "δ = " << delta << ", t = " << t;
      }
    }
  }
  // Identical inputs: exactly q0 at every t.
  const UnitQuaterniond q = UnitQuaterniond::from_wxyz_normalized(0.1, -0.7, 0.3, 0.2);
  for (double t : {0.0, 0.5, 1.0, 2.0}) EXPECT_LE(UnitQuaterniond::slerp(q, q, t).angle_to(q), 2 * eps);
}

// q1 ≈ −q0 is (nearly) the same rotation: slerp must take the short way, not turn through 2π.
TEST(UnitQuaternion, SlerpNearlyAntipodal) {
  ref::Rng rng(416);
  for (int n = 0; n < 50; ++n) {
    const ref::Vec4 a = rng.quat();
    const UnitQuaterniond q0 = unit(a);
    const Eigen::Vector3d axis = rng.unit_vector();
    for (double delta : {0.0, 1e-15, 1e-9, 1e-3, 0.5}) {
      const UnitQuaterniond p = q0 * UnitQuaterniond::from_rotation_vector(axis * delta);
      const UnitQuaterniond q1 = UnitQuaterniond::from_wxyz(-p.w(), -p.x(), -p.y(), -p.z());
      for (double t : {0.0, 0.5, 1.0}) {
        const UnitQuaterniond s = UnitQuaterniond::slerp(q0, q1, t);
        const ref::Vec4 e = ref::qmul(to_ld(q0), axis_angle_quat(axis, t * delta));
        EXPECT_LE(ref::quat_error(e, s.coeffs_wxyz()), 8 * eps) << delta << " " << t;
        EXPECT_LE(std::fabs(to_ld(s).norm() - 1), 2 * eps);
      }
    }
  }
}

}  // namespace
