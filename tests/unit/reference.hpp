// Independent extended-precision references for the unit tests.
//
// Nothing here calls rotkit: the axis rotations, quaternions and Euler products are written
// out from the closed forms of docs/CONVENTIONS.md (§1 axis matrices, §2 intrinsic/extrinsic
// order, §4 Hamilton product and R(q)) and evaluated in long double (64-bit significand on
// x86, so 2^11 times finer than double). Inputs are doubles (exactly representable) promoted
// to long double; the reference error is then ~1e-19, far below the few-ulp bounds the tests
// use for double results.
//
// Rotations are compared by their *rotation error*: the angle of R_refᵀ R, computed in long
// double as atan2(‖vee(M − Mᵀ)‖/2, (tr M − 1)/2), which is accurate at every angle.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <random>
#include <string>
#include <typeinfo>
#include <vector>

namespace ref {

using ld = long double;
using Mat3 = Eigen::Matrix<ld, 3, 3>;
using Vec3 = Eigen::Matrix<ld, 3, 1>;
using Vec4 = Eigen::Matrix<ld, 4, 1>;  // (w, x, y, z)

/// Machine epsilon of double, 2^-52: every bound in the tests is a small multiple of it.
constexpr double eps = 0x1p-52;
/// π to long double precision, and what that rounding left out (π = pi + pi_tail to far below
/// pi's last bit), per long double format: x87's 64-bit significand, binary128, binary64.
constexpr ld pi = 3.14159265358979323846264338327950288L;
constexpr ld pi_tail = std::numeric_limits<ld>::digits == 64    ? -5.01655761266833202355732708033075701e-20L
                       : std::numeric_limits<ld>::digits == 113 ? 8.67181013012378102479704402604335197e-35L
                                                                : 1.22464679914735317722606593227500106e-16L;
/// π rounded to double (what `M_PI` is), and the double nearest π/2.
constexpr double pi_d = 3.14159265358979323846;
constexpr double half_pi_d = pi_d / 2;

// ---------------------------------------------------------------------------------------
// CONVENTIONS §1: Rx, Ry, Rz (positive = counter-clockwise looking down the axis).
inline Mat3 axis_matrix(int axis, ld a) {
  const ld c = std::cos(a), s = std::sin(a);
  Mat3 R;
  switch (axis) {
    case 0:
      R << 1, 0, 0, 0, c, -s, 0, s, c;
      break;
    case 1:
      R << c, 0, s, 0, 1, 0, -s, 0, c;
      break;
    default:
      R << c, -s, 0, s, c, 0, 0, 0, 1;
      break;
  }
  return R;
}

// CONVENTIONS §4: Hamilton product, (w, x, y, z) order.
inline Vec4 qmul(const Vec4& a, const Vec4& b) {
  const Vec3 u = a.tail<3>(), v = b.tail<3>();
  Vec4 r;
  r[0] = a[0] * b[0] - u.dot(v);
  r.tail<3>() = a[0] * v + b[0] * u + u.cross(v);
  return r;
}

inline Vec4 qconj(const Vec4& q) { return Vec4(q[0], -q[1], -q[2], -q[3]); }

/// Rotation about a coordinate axis by a: (cos(a/2), sin(a/2) e_axis).
inline Vec4 axis_quat(int axis, ld a) {
  Vec4 q(std::cos(a / 2), 0, 0, 0);
  q[1 + axis] = std::sin(a / 2);
  return q;
}

/// R(q) = the matrix of v ↦ q v q* (computed by rotating the three unit vectors).
inline Mat3 quat_matrix(const Vec4& q) {
  Mat3 R;
  for (int j = 0; j < 3; ++j) {
    Vec4 e(0, 0, 0, 0);
    e[1 + j] = 1;
    R.col(j) = qmul(qmul(q, e), qconj(q)).tail<3>() / q.squaredNorm();
  }
  return R;
}

/// Rodrigues' formula R = I + sin θ S(n) + (1 − cos θ) S(n)², n normalized here.
inline Mat3 rodrigues(Vec3 n, ld theta) {
  n /= n.norm();
  Mat3 S;
  S << 0, -n[2], n[1], n[2], 0, -n[0], -n[1], n[0], 0;
  return Mat3::Identity() + std::sin(theta) * S + (1 - std::cos(theta)) * S * S;
}

// ---------------------------------------------------------------------------------------
// CONVENTIONS §2: sequence strings and the two products.
struct Seq {
  int axes[3];
  bool intrinsic;
  bool proper() const { return axes[0] == axes[2]; }
};

/// Parses one of the 24 valid strings (the tests only pass valid ones here).
inline Seq parse(const std::string& s) {
  Seq q{};
  q.intrinsic = s[0] >= 'X' && s[0] <= 'Z';
  for (int n = 0; n < 3; ++n) q.axes[n] = s[static_cast<size_t>(n)] - (q.intrinsic ? 'X' : 'x');
  return q;
}

/// The 24 conventions, written out.
inline const std::vector<std::string>& all_sequences() {
  static const std::vector<std::string> names = {
      "XYZ", "YZX", "ZXY", "XZY", "ZYX", "YXZ", "ZXZ", "XYX", "YZY", "ZYZ", "XZX", "YXY",
      "xyz", "yzx", "zxy", "xzy", "zyx", "yxz", "zxz", "xyx", "yzy", "zyz", "xzx", "yxy"};
  return names;
}

/// Intrinsic a-b-c: R_a(α) R_b(β) R_c(γ); extrinsic: R_c(γ) R_b(β) R_a(α).
inline Mat3 euler_matrix(const std::string& s, const Eigen::Vector3d& angles) {
  const Seq q = parse(s);
  Mat3 R = Mat3::Identity();
  for (int n = 0; n < 3; ++n) {
    const Mat3 A = axis_matrix(q.axes[n], static_cast<ld>(angles[n]));
    R = q.intrinsic ? Mat3(R * A) : Mat3(A * R);
  }
  return R;
}

inline Vec4 euler_quat(const std::string& s, const Eigen::Vector3d& angles) {
  const Seq q = parse(s);
  Vec4 r(1, 0, 0, 0);
  for (int n = 0; n < 3; ++n) {
    const Vec4 a = axis_quat(q.axes[n], static_cast<ld>(angles[n]));
    r = q.intrinsic ? qmul(r, a) : qmul(a, r);
  }
  return r;
}

/// The singular value of the middle angle nearest β: ±π/2 (Tait–Bryan), 0 or π (proper).
inline ld lock_distance(const std::string& s, double beta) {
  // The distances are down to 1e-15 and must be right to eps of themselves: π's tail counts
  // (pi − |b| is exact there, Sterbenz).
  const ld b = std::remainder(static_cast<ld>(beta), 2 * pi);
  if (parse(s).proper()) return std::fmin(std::fabs(b), (pi - std::fabs(b)) + pi_tail);
  return std::fabs((pi / 2 - std::fabs(b)) + pi_tail / 2);
}

// ---------------------------------------------------------------------------------------
// Errors, in long double.

/// Rotation angle of M in [0, π], accurate at every angle.
inline ld rotation_angle(const Mat3& M) {
  const Vec3 s(M(2, 1) - M(1, 2), M(0, 2) - M(2, 0), M(1, 0) - M(0, 1));
  return std::atan2(s.norm() / 2, (M.trace() - 1) / 2);
}

/// Rotation error (radians): the angle of R_refᵀ R.
template <typename Derived>
ld rotation_error(const Mat3& R_ref, const Eigen::MatrixBase<Derived>& R) {
  return rotation_angle(R_ref.transpose() * R.template cast<ld>());
}
inline ld rotation_error(const Mat3& A, const Mat3& B) { return rotation_angle(A.transpose() * B); }

/// Rotation error between quaternions (w, x, y, z): 2 atan2(|v|, |w|) of q_ref* ⊗ q, so that
/// q and −q are at distance 0.
template <typename Derived>
ld quat_error(const Vec4& q_ref, const Eigen::MatrixBase<Derived>& q_wxyz) {
  const Vec4 d = qmul(qconj(q_ref), q_wxyz.template cast<ld>());
  return 2 * std::atan2(d.tail<3>().norm(), std::fabs(d[0]));
}

/// max |MᵀM − I| in long double.
template <typename Derived>
ld orthonormality_defect(const Eigen::MatrixBase<Derived>& M) {
  const Mat3 A = M.template cast<ld>();
  return (A.transpose() * A - Mat3::Identity()).cwiseAbs().maxCoeff();
}

/// |a − b| modulo 2π, in [0, π] (angles compared on the circle).
inline ld angle_diff(ld a, ld b) { return std::fabs(std::remainder(a - b, 2 * pi)); }

/// Relative error |a − b| / |b| of vectors (b ≠ 0).
template <typename A, typename B>
ld relative_error(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
  return (a.template cast<ld>() - b.template cast<ld>()).norm() / b.template cast<ld>().norm();
}

// ---------------------------------------------------------------------------------------
// Deterministic random inputs (fixed seeds; std::mt19937_64 is specified bit for bit).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : g_(seed) {}
  /// Uniform double in [lo, hi) built from 53 random bits (portable, unlike the
  /// distributions).
  double uniform(double lo, double hi) {
    const double u = static_cast<double>(g_() >> 11) * 0x1p-53;
    return lo + (hi - lo) * u;
  }
  double angle() { return uniform(-pi_d, pi_d); }
  Eigen::Vector3d unit_vector() {
    for (;;) {
      const Eigen::Vector3d v(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
      const double n = v.norm();
      if (n > 0.1 && n <= 1) return v / n;
    }
  }
  /// A random unit quaternion (w, x, y, z), as the reference's exact value.
  Vec4 quat() {
    for (;;) {
      const Vec4 v(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
      const ld n = v.norm();
      if (n > 0.1 && n <= 1) return v / n;
    }
  }
  int index(int n) { return static_cast<int>(g_() % static_cast<std::uint64_t>(n)); }

 private:
  std::mt19937_64 g_;
};

/// A random rotation, as a double matrix (the rounded long double product of three axis
/// rotations at random angles) together with its long double original.
struct RandomRotation {
  Mat3 exact;
  Eigen::Matrix3d rounded;
};
inline RandomRotation random_rotation(Rng& rng) {
  const Mat3 R = axis_matrix(2, rng.angle()) * axis_matrix(1, rng.angle()) * axis_matrix(0, rng.angle());
  return {R, R.cast<double>()};
}

// ---------------------------------------------------------------------------------------
// Exceptions: run f, require that it throws exactly E (not a base, not a derived class), and
// return what() for the caller to check the message.
template <typename E, typename F>
std::string thrown_message(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    EXPECT_EQ(typeid(e), typeid(E)) << "threw " << typeid(e).name() << ": " << e.what();
    EXPECT_NE(dynamic_cast<const E*>(&e), nullptr);
    return e.what();
  }
  ADD_FAILURE() << "no exception thrown (expected " << typeid(E).name() << ")";
  return {};
}

/// Run f and require a rotkit exception of type E (or derived from it) whose function() is
/// `function` and whose what() contains `fragment`.
template <typename E, typename F>
void expect_throw(F&& f, const std::string& function, const std::string& fragment) {
  try {
    f();
    ADD_FAILURE() << "no exception from " << function;
  } catch (const E& e) {
    EXPECT_EQ(e.function(), function);
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

/// Does `s` contain `part`?
inline ::testing::AssertionResult contains(const std::string& s, const std::string& part) {
  if (s.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << s << "\" does not contain \"" << part << "\"";
}

/// Shortest round-trip text of x (the form rotkit's messages use), computed here with
/// printf's %.17g reduced to the shortest precision that reads back.
inline std::string shortest(double x) {
  char buf[64];
  for (int p = 1; p <= 17; ++p) {
    std::snprintf(buf, sizeof buf, "%.*g", p, x);
    if (std::strtod(buf, nullptr) == x) break;
  }
  return buf;
}

}  // namespace ref
