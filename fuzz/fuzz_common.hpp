// Shared helpers of the libFuzzer targets (fuzz/*.cpp): reading arbitrary bit patterns and
// checking the library's promises independently of the library's own predicates.
//
// Every check here is computed in long double from first principles (RᵀR − I, det, ‖q‖),
// never with RotationMatrix::is_valid or measure, so a bug in rotkit's own validity test
// cannot hide itself. A violated invariant calls fail(), which prints the reason and traps:
// libFuzzer reports that as a crash and saves the input.
//
// The contract being checked (docs/bad-input.md, CONVENTIONS §6): for any input, rotkit
// either throws a documented exception (rotkit::invalid_input or one of its subclasses, or
// rotkit::singular_configuration) with a message that names the function, or returns a
// valid rotation. Any other exception, a crash, a sanitizer report, a NaN, or a result that
// is not a rotation is a finding.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <limits>
#include <string>

#include <rotkit/angles.hpp>
#include <rotkit/axis_angle.hpp>
#include <rotkit/errors.hpp>
#include <rotkit/euler.hpp>
#include <rotkit/quaternion.hpp>
#include <rotkit/rotation_matrix.hpp>

namespace fuzz {

using ld = long double;
constexpr double eps = std::numeric_limits<double>::epsilon();

[[noreturn]] inline void fail(const char* what, const std::string& detail = {}) {
  std::fprintf(stderr, "\n*** rotkit fuzz invariant violated: %s\n%s\n", what, detail.c_str());
  std::fflush(stderr);
  __builtin_trap();
}

inline void require(bool ok, const char* what, const std::string& detail = {}) {
  if (!ok) fail(what, detail);
}

inline std::string num(double x) { return rotkit::detail::shortest(x); }

/// Reads the fuzz input front to back. Missing bytes read as zero, so every input, however
/// short, is a valid program input.
class Reader {
 public:
  Reader(const uint8_t* data, size_t size) : p_(data), n_(size) {}

  uint8_t byte() {
    if (n_ == 0) return 0;
    --n_;
    return *p_++;
  }
  /// An arbitrary IEEE double bit pattern (NaN, Inf, subnormal, huge and everything else).
  double raw_double() {
    uint8_t b[8] = {};
    for (auto& c : b) c = byte();
    double d;
    std::memcpy(&d, b, sizeof d);
    return d;
  }
  Eigen::Vector3d raw_vec3() {
    const double x = raw_double(), y = raw_double(), z = raw_double();
    return {x, y, z};
  }
  Eigen::Matrix3d raw_mat3() {
    Eigen::Matrix3d M;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) M(i, j) = raw_double();
    return M;
  }
  /// A number in [−1, 1) from two bytes (steps of 2^-15), for noise of a chosen scale.
  double unit_noise() {
    const uint8_t lo = byte(), hi = byte();  // sequenced: the operands of | would not be
    const uint16_t u = static_cast<uint16_t>(lo | (hi << 8));
    return (static_cast<double>(u) - 32768.0) / 32768.0;
  }
  /// The remaining bytes as a string.
  std::string rest() {
    std::string s(reinterpret_cast<const char*>(p_), n_);
    p_ += n_;
    n_ = 0;
    return s;
  }
  size_t remaining() const { return n_; }

 private:
  const uint8_t* p_;
  size_t n_;
};

/// Checks that a caught exception is one the contract allows and that its message says who
/// threw it. Call from a catch (...) block.
inline void check_documented_exception() {
  try {
    throw;
  } catch (const rotkit::invalid_input& e) {
    const std::string m = e.what();
    require(m.rfind("rotkit::", 0) == 0, "invalid_input message does not name the rotkit function", m);
  } catch (const rotkit::singular_configuration& e) {
    const std::string m = e.what();
    require(m.rfind("rotkit::", 0) == 0, "singular_configuration message does not name the function", m);
  } catch (const std::exception& e) {
    fail("undocumented exception type", e.what());
  } catch (...) {
    fail("non-std exception");
  }
}

/// Calls f(); returns true if it returned, false if it threw a documented rotkit exception
/// (anything else fails).
template <typename F>
bool attempt(F&& f) {
  try {
    f();
    return true;
  } catch (...) {
    check_documented_exception();
    return false;
  }
}

inline bool finite(const Eigen::Matrix3d& M) {
  for (int i = 0; i < 9; ++i)
    if (!std::isfinite(M(i))) return false;
  return true;
}

/// max |MᵀM − I| in long double.
inline ld orthonormality_defect(const Eigen::Matrix3d& M) {
  ld worst = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      ld s = 0;
      for (int k = 0; k < 3; ++k) s += static_cast<ld>(M(k, i)) * static_cast<ld>(M(k, j));
      worst = std::fmax(worst, std::fabs(s - (i == j ? 1.0L : 0.0L)));
    }
  return worst;
}

inline ld det(const Eigen::Matrix3d& M) {
  const auto m = [&M](int i, int j) { return static_cast<ld>(M(i, j)); };
  return m(0, 0) * (m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1)) - m(0, 1) * (m(1, 0) * m(2, 2) - m(1, 2) * m(2, 0)) +
         m(0, 2) * (m(1, 0) * m(2, 1) - m(1, 1) * m(2, 0));
}

inline std::string show(const Eigen::Matrix3d& M) {
  std::string s = "[";
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) s += num(M(i, j)) + (j < 2 ? ", " : "");
    s += i < 2 ? "; " : "]";
  }
  return s;
}

/// The RotationMatrix class invariant (rotation_matrix.hpp): finite, max|RᵀR − I| <=
/// orthonormality_tolerance (128 eps), det > 0.
inline void check_rotation(const Eigen::Matrix3d& R, const char* who, ld tol = 128 * eps) {
  require(finite(R), who, "result has a NaN or Inf entry: " + show(R));
  const ld d = orthonormality_defect(R);
  require(d <= tol, who,
          "result is not orthonormal: max|RᵀR − I| = " + num(double(d)) + " > " + num(double(tol)) + " " + show(R));
  require(det(R) > 0, who, "result has det <= 0: " + show(R));
}
inline void check_rotation(const rotkit::RotationMatrixd& R, const char* who, ld tol = 128 * eps) {
  check_rotation(R.matrix(), who, tol);
}

inline ld qnorm(const Eigen::Vector4d& q) {
  ld s = 0;
  for (int i = 0; i < 4; ++i) s += static_cast<ld>(q[i]) * static_cast<ld>(q[i]);
  return std::sqrt(s);
}

/// The UnitQuaternion class invariant: finite, |‖q‖ − 1| <= unit_norm_tolerance (128 eps),
/// plus 4 eps: rotkit measures ‖q‖ in double, which is exact only to ~1 ulp, so a quaternion
/// within a fraction of an ulp beyond the tolerance can pass its check (found by
/// fuzz_to_euler: ‖q‖ − 1 = 2.8477e-14 against 2.8422e-14 accepted; its matrix is still
/// orthonormal, since R(q) uses 2/‖q‖²).
inline void check_unit(const rotkit::UnitQuaterniond& q, const char* who, ld tol = 132 * eps) {
  const Eigen::Vector4d c = q.coeffs_wxyz();
  for (int i = 0; i < 4; ++i) require(std::isfinite(c[i]), who, "quaternion has a NaN or Inf component");
  const ld n = qnorm(c);
  require(std::fabs(n - 1) <= tol, who, "quaternion is not unit: ‖q‖ − 1 = " + num(double(n - 1)));
}

/// Rotation distance between two unit quaternions as rotations (q ≡ −q): the chordal
/// distance min(‖a − b‖, ‖a + b‖) in long double, ≈ half the angle between them.
/// Both are first normalized in long double, so that a quaternion accepted with a norm
/// defect (up to 128 eps) is compared as the rotation it stands for.
inline ld qdist(const rotkit::UnitQuaterniond& a, const rotkit::UnitQuaterniond& b) {
  ld dm = 0, dp = 0;
  const Eigen::Vector4d x = a.coeffs_wxyz(), y = b.coeffs_wxyz();
  const ld nx = qnorm(x), ny = qnorm(y);
  for (int i = 0; i < 4; ++i) {
    const ld u = x[i] / nx, v = y[i] / ny;
    dm += (u - v) * (u - v);
    dp += (u + v) * (u + v);
  }
  return std::sqrt(std::fmin(dm, dp));
}

/// Frobenius distance between two matrices in long double (≈ √2·angle for rotations).
inline ld mdist(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B) {
  ld s = 0;
  for (int i = 0; i < 9; ++i) s += (static_cast<ld>(A(i)) - B(i)) * (static_cast<ld>(A(i)) - B(i));
  return std::sqrt(s);
}

inline std::string show(const rotkit::UnitQuaterniond& q) { return q.quaternion().to_string(); }


/// Independent long double reference for Euler angles (CONVENTIONS §2, §4): the product of
/// the three axis quaternions (cos(a/2), sin(a/2) e_axis), post-multiplied for intrinsic
/// sequences and pre-multiplied for extrinsic ones. sinl/cosl reduce huge arguments exactly.
inline Eigen::Matrix<ld, 4, 1> lq_mul(const Eigen::Matrix<ld, 4, 1>& a, const Eigen::Matrix<ld, 4, 1>& b) {
  Eigen::Matrix<ld, 4, 1> r;
  r << a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3], a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
      a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1], a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
  return r;
}
inline Eigen::Matrix<ld, 4, 1> euler_reference(const rotkit::EulerSequence& seq, const Eigen::Vector3d& angles) {
  Eigen::Matrix<ld, 4, 1> q(1, 0, 0, 0);
  for (int n = 0; n < 3; ++n) {
    const ld h = static_cast<ld>(angles[n]) / 2;
    Eigen::Matrix<ld, 4, 1> a(std::cos(h), 0, 0, 0);
    a[1 + seq.axis(n)] = std::sin(h);
    q = seq.is_intrinsic() ? lq_mul(q, a) : lq_mul(a, q);
  }
  return q;
}
/// Chordal distance (q ≡ −q) between a rotkit quaternion and a long double reference.
inline ld qdist(const rotkit::UnitQuaterniond& a, const Eigen::Matrix<ld, 4, 1>& ref) {
  const Eigen::Vector4d x = a.coeffs_wxyz();
  const ld nx = qnorm(x), nr = ref.norm();
  ld dm = 0, dp = 0;
  for (int i = 0; i < 4; ++i) {
    const ld u = x[i] / nx, v = ref[i] / nr;
    dm += (u - v) * (u - v);
    dp += (u + v) * (u + v);
  }
  return std::sqrt(std::fmin(dm, dp));
}
/// R(q) of a long double quaternion (normalized first).
inline Eigen::Matrix3d matrix_of(Eigen::Matrix<ld, 4, 1> q) {
  q /= q.norm();
  const ld w = q[0], x = q[1], y = q[2], z = q[3];
  Eigen::Matrix<ld, 3, 3> R;
  R << 1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y), 2 * (x * y + w * z), 1 - 2 * (x * x + z * z),
      2 * (y * z - w * x), 2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y);
  return R.cast<double>();
}

/// Is angle a in the canonical outer range (−π, π]?
inline bool in_outer_range(double a) {
  const double p = rotkit::pi<double>();
  return a > -p && a <= p;
}
/// The canonical middle range: [−π/2, π/2] (Tait–Bryan) or [0, π] (proper Euler).
inline bool in_middle_range(const rotkit::EulerSequence& seq, double b) {
  const double p = rotkit::pi<double>();
  return seq.is_proper_euler() ? (b >= 0 && b <= p) : (b >= -p / 2 && b <= p / 2);
}

/// One of the 24 Euler sequences, chosen by a byte.
inline rotkit::EulerSequence sequence_of(uint8_t b) { return rotkit::EulerSequence::all()[b % 24]; }

}  // namespace fuzz
