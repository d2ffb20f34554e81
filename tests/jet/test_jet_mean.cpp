// mean.hpp (chordal_mean, karcher_mean) on ceres::Jet: values against the double functions
// (exactly: the jet path computes the values with the real code), derivatives with respect to
// the input quaternions' raw components (normalized inside, CONVENTIONS §4) and the weights
// against central differences of the same functions in long double (Richardson), at three
// generic sets: clustered, signs flipped on some inputs (M and the means do not depend on
// them, §4), and spread to ~1.2 rad (still inside the Karcher uniqueness ball).
#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>
#include <rotkit/rotkit.hpp>

#include "jet_check.hpp"

namespace {

using ld = long double;
template <typename S, int N>
using Vec = Eigen::Matrix<S, N, 1>;
template <typename V>
using Sc = typename V::Scalar;
template <typename S>
using UQ = rotkit::UnitQuaternion<S>;

double worst_err = 0;

/// jet_check::jet_vs_finite_differences with the values to 16 eps: not bit-exact here, the
/// double normalization of the raw inputs runs in long double, the jet one in double (exact
/// values from equal inputs: JetMean.ValuesExact).
template <int N, typename F>
double check(const std::string& what, F&& f, const Vec<double, N>& x, double h = 1e-4, double tol = 1e-9) {
  const double err = jet_check::jet_vs_finite_differences<N>(what, f, x, h, tol, 16 * 0x1p-52);
  worst_err = std::max(worst_err, err);
  return err;
}

/// x = n raw quaternions (w, x, y, z; normalized here) then n weights. Output: the chordal mean
/// (4), λ1, λ2, the relative gap, the Karcher mean (4) and its max_angle.
template <int Nq>
struct MeanFn {
  template <typename V>
  Vec<Sc<V>, 12> operator()(const V& x) const {
    using S = Sc<V>;
    std::vector<UQ<S>> q;
    std::vector<S> w;
    for (int i = 0; i < Nq; ++i) q.push_back(UQ<S>::from_wxyz_normalized(x[4 * i], x[4 * i + 1], x[4 * i + 2], x[4 * i + 3]));
    for (int i = 0; i < Nq; ++i) w.push_back(x[4 * Nq + i]);
    const auto c = rotkit::chordal_mean(q, w);
    EXPECT_TRUE(c.unique);
    const auto k = rotkit::karcher_mean(q, w);
    EXPECT_TRUE(k.converged);
    Vec<S, 12> out;
    out << c.q_mean.coeffs_wxyz(), c.top_eigenvalue, c.second_eigenvalue, c.relative_gap, k.q_mean.coeffs_wxyz(),
        k.max_angle;
    return out;
  }
};

template <int Nq>
Vec<double, 5 * Nq> inputs(const std::vector<Vec<double, 3>>& r, const std::vector<double>& w, const std::vector<double>& sign,
                           double scale) {
  Vec<double, 5 * Nq> x;
  for (int i = 0; i < Nq; ++i) {
    // Raw components = scale · sign · (unit quaternion), so normalization is exercised too.
    const Vec<double, 4> c = UQ<double>::from_rotation_vector(r[i]).coeffs_wxyz() * (sign[i] * scale * (1 + 0.1 * i));
    x.template segment<4>(4 * i) = c;
    x[4 * Nq + i] = w[i];
  }
  return x;
}

TEST(JetMean, ClusteredGeneric) {
  const auto x = inputs<4>({{0.3, -0.2, 0.5}, {0.1, 0.1, 0.6}, {0.45, -0.3, 0.2}, {0.2, 0.05, 0.35}},
                           {1.0, 0.7, 2.3, 0.4}, {1, 1, 1, 1}, 1.0);
  check<20>("means clustered", MeanFn<4>{}, x);
}

TEST(JetMean, SignFlippedInputs) {
  const auto x = inputs<3>({{-0.8, 0.4, 0.1}, {-0.5, 0.9, -0.3}, {-1.0, 0.2, 0.5}}, {0.5, 1.5, 1.0}, {-1, 1, -1}, 0.8);
  check<15>("means signs flipped", MeanFn<3>{}, x);
}

TEST(JetMean, WideSpread) {
  const auto x = inputs<5>({{1.2, 0.0, 0.1}, {-0.3, 1.1, 0.2}, {0.1, -0.4, -1.2}, {0.6, 0.6, 0.5}, {-0.7, -0.5, 0.3}},
                           {1.0, 0.9, 1.1, 0.6, 1.3}, {1, -1, 1, 1, 1}, 1.3);
  check<25>("means wide spread", MeanFn<5>{}, x);
}

// Equal input values: the jet results' values are bit for bit those of the double functions.
TEST(JetMean, ValuesExact) {
  using J = ceres::Jet<double, 3>;
  const std::vector<Vec<double, 3>> r = {{1.2, 0.0, 0.1}, {-0.3, 1.1, 0.2}, {0.1, -0.4, -1.2}, {0.6, 0.6, 0.5}};
  const std::vector<double> wd = {1.0, 0.9, 1.1, 0.6};
  std::vector<UQ<double>> qd;
  std::vector<UQ<J>> qj;
  std::vector<J> wj;
  for (std::size_t i = 0; i < r.size(); ++i) {
    qd.push_back(UQ<double>::from_rotation_vector(r[i]));
    const Vec<double, 4> c = qd.back().coeffs_wxyz();
    qj.push_back(UQ<J>::make_unchecked(rotkit::Quaternion<J>::from_wxyz(J(c[0], 0), J(c[1], 1), J(c[2]), J(c[3], 2))));
    wj.push_back(J(wd[i]));
  }
  const auto cd = rotkit::chordal_mean(qd, wd);
  const auto cj = rotkit::chordal_mean(qj, wj);
  const auto kd = rotkit::karcher_mean(qd, wd);
  const auto kj = rotkit::karcher_mean(qj, wj);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(cj.q_mean.coeffs_wxyz()[k].a, cd.q_mean.coeffs_wxyz()[k]) << k;
    EXPECT_EQ(kj.q_mean.coeffs_wxyz()[k].a, kd.q_mean.coeffs_wxyz()[k]) << k;
  }
  EXPECT_EQ(cj.top_eigenvalue.a, cd.top_eigenvalue);
  EXPECT_EQ(cj.second_eigenvalue.a, cd.second_eigenvalue);
  EXPECT_EQ(cj.unique, cd.unique);
  EXPECT_EQ(kj.max_angle.a, kd.max_angle);
  EXPECT_EQ(kj.last_step.a, kd.last_step);
  EXPECT_EQ(kj.iterations, kd.iterations);
  EXPECT_EQ(kj.converged, kd.converged);
}

/// x and y the same double, bit for bit (signed zeros and NaN payloads included).
bool same_bits(double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; }

// The documented equality on random sets (mean.hpp, "Autodiff scalars"): n = 1…9 rotations,
// clustered (≤ 0.1 rad, where one rounding of the weight division shows in the last digit) or
// spread (≤ 1.2 rad), equal or random weights (one of them zero sometimes), signs flipped at
// random (CONVENTIONS §4: q and −q the same rotation), inputs carrying non-zero derivatives.
// Every value of every result field is that of the double function bit for bit.
TEST(JetMean, ValuesExactOnRandomSets) {
  using J = ceres::Jet<double, 4>;
  std::mt19937_64 gen(20261222);
  std::uniform_real_distribution<double> u(-1, 1);
  int mismatches = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const std::size_t n = 1 + static_cast<std::size_t>(trial % 9);
    const double spread = trial % 2 ? 1.2 : 0.1;
    const bool weighted = trial % 4 >= 2;
    std::vector<UQ<double>> qd;
    std::vector<UQ<J>> qj;
    std::vector<double> wd;
    std::vector<J> wj;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec<double, 3> r(spread * u(gen), spread * u(gen), spread * u(gen));
      Vec<double, 4> c = UQ<double>::from_rotation_vector(r).coeffs_wxyz();
      if (u(gen) < 0) c = -c;
      qd.push_back(UQ<double>::make_unchecked(rotkit::Quaternion<double>::from_wxyz(c[0], c[1], c[2], c[3])));
      Vec<J, 4> cj;
      for (int k = 0; k < 4; ++k) {
        cj[k] = J(c[k]);
        for (int d = 0; d < 4; ++d) cj[k].v[d] = u(gen);
      }
      qj.push_back(UQ<J>::make_unchecked(rotkit::Quaternion<J>::from_wxyz(cj[0], cj[1], cj[2], cj[3])));
      if (weighted) {
        const double w = (i == 1 && trial % 8 == 2) ? 0.0 : 0.05 + 3 * (u(gen) + 1);
        wd.push_back(w);
        J wjet(w);
        for (int d = 0; d < 4; ++d) wjet.v[d] = u(gen);
        wj.push_back(wjet);
      }
    }
    const std::string where = "trial " + std::to_string(trial) + " (n = " + std::to_string(n) + ")";
    const auto check_same = [&](const char* field, const J& j, double d) {
      if (!same_bits(j.a, d)) {
        ++mismatches;
        ADD_FAILURE() << where << ": " << field << " jet value " << rotkit::detail::shortest(j.a) << " double "
                      << rotkit::detail::shortest(d);
      }
    };
    const auto cd = rotkit::chordal_mean(qd, wd);
    const auto cj = rotkit::chordal_mean(qj, wj);
    const auto kd = rotkit::karcher_mean(qd, wd);
    const auto kj = rotkit::karcher_mean(qj, wj);
    for (int k = 0; k < 4; ++k) {
      check_same("chordal q_mean", cj.q_mean.coeffs_wxyz()[k], cd.q_mean.coeffs_wxyz()[k]);
      check_same("karcher q_mean", kj.q_mean.coeffs_wxyz()[k], kd.q_mean.coeffs_wxyz()[k]);
    }
    check_same("top_eigenvalue", cj.top_eigenvalue, cd.top_eigenvalue);
    check_same("second_eigenvalue", cj.second_eigenvalue, cd.second_eigenvalue);
    check_same("relative_gap", cj.relative_gap, cd.relative_gap);
    check_same("max_angle", kj.max_angle, kd.max_angle);
    check_same("last_step", kj.last_step, kd.last_step);
    EXPECT_EQ(cj.unique, cd.unique) << where;
    EXPECT_EQ(kj.iterations, kd.iterations) << where;
    EXPECT_EQ(kj.converged, kd.converged) << where;
    if (mismatches > 20) break;
  }
}

// The example this was found on: three small rotations, equal weights.
TEST(JetMean, ValuesExactThreeSmallRotations) {
  using J = ceres::Jet<double, 1>;
  const std::vector<Vec<double, 3>> r = {{0.01, 0.02, -0.1}, {0.03, -0.01, -0.2}, {-0.02, 0.01, -0.15}};
  std::vector<UQ<double>> qd;
  std::vector<UQ<J>> qj;
  for (const auto& ri : r) {
    qd.push_back(UQ<double>::from_rotation_vector(ri));
    const Vec<double, 4> c = qd.back().coeffs_wxyz();
    qj.push_back(UQ<J>::make_unchecked(rotkit::Quaternion<J>::from_wxyz(J(c[0], 0), J(c[1]), J(c[2]), J(c[3]))));
  }
  const auto cd = rotkit::chordal_mean(qd);
  const auto cj = rotkit::chordal_mean(qj);
  for (int k = 0; k < 4; ++k) EXPECT_TRUE(same_bits(cj.q_mean.coeffs_wxyz()[k].a, cd.q_mean.coeffs_wxyz()[k])) << k;
  EXPECT_TRUE(same_bits(cj.relative_gap.a, cd.relative_gap));
}

// A repeated top eigenvalue stays reported (two rotations π apart, equal weights); the jet
// path still runs (derivatives are not defined there, only required to be computed without
// throwing).
TEST(JetMean, NonUniqueReported) {
  using J = ceres::Jet<double, 2>;
  const std::vector<UQ<J>> q = {UQ<J>::from_rotation_vector(Vec<J, 3>(J(0.3, 0), J(0), J(0))),
                                UQ<J>::from_rotation_vector(Vec<J, 3>(J(0.3 + 3.14159265358979323846, 1), J(0), J(0)))};
  const auto c = rotkit::chordal_mean(q);
  const auto cd = rotkit::chordal_mean(std::vector<UQ<double>>{UQ<double>::from_rotation_vector(Vec<double, 3>(0.3, 0, 0)),
                                                               UQ<double>::from_rotation_vector(Vec<double, 3>(0.3 + 3.14159265358979323846, 0, 0))});
  EXPECT_FALSE(c.unique);
  EXPECT_EQ(c.unique, cd.unique);
  EXPECT_EQ(c.relative_gap.a, cd.relative_gap);
}

TEST(JetMean, Report) { std::printf("[jet mean] worst relative derivative disagreement %.3g\n", worst_err); }

}  // namespace
