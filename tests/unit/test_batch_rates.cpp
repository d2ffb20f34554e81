// batch.hpp's Euler rates <-> angular velocity (the element operations) against the scalar API
// (euler_rates.hpp) element by element, bit for bit: every sequence, both frames, refused
// elements (status, NaN, Report), the tolerance refused before any work, threads.
// Conventions: CONVENTIONS.md §2 (Euler sequences), §3 (angular velocity frames: w_B body,
// w_A = R_AB w_B fixed), §6 (bad input per element).
#include <cmath>
#include <vector>

#include "batch_elements_util.hpp"

namespace {

using namespace batch_elements;

enum class Which { velocity_body, velocity_fixed, rates_body, rates_fixed };

/// The inputs: random angles and rates, plus rows at and near gimbal lock, with NaN/Inf, and
/// with values whose result overflows.
void inputs(const rotkit::EulerSequence& seq, std::vector<double>& a, std::vector<double>& v, std::size_t n) {
  a = uniform(3 * n, -4, 4, 7);
  v = uniform(3 * n, -10, 10, 8);
  const double lock = seq.is_tait_bryan() ? M_PI / 2 : 0.0;
  const double rows[][6] = {{0.1, lock, 0.3, 1, 2, 3},         {0.1, lock + 1e-9, 0.3, 1, 2, 3},
                            {0.1, lock + 1e-7, 0.3, 1e308, 0, 1e308}, {qnan, 0.2, 0.3, 1, 2, 3},
                            {0.1, 0.2, 0.3, 1, inf, 3},        {0, -1.5, 0, 1.7e308, 0, 1.7e308},
                            {0.1, 0.2, 0.3, -inf, 0, 0},       {0.2, 0.5, -0.1, 0, 0, 0}};
  for (std::size_t r = 0; r < sizeof rows / sizeof rows[0]; ++r)
    for (int c = 0; c < 3; ++c) {
      a[3 * (5 * r) + c] = rows[r][c];
      v[3 * (5 * r) + c] = rows[r][3 + c];
    }
}

/// The scalar API's answer for one element, and its status (batch.hpp's mapping).
Status scalar(Which w, const rotkit::EulerSequence& seq, const double* a, const double* x, double tol, double* out) {
  for (int c = 0; c < 3; ++c)
    if (!std::isfinite(a[c]) || !std::isfinite(x[c])) return Status::non_finite;
  try {
    if (w == Which::velocity_body || w == Which::velocity_fixed) {
      put(out, w == Which::velocity_body ? rotkit::angular_velocity_from_euler_rates_body(seq, vec(a), vec(x))
                                         : rotkit::angular_velocity_from_euler_rates_fixed(seq, vec(a), vec(x)));
      return Status::ok;
    }
    const auto r = w == Which::rates_body
                       ? rotkit::euler_rates_from_angular_velocity_body_status(seq, vec(a), vec(x), tol)
                       : rotkit::euler_rates_from_angular_velocity_fixed_status(seq, vec(a), vec(x), tol);
    if (!r.ok) return r.overflow ? Status::overflow : Status::singular;
    put(out, r.value);
  } catch (const rotkit::invalid_input&) {
    return Status::overflow;  // the forward maps refuse a result beyond the double range
  }
  return Status::ok;
}

batch::Report run(Which w, const rotkit::EulerSequence& seq, const double* a, const double* x, double tol, double* out,
                  std::size_t n, const batch::Options& o) {
  switch (w) {
    case Which::velocity_body: return batch::angular_velocity_from_euler_rates_body(seq, a, x, out, n, o);
    case Which::velocity_fixed: return batch::angular_velocity_from_euler_rates_fixed(seq, a, x, out, n, o);
    case Which::rates_body: return batch::euler_rates_from_angular_velocity_body(seq, a, x, tol, out, n, o);
    case Which::rates_fixed: return batch::euler_rates_from_angular_velocity_fixed(seq, a, x, tol, out, n, o);
  }
  return {};
}

constexpr Which all_maps[] = {Which::velocity_body, Which::velocity_fixed, Which::rates_body, Which::rates_fixed};

TEST(ElementBatchRates, EveryElementIsTheScalarApisAnswerBitForBit) {
  const std::size_t n = 60;
  const double tol = rotkit::euler_rate_lock_tolerance<double>();
  for (const rotkit::EulerSequence& seq : rotkit::EulerSequence::all()) {
    std::vector<double> a, v;
    inputs(seq, a, v, n);
    for (Which w : all_maps) {
      SCOPED_TRACE(seq.to_string() + " map " + std::to_string(static_cast<int>(w)));
      std::vector<double> out(3 * n), want(3 * n);
      std::vector<std::uint8_t> status(n, 255);
      std::vector<Status> expected(n);
      batch::Options o;
      o.status = status.data();
      const batch::Report r = run(w, seq, a.data(), v.data(), tol, out.data(), n, o);
      for (std::size_t i = 0; i < n; ++i) {
        expected[i] = scalar(w, seq, &a[3 * i], &v[3 * i], tol, &want[3 * i]);
        expect_element(i, expected[i], status[i], &out[3 * i], &want[3 * i], 3);
      }
      expect_report(r, expected);
      EXPECT_EQ(r.gimbal_lock, 0u);
    }
  }
}

TEST(ElementBatchRates, EachRefusalHasItsStatus) {
  // ZYX: the middle angle's lock is ±90° (CONVENTIONS §2).
  const rotkit::EulerSequence seq("ZYX");
  const double a[] = {0, M_PI / 2, 0, 0, M_PI / 2 - 1e-7, 0, 0, 0.2, 0, qnan, 0, 0};
  const double w[] = {0, 0, 1, 1e308, 0, 1e308, 0, 0, 1, 1, 2, 3};
  for (Which m : {Which::rates_body, Which::rates_fixed}) {
    double out[12];
    std::uint8_t status[4];
    batch::Options o;
    o.status = status;
    const batch::Report r = run(m, seq, a, w, rotkit::euler_rate_lock_tolerance<double>(), out, 4, o);
    EXPECT_EQ(status[0], 14);  // singular: at gimbal lock
    EXPECT_EQ(status[1], 13);  // overflow: near the lock, huge w
    EXPECT_EQ(status[2], 0);
    EXPECT_EQ(status[3], 4);  // non_finite
    EXPECT_EQ(r.invalid, 3u);
    EXPECT_EQ(r.first_invalid, 0u);
  }
  const double big[] = {1.7e308, 0, 1.7e308};
  const double mid[] = {0, -1.5, 0};
  double out[3];
  std::uint8_t s = 0;
  batch::Options o;
  o.status = &s;
  (void)batch::angular_velocity_from_euler_rates_body(seq, mid, big, out, 1, o);
  EXPECT_EQ(s, 13);  // the forward map's overflow (the scalar API's invalid_input)
  EXPECT_TRUE(all_nan(out, 3));
}

TEST(ElementBatchRates, ABadToleranceOrANullArrayIsRefusedBeforeAnyWork) {
  const rotkit::EulerSequence seq("xyz");
  const double a[] = {0.1, 0.2, 0.3}, w[] = {1, 2, 3};
  for (double tol : {qnan, -1e-3, -inf, inf, -1e-300}) {
    double out[3] = {7, 7, 7};
    std::uint8_t s = 99;
    batch::Options o;
    o.status = &s;
    EXPECT_THROW(batch::euler_rates_from_angular_velocity_body(seq, a, w, tol, out, 1, o), rotkit::invalid_input);
    EXPECT_THROW(batch::euler_rates_from_angular_velocity_fixed(seq, a, w, tol, out, 1, o), rotkit::invalid_input);
    EXPECT_EQ(out[0], 7);
    EXPECT_EQ(s, 99);
  }
  try {
    (void)batch::euler_rates_from_angular_velocity_body(seq, a, w, qnan, nullptr, 0);
    ADD_FAILURE() << "a NaN tolerance is refused even for no elements";
  } catch (const rotkit::invalid_input& e) {
    EXPECT_NE(std::string(e.what()).find("gimbal-lock tolerance"), std::string::npos) << e.what();
  }
  double out[3];
  EXPECT_THROW(batch::angular_velocity_from_euler_rates_fixed(seq, nullptr, w, out, 1), rotkit::invalid_input);
  EXPECT_THROW(batch::angular_velocity_from_euler_rates_body(seq, a, w, nullptr, 1), rotkit::invalid_input);
  EXPECT_NO_THROW(batch::angular_velocity_from_euler_rates_body(seq, nullptr, nullptr, nullptr, 0));
}

TEST(ElementBatchRates, TwoThreadsGiveTheSameResults) {
  const std::size_t n = 40000;
  const rotkit::EulerSequence seq("ZXZ");
  std::vector<double> a, v;
  inputs(seq, a, v, n);
  for (Which w : all_maps) {
    std::vector<double> one(3 * n), two(3 * n);
    std::vector<std::uint8_t> s1(n), s2(n);
    batch::Options o1, o2;
    o1.status = s1.data();
    o2.status = s2.data();
    o2.threads = 2;
    const batch::Report r1 = run(w, seq, a.data(), v.data(), 1e-8, one.data(), n, o1);
    const batch::Report r2 = run(w, seq, a.data(), v.data(), 1e-8, two.data(), n, o2);
    EXPECT_EQ(std::memcmp(one.data(), two.data(), one.size() * sizeof(double)), 0);
    EXPECT_EQ(s1, s2);
    EXPECT_EQ(r1.invalid, r2.invalid);
    EXPECT_EQ(r1.first_invalid, r2.first_invalid);
    EXPECT_GT(r1.invalid, 0u);
  }
}

}  // namespace
