// Uniform random rotations (random.hpp): reproducibility from a seed, and Kolmogorov–Smirnov
// tests that the samples follow the Haar measure — the rotation angle θ has the density
// (1 − cos θ)/π on [0, π] (CDF (θ − sin θ)/π), the axis is uniform on the sphere (its z
// component uniform on [−1, 1], its azimuth uniform on (−π, π]), and the axis does not depend on
// the angle. Fixed seed, N = 40000, significance 0.001 per test. The same tests are run on two
// deliberately non-uniform samplers and must reject them (p < 1e-6), so the test can fail.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <rotkit/random.hpp>
#include <rotkit/rotkit.hpp>
#include <vector>

#include "reference.hpp"

namespace {

using rotkit::UniformRotationSampler;
using rotkit::UnitQuaterniond;

constexpr double pi = 3.14159265358979323846;
constexpr int N = 40000;
constexpr double alpha = 1e-3;

/// The asymptotic Kolmogorov p-value P(D_N > d) with Stephens' small-sample correction:
/// λ = (√N + 0.12 + 0.11/√N) d, Q(λ) = 2 Σ_{k>=1} (−1)^{k−1} exp(−2 k² λ²).
double ks_p_value(double d, int n) {
  const double sn = std::sqrt(static_cast<double>(n));
  const double lambda = (sn + 0.12 + 0.11 / sn) * d;
  if (lambda < 0.2) return 1.0;
  double q = 0;
  for (int k = 1; k <= 100; ++k) q += 2 * ((k % 2) ? 1 : -1) * std::exp(-2.0 * k * k * lambda * lambda);
  return std::clamp(q, 0.0, 1.0);
}

/// The one-sample Kolmogorov–Smirnov statistic D = sup |F_N − F|.
double ks_statistic(std::vector<double> x, const std::function<double(double)>& cdf) {
  std::sort(x.begin(), x.end());
  const double n = static_cast<double>(x.size());
  double d = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double f = cdf(x[i]);
    d = std::max({d, f - static_cast<double>(i) / n, static_cast<double>(i + 1) / n - f});
  }
  return d;
}

struct UniformityResult {
  double d_angle, p_angle, d_z, p_z, d_azimuth, p_azimuth, d_x_small, p_x_small;
  double min_p() const { return std::min({p_angle, p_z, p_azimuth, p_x_small}); }
};

/// The KS tests of the file comment on N rotations drawn by `next`.
UniformityResult test_uniformity(const std::function<UnitQuaterniond()>& next) {
  std::vector<double> angle, z, azimuth, x_small;
  for (int i = 0; i < N; ++i) {
    const UnitQuaterniond q = next();
    const double theta = q.angle();
    const Eigen::Vector3d n = q.vec().normalized();
    angle.push_back(theta);
    z.push_back(n[2]);
    azimuth.push_back(std::atan2(n[1], n[0]));
    if (theta < pi / 2) x_small.push_back(n[0]);  // the axis of the small rotations alone
  }
  const auto angle_cdf = [](double t) { return (t - std::sin(t)) / pi; };
  const auto z_cdf = [](double v) { return (v + 1) / 2; };
  const auto az_cdf = [](double a) { return (a + pi) / (2 * pi); };
  UniformityResult r{};
  r.d_angle = ks_statistic(angle, angle_cdf);
  r.p_angle = ks_p_value(r.d_angle, N);
  r.d_z = ks_statistic(z, z_cdf);
  r.p_z = ks_p_value(r.d_z, N);
  r.d_azimuth = ks_statistic(azimuth, az_cdf);
  r.p_azimuth = ks_p_value(r.d_azimuth, N);
  r.d_x_small = ks_statistic(x_small, z_cdf);
  r.p_x_small = ks_p_value(r.d_x_small, static_cast<int>(x_small.size()));
  return r;
}

TEST(RandomRotations, KsPValueIsCalibrated) {
  // Known points of the Kolmogorov distribution: P(√N D > 1.358) = 0.05, P(√N D > 1.628) = 0.01.
  EXPECT_NEAR(ks_p_value(1.358 / std::sqrt(1e8), 100000000), 0.05, 1e-3);
  EXPECT_NEAR(ks_p_value(1.628 / std::sqrt(1e8), 100000000), 0.01, 2e-4);
}

TEST(RandomRotations, HaarUniform) {
  UniformRotationSampler s(20261217);
  const UniformityResult r = test_uniformity([&s] { return s.quaternion(); });
  std::printf("Haar test, N = %d, seed 20261217: angle D = %.5f p = %.3f; axis z D = %.5f p = %.3f; "
              "azimuth D = %.5f p = %.3f; axis x of theta < pi/2 D = %.5f p = %.3f\n",
              N, r.d_angle, r.p_angle, r.d_z, r.p_z, r.d_azimuth, r.p_azimuth, r.d_x_small, r.p_x_small);
  EXPECT_GT(r.p_angle, alpha);
  EXPECT_GT(r.p_z, alpha);
  EXPECT_GT(r.p_azimuth, alpha);
  EXPECT_GT(r.p_x_small, alpha);
}

// The test rejects a rotation with a uniform angle on [0, π] (about a uniform axis) ...
TEST(RandomRotations, TestRejectsUniformAngle) {
  UniformRotationSampler s(7);
  const UniformityResult r = test_uniformity([&s] {
    const double theta = pi * s.uniform();
    const double z = 2 * s.uniform() - 1, phi = 2 * pi * s.uniform();
    const double rho = std::sqrt(1 - z * z);
    return UnitQuaterniond::from_axis_angle(Eigen::Vector3d(rho * std::cos(phi), rho * std::sin(phi), z), theta);
  });
  std::printf("uniform-angle sampler: angle D = %.5f p = %.3g\n", r.d_angle, r.p_angle);
  EXPECT_LT(r.min_p(), 1e-6);
}

// ... and the classic mistake of normalizing a quaternion drawn uniformly in the cube [−1, 1]⁴
// (denser towards the cube's corners).
TEST(RandomRotations, TestRejectsNormalizedCube) {
  UniformRotationSampler s(8);
  const UniformityResult r = test_uniformity([&s] {
    return UnitQuaterniond::from_wxyz_normalized(2 * s.uniform() - 1, 2 * s.uniform() - 1, 2 * s.uniform() - 1,
                                                 2 * s.uniform() - 1);
  });
  std::printf("normalized-cube sampler: min p = %.3g (angle D = %.5f p = %.3g, axis z D = %.5f p = %.3g)\n", r.min_p(),
              r.d_angle, r.p_angle, r.d_z, r.p_z);
  EXPECT_LT(r.min_p(), 1e-6);
}

TEST(RandomRotations, Reproducible) {
  // The engine is std::mt19937_64, fixed by the standard: its 10000th output from the default seed.
  std::mt19937_64 g;
  g.discard(9999);
  EXPECT_EQ(g(), 9981545732273789042ULL);
  // The uniform doubles are the engine's top 53 bits: bit-identical on every platform.
  UniformRotationSampler s(5489);  // mt19937_64's default seed
  std::mt19937_64 same(5489);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(s.uniform(), static_cast<double>(same() >> 11) * 0x1.0p-53);
  // Two samplers of one seed agree; the batch call equals the single calls; other seeds differ.
  UniformRotationSampler a(42), b(42), c(43);
  const std::vector<UnitQuaterniond> many = b.quaternions(100);
  for (int i = 0; i < 100; ++i) {
    const UnitQuaterniond q = a.quaternion();
    EXPECT_EQ(q.coeffs_wxyz(), many[static_cast<std::size_t>(i)].coeffs_wxyz());
    EXPECT_NE(q.coeffs_wxyz(), c.quaternion().coeffs_wxyz());
    EXPECT_LE(std::fabs(q.quaternion().norm() - 1), 2 * ref::eps);
    EXPECT_GE(q.w(), 0);
  }
  EXPECT_EQ(rotkit::random_rotation(42).coeffs_wxyz(), rotkit::random_rotations(3, 42)[0].coeffs_wxyz());
  // The first rotation of seed 42, by Shoemake's formula from the first three uniforms
  // (written out here from the engine, independently of random.hpp).
  std::mt19937_64 e(42);
  const double u1 = static_cast<double>(e() >> 11) * 0x1.0p-53, u2 = static_cast<double>(e() >> 11) * 0x1.0p-53,
               u3 = static_cast<double>(e() >> 11) * 0x1.0p-53;
  Eigen::Vector4d q(std::sqrt(1 - u1) * std::sin(2 * pi * u2), std::sqrt(1 - u1) * std::cos(2 * pi * u2),
                    std::sqrt(u1) * std::sin(2 * pi * u3), std::sqrt(u1) * std::cos(2 * pi * u3));
  if (q[0] < 0) q = -q;
  EXPECT_LE((rotkit::random_rotation(42).coeffs_wxyz() - q).cwiseAbs().maxCoeff(), 2 * ref::eps);
}

}  // namespace
