// Kernel-level tests: the kernels (include/rotkit/detail/kernels/) and the one precision
// mechanism (detail::compute / compute_plain) that the public types call them through.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "rotkit/rotkit.hpp"

#include "reference.hpp"

namespace {

using namespace rotkit;
namespace d = rotkit::detail;

TEST(Kernels, ComputeWidensRunsAndRoundsOnce) {
  using W = d::work_t<double>;
  const d::Vec4<double> q(0.5, -0.5, 0.5, 0.5);
  const d::Mat3<double> viaCompute = d::compute<double>([](const auto& x) { return d::quat_to_matrix(x); }, q);
  const d::Mat3<double> byHand = d::quat_to_matrix<W>(q.cast<W>()).cast<double>();
  EXPECT_EQ(viaCompute, byHand);
  // The public type goes through the same call: bit for bit the same matrix.
  EXPECT_EQ(UnitQuaterniond::from_wxyz(0.5, -0.5, 0.5, 0.5).to_rotation_matrix().matrix(), viaCompute);
}

TEST(Kernels, ComputePlainDoesNotWiden) {
  const d::Vec4<double> a(0.6, 0.8, 0, 0), b(0, 0, 0.6, 0.8);
  const d::Vec4<double> p = d::compute_plain<double>([](const auto& x, const auto& y) { return d::quat_mul(x, y); }, a, b);
  EXPECT_EQ(p, d::quat_mul<double>(a, b));
}

TEST(Kernels, CanonicalQuatIsSignedAfterRounding) {
  const d::CanonicalQuat<double> c{d::Vec4<double>(-0.0, -1.0, 0.0, 0.0)};
  const d::Vec4<float> q = d::narrow<float>(c);
  EXPECT_GT(q[1], 0.0f);
}

TEST(Kernels, RotationVectorNarrowingKeepsLengthAtMostPi) {
  // q = (0, 1, 1, 1)/√3: exactly π about (1, 1, 1)/√3.
  const double s = 1 / std::sqrt(3.0);
  const Eigen::Vector3d r =
      d::compute<double>([](const auto& q) { return d::quat_to_rotvec(q); }, d::Vec4<double>(0, s, s, s));
  EXPECT_LE(r.norm(), pi<double>());
  EXPECT_LE(d::norm3(r[0], r[1], r[2]), pi<double>());
}

TEST(Kernels, EulerNarrowingKeepsOuterAnglesInRange) {
  d::EulerResult<long double> s;
  s.angles = d::Vec3<long double>(-3.14159265358979323846L + 1e-19L, 0.5L, 1.0L);
  s.alternate = s.angles;
  const d::EulerResult<double> r = d::narrow<double>(s);
  EXPECT_GT(r.angles[0], -pi<double>());
  EXPECT_LE(r.angles[0], pi<double>());
}

TEST(Kernels, EulerLockEndingAppliesThePolicyOnce) {
  const d::EulerAxes zyx{{2, 1, 0}, true};
  const d::IntrinsicAxes ax = d::intrinsic_axes(zyx);
  const d::EulerResult<double> first = d::euler_lock_solution<double>(ax, true, 1.5, 0.25, 0.75);
  const d::EulerResult<double> third = d::euler_lock_solution<double>(ax, false, 1.5, 0.25, 0.75);
  EXPECT_TRUE(first.gimbal_lock);
  EXPECT_EQ(first.angles, Eigen::Vector3d(0, 1.5, 0.25));
  EXPECT_EQ(third.angles, Eigen::Vector3d(0.75, 1.5, 0));
  EXPECT_EQ(first.alternate, third.angles);
}

// atan2_compensated carries its result as hi + lo; rounded once it is within half an ulp plus
// ~2^-60 rad of atan2 (checked against x87 long double where it is wider than double), in
// every octant and at the anchors' switches, and gives the canonical +π for (±0, x < 0).
TEST(Kernels, CompensatedAtan2IsWithinHalfAnUlp) {
  const double ys[] = {0.0, 1e-300, 1e-17, 0.124, 0.125, 0.1251, 0.375, 0.71875, 0.7, 0.999999, 1.0, 3.7, 1e10};
  for (double y0 : ys)
    for (double x0 : {1.0, 0.5, 0.3, 1e-5}) {
      for (int sy : {1, -1})
        for (int sx : {1, -1})
          for (int swap = 0; swap < 2; ++swap) {
            const double y = sy * (swap ? x0 : y0), x = sx * (swap ? y0 : x0);
            const double got = d::rounded(d::atan2_compensated<double>(y, x));
            if (y == 0 && x < 0) {
              EXPECT_EQ(got, pi<double>());
              continue;
            }
            if (std::numeric_limits<long double>::digits <= 53) continue;
            const long double exact = std::atan2(static_cast<long double>(y), static_cast<long double>(x));
            const long double half_ulp = std::fabs(std::nextafter(got, 10.0) - got) / 2;
            EXPECT_LE(std::fabs(static_cast<long double>(got) - exact), half_ulp + 0x1p-60L) << y << " " << x;
          }
    }
}

// The portable TwoProd (Dekker's split, where the target has no FMA: x86-64's baseline) is bit
// for bit the FMA a·b − p (aarch64 and the FMA tiers) in every range, signed zeros included:
// the same element-path bits on every machine (docs/accuracy.md, "The same bits on every
// machine"). Factors of random sign and significand over the whole exponent range, weighted to
// the products whose error is subnormal or whose product underflows.
TEST(Kernels, DekkerErrorIsTheFmaBitForBit) {
  using O = d::lane_ops<double>;
  ref::Rng rng(20261222);
  const auto factor = [&](int lo, int hi) {
    const double m = 1 + rng.uniform(0, 1);  // [1, 2)
    const int e = lo + static_cast<int>(rng.uniform(0, 1) * (hi - lo + 1));
    return (rng.uniform(0, 1) < 0.5 ? -1 : 1) * std::ldexp(m, std::min(e, 1023));
  };
  const auto bits = [](double x) {
    std::uint64_t b;
    std::memcpy(&b, &x, sizeof b);
    return b;
  };
  int checked = 0, subnormal_errors = 0, zero_products = 0;
  for (int i = 0; i < 400000; ++i) {
    double a, b;
    switch (i % 4) {
      case 0: a = factor(-1074, 1023), b = factor(-1074, 1023); break;  // anything
      case 1: a = factor(-600, -400), b = factor(-600, -400); break;    // products near 2^-1000
      case 2: a = factor(-1074, -1000), b = factor(-60, 60); break;     // a subnormal factor
      default: a = factor(-1100, -900), b = factor(-200, 0); break;     // products far below
    }
    if (i % 97 == 0) b = std::nextafter(0.0, rng.uniform(0, 1) < 0.5 ? -1.0 : 1.0);
    const double p = a * b;
    if (!std::isfinite(p)) continue;
    const double fma = std::fma(a, b, -p), dekker = O::dekker_error(a, b, p);
    ++checked;
    subnormal_errors += fma != 0 && std::fabs(fma) < std::numeric_limits<double>::min();
    zero_products += p == 0;
    ASSERT_EQ(bits(dekker), bits(fma)) << std::hexfloat << "a = " << a << ", b = " << b << ", p = " << p
                                       << ": Dekker " << dekker << ", FMA " << fma;
  }
  EXPECT_GT(checked, 300000);
  EXPECT_GT(subnormal_errors, 1000);  // the ranges above were really exercised
  EXPECT_GT(zero_products, 1000);
  for (const double z : {0.0, -0.0})
    for (const double x : {1.0, -1.0, 0x1p-1074, -0x1p-1074, 0.0, -0.0})
      EXPECT_EQ(bits(O::dekker_error(z, x, z * x)), bits(std::fma(z, x, -(z * x)))) << z << " " << x;
}

TEST(Kernels, AxisRotationsAgreeBetweenMatrixAndQuaternion) {
  for (int axis = 0; axis < 3; ++axis) {
    const double t = 0.3 + axis;
    const d::Mat3<double> M = d::axis_matrix<double>(axis, t);
    const d::Mat3<double> Mq = d::quat_to_matrix<double>(d::axis_quat<double>(axis, t));
    EXPECT_LT((M - Mq).cwiseAbs().maxCoeff(), 4e-16);
  }
}

TEST(Kernels, PolarFactorReportsStatus) {
  using R = double;
  const auto run = [](const d::Mat3<double>& M) {
    int e = 0;
    const d::Mat3<double> Ms = d::scaled_to_unit_max<double>(M, e);
    const R tol = rank_tolerance<double>();
    return d::compute<double>([tol](const auto& A) { return d::polar_factor<R>(A, tol); }, Ms);
  };
  EXPECT_EQ(run(d::Mat3<double>::Identity() * 3).status, d::PolarStatus::ok);
  EXPECT_EQ(run(Eigen::Vector3d(1, 1, 0).asDiagonal()).status, d::PolarStatus::rank_deficient);
  EXPECT_EQ(run(Eigen::Vector3d(1, 1, -1).asDiagonal()).status, d::PolarStatus::reflection);
}

TEST(Kernels, RateSolveReportsStatus) {
  const d::EulerAxes zyx{{2, 1, 0}, true};
  const double tol = euler_rate_lock_tolerance<double>();
  const d::Vec3<double> w(1, 2, 3);
  EXPECT_EQ(d::euler_rates_solve<double>(zyx, d::Vec3<double>(0, 0.1, 0), w, false, tol).status, d::RateStatus::ok);
  EXPECT_EQ(d::euler_rates_solve<double>(zyx, d::Vec3<double>(0, pi<double>() / 2, 0), w, false, tol).status,
            d::RateStatus::singular);
  const double big = std::numeric_limits<double>::max();
  EXPECT_EQ(d::euler_rates_solve<double>(zyx, d::Vec3<double>(0, 1.5, 0), d::Vec3<double>(big, big, big), false, tol)
                .status,
            d::RateStatus::overflow);
}

TEST(Kernels, NormsShareOneScalingRule) {
  const double tiny = 1e-310, huge = 1e300;
  EXPECT_DOUBLE_EQ(d::norm3(tiny, 0.0, 0.0), tiny);
  EXPECT_DOUBLE_EQ(d::norm3(huge, huge, 0.0), huge * std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(d::norm4<double>(d::Vec4<double>(huge, huge, huge, huge)), 2 * huge);
  const d::Vec4<double> n = d::quat_normalized<double>(d::Vec4<double>(tiny, 0, 0, 0));
  EXPECT_EQ(n[0], 1.0);
}

TEST(Kernels, QuatToMatrixOfAnyScale) {
  // R(q) = R(q/‖q‖) for any finite non-zero scale: the near-unit series and the general
  // quotient give the same entries to ~1 ulp, and tiny or huge q are scaled first.
  const d::Vec4<double> q(0.5, -0.5, 0.5, 0.5);
  const d::Mat3<double> R = d::quat_to_matrix<double>(q);
  for (const double k : {1 + 1e-9, 3.0, 1e-200, 1e200, 1e-310}) {
    const d::Mat3<double> Rk = d::quat_to_matrix<double>(q * k);
    EXPECT_LE((Rk - R).cwiseAbs().maxCoeff(), 2.3e-16) << k;
  }
}

TEST(Kernels, LogAtPiKeepsTheExactLengthAtMostPi) {
  // At w = 0 the angle is exactly π, above every double: the clamp keeps |r| <= pi_hi in
  // exact arithmetic (double-length check) and as evaluated in double, shortening by the
  // fewest ulps (at most 5e-16 below pi_hi, 6.2e-16 below π).
  ref::Rng rng(8101);
  for (int n = 0; n < 2000; ++n) {
    const Eigen::Vector3d a = rng.unit_vector();
    for (const bool matrix : {false, true}) {
      const d::Vec4<double> q(0, a[0], a[1], a[2]);
      const Eigen::Vector3d r = matrix ? d::matrix_to_rotvec<double>(d::quat_to_matrix<double>(q)).r
                                       : d::quat_to_rotvec<double>(q).r;
      const ref::ld len = r.cast<ref::ld>().norm();
      EXPECT_LE(len, static_cast<ref::ld>(pi<double>()));
      EXPECT_LE(r.norm(), pi<double>());
      EXPECT_GE(len, static_cast<ref::ld>(pi<double>()) - 5e-16L) << (matrix ? "matrix" : "quaternion");
    }
  }
}

// The *_needs_scalar predicates are what the batch engine's lanes take (src/batch/descriptors.hpp
// calls them): true exactly where an element must take the element path. Each at its threshold,
// one ulp either side, and at NaN, Inf, zero and tiny values.
TEST(Kernels, NeedsScalarPredicates) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  const double up = std::nextafter(1024.0, 2048.0);
  using V3 = d::Vec3<double>;
  // Rotation vectors: the lanes take squared lengths in (1e-280, 1024²] and exactly zero.
  EXPECT_FALSE(d::rotvec_needs_scalar(V3(1000, 100, 0)));
  EXPECT_FALSE(d::rotvec_needs_scalar(V3(1024, 0, 0)));
  EXPECT_TRUE(d::rotvec_needs_scalar(V3(up, 0, 0)));
  EXPECT_TRUE(d::rotvec_needs_scalar(V3(1000, 300, 0)));
  EXPECT_TRUE(d::rotvec_needs_scalar(V3(1e300, 1e300, 0)));
  EXPECT_FALSE(d::rotvec_needs_scalar(V3(0, 0, 0)));
  EXPECT_FALSE(d::rotvec_needs_scalar(V3(-0.0, 0, -0.0)));
  EXPECT_FALSE(d::rotvec_needs_scalar(V3(1e-139, 0, 0)));  // 1e-278
  EXPECT_TRUE(d::rotvec_needs_scalar(V3(1e-141, 0, 0)));   // 1e-282: rescaling needed
  EXPECT_TRUE(d::rotvec_needs_scalar(V3(1e-300, 0, 0)));
  EXPECT_TRUE(d::rotvec_needs_scalar(V3(5e-324, 0, 0)));
  for (double bad : {nan, inf, -inf}) EXPECT_TRUE(d::rotvec_needs_scalar(V3(0.5, bad, 0))) << bad;
  // The long regime of the kernels themselves is only the length.
  EXPECT_FALSE(d::rotvec_is_long(V3(1024, 0, 0)));
  EXPECT_TRUE(d::rotvec_is_long(V3(up, 0, 0)));
  EXPECT_FALSE(d::rotvec_is_long(V3(1e-300, 0, 0)));
  EXPECT_FALSE(d::rotvec_is_long(V3(nan, 0, 0)));
  // Euler angles: |angle| <= 1e9.
  EXPECT_FALSE(d::euler_angles_need_scalar(V3(1e9, -1e9, 0.5)));
  EXPECT_TRUE(d::euler_angles_need_scalar(V3(0, std::nextafter(1e9, 2e9), 0)));
  EXPECT_TRUE(d::euler_angles_need_scalar(V3(0, 0, -std::nextafter(1e9, 2e9))));
  for (double bad : {nan, inf, -inf}) EXPECT_TRUE(d::euler_angles_need_scalar(V3(bad, 0, 0))) << bad;
  // Points to rotate: components up to 1e150.
  EXPECT_FALSE(d::quat_rotate_needs_scalar(V3(1e150, -1e150, 3)));
  EXPECT_TRUE(d::quat_rotate_needs_scalar(V3(0, std::nextafter(1e150, 1e151), 0)));
  EXPECT_TRUE(d::quat_rotate_needs_scalar(V3(0, 0, -1e308)));
  for (double bad : {nan, inf}) EXPECT_TRUE(d::quat_rotate_needs_scalar(V3(0, bad, 0))) << bad;
  // Slerp results: a tangent up to 1024 rad and a squared norm within 4 eps of 1.
  const double eps = std::numeric_limits<double>::epsilon();
  d::SlerpResult<double> s{V3(1024, 0, 0), d::Vec4<double>(1, 0, 0, 0)};
  EXPECT_FALSE(d::slerp_needs_scalar(s));
  s.tangent = V3(up, 0, 0);
  EXPECT_TRUE(d::slerp_needs_scalar(s));
  s.tangent = V3(nan, 0, 0);
  EXPECT_TRUE(d::slerp_needs_scalar(s));
  s.tangent = V3(0.5, 0, 0);
  s.q = d::Vec4<double>(1 + eps, 0, 0, 0);  // squared norm 1 + 2 eps
  EXPECT_FALSE(d::slerp_needs_scalar(s));
  s.q = d::Vec4<double>(1 + 3 * eps, 0, 0, 0);  // 1 + 6 eps
  EXPECT_TRUE(d::slerp_needs_scalar(s));
  s.q = d::Vec4<double>(nan, 0, 0, 0);
  EXPECT_TRUE(d::slerp_needs_scalar(s));
  // The other kernels take every valid input on the lanes (the input checks decide the rest).
  EXPECT_FALSE(d::quat_to_matrix_needs_scalar(d::Vec4<double>(1e-300, 0, 0, 0)));
  EXPECT_FALSE(d::quat_to_rotvec_needs_scalar(d::Vec4<double>(1, 0, 0, 0)));
  EXPECT_FALSE(d::quat_mul_needs_scalar(d::Vec4<double>(1, 0, 0, 0)));
  EXPECT_FALSE(d::matrix_to_quat_needs_scalar<double>(d::Mat3<double>::Identity()));
  EXPECT_FALSE(d::matrix_to_rotvec_needs_scalar<double>(d::Mat3<double>::Identity()));
}

// Every public conversion instantiates for every built-in scalar (a build with
// -mlong-double-64, where work_t<double> is double, compiles this file too).
template <typename T>
void instantiate_all() {
  const Eigen::Matrix<T, 3, 1> r(T(0.1), T(0.2), T(0.3));
  const UnitQuaternion<T> q = UnitQuaternion<T>::from_rotation_vector(r);
  const RotationMatrix<T> R = RotationMatrix<T>::from_rotation_vector(r);
  const EulerSequence seq("ZYX");
  (void)q.to_rotation_matrix();
  (void)q.to_rotation_vector();
  (void)R.to_rotation_vector();
  (void)UnitQuaternion<T>::from_rotation_matrix(R);
  (void)UnitQuaternion<T>::slerp(q, UnitQuaternion<T>(), T(0.3));
  (void)RotationMatrix<T>::nearest(R.matrix());
  (void)euler_from_rotation_matrix(R, seq);
  (void)euler_from_quaternion(q, seq);
  (void)euler_to_rotation_matrix<T>(seq, r);
  (void)euler_to_quaternion<T>(seq, r);
  (void)wrap_to_pi(T(4));
}

TEST(Kernels, EveryScalarInstantiates) {
  instantiate_all<float>();
  instantiate_all<double>();
  instantiate_all<long double>();
}

}  // namespace
