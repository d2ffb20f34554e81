// batch.hpp's SO(3) element operations (batch::so3_*) against so3.hpp element by element, bit
// for bit: outputs and the optional Jacobians (null = not computed, and the output unchanged by
// asking for them), refused elements (status, NaN in every output, Report), the broadcast
// element axis, threads.
// Conventions: CONVENTIONS.md §4 (Hamilton quaternions, storage order), §5 (rotation vectors,
// Exp/Log, the right and left Jacobians, ⊕/⊖ frames), §6 (bad input per element).
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "batch_elements_util.hpp"

namespace {

using namespace batch_elements;
namespace so3 = rotkit::so3;
using Q = rotkit::UnitQuaternion<double>;
using J = so3::Jacobian<double>;
using batch::QuatOrder;

/// Tangents: random, plus zero, tiny, near and beyond 2π, huge (beyond the length limit), NaN/Inf.
std::vector<double> tangents(std::size_t n, unsigned seed) {
  std::vector<double> t = uniform(3 * n, -7, 7, seed);
  const double rows[][3] = {{0, 0, 0}, {1e-300, 0, 0}, {2 * M_PI, 0, 0}, {0, 2 * M_PI - 1e-9, 0},
                            {1e300, 1e300, 0}, {qnan, 0, 0}, {0, inf, 0}, {0, 0, 4 * M_PI}};
  for (std::size_t r = 0; r < 8; ++r)
    for (int c = 0; c < 3; ++c) t[3 * (3 * r + 1) + c] = rows[r][c];
  return t;
}

/// Quaternions: random unit ones, plus zero, non-unit, NaN/Inf, near ±1 and at a half turn.
std::vector<double> quaternions(std::size_t n, unsigned seed) {
  std::vector<double> q = unit_quaternions(n, seed);
  const double rows[][4] = {{0, 0, 0, 0}, {1.1, 0, 0, 0}, {qnan, 0, 0, 1}, {1, 0, 0, 0}, {0, 0, 1, 0}, {0, inf, 0, 0}};
  for (std::size_t r = 0; r < 6; ++r)
    for (int c = 0; c < 4; ++c) q[4 * (4 * r + 2) + c] = rows[r][c];
  return q;
}

/// The status of a scalar so3.hpp call that threw (batch.hpp's mapping).
template <typename F>
Status scalar_call(F f) {
  try {
    f();
  } catch (const rotkit::non_finite_input&) {
    return Status::non_finite;
  } catch (const rotkit::singular_configuration&) {
    return Status::singular;
  } catch (const rotkit::invalid_input&) {
    return Status::overflow;
  }
  return Status::ok;
}

bool finite(const double* p, int k) {
  for (int c = 0; c < k; ++c)
    if (!std::isfinite(p[c])) return false;
  return true;
}

/// The tangent operations: output width 9 (a Jacobian) unless exp (a quaternion of width 4).
struct TangentOp {
  const char* name;
  std::function<batch::Report(const double*, double*, double*, std::size_t, const batch::Options&)> run;
  std::function<void(const Eigen::Vector3d&, double*, J*)> scalar;
  std::size_t width;
  bool jacobian;
};

TEST(ElementBatchLie, TangentOperationsAreSo3hppsAnswersBitForBit) {
  const QuatOrder order = QuatOrder::xyzw;
  const std::vector<TangentOp> ops = {
      {"exp", [&](const double* t, double* o, double* Jp, std::size_t n, const batch::Options& opt) {
         return batch::so3_exp(t, o, order, Jp, n, opt); },
       [&](const Eigen::Vector3d& t, double* o, J* Jp) { put(o, order, so3::exp_quaternion(t, Jp)); }, 4, true},
      {"right_jacobian", [](const double* t, double* o, double*, std::size_t n, const batch::Options& opt) {
         return batch::so3_right_jacobian(t, o, n, opt); },
       [](const Eigen::Vector3d& t, double* o, J*) { put(o, Eigen::Matrix3d(so3::right_jacobian(t))); }, 9, false},
      {"left_jacobian", [](const double* t, double* o, double*, std::size_t n, const batch::Options& opt) {
         return batch::so3_left_jacobian(t, o, n, opt); },
       [](const Eigen::Vector3d& t, double* o, J*) { put(o, Eigen::Matrix3d(so3::left_jacobian(t))); }, 9, false},
      {"right_jacobian_inverse", [](const double* t, double* o, double*, std::size_t n, const batch::Options& opt) {
         return batch::so3_right_jacobian_inverse(t, o, n, opt); },
       [](const Eigen::Vector3d& t, double* o, J*) { put(o, Eigen::Matrix3d(so3::right_jacobian_inverse(t))); }, 9,
       false},
      {"left_jacobian_inverse", [](const double* t, double* o, double*, std::size_t n, const batch::Options& opt) {
         return batch::so3_left_jacobian_inverse(t, o, n, opt); },
       [](const Eigen::Vector3d& t, double* o, J*) { put(o, Eigen::Matrix3d(so3::left_jacobian_inverse(t))); }, 9,
       false},
  };
  const std::size_t n = 40;
  const std::vector<double> tau = tangents(n, 3);
  for (const TangentOp& op : ops) {
    SCOPED_TRACE(op.name);
    std::vector<double> out(op.width * n), Jo(9 * n), want(op.width * n), Jw(9 * n), plain(op.width * n);
    std::vector<std::uint8_t> status(n), s2(n);
    std::vector<Status> expected(n);
    batch::Options o;
    o.status = status.data();
    const batch::Report r = op.run(tau.data(), out.data(), op.jacobian ? Jo.data() : nullptr, n, o);
    o.status = s2.data();
    (void)op.run(tau.data(), plain.data(), nullptr, n, o);
    for (std::size_t i = 0; i < n; ++i) {
      const double* t = &tau[3 * i];
      expected[i] = finite(t, 3) ? scalar_call([&] {
        J Jm = J::Zero();
        op.scalar(vec(t), &want[op.width * i], op.jacobian ? &Jm : nullptr);
        if (op.jacobian) put(&Jw[9 * i], Eigen::Matrix3d(Jm));
      })
                                 : Status::non_finite;
      expect_element(i, expected[i], status[i], &out[op.width * i], &want[op.width * i], op.width);
      if (op.jacobian) expect_element(i, expected[i], status[i], &Jo[9 * i], &Jw[9 * i], 9);
      EXPECT_TRUE(same_values(&plain[op.width * i], &out[op.width * i], op.width));  // J asked or not
      EXPECT_EQ(s2[i], status[i]);
    }
    expect_report(r, expected);
    EXPECT_GT(r.invalid, 0u);
  }
  // The statuses the refused rows get (tangents(): row 7 at 2π, 13 huge, 16 NaN).
  std::uint8_t s[17];
  double Jr[9 * 17];
  batch::Options o;
  o.status = s;
  (void)batch::so3_right_jacobian_inverse(tau.data(), Jr, 17, o);
  EXPECT_EQ(s[7], 14);   // singular: |τ| = 2π
  EXPECT_EQ(s[16], 4);   // non_finite
  double q[4 * 17];
  (void)batch::so3_exp(tau.data(), q, order, nullptr, 17, o);
  EXPECT_EQ(s[13], 13);  // overflow: beyond the rotation vector length limit
}

TEST(ElementBatchLie, QuaternionOperationsAreSo3hppsAnswersBitForBit) {
  const std::size_t n = 40;
  for (QuatOrder order : {QuatOrder::wxyz, QuatOrder::xyzw})
    for (bool normalize : {false, true}) {
      SCOPED_TRACE(std::string(order == QuatOrder::wxyz ? "wxyz" : "xyzw") + (normalize ? " normalize" : ""));
      const std::vector<double> q = quaternions(n, 5);
      std::vector<double> tau(3 * n), Jl(9 * n), Ad(9 * n), wt(3 * n), wJ(9 * n), wAd(9 * n);
      std::vector<std::uint8_t> s1(n), s2(n);
      batch::Options o;
      o.normalize = normalize;
      o.status = s1.data();
      const batch::Report r = batch::so3_log(q.data(), order, tau.data(), Jl.data(), n, o);
      o.status = s2.data();
      (void)batch::so3_adjoint(q.data(), order, Ad.data(), n, o);
      std::vector<Status> expected(n);
      for (std::size_t i = 0; i < n; ++i) {
        Q u;
        expected[i] = scalar_quaternion(&q[4 * i], order, normalize, u);
        if (expected[i] == Status::ok) {
          J Jm = J::Zero();
          put(&wt[3 * i], so3::log(u, &Jm));
          put(&wJ[9 * i], Eigen::Matrix3d(Jm));
          put(&wAd[9 * i], Eigen::Matrix3d(so3::adjoint(u)));
        }
        expect_element(i, expected[i], s1[i], &tau[3 * i], &wt[3 * i], 3);
        expect_element(i, expected[i], s1[i], &Jl[9 * i], &wJ[9 * i], 9);
        expect_element(i, expected[i], s2[i], &Ad[9 * i], &wAd[9 * i], 9);
      }
      expect_report(r, expected);
      EXPECT_EQ(s1[2], 8);  // zero quaternion (quaternions(): row 2)
      EXPECT_EQ(s1[6], normalize ? 0 : 9);  // norm 1.1
      EXPECT_EQ(s1[10], 4);
    }
}

enum class Bin { plus_right, plus_left, minus_right, minus_left };

batch::Report run_binary(Bin b, const double* x, std::size_t nx, const double* y, std::size_t ny, QuatOrder order,
                         double* out, double* J1, double* J2, const batch::Options& o) {
  switch (b) {
    case Bin::plus_right: return batch::so3_plus_right(x, nx, y, ny, order, out, J1, J2, o);
    case Bin::plus_left: return batch::so3_plus_left(x, nx, y, ny, order, out, J1, J2, o);
    case Bin::minus_right: return batch::so3_minus_right(x, nx, y, ny, order, out, J1, J2, o);
    case Bin::minus_left: return batch::so3_minus_left(x, nx, y, ny, order, out, J1, J2, o);
  }
  return {};
}

/// One element of a two-operand operation through so3.hpp, and its status.
Status scalar_binary(Bin b, const double* x, const double* y, QuatOrder order, double* out, double* J1, double* J2) {
  const bool plus = b == Bin::plus_right || b == Bin::plus_left;
  if (!finite(x, 4) || !finite(y, plus ? 3 : 4)) return Status::non_finite;
  Q qx, qy;
  Status s = scalar_quaternion(x, order, false, qx);
  if (s == Status::ok && !plus) s = scalar_quaternion(y, order, false, qy);
  if (s != Status::ok) return s;
  return scalar_call([&] {
    J a = J::Zero(), c = J::Zero();
    switch (b) {
      case Bin::plus_right: put(out, order, so3::plus_right(qx, vec(y), &a, &c)); break;
      case Bin::plus_left: put(out, order, so3::plus_left(qx, vec(y), &a, &c)); break;
      case Bin::minus_right: put(out, so3::minus_right(qx, qy, &a, &c)); break;
      case Bin::minus_left: put(out, so3::minus_left(qx, qy, &a, &c)); break;
    }
    put(J1, Eigen::Matrix3d(a));
    put(J2, Eigen::Matrix3d(c));
  });
}

TEST(ElementBatchLie, TwoOperandOperationsBroadcastAndMatchSo3hpp) {
  const QuatOrder order = QuatOrder::wxyz;
  const std::size_t n = 30;
  const std::vector<double> X = quaternions(n, 11), Yq = quaternions(n, 12), Yt = tangents(n, 13);
  for (Bin b : {Bin::plus_right, Bin::plus_left, Bin::minus_right, Bin::minus_left}) {
    const bool plus = b == Bin::plus_right || b == Bin::plus_left;
    const std::vector<double>& Y = plus ? Yt : Yq;
    const std::size_t wy = plus ? 3 : 4, wo = plus ? 4 : 3;
    // (n_x, n_y): equal, one of them 1 (used for every element), one with none.
    for (const auto& counts : {std::pair<std::size_t, std::size_t>{n, n}, {1, n}, {n, 1}, {1, 1}, {0, 1}, {1, 0}}) {
      const std::size_t nx = counts.first, ny = counts.second, m = nx == 1 ? ny : nx;
      SCOPED_TRACE("op " + std::to_string(static_cast<int>(b)) + " counts " + std::to_string(nx) + ", " +
                   std::to_string(ny));
      // Broadcast operands are a valid row (row 0), so every output element is checked.
      std::vector<double> out(wo * m + 1), J1(9 * m + 1), J2(9 * m + 1), plain(wo * m + 1);
      std::vector<double> wout(wo * m + 1), wJ1(9 * m + 1), wJ2(9 * m + 1);
      std::vector<std::uint8_t> status(m + 1), s2(m + 1);
      batch::Options o;
      o.status = status.data();
      const batch::Report r = run_binary(b, X.data(), nx, Y.data(), ny, order, out.data(), J1.data(), J2.data(), o);
      o.status = s2.data();
      (void)run_binary(b, X.data(), nx, Y.data(), ny, order, plain.data(), nullptr, J2.data(), o);
      std::vector<Status> expected(m);
      for (std::size_t i = 0; i < m; ++i) {
        const double* x = &X[4 * (nx == 1 ? 0 : i)];
        const double* y = &Y[wy * (ny == 1 ? 0 : i)];
        expected[i] = scalar_binary(b, x, y, order, &wout[wo * i], &wJ1[9 * i], &wJ2[9 * i]);
        expect_element(i, expected[i], status[i], &out[wo * i], &wout[wo * i], wo);
        expect_element(i, expected[i], status[i], &J1[9 * i], &wJ1[9 * i], 9);
        expect_element(i, expected[i], status[i], &J2[9 * i], &wJ2[9 * i], 9);
        EXPECT_TRUE(same_values(&plain[wo * i], &out[wo * i], wo));
        EXPECT_EQ(s2[i], status[i]);
      }
      expect_report(r, expected);
      if (m == n) {
        EXPECT_GT(r.invalid, 0u);
      }
    }
    double out[16];
    EXPECT_THROW(run_binary(b, X.data(), 2, Y.data(), 3, order, out, nullptr, nullptr, {}), rotkit::invalid_input);
    EXPECT_THROW(run_binary(b, X.data(), 0, Y.data(), 2, order, out, nullptr, nullptr, {}), rotkit::invalid_input);
    EXPECT_THROW(run_binary(b, nullptr, 1, Y.data(), 1, order, out, nullptr, nullptr, {}), rotkit::invalid_input);
  }
  try {
    double out[16];
    (void)batch::so3_minus_right(X.data(), 2, Yq.data(), 3, order, out, nullptr, nullptr);
    ADD_FAILURE() << "counts 2 and 3 do not broadcast";
  } catch (const rotkit::invalid_input& e) {
    EXPECT_NE(std::string(e.what()).find("broadcast only when the counts are equal or one of them is 1"),
              std::string::npos)
        << e.what();
  }
}

TEST(ElementBatchLie, TwoThreadsGiveTheSameResults) {
  const std::size_t n = 40000;
  const std::vector<double> X = quaternions(n, 21), T = tangents(n, 22);
  std::vector<double> a(4 * n), b(4 * n), Ja(9 * n), Jb(9 * n);
  std::vector<std::uint8_t> sa(n), sb(n);
  batch::Options o1, o2;
  o1.status = sa.data();
  o2.status = sb.data();
  o2.threads = 2;
  const batch::Report r1 = batch::so3_plus_left(X.data(), n, T.data(), n, QuatOrder::xyzw, a.data(), nullptr, Ja.data(), o1);
  const batch::Report r2 = batch::so3_plus_left(X.data(), n, T.data(), n, QuatOrder::xyzw, b.data(), nullptr, Jb.data(), o2);
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(Ja.data(), Jb.data(), Ja.size() * sizeof(double)), 0);
  EXPECT_EQ(sa, sb);
  EXPECT_EQ(r1.invalid, r2.invalid);
  EXPECT_EQ(r1.first_invalid, r2.first_invalid);
}

}  // namespace
