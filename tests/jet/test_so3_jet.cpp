// rotkit/so3.hpp against autodiff: every analytic Jacobian equals the ceres::Jet derivative of
// its defining map (tests/so3_jacobian_cases.hpp, the same maps the finite-difference test
// uses), at random points and at every branch threshold ± 1 ulp; and the jets' values equal
// the double functions' values. Also the Jacobian functions themselves on jets (their own
// derivatives, i.e. the second derivatives of Exp, against finite differences of the double
// functions), finite at τ = 0.
#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <rotkit/rotkit.hpp>

#include "so3_jacobian_cases.hpp"

namespace {

namespace so3 = rotkit::so3;
using J3 = ceres::Jet<double, 3>;
using V3d = Eigen::Vector3d;
using M3d = Eigen::Matrix3d;
constexpr double eps = 0x1p-52;

/// The jet derivative at 0 of a map R³ -> R³, and its value there.
template <typename Map>
M3d jet_jacobian(Map&& g, V3d* value = nullptr) {
  Eigen::Matrix<J3, 3, 1> d;
  for (int i = 0; i < 3; ++i) d[i] = J3(0.0, i);
  const Eigen::Matrix<J3, 3, 1> out = g(d);
  M3d J;
  for (int r = 0; r < 3; ++r) J.row(r) = out[r].v.transpose();
  if (value)
    for (int r = 0; r < 3; ++r) (*value)[r] = out[r].a;
  return J;
}

double worst_jet[2] = {0, 0};
std::string worst_jet_where[2];

template <template <typename> class G>
void check_against_jets(int slot) {
  const V3d p(0.7, -1.3, 2.1), rho(0.4, 1.1, -0.6);
  for (const V3d& t : so3cases::points()) {
    const std::pair<V3d, V3d> configs[] = {{t, V3d(0.3, -0.7, 1.1)}, {rho, t}};
    for (const auto& [tau, sigma] : configs) {
      so3cases::for_each_jacobian<G>(tau, sigma, p, [&](const std::string& name, const M3d& A, auto&& map) {
        V3d value;
        const M3d D = jet_jacobian(map, &value);
        const double scale = name.rfind("act J_pA_X", 0) == 0 ? p.norm() : 1.0;
        const double err = (A - D).cwiseAbs().maxCoeff() / scale;
        EXPECT_LE(err, 2e-15) << name << " at τ = " << tau.transpose() << ", σ = " << sigma.transpose() << "\n"
                              << A << "\njets:\n"
                              << D;
        // The value on jets is the double map's value.
        const V3d vd = map(V3d::Zero().eval());
        EXPECT_LE((value - vd).cwiseAbs().maxCoeff(), 4 * eps * (1 + vd.norm())) << name;
        if (err > worst_jet[slot]) {
          worst_jet[slot] = err;
          char buf[160];
          std::snprintf(buf, sizeof buf, "%s at |τ| = %.17g, |σ| = %.17g", name.c_str(), tau.norm(), sigma.norm());
          worst_jet_where[slot] = buf;
        }
      });
    }
  }
}

TEST(So3Jet, JacobiansMatrixVsAutodiff) {
  check_against_jets<rotkit::RotationMatrix>(0);
  std::printf("[ so3 ] worst |J_analytic - J_jet| (max entry), matrix: %.3g (%s)\n", worst_jet[0],
              worst_jet_where[0].c_str());
}
TEST(So3Jet, JacobiansQuaternionVsAutodiff) {
  check_against_jets<rotkit::UnitQuaternion>(1);
  std::printf("[ so3 ] worst |J_analytic - J_jet| (max entry), quaternion: %.3g (%s)\n", worst_jet[1],
              worst_jet_where[1].c_str());
}

// Log at exactly π (w = 0) and where the angle rounds beyond π_hi (w = 1e-17): the kernel
// clamps |τ| to π_hi there, and the clamp keeps the derivative of the unclamped formula
// (rotvec_from_log), so the jets give J_r⁻¹(τ) as at every other angle (before the fix: 0.64
// off in the radial direction).
TEST(So3Jet, LogAtExactlyPi) {
  for (const double w : {0.0, 1e-17, 1e-16}) {
    const auto q = rotkit::UnitQuaterniond::from_wxyz_normalized(w, 0.6, 0.8, 0);
    const auto check = [&](const auto& X) {
      M3d A;
      const V3d t = so3::log(X, &A);
      EXPECT_LE(t.norm(), 3.14159265358979323846);
      const M3d D = jet_jacobian([&](const auto& d) {
        using S = typename std::decay_t<decltype(d)>::Scalar;
        return so3::log(so3::plus_right(X.template cast<S>(), d));
      });
      EXPECT_LE((A - D).cwiseAbs().maxCoeff(), 2e-15) << "w = " << w << "\n" << A << "\njets:\n" << D;
    };
    check(q);
    check(q.to_rotation_matrix());
  }
}

// The Jacobian functions on jets: d/dτ_k of each entry against central differences of the
// double function (step 1e-5: error ~1e-10), finite at τ = 0 and on both sides of the series
// threshold θ = 1.
TEST(So3Jet, JacobianFunctionsOnJets) {
  using Fn = M3d (*)(const V3d&);
  using FnJ = Eigen::Matrix<J3, 3, 3> (*)(const Eigen::Matrix<J3, 3, 1>&);
  const std::pair<Fn, FnJ> fns[] = {
      {&so3::right_jacobian<double>, &so3::right_jacobian<J3>},
      {&so3::left_jacobian<double>, &so3::left_jacobian<J3>},
      {&so3::right_jacobian_inverse<double>, &so3::right_jacobian_inverse<J3>},
      {&so3::left_jacobian_inverse<double>, &so3::left_jacobian_inverse<J3>},
  };
  const V3d n(0.36, -0.48, 0.8);
  for (const double a : {0.0, 1e-300, 1e-8, 0.5, std::nextafter(1.0, 0.0), 1.0, std::nextafter(1.0, 2.0), 2.5, 3.1}) {
    const V3d t = a * n;
    for (const auto& [f, fj] : fns) {
      Eigen::Matrix<J3, 3, 1> tj;
      for (int i = 0; i < 3; ++i) tj[i] = J3(t[i], i);
      const Eigen::Matrix<J3, 3, 3> Mj = fj(tj);
      const M3d M = f(t);
      const double h = 1e-5;
      for (int k = 0; k < 3; ++k) {
        const M3d N = (f(V3d(t + h * V3d::Unit(k))) - f(V3d(t - h * V3d::Unit(k)))) / (2 * h);
        for (int e = 0; e < 9; ++e) {
          ASSERT_TRUE(std::isfinite(Mj(e).v[k])) << a;
          EXPECT_NEAR(Mj(e).v[k], N(e), 1e-9) << "θ = " << a << " entry " << e << " d/dτ" << k;
          EXPECT_LE(std::fabs(Mj(e).a - M(e)), 2 * eps) << a;
        }
      }
    }
  }
}

}  // namespace
