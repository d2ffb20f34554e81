// rotkit/so3.hpp: Exp/Log, ⊕/⊖ (right and left), the adjoint, the four Jacobians of Exp and
// the optional Jacobian outputs — closed forms (CONVENTIONS §1, §5), identities, and every
// analytic Jacobian against central finite differences (long double, Richardson-extrapolated)
// at random points and at every branch threshold ± 1 ulp. The same Jacobians are checked
// against autodiff (ceres::Jet) in tests/jet/test_so3_jet.cpp, through the same maps
// (tests/so3_jacobian_cases.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <rotkit/rotkit.hpp>

#include "reference.hpp"
#include "so3_jacobian_cases.hpp"

namespace {

namespace so3 = rotkit::so3;
using ld = long double;
using V3d = Eigen::Vector3d;
using M3d = Eigen::Matrix3d;
template <typename S>
using V3 = Eigen::Matrix<S, 3, 1>;
const double pi = 3.14159265358979323846;

/// Central differences of a map R³ -> R³ at 0 in long double, two step sizes combined by
/// Richardson extrapolation (truncation O(h⁴), rounding ~1e-19/h). An output that jumped to
/// the other representative of the same rotation (Log across π) is mapped back (τ − 2π τ/|τ|),
/// so the differences see the continuous branch through g(0).
template <typename Map>
Eigen::Matrix<ld, 3, 3> central_differences(Map&& g) {
  const V3<ld> g0 = g(V3<ld>::Zero());
  const auto eval = [&](const V3<ld>& d) {
    V3<ld> v = g(d);
    if ((v - g0).norm() > 1) v -= (2 * ref::pi / v.norm()) * v;
    return v;
  };
  Eigen::Matrix<ld, 3, 3> J;
  // Step measured: at 1e-5 long double rounding near π dominates (1e-13), at 1e-4 it is 8e-15.
  const ld h = 1e-4L;
  for (int i = 0; i < 3; ++i) {
    const V3<ld> e = V3<ld>::Unit(i);
    const V3<ld> d1 = (eval(h * e) - eval(-h * e)) / (2 * h);
    const V3<ld> d2 = (eval(h / 2 * e) - eval(-h / 2 * e)) / h;
    J.col(i) = (4 * d2 - d1) / 3;
  }
  return J;
}

/// Worst disagreement seen per group type (printed by each test).
double worst_fd[2] = {0, 0};
std::string worst_fd_where[2];

template <template <typename> class G>
void check_against_fd(int slot) {
  const V3d p(0.7, -1.3, 2.1), rho(0.4, 1.1, -0.6);
  for (const V3d& t : so3cases::points()) {
    // x = Exp(t) with a fixed σ; and a fixed x with σ = t (the ⊕/⊖ Jacobians at t).
    const std::pair<V3d, V3d> configs[] = {{t, V3d(0.3, -0.7, 1.1)}, {rho, t}};
    for (const auto& config : configs) {
      const V3d& tau = config.first;  // not a structured binding: C++17 lambdas cannot capture those
      const V3d& sigma = config.second;
      so3cases::for_each_jacobian<G>(tau, sigma, p, [&](const std::string& name, const M3d& A, auto&& map) {
        const Eigen::Matrix<ld, 3, 3> N = central_differences(map);
        const double scale = name.rfind("act J_pA_X", 0) == 0 ? p.norm() : 1.0;
        const double err = static_cast<double>((A.cast<ld>() - N).cwiseAbs().maxCoeff()) / scale;
        EXPECT_LE(err, 5e-14) << name << " at τ = " << tau.transpose() << ", σ = " << sigma.transpose() << "\n"
                              << A << "\nfinite differences:\n"
                              << N.cast<double>();
        if (err > worst_fd[slot]) {
          worst_fd[slot] = err;
          char buf[160];
          std::snprintf(buf, sizeof buf, "%s at |τ| = %.17g, |σ| = %.17g", name.c_str(), tau.norm(), sigma.norm());
          worst_fd_where[slot] = buf;
        }
      });
    }
  }
}

TEST(So3, JacobiansMatrixVsFiniteDifferences) {
  check_against_fd<rotkit::RotationMatrix>(0);
  std::printf("[ so3 ] worst |J_analytic - J_fd| (max entry), matrix: %.3g (%s)\n", worst_fd[0], worst_fd_where[0].c_str());
}
TEST(So3, JacobiansQuaternionVsFiniteDifferences) {
  check_against_fd<rotkit::UnitQuaternion>(1);
  std::printf("[ so3 ] worst |J_analytic - J_fd| (max entry), quaternion: %.3g (%s)\n", worst_fd[1],
              worst_fd_where[1].c_str());
}
// CONVENTIONS §5 / §1: Exp(θ e_z) = Rz(θ), and the closed form of J_r about a coordinate axis:
// J_r(θ e_z) = [sin θ/θ, (1 − cos θ)/θ, 0; −(1 − cos θ)/θ, sin θ/θ, 0; 0, 0, 1].
TEST(So3, ClosedFormsAboutAnAxis) {
  for (const double th : {1e-9, 1e-4, 0.3, 0.999999, 1.0, 1.000001, 2.0, 3.0, std::nextafter(pi, 0.0)}) {
    const V3d t(0, 0, th);
    const ref::Mat3 Rz = ref::axis_matrix(2, th);
    EXPECT_LE(ref::rotation_error(Rz, so3::exp_matrix(t).matrix()), 2 * ref::eps);
    EXPECT_LE(ref::rotation_error(Rz, so3::exp_quaternion(t).to_rotation_matrix().matrix()), 2 * ref::eps);
    const ld s = std::sin(ld(th)) / th, sh = std::sin(ld(th) / 2), c = 2 * sh * sh / th;  // no cancellation
    ref::Mat3 Jr;
    Jr << s, c, 0, -c, s, 0, 0, 0, 1;
    EXPECT_LE(static_cast<double>((so3::right_jacobian(t).cast<ld>() - Jr).cwiseAbs().maxCoeff()), 2 * ref::eps) << th;
    EXPECT_LE(static_cast<double>((so3::left_jacobian(t).cast<ld>() - Jr.transpose()).cwiseAbs().maxCoeff()),
              2 * ref::eps);
    // The inverse in closed form: J_r⁻¹ = [(θ/2)cot(θ/2), −θ/2, 0; θ/2, (θ/2)cot(θ/2), 0; 0, 0, 1].
    const ld h = ld(th) / 2, hc = h * std::cos(h) / std::sin(h);
    ref::Mat3 Ji;
    Ji << hc, -h, 0, h, hc, 0, 0, 0, 1;
    EXPECT_LE(static_cast<double>((so3::right_jacobian_inverse(t).cast<ld>() - Ji).cwiseAbs().maxCoeff()),
              2 * ref::eps);
    EXPECT_LE(static_cast<double>((so3::left_jacobian_inverse(t).cast<ld>() - Ji.transpose()).cwiseAbs().maxCoeff()),
              2 * ref::eps);
  }
}

// Identities: J_r(0) = I, J_l(τ) = J_r(−τ) = J_r(τ)ᵀ = Exp(τ) J_r(τ), J_r⁻¹ J_r = I, J_r(τ) τ = τ,
// the adjoint X Exp(τ) X⁻¹ = Exp(Ad_X τ), right/left ⊕ and ⊖ round trips.
TEST(So3, Identities) {
  EXPECT_EQ(so3::right_jacobian(V3d(V3d::Zero())), M3d::Identity());
  EXPECT_EQ(so3::left_jacobian_inverse(V3d(V3d::Zero())), M3d::Identity());
  for (const V3d& t : so3cases::points()) {
    if (t.norm() == 0) continue;
    const M3d Jr = so3::right_jacobian(t), Jl = so3::left_jacobian(t);
    EXPECT_LE((Jl - so3::right_jacobian(V3d(-t))).cwiseAbs().maxCoeff(), 2 * ref::eps);
    EXPECT_LE((Jl - Jr.transpose()).cwiseAbs().maxCoeff(), 2 * ref::eps);
    EXPECT_LE((Jl - so3::exp_matrix(t).matrix() * Jr).cwiseAbs().maxCoeff(), 8 * ref::eps);
    EXPECT_LE((so3::right_jacobian_inverse(t) * Jr - M3d::Identity()).cwiseAbs().maxCoeff(), 16 * ref::eps);
    EXPECT_LE((so3::left_jacobian_inverse(t) * Jl - M3d::Identity()).cwiseAbs().maxCoeff(), 16 * ref::eps);
    EXPECT_LE((Jr * t - t).norm(), 4 * ref::eps * (1 + t.norm()));
    const auto X = so3::exp_matrix(V3d(0.4, 1.1, -0.6));
    const V3d s(0.3, -0.7, 1.1);
    const auto lhs = X * so3::exp_matrix(t) * X.inverse();
    EXPECT_LE(lhs.angle_to(so3::exp_matrix(V3d(so3::adjoint(X) * t))), 8 * ref::eps);
    EXPECT_LE(so3::plus_right(X, s).angle_to(so3::plus_left(X, V3d(so3::adjoint(X) * s))), 8 * ref::eps);
    if (t.norm() < 3) {  // off π, where Log is unique
      const auto Y = so3::plus_right(X, t);
      EXPECT_LE((so3::minus_right(Y, X) - t).norm(), 16 * ref::eps);
      EXPECT_LE((so3::minus_left(so3::plus_left(X, t), X) - t).norm(), 16 * ref::eps);
      const auto q = so3::exp_quaternion(V3d(0.4, 1.1, -0.6));
      EXPECT_LE((so3::minus_right(so3::plus_right(q, t), q) - t).norm(), 16 * ref::eps);
      EXPECT_LE((so3::log(so3::exp_quaternion(t)) - t).norm(), 4 * ref::eps * (1 + t.norm()));
      EXPECT_LE((so3::log(so3::exp_matrix(t)) - t).norm(), 4 * ref::eps * (1 + t.norm()));
    }
  }
  // Relative accuracy of Exp/Log at tiny angles (the kernels' series).
  const V3d tiny(3e-300, -4e-300, 1.2e-299);
  EXPECT_LE((so3::log(so3::exp_quaternion(tiny)) - tiny).norm(), 2 * ref::eps * tiny.norm());
  EXPECT_LE((so3::log(so3::exp_matrix(tiny)) - tiny).norm(), 2 * ref::eps * tiny.norm());
  // Log at exactly π: length π, Jacobian finite (J_r⁻¹ at π is regular).
  M3d J;
  const V3d tp = so3::log(rotkit::RotationMatrixd::Rx(pi), &J);
  EXPECT_NEAR(tp.norm(), pi, 4e-16);
  EXPECT_TRUE(J.allFinite());
}

// The series/closed-form switch of the coefficients at θ = 1 (detail/kernels/so3.hpp): both
// sides agree with a long double reference to a few ε, and the two branches meet.
TEST(So3, CoefficientBranchesMeetAtTheThreshold) {
  const V3d n(0.36, -0.48, 0.8);
  double worst = 0;
  for (double a = std::nextafter(1.0, 0.0) - 64 * ref::eps; a < 1.0 + 64 * ref::eps; a = std::nextafter(a, 2.0)) {
    const V3d t = a * n;
    const ld th = ref::Vec3(t.cast<ld>()).norm();
    const ld ca = (1 - std::cos(th)) / (th * th), cb = (th - std::sin(th)) / (th * th * th);
    const ld cc = (1 - (th / 2) * std::cos(th / 2) / std::sin(th / 2)) / (th * th);
    const auto coef = rotkit::detail::so3_coefficients(t);
    worst = std::max({worst, std::fabs(static_cast<double>((coef.a - ca) / ca)),
                      std::fabs(static_cast<double>((coef.b - cb) / cb)),
                      std::fabs(static_cast<double>((coef.c - cc) / cc))});
  }
  // The long double closed forms themselves cancel (~12·2^-64/θ² relative): far below this.
  EXPECT_LE(worst, 16 * ref::eps);
}

// Huge tangent vectors (detail/kernels/so3.hpp, "Huge θ"; CONVENTIONS §5): θ² overflows from
// θ ≈ 1.34e154, where b·x² used to be 0·Inf = NaN. J_r and J_l are checked against the
// textbook formula evaluated in long double (x86's range reaches 1e4932, so θ² is finite
// there): about an axis entry by entry, relative (sin θ/θ and (1 − cos θ)/θ are far below ε
// and must not be lost); in a general direction to a few ε absolute (the long double sums
// cancel there). At θ = 2^256 ± 1 ulp, the boundary of the huge-θ form, both forms agree.
TEST(So3, JacobiansAtHugeAnglesAreFiniteAndExact) {
  // The formula I ∓ a S + b S² in long double, with S² = ττᵀ − θ² I and θ the double's θ.
  const auto reference = [](const V3d& t, ld theta, int sign) {
    const ld a = (1 - std::cos(theta)) / (theta * theta), b = (theta - std::sin(theta)) / (theta * theta * theta);
    const V3<ld> u = t.cast<ld>();
    Eigen::Matrix<ld, 3, 3> S;
    S << 0, -u[2], u[1], u[2], 0, -u[0], -u[1], u[0], 0;
    const Eigen::Matrix<ld, 3, 3> S2 = u * u.transpose() - theta * theta * Eigen::Matrix<ld, 3, 3>::Identity();
    return Eigen::Matrix<ld, 3, 3>(Eigen::Matrix<ld, 3, 3>::Identity() + sign * a * S + b * S2);
  };
  // About an axis (θ exact): diag 1 and sin θ/θ, off-diagonal ±(1 − cos θ)/θ, each relative.
  for (const double th : {1e154, 1.5e154, 1e200, 1e300, 1e308, std::numeric_limits<double>::max(), 0x1p256,
                          std::nextafter(0x1p256, 0.0), 1e100, 1e76, 1e50}) {
    // Below 2^256 the ordinary form: a few ε absolute (its diagonal is 1 − b x², documented).
    const bool ordinary = th < 0x1p256;
    for (int axis = 0; axis < 3; ++axis) {
      for (const double sgn : {1.0, -1.0}) {
        const V3d t = sgn * th * V3d::Unit(axis);
        const ld theta = th;
        const ld D = std::sin(theta) / theta, A = (1 - std::cos(theta)) / theta;
        for (const int sign : {-1, 1}) {
          const M3d J = sign < 0 ? so3::right_jacobian(t) : so3::left_jacobian(t);
          ASSERT_TRUE(J.allFinite()) << "θ = " << th << "\n" << J;
          for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
              // n = ±e_axis: n nᵀ is 0 off the diagonal, hat(n) is 0 in the axis's row and column.
              const ld want = i == j ? (i == axis ? ld(1) : D) : sign * A * rotkit::hat(V3d(sgn * V3d::Unit(axis)))(i, j);
              const ld got = J(i, j);
              // 1 − (1 − sin θ/θ) loses sin θ/θ entirely in the old form: relative 4ε here.
              // (+ a few subnormal spacings: sin θ/θ at θ near the largest double is subnormal)
              EXPECT_LE(std::fabs(got - want), 4 * ref::eps * std::fabs(want) + (ordinary ? 4 * ref::eps : 0) +
                                                   4 * std::numeric_limits<double>::denorm_min())
                  << "θ = " << th << " axis " << axis << " entry " << i << j << " got " << static_cast<double>(got)
                  << " want " << static_cast<double>(want);
            }
        }
      }
    }
  }
  // General directions: a few ε absolute against the long double formula; at the boundary
  // 2^256 both sides.
  ref::Rng rng(1729);
  double worst = 0;
  for (int k = 0; k < 2000; ++k) {
    const V3d n = rng.unit_vector();
    const double scales[] = {1e154, 1e200, 1e300, 1e308, 0x1p256, std::nextafter(0x1p256, 0.0), 1e76};
    const double th = scales[k % 7];
    const V3d t = th * n;
    const ld theta = ref::Vec3(t.cast<ld>()).norm();
    for (const int sign : {-1, 1}) {
      const M3d J = sign < 0 ? so3::right_jacobian(t) : so3::left_jacobian(t);
      ASSERT_TRUE(J.allFinite()) << t.transpose();
      const Eigen::Matrix<ld, 3, 3> R = reference(t, theta, sign);
      worst = std::max(worst, static_cast<double>((J.cast<ld>() - R).cwiseAbs().maxCoeff()));
    }
  }
  std::printf("J_r, J_l at |τ| in [1e76, 1e308] vs the long double formula: worst entry error %.3g\n", worst);
  EXPECT_LE(worst, 8 * ref::eps);
  // Beyond the largest double (all three components near it): the terms in 1/θ vanish, J = n nᵀ.
  const double big = std::numeric_limits<double>::max();
  const M3d J = so3::right_jacobian(V3d(big, big, -big));
  const V3d n = V3d(1, 1, -1) / std::sqrt(3.0);
  EXPECT_LE((J - n * n.transpose()).cwiseAbs().maxCoeff(), 4 * ref::eps) << J;
  // The Jacobian outputs of Exp and ⊕ go through the same kernel.
  const V3d t(0, 1e200, 0);
  M3d Je, Jp, Jl, JX;
  (void)so3::exp_quaternion(t, &Je);
  (void)so3::plus_right(rotkit::UnitQuaterniond(), t, &JX, &Jp);
  M3d unused;
  (void)so3::plus_left(rotkit::UnitQuaterniond(), t, &unused, &Jl);
  EXPECT_TRUE(Je.allFinite() && Jp.allFinite() && Jl.allFinite() && JX.allFinite());
  EXPECT_EQ(Je, so3::right_jacobian(t));
  EXPECT_EQ(Jp, so3::right_jacobian(t));
  EXPECT_EQ(Jl, so3::right_jacobian(t));  // R(identity)ᵀ J_r
  EXPECT_EQ(Je(1, 1), 1.0);
  EXPECT_LE(std::fabs(Je(0, 0)), 1e-200);
}

TEST(So3, BadInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(so3::right_jacobian(V3d(nan, 0, 0)), rotkit::non_finite_input);
  EXPECT_THROW(so3::exp_matrix(V3d(0, std::numeric_limits<double>::infinity(), 0)), rotkit::non_finite_input);
  EXPECT_THROW(so3::plus_right(rotkit::RotationMatrixd(), V3d(nan, 0, 0)), rotkit::non_finite_input);
  try {
    so3::right_jacobian_inverse(V3d(2 * pi, 0, 0));
    ADD_FAILURE() << "no throw at |τ| = 2π";
  } catch (const rotkit::singular_configuration& e) {
    EXPECT_NE(std::string(e.what()).find("so3::right_jacobian_inverse"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("2π"), std::string::npos);
  }
  EXPECT_THROW(so3::left_jacobian_inverse(V3d(0, 7, 0)), rotkit::singular_configuration);
  EXPECT_NO_THROW(so3::right_jacobian_inverse(V3d(0, 6.2, 0)));
}

}  // namespace
