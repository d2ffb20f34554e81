// batch::convert (rotkit/batch.hpp): arrays of any representation of the table, each element
// exactly as the conversion engine (conversion.hpp: try_read_rotation / try_write_rotation)
// converts it — every pair of formats, in radians and degrees, with and without the repairs
// (normalize, project) and both lock policies; refused elements (the same ConversionStatus,
// NaN outputs, the Report's counts); tails of the engine's blocks; threads.
//
// Bit for bit on the scalar tier (ROTKIT_SIMD=scalar) for every pair; on the SIMD tiers the
// pairs the lane operations compute agree to within their last-bit differences (as rotations:
// the same status and lock flag, and matrices within 1e-12), the others bit for bit.
// The suite is named Batch* so that ctest runs it once per ROTKIT_SIMD cap (tests/CMakeLists.txt).
//
// Conventions: CONVENTIONS.md §2 (Euler sequences, gimbal lock), §4 (canonical quaternions),
// §5 (rotation vectors, |r| <= π), §6 (bad input: per-element refusal, nothing silently wrong).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <rotkit/batch.hpp>
#include <rotkit/rotkit.hpp>

namespace {

using namespace rotkit;
using Status = ConversionStatus;

const double nan = std::numeric_limits<double>::quiet_NaN();
const double inf = std::numeric_limits<double>::infinity();

bool scalar_tier() { return std::strcmp(batch::simd_level(), "scalar") == 0; }

/// The formats: the whole table (24 Euler sequences, rpy, quaternions, matrix, rotvec,
/// axis-angle, mrp, gibbs).
const std::vector<Representation>& formats() {
  static const std::vector<Representation> all = Representation::all();
  return all;
}

/// One element's expected result, from the conversion engine itself.
struct Expected {
  Status status = Status::ok;
  bool lock = false;
  std::vector<double> values;
};

Expected expected(const Representation& in, const double* v, const Representation& out, const ConversionOptions& c) {
  Expected e;
  ConvertedRotation<double> rot;
  ConversionReport<double> report;
  e.values.assign(static_cast<std::size_t>(out.value_count()), nan);
  e.status = try_read_rotation(in, v, static_cast<std::size_t>(in.value_count()), c, rot, report);
  if (e.status != Status::ok) return e;
  RepresentationValues<double> res;
  e.status = try_write_rotation(out, rot, c, res);
  if (e.status != Status::ok) return e;
  for (int k = 0; k < out.value_count(); ++k) e.values[static_cast<std::size_t>(k)] = res.values[static_cast<std::size_t>(k)];
  e.lock = res.gimbal_lock;
  return e;
}

/// The values of rotation q in `f` (radians or degrees as `deg`), through the conversion engine.
std::vector<double> values_of(const UnitQuaterniond& q, const Representation& f, bool deg) {
  const Representation wxyz = Representation::of(RepresentationKind::quat_wxyz);
  const Eigen::Vector4d c = q.coeffs_wxyz();
  ConversionOptions o;
  o.degrees = deg;
  std::vector<double> v = {c[0], c[1], c[2], c[3]};
  ConvertedRotation<double> rot;
  ConversionReport<double> report;
  EXPECT_EQ(try_read_rotation(wxyz, v.data(), 4, ConversionOptions{}, rot, report), Status::ok);
  RepresentationValues<double> res;
  if (try_write_rotation(f, rot, o, res) != Status::ok) return {};  // gibbs at 180°
  std::vector<double> values;
  for (int k = 0; k < res.count; ++k) values.push_back(res.values[static_cast<std::size_t>(k)]);
  return values;
}

/// Inputs in format `in`: random rotations, the identity, turns by 180°, rotations at the
/// gimbal lock of ZYX and ZXZ, tiny ones; and values the engine must refuse or repair: NaN,
/// Inf, zeros, 1e308 (overflow; a quaternion whose norm is no double), scaled by 2 and by
/// 1 + 1e-15, 7 and 1e5 (non-unit quaternions and axes, non-orthonormal matrices, rotation
/// vectors longer than a turn), negated (a reflection), 1e25 (a rotation vector in degrees too
/// long to reduce).
std::vector<double> inputs(const Representation& in, bool deg, std::size_t& count) {
  std::vector<UnitQuaterniond> qs = {UnitQuaterniond()};
  UniformRotationSampler sampler(7);
  for (int k = 0; k < 24; ++k) qs.push_back(sampler.quaternion());
  for (const Eigen::Vector3d& axis : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 2, 3).normalized()})
    qs.push_back(UnitQuaterniond::from_axis_angle(axis, pi<double>()));
  qs.push_back(euler_to_quaternion(sequences::ZYX, Eigen::Vector3d(0.3, pi<double>() / 2, 0.2)));
  qs.push_back(euler_to_quaternion(EulerSequence("ZXZ"), Eigen::Vector3d(0.3, 0, 0.2)));
  qs.push_back(euler_to_quaternion(EulerSequence("ZXZ"), Eigen::Vector3d(0.3, pi<double>(), -0.2)));
  qs.push_back(UnitQuaterniond::from_rotation_vector(Eigen::Vector3d(1e-300, -2e-300, 0)));
  const std::size_t w = static_cast<std::size_t>(in.value_count());
  std::vector<double> out;
  std::vector<double> some;
  for (const UnitQuaterniond& q : qs) {
    const std::vector<double> v = values_of(q, in, deg);
    if (v.empty()) continue;
    out.insert(out.end(), v.begin(), v.end());
    if (some.empty() && q.angle() > 0.5) some = v;
  }
  const auto add = [&](std::vector<double> v) { out.insert(out.end(), v.begin(), v.end()); };
  const auto scaled = [&](double s) {
    std::vector<double> v = some;
    for (double& x : v) x *= s;
    return v;
  };
  add(std::vector<double>(w, nan));
  std::vector<double> one_nan = some;
  one_nan[w - 1] = nan;
  add(one_nan);
  std::vector<double> one_inf = some;
  one_inf[0] = -inf;
  add(one_inf);
  add(std::vector<double>(w, 0.0));
  add(std::vector<double>(w, 1e308));
  add(std::vector<double>(w, -1.7976931348623157e308));
  add(scaled(2));
  add(scaled(1 + 1e-15));
  add(scaled(-1));
  add(scaled(7));
  add(scaled(1e5));  // a rotation vector in degrees longer than 360°: reduced by its length
  add(scaled(1e25));
  add(scaled(1e-200));
  count = out.size() / w;
  return out;
}

/// The option sets that apply to `in` (check_request), each in radians and degrees.
std::vector<ConversionOptions> option_sets(const Representation& in) {
  std::vector<ConversionOptions> out;
  for (const bool deg : {false, true})
    for (const GimbalLockPolicy p : {GimbalLockPolicy::zero_first, GimbalLockPolicy::zero_third}) {
      out.push_back({deg, false, false, p});
      if (in.is_quaternion() || in.kind() == RepresentationKind::axis_angle) out.push_back({deg, true, false, p});
      if (in.kind() == RepresentationKind::matrix) out.push_back({deg, false, true, p});
    }
  return out;
}

/// Same bits (NaN equal to NaN).
bool same_bits(double a, double b) { return (std::isnan(a) && std::isnan(b)) || std::memcmp(&a, &b, sizeof a) == 0; }

/// The matrix of values `v` in `f` (for comparing rotations on the SIMD tiers).
Eigen::Matrix3d matrix_of(const Representation& f, const double* v, const ConversionOptions& c) {
  ConvertedRotation<double> rot;
  ConversionReport<double> report;
  ConversionOptions o = c;
  o.project = false;
  o.normalize = f.is_quaternion() || f.kind() == RepresentationKind::axis_angle;
  if (try_read_rotation(f, v, static_cast<std::size_t>(f.value_count()), o, rot, report) != Status::ok)
    return Eigen::Matrix3d::Constant(nan);
  return rot.R_AB.matrix();
}

/// Runs batch::convert on `values` and checks every element against the conversion engine.
/// Returns the number of elements refused.
std::size_t check_pair(const Representation& in, const std::vector<double>& values, std::size_t n,
                       const Representation& out, const ConversionOptions& c, unsigned threads = 1) {
  const std::size_t wi = static_cast<std::size_t>(in.value_count()), wo = static_cast<std::size_t>(out.value_count());
  std::vector<double> got(n * wo, 12345.0);
  std::vector<std::uint8_t> status(n, 77), lock(n, 77);
  batch::Options o;
  o.threads = threads;
  o.status = status.data();
  o.gimbal_lock = lock.data();
  const batch::Report r = batch::convert(in, values.data(), out, got.data(), n, c, o);
  const std::string what = in.name() + " -> " + out.name() + (c.degrees ? " deg" : "") +
                           (c.normalize ? " normalize" : "") + (c.project ? " project" : "") +
                           (c.policy == GimbalLockPolicy::zero_third ? " zero-third" : "");
  // On the SIMD tiers, Euler angles and rotation vectors reach an Euler output through a
  // quaternion rounded by the lanes, so a rotation at the edge of the lock tolerance may be
  // flagged on one tier and not on another (the angles are the same rotation either way).
  const bool two_steps = (in.kind() == RepresentationKind::euler || in.kind() == RepresentationKind::rotvec) &&
                         out.kind() == RepresentationKind::euler;
  const bool same_locks = scalar_tier() || !two_steps;
  std::size_t refused = 0, locked = 0, first = SIZE_MAX;
  for (std::size_t i = 0; i < n; ++i) {
    const Expected e = expected(in, &values[i * wi], out, c);
    EXPECT_EQ(static_cast<int>(status[i]), static_cast<int>(e.status)) << what << ", element " << i;
    if (same_locks) {
      EXPECT_EQ(lock[i] != 0, e.lock) << what << ", element " << i;
    }
    if (e.status != Status::ok) {
      ++refused;
      if (first == SIZE_MAX) first = i;
    }
    locked += e.lock ? 1 : 0;
    bool equal = true;
    for (std::size_t k = 0; k < wo; ++k) equal = equal && same_bits(got[i * wo + k], e.values[k]);
    if (equal) continue;
    if (!scalar_tier() && e.status == Status::ok && status[i] == 0) {
      const Eigen::Matrix3d a = matrix_of(out, &got[i * wo], c), b = matrix_of(out, e.values.data(), c);
      EXPECT_LE((a - b).cwiseAbs().maxCoeff(), 1e-12) << what << ", element " << i << " (as rotations)";
      continue;
    }
    for (std::size_t k = 0; k < wo; ++k)
      EXPECT_TRUE(same_bits(got[i * wo + k], e.values[k]))
          << what << ", element " << i << ", value " << k << ": " << got[i * wo + k] << " vs " << e.values[k];
  }
  EXPECT_EQ(r.invalid, refused) << what;
  if (same_locks) {
    EXPECT_EQ(r.gimbal_lock, locked) << what;
  }
  EXPECT_EQ(r.first_invalid, first) << what;
  return refused;
}

TEST(BatchConvert, EveryPairAsTheConversionEngine) {
  std::size_t pairs = 0, refused = 0, elements = 0;
  for (const Representation& in : formats()) {
    for (const ConversionOptions& c : option_sets(in)) {
      std::size_t n = 0;
      const std::vector<double> v = inputs(in, c.degrees, n);
      for (const Representation& out : formats()) {
        refused += check_pair(in, v, n, out, c);
        elements += n;
        ++pairs;
      }
    }
  }
  std::printf("[ batch    ] simd_level=%s convert: %zu calls, %zu elements (%zu refused)\n", batch::simd_level(), pairs,
              elements, refused);
  EXPECT_GT(refused, 0u);
}

TEST(BatchConvert, StatusesOfTheRefusals) {
  // The reasons the lanes and the conversion engine could disagree on, named.
  const Representation q = Representation::from_name("quat-wxyz"), rv = Representation::from_name("rotvec");
  const Representation e = Representation::from_name("euler-ZYX"), m = Representation::from_name("matrix");
  const Representation g = Representation::from_name("gibbs");
  const auto status_of = [](const Representation& in, std::vector<double> v, const Representation& out,
                            ConversionOptions c) {
    std::vector<double> got(static_cast<std::size_t>(out.value_count()));
    std::uint8_t s = 0;
    batch::Options o;
    o.status = &s;
    batch::convert(in, v.data(), out, got.data(), 1, c, o);
    for (const double x : got) EXPECT_EQ(s != 0, std::isnan(x)) << in.name() << " -> " << out.name();
    return static_cast<Status>(s);
  };
  const double big = 1.7976931348623157e308;
  EXPECT_EQ(status_of(q, {big, big, big, big}, m, {false, true, false, {}}), Status::norm_overflow);
  EXPECT_EQ(status_of(q, {big, big, big, big}, e, {false, true, false, {}}), Status::norm_overflow);
  EXPECT_EQ(status_of(q, {1e300, 1e300, 0, 0}, e, {false, true, false, {}}), Status::ok);
  EXPECT_EQ(status_of(q, {0, 0, 0, 0}, e, {false, true, false, {}}), Status::zero_quaternion);
  EXPECT_EQ(status_of(q, {2, 0, 0, 0}, rv, {}), Status::non_unit_quaternion);
  EXPECT_EQ(status_of(rv, {1e25, 0, 1e25}, q, {true, false, false, {}}), Status::overflow);
  EXPECT_EQ(status_of(rv, {1e25, 0, 1e25}, m, {true, false, false, {}}), Status::overflow);
  EXPECT_EQ(status_of(rv, {1e308, 1e308, 0}, e, {}), Status::overflow);
  EXPECT_EQ(status_of(e, {nan, 0, 0}, q, {true, false, false, {}}), Status::non_finite);
  EXPECT_EQ(status_of(m, {-1, 0, 0, 0, 1, 0, 0, 0, 1}, e, {}), Status::reflection);
  EXPECT_EQ(status_of(m, {2, 0, 0, 0, 1, 0, 0, 0, 1}, q, {}), Status::not_a_rotation);
  EXPECT_EQ(status_of(q, {0, 1, 0, 0}, g, {}), Status::singular);  // a half turn
  EXPECT_EQ(status_of(e, {0, 0, pi<double>()}, g, {}), Status::ok);   // cos(π/2) = 6e-17: finite
}

TEST(BatchConvert, BlockTailsAndThreads) {
  // More elements than one block and than one thread's share, with refusals scattered.
  const Representation in = Representation::from_name("euler-ZXZ"), outs[] = {Representation::from_name("quat-xyzw"),
                                                                               Representation::from_name("rotvec"),
                                                                               Representation::from_name("rpy"),
                                                                               Representation::from_name("euler-ZXZ")};
  const std::size_t n = 40000 + 77;
  std::vector<double> v(3 * n);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-400, 400);
  for (double& x : v) x = u(rng);
  for (std::size_t i = 5; i < n; i += 997) v[3 * i + i % 3] = nan;
  for (std::size_t i = 300; i < n; i += 4099) v[3 * i + 1] = 0;  // at the lock
  const ConversionOptions c{true, false, false, GimbalLockPolicy::zero_third};
  for (const Representation& out : outs) {
    for (const std::size_t m : {std::size_t(1), std::size_t(255), std::size_t(256), std::size_t(257), n})
      check_pair(in, v, m, out, c, m == n ? 2 : 1);
    const std::size_t wo = static_cast<std::size_t>(out.value_count());
    std::vector<double> one(n * wo), two(n * wo);
    std::vector<std::uint8_t> s1(n), s2(n), l1(n), l2(n);
    batch::Options o1, o2;
    o1.status = s1.data();
    o1.gimbal_lock = l1.data();
    o2 = o1;
    o2.status = s2.data();
    o2.gimbal_lock = l2.data();
    o2.threads = 2;
    const batch::Report r1 = batch::convert(in, v.data(), out, one.data(), n, c, o1);
    const batch::Report r2 = batch::convert(in, v.data(), out, two.data(), n, c, o2);
    EXPECT_EQ(r1.invalid, r2.invalid);
    EXPECT_EQ(r1.gimbal_lock, r2.gimbal_lock);
    EXPECT_EQ(r1.first_invalid, r2.first_invalid);
    EXPECT_EQ(r1.first_invalid, 5u);
    if (out.kind() == RepresentationKind::euler) {
      EXPECT_GT(r1.gimbal_lock, 0u);
    }
    EXPECT_EQ(s1, s2);
    EXPECT_EQ(l1, l2);
    for (std::size_t k = 0; k < n * wo; ++k) ASSERT_TRUE(same_bits(one[k], two[k])) << out.name() << " " << k;
  }
}

TEST(BatchConvert, WithoutStatusOrLockArrays) {
  const Representation in = Representation::from_name("quat-xyzw"), out = Representation::from_name("euler-YXY");
  const std::vector<double> v = {0, 0, 0, 1, nan, 0, 0, 1, 0, 1, 0, 0};
  std::vector<double> got(9);
  const batch::Report r = batch::convert(in, v.data(), out, got.data(), 3, ConversionOptions{});
  EXPECT_EQ(r.invalid, 1u);
  EXPECT_EQ(r.first_invalid, 1u);
  EXPECT_EQ(r.gimbal_lock, 2u);  // the identity and a turn about y: YXY's middle angle is 0
  EXPECT_TRUE(std::isnan(got[3]) && std::isnan(got[4]) && std::isnan(got[5]));
  EXPECT_EQ(batch::convert(in, nullptr, out, nullptr, 0, ConversionOptions{}).invalid, 0u);
}

TEST(BatchConvert, RequestErrorsBeforeAnyWork) {
  const Representation e = Representation::from_name("euler-ZYX"), q = Representation::from_name("quat-wxyz");
  std::vector<double> v = {0.1, 0.2, 0.3}, out(4, 7.0);
  try {
    batch::convert(e, v.data(), q, out.data(), 1, ConversionOptions{false, true, false, {}});
    FAIL() << "normalize for Euler input was accepted";
  } catch (const conversion_error& x) {
    EXPECT_EQ(x.status(), Status::normalize_not_applicable);
    EXPECT_EQ(x.function(), "batch::convert");
    EXPECT_NE(x.message().find("--normalize applies to quaternion and axis-angle input only"), std::string::npos)
        << x.message();
  }
  EXPECT_THROW(batch::convert(e, v.data(), q, out.data(), 1, ConversionOptions{false, false, true, {}}),
               conversion_error);
  EXPECT_THROW(batch::convert(e, nullptr, q, out.data(), 1, ConversionOptions{}), invalid_input);
  EXPECT_THROW(batch::convert(e, v.data(), q, nullptr, 1, ConversionOptions{}), invalid_input);
  EXPECT_EQ(out, std::vector<double>(4, 7.0));
}

}  // namespace
