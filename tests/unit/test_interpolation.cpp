// Interpolation (rotkit/interpolation.hpp): nlerp, slerp at many parameters, the principal
// power and squad. Expected values: closed forms for rotations about one axis (CONVENTIONS §4:
// q = (cos θ/2, sin θ/2 n), §5: angles in [0, π]), properties (endpoints, shorter arc, sign
// independence, (q^½)² = q, tangent continuity of squad by finite differences), bad input (§6).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <rotkit/interpolation.hpp>
#include <rotkit/rotkit.hpp>

#include "reference.hpp"

namespace {

using ref::expect_throw;
using rotkit::UnitQuaterniond;
using Eigen::Vector3d;

constexpr double eps = std::numeric_limits<double>::epsilon();
constexpr double pi = 3.14159265358979323846;
const double nan = std::numeric_limits<double>::quiet_NaN();

UnitQuaterniond neg(const UnitQuaterniond& q) { return UnitQuaterniond::from_wxyz(-q.w(), -q.x(), -q.y(), -q.z()); }

std::vector<UnitQuaterniond> random_rotations(int n, unsigned seed, double max_angle = pi) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(0.0, max_angle);
  std::vector<UnitQuaterniond> out;
  for (int i = 0; i < n; ++i) {
    const Vector3d axis = Vector3d(g(rng), g(rng), g(rng)).normalized();
    out.push_back(UnitQuaterniond::from_rotation_vector(axis * u(rng)));
  }
  return out;
}

// ---------------------------------------------------------------------------------------
// nlerp

TEST(Nlerp, ClosedFormAboutOneAxis) {
  // From the identity to a rotation by θ about n: the rotation about n by
  // 2 atan2(t sin(θ/2), (1 − t) + t cos(θ/2)) (the normalized chord of CONVENTIONS §4's q).
  const Vector3d n = Vector3d(2, -1, 2) / 3;
  for (double theta : {0.1, 1.0, 2.0, 3.0}) {
    const UnitQuaterniond q1 = UnitQuaterniond::from_axis_angle(n, theta);
    for (double t : {0.0, 0.1, 0.25, 0.5, 0.8, 1.0, 1.5, -0.5}) {
      const double a = 2 * std::atan2(t * std::sin(theta / 2), (1 - t) + t * std::cos(theta / 2));
      const UnitQuaterniond expected = UnitQuaterniond::from_axis_angle(n, a);
      EXPECT_LE(rotkit::nlerp(UnitQuaterniond(), q1, t).angle_to(expected), 4 * eps) << theta << " " << t;
    }
  }
}

TEST(Nlerp, EndpointsMidpointAndShorterArc) {
  const auto q = random_rotations(20, 7);
  for (std::size_t i = 0; i + 1 < q.size(); ++i) {
    const UnitQuaterniond &a = q[i], &b = q[i + 1];
    EXPECT_LE(rotkit::nlerp(a, b, 0.0).angle_to(a), 2 * eps);
    EXPECT_LE(rotkit::nlerp(a, b, 1.0).angle_to(b), 2 * eps);
    // At t = ½ the chord's midpoint normalized is the arc's midpoint: nlerp = slerp.
    EXPECT_LE(rotkit::nlerp(a, b, 0.5).angle_to(rotkit::slerp(a, b, 0.5)), 8 * eps);
    // The sign of either input does not change the rotation (shorter arc, like slerp).
    for (double t : {0.2, 0.7}) {
      EXPECT_LE(rotkit::nlerp(a, neg(b), t).angle_to(rotkit::nlerp(a, b, t)), 2 * eps);
      EXPECT_LE(rotkit::nlerp(neg(a), b, t).angle_to(rotkit::nlerp(a, b, t)), 2 * eps);
      // On the same great circle as slerp: the distances to the endpoints add up.
      const UnitQuaterniond m = rotkit::nlerp(a, b, t);
      EXPECT_NEAR(m.angle_to(a) + m.angle_to(b), a.angle_to(b), 64 * eps);
    }
  }
}

TEST(Nlerp, HugeParametersStayFiniteAndUnit) {
  const UnitQuaterniond a = UnitQuaterniond::Rx(0.3), b = UnitQuaterniond::Rz(1.1);
  for (double t : {1e300, -1e300, 1.7e308, -1.7e308}) {
    const UnitQuaterniond m = rotkit::nlerp(a, b, t);
    EXPECT_NEAR(m.quaternion().norm(), 1.0, 2 * eps);
    // The limit t -> ±∞ is the direction ±(b − a): the same rotation for both signs.
    const UnitQuaterniond lim = UnitQuaterniond::normalized(b.quaternion() - a.quaternion());
    EXPECT_LE(m.angle_to(lim), 1e-12) << t;
  }
  expect_throw<rotkit::non_finite_input>([&] { (void)rotkit::nlerp(a, b, nan); }, "nlerp", "NaN");
  expect_throw<rotkit::non_finite_input>([&] { (void)rotkit::nlerp(a, b, std::vector<double>{0.1, nan}); }, "nlerp",
                                         "ts[1]");
}

// ---------------------------------------------------------------------------------------
// slerp at many parameters and the principal power

TEST(Slerp, ManyParametersAreTheScalarSlerpBitForBit) {
  const auto q = random_rotations(6, 11);
  std::vector<double> ts;
  for (int i = -5; i <= 25; ++i) ts.push_back(i / 20.0);
  for (std::size_t i = 0; i + 1 < q.size(); ++i) {
    const auto many = rotkit::slerp(q[i], q[i + 1], ts);
    ASSERT_EQ(many.size(), ts.size());
    for (std::size_t k = 0; k < ts.size(); ++k)
      EXPECT_EQ(many[k].coeffs_wxyz(), UnitQuaterniond::slerp(q[i], q[i + 1], ts[k]).coeffs_wxyz());
  }
}

TEST(Slerp, ClosedFormAboutOneAxisAtConstantRate) {
  const Vector3d n = Vector3d(1, 2, 2) / 3;
  const double a0 = -0.4, a1 = 2.1;
  std::vector<double> ts{0.0, 0.3, 0.5, 0.9, 1.0, 1.2};
  const auto out = rotkit::slerp(UnitQuaterniond::from_axis_angle(n, a0), UnitQuaterniond::from_axis_angle(n, a1), ts);
  for (std::size_t k = 0; k < ts.size(); ++k)
    EXPECT_LE(out[k].angle_to(UnitQuaterniond::from_axis_angle(n, a0 + ts[k] * (a1 - a0))), 4 * eps) << ts[k];
  expect_throw<rotkit::non_finite_input>(
      [&] { (void)rotkit::slerp(UnitQuaterniond(), UnitQuaterniond::Rx(1.0), std::vector<double>{0.5, 0.1, nan}); },
      "slerp", "ts[2]");
  expect_throw<rotkit::invalid_input>(
      [&] { (void)rotkit::slerp(UnitQuaterniond(), UnitQuaterniond::from_axis_angle(n, 1.0), std::vector<double>{1e25}); },
      "slerp", "cannot be determined");
  expect_throw<rotkit::invalid_input>(
      [&] { (void)rotkit::slerp(UnitQuaterniond(), UnitQuaterniond::from_axis_angle(n, 1.0), 1e25); }, "slerp",
      "cannot be determined");
  expect_throw<rotkit::non_finite_input>([&] { (void)rotkit::slerp(UnitQuaterniond(), UnitQuaterniond::Rx(1.0), nan); },
                                         "slerp", "t is NaN");
}

TEST(PrincipalPower, ClosedFormAboutOneAxis) {
  // q = rotation by θ in (0, π) about n: q^t = rotation by t θ about n.
  const Vector3d n = Vector3d(-2, 1, 2) / 3;
  for (double theta : {1e-9, 0.3, 1.5, 3.0}) {
    const UnitQuaterniond q = UnitQuaterniond::from_axis_angle(n, theta);
    for (double t : {-1.0, 0.0, 0.25, 0.5, 1.0, 2.0, 3.5})
      EXPECT_LE(rotkit::principal_power(q, t).angle_to(UnitQuaterniond::from_axis_angle(n, t * theta)), 8 * eps)
          << theta << " " << t;
    // −q is the same rotation and has the same powers (the canonical sign is used).
    EXPECT_LE(rotkit::principal_power(neg(q), 0.5).angle_to(rotkit::principal_power(q, 0.5)), 2 * eps);
  }
  // An angle beyond π is the rotation by 2π − θ about −n: its principal root turns that way.
  const UnitQuaterniond q4 = UnitQuaterniond::from_axis_angle(n, 4.0);
  EXPECT_LE(rotkit::principal_power(q4, 0.5).angle_to(UnitQuaterniond::from_axis_angle(-n, (2 * pi - 4.0) / 2)),
            8 * eps);
}

TEST(PrincipalPower, SquareRootSquaredAndPowerLaws) {
  for (const auto& q : random_rotations(50, 3)) {
    const UnitQuaterniond h = rotkit::principal_power(q, 0.5);
    EXPECT_LE((h * h).angle_to(q), 8 * eps);
    EXPECT_LE(h.angle(), pi / 2 + 4 * eps);  // half of an angle in [0, π]
    EXPECT_LE(rotkit::principal_power(q, -1.0).angle_to(q.inverse()), 4 * eps);
    EXPECT_LE(rotkit::principal_power(q, 0.3).angle_to(rotkit::slerp(UnitQuaterniond(), q, 0.3)), 8 * eps);
    EXPECT_LE((rotkit::principal_power(q, 0.3) * rotkit::principal_power(q, 0.4)).angle_to(rotkit::principal_power(q, 0.7)),
              8 * eps);
  }
}

TEST(PrincipalPower, AtExactlyPiTheCanonicalAxisDecides) {
  // Rx(π) is (0, 1, 0, 0) or (0, −1, 0, 0); both canonicalize to +x (CONVENTIONS §4).
  const UnitQuaterniond plus = UnitQuaterniond::from_wxyz(0, 1, 0, 0), minus = UnitQuaterniond::from_wxyz(0, -1, 0, 0);
  EXPECT_LE(rotkit::principal_power(plus, 0.5).angle_to(UnitQuaterniond::Rx(pi / 2)), 2 * eps);
  EXPECT_LE(rotkit::principal_power(minus, 0.5).angle_to(UnitQuaterniond::Rx(pi / 2)), 2 * eps);
  // (0, 0, −1, 1)/√2 has w = 0: canonical form (0, 0, 1, −1)/√2, axis (0, 1, −1)/√2.
  const UnitQuaterniond q = UnitQuaterniond::from_wxyz_normalized(0, 0, -1, 1);
  EXPECT_LE(rotkit::principal_power(q, 0.5).angle_to(UnitQuaterniond::from_axis_angle(Vector3d(0, 1, -1) / std::sqrt(2.0), pi / 2)),
            4 * eps);
  expect_throw<rotkit::non_finite_input>([&] { (void)rotkit::principal_power(plus, nan); }, "principal_power",
                                         "exponent");
  expect_throw<rotkit::invalid_input>([&] { (void)rotkit::principal_power(UnitQuaterniond::from_rotation_vector(Vector3d(0.6, 0.8, 0)), 1e22); },
                                      "principal_power", "cannot be determined");
  // The same rotation as the member pow, bit for bit.
  for (const auto& q : random_rotations(10, 17))
    EXPECT_EQ(rotkit::principal_power(q, 0.37).coeffs_wxyz(), q.pow(0.37).coeffs_wxyz());
}

// ---------------------------------------------------------------------------------------
// squad

TEST(Squad, UniformlySpacedKeysAboutOneAxisGiveConstantRate) {
  // Keys Rz(kφ): Log(q_k* q_{k±1}) = ±φ z, so s_k = q_k and squad is slerp: Rz((k + t) φ).
  const double phi = 0.7;
  std::vector<UnitQuaterniond> keys;
  for (int k = 0; k < 5; ++k) keys.push_back(UnitQuaterniond::Rz(k * phi));
  for (int k = 1; k < 4; ++k)
    EXPECT_LE(rotkit::squad_control_point(keys[k - 1], keys[k], keys[k + 1]).angle_to(keys[k]), 4 * eps);
  std::vector<double> us;
  for (int i = 0; i <= 40; ++i) us.push_back(i * 0.1);
  const auto out = rotkit::squad_path(keys, us);
  for (std::size_t i = 0; i < us.size(); ++i)
    EXPECT_LE(out[i].angle_to(UnitQuaterniond::Rz(us[i] * phi)), 16 * eps) << us[i];
}

TEST(Squad, ClosedFormAboutOneAxisWithUnevenAngles) {
  // Keys Rz(φ_k): s_k = Rz(φ_k − d_k), d_k = (φ_{k+1} − 2φ_k + φ_{k−1})/4 (d = 0 at the ends), and
  // squad's angle is (1 − w) A + w B, A = (1 − t)φ_k + tφ_{k+1}, B = (1 − t)(φ_k − d_k) +
  // t(φ_{k+1} − d_{k+1}), w = 2t(1 − t) (every arc below π here).
  const std::vector<double> phi{0.0, 0.5, 1.6, 1.9, 2.2};
  std::vector<UnitQuaterniond> keys;
  for (double p : phi) keys.push_back(UnitQuaterniond::Rz(p));
  std::vector<double> d(phi.size(), 0.0);
  for (std::size_t k = 1; k + 1 < phi.size(); ++k) d[k] = (phi[k + 1] - 2 * phi[k] + phi[k - 1]) / 4;
  std::vector<double> us;
  for (int i = 0; i <= 32; ++i) us.push_back(i * 0.125);
  const auto out = rotkit::squad_path(keys, us);
  for (std::size_t i = 0; i < us.size(); ++i) {
    std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(us[i]), phi.size() - 2);
    const double t = us[i] - k, w = 2 * t * (1 - t);
    const double A = (1 - t) * phi[k] + t * phi[k + 1];
    const double B = (1 - t) * (phi[k] - d[k]) + t * (phi[k + 1] - d[k + 1]);
    EXPECT_LE(out[i].angle_to(UnitQuaterniond::Rz((1 - w) * A + w * B)), 16 * eps) << us[i];
  }
}

TEST(Squad, PassesThroughTheKeysWithContinuousTangent) {
  const auto keys = random_rotations(7, 21, 1.2);
  // Consecutive keys at most 2.4 rad apart: every arc shorter than π.
  std::vector<double> at_keys;
  for (std::size_t k = 0; k < keys.size(); ++k) at_keys.push_back(static_cast<double>(k));
  const auto through = rotkit::squad_path(keys, at_keys);
  for (std::size_t k = 0; k < keys.size(); ++k) EXPECT_LE(through[k].angle_to(keys[k]), 8 * eps);
  // One-sided difference quotients of the body rate just before and just after each
  // interior key agree to O(δ) (C1); piecewise slerp (all s = q) jumps by O(1) there.
  const double delta = 1e-6;
  double worst = 0, worst_slerp = 0;
  for (std::size_t k = 1; k + 1 < keys.size(); ++k) {
    const double u = static_cast<double>(k);
    const auto p = rotkit::squad_path(keys, {u - delta, u, u + delta});
    const Vector3d before = (p[0].inverse() * p[1]).to_rotation_vector() / delta;
    const Vector3d after = (p[1].inverse() * p[2]).to_rotation_vector() / delta;
    worst = std::max(worst, (before - after).norm());
    const Vector3d sb = (UnitQuaterniond::slerp(keys[k - 1], keys[k], 1 - delta).inverse() * keys[k]).to_rotation_vector() / delta;
    const Vector3d sa = (keys[k].inverse() * UnitQuaterniond::slerp(keys[k], keys[k + 1], delta)).to_rotation_vector() / delta;
    worst_slerp = std::max(worst_slerp, (sb - sa).norm());
  }
  EXPECT_LE(worst, 1e-4);
  EXPECT_GT(worst_slerp, 0.1);
}

TEST(Squad, SignsOfTheKeysDoNotMatter) {
  auto keys = random_rotations(5, 5, 1.0);
  auto flipped = keys;
  flipped[1] = neg(flipped[1]);
  flipped[4] = neg(flipped[4]);
  std::vector<double> us{0.0, 0.3, 1.5, 2.2, 3.9, 4.0};
  const auto a = rotkit::squad_path(keys, us), b = rotkit::squad_path(flipped, us);
  for (std::size_t i = 0; i < us.size(); ++i) EXPECT_LE(a[i].angle_to(b[i]), 8 * eps) << us[i];
}

TEST(Squad, RefusesBadInput) {
  const UnitQuaterniond a = UnitQuaterniond::Rx(0.1), b = UnitQuaterniond::Ry(0.2);
  expect_throw<rotkit::invalid_input>([&] { (void)rotkit::squad(a, b, a, b, 1.5); }, "squad", "outside [0, 1]");
  expect_throw<rotkit::non_finite_input>([&] { (void)rotkit::squad(a, b, a, b, nan); }, "squad", "NaN");
  expect_throw<rotkit::invalid_input>([&] { (void)rotkit::squad_path(std::vector<UnitQuaterniond>{a}, {0.0}); }, "squad_path", "at least two");
  expect_throw<rotkit::invalid_input>([&] { (void)rotkit::squad_path(std::vector<UnitQuaterniond>{a, b}, {0.5, 1.01}); }, "squad_path",
                                      "us[1] = 1.01 is outside [0, 1]");
  expect_throw<rotkit::non_finite_input>([&] { (void)rotkit::squad_path(std::vector<UnitQuaterniond>{a, b}, {nan}); }, "squad_path", "us[0]");
  // squad with its own control points at the ends reproduces the keys.
  EXPECT_LE(rotkit::squad(a, b, a, b, 0.0).angle_to(a), 2 * eps);
  EXPECT_LE(rotkit::squad(a, b, a, b, 1.0).angle_to(b), 2 * eps);
}

}  // namespace
