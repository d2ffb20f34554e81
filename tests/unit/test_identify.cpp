// identify (rotkit/identify.hpp) and the input modifiers (rotkit/input_modifiers.hpp):
// CONVENTIONS §5b (inverse, angles by axis, JPL, negated angles, residual), §2 (Euler
// sequences, intrinsic/extrinsic, gimbal lock), §4 (quaternion orders), §1 (R_AB, R_BA = R_ABᵀ).
//
// The data are generated independently of identify's reading: Euler angles through
// euler_to_rotation_matrix, JPL quaternions through the JPL matrix formula of §5b, frames as
// products with the signed permutation matrices, and then identify() must find the hypothesis
// that generated them — in the winning class (class 0), whose other members must read fresh data
// of the same hypothesis the same (provably equivalent), and whose size is the one the table of
// always-equivalent hypotheses (docs/identify.md) predicts.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <rotkit/identify.hpp>
#include <rotkit/input_modifiers.hpp>
#include <rotkit/rotkit.hpp>

namespace {

using namespace rotkit;
using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr double kPi = 3.141592653589793238462643383279502884;

// ---- independent generators ----------------------------------------------------------------

struct Data {
  std::vector<double> known;    // n × 9 row-major R_AB
  std::vector<double> unknown;  // n × value_count
  std::size_t n = 0;
};

Matrix3d perm(const FramePermutation& p) {
  const std::array<int, 9> m = p.matrix();
  Matrix3d P;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) P(i, j) = m[static_cast<std::size_t>(3 * i + j)];
  return P;
}

void push_matrix(std::vector<double>& out, const Matrix3d& R) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out.push_back(R(i, j));
}

// The rotation the unknown values describe, R_u (what the unknown program meant), turned into
// the known R_AB = P_world · (inverse ? R_uᵀ : R_u) · P_bodyᵀ.
Matrix3d known_of(const IdentifyHypothesis& h, const Matrix3d& described) {
  const Matrix3d Ru = h.inverse ? Matrix3d(described.transpose()) : described;
  return perm(h.world) * Ru * perm(h.body).transpose();
}

// Random angles in the canonical ranges of `seq` (CONVENTIONS §2), away from the lock.
Vector3d random_angles(const EulerSequence& seq, std::mt19937_64& g) {
  std::uniform_real_distribution<double> outer(-3.0, 3.0), tb(-1.4, 1.4), pe(0.2, 2.9);
  return Vector3d(outer(g), seq.is_proper_euler() ? pe(g) : tb(g), outer(g));
}

// JPL: C(q) = (2q₄² − 1)I − 2q₄[q×] + 2qqᵀ (CONVENTIONS §5b), written out here.
Matrix3d jpl_matrix(double qx, double qy, double qz, double q4) {
  const Vector3d v(qx, qy, qz);
  Matrix3d cross;
  cross << 0, -qz, qy, qz, 0, -qx, -qy, qx, 0;
  return (2 * q4 * q4 - 1) * Matrix3d::Identity() - 2 * q4 * cross + 2 * v * v.transpose();
}

Data generate(const IdentifyHypothesis& h, std::size_t n, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  UniformRotationSampler sampler(seed);
  Data d;
  d.n = n;
  for (std::size_t i = 0; i < n; ++i) {
    Matrix3d described;
    switch (h.family) {
      case IdentifyFamily::euler: {
        const Vector3d a = random_angles(h.sequence, g);
        described = euler_to_rotation_matrix(h.sequence, a).matrix();
        double v[3];
        for (int k = 0; k < 3; ++k) v[h.by_axis ? h.sequence.axis(k) : k] = a[k];
        for (double x : v) d.unknown.push_back(h.degrees ? x * 180 / kPi : x);
        break;
      }
      case IdentifyFamily::quat: {
        const UnitQuaternion<double> q = sampler.quaternion();
        // Hamilton: R_H(q); JPL: C(q) of the same four numbers.
        described = h.jpl ? jpl_matrix(q.x(), q.y(), q.z(), q.w()) : q.to_rotation_matrix().matrix();
        if (h.quat_order == batch::QuatOrder::wxyz)
          d.unknown.insert(d.unknown.end(), {q.w(), q.x(), q.y(), q.z()});
        else
          d.unknown.insert(d.unknown.end(), {q.x(), q.y(), q.z(), q.w()});
        break;
      }
      case IdentifyFamily::matrix: {
        described = sampler.quaternion().to_rotation_matrix().matrix();
        push_matrix(d.unknown, h.column_major ? Matrix3d(described.transpose()) : described);
        break;
      }
      case IdentifyFamily::rotvec: {
        const UnitQuaternion<double> q = sampler.quaternion();
        described = q.to_rotation_matrix().matrix();
        const Vector3d r = q.to_rotation_vector() * (h.degrees ? 180 / kPi : 1.0);
        d.unknown.insert(d.unknown.end(), {r[0], r[1], r[2]});
        break;
      }
      case IdentifyFamily::axis_angle: {
        const UnitQuaternion<double> q = sampler.quaternion();
        described = q.to_rotation_matrix().matrix();
        const Vector3d r = q.to_rotation_vector();
        const Vector3d axis = r.normalized();
        const double angle = r.norm() * (h.degrees ? 180 / kPi : 1.0);
        if (h.angle_first)
          d.unknown.insert(d.unknown.end(), {angle, axis[0], axis[1], axis[2]});
        else
          d.unknown.insert(d.unknown.end(), {axis[0], axis[1], axis[2], angle});
        break;
      }
    }
    push_matrix(d.known, known_of(h, described));
  }
  return d;
}

IdentifyResult run(const Data& d, IdentifyFamily f, IdentifyOptions o = {}) {
  return identify(Representation::of(RepresentationKind::matrix), d.known.data(), d.unknown.data(), d.n, f, o);
}

// Max angle between the known rotations and the data read under h.
double residual_of(const IdentifyHypothesis& h, const Data& d) {
  std::vector<double> R(9 * d.n);
  read_under_hypothesis(h, d.unknown.data(), R.data(), d.n);
  double worst = 0;
  for (std::size_t i = 0; i < d.n; ++i) {
    Matrix3d A, B;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        A(r, c) = d.known[9 * i + static_cast<std::size_t>(3 * r + c)];
        B(r, c) = R[9 * i + static_cast<std::size_t>(3 * r + c)];
      }
    if (!B.allFinite()) return INFINITY;
    const double c = std::clamp(((A.transpose() * B).trace() - 1) / 2, -1.0, 1.0);
    const double s = (A.transpose() * B - B.transpose() * A).norm() / (2 * std::sqrt(2.0));
    worst = std::max(worst, std::atan2(s, c));
  }
  return worst;
}

// The size of the class of always-equivalent hypotheses of h (docs/identify.md's table):
// quat: Hamilton ≡ JPL of the inverse (2); matrix: row-major ≡ column-major of the inverse (2);
// euler: written xyz ≡ by-axis xyz ≡ by-axis ZYX (3), written XYZ ≡ by-axis XYZ ≡ by-axis zyx
// (3), by-axis ABC ≡ by-axis cba (2), other written orders alone; rotvec, axis-angle alone.
std::size_t expected_class_size(const IdentifyHypothesis& h) {
  switch (h.family) {
    case IdentifyFamily::quat:
    case IdentifyFamily::matrix: return 2;
    case IdentifyFamily::rotvec:
    case IdentifyFamily::axis_angle: return 1;
    case IdentifyFamily::euler: {
      const std::string s = h.sequence.to_string();
      const bool xyz_group = s == "xyz" || s == "XYZ" || (h.by_axis && (s == "ZYX" || s == "zyx"));
      if (xyz_group) return 3;
      return h.by_axis ? 2 : 1;
    }
  }
  return 0;
}

// The true hypothesis is in the winning class (0), which holds only hypotheses that read fresh
// data of the true hypothesis the same, and as many as the table predicts.
void expect_identified(const IdentifyHypothesis& truth, const IdentifyResult& r, bool check_size = true) {
  SCOPED_TRACE("truth: " + truth.words());
  ASSERT_TRUE(r.fits()) << r.summary;
  const IdentifyCandidate* found = nullptr;
  for (const IdentifyCandidate& c : r.candidates)
    if (c.hypothesis == truth) found = &c;
  ASSERT_NE(found, nullptr) << r.summary;
  EXPECT_TRUE(found->consistent);
  EXPECT_EQ(found->class_id, 0) << r.summary;
  EXPECT_LE(found->residual, found->tolerance);
  EXPECT_EQ(found->tolerance, found->hypothesis.degrees ? r.tolerance.degrees : r.tolerance.radians);
  const Data fresh = generate(truth, 5, 987654321);
  std::size_t members = 0;
  for (const IdentifyCandidate& c : r.candidates)
    if (c.class_id == 0) {
      ++members;
      EXPECT_LT(residual_of(c.hypothesis, fresh), 1e-9) << "not equivalent: " << c.words;
    }
  if (check_size) {
    EXPECT_EQ(members, expected_class_size(truth)) << r.classes[0].words;
  }
}

// ---- input modifiers (CONVENTIONS §5b) -----------------------------------------------------

Matrix3d read_matrix(const Representation& in, const double* v, bool degrees = false) {
  ConversionOptions o;
  o.degrees = degrees;
  o.normalize = in.is_quaternion() || in.kind() == RepresentationKind::axis_angle;
  ConvertedRotation<double> rot;
  ConversionReport<double> rep;
  EXPECT_EQ(try_read_rotation(in, v, static_cast<std::size_t>(in.value_count()), o, rot, rep), ConversionStatus::ok);
  return rot.R_AB.matrix();
}

TEST(InputModifiers, InverseOfEveryFormatIsTheTranspose) {
  const std::vector<std::pair<std::string, std::vector<double>>> cases = {
      {"matrix", {}},
      {"quat-wxyz", {0.5, 0.1, -0.7, 0.3}},
      {"quat-xyzw", {0.1, -0.7, 0.3, 0.5}},
      {"rotvec", {0.3, -1.2, 0.8}},
      {"axis-angle", {0.48, -0.6, 0.64, 2.1}},
      {"mrp", {0.2, -0.3, 0.1}},
      {"gibbs", {0.2, -0.9, 0.4}},
      {"rpy", {0.3, -0.4, 1.1}},
      {"euler-ZYX", {0.3, -0.4, 1.1}},
      {"euler-xzx", {0.3, 1.4, -2.1}},
  };
  for (auto [name, v] : cases) {
    SCOPED_TRACE(name);
    const Representation in = Representation::from_name(name);
    if (name == "matrix") {
      const Matrix3d R = euler_to_rotation_matrix(EulerSequence("ZYX"), Vector3d(0.3, -0.4, 1.1)).matrix();
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) v.push_back(R(i, j));
    }
    if (in.is_quaternion()) {
      double s = 0;
      for (double x : v) s += x * x;
      for (double& x : v) x /= std::sqrt(s);
    }
    InputModifiers m;
    m.inverse = true;
    std::vector<double> out(v.size());
    const ModifiedInput mi = apply_input_modifiers(in, m, v.data(), out.data());
    ASSERT_EQ(mi.status, InputModifierStatus::ok);
    const Matrix3d plain = read_matrix(in, v.data()), inv = read_matrix(mi.representation, out.data());
    EXPECT_LT((plain.transpose() - inv).norm(), 1e-14);
  }
}

TEST(InputModifiers, AnglesByAxisAndJpl) {
  // three.js Euler(x, y, z, 'ZYX'): the values are about x, y, z; rotkit's order is Z, Y, X.
  const double by_axis[3] = {0.1, 0.2, 0.3};
  InputModifiers m;
  m.angles_by_axis = true;
  double out[3];
  const ModifiedInput mi = apply_input_modifiers(Representation::from_name("euler-ZYX"), m, by_axis, out);
  ASSERT_EQ(mi.status, InputModifierStatus::ok);
  EXPECT_EQ(out[0], 0.3);
  EXPECT_EQ(out[1], 0.2);
  EXPECT_EQ(out[2], 0.1);
  EXPECT_EQ(mi.source_index[0], 2);
  // Proper Euler and rpy have no by-axis order; JPL only for quaternions.
  EXPECT_EQ(apply_input_modifiers(Representation::from_name("euler-ZXZ"), m, by_axis, out).status,
            InputModifierStatus::by_axis_not_tait_bryan);
  EXPECT_EQ(apply_input_modifiers(Representation::from_name("rpy"), m, by_axis, out).status,
            InputModifierStatus::by_axis_not_euler);
  EXPECT_NE(input_modifier_message(Representation::from_name("euler-ZXZ"), InputModifierStatus::by_axis_not_tait_bryan)
                .find("proper-Euler"),
            std::string::npos);
  InputModifiers j;
  j.jpl = true;
  const double nine[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  double nine_out[9];
  EXPECT_EQ(apply_input_modifiers(Representation::from_name("matrix"), j, nine, nine_out).status,
            InputModifierStatus::jpl_not_quaternion);
  // JPL ≡ Hamilton of the inverse: C(q) = R_H(q)ᵀ; JPL with inverse reads as Hamilton.
  const double q[4] = {0.5, 0.5, -0.5, 0.5};  // wxyz
  double jq[4];
  const ModifiedInput mj = apply_input_modifiers(Representation::from_name("quat-wxyz"), j, q, jq);
  EXPECT_LT((read_matrix(mj.representation, jq) - jpl_matrix(q[1], q[2], q[3], q[0])).norm(), 1e-15);
  j.inverse = true;
  apply_input_modifiers(Representation::from_name("quat-wxyz"), j, q, jq);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(jq[k], q[k]);
}

TEST(InputModifiers, NegatedAnglesAreTheInverseOfTheCaseFlippedSequence) {
  // CONVENTIONS §5b: euler-ZYX(−a, −b, −c) = inverse of euler-zyx(a, b, c).
  const double a[3] = {0.4, -0.9, 2.2}, neg[3] = {-0.4, 0.9, -2.2};
  InputModifiers m;
  m.inverse = true;
  double out[3];
  const ModifiedInput mi = apply_input_modifiers(Representation::from_name("euler-zyx"), m, a, out);
  EXPECT_EQ(mi.representation.name(), "euler-ZYX");
  for (int k = 0; k < 3; ++k) EXPECT_EQ(out[k], neg[k]);
}

// ---- every hypothesis, N = 1, 3, 100 ---------------------------------------------------------

TEST(Identify, EveryEulerHypothesis) {
  std::uint64_t seed = 1;
  for (const IdentifyHypothesis& h : identify_hypotheses(IdentifyFamily::euler))
    for (std::size_t n : {1u, 3u, 100u}) {
      const Data d = generate(h, n, seed++);
      IdentifyOptions o;
      o.threads = n == 100 ? 2 : 1;  // results do not depend on the threads
      const IdentifyResult r = run(d, IdentifyFamily::euler, o);
      expect_identified(h, r);
      EXPECT_FALSE(r.ambiguous) << r.summary;
    }
}

TEST(Identify, EveryQuaternionMatrixRotvecAxisAngleHypothesis) {
  std::uint64_t seed = 1000;
  for (IdentifyFamily f :
       {IdentifyFamily::quat, IdentifyFamily::matrix, IdentifyFamily::rotvec, IdentifyFamily::axis_angle})
    for (const IdentifyHypothesis& h : identify_hypotheses(f))
      for (std::size_t n : {1u, 3u, 100u}) {
        const Data d = generate(h, n, seed++);
        const IdentifyResult r = run(d, f);
        expect_identified(h, r);
        EXPECT_FALSE(r.ambiguous) << r.summary;
      }
}

TEST(Identify, ClassesNameOneFactOnce) {
  // A JPL quaternion of R is the Hamilton quaternion of Rᵀ: one class, named in words.
  IdentifyHypothesis h;
  h.family = IdentifyFamily::quat;
  h.quat_order = batch::QuatOrder::xyzw;
  h.jpl = true;
  const IdentifyResult r = run(generate(h, 10, 5), IdentifyFamily::quat);
  expect_identified(h, r);
  EXPECT_EQ(r.candidates[0].hypothesis, h);  // the simpler name (no --inverse) first
  EXPECT_EQ(r.candidates[0].convert_args, (std::vector<std::string>{"--from", "quat-xyzw-jpl"}));
  EXPECT_NE(r.classes[0].words.find("same as Hamilton quaternion, scalar last (x y z w), describing the inverse"),
            std::string::npos)
      << r.classes[0].words;
  // Extrinsic x-y-z in degrees: the spec's sentence.
  IdentifyHypothesis e;
  e.sequence = EulerSequence("xyz");
  e.degrees = true;
  const IdentifyResult re = run(generate(e, 10, 6), IdentifyFamily::euler);
  expect_identified(e, re);
  EXPECT_EQ(re.classes[0].words.rfind("extrinsic x-y-z in degrees, stored in the order written; same as intrinsic "
                                      "Z-Y-X with the angles reversed",
                                      0),
            0u)
      << re.classes[0].words;
  EXPECT_EQ(re.candidates[0].convert_args, (std::vector<std::string>{"--from", "euler-xyz", "--deg"}));
  // By axis, inverse: every modifier spelled.
  IdentifyHypothesis b;
  b.sequence = EulerSequence("YXZ");
  b.by_axis = true;
  b.degrees = true;
  b.inverse = true;
  const IdentifyResult rb = run(generate(b, 10, 7), IdentifyFamily::euler);
  expect_identified(b, rb);
  bool seen = false;
  for (const IdentifyCandidate& c : rb.candidates)
    if (c.hypothesis == b) {
      seen = true;
      EXPECT_EQ(c.convert_args,
                (std::vector<std::string>{"--from", "euler-YXZ", "--deg", "--angles-by-axis", "--inverse"}));
      EXPECT_EQ(c.angle_storage, "by_axis");
      EXPECT_EQ(c.direction, "inverse");
      EXPECT_EQ(c.unit, "deg");
    }
  EXPECT_TRUE(seen);
}

TEST(Identify, FramesWithAFewPermutations) {
  // NED world where the known is ENU; a camera optical body frame; both at once.
  int enu_ned = -1, optical = -1;
  for (const FramePermutation& p : FramePermutation::all()) {
    if (p.axes_text() == "y x -z") enu_ned = p.index;
    if (p.axes_text() == "-y -z x") optical = p.index;
  }
  ASSERT_GE(enu_ned, 0);
  ASSERT_GE(optical, 0);
  struct Case {
    int world, body;
  };
  for (Case k : {Case{enu_ned, 0}, Case{0, optical}, Case{enu_ned, optical}}) {
    IdentifyHypothesis h;
    h.family = IdentifyFamily::quat;
    h.quat_order = batch::QuatOrder::xyzw;
    h.world.index = k.world;
    h.body.index = k.body;
    IdentifyOptions o;
    o.frames = true;
    const IdentifyResult r = run(generate(h, 20, 11 + static_cast<std::uint64_t>(k.world)), IdentifyFamily::quat, o);
    expect_identified(h, r, false);  // with frames, the relabelled names of one fact are many
    EXPECT_EQ(r.hypotheses, 8u * 576u);
    // The frames in words.
    for (const IdentifyCandidate& c : r.candidates)
      if (c.hypothesis == h) {
        if (k.world == enu_ned) {
          EXPECT_NE(c.frames.find("NED where the known side is ENU"), std::string::npos) << c.frames;
        }
        if (k.body == optical) {
          EXPECT_NE(c.frames.find("camera optical"), std::string::npos) << c.frames;
        }
        EXPECT_NE(c.convert_note.find("P_world"), std::string::npos);
      }
  }
  // Euler with a frame change on the world side.
  IdentifyHypothesis e;
  e.sequence = EulerSequence("ZYX");
  e.degrees = true;
  e.world.index = enu_ned;
  IdentifyOptions o;
  o.frames = true;
  expect_identified(e, run(generate(e, 30, 99), IdentifyFamily::euler, o), false);
}

// ---- ambiguity on purpose --------------------------------------------------------------------

// Appends the separating rotation's pair (written by the true hypothesis) to the data.
Data with_separating(const Data& d, const IdentifyHypothesis& truth, const IdentifySeparating& s) {
  Data out = d;
  const Matrix3d S = s.rotation.to_rotation_matrix().matrix();
  push_matrix(out.known, S);
  std::vector<double> R, v(static_cast<std::size_t>(identify_value_count(truth.family)));
  push_matrix(R, S);
  write_under_hypothesis(truth, R.data(), v.data(), 1);
  out.unknown.insert(out.unknown.end(), v.begin(), v.end());
  ++out.n;
  return out;
}

TEST(Identify, SingleAxisRotationIsAmbiguousAndTheSeparatingPairSplitsIt) {
  IdentifyHypothesis h;
  h.sequence = EulerSequence("xyz");
  Data d;
  d.n = 3;
  for (double a : {0.3, -0.8, 1.2}) {
    push_matrix(d.known, RotationMatrix<double>::Rz(a).matrix());
    d.unknown.insert(d.unknown.end(), {0.0, 0.0, a});
  }
  const IdentifyResult r = run(d, IdentifyFamily::euler);
  ASSERT_TRUE(r.fits());
  EXPECT_TRUE(r.ambiguous);
  EXPECT_GT(r.consistent_classes, 3u);
  bool truth_consistent = false;
  for (const IdentifyCandidate& c : r.candidates) truth_consistent = truth_consistent || (c.hypothesis == h && c.consistent);
  EXPECT_TRUE(truth_consistent);
  ASSERT_TRUE(r.separating.has_value()) << r.summary;
  EXPECT_TRUE(r.separating->splits_all) << r.separating->words;
  EXPECT_NE(r.summary.find("cannot be told apart"), std::string::npos) << r.summary;
  const IdentifyResult r2 = run(with_separating(d, h, *r.separating), IdentifyFamily::euler);
  expect_identified(h, r2);
  EXPECT_FALSE(r2.ambiguous) << r2.summary;
}

TEST(Identify, PureYawSeparatesDegreesFromRadiansButNotSequences) {
  Data d;
  d.n = 4;
  for (double deg : {40.0, -75.5, 120.25, 10.0}) {
    push_matrix(d.known, RotationMatrix<double>::Rz(deg * kPi / 180).matrix());
    d.unknown.insert(d.unknown.end(), {deg, 0.0, 0.0});  // euler-ZYX (yaw, pitch, roll) in degrees
  }
  const IdentifyResult r = run(d, IdentifyFamily::euler);
  ASSERT_TRUE(r.fits());
  EXPECT_TRUE(r.ambiguous);
  for (const IdentifyCandidate& c : r.candidates)
    if (c.consistent) {
      EXPECT_EQ(c.unit, "deg") << c.words;
    }
}

TEST(Identify, SmallAnglesSplitUnitsByMagnitude) {
  IdentifyHypothesis h;
  h.sequence = EulerSequence("ZYX");
  Data d;
  std::mt19937_64 g(3);
  std::uniform_real_distribution<double> u(-2e-3, 2e-3);
  d.n = 20;
  for (std::size_t i = 0; i < d.n; ++i) {
    const Vector3d a(u(g), u(g), u(g));
    push_matrix(d.known, euler_to_rotation_matrix(h.sequence, a).matrix());
    d.unknown.insert(d.unknown.end(), {a[0], a[1], a[2]});
  }
  const IdentifyResult r = run(d, IdentifyFamily::euler);
  ASSERT_TRUE(r.fits());
  bool truth = false;
  for (const IdentifyCandidate& c : r.candidates) {
    if (c.consistent) {
      EXPECT_EQ(c.unit, "rad") << c.words;
    }
    truth = truth || (c.hypothesis == h && c.consistent);
  }
  EXPECT_TRUE(truth);
}

TEST(Identify, GimbalLockDataFitBothSolutions) {
  // ZYX at pitch +90°: only ψ − φ is defined; rows in Craig's solution (ψ = 0) and in others.
  IdentifyHypothesis h;
  h.sequence = EulerSequence("ZYX");
  h.degrees = true;
  Data d;
  d.n = 4;
  for (auto a : {Vector3d(0, 90, 35), Vector3d(20, 90, 55), Vector3d(0, -90, -70), Vector3d(-40, -90, 10)}) {
    push_matrix(d.known, euler_to_rotation_matrix(h.sequence, Vector3d(a * kPi / 180)).matrix());
    d.unknown.insert(d.unknown.end(), {a[0], a[1], a[2]});
  }
  const IdentifyResult r = run(d, IdentifyFamily::euler);
  ASSERT_TRUE(r.fits()) << r.summary;
  bool truth = false;
  for (const IdentifyCandidate& c : r.candidates) truth = truth || (c.hypothesis == h && c.consistent);
  EXPECT_TRUE(truth) << r.summary;
}

TEST(Identify, IdentityIsNotIdentifiable) {
  Data d;
  d.n = 5;
  for (std::size_t i = 0; i < d.n; ++i) {
    push_matrix(d.known, Matrix3d::Identity());
    d.unknown.insert(d.unknown.end(), {0.0, 0.0, 0.0});
  }
  const IdentifyResult r = run(d, IdentifyFamily::euler);
  EXPECT_TRUE(r.fits());
  EXPECT_TRUE(r.all_consistent);
  EXPECT_TRUE(r.known_identity);
  EXPECT_TRUE(r.ambiguous);
  EXPECT_NE(r.summary.find("nothing can be identified"), std::string::npos) << r.summary;
  EXPECT_EQ(r.summary.rfind("every convention of euler fits: the known rotations are all (close to) the identity", 0), 0u)
      << r.summary;
  // With frames not every hypothesis fits (P_world I P_bodyᵀ = I needs P_world = P_body), and
  // the answer still says why nothing is identifiable.
  IdentifyOptions f;
  f.frames = true;
  const IdentifyResult rf = run(d, IdentifyFamily::euler, f);
  EXPECT_FALSE(rf.all_consistent);
  EXPECT_TRUE(rf.known_identity);
  EXPECT_TRUE(rf.truncated);
  EXPECT_NE(rf.summary.find("nothing can be identified"), std::string::npos) << rf.summary;
  // The same for quaternions (identity: 1 0 0 0 in wxyz is not the identity in xyzw, so not all
  // of that family fit; the readings of w-first data agree).
  Data q;
  q.n = 2;
  for (std::size_t i = 0; i < q.n; ++i) {
    push_matrix(q.known, Matrix3d::Identity());
    q.unknown.insert(q.unknown.end(), {1.0, 0.0, 0.0, 0.0});
  }
  const IdentifyResult rq = run(q, IdentifyFamily::quat);
  EXPECT_TRUE(rq.fits());
  for (const IdentifyCandidate& c : rq.candidates)
    if (c.consistent) {
      EXPECT_EQ(c.quat_order, "wxyz");
    }
}

// ---- noise -----------------------------------------------------------------------------------

std::vector<std::string> rounded_texts(const std::vector<double>& v, int digits) {
  std::vector<std::string> out;
  for (double x : v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", digits, x);
    out.push_back(buf);
  }
  return out;
}

TEST(Identify, RoundedTextKeepsTheRightClassAndTheToleranceFollowsTheDigits) {
  IdentifyHypothesis h;
  h.sequence = EulerSequence("YXZ");
  h.by_axis = true;
  h.degrees = true;
  const Data exact = generate(h, 100, 42);
  double previous = INFINITY;
  for (int digits : {3, 6, 15}) {
    SCOPED_TRACE(digits);
    const std::vector<std::string> kt = rounded_texts(exact.known, digits), ut = rounded_texts(exact.unknown, digits);
    Data d = exact;
    for (std::size_t i = 0; i < kt.size(); ++i) d.known[i] = std::strtod(kt[i].c_str(), nullptr);
    for (std::size_t i = 0; i < ut.size(); ++i) d.unknown[i] = std::strtod(ut[i].c_str(), nullptr);
    IdentifyOptions o;
    std::vector<std::string_view> kv(kt.begin(), kt.end()), uv(ut.begin(), ut.end());
    o.known_evidence = tolerance_evidence(kv);
    o.unknown_evidence = tolerance_evidence(uv);
    EXPECT_EQ(o.unknown_evidence->significant_digits, digits);
    const IdentifyResult r = run(d, IdentifyFamily::euler, o);
    expect_identified(h, r);
    EXPECT_FALSE(r.ambiguous) << r.summary;
    EXPECT_NE(r.tolerance.reason.find(std::to_string(digits) + " significant digits"), std::string::npos)
        << r.tolerance.reason;
    EXPECT_LT(r.tolerance.value, previous);
    previous = r.tolerance.value;
    // The tolerance is the data's: about the rounding, not orders of magnitude above it.
    EXPECT_LT(r.tolerance.value, std::max(1e-12, 200 * std::pow(10.0, 2 - digits)));
    // The doubles alone give the same evidence (the shortest text of a rounded double is its text).
    const IdentifyResult rd = run(d, IdentifyFamily::euler);
    EXPECT_DOUBLE_EQ(rd.tolerance.value, r.tolerance.value);
  }
  EXPECT_LT(previous, 1e-11);
}

TEST(Identify, Float32Data) {
  IdentifyHypothesis h;
  h.family = IdentifyFamily::quat;
  h.quat_order = batch::QuatOrder::xyzw;
  Data d = generate(h, 100, 77);
  for (double& x : d.unknown) x = static_cast<double>(static_cast<float>(x));
  const IdentifyResult r = run(d, IdentifyFamily::quat);
  expect_identified(h, r);
  EXPECT_NE(r.tolerance.reason.find("float32"), std::string::npos) << r.tolerance.reason;
  EXPECT_GT(r.tolerance.value, 1e-8);
  EXPECT_LT(r.tolerance.value, 1e-5);
}

// ---- garbage, wrong family, bad input ------------------------------------------------------

TEST(Identify, GarbageFitsNothingAndNamesTheClosest) {
  IdentifyHypothesis h;
  h.sequence = EulerSequence("ZYX");
  Data d = generate(h, 20, 5);
  std::mt19937_64 g(8);
  std::uniform_real_distribution<double> u(-3, 3);
  for (double& x : d.unknown) x = u(g);
  const IdentifyResult r = run(d, IdentifyFamily::euler);
  EXPECT_FALSE(r.fits());
  EXPECT_EQ(r.consistent_count, 0u);
  ASSERT_FALSE(r.candidates.empty());
  EXPECT_EQ(r.summary.rfind("no convention of euler fits; the closest is ", 0), 0u) << r.summary;
  EXPECT_NE(r.summary.find("with residual"), std::string::npos);
  // The closest is the closest: its residual is the true maximum, and no hypothesis is closer.
  const double best = r.candidates.front().residual;
  EXPECT_NEAR(best, residual_of(r.candidates.front().hypothesis, d), 1e-12);
  for (const IdentifyHypothesis& x : identify_hypotheses(IdentifyFamily::euler))
    EXPECT_GE(residual_of(x, d), best - 1e-12) << x.words();
  for (std::size_t i = 1; i < r.candidates.size(); ++i)
    EXPECT_GE(r.candidates[i].residual, r.candidates[i - 1].residual - 1e-15);
}

TEST(Identify, WrongFamilyFitsNothing) {
  // Rotation vectors given as if they were Euler angles.
  IdentifyHypothesis h;
  h.family = IdentifyFamily::rotvec;
  const Data rv = generate(h, 10, 9);
  const IdentifyResult r = run(rv, IdentifyFamily::euler);
  EXPECT_FALSE(r.fits()) << r.summary;
  EXPECT_EQ(r.summary.rfind("no convention of euler fits", 0), 0u);
}

TEST(Identify, BadInputIsRefusedWithAMessage) {
  const double known[4] = {1, 0, 0, 0}, zero[4] = {0, 0, 0, 0}, nan3[3] = {0, NAN, 0}, ok3[3] = {0, 0, 0};
  const Representation wxyz = Representation::of(RepresentationKind::quat_wxyz);
  EXPECT_THROW(identify(wxyz, known, ok3, 0, IdentifyFamily::euler), invalid_input);
  try {
    identify(wxyz, known, nan3, 1, IdentifyFamily::euler);
    ADD_FAILURE();
  } catch (const invalid_input& e) {
    EXPECT_NE(std::string(e.message()).find("pair 1: unknown value 2 is NaN"), std::string::npos) << e.what();
  }
  try {
    identify(wxyz, zero, ok3, 1, IdentifyFamily::euler);
    ADD_FAILURE();
  } catch (const invalid_input& e) {
    EXPECT_NE(std::string(e.message()).find("quaternion is zero"), std::string::npos) << e.what();
  }
  IdentifyOptions o;
  o.tolerance = NAN;
  EXPECT_THROW(identify(wxyz, known, ok3, 1, IdentifyFamily::euler, o), invalid_input);
  EXPECT_FALSE(identify_family_from_name("quaternion").has_value());
  EXPECT_EQ(*identify_family_from_name("axis-angle"), IdentifyFamily::axis_angle);
}

TEST(Identify, ToleranceOfEachUnitFromTheDigits) {
  // 3 significant digits of angles up to 180°: integers among them round like the rest (168 is
  // 168 ± 0.5); the degree hypotheses' tolerance is that step in radians, the radian ones' is
  // capped at 0.1 rad (a step of 0.5 rad identifies nothing).
  const std::vector<std::string_view> u = {"168", "-21.1", "3.05"}, k = {"0.707", "0.123", "-0.5", "0.49"};
  const ToleranceEvidence ue = tolerance_evidence(u), ke = tolerance_evidence(k);
  EXPECT_EQ(ue.significant_digits, 3);
  EXPECT_DOUBLE_EQ(ue.quantum, 0.5);
  EXPECT_DOUBLE_EQ(ke.quantum, 0.0005);
  const IdentifyTolerance t =
      default_identify_tolerance(Representation::of(RepresentationKind::quat_wxyz), false, ke, IdentifyFamily::euler, ue);
  EXPECT_NEAR(t.degrees, 2 * (4 * 0.0005 + 3 * 0.5 * kPi / 180), 1e-15);
  EXPECT_EQ(t.radians, 0.1);
  EXPECT_NE(t.reason.find("at most 0.1 rad"), std::string::npos);
  // Hand-typed values (at most two significant digits, integers) are exact.
  const std::vector<std::string_view> typed = {"30", "45", "0.5", "-1.2", "0"};
  EXPECT_EQ(tolerance_evidence(typed).quantum, 0.0);
  // Fixed decimals: the step of the decimals.
  const std::vector<std::string_view> fixed = {"123.4560", "0.0012", "-17.0000"};
  EXPECT_DOUBLE_EQ(tolerance_evidence(fixed).quantum, 0.00005);
}

TEST(Identify, StatedToleranceIsUsedAsIs) {
  IdentifyHypothesis h;
  const Data d = generate(h, 3, 1);
  IdentifyOptions o;
  o.tolerance = 0.25;
  const IdentifyResult r = run(d, IdentifyFamily::euler, o);
  EXPECT_EQ(r.tolerance.value, 0.25);
  EXPECT_NE(r.tolerance.reason.find("stated"), std::string::npos);
}

TEST(Identify, KnownAsLibraryTypes) {
  IdentifyHypothesis h;
  h.family = IdentifyFamily::matrix;
  h.column_major = true;
  const Data d = generate(h, 10, 3);
  std::vector<UnitQuaternion<double>> q;
  for (std::size_t i = 0; i < d.n; ++i) {
    Matrix3d R;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) R(r, c) = d.known[9 * i + static_cast<std::size_t>(3 * r + c)];
    q.push_back(UnitQuaternion<double>::from_rotation_matrix(RotationMatrix<double>(R)));
  }
  expect_identified(h, identify(q, d.unknown.data(), d.n, IdentifyFamily::matrix));
  EXPECT_THROW(identify(q, d.unknown.data(), d.n - 1, IdentifyFamily::matrix), invalid_input);
}

}  // namespace

// ---- data written by another library on this machine: Eigen -----------------------------------

TEST(Identify, EigensEulerAnglesAndCoefficients) {
  // Eigen's R.eulerAngles(2, 0, 2) gives (a, b, c) with R = AngleAxis(a, Z) AngleAxis(b, X)
  // AngleAxis(c, Z): intrinsic Z-X-Z in the order written. Quaternion::coeffs() stores x y z w.
  UniformRotationSampler s(2024);
  Data e, q;
  e.n = q.n = 50;
  for (std::size_t i = 0; i < e.n; ++i) {
    const Matrix3d R = s.quaternion().to_rotation_matrix().matrix();
    push_matrix(e.known, R);
    push_matrix(q.known, R);
    const Vector3d a = R.eulerAngles(2, 0, 2);
    e.unknown.insert(e.unknown.end(), {a[0], a[1], a[2]});
    const Eigen::Vector4d c = Eigen::Quaterniond(R).coeffs();
    q.unknown.insert(q.unknown.end(), {c[0], c[1], c[2], c[3]});
  }
  IdentifyHypothesis he;
  he.sequence = EulerSequence("ZXZ");
  const IdentifyResult re = run(e, IdentifyFamily::euler);
  expect_identified(he, re);
  EXPECT_FALSE(re.ambiguous) << re.summary;
  EXPECT_EQ(re.candidates[0].convert_args, (std::vector<std::string>{"--from", "euler-ZXZ"}));
  IdentifyHypothesis hq;
  hq.family = IdentifyFamily::quat;
  hq.quat_order = batch::QuatOrder::xyzw;
  const IdentifyResult rq = run(q, IdentifyFamily::quat);
  expect_identified(hq, rq);
  EXPECT_EQ(rq.candidates[0].convert_args, (std::vector<std::string>{"--from", "quat-xyzw"}));
}
