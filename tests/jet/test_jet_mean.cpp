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
