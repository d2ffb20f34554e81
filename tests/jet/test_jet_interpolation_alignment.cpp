// The interpolation, alignment and parameterization headers on ceres::Jet: interpolation.hpp
// (slerp, nlerp, principal_power, squad), spline.hpp (RotationSpline), alignment.hpp
// (align_vectors, triad, shortest_rotation), rodrigues.hpp (MRP, Gibbs) and davenport.hpp
// evaluated with jets: values against the double functions, derivatives against central
// differences of the same functions in long double (Richardson), at generic points and at one
// branch point each (equal inputs, the MRP shadow switch at |p| = 1, shortest_rotation's switch
// at û·v̂ = 0, the Davenport lock).
// random.hpp is a sampler: double only, not tested here. mean.hpp (chordal_mean, karcher_mean):
// test_jet_mean.cpp.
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
constexpr double eps = 0x1p-52;
const double pi = 3.14159265358979323846;
template <typename S, int N>
using Vec = Eigen::Matrix<S, N, 1>;
template <typename V>
using Sc = typename V::Scalar;
template <typename S>
using UQ = rotkit::UnitQuaternion<S>;

using jet_check::flat;

struct Worst {
  double err = 0;
  std::string where;
} worst;

/// jet_check::jet_vs_finite_differences with this file's defaults, tracking the worst case.
template <int N, typename F>
double check(const std::string& what, F&& f, const Vec<double, N>& x, double h = 1e-4, double tol = 1e-10,
             double value_tol = 16 * eps) {
  const double err = jet_check::jet_vs_finite_differences<N>(what, f, x, h, tol, value_tol);
  if (err > worst.err) worst = {err, what};
  return err;
}

template <typename S, int N>
UQ<S> quat(const Vec<S, N>& x, int at) {
  return UQ<S>::from_rotation_vector(Vec<S, 3>(x.template segment<3>(at)));
}

// slerp (scalar and vector of ts), nlerp (both): x = (r0, r1, t). Generic, then q1 1e-9 from q0
// (the small-angle branch of the kernels), then q1 on the other hemisphere (sign flip).
TEST(InterpolationAlignmentJet, SlerpNlerp) {
  const Vec<double, 3> r0(0.3, -0.8, 0.5);
  const Vec<double, 3> n(0.36, -0.48, 0.8);
  const Vec<double, 3> r1s[] = {Vec<double, 3>(-1.1, 0.4, 0.9), r0 + 1e-9 * n, Vec<double, 3>(0.6 * n * (2 * pi - 0.5))};
  for (const auto& r1 : r1s)
    for (const double t : {0.0, 0.3, 0.9, 1.7}) {
      Vec<double, 7> x;
      x << r0, r1, t;
      const bool close = (r1 - r0).norm() < 1e-6;
      check<7>("slerp/nlerp", [](const auto& x) {
        using S = Sc<std::decay_t<decltype(x)>>;
        const UQ<S> q0 = quat(x, 0), q1 = quat(x, 3);
        const std::vector<S> ts = {x[6], S(0.5) * x[6], S(1) - x[6]};
        const auto sv = rotkit::slerp(q0, q1, ts);
        const auto nv = rotkit::nlerp(q0, q1, ts);
        Vec<S, 32> out;
        out << rotkit::slerp(q0, q1, x[6]).coeffs_wxyz(), rotkit::nlerp(q0, q1, x[6]).coeffs_wxyz(),
            sv[0].coeffs_wxyz(), sv[1].coeffs_wxyz(), sv[2].coeffs_wxyz(), nv[0].coeffs_wxyz(),
            nv[1].coeffs_wxyz(), nv[2].coeffs_wxyz();
        return out;
      }, x, close ? 1e-10 : 1e-4, close ? 1e-5 : 1e-10);
    }
  // Exactly equal inputs (the same values, independent derivatives): slerp(q, q, t) = q for all
  // t, and d/dq1 slerp = t · d/dq0 of the identity map at t: compare with differences.
  for (const double t : {0.25, 0.8}) {
    Vec<double, 7> x;
    x << r0, r0, t;
    check<7>("slerp/nlerp equal inputs", [](const auto& x) {
      using S = Sc<std::decay_t<decltype(x)>>;
      const UQ<S> q0 = quat(x, 0), q1 = quat(x, 3);
      Vec<S, 8> out;
      out << rotkit::slerp(q0, q1, x[6]).coeffs_wxyz(), rotkit::nlerp(q0, q1, x[6]).coeffs_wxyz();
      return out;
    }, x, 1e-6, 1e-8);
  }
}

// principal_power(q, t) = Exp(t Log q): generic, tiny angle, near π.
TEST(InterpolationAlignmentJet, PrincipalPower) {
  const Vec<double, 3> n(0.36, -0.48, 0.8);
  for (const double a : {1e-9, 0.7, 2.5, pi - 1e-3})
    for (const double t : {0.3, -1.4, 2.2}) {
      Vec<double, 4> x;
      x << a * n, t;
      check<4>("principal_power", [](const auto& x) {
        using S = Sc<std::decay_t<decltype(x)>>;
        return Vec<S, 4>(rotkit::principal_power(quat(x, 0), x[3]).coeffs_wxyz());
      }, x, a > 3 ? 1e-6 : 1e-4, a > 3 ? 1e-8 : 1e-10);  // differences cross 0: Exp(t Log q) is smooth there
    }
}

// squad with its control points: x = (r0, r1, r2, r3, u).
TEST(InterpolationAlignmentJet, Squad) {
  for (const double u : {0.02, 0.35, 0.97}) {  // differences stay in [0, 1]
    Vec<double, 13> x;
    x << 0.1, 0.2, -0.3, 0.6, -0.2, 0.4, 1.0, 0.5, 0.1, 1.2, 1.1, -0.6, u;
    check<13>("squad/squad_control_point", [](const auto& x) {
      using S = Sc<std::decay_t<decltype(x)>>;
      const UQ<S> q0 = quat(x, 0), q1 = quat(x, 3), q2 = quat(x, 6), q3 = quat(x, 9);
      const UQ<S> s1 = rotkit::squad_control_point(q0, q1, q2), s2 = rotkit::squad_control_point(q1, q2, q3);
      Vec<S, 12> out;
      out << s1.coeffs_wxyz(), s2.coeffs_wxyz(), rotkit::squad(q1, q2, s1, s2, x[12]).coeffs_wxyz();
      return out;
    }, x);
  }
}

// RotationSpline through 3 keys (fixed times), the keys' rotation vectors and the time t the
// variables: rotation, angular velocity and acceleration; t on a key and inside segments.
TEST(InterpolationAlignmentJet, RotationSpline) {
  for (const double t : {0.3, 1.0, 1.9}) {
    Vec<double, 10> x;
    x << 0.1, 0.2, -0.3, 0.6, -0.2, 0.4, 1.0, 0.5, 0.1, t;
    check<10>("RotationSpline", [](const auto& x) {
      using S = Sc<std::decay_t<decltype(x)>>;
      const rotkit::RotationSpline<S> sp({S(0), S(0.8), S(2.5)}, {quat(x, 0), quat(x, 3), quat(x, 6)});
      Vec<S, 10> out;
      out << sp.rotation(x[9]).coeffs_wxyz(), sp.angular_velocity(x[9]), sp.angular_acceleration(x[9]);
      return out;
    }, x, 1e-4, 1e-8, 64 * eps);
  }
}

// align_vectors (3 pairs: all of a and the first b vary), triad, shortest_rotation.
TEST(InterpolationAlignmentJet, Alignment) {
  Vec<double, 12> x;
  x << 1.0, 0.1, -0.2, 0.2, 0.9, 0.3, -0.1, 0.4, 1.2, 0.8, 0.3, -0.1;
  check<12>("align_vectors/triad", [](const auto& x) {
    using S = Sc<std::decay_t<decltype(x)>>;
    using V = Vec<S, 3>;
    const V a0 = x.template segment<3>(0), a1 = x.template segment<3>(3), a2 = x.template segment<3>(6);
    const V b0 = x.template segment<3>(9), b1(S(0.1), S(1.0), S(0.2)), b2(S(0.2), S(0.1), S(1.1));
    const auto al = rotkit::align_vectors<S>({a0, a1, a2}, {b0, b1, b2}, {S(1), S(2), S(0.5)});
    const auto tr = rotkit::triad<S>({a0, a1}, {b0, b1});
    Vec<S, 19> out;
    out << flat(al.R_AB.matrix()), al.rssd, flat(tr.matrix());
    return out;
  }, x, 1e-4, 1e-9, 64 * eps);
  // shortest_rotation: generic, û·v̂ = 0 (the switch between the two formulas, smooth there),
  // nearly opposite (1e-3 off), and a near-perfect fit in align_vectors is covered above.
  const Vec<double, 6> xs[] = {(Vec<double, 6>() << 1.0, 0.2, -0.3, 0.4, 1.1, 0.5).finished(),
                               (Vec<double, 6>() << 1.0, 0.0, 0.0, 0.0, 2.0, 0.0).finished(),
                               (Vec<double, 6>() << 0.0, 0.0, 1.0, 1e-3, 0.0, -1.0).finished()};
  for (const auto& x6 : xs)
    check<6>("shortest_rotation", [](const auto& x) {
      using S = Sc<std::decay_t<decltype(x)>>;
      return Vec<S, 4>(rotkit::shortest_rotation<S>(x.template head<3>(), x.template tail<3>()).coeffs_wxyz());
    }, x6, x6[5] < 0 ? 1e-6 : 1e-4, 1e-9);
}

// MRP and Gibbs vectors both ways. The MRP extraction switches to the shadow at |p| = 1
// (angle π): checked just below π (step below the distance); mrp_to_* is smooth through
// |p| = 1 (checked at |p| = 1 exactly, differences crossing it).
TEST(InterpolationAlignmentJet, RodriguesMrpGibbs) {
  const Vec<double, 3> n(0.36, -0.48, 0.8);
  for (const double a : {1e-9, 0.7, 2.0, pi - 1e-5}) {
    const bool nearpi = a > 3;
    check<3>("mrp/gibbs from quaternion/matrix", [](const auto& x) {
      using S = Sc<std::decay_t<decltype(x)>>;
      const UQ<S> q = UQ<S>::from_rotation_vector(x);
      const auto R = rotkit::RotationMatrix<S>::from_rotation_vector(x);
      Vec<S, 6> out;
      out << rotkit::mrp_from_quaternion(q), rotkit::mrp_from_rotation_matrix(R);
      return out;
    }, Vec<double, 3>(a * n), nearpi ? 1e-8 : 1e-4, nearpi ? 1e-6 : 1e-10, nearpi ? 1e4 * eps : 16 * eps);
    if (!nearpi)
      check<3>("gibbs from quaternion/matrix", [](const auto& x) {
        using S = Sc<std::decay_t<decltype(x)>>;
        Vec<S, 6> out;
        out << rotkit::gibbs_from_quaternion(UQ<S>::from_rotation_vector(x)),
            rotkit::gibbs_from_rotation_matrix(rotkit::RotationMatrix<S>::from_rotation_vector(x));
        return out;
      }, Vec<double, 3>(a * n));
  }
  for (const double s : {1e-9, 0.4, 1.0, 2.5}) {
    // At |p| = 1 the canonical quaternion has w = 0 and changes sign across it: compare its
    // rotation matrix there (smooth), its coefficients elsewhere.
    check<3>("mrp/gibbs to quaternion/matrix, mrp_shadow", [&](const auto& p) {
      using S = Sc<std::decay_t<decltype(p)>>;
      const auto q = rotkit::mrp_to_quaternion(p);
      const S keep(s == 1.0 ? 0 : 1);
      Vec<S, 38> out;
      out << keep * q.coeffs_wxyz(), flat(q.to_rotation_matrix().matrix()), flat(rotkit::mrp_to_rotation_matrix(p).matrix()),
          rotkit::gibbs_to_quaternion(p).coeffs_wxyz(), flat(rotkit::gibbs_to_rotation_matrix(p).matrix()),
          rotkit::mrp_shadow(p);
      return out;
    }, Vec<double, 3>(s * n), s < 1e-6 ? 1e-10 : 1e-4, s < 1e-6 ? 1e-4 : 1e-10);
  }
}

// Davenport angles on non-coordinate axes (λ generic) and on coordinate axes (the Euler path):
// composition everywhere, extraction off the lock and 1e-3 from it, and at the lock the
// rotation rebuilt from the extracted angles carries the derivative of the rotation.
TEST(InterpolationAlignmentJet, Davenport) {
  const double c = std::cos(0.7), s = std::sin(0.7);
  const Vec<double, 3> n1(c, 0, s), n2(0, 1, 0), n3(1, 0, 0);
  for (const bool intrinsic : {true, false}) {
    const rotkit::DavenportAxes<double> axd(n1, n2, n3, intrinsic);
    const double lambda = axd.lambda();
    const auto fn = [&](const auto& x) {
      using S = Sc<std::decay_t<decltype(x)>>;
      using std::cos;
      using std::sin;
      const Vec<S, 3> m1(cos(S(0.7)), S(0), sin(S(0.7)));  // unit in S (long double too)
      const rotkit::DavenportAxes<S> ax(m1, n2.cast<S>(), n3.cast<S>(), intrinsic);
      const auto q = rotkit::davenport_to_quaternion(ax, x);
      const auto R = rotkit::davenport_to_rotation_matrix(ax, x);
      Vec<S, 19> out;
      out << q.coeffs_wxyz(), flat(R.matrix()), rotkit::davenport_from_quaternion(q, ax).angles,
          rotkit::davenport_from_rotation_matrix(R, ax).angles;
      return out;
    };
    // The middle angle is canonical in β − λ ∈ [0, π] here (λ = ±0.7): keep β − λ inside it.
    check<3>("davenport generic", fn, Vec<double, 3>(0.4, lambda + 1.1, -2.2), 1e-4, 1e-9, 64 * eps);
    check<3>("davenport 1e-3 from the lock", fn, Vec<double, 3>(0.4, lambda + 1e-3, -2.2), 1e-6, 1e-7, 1e4 * eps);
    // At the lock (β = λ).
    using J2 = ceres::Jet<double, 2>;
    const Vec<J2, 3> x(J2(0.4, 0), J2(lambda), J2(-2.2, 1));
    const rotkit::DavenportAxes<J2> ax(n1.cast<J2>(), n2.cast<J2>(), n3.cast<J2>(), intrinsic);
    const auto R = rotkit::davenport_to_rotation_matrix(ax, x);
    const auto sol = rotkit::davenport_from_rotation_matrix(R, ax);
    EXPECT_TRUE(sol.gimbal_lock);
    const auto R2 = rotkit::davenport_to_rotation_matrix(ax, sol.angles);
    for (int e = 0; e < 9; ++e) {
      EXPECT_NEAR(R2.matrix()(e).a, R.matrix()(e).a, 64 * eps);
      for (int k = 0; k < 2; ++k) EXPECT_NEAR(R2.matrix()(e).v[k], R.matrix()(e).v[k], 64 * eps) << "lock, d" << k;
    }
  }
  // Coordinate axes (XYZ): the Euler extraction path of davenport_from_*.
  const rotkit::EulerSequence seq("XYZ");
  check<3>("davenport coordinate axes", [&](const auto& x) {
    using S = Sc<std::decay_t<decltype(x)>>;
    const auto ax = rotkit::DavenportAxes<S>::from_euler(seq);
    const auto q = rotkit::davenport_to_quaternion(ax, x);
    Vec<S, 7> out;
    out << q.coeffs_wxyz(), rotkit::davenport_from_quaternion(q, ax).angles;
    return out;
  }, Vec<double, 3>(0.4, -0.6, -2.2));
}

class PrintWorst : public ::testing::Environment {
 public:
  void TearDown() override {
    std::printf("[ interpolation/alignment ] worst |J_jet - J_fd| / max(1, |J|): %.3g (%s)\n",
                worst.err, worst.where.c_str());
  }
};
const auto* const print_worst = ::testing::AddGlobalTestEnvironment(new PrintWorst);

}  // namespace
