// The core on ceres::Jet: every public function of include/rotkit/*.hpp that takes real
// arguments is evaluated on jets, and its derivative is compared with central differences of
// the same function in long double (Richardson-extrapolated), its value with the double
// function's — at random points and in the special regimes: tiny angles (the series of the
// exp/log kernels), near and at π, near and at gimbal lock (all 24 Euler sequences).
//
// Every class template is also instantiated explicitly for a jet, so a member that does not
// build for jets fails here rather than in a user's code.
#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <tuple>
#include <vector>
#include <rotkit/rotkit.hpp>

#include "jet_check.hpp"

using J3 = ceres::Jet<double, 3>;
template class rotkit::RotationMatrix<J3>;
template class rotkit::Quaternion<J3>;
template class rotkit::UnitQuaternion<J3>;
template class rotkit::AxisAngle<J3>;
template class rotkit::Rotation2<J3>;
template class rotkit::FrameGraph<J3>;
template struct rotkit::EulerSolution<J3>;

namespace {

using ld = long double;
constexpr double eps = 0x1p-52;
const double pi = 3.14159265358979323846;
template <typename S, int N>
using Vec = Eigen::Matrix<S, N, 1>;

using jet_check::flat;

struct Worst {
  double err = 0;
  std::string where;
} worst, worst_regular;  // regular: step >= 1e-6 and the default bound (differences good to ~1e-12)

/// jet_check::jet_vs_finite_differences with this file's defaults, tracking the worst case.
template <int N, typename F>
double check(const std::string& what, F&& f, const Vec<double, N>& x, double h = 1e-4, double tol = 1e-11,
             double value_tol = 8 * eps) {
  const double err = jet_check::jet_vs_finite_differences<N>(what, f, x, h, tol, value_tol);
  if (err > worst.err) worst = {err, what};
  if (h >= 1e-6 && tol <= 1e-11 && err > worst_regular.err) worst_regular = {err, what};
  return err;
}

template <typename V>
using Sc = typename V::Scalar;

// Rotation vectors for the exp/log regimes: series (< 1e-4), at the switch, generic, near π.
std::vector<Vec<double, 3>> rotation_vectors() {
  const Vec<double, 3> n(0.36, -0.48, 0.8);
  std::vector<Vec<double, 3>> v;
  for (const double a : {1e-9, std::nextafter(1e-4, 0.0), 1e-4, std::nextafter(1e-4, 1.0), 0.7, 2.0,
                         pi - 1e-3, pi - 3e-6, pi - 1e-6})
    v.push_back(a * n);
  v.push_back(Vec<double, 3>(1.1, -0.2, 0.4));
  return v;
}

TEST(CoreJet, RotationMatrix) {
  for (int axis = 0; axis < 3; ++axis)
    for (const double t : {0.0, 0.4, -2.9, pi}) {
      check<1>("R" + std::to_string(axis), [axis](const auto& x) {
        using S = Sc<std::decay_t<decltype(x)>>;
        using RM = rotkit::RotationMatrix<S>;
        return flat((axis == 0 ? RM::Rx(x[0]) : axis == 1 ? RM::Ry(x[0]) : RM::Rz(x[0])).matrix());
      }, Vec<double, 1>(t));
    }
  for (const auto& r : rotation_vectors()) {
    // Maps with the angle |r| have a kink at 0: the step stays below |r|, and the differences'
    // own error (rounding ~1e-19/h, truncation ~(h/|r|)⁴) sets the bound there.
    const double hk = std::min(1e-4, r.norm() / 64), tk = 1e-11 + 1e-17 / hk + 4 * std::pow(hk / r.norm(), 4);
    check<3>("RotationMatrix::from_rotation_vector", [](const auto& x) {
      using S = Sc<std::decay_t<decltype(x)>>;
      return flat(rotkit::RotationMatrix<S>::from_rotation_vector(x).matrix());
    }, r);
    if (r.norm() < pi - 2e-6)  // Log jumps at π: keep the differences on one side
      check<3>("RotationMatrix::to_rotation_vector", [](const auto& x) {
        using S = Sc<std::decay_t<decltype(x)>>;
        return rotkit::RotationMatrix<S>::from_rotation_vector(x).to_rotation_vector();
      }, r, r.norm() > 3 ? 1e-7 : 1e-4);
    check<3>("RotationMatrix angle, inverse, product, apply", [](const auto& x) {
      using S = Sc<std::decay_t<decltype(x)>>;
      using RM = rotkit::RotationMatrix<S>;
      const RM R = RM::from_rotation_vector(x), B = RM::Rx(S(0.3)) * RM::Ry(S(-1.2));
      const Vec<S, 3> p = (R.inverse() * B) * Vec<S, 3>(S(1), S(2), S(-0.5));
      return Vec<S, 5>(R.angle(), R.angle_to(B), p[0], p[1], p[2]);
    }, r, r.norm() > 3 ? 1e-7 : hk, r.norm() > 3 ? 1e-11 : tk);
    {  // closed form: d|r|/dr = r/|r|, also for the series regime
      Vec<J3, 3> rj;
      for (int i = 0; i < 3; ++i) rj[i] = J3(r[i], i);
      const J3 a = rotkit::RotationMatrix<J3>::from_rotation_vector(rj).angle();
      const J3 b = rotkit::UnitQuaternion<J3>::from_rotation_vector(rj).angle();
      EXPECT_LE((a.v - r / r.norm()).norm(), 4 * eps) << r.norm();
      EXPECT_LE((b.v - r / r.norm()).norm(), 4 * eps) << r.norm();
    }
    check<3>("RotationMatrix::from_axis_angle", [](const auto& x) {
      using S = Sc<std::decay_t<decltype(x)>>;
      Vec<S, 3> axis(S(0.36), S(-0.48), S(0.8));
      axis /= axis.norm();  // unit to the precision of S (long double's tolerance is tighter)
      return flat(rotkit::RotationMatrix<S>::from_axis_angle(axis, S(x[0] + x[1] * x[2])).matrix());
    }, r);
  }
  // nearest (polar factor) of a perturbed rotation, and from_columns.
  check<3>("RotationMatrix::nearest", [](const auto& x) {
    using S = Sc<std::decay_t<decltype(x)>>;
    Eigen::Matrix<S, 3, 3> M = rotkit::RotationMatrix<S>::from_rotation_vector(x).matrix();
    M(0, 1) += S(0.01);
    M(2, 2) -= S(0.02);
    return flat(rotkit::RotationMatrix<S>::nearest(M).matrix());
  }, Vec<double, 3>(0.3, -0.5, 0.9), 1e-4, 1e-10);
}

TEST(CoreJet, Quaternions) {
  for (const auto& r : rotation_vectors()) {
    const double h = r.norm() > 3 ? 1e-7 : 1e-4;
    const double hk = std::min(1e-4, r.norm() / 64), tk = 1e-11 + 1e-17 / hk + 4 * std::pow(hk / r.norm(), 4);
    check<3>("UnitQuaternion::from_rotation_vector", [](const auto& x) {
      using S = Sc<std::decay_t<decltype(x)>>;
      return rotkit::UnitQuaternion<S>::from_rotation_vector(x).coeffs_wxyz();
    }, r);
    check<3>("UnitQuaternion::from_rotation_matrix (Shepperd)", [](const auto& x) {
      using S = Sc<std::decay_t<decltype(x)>>;
      return rotkit::UnitQuaternion<S>::from_rotation_matrix(rotkit::RotationMatrix<S>::from_rotation_vector(x))
          .coeffs_wxyz();
    }, r, h);
    if (r.norm() < pi - 2e-6)
      check<3>("UnitQuaternion::to_rotation_vector", [](const auto& x) {
        using S = Sc<std::decay_t<decltype(x)>>;
        return rotkit::UnitQuaternion<S>::from_rotation_vector(x).to_rotation_vector();
      }, r, h);
    check<3>("UnitQuaternion to_rotation_matrix, rotate, angle, product", [](const auto& x) {
      using S = Sc<std::decay_t<decltype(x)>>;
      using UQ = rotkit::UnitQuaternion<S>;
      const UQ q = UQ::from_rotation_vector(x), b = UQ::Rz(S(0.7)) * UQ::Rx(S(-0.2));
      const Vec<S, 3> p = (q * b.inverse()).rotate(Vec<S, 3>(S(1), S(2), S(-0.5)));
      Vec<S, 14> out;
      out << flat(q.to_rotation_matrix().matrix()), p, q.angle(), q.angle_to(b);
      return out;
    }, r, std::min(h, hk), r.norm() > 3 ? 1e-11 : tk);
    check<3>("AxisAngle", [](const auto& x) {
      using S = Sc<std::decay_t<decltype(x)>>;
      const auto R = rotkit::RotationMatrix<S>::from_rotation_vector(x);
      const auto a = rotkit::AxisAngle<S>::from_rotation_matrix(R);
      const auto b = rotkit::AxisAngle<S>::from_quaternion(rotkit::UnitQuaternion<S>::from_rotation_matrix(R));
      Vec<S, 15> out;
      out << a.to_rotation_vector(), b.axis() * b.angle(), flat(a.to_rotation_matrix().matrix());
      return out;
    }, Vec<double, 3>(r * (r.norm() < pi - 2e-6 ? 1.0 : 0.99)), h);
  }
  // slerp and pow: the derivative in t and in the end point.
  check<3>("UnitQuaternion::slerp / pow", [](const auto& x) {
    using S = Sc<std::decay_t<decltype(x)>>;
    using UQ = rotkit::UnitQuaternion<S>;
    const UQ q0 = UQ::Rx(S(0.3)), q1 = UQ::from_rotation_vector(Vec<S, 3>(x[0], x[1], S(0.5)));
    Vec<S, 8> out;
    out << UQ::slerp(q0, q1, x[2]).coeffs_wxyz(), q1.pow(x[2]).coeffs_wxyz();
    return out;
  }, Vec<double, 3>(0.4, -1.1, 0.35));
  check<3>("UnitQuaternion::slerp, nearly equal ends", [](const auto& x) {
    using S = Sc<std::decay_t<decltype(x)>>;
    using UQ = rotkit::UnitQuaternion<S>;
    const UQ q0 = UQ::Rx(S(0.3)), q1 = UQ::Rx(S(0.3)) * UQ::from_rotation_vector(Vec<S, 3>(x[0], x[1], S(1e-9)));
    return UQ::slerp(q0, q1, x[2]).coeffs_wxyz();
  }, Vec<double, 3>(1e-9, -2e-9, 0.35), 1e-6);  // smooth through 0: the step may exceed |x|
  // General quaternion algebra: exp, log, pow, inverse, norm, normalization.
  check<3>("Quaternion exp/log/pow/inverse/norm", [](const auto& x) {
    using S = Sc<std::decay_t<decltype(x)>>;
    using Q = rotkit::Quaternion<S>;
    const Q g = Q::from_wxyz(S(0.5), x[0], x[1], x[2]);
    Vec<S, 21> out;
    out << g.exp().coeffs_wxyz(), g.log().coeffs_wxyz(), g.pow(S(1.7)).coeffs_wxyz(), g.inverse().coeffs_wxyz(),
        rotkit::UnitQuaternion<S>::normalized(g).coeffs_wxyz(), g.norm();
    return out;
  }, Vec<double, 3>(0.2, -0.9, 0.4));
  check<3>("Quaternion exp/log, tiny vector part", [](const auto& x) {
    using S = Sc<std::decay_t<decltype(x)>>;
    using Q = rotkit::Quaternion<S>;
    const Q g = Q::from_wxyz(S(0.5), x[0], x[1], x[2]);
    Vec<S, 8> out;
    out << g.exp().coeffs_wxyz(), g.log().coeffs_wxyz();
    return out;
  }, Vec<double, 3>(1e-7, -2e-7, 3e-8), 1e-5);
}

std::vector<std::string> all_sequences() {
  std::vector<std::string> out;
  for (const char* s : {"xyz", "yzx", "zxy", "xzy", "zyx", "yxz", "zxz", "xyx", "yzy", "zyz", "xzx", "yxy"}) {
    out.emplace_back(s);
    std::string u(s);
    for (auto& c : u) c = static_cast<char>(c - 'a' + 'A');
    out.push_back(u);
  }
  return out;
}

TEST(CoreJet, EulerAllSequences) {
  for (const std::string& name : all_sequences()) {
    const rotkit::EulerSequence seq(name);
    const bool proper = name[0] == name[2] || name[0] == name[2] + ('a' - 'A') || name[0] + ('a' - 'A') == name[2];
    const double lock = proper ? 0.0 : pi / 2;
    // Generic, near the lock (1e-5 away) and at the lock.
    const Vec<double, 3> generic(0.4, proper ? 1.1 : -0.6, -2.2), near(0.4, lock - 1e-5, -2.2), at(0.4, lock, -2.2);
    for (const auto& a : {generic, near, at}) {  // the composition is smooth through the lock
      check<3>("euler_to_rotation_matrix/quaternion " + name, [&](const auto& x) {
        using S = Sc<std::decay_t<decltype(x)>>;
        Vec<S, 13> out;
        out << flat(rotkit::euler_to_rotation_matrix(seq, x).matrix()), rotkit::euler_to_quaternion(seq, x).coeffs_wxyz();
        return out;
      }, a);
      check<3>("euler rate maps " + name, [&](const auto& x) {
        using S = Sc<std::decay_t<decltype(x)>>;
        const Vec<S, 3> rates(S(0.3), S(-0.2), S(0.5)), acc(S(-1), S(0.1), S(0.4));
        Vec<S, 30> out;
        out << flat(rotkit::euler_rate_matrix_body(seq, x)), flat(rotkit::euler_rate_matrix_fixed(seq, x)),
            rotkit::angular_velocity_from_euler_rates_body(seq, x, rates),
            rotkit::angular_velocity_from_euler_rates_fixed(seq, x, rates),
            rotkit::angular_acceleration_from_euler_body(seq, x, rates, acc),
            rotkit::angular_acceleration_from_euler_fixed(seq, x, rates, acc);
        return out;
      }, a);
    }
    // Extraction. Off the lock, Θ -> R -> Θ is the identity; 1e-3 from the lock its values
    // are ill-conditioned (~eps/1e-3), so the step is 1e-6. At 1e-6 from the lock, the angles
    // of R(Θ) Exp(δ) have derivatives ~1e6 in δ (step 1e-9, below the distance).
    const Vec<double, 3> near3(0.4, lock - 1e-3, -2.2);
    for (const auto& [a, h, vt] : {std::tuple{generic, 1e-4, 8 * eps}, std::tuple{near3, 1e-6, 8e3 * eps}}) {
      check<3>("euler_from_rotation_matrix/quaternion " + name, [&](const auto& x) {
        using S = Sc<std::decay_t<decltype(x)>>;
        const auto R = rotkit::euler_to_rotation_matrix(seq, x);
        const auto q = rotkit::euler_to_quaternion(seq, x);
        Vec<S, 6> out;
        out << rotkit::euler_from_rotation_matrix(R, seq).angles, rotkit::euler_from_quaternion(q, seq).angles;
        return out;
      }, a, h, 1e-9, vt);
      check<3>("euler_rates_from_angular_velocity " + name, [&](const auto& x) {
        using S = Sc<std::decay_t<decltype(x)>>;
        const Vec<S, 3> w(S(0.3), S(-0.2), S(0.5)), alpha(S(-1), S(0.1), S(0.4));
        Vec<S, 12> out;
        out << rotkit::euler_rates_from_angular_velocity_body(seq, x, w),
            rotkit::euler_rates_from_angular_velocity_fixed(seq, x, w),
            rotkit::euler_accelerations_from_angular_acceleration_body(seq, x, w, alpha),
            rotkit::euler_accelerations_from_angular_acceleration_fixed(seq, x, w, alpha);
        return out;
      }, a, h, 1e-9, vt);
    }
    const Vec<double, 3> near6(0.4, lock - 1e-6, -2.2);
    check<3>("euler angles of R(Θ) Exp(δ), 1e-6 from the lock " + name, [&](const auto& d) {
      using S = Sc<std::decay_t<decltype(d)>>;
      const auto R = rotkit::euler_to_rotation_matrix(seq, Vec<S, 3>(near6.cast<S>())) *
                     rotkit::RotationMatrix<S>::from_rotation_vector(d);
      const auto q = rotkit::UnitQuaternion<S>::from_rotation_matrix(R);
      Vec<S, 6> out;
      out << rotkit::euler_from_rotation_matrix(R, seq).angles, rotkit::euler_from_quaternion(q, seq).angles;
      return out;
    }, Vec<double, 3>::Zero().eval(), 1e-9, 1e-8, 8e6 * eps);
    // At the lock the middle angle of the extraction has a kink (β = lock − |distance|): no
    // derivative in β exists and the jet gives 0 there (sqrt at 0, lane.hpp). Along the lock
    // (α, γ) the extraction is smooth: the rotation rebuilt from the extracted angles has the
    // derivative of the rotation itself, and the extracted outer angle moves with α ± γ.
    {
      ceres::Jet<double, 2> aj[3] = {ceres::Jet<double, 2>(at[0], 0), ceres::Jet<double, 2>(at[1]),
                                     ceres::Jet<double, 2>(at[2], 1)};
      const Vec<ceres::Jet<double, 2>, 3> x(aj[0], aj[1], aj[2]);
      const auto R = rotkit::euler_to_rotation_matrix(seq, x);
      for (int path = 0; path < 2; ++path) {
        const auto s = path == 0 ? rotkit::euler_from_rotation_matrix(R, seq)
                                 : rotkit::euler_from_quaternion(rotkit::euler_to_quaternion(seq, x), seq);
        EXPECT_TRUE(s.gimbal_lock) << name;
        const auto R2 = rotkit::euler_to_rotation_matrix(seq, s.angles);
        for (int e = 0; e < 9; ++e) {
          EXPECT_NEAR(R2.matrix()(e).a, R.matrix()(e).a, 8 * eps) << name;
          for (int k = 0; k < 2; ++k) EXPECT_NEAR(R2.matrix()(e).v[k], R.matrix()(e).v[k], 8 * eps) << name << " path " << path;
        }
      }
    }
  }
  // Roll–pitch–yaw, near the lock.
  check<3>("rpy / to_rpy", [](const auto& x) {
    using S = Sc<std::decay_t<decltype(x)>>;
    const auto R = rotkit::rpy(x[0], x[1], x[2]);
    const auto a = rotkit::to_rpy(R);
    Vec<S, 12> out;
    out << flat(R.matrix()), a.roll, a.pitch, a.yaw;
    return out;
  }, Vec<double, 3>(0.3, pi / 2 - 1e-3, -1.2), 1e-6, 1e-9, 8e3 * eps);
}

TEST(CoreJet, AnglesKinematicsRotation2) {
  check<3>("deg_to_rad, rad_to_deg, wrap_to_pi, rotation vector degrees", [](const auto& x) {
    using S = Sc<std::decay_t<decltype(x)>>;
    Vec<S, 9> out;
    out << rotkit::deg_to_rad(x[0]), rotkit::rad_to_deg(x[1]), rotkit::wrap_to_pi(S(x[2] * S(7))),
        rotkit::rotation_vector_deg_to_rad(Vec<S, 3>(S(x[0] * S(100)), x[1], x[2])),
        rotkit::rotation_vector_rad_to_deg(Vec<S, 3>(x[0], x[1], x[2]));
    return out;
  }, Vec<double, 3>(0.4, -1.3, 2.2));
  check<3>("hat, vee, Rdot <-> w, qdot <-> w", [](const auto& x) {
    using S = Sc<std::decay_t<decltype(x)>>;
    const auto R = rotkit::RotationMatrix<S>::from_rotation_vector(Vec<S, 3>(S(0.3), S(-0.4), S(1.0)));
    const auto q = rotkit::UnitQuaternion<S>::from_rotation_matrix(R);
    const Eigen::Matrix<S, 3, 3> Rd = rotkit::rotation_derivative_body(R, x);
    const auto qd = rotkit::quaternion_derivative_fixed(q, x);
    Vec<S, 22> out;
    out << flat(rotkit::hat(x)), rotkit::vee(rotkit::hat(x)), rotkit::angular_velocity_body(R, Rd),
        rotkit::angular_velocity_fixed(q, qd), qd.coeffs_wxyz();
    return out;
  }, Vec<double, 3>(0.7, 0.1, -0.5));
  check<3>("exp_step, rkmk4_step, integrate", [](const auto& x) {
    using S = Sc<std::decay_t<decltype(x)>>;
    const auto R0 = rotkit::RotationMatrix<S>::Rz(S(0.2));
    const auto w = [&x](const S& t) { return Vec<S, 3>(x[0] * t, x[1], x[2] + t); };
    const auto R1 = rotkit::exp_step_body(R0, x, S(0.1));
    const auto q1 = rotkit::rkmk4_step_fixed(rotkit::UnitQuaternion<S>::from_rotation_matrix(R0), w, S(0), S(0.1));
    const auto R2 = rotkit::integrate_body(R0, w, S(0), S(1), 8);
    Vec<S, 22> out;
    out << flat(R1.matrix()), q1.coeffs_wxyz(), flat(R2.matrix());
    return out;
  }, Vec<double, 3>(0.7, 0.1, -0.5));
  check<3>("convert euler-ZYX -> quat-wxyz, rotvec, matrix", [](const auto& x) {
    using S = Sc<std::decay_t<decltype(x)>>;
    const std::vector<S> in{x[0], x[1], x[2]};
    const auto e = rotkit::Representation::from_name("euler-ZYX");
    const auto q = rotkit::convert(e, in, rotkit::Representation::from_name("quat-wxyz"));
    const auto r = rotkit::convert(e, in, rotkit::Representation::from_name("rotvec"));
    Vec<S, 7> out;
    out << q.values[0], q.values[1], q.values[2], q.values[3], r.values[0], r.values[1], r.values[2];
    return out;
  }, Vec<double, 3>(0.7, 0.1, -0.5));
  check<1>("Rotation2", [](const auto& x) {
    using S = Sc<std::decay_t<decltype(x)>>;
    const rotkit::Rotation2<S> r(x[0]);
    return Vec<S, 5>(r.matrix()(0, 0), r.matrix()(1, 0), r.angle(), (r * r).angle(), r.inverse().angle());
  }, Vec<double, 1>(2.5));
}

// The worst disagreement over whichever tests ran, printed once at the end.
class PrintWorst : public ::testing::Environment {
 public:
  void TearDown() override {
    std::printf("[ core ] worst |J_jet - J_fd| / max(1, |J|): %.3g (%s); with steps >= 1e-6 at the default bound: %.3g (%s)\n", worst.err,
                worst.where.c_str(), worst_regular.err, worst_regular.where.c_str());
  }
};
const auto* const print_worst = ::testing::AddGlobalTestEnvironment(new PrintWorst);

}  // namespace
