// Over 600 lines but one concept (Euler angles, every test over the same 24 sequences and reference).
// Euler angles in all 24 conventions (CONVENTIONS §2): the lecture's facts, sequence parsing,
// conversions both ways through matrices and quaternions, canonical ranges, alternate
// solutions, the gimbal-lock flag and policy, and a sweep 10^-1 … 10^-16 rad from every
// singularity. The reference for every rotation is reference.hpp's long double product of
// axis rotations; rotations are judged by the rotation error (angle of R_refᵀ R).
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <rotkit/rotkit.hpp>

#include "reference.hpp"

namespace {

using ref::eps;
using ref::ld;
using rotkit::EulerSequence;
using rotkit::GimbalLockPolicy;
using rotkit::RotationMatrixd;
using rotkit::UnitQuaterniond;
using V3 = Eigen::Vector3d;

// Outer angles in (−π, π]; middle in [−π/2, π/2] (Tait–Bryan) or [0, π] (proper Euler).
::testing::AssertionResult in_canonical_range(const std::string& s, const V3& a) {
  const bool proper = ref::parse(s).proper();
  for (int n : {0, 2})
    if (!(a[n] > -ref::pi_d && a[n] <= ref::pi_d))
      return ::testing::AssertionFailure() << s << ": outer angle " << n << " = " << a[n] << " out of (−π, π]";
  const bool mid_ok = proper ? (a[1] >= 0 && a[1] <= ref::pi_d) : (a[1] >= -ref::half_pi_d && a[1] <= ref::half_pi_d);
  if (!mid_ok) return ::testing::AssertionFailure() << s << ": middle angle " << a[1] << " out of range";
  return ::testing::AssertionSuccess();
}

/// Rotation error between the rotations of two angle triples (both through the reference).
ld angles_error(const std::string& s, const V3& expected, const V3& got) {
  return ref::rotation_error(ref::euler_matrix(s, expected), ref::euler_matrix(s, got));
}

/// The canonical middle angle of an arbitrary β (long double).
ld canonical_middle(const std::string& s, double beta) {
  ld b = std::remainder(static_cast<ld>(beta), 2 * ref::pi);
  if (ref::parse(s).proper()) return std::fabs(b);
  if (b > ref::pi / 2) b = ref::pi - b;
  if (b < -ref::pi / 2) b = -ref::pi - b;
  return b;
}

RotationMatrixd rounded_matrix(const std::string& s, const V3& a) {
  return RotationMatrixd(ref::euler_matrix(s, a).cast<double>());
}
UnitQuaterniond rounded_quat(const std::string& s, const V3& a) {
  const Eigen::Vector4d q = ref::euler_quat(s, a).cast<double>();
  return UnitQuaterniond::from_wxyz(q[0], q[1], q[2], q[3]);
}

// =======================================================================================
// The lecture's facts.

// Rx, Ry, Rz products: intrinsic a-b-c post-multiplies, extrinsic pre-multiplies.
TEST(EulerLecture, IntrinsicPostMultipliesExtrinsicPreMultiplies) {
  ref::Rng rng(601);
  const auto axis = [](int a, double t) {
    return a == 0 ? RotationMatrixd::Rx(t) : a == 1 ? RotationMatrixd::Ry(t) : RotationMatrixd::Rz(t);
  };
  for (const std::string& s : ref::all_sequences()) {
    const ref::Seq q = ref::parse(s);
    for (int n = 0; n < 20; ++n) {
      const V3 a(rng.angle(), rng.angle(), rng.angle());
      const RotationMatrixd A = axis(q.axes[0], a[0]), B = axis(q.axes[1], a[1]), C = axis(q.axes[2], a[2]);
      const RotationMatrixd P = q.intrinsic ? A * B * C : C * B * A;
      const RotationMatrixd R = rotkit::euler_to_rotation_matrix(EulerSequence(s), a);
      EXPECT_LE(R.angle_to(P), 6 * eps) << s;
    }
  }
}

// Intrinsic a-b-c (α, β, γ) equals extrinsic c-b-a (γ, β, α), exactly.
TEST(EulerLecture, IntrinsicEqualsExtrinsicReversed) {
  ref::Rng rng(602);
  for (const std::string& s : ref::all_sequences()) {
    const EulerSequence in(s);
    const EulerSequence ex = in.reversed();
    const std::string r = {static_cast<char>(s[2] ^ 0x20), static_cast<char>(s[1] ^ 0x20), static_cast<char>(s[0] ^ 0x20)};
    EXPECT_EQ(ex.to_string(), r);
    EXPECT_EQ(ex, EulerSequence(r));
    EXPECT_EQ(ex.reversed(), in);
    for (int n = 0; n < 20; ++n) {
      const V3 a(rng.angle(), rng.angle(), rng.angle());
      const V3 b(a[2], a[1], a[0]);
      EXPECT_EQ(rotkit::euler_to_rotation_matrix(in, a).matrix(), rotkit::euler_to_rotation_matrix(ex, b).matrix()) << s;
      EXPECT_LE(rotkit::euler_to_quaternion(in, a).angle_to(rotkit::euler_to_quaternion(ex, b)), 4 * eps) << s;
      // And both equal the reference product.
      EXPECT_LE(ref::rotation_error(ref::euler_matrix(r, b), rotkit::euler_to_rotation_matrix(in, a).matrix()), 4 * eps);
    }
  }
}

// The explicit ZYX matrix of the lecture: R = Rz(ψ) Ry(θ) Rx(φ) =
//   [cψcθ  cψsθsφ − sψcφ  cψsθcφ + sψsφ]
//   [sψcθ  sψsθsφ + cψcφ  sψsθcφ − cψsφ]
//   [−sθ   cθsφ           cθcφ         ]
TEST(EulerLecture, ExplicitZYXMatrix) {
  ref::Rng rng(603);
  for (int n = 0; n < 300; ++n) {
    const double psi = rng.angle(), theta = rng.uniform(-ref::half_pi_d, ref::half_pi_d), phi = rng.angle();
    const ld cps = std::cos(static_cast<ld>(psi)), sps = std::sin(static_cast<ld>(psi));
    const ld cth = std::cos(static_cast<ld>(theta)), sth = std::sin(static_cast<ld>(theta));
    const ld cph = std::cos(static_cast<ld>(phi)), sph = std::sin(static_cast<ld>(phi));
    ref::Mat3 E;
    E << cps * cth, cps * sth * sph - sps * cph, cps * sth * cph + sps * sph,  //
        sps * cth, sps * sth * sph + cps * cph, sps * sth * cph - cps * sph,   //
        -sth, cth * sph, cth * cph;
    const Eigen::Matrix3d R = rotkit::euler_to_rotation_matrix(EulerSequence("ZYX"), V3(psi, theta, phi)).matrix();
    // Each entry: products of three rounded sines/cosines and one sum: <= 2 eps.
    EXPECT_LE((R.cast<ld>() - E).cwiseAbs().maxCoeff(), 2 * eps);
    EXPECT_EQ(R, rotkit::rpy(phi, theta, psi).matrix());
  }
}

// The lecture's ZYX extraction: θ = atan2(−r31, √(r11² + r21²)), ψ = atan2(r21/cθ, r11/cθ),
// φ = atan2(r32/cθ, r33/cθ), evaluated here in long double on the same matrix.
TEST(EulerLecture, ZYXExtractionFormulas) {
  ref::Rng rng(604);
  for (int n = 0; n < 500; ++n) {
    const V3 a(rng.angle(), rng.uniform(-1.4, 1.4), rng.angle());
    const RotationMatrixd R = rotkit::euler_to_rotation_matrix(EulerSequence("ZYX"), a);
    const ref::Mat3 r = R.matrix().cast<ld>();
    const ld th = std::atan2(-r(2, 0), std::sqrt(r(0, 0) * r(0, 0) + r(1, 0) * r(1, 0)));
    const ld ps = std::atan2(r(1, 0) / std::cos(th), r(0, 0) / std::cos(th));
    const ld ph = std::atan2(r(2, 1) / std::cos(th), r(2, 2) / std::cos(th));
    for (const auto& sol : {rotkit::euler_from_rotation_matrix(R, EulerSequence("ZYX")),
                            rotkit::euler_from_quaternion(UnitQuaterniond::from_rotation_matrix(R), EulerSequence("ZYX"))}) {
      EXPECT_FALSE(sol.gimbal_lock);
      const ld cth = std::cos(th);  // outer angles are conditioned by 1/cos θ
      EXPECT_LE(std::fabs(sol.angles[1] - th), 4 * eps);
      EXPECT_LE(ref::angle_diff(sol.angles[0], ps), (4 + 4 / cth) * eps);
      EXPECT_LE(ref::angle_diff(sol.angles[2], ph), (4 + 4 / cth) * eps);
    }
  }
}

// The lecture's gimbal-lock rule for ZYX: θ = +90°: ψ = 0, φ = atan2(r12, r22);
// θ = −90°: ψ = 0, φ = −atan2(r12, r22). Only φ − ψ (resp. φ + ψ) is defined.
TEST(EulerLecture, ZYXGimbalLockRule) {
  ref::Rng rng(605);
  const EulerSequence zyx("ZYX");
  for (int n = 0; n < 200; ++n) {
    const double psi = rng.angle(), phi = rng.angle();
    for (double theta : {ref::half_pi_d, -ref::half_pi_d}) {
      const V3 a(psi, theta, phi);
      const RotationMatrixd R = rotkit::euler_to_rotation_matrix(zyx, a);
      const Eigen::Matrix3d& r = R.matrix();
      const double phi_rule = theta > 0 ? std::atan2(r(0, 1), r(1, 1)) : -std::atan2(r(0, 1), r(1, 1));
      const ld phi_true = theta > 0 ? static_cast<ld>(phi) - psi : static_cast<ld>(phi) + psi;
      const auto sol = rotkit::euler_from_rotation_matrix(R, zyx);
      EXPECT_TRUE(sol.gimbal_lock);
      EXPECT_EQ(sol.angles[0], 0.0);
      EXPECT_EQ(sol.angles[1], theta);
      EXPECT_LE(ref::angle_diff(sol.angles[2], phi_rule), 2 * eps);
      EXPECT_LE(ref::angle_diff(sol.angles[2], phi_true), 4 * eps);
      EXPECT_LE(angles_error("ZYX", a, sol.angles), 4 * eps);
      // rpy reports the same lock with yaw (the first angle of "ZYX") zero.
      const auto rp = rotkit::to_rpy(R);
      EXPECT_TRUE(rp.gimbal_lock);
      EXPECT_EQ(rp.yaw, 0.0);
      EXPECT_EQ(rp.roll, sol.angles[2]);
    }
  }
}

// R1 R2 ≠ R2 R1, seen through Euler angles: swapping the order of the same two rotations
// changes the result.
TEST(EulerLecture, OrderMatters) {
  const V3 a(0.5, 0.7, 0);
  const RotationMatrixd zy = rotkit::euler_to_rotation_matrix(EulerSequence("ZYX"), a);
  const RotationMatrixd yz = rotkit::euler_to_rotation_matrix(EulerSequence("YZX"), V3(0.7, 0.5, 0));
  EXPECT_GT(zy.angle_to(yz), 0.1);
}

// =======================================================================================
// Sequences.

TEST(EulerSequence, NamedConstantsAreTheParsedSequences) {
  namespace sq = rotkit::sequences;
  const EulerSequence named[24] = {sq::XYZ, sq::YZX, sq::ZXY, sq::XZY, sq::ZYX, sq::YXZ, sq::ZXZ, sq::XYX,
                                   sq::YZY, sq::ZYZ, sq::XZX, sq::YXY, sq::xyz, sq::yzx, sq::zxy, sq::xzy,
                                   sq::zyx, sq::yxz, sq::zxz, sq::xyx, sq::yzy, sq::zyz, sq::xzx, sq::yxy};
  for (size_t n = 0; n < 24; ++n) {
    EXPECT_EQ(named[n], EulerSequence(ref::all_sequences()[n])) << ref::all_sequences()[n];
    EXPECT_EQ(named[n].to_string(), ref::all_sequences()[n]);
    EXPECT_EQ(named[n], EulerSequence::all()[n]);
  }
  static_assert(sq::ZYX.reversed() == sq::xyz && sq::zxz.reversed() == sq::ZXZ);
  constexpr EulerSequence parsed("yzy");
  static_assert(parsed == sq::yzy && parsed.is_proper_euler() && parsed.axis(1) == 2);
  // The refusal carries its parts apart; what() is unchanged.
  try {
    const EulerSequence bad("ZZX");
    (void)bad;
    FAIL();
  } catch (const rotkit::invalid_euler_sequence& e) {
    EXPECT_EQ(e.function(), "EulerSequence");
    EXPECT_EQ(std::string(e.what()), "rotkit::EulerSequence: " + e.message());
    EXPECT_EQ(e.message().rfind("\"ZZX\" is not an Euler sequence: the axis 'Z' appears at positions 1 and 2", 0), 0u);
  }
}

TEST(EulerSequence, ParsesAll24AndAnswersQueries) {
  const auto all = EulerSequence::all();
  ASSERT_EQ(all.size(), 24u);
  int intrinsic = 0, proper = 0;
  for (size_t n = 0; n < all.size(); ++n) {
    const std::string& s = ref::all_sequences()[n];
    const EulerSequence q(s);
    EXPECT_EQ(all[n], q);
    EXPECT_EQ(q.to_string(), s);
    const ref::Seq r = ref::parse(s);
    for (int m = 0; m < 3; ++m) EXPECT_EQ(q.axis(m), r.axes[m]);
    EXPECT_EQ(q.is_intrinsic(), r.intrinsic);
    EXPECT_EQ(q.is_extrinsic(), !r.intrinsic);
    EXPECT_EQ(q.is_proper_euler(), r.proper());
    EXPECT_EQ(q.is_tait_bryan(), !r.proper());
    intrinsic += q.is_intrinsic();
    proper += q.is_proper_euler();
    for (size_t m = 0; m < all.size(); ++m) EXPECT_EQ(all[n] == all[m], n == m);
    EXPECT_NE(q, q.reversed().reversed().reversed());  // intrinsic vs extrinsic differ
  }
  EXPECT_EQ(intrinsic, 12);
  EXPECT_EQ(proper, 12);
  EXPECT_TRUE(EulerSequence("ZYX").is_intrinsic());
  EXPECT_TRUE(EulerSequence("zxz").is_proper_euler());
  EXPECT_EQ(EulerSequence("zyx").axis(0), 2);
}

// =======================================================================================
// All 24 conventions at random angles.

struct Worst {
  ld value = 0;
  std::string where;
  void update(ld v, const std::string& w) {
    if (v > value) {
      value = v;
      where = w;
    }
  }
};

TEST(Euler24, AnglesToMatrixAndQuaternion) {
  ref::Rng rng(611);
  for (const std::string& s : ref::all_sequences()) {
    const EulerSequence seq(s);
    for (int n = 0; n < 300; ++n) {
      const V3 a(rng.uniform(-7, 7), rng.uniform(-7, 7), rng.uniform(-7, 7));
      const RotationMatrixd R = rotkit::euler_to_rotation_matrix(seq, a);
      const UnitQuaterniond q = rotkit::euler_to_quaternion(seq, a);
      const ref::Mat3 E = ref::euler_matrix(s, a);
      EXPECT_LE(ref::rotation_error(E, R.matrix()), 4 * eps) << s;
      EXPECT_LE(ref::orthonormality_defect(R.matrix()), 4 * eps) << s;
      EXPECT_LE(ref::quat_error(ref::euler_quat(s, a), q.coeffs_wxyz()), 4 * eps) << s;
      EXPECT_LE(std::fabs(q.coeffs_wxyz().cast<ld>().norm() - 1), 4 * eps);
      // The two paths are one rotation.
      EXPECT_LE(R.angle_to(q.to_rotation_matrix()), 6 * eps) << s;
    }
  }
}

// matrix → angles and quaternion → angles: the rotation is reproduced, angles are in their
// canonical ranges, the alternate solution is the same rotation, and (the solution being
// unique away from the lock) each angle matches the input with an error bounded by its
// conditioning: middle angle few eps, outer angles few eps / sin d (d = distance to the lock).
TEST(Euler24, ExtractionRoundTripsAndPerAngleAccuracy) {
  ref::Rng rng(612);
  Worst rot_m, rot_q, mid, outer_scaled, alt;
  for (const std::string& s : ref::all_sequences()) {
    const EulerSequence seq(s);
    const bool proper = ref::parse(s).proper();
    for (int n = 0; n < 400; ++n) {
      // Canonical input: outer in (−π, π), middle strictly inside its range.
      const double beta = proper ? rng.uniform(0, ref::pi_d) : rng.uniform(-ref::half_pi_d, ref::half_pi_d);
      const V3 a(rng.angle(), beta, rng.angle());
      const ld d = ref::lock_distance(s, beta);
      if (d < 1e-6L) continue;  // the sweep below covers the lock's neighbourhood
      const RotationMatrixd R = rotkit::euler_to_rotation_matrix(seq, a);
      const UnitQuaterniond q = rotkit::euler_to_quaternion(seq, a);
      const rotkit::EulerSolution<double> sols[4] = {
          rotkit::euler_from_rotation_matrix(R, seq), rotkit::euler_from_quaternion(q, seq),
          rotkit::euler_from_rotation_matrix(rounded_matrix(s, a), seq),
          rotkit::euler_from_quaternion(rounded_quat(s, a), seq)};
      for (int m = 0; m < 4; ++m) {
        const auto& sol = sols[m];
        const std::string where = s + (m % 2 ? " quat" : " matrix") + " β=" + std::to_string(beta);
        EXPECT_FALSE(sol.gimbal_lock) << where;
        EXPECT_TRUE(in_canonical_range(s, sol.angles)) << where;
        const ld e = angles_error(s, a, sol.angles);
        (m % 2 ? rot_q : rot_m).update(e, where);
        EXPECT_LE(e, 8 * eps) << where;
        const ld em = std::fabs(sol.angles[1] - static_cast<ld>(beta));
        mid.update(em, where);
        EXPECT_LE(em, 4 * eps) << where;
        for (int k : {0, 2}) {
          const ld eo = ref::angle_diff(sol.angles[k], a[k]);
          outer_scaled.update(eo * std::sin(d), where);
          EXPECT_LE(eo, (4 + 4 / std::sin(d)) * eps) << where << " angle " << k;
        }
        // The alternate solution: same rotation, middle angle outside the canonical range.
        const ld ea = angles_error(s, a, sol.alternate);
        alt.update(ea, where);
        EXPECT_LE(ea, 8 * eps) << where;
        if (proper) {
          EXPECT_LE(sol.alternate[1], 0.0) << where;
        } else {
          EXPECT_GE(std::fabs(sol.alternate[1]), ref::half_pi_d) << where;
        }
        for (int k : {0, 2}) EXPECT_TRUE(sol.alternate[k] > -ref::pi_d && sol.alternate[k] <= ref::pi_d);
        // The policy only matters at the lock.
        const auto third = m == 0   ? rotkit::euler_from_rotation_matrix(R, seq, GimbalLockPolicy::zero_third)
                           : m == 1 ? rotkit::euler_from_quaternion(q, seq, GimbalLockPolicy::zero_third)
                                    : sol;
        EXPECT_EQ(third.angles, sol.angles);
      }
      // Matrix and quaternion extractions agree angle by angle.
      EXPECT_LE(std::fabs(sols[0].angles[1] - sols[1].angles[1]), 6 * eps) << s;
    }
  }
  std::cout << "[ euler24 ] worst rotation error, matrix→Euler: " << static_cast<double>(rot_m.value / eps)
            << " eps (" << rot_m.where << "); quaternion→Euler: " << static_cast<double>(rot_q.value / eps) << " eps ("
            << rot_q.where << ")\n"
            << "[ euler24 ] worst middle-angle error " << static_cast<double>(mid.value / eps)
            << " eps; worst outer-angle error × sin(d) " << static_cast<double>(outer_scaled.value / eps)
            << " eps; worst alternate rotation error " << static_cast<double>(alt.value / eps) << " eps\n";
  RecordProperty("random_matrix_to_euler_worst_eps", std::to_string(static_cast<double>(rot_m.value / eps)));
  RecordProperty("random_quat_to_euler_worst_eps", std::to_string(static_cast<double>(rot_q.value / eps)));
  RecordProperty("random_middle_angle_worst_eps", std::to_string(static_cast<double>(mid.value / eps)));
  RecordProperty("random_outer_angle_worst_eps_times_sin_d", std::to_string(static_cast<double>(outer_scaled.value / eps)));
}

// =======================================================================================
// The neighbourhood of the singularity: middle angle = lock ± 10^-k (k = 1 … 16) and exactly
// at it, random outer angles, every sequence, from the matrix and from the quaternion, each
// built both by rotkit and by rounding the long double reference.
TEST(Euler24, NearSingularitySweep) {
  ref::Rng rng(613);
  Worst rot_q, rot_m, rot_q_e2e, rot_m_e2e, mid_q, mid_m, outer_q, outer_m;
  int locks_matrix = 0, locks_quat = 0, cases = 0;
  for (const std::string& s : ref::all_sequences()) {
    const EulerSequence seq(s);
    const bool proper = ref::parse(s).proper();
    const ld lock_values[2] = {proper ? 0.0L : ref::pi / 2, proper ? ref::pi : -ref::pi / 2};
    for (ld lock : lock_values) {
      for (int k = 0; k <= 16; ++k) {
        for (int sign : {-1, 1}) {
          if (k == 0 && sign < 0) continue;  // k = 0: exactly at the lock (once)
          const double beta = static_cast<double>(k == 0 ? lock : lock + sign * std::pow(10.0L, -k));
          const ld d = ref::lock_distance(s, beta);
          for (int trial = 0; trial < 6; ++trial) {
            const V3 a(rng.angle(), beta, rng.angle());
            ++cases;
            const std::string where =
                s + " β = " + (k == 0 ? std::string("exactly the lock") : std::string("lock ") + (sign > 0 ? "+ " : "- ") + "1e-" + std::to_string(k)) +
                " (lock " + std::to_string(static_cast<double>(lock)) + ")";
            // Inputs: [0] rounded reference matrix, [1] rotkit's matrix, [2] rounded reference
            // quaternion, [3] rotkit's quaternion.
            const RotationMatrixd Rr = rounded_matrix(s, a), Rk = rotkit::euler_to_rotation_matrix(seq, a);
            const UnitQuaterniond qr = rounded_quat(s, a), qk = rotkit::euler_to_quaternion(seq, a);
            for (int m = 0; m < 4; ++m) {
              const bool from_quat = m >= 2;
              const auto extract = [&](GimbalLockPolicy p) {
                switch (m) {
                  case 0: return rotkit::euler_from_rotation_matrix(Rr, seq, p);
                  case 1: return rotkit::euler_from_rotation_matrix(Rk, seq, p);
                  case 2: return rotkit::euler_from_quaternion(qr, seq, p);
                  default: return rotkit::euler_from_quaternion(qk, seq, p);
                }
              };
              const auto sol = extract(GimbalLockPolicy::zero_first);
              const std::string w = where + (from_quat ? " [quat" : " [matrix") + (m % 2 ? ", rotkit-built]" : ", rounded ref]");
              EXPECT_TRUE(in_canonical_range(s, sol.angles)) << w;
              // Rotation error of the extracted angles.
              const ld e = angles_error(s, a, sol.angles);
              (from_quat ? (m == 2 ? rot_q : rot_q_e2e) : (m == 0 ? rot_m : rot_m_e2e)).update(e, w);
              EXPECT_LE(e, 8 * eps) << w;
              // The middle angle is well conditioned even here.
              const ld em = std::fabs(sol.angles[1] - canonical_middle(s, beta));
              (from_quat ? mid_q : mid_m).update(em, w);
              EXPECT_LE(em, 4 * eps) << w;
              // Off the lock the solution is unique, so the outer angles are checked one by one
              // against the input's (shifted by π where the input's middle angle lay outside the
              // canonical range), with the bound their conditioning allows: few eps / sin d.
              if (!sol.gimbal_lock) {
                const ld b = beta;  // exact; compared with the true π in long double
                const bool flipped = proper ? (b < 0 || b > ref::pi) : std::fabs(b) > ref::pi / 2;
                for (int n : {0, 2}) {
                  const ld expected = static_cast<ld>(a[n]) + (flipped ? ref::pi : 0.0L);
                  const ld eo = ref::angle_diff(sol.angles[n], expected);
                  (from_quat ? outer_q : outer_m).update(eo * std::sin(d), w);
                  EXPECT_LE(eo, (4 + 4 / std::sin(d)) * eps) << w << " angle " << n;
                }
              }
              // The lock flag: the measure is sin d, within a few eps of rounding.
              const ld sd = std::sin(d);
              if (!from_quat) {
                if (sd <= 0.5L * eps) {
                  EXPECT_TRUE(sol.gimbal_lock) << w;
                }
                if (sd >= 4 * eps) {
                  EXPECT_FALSE(sol.gimbal_lock) << w;
                }
              } else {
                // A quaternion through rounding may sit a few eps off the lock and then
                // legitimately reports none (gimbal_lock_tolerance = eps).
                if (sd >= 8 * eps) {
                  EXPECT_FALSE(sol.gimbal_lock) << w;
                }
                if (proper && k == 0 && lock == 0 && m == 3) {
                  EXPECT_TRUE(sol.gimbal_lock) << w;  // exact zeros
                }
              }
              // The alternate solution reconstructs the same rotation.
              EXPECT_LE(angles_error(s, a, sol.alternate), 8 * eps) << w;
              if (sol.gimbal_lock) {
                (from_quat ? locks_quat : locks_matrix)++;
                // Policy: zero_first zeroes the first angle, zero_third the third; both exact.
                const auto third = extract(GimbalLockPolicy::zero_third);
                EXPECT_TRUE(third.gimbal_lock) << w;
                EXPECT_EQ(sol.angles[0], 0.0) << w;
                EXPECT_EQ(third.angles[2], 0.0) << w;
                EXPECT_TRUE(in_canonical_range(s, third.angles)) << w;
                EXPECT_LE(angles_error(s, a, third.angles), 8 * eps) << w;
                EXPECT_EQ(sol.angles[1], third.angles[1]) << w;
                // At the lock the alternate is the other policy's solution.
                EXPECT_LE(angles_error(s, third.angles, sol.alternate), 4 * eps) << w;
                EXPECT_EQ(sol.alternate[2], 0.0) << w;
                EXPECT_EQ(third.alternate[0], 0.0) << w;
              }
            }
          }
        }
      }
    }
  }
  std::cout << "[ sweep ] " << cases << " cases × 4 inputs; locks reported: matrix " << locks_matrix << ", quaternion "
            << locks_quat << "\n"
            << "[ sweep ] WORST rotation error near the singularity, quaternion→Euler: "
            << static_cast<double>(rot_q.value / eps) << " eps (" << rot_q.where << ")\n"
            << "[ sweep ]   end to end (rotkit-built quaternion): " << static_cast<double>(rot_q_e2e.value / eps)
            << " eps (" << rot_q_e2e.where << ")\n"
            << "[ sweep ] WORST rotation error near the singularity, matrix→Euler: " << static_cast<double>(rot_m.value / eps)
            << " eps (" << rot_m.where << ")\n"
            << "[ sweep ]   end to end (rotkit-built matrix): " << static_cast<double>(rot_m_e2e.value / eps) << " eps ("
            << rot_m_e2e.where << ")\n"
            << "[ sweep ] worst middle-angle error: quaternion " << static_cast<double>(mid_q.value / eps)
            << " eps, matrix " << static_cast<double>(mid_m.value / eps) << " eps\n"
            << "[ sweep ] worst outer-angle error × sin(d) (off the lock): quaternion "
            << static_cast<double>(outer_q.value / eps) << " eps (" << outer_q.where << "), matrix "
            << static_cast<double>(outer_m.value / eps) << " eps (" << outer_m.where << ")\n";
  RecordProperty("sweep_quat_to_euler_worst_eps", std::to_string(static_cast<double>(rot_q.value / eps)));
  RecordProperty("sweep_quat_to_euler_end_to_end_worst_eps", std::to_string(static_cast<double>(rot_q_e2e.value / eps)));
  RecordProperty("sweep_matrix_to_euler_worst_eps", std::to_string(static_cast<double>(rot_m.value / eps)));
  RecordProperty("sweep_matrix_to_euler_end_to_end_worst_eps", std::to_string(static_cast<double>(rot_m_e2e.value / eps)));
  EXPECT_GT(locks_matrix, 0);
  EXPECT_GT(locks_quat, 0);
}

// Exactly constructed locks for every sequence (matrix path): the flag, and the policy for
// intrinsic and extrinsic sequences alike (first / third angle *as written*).
TEST(Euler24, PolicyAtExactLock) {
  ref::Rng rng(614);
  for (const std::string& s : ref::all_sequences()) {
    const EulerSequence seq(s);
    const bool proper = ref::parse(s).proper();
    for (double beta : proper ? std::vector<double>{0.0, ref::pi_d} : std::vector<double>{ref::half_pi_d, -ref::half_pi_d}) {
      const V3 a(rng.angle(), beta, rng.angle());
      const RotationMatrixd R = rotkit::euler_to_rotation_matrix(seq, a);
      const auto first = rotkit::euler_from_rotation_matrix(R, seq);
      const auto first_explicit = rotkit::euler_from_rotation_matrix(R, seq, GimbalLockPolicy::zero_first);
      const auto third = rotkit::euler_from_rotation_matrix(R, seq, GimbalLockPolicy::zero_third);
      EXPECT_TRUE(first.gimbal_lock) << s << " " << beta;
      EXPECT_EQ(first.angles, first_explicit.angles);  // zero_first is the default
      EXPECT_EQ(first.angles[0], 0.0) << s;
      EXPECT_EQ(third.angles[2], 0.0) << s;
      EXPECT_EQ(first.angles[1], beta) << s;
      EXPECT_LE(angles_error(s, a, first.angles), 4 * eps) << s;
      EXPECT_LE(angles_error(s, a, third.angles), 4 * eps) << s;
      // The free combination: for Tait–Bryan at +π/2 and proper at 0 only the sum/difference
      // of the outer angles matters; the zeroed angle's partner carries all of it.
      EXPECT_NE(first.angles[2], 0.0);
      EXPECT_NE(third.angles[0], 0.0);
    }
  }
}

// =======================================================================================
// Degree helpers, rpy, lock distance.

TEST(Angles, DegreeHelpers) {
  EXPECT_EQ(rotkit::deg_to_rad(90.0), ref::half_pi_d);
  EXPECT_EQ(rotkit::deg_to_rad(180.0), ref::pi_d);
  EXPECT_EQ(rotkit::deg_to_rad(-45.0), -ref::pi_d / 4);
  EXPECT_EQ(rotkit::deg_to_rad(0.0), 0.0);
  EXPECT_EQ(rotkit::rad_to_deg(ref::pi_d), 180.0);
  EXPECT_EQ(rotkit::rad_to_deg(ref::half_pi_d), 90.0);
  ref::Rng rng(621);
  for (int n = 0; n < 500; ++n) {
    const double deg = rng.uniform(-720, 720);
    const ld e = static_cast<ld>(deg) * ref::pi / 180;
    EXPECT_LE(std::fabs(rotkit::deg_to_rad_linear(deg) - e), std::fabs(e) * eps / 2 + 1e-300) << deg;  // correctly rounded
    // deg_to_rad reduces modulo 360° first (exact: fmod), then rounds once.
    const ld er = static_cast<ld>(std::fmod(deg, 360.0)) * ref::pi / 180;
    EXPECT_LE(std::fabs(rotkit::deg_to_rad(deg) - er), std::fabs(er) * eps / 2 + 1e-300) << deg;
    const double rad = rng.uniform(-10, 10);
    EXPECT_LE(std::fabs(rotkit::rad_to_deg(rad) - static_cast<ld>(rad) * 180 / ref::pi), std::fabs(rad) * 180 / ref::pi * eps);
  }
  EXPECT_NEAR(rotkit::deg_to_rad(90.0f), static_cast<float>(ref::pi / 2), 0);
  EXPECT_EQ(rotkit::rad_to_deg(rotkit::deg_to_rad(30.0L)), 30.0L);
  EXPECT_EQ(rotkit::pi<double>(), ref::pi_d);
  EXPECT_EQ(rotkit::pi<float>(), static_cast<float>(ref::pi));
  EXPECT_EQ(rotkit::pi<long double>(), ref::pi);
}

TEST(Angles, WrapToPi) {
  EXPECT_EQ(rotkit::wrap_to_pi(1.0), 1.0);
  EXPECT_EQ(rotkit::wrap_to_pi(ref::pi_d), ref::pi_d);
  EXPECT_EQ(rotkit::wrap_to_pi(-ref::pi_d), ref::pi_d);  // (−π, π]
  EXPECT_FALSE(std::signbit(rotkit::wrap_to_pi(-0.0)));
  ref::Rng rng(622);
  for (int n = 0; n < 500; ++n) {
    const double a = rng.uniform(-100, 100);
    const double w = rotkit::wrap_to_pi(a);
    EXPECT_GT(w, -ref::pi_d);
    EXPECT_LE(w, ref::pi_d);
    EXPECT_LE(ref::angle_diff(w, a), 2 * eps * std::fmax(1.0, std::fabs(a) / 8)) << a;
  }
  // Huge arguments: the residue agrees with the (exactly reduced) libm sine and cosine.
  const double big = rotkit::wrap_to_pi(1e300);
  EXPECT_NEAR(std::sin(big), std::sin(1e300), 4 * eps);
  EXPECT_NEAR(std::cos(big), std::cos(1e300), 4 * eps);
}

TEST(Euler, RollPitchYaw) {
  ref::Rng rng(623);
  for (int n = 0; n < 200; ++n) {
    const double roll = rng.angle(), pitch = rng.uniform(-1.5, 1.5), yaw = rng.angle();
    const RotationMatrixd R = rotkit::rpy(roll, pitch, yaw);
    // rpy(roll, pitch, yaw) = Rz(yaw) Ry(pitch) Rx(roll).
    const ref::Mat3 E = ref::axis_matrix(2, yaw) * ref::axis_matrix(1, pitch) * ref::axis_matrix(0, roll);
    EXPECT_LE(ref::rotation_error(E, R.matrix()), 4 * eps);
    const auto s = rotkit::to_rpy(R);
    EXPECT_FALSE(s.gimbal_lock);
    EXPECT_LE(ref::angle_diff(s.roll, roll), (4 + 4 / std::cos(pitch)) * eps);
    EXPECT_LE(std::fabs(s.pitch - pitch), 4 * eps);
    EXPECT_LE(ref::angle_diff(s.yaw, yaw), (4 + 4 / std::cos(pitch)) * eps);
    // The alternate, with its angles named the same way.
    const ref::Mat3 A = ref::axis_matrix(2, s.alternate.yaw) * ref::axis_matrix(1, s.alternate.pitch) *
                        ref::axis_matrix(0, s.alternate.roll);
    EXPECT_LE(ref::rotation_error(E, A), 8 * eps);
    const auto z = rotkit::euler_from_rotation_matrix(R, EulerSequence("ZYX"));
    EXPECT_EQ(s.vector(), V3(z.angles[2], z.angles[1], z.angles[0]));
    EXPECT_EQ(s.alternate.vector(), V3(z.alternate[2], z.alternate[1], z.alternate[0]));
    // rpy() of the named angles reproduces the rotation, for both solutions.
    EXPECT_LE(ref::rotation_error(E, rotkit::rpy(s).matrix()), 8 * eps);
    EXPECT_LE(ref::rotation_error(E, rotkit::rpy(s.alternate).matrix()), 8 * eps);
    // The quaternion overload is the direct "ZYX" quaternion extraction, named.
    const auto q = rotkit::UnitQuaterniond::from_rotation_matrix(R);
    const auto sq = rotkit::to_rpy(q);
    const auto zq = rotkit::euler_from_quaternion(q, EulerSequence("ZYX"));
    EXPECT_EQ(sq.vector(), V3(zq.angles[2], zq.angles[1], zq.angles[0]));
    EXPECT_EQ(sq.alternate.vector(), V3(zq.alternate[2], zq.alternate[1], zq.alternate[0]));
    EXPECT_EQ(sq.gimbal_lock, zq.gimbal_lock);
  }
  // rpy with the zero_third policy at lock: roll (the third angle of "ZYX") zero.
  const auto t = rotkit::to_rpy(rotkit::rpy(0.3, ref::half_pi_d, 0.2), GimbalLockPolicy::zero_third);
  EXPECT_TRUE(t.gimbal_lock);
  EXPECT_EQ(t.roll, 0.0);
  EXPECT_NEAR(t.yaw, 0.2 - 0.3, 4 * eps);
  // The alternate at lock is the other policy's solution (yaw zero).
  EXPECT_EQ(t.alternate.yaw, 0.0);
  const auto tq = rotkit::to_rpy(rotkit::UnitQuaterniond::from_rotation_matrix(rotkit::rpy(0.3, ref::half_pi_d, 0.2)),
                                 GimbalLockPolicy::zero_third);
  EXPECT_TRUE(tq.gimbal_lock);
  EXPECT_EQ(tq.roll, 0.0);
  EXPECT_NEAR(tq.yaw, 0.2 - 0.3, 4 * eps);
}

TEST(Euler, LockDistance) {
  const EulerSequence zyx("ZYX"), zxz("ZXZ");
  ref::Rng rng(624);
  for (int k = 1; k <= 15; ++k) {
    const ld h = std::pow(10.0L, -k);
    for (double beta : {static_cast<double>(ref::pi / 2 - h), static_cast<double>(-ref::pi / 2 + h),
                        static_cast<double>(ref::pi / 2 + h)}) {
      const double got = rotkit::euler_lock_distance(zyx, V3(rng.angle(), beta, rng.angle()));
      EXPECT_LE(std::fabs(got - ref::lock_distance("ZYX", beta)), eps * ref::lock_distance("ZYX", beta) + 1e-32) << beta;
    }
    for (double beta : {static_cast<double>(h), static_cast<double>(ref::pi - h), static_cast<double>(-h)}) {
      const double got = rotkit::euler_lock_distance(zxz, V3(rng.angle(), beta, rng.angle()));
      EXPECT_LE(std::fabs(got - ref::lock_distance("ZXZ", beta)), eps * ref::lock_distance("ZXZ", beta) + 1e-32) << beta;
    }
  }
  EXPECT_EQ(rotkit::euler_lock_distance(zxz, V3(1, 0, 2)), 0.0);
  EXPECT_NEAR(rotkit::euler_lock_distance(zyx, V3(0, 0, 0)), ref::half_pi_d, eps);
  EXPECT_NEAR(rotkit::euler_lock_distance(zxz, V3(0, ref::half_pi_d, 0)), ref::half_pi_d, eps);
}

// float and long double: the same conversions with bounds scaled to their eps.
TEST(Euler, FloatAndLongDouble) {
  const float ef = std::numeric_limits<float>::epsilon();
  const ld el = std::numeric_limits<ld>::epsilon();
  ref::Rng rng(625);
  for (const std::string& s : ref::all_sequences()) {
    const EulerSequence seq(s);
    const bool proper = ref::parse(s).proper();
    const V3 a(rng.angle(), proper ? rng.uniform(0.2, 2.9) : rng.uniform(-1.3, 1.3), rng.angle());
    const Eigen::Vector3f af = a.cast<float>();
    const V3 ad = af.cast<double>();  // the float inputs, exactly
    const auto Rf = rotkit::euler_to_rotation_matrix(seq, af);
    const auto qf = rotkit::euler_to_quaternion(seq, af);
    EXPECT_LE(ref::rotation_error(ref::euler_matrix(s, ad), Rf.matrix()), 4 * ef) << s;
    EXPECT_LE(ref::quat_error(ref::euler_quat(s, ad), qf.coeffs_wxyz()), 4 * ef) << s;
    EXPECT_LE(angles_error(s, ad, rotkit::euler_from_rotation_matrix(Rf, seq).angles.cast<double>()), 8 * ef) << s;
    EXPECT_LE(angles_error(s, ad, rotkit::euler_from_quaternion(qf, seq).angles.cast<double>()), 8 * ef) << s;

    const ref::Vec3 al = a.cast<ld>();
    const auto Rl = rotkit::euler_to_rotation_matrix(seq, al);
    const auto ql = rotkit::euler_to_quaternion(seq, al);
    const ref::Mat3 El = ref::euler_matrix(s, a);  // the same double angles
    EXPECT_LE(ref::rotation_error(El, Rl.matrix()), 8 * el) << s;
    EXPECT_LE(ref::quat_error(ref::euler_quat(s, a), ql.coeffs_wxyz()), 8 * el) << s;
    const auto sl = rotkit::euler_from_rotation_matrix(Rl, seq);
    const auto sq = rotkit::euler_from_quaternion(ql, seq);
    for (int k = 0; k < 3; ++k) {
      EXPECT_LE(ref::angle_diff(sl.angles[k], al[k]), 64 * el) << s;
      EXPECT_LE(ref::angle_diff(sq.angles[k], al[k]), 64 * el) << s;
    }
    EXPECT_LE(rotkit::euler_lock_distance(seq, al), 4.0L);
  }
  EXPECT_TRUE(rotkit::euler_from_rotation_matrix(rotkit::rpy(0.1f, rotkit::deg_to_rad(90.0f), 0.2f),
                                                 EulerSequence("ZYX")).gimbal_lock);
  EXPECT_TRUE(rotkit::to_rpy(rotkit::rpy(0.1L, rotkit::deg_to_rad(90.0L), 0.2L)).gimbal_lock);
}

}  // namespace
