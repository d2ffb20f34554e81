// Tests for include/rotkit/euler_rates.hpp: Euler rates ↔ angular velocity for all 24
// conventions (CONVENTIONS §2–3).
//
// References:
//  - the lecture's intrinsic ZYX formulas, written out here as closed forms (CONVENTIONS §3);
//  - for every convention, ω recovered from finite differences of the rotation R(Θ(t)) along a
//    smooth Euler-angle trajectory, computed in long double (4th-order central stencil), so the
//    reference is accurate to ~1e-15 and the comparison measures the double-precision code;
//  - properties: body ↔ fixed (ω_A = R ω_B), |det E| = sin(distance to the lock), intrinsic
//    a-b-c ≡ extrinsic c-b-a with the angles reversed, inverse round trips.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <rotkit/euler_rates.hpp>
#include <rotkit/rotkit.hpp>

#include "reference.hpp"

namespace {

using rotkit::EulerSequence;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using Vector3ld = Eigen::Matrix<long double, 3, 1>;
using Matrix3ld = Eigen::Matrix<long double, 3, 3>;

constexpr double kPi = 3.14159265358979323846;

// The API names the frame (…_body / …_fixed); the tests that loop over both frames pick the
// function here.
enum class Frame { body, fixed };
template <typename T>
using V3 = Eigen::Matrix<T, 3, 1>;
template <typename T>
Eigen::Matrix<T, 3, 3> rate_matrix(const EulerSequence& s, const V3<T>& a, Frame f) {
  return f == Frame::body ? rotkit::euler_rate_matrix_body<T>(s, a) : rotkit::euler_rate_matrix_fixed<T>(s, a);
}
template <typename T>
Eigen::Matrix<T, 3, 3> rate_matrix_derivative(const EulerSequence& s, const V3<T>& a, const V3<T>& r, Frame f) {
  return f == Frame::body ? rotkit::euler_rate_matrix_derivative_body<T>(s, a, r)
                          : rotkit::euler_rate_matrix_derivative_fixed<T>(s, a, r);
}
template <typename T>
V3<T> velocity_from_rates(const EulerSequence& s, const V3<T>& a, const V3<T>& r, Frame f) {
  return f == Frame::body ? rotkit::angular_velocity_from_euler_rates_body<T>(s, a, r)
                          : rotkit::angular_velocity_from_euler_rates_fixed<T>(s, a, r);
}
template <typename T>
V3<T> acceleration_from_euler(const EulerSequence& s, const V3<T>& a, const V3<T>& r, const V3<T>& rr, Frame f) {
  return f == Frame::body ? rotkit::angular_acceleration_from_euler_body<T>(s, a, r, rr)
                          : rotkit::angular_acceleration_from_euler_fixed<T>(s, a, r, rr);
}
template <typename T>
V3<T> rates_from_velocity(const EulerSequence& s, const V3<T>& a, const V3<T>& w, Frame f) {
  return f == Frame::body ? rotkit::euler_rates_from_angular_velocity_body<T>(s, a, w)
                          : rotkit::euler_rates_from_angular_velocity_fixed<T>(s, a, w);
}
template <typename T>
rotkit::EulerRateResult<T> rates_from_velocity_status(const EulerSequence& s, const V3<T>& a, const V3<T>& w, Frame f) {
  return f == Frame::body ? rotkit::euler_rates_from_angular_velocity_body_status<T>(s, a, w)
                          : rotkit::euler_rates_from_angular_velocity_fixed_status<T>(s, a, w);
}
template <typename T>
V3<T> accelerations_from_acceleration(const EulerSequence& s, const V3<T>& a, const V3<T>& r, const V3<T>& al, Frame f) {
  return f == Frame::body ? rotkit::euler_accelerations_from_angular_acceleration_body<T>(s, a, r, al)
                          : rotkit::euler_accelerations_from_angular_acceleration_fixed<T>(s, a, r, al);
}
template <typename T>
rotkit::EulerRateResult<T> accelerations_from_acceleration_status(const EulerSequence& s, const V3<T>& a, const V3<T>& r,
                                                                  const V3<T>& al, Frame f) {
  return f == Frame::body ? rotkit::euler_accelerations_from_angular_acceleration_body_status<T>(s, a, r, al)
                          : rotkit::euler_accelerations_from_angular_acceleration_fixed_status<T>(s, a, r, al);
}

// Random angles at least `margin` radians from the lock of `seq` (middle angle in range).
Vector3d random_angles(std::mt19937& rng, const EulerSequence& seq, double margin) {
  std::uniform_real_distribution<double> outer(-kPi, kPi);
  const double lo = seq.is_tait_bryan() ? -kPi / 2 + margin : margin;
  const double hi = seq.is_tait_bryan() ? kPi / 2 - margin : kPi - margin;
  std::uniform_real_distribution<double> mid(lo, hi);
  return Vector3d(outer(rng), mid(rng), outer(rng));
}

Vector3d random_vector(std::mt19937& rng, double s) {
  std::uniform_real_distribution<double> u(-s, s);
  return Vector3d(u(rng), u(rng), u(rng));
}

// A quadratic Euler-angle trajectory Θ(t) = Θ0 + Θ̇0 t + ½ Θ̈0 t², in long double.
struct Trajectory {
  Vector3d th0, thd0, thdd0;
  Vector3ld angles(long double t) const {
    return th0.cast<long double>() + thd0.cast<long double>() * t + thdd0.cast<long double>() * (t * t / 2);
  }
};

Matrix3ld R_ld(const EulerSequence& seq, const Vector3ld& a) {
  return rotkit::euler_to_rotation_matrix<long double>(seq, a).matrix();
}

// dR/dt at t = 0 (4th-order central difference, long double) and ω_B, ω_A from it.
struct FdOmega {
  Vector3ld w_B, w_A;
};
FdOmega fd_omega(const EulerSequence& seq, const Trajectory& tr, long double t) {
  const long double h = 1e-4L;
  const auto R = [&](long double s) { return R_ld(seq, tr.angles(s)); };
  const Matrix3ld Rd = (-R(t + 2 * h) + 8 * R(t + h) - 8 * R(t - h) + R(t - 2 * h)) / (12 * h);
  const Matrix3ld R0 = R(t);
  const Matrix3ld SB = R0.transpose() * Rd, SA = Rd * R0.transpose();
  return {Vector3ld(SB(2, 1) - SB(1, 2), SB(0, 2) - SB(2, 0), SB(1, 0) - SB(0, 1)) / 2,
          Vector3ld(SA(2, 1) - SA(1, 2), SA(0, 2) - SA(2, 0), SA(1, 0) - SA(0, 1)) / 2};
}

// ----------------------------------------------------------------------------------------
// The lecture's closed forms, intrinsic ZYX (ψ, θ, φ) (CONVENTIONS §3)

TEST(EulerRatesZYX, ForwardMapIsTheLectureClosedForm) {
  std::mt19937 rng(11);
  const EulerSequence zyx("ZYX");
  for (int n = 0; n < 200; ++n) {
    const Vector3d a = random_angles(rng, zyx, 0.01), r = random_vector(rng, 2);
    const double psi_d = r[0], th_d = r[1], phi_d = r[2], th = a[1], phi = a[2];
    const Vector3d w_expected(phi_d - psi_d * std::sin(th),                                   //
                              psi_d * std::cos(th) * std::sin(phi) + th_d * std::cos(phi),    //
                              psi_d * std::cos(th) * std::cos(phi) - th_d * std::sin(phi));
    const Vector3d w = rotkit::angular_velocity_from_euler_rates_body(zyx, a, r);
    EXPECT_LE((w - w_expected).norm(), 1e-15 * 8) << "angles " << a.transpose();
  }
}

TEST(EulerRatesZYX, InverseMapIsTheLectureClosedForm) {
  std::mt19937 rng(12);
  const EulerSequence zyx("ZYX");
  for (int n = 0; n < 200; ++n) {
    const Vector3d a = random_angles(rng, zyx, 0.05), w = random_vector(rng, 2);
    const double th = a[1], phi = a[2];
    const double phi_d = w[0] + w[1] * std::sin(phi) * std::tan(th) + w[2] * std::cos(phi) * std::tan(th);
    const double th_d = w[1] * std::cos(phi) - w[2] * std::sin(phi);
    const double psi_d = (w[1] * std::sin(phi) + w[2] * std::cos(phi)) / std::cos(th);
    const Vector3d rates = rotkit::euler_rates_from_angular_velocity_body(zyx, a, w);
    EXPECT_LE((rates - Vector3d(psi_d, th_d, phi_d)).norm(), 1e-13) << "angles " << a.transpose();
  }
}

TEST(EulerRatesZYX, SingularAtOddMultiplesOfHalfPi) {
  const EulerSequence zyx("ZYX");
  const Vector3d w(0.1, 0.2, 0.3);
  for (double th : {kPi / 2, -kPi / 2, 3 * kPi / 2, -5 * kPi / 2}) {
    EXPECT_TRUE(rotkit::is_euler_rate_singular(zyx, Vector3d(0.3, th, -0.2))) << th;
    EXPECT_THROW(rotkit::euler_rates_from_angular_velocity_body(zyx, Vector3d(0.3, th, -0.2), w),
                 rotkit::singular_configuration)
        << th;
  }
  EXPECT_FALSE(rotkit::is_euler_rate_singular(zyx, Vector3d(0.3, kPi, -0.2)));  // θ = π is no lock for ZYX
}

// ----------------------------------------------------------------------------------------
// Every convention against finite differences of the rotation

TEST(EulerRatesAll24, ForwardMapMatchesFiniteDifferencesInBothFrames) {
  std::mt19937 rng(13);
  double worst_B = 0, worst_A = 0;
  std::string worst_seq;
  for (const EulerSequence& seq : EulerSequence::all()) {
    for (int n = 0; n < 40; ++n) {
      Trajectory tr{random_angles(rng, seq, 0.05), random_vector(rng, 1.5), random_vector(rng, 1.0)};
      const FdOmega ref = fd_omega(seq, tr, 0);
      const Vector3d w_B = rotkit::angular_velocity_from_euler_rates_body(seq, tr.th0, tr.thd0);
      const Vector3d w_A = rotkit::angular_velocity_from_euler_rates_fixed(seq, tr.th0, tr.thd0);
      const double eB = (w_B.cast<long double>() - ref.w_B).norm(), eA = (w_A.cast<long double>() - ref.w_A).norm();
      if (eB > worst_B) worst_B = eB, worst_seq = seq.to_string();
      worst_A = std::max(worst_A, eA);
      ASSERT_LE(eB, 1e-13) << seq.to_string() << " angles " << tr.th0.transpose();
      ASSERT_LE(eA, 1e-13) << seq.to_string() << " angles " << tr.th0.transpose();
    }
  }
  std::printf("[ measured ] worst |ω_analytic − ω_fd|: body %.3g (%s), fixed %.3g rad/s\n", worst_B, worst_seq.c_str(),
              worst_A);
}

TEST(EulerRatesAll24, BodyAndFixedAreRelatedByTheRotation) {
  std::mt19937 rng(14);
  for (const EulerSequence& seq : EulerSequence::all()) {
    for (int n = 0; n < 20; ++n) {
      const Vector3d a = random_angles(rng, seq, 0.0);
      const Matrix3d R = rotkit::euler_to_rotation_matrix(seq, a).matrix();
      const Matrix3d EB = rotkit::euler_rate_matrix_body(seq, a);
      const Matrix3d EA = rotkit::euler_rate_matrix_fixed(seq, a);
      EXPECT_LE((EA - R * EB).cwiseAbs().maxCoeff(), 1e-15 * 4) << seq.to_string();
      // |det E| = sin(distance to the lock), in both frames.
      const double s = std::sin(rotkit::euler_rate_lock_distance(seq, a));
      EXPECT_NEAR(std::fabs(EB.determinant()), s, 1e-15 * 4) << seq.to_string();
      EXPECT_NEAR(std::fabs(EA.determinant()), s, 1e-15 * 4) << seq.to_string();
    }
  }
}

TEST(EulerRatesAll24, IntrinsicEqualsReversedExtrinsic) {
  // R_intrinsic abc(α, β, γ) = R_extrinsic cba(γ, β, α) (CONVENTIONS §2): same rotation, same ω,
  // so E's columns appear in reversed order.
  std::mt19937 rng(15);
  for (const EulerSequence& seq : EulerSequence::all()) {
    const Vector3d a = random_angles(rng, seq, 0.0);
    const Vector3d ar(a[2], a[1], a[0]);
    for (Frame f : {Frame::body, Frame::fixed}) {
      const Matrix3d E = rate_matrix(seq, a, f);
      const Matrix3d Er = rate_matrix(seq.reversed(), ar, f);
      EXPECT_LE((E.col(0) - Er.col(2)).norm() + (E.col(1) - Er.col(1)).norm() + (E.col(2) - Er.col(0)).norm(), 1e-15 * 4)
          << seq.to_string();
    }
  }
}

TEST(EulerRatesAll24, InverseRoundTripsAwayFromTheLock) {
  std::mt19937 rng(16);
  for (const EulerSequence& seq : EulerSequence::all()) {
    for (int n = 0; n < 30; ++n) {
      const Vector3d a = random_angles(rng, seq, 1e-3), rates = random_vector(rng, 2);
      for (Frame f : {Frame::body, Frame::fixed}) {
        const Vector3d w = velocity_from_rates(seq, a, rates, f);
        const Vector3d back = rates_from_velocity(seq, a, w, f);
        // Condition number of E ~ 1/sin(distance) <= 1e3.
        EXPECT_LE((back - rates).norm(), 2e-12) << seq.to_string() << " " << a.transpose();
        const auto st = rates_from_velocity_status(seq, a, w, f);
        EXPECT_TRUE(st.ok);
        EXPECT_EQ(st.value, back);
      }
    }
  }
}

// ----------------------------------------------------------------------------------------
// Second order

TEST(EulerRatesAll24, EdotAndAngularAccelerationMatchFiniteDifferences) {
  std::mt19937 rng(17);
  double worst = 0;
  for (const EulerSequence& seq : EulerSequence::all()) {
    for (int n = 0; n < 10; ++n) {
      const Trajectory tr{random_angles(rng, seq, 0.1), random_vector(rng, 1.5), random_vector(rng, 1.0)};
      for (Frame f : {Frame::body, Frame::fixed}) {
        // Ė by central differences of E(Θ(t)); α by central differences of ω(t) = E Θ̇(t).
        const double h = 1e-4;
        const auto E_at = [&](double t) {
          return rate_matrix(seq, Vector3d(tr.angles(t).cast<double>()), f);
        };
        const auto w_at = [&](double t) {
          const Vector3d thd = tr.thd0 + tr.thdd0 * t;
          return Vector3d(E_at(t) * thd);
        };
        const Matrix3d Ed_fd = (-E_at(2 * h) + 8 * E_at(h) - 8 * E_at(-h) + E_at(-2 * h)) / (12 * h);
        const Vector3d al_fd = (-w_at(2 * h) + 8 * w_at(h) - 8 * w_at(-h) + w_at(-2 * h)) / (12 * h);
        const Matrix3d Ed = rate_matrix_derivative(seq, tr.th0, tr.thd0, f);
        const Vector3d al = acceleration_from_euler(seq, tr.th0, tr.thd0, tr.thdd0, f);
        EXPECT_LE((Ed - Ed_fd).cwiseAbs().maxCoeff(), 1e-10) << seq.to_string();
        EXPECT_LE((al - al_fd).norm(), 1e-10) << seq.to_string();
        worst = std::max(worst, (al - al_fd).norm());
        // Inverse: Θ̈ = E⁻¹ (α − Ė Θ̇).
        const Vector3d thdd = accelerations_from_acceleration(seq, tr.th0, tr.thd0, al, f);
        EXPECT_LE((thdd - tr.thdd0).norm(), 1e-12) << seq.to_string();
      }
    }
  }
  std::printf("[ measured ] worst |α_analytic − α_fd| = %.3g rad/s²\n", worst);
}

TEST(EulerRates, AngularAccelerationIsTheSameVectorInBothFrames) {
  // α_A = R α_B (ω_A × ω_A = 0), checked with the Ė terms, which differ between frames.
  std::mt19937 rng(18);
  for (const EulerSequence& seq : EulerSequence::all()) {
    const Vector3d a = random_angles(rng, seq, 0.1), r = random_vector(rng, 2), rr = random_vector(rng, 2);
    const Vector3d aB = rotkit::angular_acceleration_from_euler_body(seq, a, r, rr);
    const Vector3d aA = rotkit::angular_acceleration_from_euler_fixed(seq, a, r, rr);
    EXPECT_LE((aA - rotkit::euler_to_rotation_matrix(seq, a) * aB).norm(), 1e-14) << seq.to_string();
  }
}

// ----------------------------------------------------------------------------------------
// The singularity

TEST(EulerRatesAll24, AtGimbalLockTheInverseRefusesWithAClearMessageOrStatus) {
  for (const EulerSequence& seq : EulerSequence::all()) {
    const double lock = seq.is_tait_bryan() ? kPi / 2 : 0.0;
    for (double beta : {lock, -lock, seq.is_tait_bryan() ? -kPi / 2 : kPi, lock + 1e-9}) {
      const Vector3d a(0.4, beta, -1.0), w(0.3, -0.2, 0.1);
      for (Frame f : {Frame::body, Frame::fixed}) {
        try {
          rates_from_velocity(seq, a, w, f);
          FAIL() << seq.to_string() << " beta " << beta << ": no exception at gimbal lock";
        } catch (const rotkit::singular_configuration& e) {
          const std::string m = e.what();
          EXPECT_NE(m.find("gimbal lock"), std::string::npos) << m;
          EXPECT_NE(m.find(seq.to_string()), std::string::npos) << m;
          EXPECT_NE(m.find("tolerance 1.4901161193847656e-08"), std::string::npos) << m;
          EXPECT_NE(m.find("quaternion"), std::string::npos) << m;
        }
        const auto st = rates_from_velocity_status(seq, a, w, f);
        EXPECT_FALSE(st.ok);
        EXPECT_EQ(st.value, Vector3d::Zero());
        EXPECT_LE(st.lock_distance, 1.1e-9);
        EXPECT_EQ(st.tolerance, std::sqrt(2.220446049250313e-16));
        EXPECT_THROW(accelerations_from_acceleration(seq, a, w, w, f),
                     rotkit::singular_configuration);
        EXPECT_FALSE(accelerations_from_acceleration_status(seq, a, w, w, f).ok);
        // The forward map is defined at the lock.
        EXPECT_TRUE(velocity_from_rates(seq, a, w, f).allFinite());
      }
    }
  }
}

TEST(EulerRatesAll24, JustOutsideTheToleranceTheRatesAreFiniteAndExactlyInvertible) {
  for (const EulerSequence& seq : EulerSequence::all()) {
    const double lock = seq.is_tait_bryan() ? kPi / 2 : 0.0;
    const Vector3d a(0.4, lock - (seq.is_tait_bryan() ? 1e-6 : -1e-6), -1.0), w(0.3, -0.2, 0.1);
    ASSERT_NEAR(rotkit::euler_rate_lock_distance(seq, a), 1e-6, 1e-15);
    const Vector3d r = rotkit::euler_rates_from_angular_velocity_body(seq, a, w);
    EXPECT_TRUE(r.allFinite());
    EXPECT_GT(r.norm(), 1e3);  // ~|ω⊥| / 1e-6: the rates blow up near the lock
    EXPECT_LE((rotkit::euler_rate_matrix_body(seq, a) * r - w).norm(), 1e-9) << seq.to_string();
  }
}

TEST(EulerRates, CustomToleranceAndQuery) {
  const EulerSequence zyx("ZYX");
  const Vector3d a(0, kPi / 2 - 0.005, 0), w(0, 0, 1);
  EXPECT_NEAR(rotkit::euler_rate_lock_distance(zyx, a), 0.005, 1e-15);
  EXPECT_FALSE(rotkit::is_euler_rate_singular(zyx, a));
  EXPECT_TRUE(rotkit::is_euler_rate_singular(zyx, a, 0.008));  // Drake's 0.46° margin
  EXPECT_THROW(rotkit::euler_rates_from_angular_velocity_body(zyx, a, w, 0.008),
               rotkit::singular_configuration);
  // ψ̇ = ωz cos φ / cos θ = 1 / sin(0.005).
  EXPECT_NEAR(rotkit::euler_rates_from_angular_velocity_body(zyx, a, w)[0], 1 / std::sin(0.005), 1e-9);
}

TEST(EulerRates, HugeInputsNeverGiveInfOrNaN) {
  const EulerSequence zyx("ZYX");
  const Vector3d a(0, kPi / 2 - 1e-6, 0), w(0, 1e305, 1e305);
  const auto st = rotkit::euler_rates_from_angular_velocity_body_status(zyx, a, w);
  EXPECT_FALSE(st.ok);
  EXPECT_TRUE(st.value.allFinite());
  try {
    rotkit::euler_rates_from_angular_velocity_body(zyx, a, w);
    FAIL();
  } catch (const rotkit::singular_configuration& e) {
    EXPECT_NE(std::string(e.what()).find("overflow"), std::string::npos) << e.what();
  }
}

// The status variants tell an overflow away from the lock from the lock itself (the Python
// module reports them as different statuses), for both maps and both frames.
TEST(EulerRates, OverflowIsReportedAsOverflowNotAsTheLock) {
  const EulerSequence zyx("ZYX");
  const Vector3d near_lock(0, kPi / 2 - 1e-7, 0), w(1e308, 0, 1e308);
  for (const auto& r : {rotkit::euler_rates_from_angular_velocity_body_status(zyx, near_lock, w),
                        rotkit::euler_rates_from_angular_velocity_fixed_status(zyx, near_lock, w),
                        rotkit::euler_accelerations_from_angular_acceleration_body_status(zyx, near_lock,
                                                                                          Vector3d::Zero(), w)}) {
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(r.overflow);
    EXPECT_TRUE(r.value.allFinite());
  }
  const Vector3d at_lock(0, kPi / 2, 0);
  const auto r = rotkit::euler_rates_from_angular_velocity_body_status(zyx, at_lock, w);
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.overflow);
  const auto ok = rotkit::euler_rates_from_angular_velocity_body_status(zyx, Vector3d(0, 0.3, 0), Vector3d(0, 0, 1));
  EXPECT_TRUE(ok.ok);
  EXPECT_FALSE(ok.overflow);
  const std::string msg = ref::thrown_message<rotkit::singular_configuration>(
      [&] { rotkit::euler_rates_from_angular_velocity_body(zyx, near_lock, w); });
  EXPECT_TRUE(ref::contains(msg, "the Euler rates overflow the scalar type")) << msg;
}

// The lock tolerance is an angle >= 0: a NaN used to switch the lock guard off (every distance
// compares false against it), a negative one refused nothing. Every function taking tol.
TEST(EulerRates, ToleranceMustBeAFiniteNonNegativeAngle) {
  const EulerSequence zyx("ZYX");
  const Vector3d at_lock(0, kPi / 2, 0), w(0, 0, 1);
  const double inf = std::numeric_limits<double>::infinity();
  for (const double tol : {std::numeric_limits<double>::quiet_NaN(), -1e-3, -1e-300, inf, -inf}) {
    const std::string msg = ref::thrown_message<rotkit::invalid_input>(
        [&] { rotkit::euler_rates_from_angular_velocity_body(zyx, at_lock, w, tol); });
    EXPECT_TRUE(ref::contains(msg, "rotkit::euler_rates_from_angular_velocity_body: the gimbal-lock tolerance tol = "))
        << msg;
    EXPECT_TRUE(ref::contains(msg, "must be a finite angle >= 0")) << msg;
    EXPECT_THROW(rotkit::euler_rates_from_angular_velocity_fixed(zyx, at_lock, w, tol), rotkit::invalid_input);
    EXPECT_THROW(rotkit::euler_rates_from_angular_velocity_body_status(zyx, at_lock, w, tol), rotkit::invalid_input);
    EXPECT_THROW(rotkit::euler_rates_from_angular_velocity_fixed_status(zyx, at_lock, w, tol), rotkit::invalid_input);
    EXPECT_THROW(rotkit::euler_accelerations_from_angular_acceleration_body(zyx, at_lock, w, w, tol),
                 rotkit::invalid_input);
    EXPECT_THROW(rotkit::euler_accelerations_from_angular_acceleration_fixed(zyx, at_lock, w, w, tol),
                 rotkit::invalid_input);
    EXPECT_THROW(rotkit::euler_accelerations_from_angular_acceleration_body_status(zyx, at_lock, w, w, tol),
                 rotkit::invalid_input);
    EXPECT_THROW(rotkit::is_euler_rate_singular(zyx, at_lock, tol), rotkit::invalid_input);
  }
  // 0 is a tolerance (only the exact lock is refused).
  EXPECT_NO_THROW(rotkit::euler_rates_from_angular_velocity_body(zyx, Vector3d(0, kPi / 2 - 1e-9, 0), w, 0.0));
}

TEST(EulerRates, NonFiniteInputIsAnInputErrorNotAStatus) {
  const EulerSequence s("zxz");
  EXPECT_THROW(rotkit::euler_rate_matrix_body(s, Vector3d(0, NAN, 0)), rotkit::non_finite_input);
  EXPECT_THROW(rotkit::angular_velocity_from_euler_rates_fixed(s, Vector3d(0, 1, 0), Vector3d(INFINITY, 0, 0)),
               rotkit::non_finite_input);
  EXPECT_THROW(rotkit::euler_rates_from_angular_velocity_body_status(s, Vector3d(0, 1, 0), Vector3d(0, NAN, 0)),
               rotkit::non_finite_input);
  EXPECT_THROW(rotkit::euler_accelerations_from_angular_acceleration_body(s, Vector3d(0, 1, 0), Vector3d(0, 0, 0),
                                                                     Vector3d(0, 0, NAN)),
               rotkit::non_finite_input);
}

TEST(EulerRates, FloatWorksWithItsOwnTolerance) {
  const EulerSequence zyx("ZYX");
  const Eigen::Vector3f a(0.1f, 0.2f, 0.3f), r(0.5f, -0.25f, 1.0f);
  const Eigen::Vector3f w = rotkit::angular_velocity_from_euler_rates_body(zyx, a, r);
  EXPECT_LE((rotkit::euler_rates_from_angular_velocity_body(zyx, a, w) - r).norm(), 1e-5f);
  EXPECT_TRUE(rotkit::is_euler_rate_singular(zyx, Eigen::Vector3f(0, 1.5705f, 0)));  // within sqrt(eps_f) = 3.5e-4
}

TEST(EulerRates, LongDoubleAgreesWithDouble) {
  std::mt19937 rng(19);
  for (const EulerSequence& seq : EulerSequence::all()) {
    const Vector3d a = random_angles(rng, seq, 0.1), r = random_vector(rng, 2);
    for (Frame f : {Frame::body, Frame::fixed}) {
      const Matrix3ld El = rate_matrix<long double>(seq, a.cast<long double>(), f);
      EXPECT_LE((El.cast<double>() - rate_matrix(seq, a, f)).cwiseAbs().maxCoeff(), 1e-15 * 4);
      const Vector3ld wl = velocity_from_rates<long double>(seq, a.cast<long double>(),
                                                                                  r.cast<long double>(), f);
      const Vector3ld back = rates_from_velocity<long double>(seq, a.cast<long double>(), wl, f);
      EXPECT_LE((back - r.cast<long double>()).norm(), 1e-16L) << seq.to_string();
      EXPECT_TRUE(rate_matrix_derivative<long double>(seq, a.cast<long double>(), r.cast<long double>(), f)
                      .allFinite());
    }
  }
}

}  // namespace

namespace {

// The messages name the public function that was called, frame suffix included.
template <typename E, typename F>
std::string what_of(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "(nothing thrown)";
}

TEST(EulerRates, MessagesNameTheCalledFunction) {
  const EulerSequence zyx("ZYX");
  const Vector3d lock(0, kPi / 2, 0), ok(0.1, 0.2, 0.3), w(0.1, 0.2, 0.3), nan(0, NAN, 0);
  const auto starts = [](const std::string& m, const std::string& fn) { return m.rfind("rotkit::" + fn + ": ", 0) == 0; };
  using rotkit::non_finite_input;
  using rotkit::singular_configuration;
  EXPECT_TRUE(starts(what_of<singular_configuration>([&] { rotkit::euler_rates_from_angular_velocity_body(zyx, lock, w); }),
                     "euler_rates_from_angular_velocity_body"));
  EXPECT_TRUE(starts(what_of<singular_configuration>([&] { rotkit::euler_rates_from_angular_velocity_fixed(zyx, lock, w); }),
                     "euler_rates_from_angular_velocity_fixed"));
  EXPECT_TRUE(starts(what_of<singular_configuration>(
                         [&] { rotkit::euler_accelerations_from_angular_acceleration_body(zyx, lock, w, w); }),
                     "euler_accelerations_from_angular_acceleration_body"));
  EXPECT_TRUE(starts(what_of<singular_configuration>(
                         [&] { rotkit::euler_accelerations_from_angular_acceleration_fixed(zyx, lock, w, w); }),
                     "euler_accelerations_from_angular_acceleration_fixed"));
  EXPECT_TRUE(starts(what_of<non_finite_input>([&] { rotkit::euler_rate_matrix_body(zyx, nan); }), "euler_rate_matrix_body"));
  EXPECT_TRUE(starts(what_of<non_finite_input>([&] { rotkit::euler_rate_matrix_fixed(zyx, nan); }), "euler_rate_matrix_fixed"));
  EXPECT_TRUE(starts(what_of<non_finite_input>([&] { rotkit::euler_rate_matrix_derivative_body(zyx, ok, nan); }),
                     "euler_rate_matrix_derivative_body"));
  EXPECT_TRUE(starts(what_of<non_finite_input>([&] { rotkit::euler_rate_matrix_derivative_fixed(zyx, ok, nan); }),
                     "euler_rate_matrix_derivative_fixed"));
  EXPECT_TRUE(starts(what_of<non_finite_input>([&] { rotkit::angular_velocity_from_euler_rates_body(zyx, ok, nan); }),
                     "angular_velocity_from_euler_rates_body"));
  EXPECT_TRUE(starts(what_of<non_finite_input>([&] { rotkit::angular_velocity_from_euler_rates_fixed(zyx, ok, nan); }),
                     "angular_velocity_from_euler_rates_fixed"));
  // NaN rates: named after the called function, not the internal Ė it computes.
  EXPECT_TRUE(starts(what_of<non_finite_input>([&] { rotkit::angular_acceleration_from_euler_body(zyx, ok, nan, w); }),
                     "angular_acceleration_from_euler_body"));
  EXPECT_TRUE(starts(what_of<non_finite_input>([&] { rotkit::angular_acceleration_from_euler_fixed(zyx, ok, nan, w); }),
                     "angular_acceleration_from_euler_fixed"));
  EXPECT_TRUE(starts(what_of<non_finite_input>([&] { rotkit::euler_rates_from_angular_velocity_body_status(zyx, ok, nan); }),
                     "euler_rates_from_angular_velocity_body_status"));
  EXPECT_TRUE(starts(what_of<non_finite_input>([&] { rotkit::euler_rates_from_angular_velocity_fixed_status(zyx, ok, nan); }),
                     "euler_rates_from_angular_velocity_fixed_status"));
  EXPECT_TRUE(starts(what_of<non_finite_input>(
                         [&] { rotkit::euler_accelerations_from_angular_acceleration_body_status(zyx, ok, w, nan); }),
                     "euler_accelerations_from_angular_acceleration_body_status"));
  EXPECT_TRUE(starts(what_of<non_finite_input>(
                         [&] { rotkit::euler_accelerations_from_angular_acceleration_fixed_status(zyx, ok, w, nan); }),
                     "euler_accelerations_from_angular_acceleration_fixed_status"));
  // The singular_configuration parts are stored apart (two-argument form).
  try {
    rotkit::euler_rates_from_angular_velocity_body(zyx, lock, w);
  } catch (const singular_configuration& e) {
    EXPECT_EQ(e.function(), "euler_rates_from_angular_velocity_body");
    EXPECT_EQ(std::string(e.what()), "rotkit::" + e.function() + ": " + e.message());
  }
}

}  // namespace
