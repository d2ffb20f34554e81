// batch.hpp's element operations on angles and matrices against the scalar API element by
// element, bit for bit: Davenport angles both ways (davenport.hpp), Euler angles with both
// solutions (euler.hpp), the nearest rotation and from_drifted (rotation_matrix.hpp), the
// shortest rotation (alignment.hpp); refused elements (status, NaN, Report), lock flags,
// arguments refused before any work, threads.
// Conventions: CONVENTIONS.md §1 (row-major R_AB), §2 (Euler sequences, canonical ranges, gimbal
// lock and its policies, the alternate solution), §4 (quaternions), §6 (bad input).
#include <cmath>
#include <string>
#include <vector>

#include "batch_elements_util.hpp"

namespace {

using namespace batch_elements;
using Q = rotkit::UnitQuaternion<double>;
using M3 = Eigen::Matrix3d;
using batch::QuatOrder;

/// Quaternions (xyzw): random, at gimbal lock of ZYX and ZXZ (pitch ±90°, middle 0), and refused rows.
std::vector<double> quaternions(std::size_t n) {
  std::vector<double> q = unit_quaternions(n, 31);
  const double h = std::sqrt(0.5);
  // (xyzw: 90° about y is ZYX's lock, the identity ZXZ's.)
  const double rows[][4] = {{0, h, 0, h}, {0, 0, 0, 1}, {0, 0, 0, 0}, {1.01, 0, 0, 0}, {qnan, 0, 0, 1}, {0, -h, 0, h}};
  for (std::size_t r = 0; r < 6; ++r)
    for (int c = 0; c < 4; ++c) q[4 * (3 * r + 1) + c] = rows[r][c];
  return q;
}

/// Row-major matrices of the quaternions (xyzw), with non-rotations in some rows.
std::vector<double> matrices(const std::vector<double>& q, std::size_t n) {
  std::vector<double> R(9 * n);
  for (std::size_t i = 0; i < n; ++i) {
    Q u;
    if (scalar_quaternion(&q[4 * i], QuatOrder::xyzw, true, u) == Status::ok) put(&R[9 * i], u.to_rotation_matrix().matrix());
  }
  put(&R[9 * 2], M3(-M3::Identity()));                          // reflection
  put(&R[9 * 5], M3(1.001 * M3::Identity()));                   // not orthonormal (drift 2e-3)
  put(&R[9 * 8], M3(M3::Identity() + 1e-9 * M3::Ones()));       // drifted by 2e-9
  R[9 * 11 + 4] = inf;                                          // non-finite
  put(&R[9 * 14], M3(M3::Zero()));                              // rank 0
  return R;
}

TEST(ElementBatchAngles, EulerSolutionsAreTheScalarApisBitForBit) {
  const std::size_t n = 60;
  const std::vector<double> q = quaternions(n), R = matrices(q, n);
  for (const rotkit::EulerSequence& seq : rotkit::EulerSequence::all())
    for (auto policy : {rotkit::GimbalLockPolicy::zero_first, rotkit::GimbalLockPolicy::zero_third})
      for (bool from_matrix : {false, true}) {
        SCOPED_TRACE(seq.to_string() + (from_matrix ? " matrix" : " quaternion"));
        std::vector<double> a(3 * n), alt(3 * n), wa(3 * n), walt(3 * n), only(3 * n);
        std::vector<std::uint8_t> status(n), lock(n, 9), s2(n);
        batch::Options o;
        o.policy = policy;
        o.status = status.data();
        o.gimbal_lock = lock.data();
        const batch::Report r = from_matrix ? batch::matrix_to_euler_solutions(R.data(), seq, a.data(), alt.data(), n, o)
                                            : batch::quat_to_euler_solutions(q.data(), QuatOrder::xyzw, seq, a.data(),
                                                                             alt.data(), n, o);
        batch::Options o2 = o;
        o2.gimbal_lock = nullptr;
        o2.status = s2.data();
        (void)(from_matrix ? batch::matrix_to_euler_solutions(R.data(), seq, only.data(), nullptr, n, o2)
                           : batch::quat_to_euler_solutions(q.data(), QuatOrder::xyzw, seq, only.data(), nullptr, n, o2));
        std::vector<Status> expected(n);
        std::size_t locked = 0;
        for (std::size_t i = 0; i < n; ++i) {
          rotkit::EulerSolution<double> sol;
          sol.angles.setZero();
          sol.alternate.setZero();
          Q u;
          if (from_matrix) {
            try {
              bool finite = true;
              for (int c = 0; c < 9; ++c) finite = finite && std::isfinite(R[9 * i + c]);
              if (!finite) throw rotkit::non_finite_input("x");
              sol = rotkit::euler_from_rotation_matrix(rotkit::RotationMatrix<double>(mat(&R[9 * i])), seq, policy);
              expected[i] = Status::ok;
            } catch (const rotkit::non_finite_input&) {
              expected[i] = Status::non_finite;
            } catch (const rotkit::invalid_input&) {
              expected[i] = mat(&R[9 * i]).determinant() < 0 ? Status::reflection : Status::not_a_rotation;
            }
          } else {
            expected[i] = scalar_quaternion(&q[4 * i], QuatOrder::xyzw, false, u);
            if (expected[i] == Status::ok) sol = rotkit::euler_from_quaternion(u, seq, policy);
          }
          if (expected[i] == Status::ok) {
            put(&wa[3 * i], sol.angles);
            put(&walt[3 * i], sol.alternate);
            locked += sol.gimbal_lock;
          }
          expect_element(i, expected[i], status[i], &a[3 * i], &wa[3 * i], 3);
          expect_element(i, expected[i], status[i], &alt[3 * i], &walt[3 * i], 3);
          EXPECT_TRUE(same_values(&only[3 * i], &a[3 * i], 3));
          EXPECT_EQ(lock[i], expected[i] == Status::ok && sol.gimbal_lock ? 1 : 0) << i;
        }
        expect_report(r, expected);
        EXPECT_EQ(r.gimbal_lock, locked);
      }
}

TEST(ElementBatchAngles, DavenportAnglesBothWaysAreTheScalarApisBitForBit) {
  const std::size_t n = 60;
  const std::vector<double> q = quaternions(n);
  std::vector<double> ang = uniform(3 * n, -3, 3, 41);
  ang[3 * 4] = qnan;
  ang[3 * 7 + 2] = -inf;
  const Eigen::Vector3d e1 = Eigen::Vector3d(1, 2, 0).normalized(), e2(0, 0, 1), e3 = Eigen::Vector3d(1, -1, 0).normalized();
  for (bool intrinsic : {true, false}) {
    const rotkit::DavenportAxes<double> axes(e1, e2, e3, intrinsic);
    std::vector<double> qo(4 * n), wq(4 * n), a(3 * n), wa(3 * n);
    std::vector<std::uint8_t> s1(n), s2(n), lock(n);
    batch::Options o;
    o.status = s1.data();
    const batch::Report r1 = batch::davenport_to_quat(axes, ang.data(), qo.data(), QuatOrder::wxyz, n, o);
    o.status = s2.data();
    o.gimbal_lock = lock.data();
    o.policy = rotkit::GimbalLockPolicy::zero_third;
    o.normalize = true;
    const batch::Report r2 = batch::quat_to_davenport(q.data(), QuatOrder::xyzw, axes, a.data(), n, o);
    std::vector<Status> e_to(n), e_from(n);
    for (std::size_t i = 0; i < n; ++i) {
      bool finite = true;
      for (int c = 0; c < 3; ++c) finite = finite && std::isfinite(ang[3 * i + c]);
      e_to[i] = finite ? Status::ok : Status::non_finite;
      if (finite) put(&wq[4 * i], QuatOrder::wxyz, rotkit::davenport_to_quaternion(axes, vec(&ang[3 * i])));
      expect_element(i, e_to[i], s1[i], &qo[4 * i], &wq[4 * i], 4);
      Q u;
      e_from[i] = scalar_quaternion(&q[4 * i], QuatOrder::xyzw, true, u);
      bool locked = false;
      if (e_from[i] == Status::ok) {
        const auto sol = rotkit::davenport_from_quaternion(u, axes, rotkit::GimbalLockPolicy::zero_third);
        put(&wa[3 * i], sol.angles);
        locked = sol.gimbal_lock;
      }
      expect_element(i, e_from[i], s2[i], &a[3 * i], &wa[3 * i], 3);
      EXPECT_EQ(lock[i], locked ? 1 : 0);
    }
    expect_report(r1, e_to);
    expect_report(r2, e_from);
    EXPECT_EQ(r1.invalid, 2u);
  }
}

TEST(ElementBatchAngles, NearestRotationAndFromDriftedAreTheScalarApisBitForBit) {
  const std::size_t n = 30;
  const std::vector<double> q = quaternions(n);
  std::vector<double> M = matrices(q, n);
  const std::vector<double> noise = uniform(9 * n, -1e-3, 1e-3, 51);
  for (std::size_t i = 15; i < n; ++i)
    for (int c = 0; c < 9; ++c) M[9 * i + c] += noise[9 * i + c];  // far from rotations: nearest repairs them
  std::vector<double> near(9 * n), drift(9 * n), wn(9 * n), wd(9 * n);
  std::vector<std::uint8_t> s1(n), s2(n);
  batch::Options o;
  o.status = s1.data();
  const batch::Report r1 = batch::nearest_rotation(M.data(), near.data(), n, o);
  o.status = s2.data();
  const double tol = rotkit::drift_tolerance<double>();
  const batch::Report r2 = batch::rotation_from_drifted(M.data(), tol, drift.data(), n, o);
  std::vector<Status> e1(n), e2(n);
  for (std::size_t i = 0; i < n; ++i) {
    const M3 X = mat(&M[9 * i]);
    bool finite = X.allFinite();
    e1[i] = finite ? Status::ok : Status::non_finite;
    e2[i] = e1[i];
    if (finite) {
      try {
        put(&wn[9 * i], rotkit::RotationMatrix<double>::nearest(X).matrix());
      } catch (const rotkit::invalid_input&) {
        e1[i] = Status::projection_failed;
      }
      try {
        put(&wd[9 * i], rotkit::RotationMatrix<double>::from_drifted(X, tol).matrix());
      } catch (const rotkit::invalid_input&) {
        e2[i] = X.determinant() < 0 ? Status::reflection : Status::not_a_rotation;
      }
    }
    expect_element(i, e1[i], s1[i], &near[9 * i], &wn[9 * i], 9);
    expect_element(i, e2[i], s2[i], &drift[9 * i], &wd[9 * i], 9);
  }
  expect_report(r1, e1);
  expect_report(r2, e2);
  EXPECT_EQ(s1[2], 7);   // -I: the polar factor is a reflection
  EXPECT_EQ(s1[14], 7);  // the zero matrix
  EXPECT_EQ(s1[11], 4);
  EXPECT_EQ(s2[2], 6);   // reflection
  EXPECT_EQ(s2[5], 5);   // beyond the drift tolerance
  EXPECT_EQ(s2[8], 0);   // drifted by 2e-9: repaired
  EXPECT_EQ(s2[11], 4);
  // In place (R may be M).
  std::vector<double> inplace = M;
  (void)batch::nearest_rotation(inplace.data(), inplace.data(), n);
  EXPECT_EQ(std::memcmp(inplace.data(), near.data(), near.size() * sizeof(double)), 0);
  // A bad drift tolerance is refused before any work, with from_drifted's check.
  for (double bad : {qnan, -1e-9}) {
    std::vector<double> out(9 * n, 7.0);
    EXPECT_THROW(batch::rotation_from_drifted(M.data(), bad, out.data(), n), rotkit::invalid_input);
    EXPECT_EQ(out[0], 7.0);
  }
  EXPECT_THROW(batch::nearest_rotation(nullptr, near.data(), 1), rotkit::invalid_input);
}

TEST(ElementBatchAngles, ShortestRotationIsTheScalarApisBitForBit) {
  const std::size_t n = 40;
  std::vector<double> f = uniform(3 * n, -2, 2, 61), t = uniform(3 * n, -2, 2, 62);
  for (int c = 0; c < 3; ++c) {
    f[3 * 3 + c] = 0;        // zero from_B
    t[3 * 6 + c] = -f[3 * 6 + c];  // a half turn
  }
  t[3 * 9 + 1] = qnan;
  std::vector<double> q(4 * n), wq(4 * n);
  std::vector<std::uint8_t> s(n);
  batch::Options o;
  o.status = s.data();
  const batch::Report r = batch::shortest_rotation(f.data(), t.data(), q.data(), QuatOrder::xyzw, n, o);
  std::vector<Status> e(n);
  for (std::size_t i = 0; i < n; ++i) {
    try {
      put(&wq[4 * i], QuatOrder::xyzw, rotkit::shortest_rotation(vec(&f[3 * i]), vec(&t[3 * i])));
      e[i] = Status::ok;
    } catch (const rotkit::non_finite_input&) {
      e[i] = Status::non_finite;
    } catch (const rotkit::invalid_input&) {
      e[i] = Status::zero_axis;
    }
    expect_element(i, e[i], s[i], &q[4 * i], &wq[4 * i], 4);
  }
  expect_report(r, e);
  EXPECT_EQ(s[3], 10);
  EXPECT_EQ(s[9], 4);
}

TEST(ElementBatchAngles, TwoThreadsGiveTheSameResults) {
  const std::size_t n = 40000;
  const std::vector<double> q = quaternions(n), R = matrices(q, n);
  const rotkit::EulerSequence seq("ZYX");
  std::vector<double> a1(3 * n), a2(3 * n), b1(3 * n), b2(3 * n), m1(9 * n), m2(9 * n);
  std::vector<std::uint8_t> s1(n), s2(n), l1(n), l2(n);
  batch::Options o1, o2;
  o1.status = s1.data();
  o1.gimbal_lock = l1.data();
  o2 = o1;
  o2.status = s2.data();
  o2.gimbal_lock = l2.data();
  o2.threads = 2;
  const batch::Report r1 = batch::matrix_to_euler_solutions(R.data(), seq, a1.data(), b1.data(), n, o1);
  const batch::Report r2 = batch::matrix_to_euler_solutions(R.data(), seq, a2.data(), b2.data(), n, o2);
  EXPECT_EQ(std::memcmp(a1.data(), a2.data(), a1.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(b1.data(), b2.data(), b1.size() * sizeof(double)), 0);
  EXPECT_EQ(s1, s2);
  EXPECT_EQ(l1, l2);
  EXPECT_EQ(r1.invalid, r2.invalid);
  EXPECT_EQ(r1.gimbal_lock, r2.gimbal_lock);
  EXPECT_GT(r1.gimbal_lock, 0u);
  const batch::Report n1 = batch::nearest_rotation(R.data(), m1.data(), n, o1);
  const batch::Report n2 = batch::nearest_rotation(R.data(), m2.data(), n, o2);
  EXPECT_EQ(std::memcmp(m1.data(), m2.data(), m1.size() * sizeof(double)), 0);
  EXPECT_EQ(n1.first_invalid, n2.first_invalid);
  EXPECT_EQ(s1, s2);
}

}  // namespace
