// rotkit/ceres.hpp: the quaternion manifolds satisfy Ceres's manifold invariants (Ceres's own
// test matchers: Plus/Minus round trips, Plus and Minus Jacobians against numeric ones), and
// two small real problems solved through Ceres with them, each checked against its closed
// form:
// - Wahba's problem (vector alignment) from noisy data: min Σ w_i |a_i − R b_i|², residuals
//   on jets through UnitQuaternion::rotate; closed form R = nearest(Σ w_i a_i b_iᵀ) (the
//   orthogonal polar factor, RotationMatrix::nearest).
// - Rotation averaging, geodesic (Karcher) L2 mean: min Σ |Log(R_i⁻¹ R)|², residuals on jets
//   through so3::minus_right; the first-order condition Σ Log(R_i⁻¹ R) = 0 holds at the
//   optimum, and the chordal mean (nearest(Σ R_i)) agrees to the noise's second order.
#include <ceres/ceres.h>
#include <ceres/manifold_test_utils.h>
#include <gtest/gtest.h>

#include <random>
#include <rotkit/ceres.hpp>
#include <rotkit/rotkit.hpp>

namespace {

using ceres::Vector;
using V3 = Eigen::Vector3d;

template <typename Manifold>
void check_invariants() {
  using namespace ceres;  // the matchers of EXPECT_THAT_MANIFOLD_INVARIANTS_HOLD
  const Manifold m;
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0, 1);
  for (int k = 0; k < 20; ++k) {
    const V3 r(g(rng), g(rng), g(rng)), s(0.3 * g(rng), 0.3 * g(rng), 0.3 * g(rng));
    const auto q = rotkit::UnitQuaterniond::from_rotation_vector(r);
    const auto p = rotkit::so3::plus_right(q, s);  // near q: the same hemisphere
    const Vector x = q.coeffs_wxyz(), y = p.coeffs_wxyz(), delta = V3(0.2 * g(rng), 0.1, -0.3);
    EXPECT_THAT_MANIFOLD_INVARIANTS_HOLD(m, x, delta, y, 1e-9);
  }
}

TEST(CeresManifold, RightInvariants) { check_invariants<rotkit::RightQuaternionManifold>(); }
TEST(CeresManifold, LeftInvariants) { check_invariants<rotkit::LeftQuaternionManifold>(); }

TEST(CeresManifold, PlusIsTheNamedSide) {
  const rotkit::RightQuaternionManifold right;
  const rotkit::LeftQuaternionManifold left;
  const auto q = rotkit::UnitQuaterniond::from_rotation_vector(V3(0.3, -1.0, 0.4));
  const V3 d(0.1, 0.2, -0.05);
  Eigen::Vector4d out;
  const Eigen::Vector4d x = q.coeffs_wxyz();
  ASSERT_TRUE(right.Plus(x.data(), d.data(), out.data()));
  EXPECT_LE((out - (q * rotkit::UnitQuaterniond::from_rotation_vector(d)).coeffs_wxyz()).norm(), 4e-16);
  ASSERT_TRUE(left.Plus(x.data(), d.data(), out.data()));
  EXPECT_LE((out - (rotkit::UnitQuaterniond::from_rotation_vector(d) * q).coeffs_wxyz()).norm(), 4e-16);
  // The left one is ceres::QuaternionManifold's side; Ceres's tangent is half the rotation
  // vector (its Plus is (cos|δ|, sin|δ| δ/|δ|) ⊗ x), so δ/2 there is δ here.
  const ceres::QuaternionManifold theirs;
  Eigen::Vector4d ref;
  const V3 half = d / 2;
  ASSERT_TRUE(theirs.Plus(x.data(), half.data(), ref.data()));
  EXPECT_LE((out - ref).norm(), 1e-15);
  // A zero or non-finite block is refused, not turned into NaN.
  const Eigen::Vector4d zero = Eigen::Vector4d::Zero();
  EXPECT_FALSE(right.Plus(zero.data(), d.data(), out.data()));
}

// Both problems are solved to the last bits (tolerances far below double's), so the optimum
// can be compared with its closed form.
ceres::Solver::Summary solve_to_convergence(ceres::Problem& problem) {
  ceres::Solver::Options options;
  options.function_tolerance = 1e-20;
  options.gradient_tolerance = 1e-20;
  options.parameter_tolerance = 1e-20;
  options.max_num_iterations = 200;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  return summary;
}

// Wahba's problem: a_i = R_true b_i + noise.
struct AlignmentResidual {
  V3 a, b;
  double w;
  template <typename T>
  bool operator()(const T* q, T* residual) const {
    const auto u = rotkit::UnitQuaternion<T>::from_wxyz_normalized(q[0], q[1], q[2], q[3]);
    const Eigen::Matrix<T, 3, 1> e = a.cast<T>() - u.rotate(b.cast<T>());
    for (int i = 0; i < 3; ++i) residual[i] = T(std::sqrt(w)) * e[i];
    return true;
  }
};

template <typename Manifold>
void solve_alignment() {
  std::mt19937 rng(11);
  std::normal_distribution<double> g(0, 1);
  const auto R_true = rotkit::RotationMatrixd::from_rotation_vector(V3(0.9, -2.0, 0.7));
  ceres::Problem problem;
  Eigen::Vector4d q(1, 0, 0, 0);  // start at the identity, ~2.3 rad away
  Eigen::Matrix3d B = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 40; ++i) {
    const V3 b = V3(g(rng), g(rng), g(rng)).normalized();
    const V3 a = R_true * b + 0.05 * V3(g(rng), g(rng), g(rng));
    const double w = 0.5 + (i % 3);
    B += w * a * b.transpose();
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<AlignmentResidual, 3, 4>(new AlignmentResidual{a, b, w}),
                             nullptr, q.data());
  }
  problem.SetManifold(q.data(), new Manifold);
  const ceres::Solver::Summary summary = solve_to_convergence(problem);
  ASSERT_TRUE(summary.IsSolutionUsable()) << summary.FullReport();
  const auto R_ceres = rotkit::UnitQuaterniond::from_wxyz_normalized(q[0], q[1], q[2], q[3]).to_rotation_matrix();
  const auto R_closed = rotkit::RotationMatrixd::nearest(B);  // the polar factor of Σ w a bᵀ
  EXPECT_LE(R_ceres.angle_to(R_closed), 1e-10) << summary.BriefReport();
  EXPECT_LE(R_ceres.angle_to(R_true), 0.05);  // the noise moves the optimum, not by much
}

TEST(CeresManifold, VectorAlignmentRight) { solve_alignment<rotkit::RightQuaternionManifold>(); }
TEST(CeresManifold, VectorAlignmentLeft) { solve_alignment<rotkit::LeftQuaternionManifold>(); }

// Rotation averaging: R_i = R_true Exp(n_i).
struct GeodesicResidual {
  rotkit::UnitQuaterniond q_i;
  template <typename T>
  bool operator()(const T* q, T* residual) const {
    const auto u = rotkit::UnitQuaternion<T>::from_wxyz_normalized(q[0], q[1], q[2], q[3]);
    const Eigen::Matrix<T, 3, 1> r = rotkit::so3::minus_right(u, q_i.cast<T>());  // Log(q_i⁻¹ q)
    for (int k = 0; k < 3; ++k) residual[k] = r[k];
    return true;
  }
};

TEST(CeresManifold, GeodesicRotationAveraging) {
  std::mt19937 rng(5);
  std::normal_distribution<double> g(0, 0.2);
  const auto q_true = rotkit::UnitQuaterniond::from_rotation_vector(V3(-1.2, 0.4, 2.5));
  std::vector<rotkit::UnitQuaterniond> qs;
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
  ceres::Problem problem;
  Eigen::Vector4d q(1, 0, 0, 0);
  for (int i = 0; i < 30; ++i) {
    qs.push_back(rotkit::so3::plus_right(q_true, V3(g(rng), g(rng), g(rng))));
    S += qs.back().to_rotation_matrix().matrix();
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<GeodesicResidual, 3, 4>(new GeodesicResidual{qs.back()}),
                             nullptr, q.data());
  }
  q = qs.front().coeffs_wxyz();  // start from a sample
  problem.SetManifold(q.data(), new rotkit::RightQuaternionManifold);
  const ceres::Solver::Summary summary = solve_to_convergence(problem);
  ASSERT_TRUE(summary.IsSolutionUsable()) << summary.FullReport();
  const auto mean = rotkit::UnitQuaterniond::from_wxyz_normalized(q[0], q[1], q[2], q[3]);
  // Karcher's condition: the gradient of ½ Σ |τ_i|², τ_i = Log(q_i⁻¹ q), in the right
  // perturbation q Exp(δ) is Σ J_r⁻¹(τ_i)ᵀ τ_i = Σ τ_i (J_l⁻¹(τ) τ = τ), so Σ Log(q⁻¹ q_i) = 0.
  V3 sum = V3::Zero();
  for (const auto& qi : qs) sum += rotkit::so3::minus_right(qi, mean);
  EXPECT_LE(sum.norm(), 1e-8) << summary.BriefReport();  // Ceres stops ~1e-9 from it (30 terms of ~0.3)
  // The chordal mean (closed form) is within the noise's second order of the geodesic one.
  const auto chordal = rotkit::RotationMatrixd::nearest(S);
  EXPECT_LE(mean.to_rotation_matrix().angle_to(chordal), 5e-3);
  EXPECT_LE(mean.angle_to(q_true), 0.2);
}

}  // namespace
