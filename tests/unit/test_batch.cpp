// The batch engine (rotkit/batch.hpp) against the public scalar API, element by
// element: every function of batch.hpp, on random inputs (fixed seeds) and on hard ones —
// near gimbal lock (at the lock ± ulp, at gimbal_lock_tolerance ± ulp), near π, tiny angles down
// to subnormals, huge and tiny quaternions, matrices and quaternions at their tolerances ± ulp,
// reflections, NaN/Inf in every position, zero quaternions, too long or overflowing rotation
// vectors, huge Euler angles — for every Euler convention, both gimbal-lock policies, both
// quaternion orders, with and without Options::normalize.
//
// For each element the scalar API is called as a user would (checked factories in the storage
// order, the conversion functions, UnitQuaternion::slerp ...): an element it refuses must be
// refused by the batch with the documented status code (batch.hpp) and NaN outputs; an element
// it accepts must come out as the scalar API's result: bit for bit on the scalar tier, and
// within 4 ulp per component (or 4e-16 rad as a rotation) on the SIMD tiers, whose SLEEF
// sin/cos/atan2 may round differently from glibc. The gimbal_lock flags, the status array and
// the Report must match exactly on every tier.
//
// The tier is chosen once per process (ROTKIT_SIMD caps it), so tests/CMakeLists.txt runs
// these tests (the ones named Batch*) once per cap: batch_simd_scalar, _sse2, _avx2, _avx512
// (x86-64), batch_simd_scalar, _neon (aarch64).
// Each run prints its simd_level() and the largest deviation it measured per operation.
//
// Tests named KnownFailure* are reported mismatches between batch.hpp and what the engine (and
// the scalar API behind it) does; each says what has to change for it to pass.
//
// Conventions: CONVENTIONS.md §2 (Euler sequences, ranges, gimbal lock and its policies),
// §4 (Hamilton quaternions, canonical sign, named storage order), §5 (rotation vectors,
// |r| <= π), §5a (array layouts), §6 (bad input: per-element validity, nothing returned
// silently wrong).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include <rotkit/batch.hpp>
#include <rotkit/rotkit.hpp>

#include "reference.hpp"

namespace {

using namespace rotkit;
using batch::QuatOrder;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using Eigen::Vector4d;
using Status = ConversionStatus;

const double nan = std::numeric_limits<double>::quiet_NaN();
const double inf = std::numeric_limits<double>::infinity();
constexpr double eps = ref::eps;
constexpr double pi = ref::pi_d;

int code(Status s) { return static_cast<int>(s); }
double next_up(double x) { return std::nextafter(x, inf); }
double next_down(double x) { return std::nextafter(x, -inf); }
/// x moved k ulp (k < 0: down).
double ulp_steps(double x, int k) {
  for (; k > 0; --k) x = next_up(x);
  for (; k < 0; ++k) x = next_down(x);
  return x;
}

bool scalar_tier() { return std::strcmp(batch::simd_level(), "scalar") == 0; }

// ---- what an element is, and one call's parameters ------------------------------------------

enum class Kind { none, quat, matrix, angles, rotvec, point, mrp, angle };
constexpr int width(Kind k) {
  return k == Kind::quat ? 4 : k == Kind::matrix ? 9 : k == Kind::none ? 0 : k == Kind::angle ? 1 : 3;
}

/// Everything of a call besides the arrays (each operation reads the fields it takes).
struct Params {
  QuatOrder order = QuatOrder::wxyz;
  EulerSequence seq = sequences::ZYX;
  GimbalLockPolicy policy = GimbalLockPolicy::zero_first;
  bool normalize = false;
  double t = 0.3;
};

std::string describe(const Params& p) {
  return std::string(p.order == QuatOrder::wxyz ? "wxyz" : "xyzw") + " " + p.seq.to_string() + " " +
         (p.policy == GimbalLockPolicy::zero_first ? "zero_first" : "zero_third") +
         (p.normalize ? " normalize" : "") + " t=" + ref::shortest(p.t);
}

std::string show(const double* v, int w) {
  std::string s = "(";
  for (int c = 0; c < w; ++c) s += (c ? ", " : "") + ref::shortest(v[c]);
  return s + ")";
}

/// Storage order <-> (w, x, y, z).
Vector4d stored(const Vector4d& wxyz, QuatOrder o) {
  return o == QuatOrder::wxyz ? wxyz : Vector4d(wxyz[1], wxyz[2], wxyz[3], wxyz[0]);
}
Vector4d as_wxyz(const double* q, QuatOrder o) {
  return o == QuatOrder::wxyz ? Vector4d(q[0], q[1], q[2], q[3]) : Vector4d(q[3], q[0], q[1], q[2]);
}
Matrix3d as_matrix(const double* m) {
  Matrix3d M;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) M(r, c) = m[3 * r + c];
  return M;
}

// ---- the scalar API, one element at a time --------------------------------------------------

/// One element's outcome through the scalar API.
struct Outcome {
  int status = 0;
  int input_status = 0;  // the part of `status` that the inputs alone decide
  double out[9];
  bool lock = false;
  std::string note;  // set when the scalar API disagrees with the documented refusal rule
};

/// A quaternion input as a user reads it: the checked (or normalizing) factory of its order.
UnitQuaterniond quat_in(const double* q, const Params& p) {
  if (p.order == QuatOrder::wxyz)
    return p.normalize ? UnitQuaterniond::from_wxyz_normalized(q[0], q[1], q[2], q[3])
                       : UnitQuaterniond::from_wxyz(q[0], q[1], q[2], q[3]);
  return p.normalize ? UnitQuaterniond::from_xyzw_normalized(q[0], q[1], q[2], q[3])
                     : UnitQuaterniond::from_xyzw(q[0], q[1], q[2], q[3]);
}
RotationMatrixd matrix_in(const double* m) { return RotationMatrixd(as_matrix(m)); }
Vector3d vec_in(const double* v) { return Vector3d(v[0], v[1], v[2]); }
/// A point: UnitQuaternion::rotate takes any vector; the batch refuses NaN/Inf points
/// (batch.hpp: "a NaN or Inf value"), so that rule is applied here.
Vector3d point_in(const double* v) {
  const Vector3d x = vec_in(v);
  if (!x.allFinite()) throw non_finite_input("test", "a NaN or Inf point");
  return x;
}

void put(const UnitQuaterniond& q, const Params& p, double* out) {
  const Vector4d c = p.order == QuatOrder::wxyz ? q.coeffs_wxyz() : q.coeffs_xyzw();
  for (int k = 0; k < 4; ++k) out[k] = c[k];
}
void put(const RotationMatrixd& R, double* out) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out[3 * r + c] = R(r, c);
}
void put(const Vector3d& v, double* out) {
  for (int k = 0; k < 3; ++k) out[k] = v[k];
}
void put(const EulerSolution<double>& e, Outcome& r) {
  put(e.angles, r.out);
  r.lock = e.gimbal_lock;
}

// ---- the operations, as data ----------------------------------------------------------------

using In = const double*;
using Out = double*;
using P = const Params&;
using BO = const batch::Options&;

struct Op {
  const char* name;
  Kind a, b, out;
  batch::Report (*run)(In a, In b, Out out, std::size_t n, P p, BO o);
  void (*scalar)(In a, In b, P p, Outcome& r);  // throws where the scalar API refuses
  bool uses_order() const { return a == Kind::quat || b == Kind::quat || out == Kind::quat; }
  bool uses_normalize() const { return a == Kind::quat || b == Kind::quat; }
  bool uses_seq() const { return a == Kind::angles || out == Kind::angles; }
  bool uses_policy() const { return out == Kind::angles; }
  bool uses_t() const { return std::strcmp(name, "slerp") == 0; }
  /// Normalizes its quaternions whatever Options::normalize says (batch::normalize_quat).
  bool always_normalizes() const { return std::strcmp(name, "normalize_quat") == 0; }
};

const Op kOps[] = {
    {"quat_to_matrix", Kind::quat, Kind::none, Kind::matrix,
     [](In a, In, Out o, std::size_t n, P p, BO opt) { return batch::quat_to_matrix(a, p.order, o, n, opt); },
     [](In a, In, P p, Outcome& r) { put(quat_in(a, p).to_rotation_matrix(), r.out); }},
    {"matrix_to_quat", Kind::matrix, Kind::none, Kind::quat,
     [](In a, In, Out o, std::size_t n, P p, BO opt) { return batch::matrix_to_quat(a, o, p.order, n, opt); },
     [](In a, In, P p, Outcome& r) { put(UnitQuaterniond::from_rotation_matrix(matrix_in(a)), p, r.out); }},
    {"euler_to_matrix", Kind::angles, Kind::none, Kind::matrix,
     [](In a, In, Out o, std::size_t n, P p, BO opt) { return batch::euler_to_matrix(p.seq, a, o, n, opt); },
     [](In a, In, P p, Outcome& r) { put(euler_to_rotation_matrix(p.seq, vec_in(a)), r.out); }},
    {"euler_to_quat", Kind::angles, Kind::none, Kind::quat,
     [](In a, In, Out o, std::size_t n, P p, BO opt) { return batch::euler_to_quat(p.seq, a, o, p.order, n, opt); },
     [](In a, In, P p, Outcome& r) { put(euler_to_quaternion(p.seq, vec_in(a)), p, r.out); }},
    {"matrix_to_euler", Kind::matrix, Kind::none, Kind::angles,
     [](In a, In, Out o, std::size_t n, P p, BO opt) { return batch::matrix_to_euler(a, p.seq, o, n, opt); },
     [](In a, In, P p, Outcome& r) { put(euler_from_rotation_matrix(matrix_in(a), p.seq, p.policy), r); }},
    {"quat_to_euler", Kind::quat, Kind::none, Kind::angles,
     [](In a, In, Out o, std::size_t n, P p, BO opt) { return batch::quat_to_euler(a, p.order, p.seq, o, n, opt); },
     [](In a, In, P p, Outcome& r) { put(euler_from_quaternion(quat_in(a, p), p.seq, p.policy), r); }},
    {"rotvec_to_quat", Kind::rotvec, Kind::none, Kind::quat,
     [](In a, In, Out o, std::size_t n, P p, BO opt) { return batch::rotvec_to_quat(a, o, p.order, n, opt); },
     [](In a, In, P p, Outcome& r) { put(UnitQuaterniond::from_rotation_vector(vec_in(a)), p, r.out); }},
    {"quat_to_rotvec", Kind::quat, Kind::none, Kind::rotvec,
     [](In a, In, Out o, std::size_t n, P p, BO opt) { return batch::quat_to_rotvec(a, p.order, o, n, opt); },
     [](In a, In, P p, Outcome& r) { put(quat_in(a, p).to_rotation_vector(), r.out); }},
    {"rotvec_to_matrix", Kind::rotvec, Kind::none, Kind::matrix,
     [](In a, In, Out o, std::size_t n, P, BO opt) { return batch::rotvec_to_matrix(a, o, n, opt); },
     [](In a, In, P, Outcome& r) { put(RotationMatrixd::from_rotation_vector(vec_in(a)), r.out); }},
    {"matrix_to_rotvec", Kind::matrix, Kind::none, Kind::rotvec,
     [](In a, In, Out o, std::size_t n, P, BO opt) { return batch::matrix_to_rotvec(a, o, n, opt); },
     [](In a, In, P, Outcome& r) { put(matrix_in(a).to_rotation_vector(), r.out); }},
    {"multiply", Kind::quat, Kind::quat, Kind::quat,
     [](In a, In b, Out o, std::size_t n, P p, BO opt) { return batch::multiply(a, b, p.order, o, n, opt); },
     [](In a, In b, P p, Outcome& r) { put(quat_in(a, p) * quat_in(b, p), p, r.out); }},
    {"rotate", Kind::quat, Kind::point, Kind::point,
     [](In a, In b, Out o, std::size_t n, P p, BO opt) { return batch::rotate(a, p.order, b, o, n, opt); },
     [](In a, In b, P p, Outcome& r) { put(quat_in(a, p).rotate(point_in(b)), r.out); }},
    {"slerp", Kind::quat, Kind::quat, Kind::quat,
     [](In a, In b, Out o, std::size_t n, P p, BO opt) { return batch::slerp(a, b, p.order, p.t, o, n, opt); },
     [](In a, In b, P p, Outcome& r) { put(UnitQuaterniond::slerp(quat_in(a, p), quat_in(b, p), p.t), p, r.out); }},
    {"quat_to_mrp", Kind::quat, Kind::none, Kind::mrp,
     [](In a, In, Out o, std::size_t n, P p, BO opt) { return batch::quat_to_mrp(a, p.order, o, n, opt); },
     [](In a, In, P p, Outcome& r) { put(mrp_from_quaternion(quat_in(a, p)), r.out); }},
    {"mrp_to_quat", Kind::mrp, Kind::none, Kind::quat,
     [](In a, In, Out o, std::size_t n, P p, BO opt) { return batch::mrp_to_quat(a, o, p.order, n, opt); },
     [](In a, In, P p, Outcome& r) { put(mrp_to_quaternion(vec_in(a)), p, r.out); }},
    {"normalize_quat", Kind::quat, Kind::none, Kind::quat,  // always_normalizes()
     [](In a, In, Out o, std::size_t n, P p, BO opt) { return batch::normalize_quat(a, p.order, o, n, opt); },
     [](In a, In, P p, Outcome& r) { put(quat_in(a, p), p, r.out); }},
    {"quat_to_angle", Kind::quat, Kind::none, Kind::angle,
     [](In a, In, Out o, std::size_t n, P p, BO opt) { return batch::quat_to_angle(a, p.order, o, n, opt); },
     [](In a, In, P p, Outcome& r) { r.out[0] = quat_in(a, p).angle(); }},
    {"canonical_quat", Kind::quat, Kind::none, Kind::quat,
     [](In a, In, Out o, std::size_t n, P p, BO opt) { return batch::canonical_quat(a, p.order, o, n, opt); },
     [](In a, In, P p, Outcome& r) { put(quat_in(a, p).canonical(), p, r.out); }},
};
constexpr int kOpCount = static_cast<int>(sizeof kOps / sizeof kOps[0]);

const Op& op_named(const std::string& name) {
  for (const Op& op : kOps)
    if (name == op.name) return op;
  throw std::logic_error("no op " + name);
}

/// Every combination of the parameters an operation takes.
std::vector<Params> params_for(const Op& op) {
  std::vector<Params> out;
  const std::vector<QuatOrder> orders = op.uses_order() ? std::vector<QuatOrder>{QuatOrder::wxyz, QuatOrder::xyzw}
                                                        : std::vector<QuatOrder>{QuatOrder::wxyz};
  std::vector<EulerSequence> seqs{sequences::ZYX};
  if (op.uses_seq()) {
    const auto all = EulerSequence::all();
    seqs.assign(all.begin(), all.end());
  }
  const std::vector<GimbalLockPolicy> policies =
      op.uses_policy() ? std::vector<GimbalLockPolicy>{GimbalLockPolicy::zero_first, GimbalLockPolicy::zero_third}
                       : std::vector<GimbalLockPolicy>{GimbalLockPolicy::zero_first};
  const std::vector<bool> normalizes = op.always_normalizes() ? std::vector<bool>{true}
                                       : op.uses_normalize()   ? std::vector<bool>{false, true}
                                                               : std::vector<bool>{false};
  // slerp: inside [0, 1], its ends, extrapolation, t·angle beyond the lanes' range (1e10) and
  // beyond the rotation-vector length limit (1e300: refused unless the angle is 0).
  const std::vector<double> ts = op.uses_t() ? std::vector<double>{0.3, 0, 1, -0.75, 2.5, 1e10, 1e300}
                                             : std::vector<double>{0.3};
  for (QuatOrder o : orders)
    for (const EulerSequence& s : seqs)
      for (GimbalLockPolicy g : policies)
        for (bool nz : normalizes)
          for (double t : ts) out.push_back(Params{o, s, g, nz, t});
  return out;
}

// ---- the documented refusal rule (batch.hpp), from the inputs alone ----------------------------

int input_status(Kind k, const double* v, const Params& p) {
  for (int c = 0; c < width(k); ++c)
    if (!std::isfinite(v[c])) return code(Status::non_finite);
  switch (k) {
    case Kind::quat: {
      const double n = Quaterniond::from_wxyz(v[0], v[1], v[2], v[3]).norm();  // the same in either order
      if (n == 0) return code(Status::zero_quaternion);
      if (!p.normalize && !(std::fabs(n - 1) <= unit_norm_tolerance<double>())) return code(Status::non_unit_quaternion);
      return 0;
    }
    case Kind::matrix: {
      const RotationDefect<double> d = RotationMatrixd::measure(as_matrix(v));
      if (d.is_rotation(orthonormality_tolerance<double>())) return 0;
      return code(d.determinant_sign < 0 ? Status::reflection : Status::not_a_rotation);
    }
    case Kind::rotvec: {
      const ref::ld len = ref::Vec3(v[0], v[1], v[2]).norm();  // long double: no overflow
      const int zeros = (v[0] == 0) + (v[1] == 0) + (v[2] == 0);
      if (len > DBL_MAX || (zeros < 2 && len > detail::rotation_vector_length_limit<double>()))
        return code(Status::overflow);
      return 0;
    }
    default: return 0;
  }
}

/// The scalar API's outcome for one element, with the documented status of its refusal.
Outcome scalar_outcome(const Op& op, const Params& p, const double* a, const double* b) {
  Outcome r;
  r.status = input_status(op.a, a, p);
  if (r.status == 0 && op.b != Kind::none) r.status = input_status(op.b, b, p);
  r.input_status = r.status;
  bool refused = false;
  std::string what;
  try {
    op.scalar(a, b, p, r);
  } catch (const invalid_input& e) {
    refused = true;
    what = e.what();
  }
  // slerp: t times the angle overflows or is too long (the scalar API decides; batch.hpp: 13).
  if (refused && r.status == 0 && op.uses_t()) r.status = code(Status::overflow);
  if (refused != (r.status != 0))
    r.note = refused ? "the scalar API refuses an element the documented rule accepts: " + what
                     : "the scalar API accepts an element the documented rule refuses (status " +
                           std::to_string(r.status) + ")";
  if (r.status != 0) {
    std::fill(std::begin(r.out), std::end(r.out), nan);
    r.lock = false;
  }
  return r;
}

// ---- comparison -------------------------------------------------------------------------------

/// Distance in ulp (0 for equal values, ±0 included; Inf for a NaN or Inf against a number),
/// counted on the integers that order the doubles (exact: no rounding through double on the way).
double ulps(double a, double b) {
  if (a == b || (std::isnan(a) && std::isnan(b))) return 0;
  if (!std::isfinite(a) || !std::isfinite(b)) return inf;
  const auto key = [](double x) {
    std::int64_t i;
    std::memcpy(&i, &x, sizeof i);
    return i < 0 ? -(i & INT64_MAX) : i;
  };
  const std::int64_t ka = key(a), kb = key(b);
  if ((ka < 0) == (kb < 0)) return static_cast<double>(ka > kb ? ka - kb : kb - ka);
  return std::fabs(static_cast<double>(ka)) + std::fabs(static_cast<double>(kb));  // across zero
}
/// The bound of the SIMD tiers (file comment).
constexpr double kMaxUlp = 4, kMaxRad = 4e-16;

/// How far one element's batch outputs are from the scalar API's: bit for bit the same, or within
/// the SIMD tiers' bound — per component 4 ulp or 4e-16 (radians for angles, rotation vectors
/// and rotation entries; times |v| for rotated points), or, for the rotation outputs
/// (quaternion, matrix, rotation vector), 4e-16 rad between the two rotations.
struct Gap {
  double ulp = 0, rad = 0;
  bool identical = true, within = true;
};

/// exp of a rotation vector, in long double (for the angle between two of them).
ref::Vec4 rotvec_quat(const double* r) {
  const ref::Vec3 v(r[0], r[1], r[2]);
  const ref::ld t = v.norm();
  if (t == 0) return ref::Vec4(1, 0, 0, 0);
  const ref::Vec3 u = v * (std::sin(t / 2) / t);
  return ref::Vec4(std::cos(t / 2), u[0], u[1], u[2]);
}

Gap gap(Kind k, const Params& p, const double* want, const double* got) {
  Gap g;
  const int w = width(k);
  double scale = 1;
  if (k == Kind::point) {
    scale = 0;
    for (int c = 0; c < w; ++c) scale = std::fmax(scale, std::fabs(want[c]));
  }
  bool components = true;
  for (int c = 0; c < w; ++c) {
    const double u = ulps(want[c], got[c]);
    g.ulp = std::fmax(g.ulp, u);
    if (std::memcmp(&want[c], &got[c], sizeof(double)) != 0) g.identical = false;
    if (!(u <= kMaxUlp || std::fabs(want[c] - got[c]) <= kMaxRad * scale)) components = false;
  }
  if (k == Kind::quat) {
    g.rad = static_cast<double>(ref::quat_error(as_wxyz(want, p.order).cast<ref::ld>(), as_wxyz(got, p.order)));
  } else if (k == Kind::matrix) {
    g.rad = static_cast<double>(ref::rotation_error(as_matrix(want).cast<ref::ld>(), as_matrix(got)));
  } else if (k == Kind::rotvec) {
    g.rad = static_cast<double>(ref::quat_error(rotvec_quat(want), rotvec_quat(got)));
  }
  if (std::isnan(g.rad)) g.rad = 0;  // NaN outputs of both (compared above)
  const bool rotation = k == Kind::quat || k == Kind::matrix || k == Kind::rotvec;
  g.within = components || (rotation && g.rad <= kMaxRad);
  return g;
}

/// Totals of one test, printed and recorded per operation.
struct Summary {
  std::size_t calls = 0, elements = 0, refused = 0, locked = 0;
  double max_ulp = 0, max_rad = 0;
  std::set<int> statuses;  // the status codes met
  void print(const char* test, const char* op) const {
    std::printf("[ batch    ] simd_level=%s %s %s: %zu calls, %zu elements (%zu refused, %zu at gimbal lock), "
                "largest deviation from the scalar API %g ulp, %.3g rad\n",
                batch::simd_level(), test, op, calls, elements, refused, locked, max_ulp, max_rad);
    ::testing::Test::RecordProperty("simd_level", batch::simd_level());
    ::testing::Test::RecordProperty("max_ulp", std::to_string(max_ulp));
    ::testing::Test::RecordProperty("max_rad", std::to_string(max_rad));
  }
};

// ---- inputs -------------------------------------------------------------------------------------

/// One input element in storage order, with what the test built it to be.
struct Elem {
  std::array<double, 9> v{};
  std::string tag;
  int status = 0;      // intended status; −1: left to the documented rule (a tolerance ± ulp)
  int lock = -1;       // intended gimbal-lock flag of an extraction; −1: not fixed by construction
  bool threshold = false;  // near the gimbal-lock threshold (both outcomes must occur)
};

/// The elements of one call: a[i], b[i] (b empty for one-input operations).
struct Inputs {
  std::size_t n = 0;
  std::vector<double> a, b;
  std::vector<std::string> tag;
  std::vector<int> status, lock;
  std::vector<char> threshold;

  void add(const Op& op, const Elem& ea, const Elem* eb) {
    a.insert(a.end(), ea.v.begin(), ea.v.begin() + width(op.a));
    int st = ea.status;
    std::string t = ea.tag;
    if (eb) {
      b.insert(b.end(), eb->v.begin(), eb->v.begin() + width(op.b));
      t += " | " + eb->tag;
      if (st == 0) st = eb->status;  // the first refused input gives the status
    }
    tag.push_back(t);
    status.push_back(st);
    lock.push_back(ea.lock);
    threshold.push_back(ea.threshold);
    ++n;
  }
  /// Elements from, from + 1, ... (wrapping around), `count` of them; `tags`: with their
  /// descriptions (for messages; large batches of repeated elements do without).
  Inputs slice(const Op& op, std::size_t from, std::size_t count, bool tags = true) const {
    Inputs s;
    const auto wa = static_cast<std::size_t>(width(op.a)), wb = static_cast<std::size_t>(width(op.b));
    for (std::size_t i = from; i < from + count; ++i) {
      const std::size_t k = i % n;
      s.a.insert(s.a.end(), a.begin() + static_cast<long>(k * wa), a.begin() + static_cast<long>((k + 1) * wa));
      s.b.insert(s.b.end(), b.begin() + static_cast<long>(k * wb), b.begin() + static_cast<long>((k + 1) * wb));
      if (tags) s.tag.push_back(tag[k]);
      s.status.push_back(status[k]);
      s.lock.push_back(lock[k]);
      s.threshold.push_back(threshold[k]);
    }
    s.n = count;
    return s;
  }
};

/// An axis rotation with the given cosine and sine (exact entries; CONVENTIONS §1).
Matrix3d axis_cs(int axis, double c, double s) {
  Matrix3d R;
  if (axis == 0) R << 1, 0, 0, 0, c, -s, 0, s, c;
  if (axis == 1) R << c, 0, s, 0, 1, 0, -s, 0, c;
  if (axis == 2) R << c, -s, 0, s, c, 0, 0, 0, 1;
  return R;
}
/// m quarter turns about an axis, exactly.
Matrix3d quarter_turns(int axis, int m) {
  const double c[4] = {1, 0, -1, 0}, s[4] = {0, 1, 0, -1};
  return axis_cs(axis, c[m & 3], s[m & 3]);
}

/// Random and hard elements of each kind for one call's parameters (the quaternions stored in
/// its order, the near-lock cases built for its sequence).
class Gen {
 public:
  Gen(std::uint64_t seed, const Params& p) : rng_(seed), p_(p) {}

  std::vector<Elem> random(Kind k, int count) {
    std::vector<Elem> out;
    for (int i = 0; i < count; ++i) {
      switch (k) {
        case Kind::quat: out.push_back(quat(rng_.quat().cast<double>(), "random")); break;
        case Kind::matrix: out.push_back(matrix(ref::random_rotation(rng_).rounded, "random")); break;
        case Kind::angles: {
          const double r = i % 2 ? 4.0 : pi;  // half of them beyond the canonical ranges
          out.push_back(vec({rng_.uniform(-r, r), rng_.uniform(-r, r), rng_.uniform(-r, r)}, "random"));
          break;
        }
        case Kind::rotvec: out.push_back(vec(rng_.unit_vector() * rng_.uniform(0, 7), "random")); break;
        case Kind::point: out.push_back(vec({rng_.uniform(-10, 10), rng_.uniform(-10, 10), rng_.uniform(-10, 10)}, "random")); break;
        case Kind::mrp: out.push_back(vec(rng_.unit_vector() * rng_.uniform(0, 3), "random")); break;  // shadows too
        case Kind::angle:  // outputs only
        case Kind::none: break;
      }
    }
    return out;
  }

  std::vector<Elem> hard(Kind k) {
    std::vector<Elem> h;
    switch (k) {
      case Kind::quat: hard_quats(h); break;
      case Kind::matrix: hard_matrices(h); break;
      case Kind::angles: hard_angles(h); break;
      case Kind::rotvec: hard_rotvecs(h); break;
      case Kind::point: hard_points(h); break;
      case Kind::mrp: hard_mrps(h); break;
      case Kind::angle:
      case Kind::none: break;
    }
    // NaN and Inf in every storage position of a valid element.
    const Elem valid = random(k, 1)[0];
    for (int c = 0; c < width(k); ++c)
      for (double bad : {nan, inf, -inf}) {
        Elem e = valid;
        e.v[static_cast<std::size_t>(c)] = bad;
        e.tag = ref::shortest(bad) + " at position " + std::to_string(c);
        e.status = code(Status::non_finite);
        h.push_back(e);
      }
    return h;
  }

  /// Pairs for the two-quaternion operations: equal, opposite, nearly equal and nearly
  /// opposite, orthogonal, and q0 · q1 so close to 0 that its sign depends on the order in
  /// which the four products are added.
  std::vector<std::pair<Elem, Elem>> quat_pairs() {
    std::vector<std::pair<Elem, Elem>> out;
    const Vector4d q = rng_.quat().cast<double>();
    const Vector4d tiny_turn = (ref::qmul(q.cast<ref::ld>(), ref::axis_quat(1, 1e-10L))).cast<double>();
    out.emplace_back(quat(q, "q"), quat(q, "the same q"));
    out.emplace_back(quat(q, "q"), quat(-q, "−q"));
    out.emplace_back(quat(q, "q"), quat(tiny_turn, "q turned by 1e-10"));
    out.emplace_back(quat(q, "q"), quat(-tiny_turn, "−(q turned by 1e-10)"));
    out.emplace_back(quat({1, 0, 0, 0}, "identity"), quat({0, 1, 0, 0}, "π about x (q0 · q1 = 0)"));
    const double s = std::sqrt(0.5);
    for (double d : {1e-17, -1e-17, 3e-17, -3e-17})
      out.emplace_back(quat({0.5, 0.5, 0.5, 0.5}, "(½, ½, ½, ½)"),
                       quat({s, -s, d, 0}, "(√½, −√½, " + ref::shortest(d) + ", 0): q0 · q1 ≈ " + ref::shortest(d / 2)));
    return out;
  }

 private:
  Elem quat(const Vector4d& wxyz, std::string tag, int status = 0) {
    Elem e;
    const Vector4d s = stored(wxyz, p_.order);
    for (int k = 0; k < 4; ++k) e.v[static_cast<std::size_t>(k)] = s[k];
    e.tag = std::move(tag);
    e.status = status;
    return e;
  }
  /// A quaternion refused as non-unit unless normalizing.
  Elem non_unit(const Vector4d& wxyz, std::string tag) {
    return quat(wxyz, std::move(tag), p_.normalize ? 0 : code(Status::non_unit_quaternion));
  }
  Elem matrix(const Matrix3d& M, std::string tag, int status = 0) {
    Elem e;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) e.v[static_cast<std::size_t>(3 * r + c)] = M(r, c);
    e.tag = std::move(tag);
    e.status = status;
    return e;
  }
  Elem vec(const Vector3d& v, std::string tag, int status = 0) {
    Elem e;
    for (int k = 0; k < 3; ++k) e.v[static_cast<std::size_t>(k)] = v[k];
    e.tag = std::move(tag);
    e.status = status;
    return e;
  }
  Vector4d unit_q() { return rng_.quat().cast<double>(); }
  Vector3d axis() { return rng_.unit_vector(); }

  void hard_quats(std::vector<Elem>& h) {
    const double tol = unit_norm_tolerance<double>();
    h.push_back(quat({1, 0, 0, 0}, "identity"));
    h.push_back(quat({-1, 0, 0, 0}, "−identity"));
    h.push_back(quat({0, 1, 0, 0}, "π about x"));
    h.push_back(quat({0, 0, 0, -1}, "π about −z"));
    Vector3d n = axis();
    h.push_back(quat({0, n[0], n[1], n[2]}, "π about a random axis"));
    for (int k : {1, 4, 8, 12, 15, 16, 17, 30})
      for (double sign : {1.0, -1.0}) {
        const double w = sign * std::pow(10.0, -k);
        n = axis() * std::sqrt(1 - w * w);
        h.push_back(quat({w, n[0], n[1], n[2]}, "near π: w = " + ref::shortest(w)));
      }
    for (double a : {1e-4, 1e-8, 1e-16, 1e-20, 1e-100, 1e-300, 1e-310, 5e-324}) {
      n = axis() * a;
      h.push_back(quat({std::sqrt(1 - a * a), n[0], n[1], n[2]}, "tiny angle: |v| = " + ref::shortest(a)));
    }
    h.push_back(quat({-1, 0, 5e-324, 0}, "tiny angle, w = −1, subnormal v"));
    // |‖q‖ − 1| at the tolerance ± ulp (refused beyond it), and at half of it ± ulp (the lane
    // check's bound), on the exact norms of (s, 0, 0, 0); and on a random unit quaternion.
    for (double s0 : {1 + tol, 1 - tol})
      for (int k : {0, 1}) {
        const double s = ulp_steps(s0, s0 > 1 ? k : -k);
        h.push_back(k == 0 ? quat({s, 0, 0, 0}, "‖q‖ − 1 = ±tolerance") : non_unit({0, 0, s, 0}, "‖q‖ − 1 = ±(tolerance + ulp)"));
      }
    for (int k : {-1, 0, 1}) h.push_back(quat({ulp_steps(1 + tol / 2, k), 0, 0, 0}, "‖q‖ − 1 = tolerance/2 + " + std::to_string(k) + " ulp"));
    const Vector4d u = unit_q();
    h.push_back(quat(u * (1 + 0.5 * tol), "unit q × (1 + tolerance/2)"));
    h.push_back(quat(u * (1 - 0.98 * tol), "unit q × (1 − 0.98 tolerance)"));
    h.push_back(non_unit(u * (1 + 1.02 * tol), "unit q × (1 + 1.02 tolerance)"));
    h.push_back(non_unit(u * 2, "unit q × 2"));
    // Zero (refused even when normalizing), huge and tiny (refused unless normalizing).
    h.push_back(quat({0, 0, 0, 0}, "zero", code(Status::zero_quaternion)));
    h.push_back(quat({-0.0, 0, -0.0, 0}, "−0 zero", code(Status::zero_quaternion)));
    for (double s : {1e300, 1e-300, 1e-310})
      h.push_back(non_unit(unit_q() * s, "unit q × " + ref::shortest(s)));
    h.push_back(non_unit({DBL_MAX, DBL_MAX, 0, 0}, "(DBL_MAX, DBL_MAX, 0, 0): the norm overflows"));
    h.push_back(non_unit({0, 0, 5e-324, 0}, "(0, 0, 5e-324, 0)"));
    lock_quats(h);
  }

  void hard_matrices(std::vector<Elem>& h) {
    const double tol = orthonormality_tolerance<double>();
    const Matrix3d I = Matrix3d::Identity();
    h.push_back(matrix(I, "identity"));
    for (int a = 0; a < 3; ++a) h.push_back(matrix(quarter_turns(a, 2), "π about axis " + std::to_string(a)));
    Vector3d n = axis();
    h.push_back(matrix(2 * n * n.transpose() - I, "π about a random axis"));
    Matrix3d D;
    D << 0, -1, 0, -1, 0, 0, 0, 0, -1;  // π about (1, −1, 0)/√2
    h.push_back(matrix(D, "π about (1, −1, 0)/√2"));
    for (int k : {4, 8, 12, 16}) {
      const ref::ld w = std::pow(10.0L, -k);
      const ref::Vec3 v = axis().cast<ref::ld>() * std::sqrt(1 - w * w);
      h.push_back(matrix(ref::quat_matrix(ref::Vec4(w, v[0], v[1], v[2])).cast<double>(), "near π: w = 1e-" + std::to_string(k)));
    }
    for (double a : {1e-4, 1e-8, 1e-12, 1e-16, 1e-20, 1e-100, 1e-300, 1e-310})
      h.push_back(matrix(ref::rodrigues(axis().cast<ref::ld>(), a).cast<double>(), "tiny angle " + ref::shortest(a)));
    // max|MᵀM − I| at the tolerance (diag(1 + δ, 1, 1): 2δ), beyond it, at half of it (the lane
    // check's bound); and random rotations scaled just inside and outside.
    for (double d : {tol / 4, next_up(tol / 4), tol / 2, next_up(1 + tol / 2) - 1, tol / 2 + 2 * eps}) {
      Matrix3d M = I;
      M(0, 0) = 1 + d;
      h.push_back(matrix(M, "diag(1 + " + ref::shortest(d) + ", 1, 1)", -1));
      M(0, 0) = 1 - d;
      h.push_back(matrix(M, "diag(1 − " + ref::shortest(d) + ", 1, 1)", -1));
    }
    const Matrix3d R = ref::random_rotation(rng_).rounded;
    h.push_back(matrix(R * (1 + 0.49 * tol), "R × (1 + 0.49 tolerance)"));
    h.push_back(matrix(R * (1 - 0.49 * tol), "R × (1 − 0.49 tolerance)"));
    h.push_back(matrix(R * (1 + 0.51 * tol), "R × (1 + 0.51 tolerance)", code(Status::not_a_rotation)));
    h.push_back(matrix(R * (1 - 0.51 * tol), "R × (1 − 0.51 tolerance)", code(Status::not_a_rotation)));
    // Reflections (det < 0), and matrices that are no rotation at all.
    const int reflection = code(Status::reflection), not_rotation = code(Status::not_a_rotation);
    h.push_back(matrix(-I, "−I", reflection));
    h.push_back(matrix(Eigen::Vector3d(1, 1, -1).asDiagonal(), "diag(1, 1, −1)", reflection));
    h.push_back(matrix(-R, "−R", reflection));
    Matrix3d swapped = R;
    swapped.col(0).swap(swapped.col(1));
    h.push_back(matrix(swapped, "R with two columns swapped", reflection));
    h.push_back(matrix(-2 * I, "−2I", reflection));
    h.push_back(matrix(Matrix3d::Zero(), "zero matrix", not_rotation));
    h.push_back(matrix(2 * I, "2I", not_rotation));
    h.push_back(matrix(Matrix3d::Ones(), "all ones (det 0)", not_rotation));
    h.push_back(matrix(R + Matrix3d::Constant(1e-6), "R + 1e-6", not_rotation));
    h.push_back(matrix(R * 1e200, "R × 1e200", not_rotation));
    h.push_back(matrix(R * 1e-200, "R × 1e-200", not_rotation));
    h.push_back(matrix(I * DBL_MAX, "DBL_MAX I", not_rotation));
    lock_matrices(h);
  }

  void hard_angles(std::vector<Elem>& h) {
    h.push_back(vec({0, 0, 0}, "zero"));
    h.push_back(vec({pi, pi, pi}, "(π, π, π)"));
    h.push_back(vec({-pi, -pi, -pi}, "(−π, −π, −π)"));
    h.push_back(vec({1e-300, 5e-324, -1e-310}, "tiny and subnormal"));
    h.push_back(vec({1e9, next_up(1e9), -1e9}, "1e9 (the lanes' bound) and 1e9 + ulp"));
    h.push_back(vec({1e10, 0.3, -1e10}, "±1e10"));
    h.push_back(vec({1e300, -1e300, 1e300}, "±1e300"));
    h.push_back(vec({DBL_MAX, -DBL_MAX, DBL_MAX}, "±DBL_MAX"));
    h.push_back(vec({-2.5, 1e22, 0.7}, "middle angle 1e22"));
    // The middle angle at the lock (±π/2 Tait–Bryan, 0 and π proper Euler) ± a few ulp, ± 1e-15
    // and ± 1e-8, with outer angles zero, random, and ±π.
    const std::vector<double> locks = p_.seq.is_tait_bryan() ? std::vector<double>{ref::half_pi_d, -ref::half_pi_d}
                                                             : std::vector<double>{0.0, pi};
    for (double b0 : locks) {
      std::vector<double> betas;
      for (int k = -3; k <= 3; ++k) betas.push_back(ulp_steps(b0, k));
      for (double d : {1e-15, 1e-8}) betas.insert(betas.end(), {b0 + d, b0 - d});
      for (double b : betas) {
        h.push_back(vec({0, b, 0}, "middle angle " + ref::shortest(b)));
        h.push_back(vec({rng_.angle(), b, rng_.angle()}, "middle angle " + ref::shortest(b) + ", random outer"));
        h.push_back(vec({pi, b, -pi}, "middle angle " + ref::shortest(b) + ", outer ±π"));
      }
    }
  }

  void hard_rotvecs(std::vector<Elem>& h) {
    h.push_back(vec({0, 0, 0}, "zero"));
    for (double a : {1e-4, next_down(1e-4), 1e-5, 1e-8, 1e-16, 1e-100, 1e-150, 1e-160, 1e-300})
      h.push_back(vec(axis() * a, "tiny: |r| = " + ref::shortest(a)));
    h.push_back(vec({5e-324, 0, 0}, "(5e-324, 0, 0)"));
    h.push_back(vec({1e-310, -1e-310, 1e-310}, "subnormal components"));
    // Lengths near π (±ulp), 2π, the lanes' bound 1024 and beyond.
    for (int k = -2; k <= 2; ++k) {
      const double l = ulp_steps(pi, k);
      h.push_back(vec({l, 0, 0}, "(π " + std::to_string(k) + " ulp, 0, 0)"));
      h.push_back(vec(axis() * l, "|r| = π " + std::to_string(k) + " ulp"));
    }
    h.push_back(vec({0, -pi, 0}, "(0, −π, 0)"));
    for (double l : {2 * pi, 1.5 * pi, 1023.999, 1024.001, 1e6, 1e12, 1e15})
      h.push_back(vec(axis() * l, "|r| = " + ref::shortest(l)));
    // Too long (beyond rotation_vector_length_limit, not along an axis) or overflowing.
    const int overflow = code(Status::overflow);
    const double limit = detail::rotation_vector_length_limit<double>();
    for (double l : {0.999 * limit, 1.001 * limit})
      h.push_back(vec(Vector3d(1, 1, 1).normalized() * l, "|r| = " + ref::shortest(l) + " (the limit × 0.999/1.001)", -1));
    h.push_back(vec(axis() * 1e23, "|r| = 1e23", overflow));
    h.push_back(vec(axis() * 1e300, "|r| = 1e300", overflow));
    h.push_back(vec({1e300, 0, 0}, "(1e300, 0, 0): along an axis, the length is exact"));
    h.push_back(vec({0, -DBL_MAX, 0}, "(0, −DBL_MAX, 0)"));
    h.push_back(vec({1e308, 1e308, 0}, "(1e308, 1e308, 0): the length overflows", overflow));
    h.push_back(vec({DBL_MAX, DBL_MAX, DBL_MAX}, "(DBL_MAX, DBL_MAX, DBL_MAX)", overflow));
  }

  /// MRPs at and around ‖p‖ = 1 (θ = π, where p and its shadow meet), zero, tiny and huge ones
  /// (the shadow of 1e308 components is ~1e-308), and along the axes.
  void hard_mrps(std::vector<Elem>& h) {
    h.push_back(vec({0, 0, 0}, "zero"));
    h.push_back(vec({-0.0, 0, -0.0}, "(−0, 0, −0)"));
    for (int k = -2; k <= 2; ++k) {
      h.push_back(vec({ulp_steps(1, k), 0, 0}, "(1 " + std::to_string(k) + " ulp, 0, 0)"));
      h.push_back(vec(axis() * ulp_steps(1, k), "|p| = 1 " + std::to_string(k) + " ulp"));
    }
    h.push_back(vec({0, 0, -1}, "(0, 0, −1): π about −z"));
    for (double a : {1e-8, 1e-160, 1e-300, 1e8, 1e160, 1e300})
      h.push_back(vec(axis() * a, "|p| = " + ref::shortest(a)));
    h.push_back(vec({5e-324, 0, -1e-310}, "subnormal components"));
    h.push_back(vec({1e308, -1e308, 1e308}, "(1e308, −1e308, 1e308): ‖p‖ overflows"));
    h.push_back(vec({DBL_MAX, DBL_MAX, DBL_MAX}, "(DBL_MAX, DBL_MAX, DBL_MAX)"));
  }

  void hard_points(std::vector<Elem>& h) {
    h.push_back(vec({0, 0, 0}, "zero"));
    h.push_back(vec({1, 0, 0}, "x"));
    h.push_back(vec({1e-300, 5e-324, -1e-310}, "tiny and subnormal"));
    h.push_back(vec({1e150, -1e150, 1e150}, "±1e150 (the lanes' bound)"));
    h.push_back(vec({next_up(1e150), 0, 0}, "1e150 + ulp"));
    h.push_back(vec(axis() * 1e200, "|v| = 1e200"));
    h.push_back(vec({1e300, 1e300, 1e300}, "1e300"));
    h.push_back(vec({DBL_MAX, -DBL_MAX, 0}, "±DBL_MAX"));
  }

  /// Exact matrices at a chosen gimbal-lock measure m: the rotation about the middle axis with
  /// cos (Tait–Bryan) or sin (proper Euler) equal to m, between exact quarter turns about the
  /// outer axes; the lock measure of the extraction (cos β or sin β, CONVENTIONS §2) is then m
  /// exactly, so the lock flag is known: m <= gimbal_lock_tolerance.
  void lock_matrices(std::vector<Elem>& h) {
    const EulerSequence& s = p_.seq;
    const int left = s.is_intrinsic() ? s.axis(0) : s.axis(2), mid = s.axis(1), right = s.is_intrinsic() ? s.axis(2) : s.axis(0);
    for (const auto& [m, threshold] : lock_measures())
      for (double sign : {1.0, -1.0})
        for (const auto& [q1, q2] : {std::pair{0, 0}, std::pair{1, 3}, std::pair{2, 1}}) {
          const Matrix3d B = s.is_tait_bryan() ? axis_cs(mid, m, sign) : axis_cs(mid, sign, m);
          Elem e = matrix(quarter_turns(left, q1) * B * quarter_turns(right, q2),
                          s.to_string() + " lock measure " + ref::shortest(m) + (sign > 0 ? "" : ", other lock") +
                              ", outer quarter turns " + std::to_string(q1) + ", " + std::to_string(q2));
          e.lock = m <= gimbal_lock_tolerance<double>();
          e.threshold = threshold;
          h.push_back(e);
        }
  }

  /// Quaternions at a chosen lock measure: proper Euler, (1, m/2 e_j) and (m/2, e_j) (lock
  /// measure m exactly, with exact half turns about the first axis too); Tait–Bryan,
  /// (w, v e_j) with w and v a few ulp off √½ (the lock measure ≈ √2 |w − v| straddles the
  /// threshold); and the quaternions of the lock matrices.
  void lock_quats(std::vector<Elem>& h) {
    const EulerSequence& s = p_.seq;
    const int first = s.is_intrinsic() ? s.axis(0) : s.axis(2), mid = s.axis(1);
    if (s.is_proper_euler()) {
      for (const auto& [m, threshold] : lock_measures())
        for (int form = 0; form < 4; ++form) {
          ref::Vec4 q(form % 2 ? m / 2 : 1, 0, 0, 0);
          q[1 + mid] = form % 2 ? 1 : m / 2;
          ref::Vec4 half_turn(0, 0, 0, 0);  // π about the first axis: the product has exact entries
          half_turn[1 + first] = 1;
          if (form >= 2) q = ref::qmul(half_turn, q);
          Elem e = quat(q.cast<double>(), s.to_string() + " lock measure " + ref::shortest(m) + " form " + std::to_string(form));
          e.lock = m <= gimbal_lock_tolerance<double>();
          e.threshold = threshold;
          h.push_back(e);
        }
    } else {
      const double r = std::sqrt(0.5);
      for (int k = -4; k <= 4; ++k)
        for (double sign : {1.0, -1.0}) {
          Vector4d q(ulp_steps(r, k), 0, 0, 0);
          q[1 + mid] = sign * r;
          Elem e = quat(q, s.to_string() + " near lock: w = √½ " + std::to_string(k) + " ulp, v = " + (sign > 0 ? "" : "−") + "√½");
          e.threshold = true;
          h.push_back(e);
        }
    }
    std::vector<Elem> mats;
    lock_matrices(mats);
    for (std::size_t i = 0; i < mats.size(); i += 3) {
      Elem e = quat(UnitQuaterniond::from_rotation_matrix(RotationMatrixd(as_matrix(mats[i].v.data()))).coeffs_wxyz(),
                    "quaternion of " + mats[i].tag);
      e.threshold = mats[i].threshold;
      h.push_back(e);
    }
  }

  /// Lock measures around gimbal_lock_tolerance (± 2 ulp: `threshold`) and further away.
  static std::vector<std::pair<double, bool>> lock_measures() {
    const double t = gimbal_lock_tolerance<double>();
    std::vector<std::pair<double, bool>> m{{0, false}, {1e-300, false}, {t / 2, false}, {2 * t, false}, {1e-12, false}, {1e-8, false}};
    for (int k = -2; k <= 2; ++k) m.emplace_back(ulp_steps(t, k), true);
    return m;
  }

  ref::Rng rng_;
  Params p_;
};

/// The inputs of one call: every hard element of each input (paired with random partners),
/// random elements around them, and the special pairs of the two-quaternion operations.
Inputs make_inputs(const Op& op, const Params& p, std::uint64_t seed) {
  Gen g(seed, p);
  Inputs in;
  const std::vector<Elem> ha = g.hard(op.a), ra = g.random(op.a, 40);
  if (op.b == Kind::none) {
    for (std::size_t i = 0; i < 20; ++i) in.add(op, ra[i], nullptr);
    for (const Elem& e : ha) in.add(op, e, nullptr);
    for (std::size_t i = 20; i < ra.size(); ++i) in.add(op, ra[i], nullptr);
    return in;
  }
  const std::vector<Elem> hb = g.hard(op.b), rb = g.random(op.b, 40);
  for (std::size_t i = 0; i < ha.size(); ++i) in.add(op, ha[i], &rb[i % rb.size()]);
  for (std::size_t i = 0; i < hb.size(); ++i) in.add(op, ra[i % ra.size()], &hb[i]);
  for (std::size_t i = 0; i < ra.size(); ++i) in.add(op, ra[i], &rb[i]);
  for (std::size_t i = 0; i < ha.size(); i += 5) in.add(op, ha[i], &hb[(3 * i) % hb.size()]);
  if (op.b == Kind::quat)
    for (const auto& [q0, q1] : g.quat_pairs()) in.add(op, q0, &q1);
  return in;
}

std::uint64_t seed_of(const Op& op, std::size_t k) { return 20261217u + 1000u * static_cast<std::uint64_t>(&op - kOps) + k; }

// ---- running and checking ---------------------------------------------------------------------

enum class Alias { none, out_is_a, out_is_b };

/// The batch's answer for one call, with its per-element arrays.
struct BatchRun {
  std::vector<double> out;
  std::vector<std::uint8_t> status, lock;
  batch::Report report;
};

BatchRun run_batch(const Op& op, const Params& p, const Inputs& in, unsigned threads = 1, Alias alias = Alias::none,
              bool arrays = true) {
  BatchRun r;
  r.out.assign(in.n * static_cast<std::size_t>(width(op.out)), -1234.5);  // every output must be written
  r.status.assign(in.n, 0xA5);
  r.lock.assign(in.n, 0xA5);
  batch::Options o;
  o.threads = threads;
  o.normalize = p.normalize;
  o.policy = p.policy;
  if (arrays) o.status = r.status.data(), o.gimbal_lock = r.lock.data();
  std::vector<double> a = in.a, b = in.b;  // aliasing writes over the inputs
  double* out = alias == Alias::out_is_a ? a.data() : alias == Alias::out_is_b ? b.data() : r.out.data();
  r.report = op.run(a.data(), op.b == Kind::none ? nullptr : b.data(), out, in.n, p, o);
  if (alias == Alias::out_is_a) r.out = a;
  if (alias == Alias::out_is_b) r.out = b;
  return r;
}

void expect_same_report(const batch::Report& a, const batch::Report& b, const std::string& what) {
  EXPECT_EQ(a.invalid, b.invalid) << what;
  EXPECT_EQ(a.gimbal_lock, b.gimbal_lock) << what;
  EXPECT_EQ(a.first_invalid, b.first_invalid) << what;
}

/// Bit for bit the same outputs, statuses, flags and report.
void expect_identical(const BatchRun& a, const BatchRun& b, const std::string& what) {
  ASSERT_EQ(a.out.size(), b.out.size()) << what;
  std::size_t differ = 0, first = 0;
  for (std::size_t k = 0; k < a.out.size(); ++k)
    if (std::memcmp(&a.out[k], &b.out[k], sizeof(double)) != 0 && differ++ == 0) first = k;
  EXPECT_EQ(differ, 0u) << what << ": first differing output value " << first << ": " << a.out[first] << " vs " << b.out[first];
  EXPECT_EQ(a.status, b.status) << what;
  EXPECT_EQ(a.lock, b.lock) << what;
  expect_same_report(a.report, b.report, what);
}

/// The batch run `r` of `in` against the scalar API, element by element (file comment).
void expect_agrees(const Op& op, const Params& p, const Inputs& in, const BatchRun& r, Summary& sum) {
  const bool exact = scalar_tier();
  const int wa = width(op.a), wb = width(op.b), wo = width(op.out);
  batch::Report want;
  int failures = 0;
  std::size_t threshold_locked = 0, threshold_free = 0;
  for (std::size_t i = 0; i < in.n; ++i) {
    const double* a = &in.a[i * static_cast<std::size_t>(wa)];
    const double* b = wb ? &in.b[i * static_cast<std::size_t>(wb)] : nullptr;
    const double* got = &r.out[i * static_cast<std::size_t>(wo)];
    const Outcome s = scalar_outcome(op, p, a, b);
    std::string problem = s.note;
    if (in.status[i] >= 0 && in.status[i] != s.input_status)
      problem += " [test construction: meant to have status " + std::to_string(in.status[i]) + ", the rule gives " +
                 std::to_string(s.input_status) + "]";
    sum.statuses.insert(s.status);
    if (r.status[i] != s.status) problem += " status " + std::to_string(r.status[i]) + ", expected " + std::to_string(s.status);
    if (r.lock[i] != s.lock) problem += " gimbal_lock flag " + std::to_string(r.lock[i]) + ", expected " + std::to_string(s.lock);
    if (in.lock[i] >= 0 && op.uses_policy() && s.status == 0 && s.lock != (in.lock[i] == 1))
      problem += " the scalar API's gimbal-lock flag is " + std::to_string(s.lock) + " where the lock measure says " +
                 std::to_string(in.lock[i]);
    if (s.status != 0) {
      for (int c = 0; c < wo; ++c)
        if (!std::isnan(got[c])) problem += " a refused element's output is not NaN";
      ++want.invalid;
      want.first_invalid = std::min(want.first_invalid, i);
      ++sum.refused;
    } else {
      const Gap g = gap(op.out, p, s.out, got);
      sum.max_ulp = std::fmax(sum.max_ulp, g.ulp);
      sum.max_rad = std::fmax(sum.max_rad, g.rad);
      if (exact && !g.identical) problem += " not bit-identical to the scalar API (scalar tier)";
      if (!g.within) problem += " beyond " + ref::shortest(kMaxUlp) + " ulp / " + ref::shortest(kMaxRad) + " rad";
      want.gimbal_lock += s.lock;
      sum.locked += s.lock;
      if (in.threshold[i]) ++(s.lock ? threshold_locked : threshold_free);
    }
    if (!problem.empty() && ++failures <= 8)
      ADD_FAILURE() << op.name << " [" << describe(p) << "] element " << i << " of " << in.n << " ("
                    << (i < in.tag.size() ? in.tag[i] : "")
                    << "):" << problem << "\n  input  " << show(a, wa) << (b ? " " + show(b, wb) : "")
                    << "\n  scalar " << show(s.out, wo) << " status " << s.status << " lock " << s.lock
                    << "\n  batch  " << show(got, wo) << " status " << int(r.status[i]) << " lock " << int(r.lock[i]);
  }
  if (failures > 8) ADD_FAILURE() << op.name << " [" << describe(p) << "]: " << failures - 8 << " more failing elements";
  expect_same_report(r.report, want, std::string(op.name) + " [" + describe(p) + "] Report");
  // The near-threshold cases really straddle gimbal_lock_tolerance.
  if (op.uses_policy() && in.n > 100) {
    EXPECT_GT(threshold_locked, 0u) << op.name << " [" << describe(p) << "]";
    EXPECT_GT(threshold_free, 0u) << op.name << " [" << describe(p) << "]";
  }
  ++sum.calls;
  sum.elements += in.n;
}

class BatchOp : public ::testing::TestWithParam<int> {
 protected:
  const Op& op() const { return kOps[GetParam()]; }
};

// ---- per-element agreement -----------------------------------------------------------------------

// Every parameter combination of the operation (24 sequences × 2 policies × 2 orders × normalize
// or not, as it applies), on its random and hard inputs; the same call without the status and
// gimbal_lock arrays gives the same outputs and Report.
TEST_P(BatchOp, AgreesWithTheScalarApiPerElement) {
  Summary sum;
  const std::vector<Params> ps = params_for(op());
  for (std::size_t k = 0; k < ps.size(); ++k) {
    const Inputs in = make_inputs(op(), ps[k], seed_of(op(), k));
    const BatchRun r = run_batch(op(), ps[k], in);
    expect_agrees(op(), ps[k], in, r, sum);
    BatchRun bare = run_batch(op(), ps[k], in, 1, Alias::none, false);
    bare.status = r.status, bare.lock = r.lock;
    expect_identical(r, bare, std::string(op().name) + " without status/gimbal_lock arrays");
  }
  // Every documented reason an input of this operation can be refused for (batch.hpp) occurred.
  std::set<int> reasons{0};
  for (Kind k : {op().a, op().b}) {
    if (k != Kind::none) reasons.insert(code(Status::non_finite));
    if (k == Kind::quat) reasons.insert(code(Status::zero_quaternion));
    if (k == Kind::quat && !op().always_normalizes()) reasons.insert(code(Status::non_unit_quaternion));
    if (k == Kind::matrix) reasons.insert({code(Status::not_a_rotation), code(Status::reflection)});
    if (k == Kind::rotvec) reasons.insert(code(Status::overflow));
  }
  if (op().uses_t()) reasons.insert(code(Status::overflow));
  EXPECT_EQ(sum.statuses, reasons) << op().name;
  sum.print("agreement", op().name);
}

// Short batches and every lane position: n = 0 … 17 and a few more (tails of every SIMD width),
// starting at different elements of the inputs; n = 0 with null arrays does nothing.
TEST_P(BatchOp, TailsAndLanePositions) {
  Summary sum;
  const Params p{QuatOrder::xyzw, sequences::xzx, GimbalLockPolicy::zero_first, op().uses_normalize()};
  const Inputs all = make_inputs(op(), p, seed_of(op(), 999));
  for (std::size_t n = 0; n <= 33; n += n < 17 ? 1 : 8)
    for (std::size_t from : {0, 1, 3, 7, 50}) {
      const Inputs in = all.slice(op(), from, n);
      expect_agrees(op(), p, in, run_batch(op(), p, in), sum);
    }
  const batch::Report none = op().run(nullptr, nullptr, nullptr, 0, p, batch::Options{});
  expect_same_report(none, batch::Report{}, "n = 0, null arrays");
  sum.print("tails", op().name);
}

// n > 2 × 16384 (the engine's minimum per thread), so threads = 2 and threads = 0 (every hardware
// thread) split the work: bit for bit the results of threads = 1; the first refused element is
// found in whichever thread's part it lies.
TEST_P(BatchOp, ThreadsGiveIdenticalResults) {
  Summary sum;
  const Params p{QuatOrder::xyzw, sequences::YXY, GimbalLockPolicy::zero_third, op().always_normalizes()};
  const std::size_t n = 2 * 16384 + 1003;
  const Inputs small = make_inputs(op(), p, seed_of(op(), 555));
  const Inputs big = small.slice(op(), 0, n, false);
  const BatchRun one = run_batch(op(), p, big, 1);
  for (unsigned t : {2u, 0u, 3u}) expect_identical(one, run_batch(op(), p, big, t), "threads = " + std::to_string(t));
  // The big batch repeats the small one's elements: each gets the same status and lock flag
  // (which agree with the scalar API there).
  const BatchRun ref_run = run_batch(op(), p, small, 1);
  expect_agrees(op(), p, small, ref_run, sum);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < n; ++i)
    differ += one.status[i] != ref_run.status[i % small.n] || one.lock[i] != ref_run.lock[i % small.n];
  EXPECT_EQ(differ, 0u) << "elements whose status or lock flag depends on their place in the batch";

  // Valid elements only, then two NaN ones in the second thread's half.
  Gen g(seed_of(op(), 556), p);
  Inputs late;
  const std::vector<Elem> ra = g.random(op().a, 97), rb = g.random(op().b == Kind::none ? Kind::point : op().b, 97);
  for (std::size_t i = 0; i < 97; ++i) late.add(op(), ra[i], op().b == Kind::none ? nullptr : &rb[i]);
  late = late.slice(op(), 0, n, false);
  for (std::size_t i : {n / 2 + 101, n - 2}) late.a[i * static_cast<std::size_t>(width(op().a))] = nan;
  for (unsigned t : {1u, 2u, 0u}) {
    const BatchRun r = run_batch(op(), p, late, t);
    EXPECT_EQ(r.report.invalid, 2u) << "threads = " << t;
    EXPECT_EQ(r.report.first_invalid, n / 2 + 101) << "threads = " << t;
  }
  sum.print("threads", op().name);
}

// Pointers must be non-null when n > 0: invalid_input before any work, naming the function.
TEST_P(BatchOp, NullArraysThrowNamingTheFunction) {
  const Params p;
  std::vector<double> a(9, 0.0), b(9, 0.0), out(9, 7.0);
  a[0] = b[0] = a[4] = a[8] = 1;  // the identity in any input kind (and a valid point)
  for (int which = 0; which < 3; ++which) {
    if (which == 1 && op().b == Kind::none) continue;
    const double* pa = which == 0 ? nullptr : a.data();
    const double* pb = op().b == Kind::none || which == 1 ? nullptr : b.data();
    double* po = which == 2 ? nullptr : out.data();
    try {
      op().run(pa, pb, po, 1, p, batch::Options{});
      ADD_FAILURE() << op().name << ": no exception for null array " << which;
    } catch (const invalid_input& e) {
      EXPECT_EQ(e.function(), std::string("batch::") + op().name) << e.what();
      EXPECT_EQ(std::string(e.what()).rfind(std::string("rotkit::batch::") + op().name + ": ", 0), 0u) << e.what();
      EXPECT_TRUE(ref::contains(e.what(), "null"));
    }
    EXPECT_EQ(out, std::vector<double>(9, 7.0)) << op().name << ": an output was written before the throw";
  }
}

INSTANTIATE_TEST_SUITE_P(Batch, BatchOp, ::testing::Range(0, kOpCount),
                         [](const ::testing::TestParamInfo<int>& i) { return std::string(kOps[i.param].name); });

// ---- aliasing, slerp's t, containers, closed forms, the tier --------------------------------------

// batch.hpp: multiply `out` may be `a` or `b`, rotate `out` may be `v`, slerp `out` may be `q0` or
// `q1`, normalize_quat's and canonical_quat's `out` may be `q`. In place, every element — refused ones and the ones the lane check sends down the element
// path (non-unit within tolerance, huge, normalized, t·angle beyond the lanes' range) included —
// gets what it gets out of place.
TEST(BatchAliasing, InPlaceGivesTheOutOfPlaceResults) {
  Summary sum;
  const std::pair<const char*, Alias> cases[] = {{"multiply", Alias::out_is_a}, {"multiply", Alias::out_is_b},
                                                 {"rotate", Alias::out_is_b},   {"slerp", Alias::out_is_a},
                                                 {"slerp", Alias::out_is_b},    {"normalize_quat", Alias::out_is_a},
                                                 {"canonical_quat", Alias::out_is_a}};
  for (const auto& [name, alias] : cases) {
    const Op& op = op_named(name);
    for (const Params& p : {Params{QuatOrder::wxyz, sequences::ZYX, GimbalLockPolicy::zero_first, false, 0.3},
                            Params{QuatOrder::xyzw, sequences::ZYX, GimbalLockPolicy::zero_first, true, 1e10}}) {
      if (op.always_normalizes() && !p.normalize) continue;
      const Inputs in = make_inputs(op, p, seed_of(op, 777));
      const BatchRun in_place = run_batch(op, p, in, 1, alias);
      const std::string what = std::string(name) + (alias == Alias::out_is_a ? " out = a" : " out = b") + " [" + describe(p) + "]";
      expect_identical(run_batch(op, p, in), in_place, what);
      expect_agrees(op, p, in, in_place, sum);
    }
  }
  sum.print("aliasing", "multiply/rotate/slerp/normalize_quat/canonical_quat");
}

// A non-finite t is refused before any work, naming batch::slerp.
TEST(BatchSlerp, NonFiniteTThrowsBeforeAnyWork) {
  const double q0[4] = {1, 0, 0, 0}, q1[4] = {0, 1, 0, 0};
  for (double t : {nan, inf, -inf})
    for (std::size_t n : {1, 0}) {
      double out[4] = {7, 7, 7, 7};
      const std::string what = ref::thrown_message<invalid_input>([&] { batch::slerp(q0, q1, QuatOrder::wxyz, t, out, n); });
      EXPECT_EQ(what.rfind("rotkit::batch::slerp: ", 0), 0u) << what;
      EXPECT_TRUE(ref::contains(what, "t = " + ref::shortest(t))) << what;
      EXPECT_EQ(out[0], 7.0) << "t = " << t;
    }
}

// The readers the conversion engine and the batch engine share (conversion.hpp): the quaternion
// measurement (UnitQuaternion::measure) says what the checked factories and normalized() accept,
// status_of maps it to the status, and try_read_quaternion / try_read_rotation_matrix never throw
// and give the statuses of try_read_rotation and of the batch element path, for every hard input.
TEST(BatchReaders, MeasureAndStatusAgreeWithTheCheckedFactoriesAndTheEngines) {
  for (bool normalize : {false, true}) {
    const Params p{QuatOrder::wxyz, sequences::ZYX, GimbalLockPolicy::zero_first, normalize};
    Gen g(31337, p);
    std::vector<Elem> quats = g.hard(Kind::quat), more = g.random(Kind::quat, 20);
    quats.insert(quats.end(), more.begin(), more.end());
    for (const Elem& e : quats) {
      const Quaterniond raw = Quaterniond::from_wxyz(e.v[0], e.v[1], e.v[2], e.v[3]);
      const QuaternionDefect<double> d = UnitQuaterniond::measure(raw);
      bool checked = true, normalizable = true;
      try {
        (void)UnitQuaterniond::from_quaternion(raw);
      } catch (const invalid_quaternion&) {
        checked = false;
      }
      try {
        (void)UnitQuaterniond::normalized(raw);
      } catch (const invalid_quaternion&) {
        normalizable = false;
      }
      EXPECT_EQ(d.is_unit(unit_norm_tolerance<double>()), checked) << e.tag;
      EXPECT_EQ(d.is_normalizable(), normalizable) << e.tag;
      EXPECT_EQ(d.finite, std::isfinite(e.v[0]) && std::isfinite(e.v[1]) && std::isfinite(e.v[2]) && std::isfinite(e.v[3]))
          << e.tag;
      // status_of is the documented rule; the readers give it without throwing, and so do the
      // conversion engine and the batch element path.
      const Status want = static_cast<Status>(input_status(Kind::quat, e.v.data(), p));
      EXPECT_EQ(status_of(d, normalize), want) << e.tag;
      UnitQuaterniond q;
      EXPECT_EQ(try_read_quaternion(raw, normalize, q), want) << e.tag;
      if (want == Status::ok) {
        const UnitQuaterniond direct = normalize ? UnitQuaterniond::normalized(raw) : UnitQuaterniond::from_quaternion(raw);
        EXPECT_EQ(std::memcmp(q.coeffs_wxyz().data(), direct.coeffs_wxyz().data(), 4 * sizeof(double)), 0) << e.tag;
      }
      ConversionOptions o;
      o.normalize = normalize;
      ConvertedRotation<double> rot;
      ConversionReport<double> rep;
      const Status conv = try_read_rotation(Representation::of(RepresentationKind::quat_wxyz), e.v.data(), 4, o, rot, rep);
      // The conversion engine also refuses a normalized quaternion whose norm overflows (it
      // reports the norm); everything else is the same rule.
      if (!(normalize && want == Status::ok && !std::isfinite(d.norm))) {
        EXPECT_EQ(conv, want) << e.tag;
      }
      double out[4];
      std::uint8_t st = 0xA5;
      batch::Options bo;
      bo.normalize = normalize;
      bo.status = &st;
      batch::canonical_quat(e.v.data(), QuatOrder::wxyz, out, 1, bo);
      EXPECT_EQ(st, code(want)) << e.tag;
    }
    // Matrices: status_of(RotationMatrix::measure) is the documented rule and the readers'.
    std::vector<Elem> mats = g.hard(Kind::matrix);
    for (const Elem& e : mats) {
      const Status want = static_cast<Status>(input_status(Kind::matrix, e.v.data(), p));
      EXPECT_EQ(status_of(RotationMatrixd::measure(as_matrix(e.v.data()))), want) << e.tag;
      RotationMatrixd R;
      EXPECT_EQ(try_read_rotation_matrix<double>(as_matrix(e.v.data()), R), want) << e.tag;
      ConvertedRotation<double> rot;
      ConversionReport<double> rep;
      EXPECT_EQ(try_read_rotation(Representation::of(RepresentationKind::matrix), e.v.data(), 9, ConversionOptions{}, rot, rep), want)
          << e.tag;
    }
  }
}

// slerp at per-element times: element i is UnitQuaternion::slerp(q0_i, q1_i, t_i) — bit for bit on
// the scalar tier, within the SIMD bound elsewhere — on slerp's inputs (every hard quaternion and
// pair), each with times from [0, 1], its ends, extrapolation, t·angle beyond the lanes' range
// (1e10) and beyond the length limit (1e300), NaN and ±Inf (status 4 unless a quaternion is
// refused first); never throws. The same as the constant-t function where every t_i is that t,
// the same in place (out = q0, out = q1) and on any number of threads.
TEST(BatchSlerpAt, PerElementTimesAgreeWithTheScalarApi) {
  const Op& op = op_named("slerp");
  const std::vector<double> times = {0.3, 0, 1, -0.75, 2.5, 1e10, 1e300, nan, inf, -inf, 0.5, 1e-300};
  const bool exact = scalar_tier();
  Summary sum;
  std::set<int> statuses;
  for (const Params& p0 : {Params{QuatOrder::wxyz}, Params{QuatOrder::xyzw, sequences::ZYX, GimbalLockPolicy::zero_first, true}}) {
    Params p = p0;
    const Inputs in = make_inputs(op, p, seed_of(op, 4242)).slice(op, 0, 2 * 16384 + 77, false);
    std::vector<double> t(in.n);
    for (std::size_t i = 0; i < in.n; ++i) t[i] = times[(i * 7 + i / 13) % times.size()];
    const auto run_at = [&](unsigned threads, Alias alias, BatchRun& r) {
      r.out.assign(4 * in.n, -1234.5);
      r.status.assign(in.n, 0xA5);
      std::vector<double> a = in.a, b = in.b;
      batch::Options o;
      o.threads = threads;
      o.normalize = p.normalize;
      o.status = r.status.data();
      double* out = alias == Alias::out_is_a ? a.data() : alias == Alias::out_is_b ? b.data() : r.out.data();
      r.report = batch::slerp(a.data(), b.data(), p.order, t.data(), out, in.n, o);
      if (alias == Alias::out_is_a) r.out = a;
      if (alias == Alias::out_is_b) r.out = b;
    };
    BatchRun r;
    run_at(1, Alias::none, r);
    batch::Report want;
    int failures = 0;
    for (std::size_t i = 0; i < in.n; ++i) {
      p.t = t[i];
      int st = input_status(Kind::quat, &in.a[4 * i], p);
      if (st == 0) st = input_status(Kind::quat, &in.b[4 * i], p);
      if (st == 0 && !std::isfinite(t[i])) st = code(Status::non_finite);
      double w[4] = {nan, nan, nan, nan};
      if (st == 0) {
        try {
          put(UnitQuaterniond::slerp(quat_in(&in.a[4 * i], p), quat_in(&in.b[4 * i], p), t[i]), p, w);
        } catch (const invalid_input&) {
          st = code(Status::overflow);
        }
      }
      statuses.insert(st);
      const double* got = &r.out[4 * i];
      std::string problem;
      if (r.status[i] != st) problem += " status " + std::to_string(r.status[i]) + ", expected " + std::to_string(st);
      if (st != 0) {
        for (int k = 0; k < 4; ++k)
          if (!std::isnan(got[k])) problem += " a refused element's output is not NaN";
        ++want.invalid;
        want.first_invalid = std::min(want.first_invalid, i);
      } else {
        const Gap g = gap(Kind::quat, p, w, got);
        sum.max_ulp = std::fmax(sum.max_ulp, g.ulp);
        if (exact && !g.identical) problem += " not bit-identical to the scalar API (scalar tier)";
        if (!g.within) problem += " beyond the SIMD bound";
      }
      if (!problem.empty() && ++failures <= 8)
        ADD_FAILURE() << "slerp at t_i = " << t[i] << " [" << describe(p) << "] element " << i << ":" << problem
                      << "\n  input  " << show(&in.a[4 * i], 4) << " " << show(&in.b[4 * i], 4) << "\n  scalar "
                      << show(w, 4) << "\n  batch  " << show(got, 4);
    }
    expect_same_report(r.report, want, "slerp at per-element times [" + describe(p) + "]");
    ++sum.calls;
    sum.elements += in.n;
    sum.refused += want.invalid;
    for (unsigned threads : {2u, 0u}) {
      BatchRun r2;
      run_at(threads, Alias::none, r2);
      r2.lock = r.lock;
      expect_identical(r, r2, "threads = " + std::to_string(threads));
    }
    for (Alias alias : {Alias::out_is_a, Alias::out_is_b}) {
      BatchRun r2;
      run_at(1, alias, r2);
      r2.lock = r.lock;
      expect_identical(r, r2, alias == Alias::out_is_a ? "out = q0" : "out = q1");
    }
    // Every t_i equal: the constant-t function's outputs, statuses and Report.
    for (double tc : {0.3, -0.75, 1e10}) {
      std::fill(t.begin(), t.end(), tc);
      BatchRun per, one;
      run_at(1, Alias::none, per);
      p.t = tc;
      one = run_batch(op, p, in, 1);
      per.lock = one.lock;
      expect_identical(one, per, "t_i = " + ref::shortest(tc) + " everywhere");
    }
  }
  EXPECT_EQ(statuses, (std::set<int>{0, code(Status::non_finite), code(Status::zero_quaternion),
                                     code(Status::non_unit_quaternion), code(Status::overflow)}));
  // Null arrays (t included) throw naming batch::slerp; n = 0 with null arrays does nothing.
  const double q[4] = {1, 0, 0, 0};
  double out[4];
  const std::string what = ref::thrown_message<invalid_input>([&] { batch::slerp(q, q, QuatOrder::wxyz, nullptr, out, 1); });
  EXPECT_EQ(what.rfind("rotkit::batch::slerp: ", 0), 0u) << what;
  expect_same_report(batch::slerp(nullptr, nullptr, QuatOrder::wxyz, static_cast<const double*>(nullptr), nullptr, 0),
                     batch::Report{}, "n = 0");
  sum.print("per-element times", "slerp");
}

// ---- containers ---------------------------------------------------------------------------------

/// The containers of the container tests, n elements each: valid quaternions and matrices (some
/// at gimbal lock or at π), and plain vectors of which some are refused (NaN, Inf, too long).
struct Containers {
  std::vector<UnitQuaterniond> q, q2;
  std::vector<RotationMatrixd> R;
  std::vector<Vector3d> angles, rotvecs, points;
};

Containers make_containers(std::size_t n) {
  ref::Rng rng(20261218);
  Containers c;
  for (std::size_t i = 0; i < n; ++i) {
    const Vector4d a = rng.quat().cast<double>(), b = rng.quat().cast<double>();
    c.q.push_back(UnitQuaterniond::from_wxyz(a[0], a[1], a[2], a[3]));
    c.q2.push_back(UnitQuaterniond::from_wxyz(b[0], b[1], b[2], b[3]));
    c.R.push_back(RotationMatrixd(i % 5 == 1 ? quarter_turns(1, 1) : i % 5 == 2 ? quarter_turns(0, 2)  // locks of ZYX, zxz
                                                                  : ref::random_rotation(rng).rounded));
    c.angles.emplace_back(rng.angle(), i % 7 ? rng.angle() : ref::half_pi_d, rng.angle());
    c.rotvecs.push_back(rng.unit_vector() * rng.uniform(0, 7));
    c.points.emplace_back(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-5, 5));
  }
  c.q[3] = UnitQuaterniond::from_wxyz(0, 0, 0, 1);
  c.q[4] = UnitQuaterniond::from_rotation_matrix(RotationMatrixd(quarter_turns(1, 1)) * RotationMatrixd::Rx(0.3));
  c.q2[5] = c.q[5];
  c.angles[n - 3] = Vector3d(nan, 0, 0);
  c.angles[n - 2] = Vector3d(0, inf, 0);
  c.rotvecs[n - 4] = Vector3d(1e300, 1e300, 0);
  c.rotvecs[n - 2] = Vector3d(0, 0, -inf);
  c.points[n - 5] = Vector3d(1, -inf, 0);
  c.points[n - 1] = Vector3d(nan, 0, 0);
  return c;
}

/// Flat arrays of rotkit objects: quaternions wxyz, matrices row-major (batch.hpp's layouts).
std::vector<double> flat(const std::vector<UnitQuaterniond>& xs) {
  std::vector<double> f;
  for (const auto& x : xs) {
    const Vector4d c = x.coeffs_wxyz();
    f.insert(f.end(), c.data(), c.data() + 4);
  }
  return f;
}
std::vector<double> flat(const std::vector<RotationMatrixd>& xs) {
  std::vector<double> f(9 * xs.size());
  for (std::size_t i = 0; i < xs.size(); ++i) put(xs[i], &f[9 * i]);
  return f;
}
std::vector<double> flat(const std::vector<Vector3d>& xs) {
  std::vector<double> f;
  for (const auto& x : xs) f.insert(f.end(), x.data(), x.data() + 3);
  return f;
}

/// The flat array of the container an operation reads for input `which` (0 or 1).
std::vector<double> container_input(const Containers& c, Kind k, int which) {
  switch (k) {
    case Kind::quat: return flat(which == 0 ? c.q : c.q2);
    case Kind::matrix: return flat(c.R);
    case Kind::angles: return flat(c.angles);
    case Kind::rotvec: return flat(c.rotvecs);
    case Kind::point: return flat(c.points);
    case Kind::mrp: return flat(c.rotvecs);
    case Kind::angle:
    case Kind::none: break;
  }
  return {};
}

/// Runs a container overload into an output container that starts with the wrong size, and
/// returns its outputs as a flat array.
template <typename T, typename F>
batch::Report into(std::vector<double>& out, F call) {
  std::vector<T> xs(3);
  const batch::Report r = call(xs);
  out = flat(xs);
  return r;
}

using Quats = std::vector<UnitQuaterniond>;
using Mats = std::vector<RotationMatrixd>;
using Vecs = std::vector<Vector3d>;
using CP = const Containers&;
using VecOut = std::vector<double>&;

/// Each container overload, on the containers its array function's inputs come from.
const struct {
  const char* op;
  batch::Report (*run)(CP c, P p, BO o, VecOut out);
} kContainerOps[] = {
    {"quat_to_matrix", [](CP c, P, BO o, VecOut out) { return into<RotationMatrixd>(out, [&](Mats& x) { return batch::quat_to_matrix(c.q, x, o); }); }},
    {"matrix_to_quat", [](CP c, P, BO o, VecOut out) { return into<UnitQuaterniond>(out, [&](Quats& x) { return batch::matrix_to_quat(c.R, x, o); }); }},
    {"euler_to_matrix", [](CP c, P p, BO o, VecOut out) { return into<RotationMatrixd>(out, [&](Mats& x) { return batch::euler_to_matrix(p.seq, c.angles, x, o); }); }},
    {"euler_to_quat", [](CP c, P p, BO o, VecOut out) { return into<UnitQuaterniond>(out, [&](Quats& x) { return batch::euler_to_quat(p.seq, c.angles, x, o); }); }},
    {"matrix_to_euler", [](CP c, P p, BO o, VecOut out) { return into<Vector3d>(out, [&](Vecs& x) { return batch::matrix_to_euler(c.R, p.seq, x, o); }); }},
    {"quat_to_euler", [](CP c, P p, BO o, VecOut out) { return into<Vector3d>(out, [&](Vecs& x) { return batch::quat_to_euler(c.q, p.seq, x, o); }); }},
    {"rotvec_to_quat", [](CP c, P, BO o, VecOut out) { return into<UnitQuaterniond>(out, [&](Quats& x) { return batch::rotvec_to_quat(c.rotvecs, x, o); }); }},
    {"quat_to_rotvec", [](CP c, P, BO o, VecOut out) { return into<Vector3d>(out, [&](Vecs& x) { return batch::quat_to_rotvec(c.q, x, o); }); }},
    {"rotvec_to_matrix", [](CP c, P, BO o, VecOut out) { return into<RotationMatrixd>(out, [&](Mats& x) { return batch::rotvec_to_matrix(c.rotvecs, x, o); }); }},
    {"matrix_to_rotvec", [](CP c, P, BO o, VecOut out) { return into<Vector3d>(out, [&](Vecs& x) { return batch::matrix_to_rotvec(c.R, x, o); }); }},
    {"multiply", [](CP c, P, BO o, VecOut out) { return into<UnitQuaterniond>(out, [&](Quats& x) { return batch::multiply(c.q, c.q2, x, o); }); }},
    {"rotate", [](CP c, P, BO o, VecOut out) { return into<Vector3d>(out, [&](Vecs& x) { return batch::rotate(c.q, c.points, x, o); }); }},
    {"slerp", [](CP c, P p, BO o, VecOut out) { return into<UnitQuaterniond>(out, [&](Quats& x) { return batch::slerp(c.q, c.q2, p.t, x, o); }); }},
    {"quat_to_mrp", [](CP c, P, BO o, VecOut out) { return into<Vector3d>(out, [&](Vecs& x) { return batch::quat_to_mrp(c.q, x, o); }); }},
    {"mrp_to_quat", [](CP c, P, BO o, VecOut out) { return into<UnitQuaterniond>(out, [&](Quats& x) { return batch::mrp_to_quat(c.rotvecs, x, o); }); }},
};

// The container overloads give the array functions' results (wxyz, row-major) on the same
// elements, bit for bit, with the same status array and Report; outputs are resized; a refused
// element's rotation output is the identity and its vector output NaN (batch.hpp).
TEST(BatchContainers, AgreeWithTheArrayFunctions) {
  const std::size_t n = 61;
  const Containers c = make_containers(n);
  for (const auto& co : kContainerOps) {
    const Op& op = op_named(co.op);
    for (const Params& p : {Params{QuatOrder::wxyz, sequences::ZYX, GimbalLockPolicy::zero_third, false, 0.3},
                            Params{QuatOrder::wxyz, sequences::zxz, GimbalLockPolicy::zero_first, false, 1e300}}) {
      const std::string what = std::string(co.op) + " [" + describe(p) + "]";
      const std::vector<double> a = container_input(c, op.a, 0), b = container_input(c, op.b, 1);
      const auto wo = static_cast<std::size_t>(width(op.out));
      std::vector<double> want(n * wo), got;
      std::vector<std::uint8_t> st_want(n, 0xA5), st_got(n, 0xA5), lock_want(n, 0xA5), lock_got(n, 0xA5);
      batch::Options o;
      o.policy = p.policy;
      o.status = st_want.data(), o.gimbal_lock = lock_want.data();
      const batch::Report r_want = op.run(a.data(), b.empty() ? nullptr : b.data(), want.data(), n, p, o);
      o.status = st_got.data(), o.gimbal_lock = lock_got.data();
      const batch::Report r_got = co.run(c, p, o, got);
      expect_same_report(r_got, r_want, what);
      EXPECT_EQ(st_got, st_want) << what;
      EXPECT_EQ(lock_got, lock_want) << what;
      ASSERT_EQ(got.size(), want.size()) << what << ": the output is not resized to the input's size";
      for (std::size_t i = 0; i < n; ++i) {
        if (st_want[i] != 0 && op.out == Kind::quat) std::copy_n(Vector4d(1, 0, 0, 0).data(), 4, &want[4 * i]);
        if (st_want[i] != 0 && op.out == Kind::matrix) put(RotationMatrixd(), &want[9 * i]);
        if (std::memcmp(&want[wo * i], &got[wo * i], wo * sizeof(double)) != 0)
          ADD_FAILURE() << what << " element " << i << ": " << show(&got[wo * i], static_cast<int>(wo))
                        << ", the array function gives " << show(&want[wo * i], static_cast<int>(wo))
                        << (st_want[i] ? " (refused)" : "");
      }
      // Refused elements occur exactly where a plain vector input is bad (and, for slerp, t = 1e300).
      const bool can_refuse = op.a == Kind::angles || op.a == Kind::rotvec || op.a == Kind::mrp || op.b == Kind::point ||
                              (op.uses_t() && p.t > 1);
      EXPECT_EQ(r_want.invalid > 0, can_refuse) << what;
      if (op.uses_policy()) {
        EXPECT_GT(r_want.gimbal_lock, 0u) << what;
      }
    }
  }
  // Binary operations: inputs of different sizes are refused, naming the function.
  Containers short_one = c;
  short_one.q2.pop_back();
  short_one.points.pop_back();
  for (const char* name : {"multiply", "rotate", "slerp"})
    for (const auto& co : kContainerOps)
      if (std::strcmp(co.op, name) == 0) {
        std::vector<double> out;
        const std::string what =
            ref::thrown_message<invalid_input>([&] { co.run(short_one, Params{}, batch::Options{}, out); });
        EXPECT_EQ(what.rfind(std::string("rotkit::batch::") + name + ": ", 0), 0u) << what;
      }
}

// batch::random_quaternions continues the sampler's stream exactly as n calls of
// UniformRotationSampler::quaternion() do (random.hpp: the same uniforms, the same kernel):
// bit for bit on the scalar tier, within the SIMD tiers' bound (their SLEEF sin/cos) on the
// others; unit, canonical (§4), in the asked order, for block boundaries ± 1 and lane tails.
TEST(BatchRandom, ContinuesTheSamplersStream) {
  double worst_ulp = 0, worst_rad = 0;
  for (const QuatOrder order : {QuatOrder::wxyz, QuatOrder::xyzw})
    for (const std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{7}, std::size_t{9}, std::size_t{4095},
                                std::size_t{4096}, std::size_t{4097}, std::size_t{10001}}) {
      UniformRotationSampler batch_sampler(77 + n), one_by_one(77 + n);
      (void)batch_sampler.uniform(), (void)one_by_one.uniform();  // from the middle of a stream
      std::vector<double> q(4 * n, nan);
      batch::random_quaternions(batch_sampler, q.data(), order, n);
      const Params p{order};
      for (std::size_t i = 0; i < n; ++i) {
        double want[4];
        put(one_by_one.quaternion(), p, want);
        const Gap g = gap(Kind::quat, p, want, &q[4 * i]);
        worst_ulp = std::fmax(worst_ulp, g.ulp), worst_rad = std::fmax(worst_rad, g.rad);
        if (scalar_tier()) {
          ASSERT_TRUE(g.identical) << "n = " << n << " element " << i << ": " << show(&q[4 * i], 4) << " vs "
                                   << show(want, 4);
        } else {
          ASSERT_TRUE(g.within) << "n = " << n << " element " << i << ": " << show(&q[4 * i], 4) << " vs "
                                << show(want, 4);
        }
        const Vector4d c = as_wxyz(&q[4 * i], order);
        ASSERT_GE(c[0], 0) << "not canonical";
        ASSERT_NEAR(c.norm(), 1, 2 * eps);
      }
      EXPECT_EQ(batch_sampler.uniform(), one_by_one.uniform()) << "n = " << n << ": the streams went apart";
    }
  std::printf("[ batch    ] simd_level=%s random_quaternions: largest deviation from the sampler %g ulp, %.3g rad\n",
              batch::simd_level(), worst_ulp, worst_rad);
  // A null array with n > 0 is refused before any draw.
  UniformRotationSampler s(1);
  EXPECT_THROW(batch::random_quaternions(s, nullptr, QuatOrder::wxyz, 3), invalid_input);
}

// A few results in closed form (CONVENTIONS §1, §2, §4, §5), through the array functions.
TEST(BatchClosedForms, FixedCases) {
  const double h = std::sqrt(0.5), a = std::atan2(0.8, 0.6);
  struct Case {
    const char* op;
    Params p;
    std::vector<double> a, b, want;
    int lock;  // expected gimbal-lock flag (Euler outputs)
  };
  const Params zyx{}, zyx_xyzw{QuatOrder::xyzw}, third{QuatOrder::wxyz, sequences::ZYX, GimbalLockPolicy::zero_third};
  const std::vector<double> Rz90 = {0, -1, 0, 1, 0, 0, 0, 0, 1};
  // Ry(±90°) Rx(φ) with cos φ = 0.6, sin φ = 0.8, exact: ZYX at the lock (§2: ψ = 0,
  // φ = ±atan2(r12, r22) under zero_first; φ = 0 and ψ = ∓φ under zero_third).
  const std::vector<double> up = {0, 0.8, 0.6, 0, 0.6, -0.8, -1, 0, 0}, down = {0, -0.8, -0.6, 0, 0.6, -0.8, 1, 0, 0};
  const Case cases[] = {
      {"euler_to_matrix", zyx, {pi / 2, 0, 0}, {}, Rz90, 0},
      {"euler_to_quat", zyx, {pi / 2, 0, 0}, {}, {h, 0, 0, h}, 0},
      {"euler_to_quat", zyx_xyzw, {0, 0, pi / 2}, {}, {h, 0, 0, h}, 0},  // Rx(90°): xyzw = (√½, 0, 0, √½)
      {"matrix_to_euler", zyx, Rz90, {}, {pi / 2, 0, 0}, 0},
      {"matrix_to_euler", zyx, up, {}, {0, pi / 2, a}, 1},
      {"matrix_to_euler", third, up, {}, {-a, pi / 2, 0}, 1},
      {"matrix_to_euler", zyx, down, {}, {0, -pi / 2, a}, 1},
      {"quat_to_euler", zyx, {h, 0, 0, h}, {}, {pi / 2, 0, 0}, 0},
      {"quat_to_euler", zyx, {h, 0, h, 0}, {}, {0, pi / 2, 0}, 1},
      {"matrix_to_quat", zyx, Rz90, {}, {h, 0, 0, h}, 0},
      {"matrix_to_quat", zyx_xyzw, {1, 0, 0, 0, -1, 0, 0, 0, -1}, {}, {1, 0, 0, 0}, 0},
      {"quat_to_matrix", zyx, {0, 0, 0, 1}, {}, {-1, 0, 0, 0, -1, 0, 0, 0, 1}, 0},
      {"quat_to_matrix", zyx_xyzw, {0, 0, h, h}, {}, Rz90, 0},
      {"rotvec_to_quat", zyx, {0, 0, pi / 2}, {}, {h, 0, 0, h}, 0},
      {"rotvec_to_matrix", zyx, {0, 0, pi / 2}, {}, Rz90, 0},
      {"quat_to_rotvec", zyx, {h, 0, 0, -h}, {}, {0, 0, -pi / 2}, 0},
      {"matrix_to_rotvec", zyx, {1, 0, 0, 0, -1, 0, 0, 0, -1}, {}, {pi, 0, 0}, 0},
      {"multiply", zyx, {std::cos(0.125), 0, 0, std::sin(0.125)}, {std::cos(0.25), 0, 0, std::sin(0.25)},
       {std::cos(0.375), 0, 0, std::sin(0.375)}, 0},
      {"rotate", zyx, {h, 0, 0, h}, {1, 2, 3}, {-2, 1, 3}, 0},
      {"slerp", Params{QuatOrder::wxyz, sequences::ZYX, GimbalLockPolicy::zero_first, false, 0.5}, {1, 0, 0, 0},
       {h, 0, 0, h}, {std::cos(pi / 8), 0, 0, std::sin(pi / 8)}, 0},
      // §5: p = n tan(θ/4) of the canonical q; q = (1 − ‖p‖², 2p)/(1 + ‖p‖²), ‖p‖ > 1 by its shadow.
      {"quat_to_mrp", zyx, {h, 0, 0, h}, {}, {0, 0, std::tan(pi / 8)}, 0},
      {"quat_to_mrp", zyx_xyzw, {0, -h, 0, -h}, {}, {0, std::tan(pi / 8), 0}, 0},  // −q: the canonical q's MRP
      {"quat_to_mrp", zyx, {0, 0, 0, 1}, {}, {0, 0, 1}, 0},
      {"mrp_to_quat", zyx, {0, 0, 1}, {}, {0, 0, 0, 1}, 0},
      {"mrp_to_quat", zyx, {0.5, 0, 0}, {}, {0.6, 0.8, 0, 0}, 0},
      {"mrp_to_quat", zyx, {3, 0, 0}, {}, {0.8, -0.6, 0, 0}, 0},  // shadow (−1/3, 0, 0)
      {"mrp_to_quat", zyx_xyzw, {0, 0.5, 0}, {}, {0, 0.8, 0, 0.6}, 0},
      {"quat_to_angle", zyx, {h, 0, 0, -h}, {}, {pi / 2}, 0},  // θ = 2 atan2(‖v‖, |w|) (§4)
      {"quat_to_angle", zyx, {-0.6, 0.8, 0, 0}, {}, {2 * std::atan2(0.8, 0.6)}, 0},
      {"quat_to_angle", zyx_xyzw, {0, 0, 1, 0}, {}, {pi}, 0},
      {"quat_to_angle", zyx, {1, 0, 0, 0}, {}, {0}, 0},
  };
  for (const Case& c : cases) {
    const Op& op = op_named(c.op);
    std::vector<double> out(c.want.size(), -9);
    std::uint8_t st = 9, lock = 9;
    batch::Options o;
    o.policy = c.p.policy;
    o.status = &st;
    o.gimbal_lock = &lock;
    const batch::Report r = op.run(c.a.data(), c.b.empty() ? nullptr : c.b.data(), out.data(), 1, c.p, o);
    EXPECT_EQ(st, 0) << c.op;
    EXPECT_EQ(lock, c.lock) << c.op;
    EXPECT_EQ(r.gimbal_lock, static_cast<std::size_t>(c.lock)) << c.op;
    for (std::size_t k = 0; k < out.size(); ++k)
      EXPECT_NEAR(out[k], c.want[k], 4 * eps) << c.op << " [" << describe(c.p) << "] component " << k;
  }
}

// batch.hpp's status codes are the documented numbers.
TEST(BatchContract, StatusCodesAreTheDocumentedNumbers) {
  EXPECT_EQ(code(Status::ok), 0);
  EXPECT_EQ(code(Status::non_finite), 4);
  EXPECT_EQ(code(Status::not_a_rotation), 5);
  EXPECT_EQ(code(Status::reflection), 6);
  EXPECT_EQ(code(Status::zero_quaternion), 8);
  EXPECT_EQ(code(Status::non_unit_quaternion), 9);
  EXPECT_EQ(code(Status::overflow), 13);
}

// batch.hpp: "conversions give canonical quaternions (w >= 0, CONVENTIONS §4), rotation vectors of
// length <= π and Euler angles in the canonical ranges (CONVENTIONS §2)".
void expect_canonical_outputs(const char* name) {
  const Op& op = op_named(name);
  int failures = 0;
  for (const EulerSequence& seq : {sequences::ZYX, sequences::zxz}) {
    Params p;
    p.seq = seq;
    p.order = QuatOrder::xyzw;
    const Inputs in = make_inputs(op, p, seed_of(op, 333));
    const BatchRun r = run_batch(op, p, in);
    for (std::size_t i = 0; i < in.n; ++i) {
      if (r.status[i] != 0) continue;
      const double* o = &r.out[i * static_cast<std::size_t>(width(op.out))];
      bool ok = true;
      if (op.out == Kind::quat) {
        const Vector4d q = as_wxyz(o, p.order);
        ok = q[0] > 0 || (q[0] == 0 && (q[1] > 0 || (q[1] == 0 && (q[2] > 0 || (q[2] == 0 && q[3] >= 0)))));
      } else if (op.out == Kind::rotvec) {
        ok = vec_in(o).norm() <= pi;
      } else if (op.out == Kind::angle) {
        ok = o[0] >= 0 && o[0] <= pi;  // §5: θ ∈ [0, π]
      } else if (op.out == Kind::mrp) {
        ok = vec_in(o).norm() <= 1 + 2 * eps;  // ‖p‖ = tan(θ/4) <= 1, to rounding (§5)
      } else {
        const double lo = seq.is_proper_euler() ? 0 : -pi / 2, hi = seq.is_proper_euler() ? pi : pi / 2;
        ok = o[0] > -pi && o[0] <= pi && o[2] > -pi && o[2] <= pi && o[1] >= lo && o[1] <= hi;
      }
      if (!ok && ++failures <= 3)
        ADD_FAILURE() << name << " [" << describe(p) << "] element " << i << " (" << in.tag[i] << "): output "
                      << show(o, width(op.out)) << " is not canonical";
    }
  }
  if (failures > 3) ADD_FAILURE() << name << ": " << failures - 3 << " more non-canonical outputs";
}

TEST(BatchContract, ConversionOutputsAreCanonical) {
  for (const char* name : {"matrix_to_quat", "quat_to_rotvec", "matrix_to_rotvec", "matrix_to_euler", "quat_to_euler",
                           "quat_to_mrp", "mrp_to_quat", "quat_to_angle", "canonical_quat"})
    expect_canonical_outputs(name);
}

// canonical_quat (CONVENTIONS §4): w > 0, or where w = 0 the first non-zero of x, y, z positive;
// the ties at w = 0 (and at w = x = 0, w = x = y = 0) in both storage orders, bit for bit what
// UnitQuaternion::canonical gives, on the lane path (unit inputs) and the element path (inputs
// off unit by more than the lanes' margin, normalized ones), in place too; refused inputs get
// NaN and their status.
TEST(BatchCanonical, TiesAtWZeroAndRefusedElements) {
  const double h = std::sqrt(0.5), tol = unit_norm_tolerance<double>();
  struct Case {
    Vector4d q, want;  // (w, x, y, z)
  };
  const Case cases[] = {
      {{0.6, -0.8, 0, 0}, {0.6, -0.8, 0, 0}},     // w > 0: kept
      {{-0.6, 0.8, 0, 0}, {0.6, -0.8, 0, 0}},     // w < 0: flipped
      {{0, -1, 0, 0}, {0, 1, 0, 0}},              // w = 0: x decides
      {{0, 1, 0, 0}, {0, 1, 0, 0}},
      {{0, 0, -1, 0}, {0, 0, 1, 0}},              // w = x = 0: y decides
      {{0, 0, 0, -1}, {0, 0, 0, 1}},              // w = x = y = 0: z decides
      {{0, -h, h, 0}, {0, h, -h, 0}},
      {{0, 0, -h, h}, {0, 0, h, -h}},
      {{0, 0, h, -h}, {0, 0, h, -h}},
      {{-0.0, -0.6, 0.8, 0}, {0, 0.6, -0.8, 0}},  // w = −0 is w = 0
      {{-1, 0, 0, 0}, {1, 0, 0, 0}},
      {{-1 - tol / 2, 0, 0, 0}, {1 + tol / 2, 0, 0, 0}},  // within the tolerance, beyond the lanes' margin
  };
  for (QuatOrder order : {QuatOrder::wxyz, QuatOrder::xyzw})
    for (bool normalize : {false, true}) {
      const Params p{order, sequences::ZYX, GimbalLockPolicy::zero_first, normalize};
      std::vector<double> in;
      for (const Case& c : cases) {
        const Vector4d s = stored(c.q, order);
        in.insert(in.end(), s.data(), s.data() + 4);
      }
      // Refused: NaN, zero, and (unless normalizing) non-unit.
      for (const Vector4d& bad : {Vector4d(nan, 0, 0, 0), Vector4d(0, 0, 0, 0), Vector4d(0, -2, 0, 0)}) {
        const Vector4d s = stored(bad, order);
        in.insert(in.end(), s.data(), s.data() + 4);
      }
      const std::size_t n = in.size() / 4, nc = std::size(cases);
      std::vector<double> out(in.size(), -7), inplace = in;
      std::vector<std::uint8_t> st(n, 0xA5), st2(n, 0xA5);
      batch::Options o;
      o.normalize = normalize;
      o.status = st.data();
      const batch::Report r = batch::canonical_quat(in.data(), order, out.data(), n, o);
      o.status = st2.data();
      const batch::Report r2 = batch::canonical_quat(inplace.data(), order, inplace.data(), n, o);
      EXPECT_EQ(r.invalid, normalize ? 2u : 3u) << describe(p);
      EXPECT_EQ(r.first_invalid, nc) << describe(p);
      EXPECT_EQ(st, st2);
      EXPECT_EQ(r2.invalid, r.invalid);
      for (std::size_t i = 0; i < n; ++i) {
        const double* got = &out[4 * i];
        EXPECT_EQ(std::memcmp(got, &inplace[4 * i], 4 * sizeof(double)), 0) << "in place, element " << i;
        if (i >= nc) {
          const int want = i == nc ? code(Status::non_finite) : i == nc + 1 ? code(Status::zero_quaternion)
                           : normalize ? 0 : code(Status::non_unit_quaternion);
          EXPECT_EQ(st[i], want) << describe(p) << " element " << i;
          if (want != 0) {
            for (int k = 0; k < 4; ++k) EXPECT_TRUE(std::isnan(got[k])) << describe(p) << " element " << i;
          }
          continue;
        }
        EXPECT_EQ(st[i], 0) << describe(p) << " element " << i;
        double want[4];
        put(quat_in(&in[4 * i], p).canonical(), p, want);
        EXPECT_EQ(std::memcmp(got, want, sizeof want), 0)
            << describe(p) << " element " << i << ": " << show(got, 4) << " vs UnitQuaternion::canonical " << show(want, 4);
        if (!normalize) {  // the closed form (§4); a flipped zero is −0, as UnitQuaternion::canonical gives it
          const Vector4d g = as_wxyz(got, order);
          for (int k = 0; k < 4; ++k) EXPECT_EQ(g[k], cases[i].want[k]) << describe(p) << " element " << i << " component " << k;
        }
      }
    }
}

// KNOWN FAILURE (reported with this test, not yet resolved): rotate of a finite point whose
// rotated value is finite and representable (here: quarter and half turns of points with
// components of 1e308, exact results ±1e308) comes out as ±Inf or NaN with status 0 — the
// kernel's 2 u × v overflows. The scalar API (UnitQuaternion::rotate) does the same, so the batch
// agrees with it; but an element must be either right or refused (batch.hpp: refused elements
// are the NaN ones; CONVENTIONS §6). This test passes once such points are rotated without
// overflow or refused (status 13, overflow).
TEST(BatchContract, KnownFailureRotateOfHugePointsIsFiniteOrRefused) {
  const double h = std::sqrt(0.5), big = 1e308;
  struct Case {
    Vector4d q;
    Vector3d v, want;  // want: R(q) v exactly (up to the rounding of √½)
  };
  const Case cases[] = {
      {{h, h, 0, 0}, {0, big, big}, {0, -big, big}},  // 90° about x
      {{0, 0, h, h}, {big, 0, 0}, {-big, 0, 0}},      // π about (0, 1, 1)/√2
      {{h, 0, h, 0}, {big, 0, big}, {big, 0, -big}},  // 90° about y
  };
  for (const Case& c : cases) {
    double out[3];
    std::uint8_t st = 0xA5;
    batch::Options o;
    o.status = &st;
    batch::rotate(c.q.data(), QuatOrder::wxyz, c.v.data(), out, 1, o);
    if (st != 0) {
      EXPECT_EQ(st, code(Status::overflow)) << show(c.v.data(), 3);
      continue;
    }
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(out[k], c.want[k], 4 * eps * big) << "R(q) v of q = " << show(c.q.data(), 4) << ", v = "
                                                    << show(c.v.data(), 3) << ": " << show(out, 3) << " with status 0";
  }
}

// The comparison itself (what the SIMD tiers are held to): 4 ulp per component or 4e-16 rad pass,
// more fails; q and −q are the same rotation; every tier asks bit-identity of the scalar tier.
TEST(BatchHarness, TheToleranceRuleCanFail) {
  const Params p;
  const double q[4] = {0.6, 0.8, 0, 0};
  const auto moved = [](const double* v, int w, int c, int k) {
    std::array<double, 9> m{};
    std::copy_n(v, w, m.begin());
    m[static_cast<std::size_t>(c)] = ulp_steps(m[static_cast<std::size_t>(c)], k);
    return m;
  };
  EXPECT_TRUE(gap(Kind::quat, p, q, q).identical);
  EXPECT_FALSE(gap(Kind::quat, p, q, moved(q, 4, 1, 1).data()).identical);
  EXPECT_TRUE(gap(Kind::quat, p, q, moved(q, 4, 1, 4).data()).within);
  EXPECT_FALSE(gap(Kind::quat, p, q, moved(q, 4, 1, 40).data()).within);
  const double minus_q[4] = {-0.6, -0.8, -0.0, -0.0};
  EXPECT_TRUE(gap(Kind::quat, p, q, minus_q).within);
  const double angles[3] = {1e-300, 2.5, -3};
  EXPECT_TRUE(gap(Kind::angles, p, angles, moved(angles, 3, 0, 4).data()).within);
  EXPECT_FALSE(gap(Kind::angles, p, angles, moved(angles, 3, 1, 5).data()).within);
  const double big[3] = {1e200, 3, -2e200};
  EXPECT_TRUE(gap(Kind::point, p, big, moved(big, 3, 1, 1000).data()).within);  // 4e-16 |v|
  EXPECT_FALSE(gap(Kind::point, p, big, moved(big, 3, 0, 5).data()).within);
  EXPECT_EQ(ulps(1, next_up(1)), 1);
  EXPECT_EQ(ulps(0.8, ulp_steps(0.8, 37)), 37);
  EXPECT_EQ(ulps(-5e-324, 5e-324), 2);
  EXPECT_EQ(ulps(-0.0, 0.0), 0);
}

// The tier runs at most at the ROTKIT_SIMD cap (and is one of this architecture's tier names);
// printed and recorded.
TEST(BatchSimd, LevelRespectsTheCap) {
#if defined(__aarch64__)
  const std::vector<std::string> levels = {"scalar", "neon"};
#elif defined(__x86_64__)
  const std::vector<std::string> levels = {"scalar", "sse2", "avx2", "avx512"};
#else
  const std::vector<std::string> levels = {"scalar"};
#endif
  const auto rank = [&](const std::string& s) {
    const auto it = std::find(levels.begin(), levels.end(), s);
    return it == levels.end() ? -1 : static_cast<int>(it - levels.begin());
  };
  const std::string level = batch::simd_level();
  const char* cap = std::getenv("ROTKIT_SIMD");
  std::printf("[ batch    ] ROTKIT_SIMD=%s simd_level=%s\n", cap ? cap : "(unset)", level.c_str());
  RecordProperty("simd_level", level);
  EXPECT_GE(rank(level), 0) << level;
  if (cap && rank(cap) >= 0) {
    EXPECT_LE(rank(level), rank(cap)) << "ROTKIT_SIMD=" << cap;
  }
  EXPECT_EQ(std::string(batch::simd_level()), level) << "chosen once per process";
}

}  // namespace
