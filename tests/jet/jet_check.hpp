// The check every autodiff test makes: a function's ceres::Jet derivative against central
// finite differences in long double (steps h and h/2 combined by Richardson extrapolation),
// and the jet's value against the same function evaluated in double.
#pragma once

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Core>

namespace jet_check {

template <typename S, int N>
using Vec = Eigen::Matrix<S, N, 1>;

/// A matrix as one vector (column-major), for functions whose output is a matrix.
template <typename S, int R, int C>
Vec<S, R * C> flat(const Eigen::Matrix<S, R, C>& M) {
  return Eigen::Map<const Vec<S, R * C>>(M.data());
}

/// Checks f (Vec<S, N> -> Vec<S, M> for S = ceres::Jet<double, N>, double and long double) at x:
/// the jet's derivative within tol of the finite differences, relative to max(1, |FD|), and each
/// output's value within value_tol of f(double) relative to max(1, |value|), finite. Returns
/// the derivative error.
template <int N, typename F>
double jet_vs_finite_differences(const std::string& what, F&& f, const Vec<double, N>& x, double h, double tol,
                                 double value_tol) {
  using ld = long double;
  using JN = ceres::Jet<double, N>;
  Vec<JN, N> xj;
  for (int i = 0; i < N; ++i) xj[i] = JN(x[i], i);
  const auto out = f(xj);
  constexpr int M = decltype(out)::RowsAtCompileTime;
  Eigen::Matrix<double, M, N> D;
  for (int r = 0; r < M; ++r) D.row(r) = out[r].v.transpose();
  Eigen::Matrix<ld, M, N> FD;
  const Vec<ld, N> xl = x.template cast<ld>();
  for (int i = 0; i < N; ++i) {
    const auto diff = [&](ld s) {
      Vec<ld, N> a = xl, b = xl;
      a[i] += s;
      b[i] -= s;
      return Vec<ld, M>((f(a) - f(b)) / (2 * s));
    };
    FD.col(i) = (4 * diff(ld(h) / 2) - diff(ld(h))) / 3;
  }
  const double scale = std::max(1.0, static_cast<double>(FD.cwiseAbs().maxCoeff()));
  const double err = static_cast<double>((D.template cast<ld>() - FD).cwiseAbs().maxCoeff()) / scale;
  EXPECT_LE(err, tol) << what << " at " << x.transpose() << "\njets:\n" << D << "\nfinite differences:\n"
                      << FD.template cast<double>();
  const Vec<double, M> vd = f(x);
  for (int r = 0; r < M; ++r) {
    EXPECT_TRUE(std::isfinite(out[r].a) && D.row(r).allFinite()) << what << " row " << r;
    EXPECT_LE(std::fabs(out[r].a - vd[r]), value_tol * std::max(1.0, std::fabs(vd[r]))) << what << " value " << r;
  }
  return err;
}

}  // namespace jet_check
