// Bad input by magnitude (docs/bad-input.md, "Magnitudes"; CONVENTIONS §6: nothing returns a silently wrong rotation
// or a non-finite number): results that overflow, huge angles in degrees and radians, axes
// accepted within tolerance, subnormal and huge axes, matrices whose MᵀM or determinant
// overflow or underflow. Each class is tried beyond the example that found it: every
// sequence, both frames, magnitudes from 1e3 to the largest double.
//
// The references are independent of rotkit: long double closed forms (reference.hpp) and,
// for lengths of long rotation vectors, binary128 (binary128.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include <rotkit/angles.hpp>
#include <rotkit/axis_angle.hpp>
#include <rotkit/errors.hpp>
#include <rotkit/euler.hpp>
#include <rotkit/euler_rates.hpp>
#include <rotkit/quaternion.hpp>
#include <rotkit/rotation_matrix.hpp>

#include "binary128.hpp"
#include "reference.hpp"

namespace {

using ref::contains;
using ref::eps;
using ref::ld;
using ref::thrown_message;
using rotkit::AxisAngled;
using rotkit::EulerSequence;
using rotkit::RotationMatrixd;
using rotkit::UnitQuaterniond;
using V3 = Eigen::Vector3d;
using M3 = Eigen::Matrix3d;
constexpr double dmax = std::numeric_limits<double>::max();

using f128 = binary128;

// ---------------------------------------------------------------------------------------
// 1. Results that overflow are refused (CONVENTIONS §3: the rate maps never return Inf/NaN).

TEST(Magnitudes, OverflowingRatesAreRefusedInEverySequenceAndFrame) {
  int refused = 0;
  for (const std::string& s : ref::all_sequences()) {
    const EulerSequence seq(s);
    for (const bool body : {true, false}) {
      const auto velocity = body ? rotkit::angular_velocity_from_euler_rates_body<double>
                                 : rotkit::angular_velocity_from_euler_rates_fixed<double>;
      const auto acceleration = body ? rotkit::angular_acceleration_from_euler_body<double>
                                     : rotkit::angular_acceleration_from_euler_fixed<double>;
      const auto derivative = body ? rotkit::euler_rate_matrix_derivative_body<double>
                                   : rotkit::euler_rate_matrix_derivative_fixed<double>;
      const std::string suffix = body ? "_body" : "_fixed";
      const V3 angles(0.3, -1.5, 0.7);
      for (const double big : {1.7e308, 1e308, 9e307}) {
        const V3 rates(big, -big, big);
        try {
          const V3 w = velocity(seq, angles, rates);
          EXPECT_TRUE(w.allFinite()) << s;
        } catch (const rotkit::invalid_input& e) {
          EXPECT_TRUE(contains(e.what(), "angular_velocity_from_euler_rates" + suffix + ": the angular velocity overflows"))
              << e.what();
          EXPECT_EQ(e.function(), "angular_velocity_from_euler_rates" + suffix);
          ++refused;
        }
      }
      // Ė Θ̇ is quadratic in the rates: 1e200 overflows, 1e100 does not.
      const V3 zero = V3::Zero();
      EXPECT_THROW(acceleration(seq, angles, V3(1e200, 1e200, 1e200), zero), rotkit::invalid_input) << s;
      const V3 a = acceleration(seq, angles, V3(1e100, 1e100, 1e100), zero);
      EXPECT_TRUE(a.allFinite()) << s;
      // Ė is linear in the rates: finite or refused, never Inf.
      try {
        EXPECT_TRUE(derivative(seq, angles, V3(dmax, dmax, dmax)).allFinite());
      } catch (const rotkit::invalid_input& e) {
        EXPECT_TRUE(contains(e.what(), "euler_rate_matrix_derivative" + suffix + ": Ė overflows")) << e.what();
      }
    }
  }
  EXPECT_GT(refused, 48);  // at least the 1.7e308 case everywhere
  // The case that used to return Inf: ZYX at θ = −1.5 with rates (1.7e308, 0, 1.7e308).
  const std::string m = thrown_message<rotkit::invalid_input>([] {
    rotkit::angular_velocity_from_euler_rates_body(EulerSequence("ZYX"), V3(0, -1.5, 0), V3(1.7e308, 0, 1.7e308));
  });
  EXPECT_TRUE(contains(m, "rescale them")) << m;
}

// ---------------------------------------------------------------------------------------
// 2. Degrees: reduced modulo 360 exactly before the conversion.

TEST(Magnitudes, HugeDegreesAreReducedExactly) {
  // 1e20 = 280 (mod 360): 1e20 = 2^20 · 95367431640625, and 2^20·… mod 360 by integer arithmetic.
  EXPECT_EQ(rotkit::deg_to_rad(1e20), rotkit::deg_to_rad(280.0));
  EXPECT_EQ(rotkit::deg_to_rad(-1e20), rotkit::deg_to_rad(-280.0));
  ref::Rng rng(7001);
  for (int k = 3; k <= 308; ++k) {
    for (int n = 0; n < 4; ++n) {
      const double deg = rng.uniform(-1, 1) * std::pow(10.0, k);
      const double residue = std::fmod(deg, 360.0);  // exact
      ASSERT_EQ(rotkit::deg_to_rad(deg), rotkit::deg_to_rad_linear(residue)) << deg;
      // Every input that takes degrees: an Euler sequence with one huge angle gives the same
      // matrix as the residue.
      const EulerSequence seq(ref::all_sequences()[static_cast<size_t>(k + n) % 24]);
      const V3 a(rotkit::deg_to_rad(deg), rotkit::deg_to_rad(0.25 * deg), rotkit::deg_to_rad(-deg));
      const V3 b(rotkit::deg_to_rad(residue), rotkit::deg_to_rad(std::fmod(0.25 * deg, 360.0)),
                 rotkit::deg_to_rad(-residue));
      ASSERT_EQ(rotkit::euler_to_rotation_matrix(seq, a).matrix(), rotkit::euler_to_rotation_matrix(seq, b).matrix());
      // ... and the rotation is the one of the residues, from the long double closed form.
      const ld err = ref::rotation_error(ref::euler_matrix(seq.to_string(), b), rotkit::euler_to_rotation_matrix(seq, a).matrix());
      EXPECT_LE(err, 4 * eps) << deg;
    }
  }
  // float and long double reduce too.
  EXPECT_EQ(rotkit::deg_to_rad(1e20f), rotkit::deg_to_rad(std::fmod(1e20f, 360.0f)));
  EXPECT_EQ(rotkit::deg_to_rad(1e300L), rotkit::deg_to_rad(std::fmod(1e300L, 360.0L)));
  // Rates are not angles: deg_to_rad_linear does not reduce.
  EXPECT_EQ(rotkit::deg_to_rad_linear(720.0), 2 * rotkit::deg_to_rad_linear(360.0));
}

/// The rotation by the length of r_deg modulo 360 about r/|r|, from a binary128 length.
ld reduced_angle_deg(const V3& r) {
  const f128 l = sqrtq(f128(r[0]) * r[0] + f128(r[1]) * r[1] + f128(r[2]) * r[2]);
  return static_cast<ld>(fmodq(l, 360));
}

TEST(Magnitudes, RotationVectorsInDegreesAreReducedByTheirLength) {
  ref::Rng rng(7002);
  for (int k = 3; k <= 20; ++k) {
    for (int n = 0; n < 20; ++n) {
      const V3 r_deg = rng.unit_vector() * std::pow(10.0, k);
      const V3 r = rotkit::rotation_vector_deg_to_rad(r_deg);
      ASSERT_TRUE(r.allFinite());
      EXPECT_LE(r.cast<ld>().norm(), ref::pi * (1 + eps));  // reduced into [0, 180°]
      // Reference: the rotation by (|r| mod 360°) about r_deg/|r_deg|, in long double.
      const ref::Vec3 n_ref = r_deg.cast<ld>().normalized();
      const ref::Mat3 R_ref = ref::rodrigues(n_ref, reduced_angle_deg(r_deg) * ref::pi / 180);
      const ld err = ref::rotation_error(R_ref, RotationMatrixd::from_rotation_vector(r).matrix());
      // The binary128 length is exact to 2^-113 relative: at 1e20°, 1e-14° = 2e-16 rad.
      EXPECT_LE(err, 4 * eps + std::pow(10.0L, k) * 1e-34L * 180) << k;
    }
  }
  // Along an axis any length is exact: (1e300, 0, 0)° is Rx(1e300 mod 360).
  const V3 rx = rotkit::rotation_vector_deg_to_rad(V3(1e300, 0, 0));
  EXPECT_EQ(RotationMatrixd::from_rotation_vector(rx).matrix(), RotationMatrixd::Rx(rotkit::deg_to_rad(1e300)).matrix());
  // Up to 360° long: scaled component by component (unchanged behaviour).
  EXPECT_EQ(rotkit::rotation_vector_deg_to_rad(V3(100, -200, 250)),
            V3(rotkit::deg_to_rad_linear(100.0), rotkit::deg_to_rad_linear(-200.0), rotkit::deg_to_rad_linear(250.0)));
  // Too long to reduce from three components: refused, naming axis-angle as the remedy.
  const std::string m = thrown_message<rotkit::invalid_input>([] { rotkit::rotation_vector_deg_to_rad(V3(3e30, 4e30, 0)); });
  EXPECT_TRUE(contains(m, "Give the rotation as axis-angle")) << m;
}

TEST(Magnitudes, RotationVectorsInRadiansUseTheirExactLength) {
  // Before: one rounding of |r| cost eps·|r| rad (2.8e-8 at 1e8). Now a double-length norm.
  ref::Rng rng(7003);
  for (int k = 4; k <= 21; ++k) {
    for (int n = 0; n < 20; ++n) {
      const V3 r = rng.unit_vector() * std::pow(10.0, k);
      const f128 l = sqrtq(f128(r[0]) * r[0] + f128(r[1]) * r[1] + f128(r[2]) * r[2]);
      const ld angle = static_cast<ld>(fmodq(l, 2 * acosq(-1)));
      const ref::Mat3 R_ref = ref::rodrigues(r.cast<ld>().normalized(), angle);
      for (const M3& R : {RotationMatrixd::from_rotation_vector(r).matrix(),
                          UnitQuaterniond::from_rotation_vector(r).to_rotation_matrix().matrix()}) {
        EXPECT_LE(ref::rotation_error(R_ref, R), 4 * eps + std::pow(10.0L, k) * 1e-33L) << k;
      }
    }
  }
}

TEST(Magnitudes, LongVectorNormIsTripleLength) {
  // norm3_long (the long-vector length without long double) against binary128
  // (2^-113): relative error far below the 2^-125 the length limit is built on, for lengths
  // from 1e3 to 1e300, and exact along an axis.
  ref::Rng rng(7005);
  double worst = 0;
  for (int k = 3; k <= 300; k += 3) {
    for (int n = 0; n < 10; ++n) {
      const V3 r = rng.unit_vector() * std::pow(10.0, k);
      double hi, mid, lo;
      rotkit::detail::norm3_long(r[0], r[1], r[2], hi, mid, lo);
      const f128 s = f128(r[0] / 0x1p900) * (r[0] / 0x1p900) + f128(r[1] / 0x1p900) * (r[1] / 0x1p900) +
                     f128(r[2] / 0x1p900) * (r[2] / 0x1p900);
      const f128 l = sqrtq(s) * f128(0x1p900);
      worst = std::fmax(worst, static_cast<double>(fabsq((f128(hi) + f128(mid) + f128(lo)) - l) / l));
    }
  }
  EXPECT_LE(worst, 0x1p-110) << worst;  // the binary128 reference's own rounding
  double hi, mid, lo;
  rotkit::detail::norm3_long(-3e300, 0.0, 0.0, hi, mid, lo);
  EXPECT_EQ(hi, 3e300);
  EXPECT_EQ(mid + lo, 0.0);
  EXPECT_EQ(rotkit::detail::rotation_vector_length_limit<double>(), 0x1p73);  // the limit long double gave on x86, kept
}

// ---------------------------------------------------------------------------------------
// 3. An axis accepted within tolerance rotates by exactly the angle about its direction.

TEST(Magnitudes, AcceptedAxesAreNormalized) {
  ref::Rng rng(7004);
  for (const double stretch : {1 + 127 * eps, 1 - 127 * eps, 1 + 64 * eps, 1 + eps}) {
    for (const double angle : {3.141592653589793, 1.0, 1e-3, 1e6, 1e20, 1.7976931348623157e308, -2.5}) {
      const V3 axis = rng.unit_vector() * stretch;
      const ref::Mat3 R_ref = ref::rodrigues(axis.cast<ld>().normalized(), static_cast<ld>(angle));
      const ld e_q = ref::rotation_error(R_ref, UnitQuaterniond::from_axis_angle(axis, angle).to_rotation_matrix().matrix());
      const ld e_m = ref::rotation_error(R_ref, RotationMatrixd::from_axis_angle(axis, angle).matrix());
      const ld e_a = ref::rotation_error(R_ref, AxisAngled(axis, angle).to_quaternion().to_rotation_matrix().matrix());
      EXPECT_LE(e_q, 4 * eps) << stretch << " " << angle;
      EXPECT_LE(e_m, 4 * eps) << stretch << " " << angle;
      EXPECT_LE(e_a, 4 * eps) << stretch << " " << angle;
      EXPECT_LE(std::fabs(AxisAngled(axis, angle).axis().cast<ld>().norm() - 1), eps);
    }
  }
  // The case that used to be wrong: (1 + 128 eps, 0, 0) at π was 8.8e-14 rad off.
  const V3 x(1.000000000000028, 0, 0);
  EXPECT_EQ(UnitQuaterniond::from_axis_angle(x, M_PI).coeffs_wxyz(), UnitQuaterniond::Rx(M_PI).coeffs_wxyz());
}

// 4. Explicit normalization works for subnormal and huge axes.
TEST(Magnitudes, SubnormalAndHugeAxesNormalizeExactly) {
  for (const double s : {1e-312, 1e-310, 5e-324, 1e-300, 1e300, 1.7e308}) {
    const AxisAngled aa = AxisAngled::normalized(V3(s, s, s), 3.0);
    const ld err = (aa.axis().cast<ld>() - ref::Vec3(1, 1, 1) / std::sqrt(3.0L)).norm();
    EXPECT_LE(err, eps) << s;
    const ref::Mat3 R_ref = ref::rodrigues(ref::Vec3(1, 1, 1) / std::sqrt(3.0L), 3);
    EXPECT_LE(ref::rotation_error(R_ref, aa.to_rotation_matrix().matrix()), 4 * eps) << s;
  }
  EXPECT_EQ(AxisAngled::normalized(V3(0, 0, 4.9406564584124654e-324), 1.0).axis(), V3(0, 0, 1));
  std::string m = thrown_message<rotkit::invalid_input>([] { AxisAngled::normalized(V3::Zero(), 1.0); });
  EXPECT_TRUE(contains(m, "rotkit::AxisAngle::normalized: the axis is zero")) << m;
  thrown_message<rotkit::non_finite_input>([] { AxisAngled::normalized(V3(1, NAN, 0), 1.0); });
}

// ---------------------------------------------------------------------------------------
// 5. Matrices whose MᵀM or determinant leave the range of double.

TEST(Magnitudes, MeasureNeverOverflowsToNaNOrMisreadsTheSign) {
  ref::Rng rng(7005);
  for (int k = -300; k <= 300; k += 25) {
    for (int n = 0; n < 5; ++n) {
      const M3 R = ref::random_rotation(rng).rounded;
      const double s = std::pow(10.0, k);
      for (const double sign : {1.0, -1.0}) {
        const M3 M = sign * s * R;  // det = sign · s³
        const rotkit::RotationDefect<double> d = RotationMatrixd::measure(M);
        EXPECT_FALSE(std::isnan(d.orthonormality)) << k;
        EXPECT_FALSE(std::isnan(d.determinant)) << k;
        EXPECT_EQ(d.determinant_sign, sign > 0 ? 1 : -1) << k;
        if (k != 0) {
          EXPECT_FALSE(d.is_rotation(rotkit::orthonormality_tolerance<double>()));
        }
        if (sign > 0) {
          // The repair works, and the measurement does not call the matrix a reflection.
          EXPECT_LE(ref::rotation_error(R.cast<ld>(), RotationMatrixd::nearest(M).matrix()), 4 * eps) << k;
        } else {
          EXPECT_THROW(RotationMatrixd::nearest(M), rotkit::not_a_rotation);
        }
      }
    }
  }
  // The case that used to be wrong: 1e200·I measured +Inf, det +Inf (was -nan).
  const rotkit::RotationDefect<double> d = RotationMatrixd::measure(1e200 * M3::Identity());
  EXPECT_EQ(d.orthonormality, std::numeric_limits<double>::infinity());
  EXPECT_EQ(d.determinant, std::numeric_limits<double>::infinity());
  const rotkit::RotationDefect<double> u = RotationMatrixd::measure(1e-200 * M3::Identity());
  EXPECT_EQ(u.orthonormality, 1.0);  // MᵀM = 1e-400 rounds to 0: |0 − 1| = 1, honestly
  EXPECT_EQ(u.determinant_sign, 1);
  // Near a rotation the measurement is unchanged (scaling by powers of two is exact).
  const M3 R = rotkit::euler_to_rotation_matrix(EulerSequence("ZYX"), V3(0.1, 0.2, 0.3)).matrix();
  EXPECT_EQ(RotationMatrixd::measure(R).orthonormality, (R.transpose() * R - M3::Identity()).cwiseAbs().maxCoeff());
  EXPECT_EQ(RotationMatrixd::measure(R).determinant, R.determinant());
}

}  // namespace
