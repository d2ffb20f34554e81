// Property-based tests (rapidcheck): the group laws of rotations and the agreement between
// representations, for generated inputs. ctest runs them with a fixed seed
// (RC_PARAMS in tests/CMakeLists.txt); a failure prints the shrunk counter-example.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <rotkit/rotkit.hpp>

#include "reference.hpp"

namespace {

using ref::eps;
using ref::ld;
using rotkit::RotationMatrixd;
using rotkit::UnitQuaterniond;
using V3 = Eigen::Vector3d;

// An angle in [−π, π] on a fine grid (2^30 steps per half turn).
rc::Gen<double> gen_angle() {
  return rc::gen::map(rc::gen::inRange<std::int64_t>(-(std::int64_t{1} << 30), (std::int64_t{1} << 30) + 1),
                      [](std::int64_t k) { return static_cast<double>(k) * (ref::pi_d / 0x1p30); });
}

// A unit quaternion from four grid coordinates (not all near zero), normalized by rotkit's
// explicit repair.
rc::Gen<UnitQuaterniond> gen_quat() {
  return rc::gen::map(rc::gen::suchThat(rc::gen::container<std::vector<int>>(4, rc::gen::inRange(-1000, 1001)),
                                        [](const std::vector<int>& v) {
                                          return std::abs(v[0]) + std::abs(v[1]) + std::abs(v[2]) + std::abs(v[3]) > 10;
                                        }),
                      [](const std::vector<int>& v) { return UnitQuaterniond::from_wxyz_normalized(v[0], v[1], v[2], v[3]); });
}

// A rotation matrix from three generated axis angles (ZYX), through rotkit's closed form.
rc::Gen<RotationMatrixd> gen_rotation() {
  return rc::gen::map(rc::gen::tuple(gen_angle(), gen_angle(), gen_angle()), [](const std::tuple<double, double, double>& t) {
    return rotkit::euler_to_rotation_matrix(rotkit::EulerSequence("ZYX"), V3(std::get<0>(t), std::get<1>(t), std::get<2>(t)));
  });
}

rc::Gen<V3> gen_vector() {
  return rc::gen::map(rc::gen::container<std::vector<int>>(3, rc::gen::inRange(-100000, 100001)), [](const std::vector<int>& v) -> V3 {
    return V3(v[0], v[1], v[2]) / 1000.0;
  });
}

ref::Mat3 ld_of(const RotationMatrixd& R) { return R.matrix().cast<ld>(); }

UnitQuaterniond negated(const UnitQuaterniond& q) { return UnitQuaterniond::from_wxyz(-q.w(), -q.x(), -q.y(), -q.z()); }

RC_GTEST_PROP(Properties, CompositionIsAssociative, ()) {
  const auto A = *gen_rotation(), B = *gen_rotation(), C = *gen_rotation();
  RC_ASSERT(ref::rotation_error(ld_of((A * B) * C), ((A * (B * C)).matrix())) <= 8 * eps);
  const auto p = *gen_quat(), q = *gen_quat(), r = *gen_quat();
  RC_ASSERT(ref::quat_error(((p * q) * r).coeffs_wxyz().cast<ld>(), (p * (q * r)).coeffs_wxyz()) <= 8 * eps);
}

RC_GTEST_PROP(Properties, Inverse, ()) {
  const auto A = *gen_rotation(), B = *gen_rotation();
  RC_ASSERT((A * A.inverse()).angle() <= 4 * eps);
  RC_ASSERT((A.inverse() * A).angle() <= 4 * eps);
  RC_ASSERT((A * B).inverse().angle_to(B.inverse() * A.inverse()) <= 4 * eps);
  RC_ASSERT(A.inverse().matrix() == A.matrix().transpose());
  const auto q = *gen_quat(), p = *gen_quat();
  RC_ASSERT((q * q.inverse()).angle() <= 4 * eps);
  RC_ASSERT((q * p).inverse().angle_to(p.inverse() * q.inverse()) <= 4 * eps);
  // The inverse undoes the rotation of a vector.
  const V3 v = *gen_vector();
  RC_ASSERT((A.inverse() * (A * v) - v).norm() <= 8 * eps * std::fmax(1.0, v.norm()));
  RC_ASSERT((q.inverse() * (q * v) - v).norm() <= 8 * eps * std::fmax(1.0, v.norm()));
}

// q and −q are the same rotation (CONVENTIONS §4).
RC_GTEST_PROP(Properties, QAndMinusQAreEquivalent, ()) {
  const auto q = *gen_quat();
  const auto n = negated(q);
  RC_ASSERT(q.to_rotation_matrix().matrix() == n.to_rotation_matrix().matrix());
  RC_ASSERT(q.angle_to(n) <= 2 * eps);
  RC_ASSERT(q.canonical().coeffs_wxyz() == n.canonical().coeffs_wxyz());
  const V3 v = *gen_vector();
  RC_ASSERT((q * v - n * v).norm() <= 2 * eps * std::fmax(1.0, v.norm()));
  const auto& all = ref::all_sequences();
  const std::string s = all[static_cast<size_t>(*rc::gen::inRange(0, 24))];
  const rotkit::EulerSequence seq(s);
  const auto a = rotkit::euler_from_quaternion(q, seq), b = rotkit::euler_from_quaternion(n, seq);
  RC_ASSERT(ref::rotation_error(ref::euler_matrix(s, a.angles), ref::euler_matrix(s, b.angles)) <= 8 * eps);
  RC_ASSERT(rotkit::AxisAngled::from_quaternion(q).angle() == rotkit::AxisAngled::from_quaternion(n).angle());
}

// R(q1 ⊗ q2) = R(q1) R(q2) (CONVENTIONS §4).
RC_GTEST_PROP(Properties, QuaternionProductIsMatrixProduct, ()) {
  const auto q1 = *gen_quat(), q2 = *gen_quat();
  const RotationMatrixd lhs = (q1 * q2).to_rotation_matrix();
  const RotationMatrixd rhs = q1.to_rotation_matrix() * q2.to_rotation_matrix();
  RC_ASSERT(ref::rotation_error(ld_of(lhs), rhs.matrix()) <= 8 * eps);
  // And back: the quaternion of a product of matrices is the product of the quaternions.
  RC_ASSERT(UnitQuaterniond::from_rotation_matrix(rhs).angle_to(q1 * q2) <= 8 * eps);
}

RC_GTEST_PROP(Properties, RotationsPreserveNormsAndAngles, ()) {
  const auto R = *gen_rotation();
  const auto q = *gen_quat();
  const V3 u = *gen_vector(), v = *gen_vector();
  const ld nu = u.cast<ld>().norm();
  RC_ASSERT(std::fabs((R * u).cast<ld>().norm() - nu) <= 4 * eps * nu);
  RC_ASSERT(std::fabs((q * u).cast<ld>().norm() - nu) <= 6 * eps * nu);
  // Dot products (hence angles) are preserved too.
  const ld scale = nu * v.cast<ld>().norm();
  RC_ASSERT(std::fabs((R * u).cast<ld>().dot((R * v).cast<ld>()) - u.cast<ld>().dot(v.cast<ld>())) <= 8 * eps * scale);
  RC_ASSERT(std::fabs((q * u).cast<ld>().dot((q * v).cast<ld>()) - u.cast<ld>().dot(v.cast<ld>())) <= 12 * eps * scale);
}

// Random sequence and angles: angles → matrix / quaternion → angles gives the same rotation,
// in the canonical ranges.
RC_GTEST_PROP(Properties, EulerRoundTrip, ()) {
  const std::string s = ref::all_sequences()[static_cast<size_t>(*rc::gen::inRange(0, 24))];
  const rotkit::EulerSequence seq(s);
  const V3 a(*gen_angle(), *gen_angle(), *gen_angle());
  const auto policy = *rc::gen::element(rotkit::GimbalLockPolicy::zero_first, rotkit::GimbalLockPolicy::zero_third);
  const ref::Mat3 E = ref::euler_matrix(s, a);
  for (const auto& sol : {rotkit::euler_from_rotation_matrix(rotkit::euler_to_rotation_matrix(seq, a), seq, policy),
                          rotkit::euler_from_quaternion(rotkit::euler_to_quaternion(seq, a), seq, policy)}) {
    RC_ASSERT(ref::rotation_error(E, ref::euler_matrix(s, sol.angles)) <= 8 * eps);
    RC_ASSERT(ref::rotation_error(E, ref::euler_matrix(s, sol.alternate)) <= 8 * eps);
    for (int k : {0, 2}) RC_ASSERT(sol.angles[k] > -ref::pi_d && sol.angles[k] <= ref::pi_d);
    if (seq.is_proper_euler()) {
      RC_ASSERT(sol.angles[1] >= 0.0 && sol.angles[1] <= ref::pi_d);
    } else {
      RC_ASSERT(std::fabs(sol.angles[1]) <= ref::half_pi_d);
    }
    // Extraction is idempotent: the extracted angles extract to themselves (unless at the
    // lock, where only the combination is defined).
    if (!sol.gimbal_lock && rotkit::euler_lock_distance(seq, sol.angles) > 1e-3) {
      const auto again = rotkit::euler_from_rotation_matrix(rotkit::euler_to_rotation_matrix(seq, sol.angles), seq, policy);
      for (int k = 0; k < 3; ++k) RC_ASSERT(ref::angle_diff(again.angles[k], sol.angles[k]) <= 4096 * eps);
    }
  }
}

// exp/log: the rotation vector of the rotation of r is r (for |r| < π), both ways.
RC_GTEST_PROP(Properties, RotationVectorRoundTrip, ()) {
  const V3 v = *gen_vector();
  const double n = v.norm();
  RC_PRE(n > 0.0);
  const V3 r = v * (*rc::gen::inRange(0, 3000) / 1000.0 / n);  // |r| < 3
  RC_ASSERT((RotationMatrixd::from_rotation_vector(r).to_rotation_vector() - r).norm() <= 16 * eps);
  RC_ASSERT((UnitQuaterniond::from_rotation_vector(r).to_rotation_vector() - r).norm() <= 8 * eps);
  const auto q = *gen_quat();
  RC_ASSERT(UnitQuaterniond::from_rotation_vector(q.to_rotation_vector()).angle_to(q) <= 8 * eps);
}

// nearest is a projection: idempotent on rotations, and what it returns is a rotation.
RC_GTEST_PROP(Properties, NearestIsAProjection, ()) {
  const auto R = *gen_rotation();
  RC_ASSERT(RotationMatrixd::nearest(R.matrix()).angle_to(R) <= 8 * eps);
  Eigen::Matrix3d M = R.matrix();
  for (int i = 0; i < 9; ++i) M(i) += *rc::gen::inRange(-1000, 1001) * 1e-7;
  const RotationMatrixd P = RotationMatrixd::nearest(M);
  RC_ASSERT(RotationMatrixd::is_valid(P.matrix()));
  RC_ASSERT(RotationMatrixd::nearest(P.matrix()).angle_to(P) <= 8 * eps);
}

}  // namespace
