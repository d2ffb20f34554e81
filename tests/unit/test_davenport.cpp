// Davenport angles (davenport.hpp, CONVENTIONS §5): coordinate axes give exactly Euler's answers
// (§2: angles, ranges, lock flag and policy) for all 24 sequences; general perpendicular axes
// round-trip, with the documented middle-angle range, both solutions and the lock; extrinsic =
// intrinsic reversed; and the errors for bad axes.
#include <gtest/gtest.h>

#include <rotkit/davenport.hpp>
#include <rotkit/rotkit.hpp>

#include "reference.hpp"

namespace {

using ref::eps;
using ref::ld;
using rotkit::DavenportAxes;
using rotkit::EulerSequence;
using rotkit::GimbalLockPolicy;
using rotkit::UnitQuaterniond;
using V3 = Eigen::Vector3d;

/// Exact reference of a Davenport product (long double Rodrigues matrices).
ref::Mat3 reference_matrix(const DavenportAxes<double>& ax, const V3& a) {
  const auto R = [&](int k) { return ref::rodrigues(ax.axis(k).cast<ld>(), a[k]); };
  return ax.is_intrinsic() ? ref::Mat3(R(0) * R(1) * R(2)) : ref::Mat3(R(2) * R(1) * R(0));
}

TEST(Davenport, CoordinateAxesAreEulerAngles) {
  ref::Rng rng(1301);
  for (const EulerSequence& seq : EulerSequence::all()) {
    const auto ax = DavenportAxes<double>::from_euler(seq);
    for (int k = 0; k < 100; ++k) {
      V3 a(rng.angle(), rng.angle(), rng.angle());
      if (k % 10 == 0) a[1] = seq.is_proper_euler() ? 0.0 : ref::pi_d / 2;  // the lock
      const UnitQuaterniond q = rotkit::euler_to_quaternion(seq, a);
      EXPECT_LE(q.angle_to(rotkit::davenport_to_quaternion(ax, a)), 8 * eps);
      EXPECT_LE(rotkit::euler_to_rotation_matrix(seq, a).angle_to(rotkit::davenport_to_rotation_matrix(ax, a)), 8 * eps);
      for (const GimbalLockPolicy p : {GimbalLockPolicy::zero_first, GimbalLockPolicy::zero_third}) {
        const auto e = rotkit::euler_from_quaternion(q, seq, p);
        const auto d = rotkit::davenport_from_quaternion(q, ax, p);
        EXPECT_EQ(e.gimbal_lock, d.gimbal_lock) << seq.to_string() << " " << k;
        for (int n = 0; n < 3; ++n) {
          EXPECT_LE(ref::angle_diff(e.angles[n], d.angles[n]), 16 * eps) << seq.to_string() << " " << k << " " << n;
          if (!e.gimbal_lock) {
            EXPECT_LE(ref::angle_diff(e.alternate[n], d.alternate[n]), 16 * eps) << seq.to_string();
          }
        }
        if (e.gimbal_lock) {  // the zeroed angle is exactly 0, as Euler's
          EXPECT_EQ(d.angles[p == GimbalLockPolicy::zero_first ? 0 : 2], 0.0) << seq.to_string();
        }
      }
    }
  }
}

// The general path (a change of frame) on rotated coordinate axes: Davenport angles about
// (Q e_i, Q e_j, Q e_k) of R are the Euler angles of Qᵀ R Q (compared away from the lock, where
// the angles are well conditioned).
TEST(Davenport, RotatedCoordinateAxesAreEulerAngles) {
  ref::Rng rng(1305);
  ld worst = 0;
  for (const EulerSequence& seq : EulerSequence::all()) {
    for (int k = 0; k < 50; ++k) {
      const UnitQuaterniond Q = UnitQuaterniond::from_rotation_vector(rng.unit_vector() * rng.uniform(0.1, 3));
      const DavenportAxes<double> ax(Q * V3::Unit(seq.axis(0)), Q * V3::Unit(seq.axis(1)), Q * V3::Unit(seq.axis(2)),
                                     seq.is_intrinsic());
      const V3 a(rng.angle(), rng.angle(), rng.angle());
      if (rotkit::euler_lock_distance(seq, a) < 0.1) continue;
      const UnitQuaterniond q = Q * rotkit::euler_to_quaternion(seq, a) * Q.inverse();
      const auto d = rotkit::davenport_from_quaternion(q, ax);
      const auto e = rotkit::euler_from_quaternion(Q.inverse() * q * Q, seq);
      EXPECT_FALSE(d.gimbal_lock);
      for (int n = 0; n < 3; ++n) {
        worst = std::max(worst, ref::angle_diff(e.angles[n], d.angles[n]));
        EXPECT_LE(ref::angle_diff(e.angles[n], d.angles[n]), 1e-14) << seq.to_string() << " " << k;
        EXPECT_LE(ref::angle_diff(e.alternate[n], d.alternate[n]), 1e-14) << seq.to_string() << " " << k;
      }
    }
  }
  std::printf("Davenport about rotated coordinate axes vs Euler angles: worst difference %.3Lg rad\n", worst);
}

/// Random axes with n₂ ⟂ n₁ and n₂ ⟂ n₃ (n₃ at a random angle λ from n₁ about n₂).
DavenportAxes<double> random_axes(ref::Rng& rng, bool intrinsic) {
  const V3 n1 = rng.unit_vector();
  const V3 n2 = n1.cross(rng.unit_vector()).normalized();
  const double lam = rng.angle();
  const V3 n3 = (std::cos(lam) * n1 + std::sin(lam) * n1.cross(n2)).normalized();
  return DavenportAxes<double>(n1, n2, n3, intrinsic);
}

TEST(Davenport, GeneralAxesRoundTrip) {
  ref::Rng rng(1302);
  for (int k = 0; k < 1000; ++k) {
    const auto ax = random_axes(rng, k % 2 == 0);
    const V3 a(rng.angle(), rng.angle(), rng.angle());
    const UnitQuaterniond q = rotkit::davenport_to_quaternion(ax, a);
    EXPECT_LE(ref::rotation_error(reference_matrix(ax, a), q.to_rotation_matrix().matrix()), 16 * eps);
    for (const GimbalLockPolicy p : {GimbalLockPolicy::zero_first, GimbalLockPolicy::zero_third}) {
      const auto s = rotkit::davenport_from_quaternion(q, ax, p);
      EXPECT_LE(ref::rotation_error(reference_matrix(ax, s.angles), q.to_rotation_matrix().matrix()), 64 * eps) << k;
      EXPECT_LE(ref::rotation_error(reference_matrix(ax, s.alternate), q.to_rotation_matrix().matrix()), 64 * eps) << k;
      // The documented range of the middle angle: β − λ in [0, π] for λ in (−3π/4, π/4], else in [−π, 0].
      const double lam = ax.lambda();
      const bool minus = lam > ref::pi_d / 4 || lam <= -3 * ref::pi_d / 4;
      const double d = std::remainder(s.angles[1] - lam, 2 * ref::pi_d);
      if (minus) {
        EXPECT_LE(d, 8 * eps) << k;
      } else {
        EXPECT_GE(d, -8 * eps) << k;
      }
      for (const int n : {0, 1, 2}) {
        EXPECT_GT(s.angles[n], -ref::pi_d);
        EXPECT_LE(s.angles[n], ref::pi_d);
      }
      // The matrix path agrees.
      const auto m = rotkit::davenport_from_rotation_matrix(q.to_rotation_matrix(), ax, p);
      for (int n = 0; n < 3; ++n) EXPECT_LE(ref::angle_diff(m.angles[n], s.angles[n]), 1e-13) << k;
    }
  }
}

TEST(Davenport, LockAtBetaEqualLambda) {
  ref::Rng rng(1303);
  int locked = 0;
  for (int k = 0; k < 200; ++k) {
    const bool intrinsic = k % 2 == 0;
    const auto ax = random_axes(rng, intrinsic);
    const double lam = ax.lambda();
    // β − λ = 0 or π: R_{n₂}(β) n₃ = ±n₁ (for extrinsic axes λ is of the reversed axes, the same
    // up to sign, and the lock is at β = ±λ accordingly: computed from the axes).
    const double b_lock = lam + (k % 4 < 2 ? 0.0 : ref::pi_d);
    const V3 a(rng.angle(), b_lock, rng.angle());
    const UnitQuaterniond q = rotkit::davenport_to_quaternion(ax, a);
    const auto s = rotkit::davenport_from_quaternion(q, ax);
    const auto t = rotkit::davenport_from_quaternion(q, ax, GimbalLockPolicy::zero_third);
    // Rounding in the change of frame can miss the 1-eps lock band (file comment of davenport.hpp):
    // the general round-trip test covers the unlocked answers; most must be caught.
    if (!s.gimbal_lock) continue;
    ++locked;
    EXPECT_EQ(s.angles[0], 0.0);
    EXPECT_EQ(t.angles[2], 0.0);
    EXPECT_TRUE(t.gimbal_lock);
    EXPECT_LE(ref::rotation_error(reference_matrix(ax, s.angles), q.to_rotation_matrix().matrix()), 64 * eps);
    EXPECT_LE(ref::rotation_error(reference_matrix(ax, t.angles), q.to_rotation_matrix().matrix()), 64 * eps);
    EXPECT_LE(ref::rotation_error(reference_matrix(ax, s.alternate), q.to_rotation_matrix().matrix()), 64 * eps);
  }
  std::printf("Davenport lock detected in %d of 200 rotations built at the lock about random axes\n", locked);
  EXPECT_GE(locked, 190);
  // A hand example: n₁ = x, n₂ = z, n₃ = (x + y)/√2 (λ = atan2((x × z)·n₃, x·n₃) = atan2(−1, 1) = −45°).
  const DavenportAxes<double> ax(V3::UnitX(), V3::UnitZ(), V3(1, 1, 0) / std::sqrt(2.0));
  EXPECT_NEAR(ax.lambda(), -ref::pi_d / 4, eps);
  const V3 a(0.3, -ref::pi_d / 4, 0.5);  // β = λ: n₃ turned about z by −45° is x: locked, α + γ = 0.8
  const auto s = rotkit::davenport_from_quaternion(rotkit::davenport_to_quaternion(ax, a), ax);
  EXPECT_TRUE(s.gimbal_lock);
  EXPECT_EQ(s.angles[0], 0.0);
  EXPECT_NEAR(s.angles[1], -ref::pi_d / 4, 4 * eps);
  EXPECT_NEAR(s.angles[2], 0.8, 8 * eps);
}

TEST(Davenport, ExtrinsicIsIntrinsicReversed) {
  ref::Rng rng(1304);
  for (int k = 0; k < 200; ++k) {
    const auto e = random_axes(rng, false);
    const DavenportAxes<double> i(e.axis(2), e.axis(1), e.axis(0), true);
    const V3 a(rng.angle(), rng.angle(), rng.angle());
    const UnitQuaterniond q = rotkit::davenport_to_quaternion(e, a);
    EXPECT_LE(q.angle_to(rotkit::davenport_to_quaternion(i, V3(a[2], a[1], a[0]))), 8 * eps);
    const auto se = rotkit::davenport_from_quaternion(q, e), si = rotkit::davenport_from_quaternion(q, i);
    for (int n = 0; n < 3; ++n) EXPECT_LE(ref::angle_diff(se.angles[n], si.angles[2 - n]), 1e-14);
    EXPECT_NEAR(e.lambda(), i.lambda(), 4 * eps);
  }
}

TEST(Davenport, Errors) {
  auto msg = ref::thrown_message<rotkit::invalid_input>(
      [] { DavenportAxes<double>(V3::UnitX(), V3(0.1, 1, 0).normalized(), V3::UnitZ()); });
  EXPECT_TRUE(ref::contains(msg, "rotkit::DavenportAxes: axis 1 and axis 2 are not perpendicular: n1·n2 = 0.0995037190209989"));
  EXPECT_TRUE(ref::contains(msg, "(the angle between them is 84.289406862500")) << msg;
  EXPECT_TRUE(ref::contains(msg, "°, not 90°), beyond the tolerance")) << msg;
  msg = ref::thrown_message<rotkit::invalid_input>([] { DavenportAxes<double>(V3::UnitX(), V3::UnitY(), V3(0, -1, 1).normalized()); });
  EXPECT_TRUE(ref::contains(msg, "axis 3 and axis 2 are not perpendicular: n3·n2 = -0.7071067811865476"));
  EXPECT_TRUE(ref::contains(msg, "(the angle between them is 135°, not 90°)")) << msg;
  // Parallel and antiparallel axes: the angle, not an arithmetic of 90°.
  msg = ref::thrown_message<rotkit::invalid_input>([] { DavenportAxes<double>(V3::UnitX(), V3::UnitX(), V3::UnitZ()); });
  EXPECT_TRUE(ref::contains(msg, "n1·n2 = 1 (the angle between them is 0°, not 90°)")) << msg;
  msg = ref::thrown_message<rotkit::invalid_input>([] { DavenportAxes<double>(V3::UnitX(), V3::UnitY(), -V3::UnitY()); });
  EXPECT_TRUE(ref::contains(msg, "n3·n2 = -1 (the angle between them is 180°, not 90°)")) << msg;
  EXPECT_FALSE(ref::contains(msg, "90° −")) << msg;
  msg = ref::thrown_message<rotkit::invalid_input>([] { DavenportAxes<double>(V3(2, 0, 0), V3::UnitY(), V3::UnitZ()); });
  EXPECT_TRUE(ref::contains(msg, "the first axis is not a unit vector (‖n‖ = 2"));
  msg = ref::thrown_message<rotkit::non_finite_input>([] { DavenportAxes<double>(V3::UnitX(), V3(0, NAN, 0), V3::UnitZ()); });
  EXPECT_TRUE(ref::contains(msg, "the second axis has a NaN or Inf component"));
  const auto ax = DavenportAxes<double>::from_euler(EulerSequence("ZYX"));
  msg = ref::thrown_message<rotkit::non_finite_input>([&] { rotkit::davenport_to_quaternion(ax, V3(0, INFINITY, 0)); });
  EXPECT_TRUE(ref::contains(msg, "the Davenport angles has a NaN or Inf component"));
}

}  // namespace
