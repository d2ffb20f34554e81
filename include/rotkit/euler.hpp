// rotkit — Euler angles in all 24 conventions.
//
// Conventions: docs/CONVENTIONS.md §2.
//  - A sequence is three axis letters with consecutive letters different: 6 proper Euler
//    (zxz, xyx, yzy, zyz, xzx, yxy) and 6 Tait–Bryan (xyz, yzx, zxy, xzy, zyx, yxz), each
//    intrinsic (UPPER case, about the moving axes) or extrinsic (lower case, fixed axes).
//  - Angles are given in the order the letters are written: ("ZYX", {ψ, θ, φ}).
//  - Intrinsic a-b-c:  R = R_a(α) R_b(β) R_c(γ).   Extrinsic a-b-c:  R = R_c(γ) R_b(β) R_a(α).
//    So intrinsic "ZYX" (ψ, θ, φ) ≡ extrinsic "xyz" (φ, θ, ψ) = Rz(ψ) Ry(θ) Rx(φ).
//  - Returned ranges: outer angles in (−π, π]; middle angle in [−π/2, π/2] (Tait–Bryan) or
//    [0, π] (proper Euler).
//  - Gimbal lock (middle angle at ±π/2, resp. 0 or π): only the sum or difference of the
//    outer angles is defined. Default policy (the lecture's, Craig's): the *first* angle is
//    set to 0 and the third absorbs the rotation; GimbalLockPolicy::zero_third selects scipy's
//    choice. Either way the reconstructed rotation is exact.
//
// Extraction from a quaternion uses the direct method of Bernardes & Viollet, "Quaternion to
// Euler angles conversion: a direct, general and computationally efficient method", PLoS ONE
// 17(11), 2022: a Tait–Bryan sequence i-j-k is turned into the proper sequence i-j-i by a
// quarter turn about j, and the half-sum and half-difference of the outer angles come out
// of atan2 directly, so they stay accurate arbitrarily close to the lock. Extraction from a
// matrix computes the first angle from one column and the third from the residual rotation
// R_i(α)ᵀ R, so the rotation is reproduced exactly even where the angles are ill-conditioned.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <string>
#include <string_view>

#include "angles.hpp"
#include "detail/checks.hpp"
#include "detail/kernels/kernels.hpp"
#include "detail/numeric.hpp"
#include "errors.hpp"
#include "quaternion.hpp"
#include "rotation_matrix.hpp"
#include "tolerances.hpp"

namespace rotkit {

/// One of the 24 Euler-angle conventions: three axes (0 = x, 1 = y, 2 = z) with consecutive
/// axes different, intrinsic or extrinsic. Parsed from strings such as "ZYX" or "zxz".
class EulerSequence {
 public:
  /// Parses a sequence string (CONVENTIONS §2).
  /// @throws invalid_euler_sequence if the string is not exactly three letters from
  ///   {x, y, z} (extrinsic) or {X, Y, Z} (intrinsic), mixes cases, or repeats an axis in
  ///   consecutive positions. The message names the offending character and the fix.
  explicit EulerSequence(std::string_view s) {
    const std::string quoted = quote(s);
    const std::string prefix = "rotkit::EulerSequence: " + quoted + " is not an Euler sequence: ";
    const std::string help =
        ". A sequence is three axis letters, upper case for intrinsic rotations (about the moving "
        "axes, e.g. \"ZYX\") or lower case for extrinsic ones (about the fixed axes, e.g. \"xyz\"), "
        "with consecutive letters different";
    if (s.size() != 3)
      throw invalid_euler_sequence(prefix + "it has " + std::to_string(s.size()) +
                                   " characters instead of 3" + help);
    int upper = 0;
    for (int n = 0; n < 3; ++n) {
      const char c = s[static_cast<size_t>(n)];
      if (c >= 'x' && c <= 'z') {
        axes_[n] = c - 'x';
      } else if (c >= 'X' && c <= 'Z') {
        axes_[n] = c - 'X';
        ++upper;
      } else {
        throw invalid_euler_sequence(prefix + "character " + std::to_string(n + 1) + " (" +
                                     quote(s.substr(static_cast<size_t>(n), 1), '\'') +
                                     ") is not one of x, y, z, X, Y, Z" + help);
      }
    }
    if (upper != 0 && upper != 3)
      throw invalid_euler_sequence(prefix + "it mixes upper case (intrinsic) and lower case "
                                   "(extrinsic) letters; write all three in one case" + help);
    intrinsic_ = upper == 3;
    for (int n = 0; n < 2; ++n)
      if (axes_[n] == axes_[n + 1])
        throw invalid_euler_sequence(prefix + "the axis '" + std::string(1, s[static_cast<size_t>(n)]) +
                                     "' appears at positions " + std::to_string(n + 1) + " and " +
                                     std::to_string(n + 2) +
                                     "; consecutive rotations about the same axis merge into one" + help);
  }

  /// All 24 conventions: the 12 intrinsic ones, then the 12 extrinsic ones.
  static std::array<EulerSequence, 24> all() {
    static const char* names[24] = {"XYZ", "YZX", "ZXY", "XZY", "ZYX", "YXZ", "ZXZ", "XYX",
                                    "YZY", "ZYZ", "XZX", "YXY", "xyz", "yzx", "zxy", "xzy",
                                    "zyx", "yxz", "zxz", "xyx", "yzy", "zyz", "xzx", "yxy"};
    return {EulerSequence(names[0]),  EulerSequence(names[1]),  EulerSequence(names[2]),
            EulerSequence(names[3]),  EulerSequence(names[4]),  EulerSequence(names[5]),
            EulerSequence(names[6]),  EulerSequence(names[7]),  EulerSequence(names[8]),
            EulerSequence(names[9]),  EulerSequence(names[10]), EulerSequence(names[11]),
            EulerSequence(names[12]), EulerSequence(names[13]), EulerSequence(names[14]),
            EulerSequence(names[15]), EulerSequence(names[16]), EulerSequence(names[17]),
            EulerSequence(names[18]), EulerSequence(names[19]), EulerSequence(names[20]),
            EulerSequence(names[21]), EulerSequence(names[22]), EulerSequence(names[23])};
  }

  /// Axis of the n-th rotation (n = 0, 1, 2), as written: 0 = x, 1 = y, 2 = z.
  int axis(int n) const { return axes_[n]; }
  /// About the moving axes (upper case)?
  bool is_intrinsic() const { return intrinsic_; }
  /// About the fixed axes (lower case)?
  bool is_extrinsic() const { return !intrinsic_; }
  /// First and third axes equal (zxz, ...): middle angle in [0, π], lock at 0 and π.
  bool is_proper_euler() const { return axes_[0] == axes_[2]; }
  /// Three distinct axes (zyx, ...): middle angle in [−π/2, π/2], lock at ±π/2.
  bool is_tait_bryan() const { return !is_proper_euler(); }

  /// The same rotation written the other way: intrinsic a-b-c with angles (α, β, γ) equals
  /// extrinsic c-b-a with angles (γ, β, α), and vice versa.
  EulerSequence reversed() const {
    EulerSequence r = *this;
    r.axes_ = {axes_[2], axes_[1], axes_[0]};
    r.intrinsic_ = !intrinsic_;
    return r;
  }

  /// The sequence as written, e.g. "ZYX".
  std::string to_string() const {
    std::string s(3, ' ');
    for (int n = 0; n < 3; ++n) s[static_cast<size_t>(n)] = static_cast<char>((intrinsic_ ? 'X' : 'x') + axes_[n]);
    return s;
  }

  bool operator==(const EulerSequence& o) const { return axes_ == o.axes_ && intrinsic_ == o.intrinsic_; }
  bool operator!=(const EulerSequence& o) const { return !(*this == o); }

 private:
  /// The input as it appears in messages: quoted, control bytes and the quote character
  /// escaped (\xNN, \", \\), so that a NUL or newline cannot cut or garble the message;
  /// inputs longer than 32 bytes are shown by their first 32 bytes and their length.
  static std::string quote(std::string_view s, char q = '"') {
    static const char hex[] = "0123456789abcdef";
    std::string out(1, q);
    for (size_t n = 0; n < s.size() && n < 32; ++n) {
      const auto c = static_cast<unsigned char>(s[n]);
      if (c == static_cast<unsigned char>(q) || c == '\\') {
        out += '\\';
        out += static_cast<char>(c);
      } else if (c < 0x20 || c == 0x7f) {
        out += "\\x";
        out += hex[c >> 4];
        out += hex[c & 15];
      } else {
        out += static_cast<char>(c);
      }
    }
    out += q;
    if (s.size() > 32) out += "... (" + std::to_string(s.size()) + " bytes)";
    return out;
  }

  std::array<int, 3> axes_{};
  bool intrinsic_ = true;
};

/// Which outer angle is set to zero at gimbal lock (CONVENTIONS §2). Both refer to the angles
/// in the order the sequence is written.
enum class GimbalLockPolicy {
  zero_first,  ///< the lecture's and Craig's choice (default): first angle 0, third absorbs
  zero_third,  ///< scipy's choice: third angle 0, first absorbs
};

/// Result of extracting Euler angles (radians, in the order the sequence is written).
template <typename T>
struct EulerSolution {
  using Vector3 = Eigen::Matrix<T, 3, 1>;
  /// The canonical solution: outer angles in (−π, π], middle angle in [−π/2, π/2]
  /// (Tait–Bryan) or [0, π] (proper Euler).
  Vector3 angles;
  /// True when the middle angle is within the lock tolerance of its singular value
  /// (sin d <= gimbal_lock_tolerance<T>()); the lock policy then fixed one outer angle.
  bool gimbal_lock = false;
  /// The other solution for the same rotation: (α + π, π − β, γ + π) for Tait–Bryan and
  /// (α + π, −β, γ + π) for proper Euler, outer angles wrapped to (−π, π]; its middle angle
  /// lies outside the canonical range. At gimbal lock, the solution of the other policy.
  Vector3 alternate;
};

namespace detail {

/// The sequence as plain data for the kernels.
inline EulerAxes euler_axes(const EulerSequence& s) {
  return EulerAxes{{s.axis(0), s.axis(1), s.axis(2)}, s.is_intrinsic()};
}

/// A kernel's extraction as the public solution type.
template <typename T>
EulerSolution<T> to_solution(const EulerResult<T>& r) {
  EulerSolution<T> s;
  s.angles = r.angles;
  s.gimbal_lock = r.gimbal_lock;
  s.alternate = r.alternate;
  return s;
}

/// Runs an extraction kernel, kernel(input, axes, zero_first, lock tolerance), through
/// compute<T>; the lock tolerance is T's, whatever the working type.
template <typename T, typename Kernel, typename In>
EulerSolution<T> extract(const EulerSequence& seq, GimbalLockPolicy policy, Kernel kernel, const In& in) {
  const EulerAxes ax = euler_axes(seq);
  const bool zero_first = policy == GimbalLockPolicy::zero_first;
  const real_t<T> tol = gimbal_lock_tolerance<T>();
  return to_solution<T>(compute<T>([&](const auto& x) { return kernel(x, ax, zero_first, tol); }, in));
}

template <typename T>
void check_angles(const Vec3<T>& angles, const char* who) {
  require_finite_vector(angles, who, "the Euler angles");
}

}  // namespace detail

/// The rotation matrix of Euler angles (radians, in the order the sequence is written):
/// intrinsic a-b-c gives R_a(α) R_b(β) R_c(γ), extrinsic gives R_c(γ) R_b(β) R_a(α).
/// Computed in closed form (one permutation of the xyz / xyx products).
/// @throws non_finite_input if an angle is NaN or Inf.
template <typename T>
RotationMatrix<T> euler_to_rotation_matrix(const EulerSequence& seq, const Eigen::Matrix<T, 3, 1>& angles) {
  detail::check_angles(angles, "euler_to_rotation_matrix");
  const detail::EulerAxes ax = detail::euler_axes(seq);
  return RotationMatrix<T>::make_unchecked(
      detail::compute<T>([ax](const auto& a) { return detail::euler_to_matrix(ax, a); }, angles));
}

/// The unit quaternion of Euler angles (radians): the product of the three axis quaternions
/// in the same order as the matrices. @throws non_finite_input if an angle is NaN or Inf.
template <typename T>
UnitQuaternion<T> euler_to_quaternion(const EulerSequence& seq, const Eigen::Matrix<T, 3, 1>& angles) {
  detail::check_angles(angles, "euler_to_quaternion");
  const detail::EulerAxes ax = detail::euler_axes(seq);
  const Eigen::Matrix<T, 4, 1> q =
      detail::compute<T>([ax](const auto& a) { return detail::euler_to_quat(ax, a); }, angles);
  return UnitQuaternion<T>::make_unchecked(Quaternion<T>::from_wxyz(q[0], q[1], q[2], q[3]));
}

/// Euler angles of a rotation matrix (radians, canonical ranges, CONVENTIONS §2).
/// The first angle comes from one column, the middle from atan2(sin, cos) of matrix
/// entries, and the third from the residual rotation once the first is removed, so the
/// reconstructed rotation is exact (to a few ulp) at every distance from the lock.
/// At gimbal lock (sin of the distance to the singular middle angle <=
/// gimbal_lock_tolerance<T>()) the angle selected by `policy` is set to 0.
/// Example: ZYX at θ = +90° gives ψ = 0, φ = atan2(r12, r22).
template <typename T>
EulerSolution<T> euler_from_rotation_matrix(const RotationMatrix<T>& R_AB, const EulerSequence& seq,
                                            GimbalLockPolicy policy = GimbalLockPolicy::zero_first) {
  return detail::extract<T>(seq, policy, [](const auto&... a) { return detail::euler_from_matrix(a...); },
                            R_AB.matrix());
}

/// Euler angles of a unit quaternion (radians, canonical ranges, CONVENTIONS §2), by the
/// direct method of Bernardes & Viollet (2022): no matrix is formed, the middle angle is
/// 2·atan2 of two half-norms (with its complement taken near the lock for full accuracy),
/// and the outer angles are the sum and difference of two atan2 half-angles, accurate
/// arbitrarily close to the lock. Gimbal lock and `policy` as euler_from_rotation_matrix.
template <typename T>
EulerSolution<T> euler_from_quaternion(const UnitQuaternion<T>& q_AB, const EulerSequence& seq,
                                       GimbalLockPolicy policy = GimbalLockPolicy::zero_first) {
  return detail::extract<T>(seq, policy, [](const auto&... a) { return detail::euler_from_quat(a...); },
                            detail::unit_quat_in(q_AB.coeffs_wxyz()));
}

/// Distance (radians, >= 0) of the middle angle of `angles` from the nearest gimbal-lock
/// value of `seq`: ±π/2 for Tait–Bryan, 0 or π (mod 2π) for proper Euler.
/// @throws non_finite_input if an angle is NaN or Inf.
template <typename T>
T euler_lock_distance(const EulerSequence& seq, const Eigen::Matrix<T, 3, 1>& angles) {
  detail::check_angles(angles, "euler_lock_distance");
  const bool proper = seq.is_proper_euler();
  return detail::compute_plain<T>([proper](const auto& b) { return detail::euler_lock_distance(proper, b); }, angles[1]);
}

/// Roll–pitch–yaw (radians): rpy(roll, pitch, yaw) = intrinsic "ZYX" with (yaw, pitch, roll)
/// = Rz(yaw) Ry(pitch) Rx(roll) (CONVENTIONS §2). @throws non_finite_input for NaN/Inf.
template <typename T>
RotationMatrix<T> rpy(const T& roll, const T& pitch, const T& yaw) {
  return euler_to_rotation_matrix<T>(EulerSequence("ZYX"), Eigen::Matrix<T, 3, 1>(yaw, pitch, roll));
}

/// Roll, pitch, yaw (radians, in that order) of a rotation matrix: the intrinsic "ZYX"
/// extraction with its angles reordered. Pitch in [−π/2, π/2]; at gimbal lock (pitch = ±π/2)
/// the default policy zeroes yaw (the first angle of "ZYX").
template <typename T>
EulerSolution<T> to_rpy(const RotationMatrix<T>& R_AB, GimbalLockPolicy policy = GimbalLockPolicy::zero_first) {
  EulerSolution<T> s = euler_from_rotation_matrix(R_AB, EulerSequence("ZYX"), policy);
  s.angles = Eigen::Matrix<T, 3, 1>(s.angles[2], s.angles[1], s.angles[0]);
  s.alternate = Eigen::Matrix<T, 3, 1>(s.alternate[2], s.alternate[1], s.alternate[0]);
  return s;
}

}  // namespace rotkit
