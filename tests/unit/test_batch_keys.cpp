// batch.hpp's slerp between keys (batch::slerp_keys), the reduction by point groups
// (batch::reduce_by_groups) and the reading of quaternion rows (batch::read_quaternions) against
// the scalar API element by element: scipy's key search, refused elements (status, NaN,
// Report), arguments refused before any work, threads.
// Conventions: CONVENTIONS.md §4 (Hamilton quaternions, storage order), §5 (rotation vectors,
// Exp), §6 (bad input).
#include <cmath>
#include <string>
#include <vector>

#include "batch_elements_util.hpp"
#include "rotkit/groups.hpp"

namespace {

using namespace batch_elements;
using Q = rotkit::UnitQuaternion<double>;
using batch::QuatOrder;

struct Keys {
  std::vector<double> times, q, r;  // m times, m xyzw quaternions, m − 1 rotation vectors
};

Keys keys(std::size_t m) {
  Keys k;
  k.q = unit_quaternions(m, 71);
  for (std::size_t i = 0; i < m; ++i) k.times.push_back(0.5 * static_cast<double>(i) + 0.01 * static_cast<double>(i * i));
  for (std::size_t i = 0; i + 1 < m; ++i) {
    const Q a = Q::from_quaternion(rotkit::Quaterniond::from_xyzw(k.q[4 * i], k.q[4 * i + 1], k.q[4 * i + 2], k.q[4 * i + 3]));
    const Q b = Q::from_quaternion(
        rotkit::Quaterniond::from_xyzw(k.q[4 * i + 4], k.q[4 * i + 5], k.q[4 * i + 6], k.q[4 * i + 7]));
    const Eigen::Vector3d r = rotkit::so3::minus_right(b, a);
    for (int c = 0; c < 3; ++c) k.r.push_back(r[c]);
  }
  return k;
}

/// The key scipy's Slerp uses for t: times[k] < t <= times[k+1], k = 0 at or before the first.
std::size_t key_of(const std::vector<double>& times, double t) {
  std::size_t k = 0;
  while (k + 2 < times.size() && !(t <= times[k + 1])) ++k;
  return k;
}

TEST(ElementBatchKeys, SlerpKeysIsTheScalarFormulaAtScipysKey) {
  const std::size_t m = 7, n = 500;
  const Keys k = keys(m);
  std::vector<double> t = uniform(n, k.times.front(), k.times.back(), 72);
  for (std::size_t i = 0; i < m; ++i) t[10 * i] = k.times[i];  // exactly at each key: the earlier segment
  t[3] = qnan;
  t[5] = 1e300;  // α r overflows the rotation vector's length limit
  std::vector<double> out(4 * n), want(4 * n);
  std::vector<std::uint8_t> status(n);
  batch::Options o;
  o.status = status.data();
  const batch::Report r = batch::slerp_keys(k.times.data(), k.q.data(), k.r.data(), m, QuatOrder::xyzw, t.data(),
                                            out.data(), n, o);
  std::vector<Status> expected(n);
  const bool scalar_tier = std::string(batch::simd_level()) == "scalar";
  for (std::size_t i = 0; i < n; ++i) {
    SCOPED_TRACE("t[" + std::to_string(i) + "] = " + std::to_string(t[i]));
    if (std::isnan(t[i])) {
      expected[i] = Status::non_finite;
    } else {
      const std::size_t j = key_of(k.times, t[i]);
      const double alpha = (t[i] - k.times[j]) / (k.times[j + 1] - k.times[j]);
      const Eigen::Vector3d rv = alpha * Eigen::Vector3d(k.r[3 * j], k.r[3 * j + 1], k.r[3 * j + 2]);
      const Q qk = Q::from_quaternion(
          rotkit::Quaterniond::from_xyzw(k.q[4 * j], k.q[4 * j + 1], k.q[4 * j + 2], k.q[4 * j + 3]));
      try {
        put(&want[4 * i], QuatOrder::xyzw, qk * Q::from_rotation_vector(rv));
        expected[i] = Status::ok;
      } catch (const rotkit::invalid_input&) {
        expected[i] = Status::overflow;
      }
    }
    EXPECT_EQ(static_cast<int>(status[i]), static_cast<int>(expected[i]));
    if (expected[i] != Status::ok) {
      EXPECT_TRUE(all_nan(&out[4 * i], 4));
    } else if (scalar_tier) {
      EXPECT_TRUE(same_values(&out[4 * i], &want[4 * i], 4));  // the lane kernels are the scalar API's
    } else {
      for (int c = 0; c < 4; ++c) EXPECT_NEAR(out[4 * i + c], want[4 * i + c], 1e-15);
    }
  }
  expect_report(r, expected);
  EXPECT_EQ(status[5], 13);
  // At a key time, the earlier segment's end: q_{k-1} ⊗ Exp(r_{k-1}) (α = 1), not q_k.
  EXPECT_EQ(key_of(k.times, k.times[3]), 2u);
}

TEST(ElementBatchKeys, SlerpKeysRefusesBadKeysBeforeAnyWork) {
  Keys k = keys(4);
  const double t[] = {0.2};
  double out[4] = {7, 7, 7, 7};
  EXPECT_THROW(batch::slerp_keys(k.times.data(), k.q.data(), k.r.data(), 1, QuatOrder::xyzw, t, out, 1),
               rotkit::invalid_input);
  std::vector<double> flat = k.times;
  flat[2] = flat[1];
  EXPECT_THROW(batch::slerp_keys(flat.data(), k.q.data(), k.r.data(), 4, QuatOrder::xyzw, t, out, 1),
               rotkit::invalid_input);
  flat[2] = qnan;
  EXPECT_THROW(batch::slerp_keys(flat.data(), k.q.data(), k.r.data(), 4, QuatOrder::xyzw, t, out, 1),
               rotkit::invalid_input);
  EXPECT_THROW(batch::slerp_keys(k.times.data(), k.q.data(), k.r.data(), 4, QuatOrder::xyzw, nullptr, out, 1),
               rotkit::invalid_input);
  EXPECT_EQ(out[0], 7);
  // A refused key quaternion refuses the elements that use it.
  k.q[4 * 1 + 3] = 2;
  const double ts[] = {0.1, 0.7, 1.2};
  double o3[12];
  std::uint8_t s[3];
  batch::Options o;
  o.status = s;
  const batch::Report r = batch::slerp_keys(k.times.data(), k.q.data(), k.r.data(), 4, QuatOrder::xyzw, ts, o3, 3, o);
  EXPECT_EQ(s[0], 0);
  EXPECT_EQ(s[1], 9);  // key 1 (t in (0.5, 1.04]) is not a unit quaternion
  EXPECT_EQ(r.invalid, 1u);
  EXPECT_EQ(r.first_invalid, 1u);
}

TEST(ElementBatchKeys, SlerpKeysOnTwoThreadsGivesTheSameResults) {
  const std::size_t m = 50, n = 50000;
  const Keys k = keys(m);
  std::vector<double> t = uniform(n, k.times.front(), k.times.back(), 73);
  t[40001] = qnan;
  std::vector<double> a(4 * n), b(4 * n);
  std::vector<std::uint8_t> sa(n), sb(n);
  batch::Options o1, o2;
  o1.status = sa.data();
  o2.status = sb.data();
  o2.threads = 2;
  const batch::Report r1 = batch::slerp_keys(k.times.data(), k.q.data(), k.r.data(), m, QuatOrder::xyzw, t.data(), a.data(), n, o1);
  const batch::Report r2 = batch::slerp_keys(k.times.data(), k.q.data(), k.r.data(), m, QuatOrder::xyzw, t.data(), b.data(), n, o2);
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  EXPECT_EQ(sa, sb);
  EXPECT_EQ(r1.invalid, 1u);
  EXPECT_EQ(r2.invalid, 1u);
  EXPECT_EQ(r1.first_invalid, 40001u);
  EXPECT_EQ(r2.first_invalid, 40001u);
}

std::vector<double> rows_of(const std::vector<Q>& g) {
  std::vector<double> out(4 * g.size());
  for (std::size_t i = 0; i < g.size(); ++i) put(&out[4 * i], QuatOrder::xyzw, g[i]);
  return out;
}

TEST(ElementBatchKeys, ReduceByGroupsIsTheScalarApisBitForBit) {
  const std::size_t n = 50;
  std::vector<double> p = unit_quaternions(n, 81);
  p[4 * 3] = qnan;
  p[4 * 8 + 3] = 3;  // not unit
  const std::vector<Q> O = rotkit::point_group(rotkit::PointGroup::octahedral);
  const std::vector<Q> C = rotkit::point_group(rotkit::PointGroup::cyclic, 3, 2);
  const std::vector<double> Lr = rows_of(O), Rr = rows_of(C);
  for (int variant = 0; variant < 3; ++variant) {
    const std::vector<Q> L = variant == 2 ? std::vector<Q>{} : O, R = variant == 1 ? std::vector<Q>{} : C;
    std::vector<double> out(4 * n), want(4 * n);
    std::vector<std::int64_t> il(n), ir(n);
    std::vector<std::uint8_t> s(n);
    batch::Options o;
    o.status = s.data();
    const batch::Report r = batch::reduce_by_groups(Lr.data(), L.size(), p.data(), Rr.data(), R.size(), QuatOrder::xyzw,
                                                    out.data(), il.data(), ir.data(), n, o);
    std::vector<Status> e(n);
    for (std::size_t i = 0; i < n; ++i) {
      Q u;
      e[i] = scalar_quaternion(&p[4 * i], QuatOrder::xyzw, false, u);
      std::int64_t wl = -1, wr = -1;
      if (e[i] == Status::ok) {
        const auto g = rotkit::reduce_by_groups(L, u, R);
        put(&want[4 * i], QuatOrder::xyzw, g.q);
        wl = static_cast<std::int64_t>(g.left);
        wr = static_cast<std::int64_t>(g.right);
      }
      expect_element(i, e[i], s[i], &out[4 * i], &want[4 * i], 4);
      EXPECT_EQ(il[i], wl);
      EXPECT_EQ(ir[i], wr);
    }
    expect_report(r, e);
    EXPECT_EQ(r.invalid, 2u);
  }
  // A group row that is not a unit quaternion is an argument error, before any work.
  std::vector<double> bad = Lr;
  bad[4 * 5] = 2;
  std::vector<double> out(4 * n, 7.0);
  try {
    (void)batch::reduce_by_groups(bad.data(), O.size(), p.data(), Rr.data(), C.size(), QuatOrder::xyzw, out.data(),
                                  nullptr, nullptr, n);
    ADD_FAILURE() << "a non-unit group row is refused";
  } catch (const rotkit::invalid_input& e) {
    EXPECT_NE(std::string(e.what()).find("left[5]"), std::string::npos) << e.what();
  }
  EXPECT_EQ(out[0], 7.0);
}

TEST(ElementBatchKeys, ReadQuaternionsReadsAsTheConversionsRead) {
  const double q[] = {0, 0, 0, 1, 0, 0, 0, 0, 1.5, 0, 0, 0, 0, qnan, 0, 1, 0.6, 0, 0, 0.8};
  Q out[5];
  std::uint8_t s[5];
  for (bool normalize : {false, true}) {
    batch::Options o;
    o.status = s;
    o.normalize = normalize;
    const batch::Report r = batch::read_quaternions(q, QuatOrder::xyzw, out, 5, o);
    for (std::size_t i = 0; i < 5; ++i) {
      Q want;
      const Status e = scalar_quaternion(q + 4 * i, QuatOrder::xyzw, normalize, want);
      EXPECT_EQ(static_cast<int>(s[i]), static_cast<int>(e)) << i;
      const Eigen::Vector4d got = out[i].coeffs_wxyz(), w = e == Status::ok ? want.coeffs_wxyz() : Q().coeffs_wxyz();
      EXPECT_TRUE(same_values(got.data(), w.data(), 4)) << i;  // a refused row: the identity
    }
    EXPECT_EQ(r.invalid, normalize ? 2u : 3u);
    EXPECT_EQ(r.first_invalid, 1u);
  }
}

}  // namespace
