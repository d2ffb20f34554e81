// Modified Rodrigues parameters and Gibbs vectors (rodrigues.hpp, CONVENTIONS §5): closed forms
// p = n tan(θ/4), g = n tan(θ/2); the shadow set and ‖p‖ <= 1 on output; any p accepted on
// input; Gibbs refused at 180° with the distance in the message; and scipy 1.10's as_mrp /
// from_mrp (reference values from scipy/make_reference.py).
#include <gtest/gtest.h>

#include <rotkit/rodrigues.hpp>
#include <rotkit/rotkit.hpp>

#include "reference.hpp"
#include "unit/scipy/reference_alignment_mrp.hpp"

namespace {

using ref::eps;
using ref::ld;
using rotkit::UnitQuaterniond;
using V3 = Eigen::Vector3d;

ref::Vec4 half_angle(const V3& axis, ld theta) {
  const ref::Vec3 n = axis.cast<ld>().normalized();
  return ref::Vec4(std::cos(theta / 2), std::sin(theta / 2) * n[0], std::sin(theta / 2) * n[1], std::sin(theta / 2) * n[2]);
}

// §5: p = n tan(θ/4) for θ in [0, π], and the rotation of p is the one by θ about n.
TEST(Mrp, ClosedForm) {
  ref::Rng rng(1201);
  for (int k = 0; k < 500; ++k) {
    const V3 n = rng.unit_vector();
    const double theta = rng.uniform(0, ref::pi_d);
    const auto q = UnitQuaterniond::from_axis_angle(n, theta);
    const V3 p = rotkit::mrp_from_quaternion(q);
    const ref::Vec3 expect = n.cast<ld>() * std::tan(static_cast<ld>(theta) / 4);
    EXPECT_LE((p.cast<ld>() - expect).norm(), 4 * eps) << k;
    EXPECT_LE(p.norm(), 1.0);
    EXPECT_LE(ref::quat_error(half_angle(n, theta), rotkit::mrp_to_quaternion(p).coeffs_wxyz()), 8 * eps) << k;
    // The same from the matrix, and from −q (the other sign of the same rotation).
    EXPECT_LE((rotkit::mrp_from_rotation_matrix(q.to_rotation_matrix()) - p).norm(), 8 * eps);
    const auto mq = UnitQuaterniond::make_unchecked(-q.quaternion());
    EXPECT_LE((rotkit::mrp_from_quaternion(mq) - p).norm(), 4 * eps);
  }
  EXPECT_EQ(rotkit::mrp_from_quaternion(UnitQuaterniond()), V3::Zero());
  // θ = π about z: |p| = 1 exactly, p = (0, 0, 1) (canonical quaternion (0, 0, 0, 1)).
  EXPECT_EQ(rotkit::mrp_from_quaternion(UnitQuaterniond::from_wxyz(0, 0, 0, 1)), V3(0, 0, 1));
}

// The shadow −p/‖p‖² is the same rotation; any finite p is accepted, ‖p‖ > 1 and huge included.
TEST(Mrp, ShadowSetAndAnyInput) {
  ref::Rng rng(1202);
  for (int k = 0; k < 500; ++k) {
    const V3 p = rng.unit_vector() * std::pow(10.0, rng.uniform(-3, 3));
    const V3 s = rotkit::mrp_shadow(p);
    EXPECT_LE((s * p.squaredNorm() + p).norm(), 4 * eps * p.norm());
    const auto q = rotkit::mrp_to_quaternion(p), qs = rotkit::mrp_to_quaternion(s);
    EXPECT_LE(q.angle_to(qs), 8 * eps) << k;
    // Output is the one of norm <= 1.
    const V3 out = rotkit::mrp_from_quaternion(q);
    EXPECT_LE(out.norm(), 1 + 2 * eps);
    EXPECT_LE((out - (p.norm() <= 1 ? p : s)).norm(), 16 * eps * (1 + out.norm())) << k;
    // θ = 4 atan‖p‖ about p/‖p‖ (a rotation by θ − 2π beyond ‖p‖ = 1).
    const ld theta = 4 * std::atan(static_cast<ld>(p.norm()));
    EXPECT_LE(ref::quat_error(half_angle(p, theta), q.coeffs_wxyz()), 8 * eps) << k;
  }
  // Huge and subnormal p.
  EXPECT_LE(rotkit::mrp_to_quaternion(V3(1e300, 0, 0)).angle(), 1e-299);
  EXPECT_LE(std::fabs(rotkit::mrp_to_quaternion(V3(0, 1e-310, 0)).angle() - 4e-310), 1e-323);
  EXPECT_EQ(rotkit::mrp_to_quaternion(V3(1.7e308, 1.7e308, 0)).coeffs_wxyz(), Eigen::Vector4d(1, 0, 0, 0));
}

TEST(Mrp, Errors) {
  auto msg = ref::thrown_message<rotkit::non_finite_input>([] { rotkit::mrp_to_quaternion(V3(0, NAN, 0)); });
  EXPECT_TRUE(ref::contains(msg, "rotkit::mrp_to_quaternion: the MRP has a NaN or Inf component"));
  msg = ref::thrown_message<rotkit::invalid_input>([] { rotkit::mrp_shadow(V3(0, 0, 0)); });
  EXPECT_TRUE(ref::contains(msg, "rotkit::mrp_shadow: the MRP is zero"));
}

TEST(Mrp, MatchesScipy110) {
  ld worst = 0;
  for (const auto& c : scipy_ref::as_mrp_cases) {
    const auto q = UnitQuaterniond::from_xyzw_normalized(c.q_xyzw[0], c.q_xyzw[1], c.q_xyzw[2], c.q_xyzw[3]);
    const V3 p = rotkit::mrp_from_quaternion(q);
    const ld d = (p.cast<ld>() - V3(c.p[0], c.p[1], c.p[2]).cast<ld>()).norm();
    EXPECT_LE(d, 4 * eps) << p.transpose();
    worst = std::max(worst, d);
  }
  ld worst_from = 0;
  for (const auto& c : scipy_ref::from_mrp_cases) {
    const auto q = rotkit::mrp_to_quaternion(V3(c.p[0], c.p[1], c.p[2]));
    const ref::Vec4 s(c.q_xyzw[3], c.q_xyzw[0], c.q_xyzw[1], c.q_xyzw[2]);
    const ld d = ref::quat_error(s, q.coeffs_wxyz());
    EXPECT_LE(d, 8 * eps);
    worst_from = std::max(worst_from, d);
  }
  std::printf("MRP vs scipy 1.10: as_mrp worst |p - p_scipy| = %.3Lg, from_mrp worst rotation difference %.3Lg rad\n",
              worst, worst_from);
}

// §5: g = n tan(θ/2); finite everywhere except θ = π.
TEST(Gibbs, ClosedForm) {
  ref::Rng rng(1203);
  for (int k = 0; k < 500; ++k) {
    const V3 n = rng.unit_vector();
    const double theta = rng.uniform(0, 3.1);
    const auto q = UnitQuaterniond::from_axis_angle(n, theta);
    const V3 g = rotkit::gibbs_from_quaternion(q);
    const ld t = std::tan(static_cast<ld>(theta) / 2);
    EXPECT_LE((g.cast<ld>() - n.cast<ld>() * t).norm(), 8 * eps * (1 + t * t)) << k;
    EXPECT_LE(ref::quat_error(half_angle(n, theta), rotkit::gibbs_to_quaternion(g).coeffs_wxyz()), 8 * eps) << k;
    EXPECT_LE((rotkit::gibbs_from_rotation_matrix(rotkit::gibbs_to_rotation_matrix(g)) - g).norm(),
              16 * eps * (1 + t * t));
    EXPECT_LE((rotkit::gibbs_from_quaternion(UnitQuaterniond::make_unchecked(-q.quaternion())) - g).norm(), 0.0);
  }
  // Huge g: close to the half turn about g.
  EXPECT_NEAR(rotkit::gibbs_to_quaternion(V3(0, 1e200, 0)).angle(), ref::pi_d, 1e-15);
}

TEST(Gibbs, RefusesHalfTurn) {
  auto msg = ref::thrown_message<rotkit::singular_configuration>(
      [] { rotkit::gibbs_from_quaternion(UnitQuaterniond::from_wxyz(0, 0, 0.6, 0.8)); });
  EXPECT_TRUE(ref::contains(msg, "rotkit::gibbs_from_quaternion: the rotation angle is π − 0 rad (180° − 0°, |w| = 0)"));
  EXPECT_TRUE(ref::contains(msg, "infinite at θ = π"));
  EXPECT_TRUE(ref::contains(msg, "Use the MRP"));
  msg = ref::thrown_message<rotkit::singular_configuration>(
      [] { rotkit::gibbs_from_rotation_matrix(rotkit::RotationMatrixd(Eigen::Vector3d(1, -1, -1).asDiagonal())); });
  EXPECT_TRUE(ref::contains(msg, "the rotation angle is π − 0 rad"));
  // Rx(π rounded to double) is 1.2e-16 rad short of π: g = (1.6e16, 0, 0), finite, returned.
  EXPECT_NEAR(rotkit::gibbs_from_rotation_matrix(rotkit::RotationMatrixd::Rx(ref::pi_d))[0], 2 / 1.2246467991473532e-16,
              1e-6 * 1.6e16);
  // w = 1e-310 (θ = π − 2e-310): tan(θ/2) = 1e310 overflows.
  msg = ref::thrown_message<rotkit::singular_configuration>([] {
    rotkit::gibbs_from_quaternion(UnitQuaterniond::make_unchecked(rotkit::Quaterniond::from_wxyz(1e-310, 1, 0, 0)));
  });
  EXPECT_TRUE(ref::contains(msg, "the rotation angle is π − 2e-310 rad"));
  EXPECT_TRUE(ref::contains(msg, "overflows this close to it"));
  // Just below: θ = π − 1e-8 is accepted, |g| = cot(0.5e-8) = 2e8.
  const auto q = UnitQuaterniond::from_axis_angle(V3::UnitZ(), ref::pi_d - 1e-8);
  EXPECT_NEAR(rotkit::gibbs_from_quaternion(q)[2], 2e8, 1e-7 * 2e8);
  msg = ref::thrown_message<rotkit::non_finite_input>([] { rotkit::gibbs_to_quaternion(V3(INFINITY, 0, 0)); });
  EXPECT_TRUE(ref::contains(msg, "the Gibbs vector has a NaN or Inf component"));
}

}  // namespace
