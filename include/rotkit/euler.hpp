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
#include <utility>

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
///
/// A literal type: sequences can be `constexpr` values (`constexpr EulerSequence zyx("ZYX");`,
/// or the named constants in rotkit::sequences), and parsing a valid string allocates nothing
/// (the message is built only when the string is refused). A malformed string in a constant
/// expression does not compile.
class EulerSequence {
 public:
  /// Parses a sequence string (CONVENTIONS §2).
  /// @throws invalid_euler_sequence if the string is not exactly three letters from
  ///   {x, y, z} (extrinsic) or {X, Y, Z} (intrinsic), mixes cases, or repeats an axis in
  ///   consecutive positions. The message names the offending character and the fix.
  constexpr explicit EulerSequence(std::string_view s) {
    if (s.size() != 3) refuse(s, problem::length, 0);
    int upper = 0;
    for (int n = 0; n < 3; ++n) {
      const char c = s[static_cast<size_t>(n)];
      if (c >= 'x' && c <= 'z') {
        axes_[static_cast<size_t>(n)] = c - 'x';
      } else if (c >= 'X' && c <= 'Z') {
        axes_[static_cast<size_t>(n)] = c - 'X';
        ++upper;
      } else {
        refuse(s, problem::character, n);
      }
    }
    if (upper != 0 && upper != 3) refuse(s, problem::mixed_case, 0);
    intrinsic_ = upper == 3;
    for (int n = 0; n < 2; ++n)
      if (axes_[static_cast<size_t>(n)] == axes_[static_cast<size_t>(n + 1)]) refuse(s, problem::repeated_axis, n);
  }

  /// The 3-axis sequence that a sequence of 1 to 3 axis letters stands for, as scipy's
  /// from_euler takes them: "a" is a-b-a and "ab" is a-b-c, where the added rotations have
  /// angle 0 (the given letters' angles come first, the added ones are 0). The added letter is
  /// y after an x, else x, in the case of the given ones, so consecutive axes stay different:
  /// "x" → "xyx", "Z" → "ZXZ", "xy" → "xyx", "ZX" → "ZXY". A 3-letter string is parsed as by
  /// the constructor.
  /// @throws invalid_euler_sequence, its message about `s` as given (not the padded string),
  ///   if `s` is empty or longer than 3, has a character outside {x, y, z, X, Y, Z}, mixes
  ///   cases or repeats an axis in consecutive positions.
  static constexpr EulerSequence padded(std::string_view s) {
    if (s.size() == 3) return EulerSequence(s);
    if (s.size() != 1 && s.size() != 2) refuse(s, problem::length, 0, true);
    int axes[2] = {0, 0};
    int upper = 0;
    for (int n = 0; n < static_cast<int>(s.size()); ++n) {
      const char c = s[static_cast<size_t>(n)];
      if (c >= 'x' && c <= 'z') {
        axes[n] = c - 'x';
      } else if (c >= 'X' && c <= 'Z') {
        axes[n] = c - 'X';
        ++upper;
      } else {
        refuse(s, problem::character, n, true);
      }
    }
    if (upper != 0 && upper != static_cast<int>(s.size())) refuse(s, problem::mixed_case, 0, true);
    if (s.size() == 2 && axes[0] == axes[1]) refuse(s, problem::repeated_axis, 0, true);
    const int last = axes[s.size() - 1];
    const int added = last == 0 ? 1 : 0;
    return s.size() == 1 ? EulerSequence(last, added, last, upper != 0)
                         : EulerSequence(axes[0], axes[1], added, upper != 0);
  }

  /// All 24 conventions: the 12 intrinsic ones, then the 12 extrinsic ones (the same order as
  /// rotkit::sequences). Usable in constant expressions.
  static constexpr std::array<EulerSequence, 24> all() {
    return {EulerSequence("XYZ"), EulerSequence("YZX"), EulerSequence("ZXY"), EulerSequence("XZY"),
            EulerSequence("ZYX"), EulerSequence("YXZ"), EulerSequence("ZXZ"), EulerSequence("XYX"),
            EulerSequence("YZY"), EulerSequence("ZYZ"), EulerSequence("XZX"), EulerSequence("YXY"),
            EulerSequence("xyz"), EulerSequence("yzx"), EulerSequence("zxy"), EulerSequence("xzy"),
            EulerSequence("zyx"), EulerSequence("yxz"), EulerSequence("zxz"), EulerSequence("xyx"),
            EulerSequence("yzy"), EulerSequence("zyz"), EulerSequence("xzx"), EulerSequence("yxy")};
  }

  /// Axis of the n-th rotation (n = 0, 1, 2), as written: 0 = x, 1 = y, 2 = z.
  constexpr int axis(int n) const { return axes_[static_cast<size_t>(n)]; }
  /// About the moving axes (upper case)?
  constexpr bool is_intrinsic() const { return intrinsic_; }
  /// About the fixed axes (lower case)?
  constexpr bool is_extrinsic() const { return !intrinsic_; }
  /// First and third axes equal (zxz, ...): middle angle in [0, π], lock at 0 and π.
  constexpr bool is_proper_euler() const { return axes_[0] == axes_[2]; }
  /// Three distinct axes (zyx, ...): middle angle in [−π/2, π/2], lock at ±π/2.
  constexpr bool is_tait_bryan() const { return !is_proper_euler(); }

  /// The same rotation written the other way: intrinsic a-b-c with angles (α, β, γ) equals
  /// extrinsic c-b-a with angles (γ, β, α), and vice versa.
  constexpr EulerSequence reversed() const { return EulerSequence(axes_[2], axes_[1], axes_[0], !intrinsic_); }

  /// The sequence as written, e.g. "ZYX".
  std::string to_string() const {
    std::string s(3, ' ');
    for (int n = 0; n < 3; ++n) s[static_cast<size_t>(n)] = static_cast<char>((intrinsic_ ? 'X' : 'x') + axis(n));
    return s;
  }

  constexpr bool operator==(const EulerSequence& o) const {
    return axes_[0] == o.axes_[0] && axes_[1] == o.axes_[1] && axes_[2] == o.axes_[2] && intrinsic_ == o.intrinsic_;
  }
  constexpr bool operator!=(const EulerSequence& o) const { return !(*this == o); }

 private:
  enum class problem { length, character, mixed_case, repeated_axis };

  constexpr EulerSequence(int a0, int a1, int a2, bool intrinsic) : axes_{{a0, a1, a2}}, intrinsic_(intrinsic) {}

  /// The failure path of the constructor, kept out of line and cold: builds the message
  /// (what was wrong, at which position, and the rule) and throws. Never reached in a
  /// constant expression for a valid string; for an invalid one, it stops compilation.
  /// `short_form`: the rule is padded()'s (1 to 3 letters).
  [[noreturn]] ROTKIT_COLD static void refuse(std::string_view s, problem p, int n, bool short_form = false) {
    std::string what = quote(s) + " is not an Euler sequence: ";
    switch (p) {
      case problem::length:
        what += "it has " + std::to_string(s.size()) + " characters instead of " + (short_form ? "1 to 3" : "3");
        break;
      case problem::character:
        what += "character " + std::to_string(n + 1) + " (" + quote(s.substr(static_cast<size_t>(n), 1), '\'') +
                ") is not one of x, y, z, X, Y, Z";
        break;
      case problem::mixed_case:
        what += "it mixes upper case (intrinsic) and lower case (extrinsic) letters; write " +
                std::string(short_form ? "all of them" : "all three") + " in one case";
        break;
      case problem::repeated_axis:
        what += "the axis '" + std::string(1, s[static_cast<size_t>(n)]) + "' appears at positions " +
                std::to_string(n + 1) + " and " + std::to_string(n + 2) +
                "; consecutive rotations about the same axis merge into one";
        break;
    }
    what += short_form ? ". A sequence here is 1 to 3 axis letters (the missing rotations have angle 0)"
                       : ". A sequence is three axis letters";
    what +=
        ", upper case for intrinsic rotations (about the moving axes, e.g. \"ZYX\") or lower case for extrinsic "
        "ones (about the fixed axes, e.g. \"xyz\"), with consecutive letters different";
    throw invalid_euler_sequence("EulerSequence", std::move(what));
  }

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

/// The 24 Euler sequences as named constants (CONVENTIONS §2): UPPER case = intrinsic (about
/// the moving axes, R = R_a(α) R_b(β) R_c(γ)), lower case = extrinsic (about the fixed axes,
/// R = R_c(γ) R_b(β) R_a(α)); e.g. `euler_to_rotation_matrix(sequences::ZYX, angles)`.
/// `sequences::ZYX` is the roll–pitch–yaw sequence (angles yaw, pitch, roll), equal to
/// `sequences::xyz` with the angles reversed.
namespace sequences {
// Intrinsic Tait–Bryan.
inline constexpr EulerSequence XYZ{"XYZ"}, YZX{"YZX"}, ZXY{"ZXY"}, XZY{"XZY"}, ZYX{"ZYX"}, YXZ{"YXZ"};
// Intrinsic proper Euler.
inline constexpr EulerSequence ZXZ{"ZXZ"}, XYX{"XYX"}, YZY{"YZY"}, ZYZ{"ZYZ"}, XZX{"XZX"}, YXY{"YXY"};
// Extrinsic Tait–Bryan.
inline constexpr EulerSequence xyz{"xyz"}, yzx{"yzx"}, zxy{"zxy"}, xzy{"xzy"}, zyx{"zyx"}, yxz{"yxz"};
// Extrinsic proper Euler.
inline constexpr EulerSequence zxz{"zxz"}, xyx{"xyx"}, yzy{"yzy"}, zyz{"zyz"}, xzx{"xzx"}, yxy{"yxy"};
}  // namespace sequences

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
  const IntrinsicAxes ax = intrinsic_axes(euler_axes(seq));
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

/// Roll, pitch and yaw angles (radians), named: the angles of rpy(roll, pitch, yaw) =
/// Rz(yaw) Ry(pitch) Rx(roll), i.e. intrinsic "ZYX" with (yaw, pitch, roll) (CONVENTIONS §2).
template <typename T>
struct RollPitchYawAngles {
  using Vector3 = Eigen::Matrix<T, 3, 1>;
  T roll{0};   ///< about x, applied first to a vector (the last factor)
  T pitch{0};  ///< about y
  T yaw{0};    ///< about z, applied last (the first factor)
  /// The angles as a vector in the order (roll, pitch, yaw) — the reverse of "ZYX"'s order.
  Vector3 vector() const { return Vector3(roll, pitch, yaw); }
};

/// Result of to_rpy: the canonical roll, pitch, yaw (radians) with the lock flag and the
/// other solution, every angle named (read `r.roll`, `r.alternate.yaw`, ...).
///  - Ranges: roll and yaw in (−π, π], pitch in [−π/2, π/2].
///  - gimbal_lock: pitch within the lock tolerance of ±π/2 (cos pitch <= gimbal_lock_tolerance<T>());
///    only yaw − roll (pitch = +π/2) or yaw + roll (pitch = −π/2) is then defined, and the
///    policy fixes one of them: GimbalLockPolicy::zero_first (default) sets yaw = 0 (the first
///    angle of "ZYX", the lecture's / Craig's choice), zero_third sets roll = 0 (scipy's).
///  - alternate: (roll + π, π − pitch, yaw + π), each wrapped to (−π, π], its pitch outside
///    [−π/2, π/2]; at gimbal lock, the solution of the other policy.
/// rpy(r) and rpy(r.alternate) both reproduce the rotation.
template <typename T>
struct RollPitchYaw : RollPitchYawAngles<T> {
  bool gimbal_lock = false;           ///< see above
  RollPitchYawAngles<T> alternate;    ///< the other solution (named fields too)
};

/// Roll–pitch–yaw (radians): rpy(roll, pitch, yaw) = intrinsic "ZYX" with (yaw, pitch, roll)
/// = Rz(yaw) Ry(pitch) Rx(roll) (CONVENTIONS §2). Allocation-free.
/// @throws non_finite_input for NaN/Inf.
template <typename T>
RotationMatrix<T> rpy(const T& roll, const T& pitch, const T& yaw) {
  const Eigen::Matrix<T, 3, 1> angles(yaw, pitch, roll);
  detail::check_angles(angles, "rpy");  // what euler_to_rotation_matrix refuses, named for rpy
  return euler_to_rotation_matrix<T>(sequences::ZYX, angles);
}

/// rpy(a.roll, a.pitch, a.yaw): the rotation of named angles, e.g. rpy(to_rpy(R_AB)) or
/// rpy(to_rpy(R_AB).alternate). @throws non_finite_input for NaN/Inf.
template <typename T>
RotationMatrix<T> rpy(const RollPitchYawAngles<T>& a) {
  return rpy<T>(a.roll, a.pitch, a.yaw);
}

namespace detail {
/// An intrinsic "ZYX" solution (yaw, pitch, roll) with its angles named.
template <typename T>
RollPitchYaw<T> rpy_from_zyx(const EulerSolution<T>& s) {
  RollPitchYaw<T> r;
  r.roll = s.angles[2];
  r.pitch = s.angles[1];
  r.yaw = s.angles[0];
  r.gimbal_lock = s.gimbal_lock;
  r.alternate.roll = s.alternate[2];
  r.alternate.pitch = s.alternate[1];
  r.alternate.yaw = s.alternate[0];
  return r;
}
}  // namespace detail

/// Roll, pitch, yaw of a rotation matrix (radians; ranges, lock flag, policy and alternate as
/// documented at RollPitchYaw): the intrinsic "ZYX" extraction euler_from_rotation_matrix
/// with its angles named. At pitch = ±π/2 the default policy zeroes yaw.
template <typename T>
RollPitchYaw<T> to_rpy(const RotationMatrix<T>& R_AB, GimbalLockPolicy policy = GimbalLockPolicy::zero_first) {
  return detail::rpy_from_zyx<T>(euler_from_rotation_matrix(R_AB, sequences::ZYX, policy));
}

/// Roll, pitch, yaw of a unit quaternion (radians; as to_rpy for a matrix), through the
/// direct quaternion extraction euler_from_quaternion with "ZYX" (no matrix is formed).
template <typename T>
RollPitchYaw<T> to_rpy(const UnitQuaternion<T>& q_AB, GimbalLockPolicy policy = GimbalLockPolicy::zero_first) {
  return detail::rpy_from_zyx<T>(euler_from_quaternion(q_AB, sequences::ZYX, policy));
}

}  // namespace rotkit
