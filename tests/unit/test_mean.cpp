// Means of rotations (rotkit/mean.hpp): scipy 1.10's Rotation.mean as the reference for the
// chordal L2 mean (tests/unit/scipy_interp_reference.hpp), closed forms for rotations about
// one axis (chordal: the circular mean atan2(Σ w sin φ, Σ w cos φ); geodesic: the weighted
// mean angle), symmetric sets, sign independence and bi-invariance (CONVENTIONS §4), the
// Karcher optimality condition Σ w Log(m* q_i) = 0 (§5), non-uniqueness and bad input (§6).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <rotkit/mean.hpp>
#include <rotkit/rotkit.hpp>

#include "reference.hpp"
#include "scipy_interp_reference.hpp"

namespace {

using ref::expect_throw;
using rotkit::UnitQuaterniond;
using Eigen::Vector3d;

constexpr double eps = std::numeric_limits<double>::epsilon();
constexpr double pi = 3.14159265358979323846;

UnitQuaterniond neg(const UnitQuaterniond& q) { return UnitQuaterniond::from_wxyz(-q.w(), -q.x(), -q.y(), -q.z()); }

std::vector<UnitQuaterniond> from_xyzw(const std::vector<double>& q) {
  std::vector<UnitQuaterniond> out;
  for (std::size_t i = 0; i + 3 < q.size(); i += 4)
    out.push_back(UnitQuaterniond::from_xyzw(q[i], q[i + 1], q[i + 2], q[i + 3]));
  return out;
}

std::vector<UnitQuaterniond> cluster(const UnitQuaterniond& centre, int n, double spread, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  std::vector<UnitQuaterniond> out;
  for (int i = 0; i < n; ++i)
    out.push_back(centre * UnitQuaterniond::from_rotation_vector(Vector3d(g(rng), g(rng), g(rng)) * spread));
  return out;
}

std::vector<double> weights(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.1, 3.0);
  std::vector<double> w;
  for (int i = 0; i < n; ++i) w.push_back(u(rng));
  return w;
}

// ---------------------------------------------------------------------------------------
// Chordal L2 mean.

TEST(ChordalMean, AgreesWithScipy) {
  double worst = 0;
  for (const auto& c : scipy_ref::mean_cases()) {
    const auto m = rotkit::chordal_mean(from_xyzw(c.q_xyzw), c.weights);
    const UnitQuaterniond ref = from_xyzw(c.mean_xyzw)[0];
    const double err = m.q_mean.angle_to(ref);
    std::cout << "[ scipy mean ] " << c.name << ": " << err << " rad (relative gap " << m.relative_gap << ")\n";
    EXPECT_LE(err, 1e-14) << c.name;
    EXPECT_TRUE(m.unique) << c.name;
    worst = std::max(worst, err);
  }
  std::cout << "[ scipy mean ] worst: " << worst << " rad\n";
}

TEST(ChordalMean, AboutOneAxisIsTheCircularMean) {
  // Keys (cos φ/2, sin φ/2 n): M restricted to span{1, n} is Σ w (c, s)(c, s)ᵀ, whose top
  // eigenvector is at half-angle ½ atan2(Σ w sin φ, Σ w cos φ).
  const Vector3d n = Vector3d(2, 3, 6) / 7;
  const std::vector<double> phi{-0.4, 0.1, 0.9, 1.7, 2.5}, w{1.0, 2.0, 0.5, 1.5, 0.25};
  std::vector<UnitQuaterniond> q;
  double S = 0, C = 0;
  for (std::size_t i = 0; i < phi.size(); ++i) {
    q.push_back(UnitQuaterniond::from_axis_angle(n, phi[i]));
    S += w[i] * std::sin(phi[i]);
    C += w[i] * std::cos(phi[i]);
  }
  const auto m = rotkit::chordal_mean(q, w);
  EXPECT_LE(m.q_mean.angle_to(UnitQuaterniond::from_axis_angle(n, std::atan2(S, C))), 8 * eps);
  EXPECT_TRUE(m.unique);
}

TEST(ChordalMean, SymmetricSetsAveragesToTheirCentre) {
  // {g Rx(±a), g Ry(±a), g Rz(±a)}: by symmetry the mean is g, for both means.
  const UnitQuaterniond g = UnitQuaterniond::from_rotation_vector(Vector3d(0.4, -1.1, 0.7));
  const double a = 0.9;
  std::vector<UnitQuaterniond> q;
  for (double s : {1.0, -1.0}) {
    q.push_back(g * UnitQuaterniond::Rx(s * a));
    q.push_back(g * UnitQuaterniond::Ry(s * a));
    q.push_back(g * UnitQuaterniond::Rz(s * a));
  }
  EXPECT_LE(rotkit::chordal_mean(q).q_mean.angle_to(g), 8 * eps);
  const auto k = rotkit::karcher_mean(q);
  EXPECT_TRUE(k.converged);
  EXPECT_LE(k.q_mean.angle_to(g), 8 * eps);
  EXPECT_NEAR(k.max_angle, a, 8 * eps);
}

TEST(ChordalMean, IndependentOfSignsAndCanonical) {
  const auto q = cluster(UnitQuaterniond::Ry(2.0), 12, 0.4, 9);
  const auto w = weights(12, 10);
  auto flipped = q;
  for (std::size_t i = 0; i < q.size(); i += 3) flipped[i] = neg(q[i]);
  const auto a = rotkit::chordal_mean(q, w), b = rotkit::chordal_mean(flipped, w);
  EXPECT_EQ(a.q_mean.coeffs_wxyz(), b.q_mean.coeffs_wxyz());  // M is the same matrix, bit for bit
  EXPECT_GE(a.q_mean.w(), 0.0);
}

TEST(ChordalMean, BiInvariant) {
  // ‖R(g q) − R(g q_i)‖ = ‖R(q) − R(q_i)‖ and likewise on the right: mean(g q_i h) = g mean(q_i) h.
  const auto q = cluster(UnitQuaterniond::Rx(-1.0), 9, 0.6, 4);
  const auto w = weights(9, 5);
  const UnitQuaterniond g = UnitQuaterniond::from_rotation_vector(Vector3d(1.0, 2.0, -0.5));
  const UnitQuaterniond h = UnitQuaterniond::from_rotation_vector(Vector3d(-0.3, 0.2, 2.5));
  std::vector<UnitQuaterniond> moved;
  for (const auto& qi : q) moved.push_back(g * qi * h);
  EXPECT_LE(rotkit::chordal_mean(moved, w).q_mean.angle_to(g * rotkit::chordal_mean(q, w).q_mean * h), 1e-14);
  EXPECT_LE(rotkit::karcher_mean(moved, w).q_mean.angle_to(g * rotkit::karcher_mean(q, w).q_mean * h), 1e-14);
}

TEST(ChordalMean, ReportsWhenNotUnique) {
  // Two rotations π apart with equal weights: M = ½(e_w e_wᵀ + e_x e_xᵀ), top eigenvalue ½ twice.
  const auto two = rotkit::chordal_mean(std::vector<UnitQuaterniond>{UnitQuaterniond(), UnitQuaterniond::Rx(pi)});
  EXPECT_FALSE(two.unique);
  EXPECT_LE(two.relative_gap, 1e-15);
  EXPECT_NEAR(two.top_eigenvalue, 0.5, 4 * eps);
  // The identity and the three half-turns: M = I/4, every direction is a mean.
  const auto four = rotkit::chordal_mean(std::vector<UnitQuaterniond>{
      UnitQuaterniond(), UnitQuaterniond::Rx(pi), UnitQuaterniond::Ry(pi), UnitQuaterniond::Rz(pi)});
  EXPECT_FALSE(four.unique);
  // Unequal weights break the tie; the gap is 1/3 of λ1 here: (0.6 − 0.4)/0.6.
  const auto tilted = rotkit::chordal_mean(std::vector<UnitQuaterniond>{UnitQuaterniond(), UnitQuaterniond::Rx(pi)},
                                           std::vector<double>{3.0, 2.0});
  EXPECT_TRUE(tilted.unique);
  EXPECT_NEAR(tilted.relative_gap, 1.0 / 3.0, 1e-15);
  EXPECT_LE(tilted.q_mean.angle_to(UnitQuaterniond()), 4 * eps);
  // A tie broken by less than the tolerance is still reported.
  const auto nearly = rotkit::chordal_mean(std::vector<UnitQuaterniond>{UnitQuaterniond(), UnitQuaterniond::Rx(pi)},
                                           std::vector<double>{1.0 + 1e-10, 1.0});
  EXPECT_FALSE(nearly.unique);
  EXPECT_TRUE(rotkit::chordal_mean(std::vector<UnitQuaterniond>{UnitQuaterniond(), UnitQuaterniond::Rx(pi)},
                                   std::vector<double>{1.0 + 1e-10, 1.0}, 1e-12)
                  .unique);
}

TEST(ChordalMean, WeightsOnlyMatterByTheirRatios) {
  const auto q = cluster(UnitQuaterniond::Rz(0.5), 6, 0.5, 2);
  const auto w = weights(6, 3);
  std::vector<double> big, zero_one = {0, 0, 1, 0, 0, 0};
  for (double x : w) big.push_back(x * 1e300);
  EXPECT_LE(rotkit::chordal_mean(q, big).q_mean.angle_to(rotkit::chordal_mean(q, w).q_mean), 4 * eps);
  EXPECT_LE(rotkit::chordal_mean(q, zero_one).q_mean.angle_to(q[2]), 4 * eps);
  EXPECT_LE(rotkit::karcher_mean(q, zero_one).q_mean.angle_to(q[2]), 4 * eps);
}

// ---------------------------------------------------------------------------------------
// Geodesic (Karcher) mean.

TEST(KarcherMean, AboutOneAxisIsTheWeightedMeanAngle) {
  // Angles within a half-turn of each other: the geodesic distances are |φ_i − φ|, so the
  // minimizer of Σ w (φ_i − φ)² is Σ w φ_i / Σ w.
  const Vector3d n = Vector3d(-1, 4, 8) / 9;
  const std::vector<double> phi{-0.4, 0.1, 0.9, 1.7, 2.5}, w{1.0, 2.0, 0.5, 1.5, 0.25};
  std::vector<UnitQuaterniond> q;
  double sw = 0, swp = 0;
  for (std::size_t i = 0; i < phi.size(); ++i) {
    q.push_back(UnitQuaterniond::from_axis_angle(n, phi[i]));
    sw += w[i];
    swp += w[i] * phi[i];
  }
  const auto k = rotkit::karcher_mean(q, w);
  EXPECT_TRUE(k.converged);
  EXPECT_LE(k.q_mean.angle_to(UnitQuaterniond::from_axis_angle(n, swp / sw)), 8 * eps);
  EXPECT_LE(k.last_step, 64 * eps);
  // The chordal mean differs here (circular mean of the angles): the two are not the same thing.
  EXPECT_GT(rotkit::chordal_mean(q, w).q_mean.angle_to(k.q_mean), 1e-3);
}

TEST(KarcherMean, SatisfiesTheOptimalityCondition) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const auto q = cluster(UnitQuaterniond::from_rotation_vector(Vector3d(0.1 * seed, 1, -2)), 15, 0.5, seed);
    const auto w = weights(15, seed + 100);
    const auto k = rotkit::karcher_mean(q, w);
    ASSERT_TRUE(k.converged);
    Vector3d g = Vector3d::Zero();
    double sw = 0;
    for (std::size_t i = 0; i < q.size(); ++i) {
      g += (k.q_mean.inverse() * q[i]).to_rotation_vector() * w[i];
      sw += w[i];
    }
    EXPECT_LE(g.norm() / sw, 1e-14) << seed;
    EXPECT_LT(k.max_angle, pi / 2);  // inside the uniqueness ball
    std::cout << "[ karcher ] seed " << seed << ": " << k.iterations << " iterations, last step " << k.last_step
              << " rad, max angle " << k.max_angle << "\n";
  }
}

TEST(KarcherMean, ReportsNonConvergence) {
  const auto q = cluster(UnitQuaterniond(), 10, 1.0, 8);
  rotkit::KarcherMeanOptions<double> one;
  one.max_iterations = 1;
  one.tolerance = 1e-300;
  const auto k = rotkit::karcher_mean(q, {}, one);
  EXPECT_FALSE(k.converged);
  EXPECT_EQ(k.iterations, 1);
  EXPECT_GT(k.last_step, 0.0);
  one.max_iterations = 0;
  expect_throw<rotkit::invalid_input>([&] { (void)rotkit::karcher_mean(q, {}, one); }, "karcher_mean",
                                      "max_iterations");
}

TEST(Means, RefuseBadInput) {
  using rotkit::invalid_input;
  using rotkit::non_finite_input;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<UnitQuaterniond> q{UnitQuaterniond::Rx(0.1), UnitQuaterniond::Ry(0.2)};
  for (const std::string f : {"chordal_mean", "karcher_mean"}) {
    auto call = [&](const std::vector<UnitQuaterniond>& qs, const std::vector<double>& w) {
      if (f == "chordal_mean")
        (void)rotkit::chordal_mean(qs, w);
      else
        (void)rotkit::karcher_mean(qs, w);
    };
    expect_throw<invalid_input>([&] { call({}, {}); }, f, "no rotations");
    expect_throw<invalid_input>([&] { call(q, {1.0}); }, f, "2 rotations and 1 weights");
    expect_throw<invalid_input>([&] { call(q, {1.0, -0.5}); }, f, "weights[1] = -0.5 is negative");
    // scipy's word for the rule ("non-negative"): Rotation.mean's message is this one.
    expect_throw<invalid_input>([&] { call(q, {1.0, -0.5}); }, f, "weights must be non-negative");
    expect_throw<non_finite_input>([&] { call(q, {nan, 1.0}); }, f, "weights[0] is NaN");
    expect_throw<non_finite_input>([&] { call(q, {1.0, std::numeric_limits<double>::infinity()}); }, f,
                                   "weights[1] is NaN or Inf");
    expect_throw<invalid_input>([&] { call(q, {0.0, 0.0}); }, f, "all 2 weights are zero");
  }
}

}  // namespace
