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
#include "detail/kernels.hpp"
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
  [[noreturn]] ROTKIT_COLD static void refuse(std::string_view s, problem p, int n) {
    std::string what = quote(s) + " is not an Euler sequence: ";
    switch (p) {
      case problem::length:
        what += "it has " + std::to_string(s.size()) + " characters instead of 3";
        break;
      case problem::character:
        what += "character " + std::to_string(n + 1) + " (" + quote(s.substr(static_cast<size_t>(n), 1), '\'') +
                ") is not one of x, y, z, X, Y, Z";
        break;
      case problem::mixed_case:
        what += "it mixes upper case (intrinsic) and lower case (extrinsic) letters; write all three in one case";
        break;
      case problem::repeated_axis:
        what += "the axis '" + std::string(1, s[static_cast<size_t>(n)]) + "' appears at positions " +
                std::to_string(n + 1) + " and " + std::to_string(n + 2) +
                "; consecutive rotations about the same axis merge into one";
        break;
    }
    what +=
        ". A sequence is three axis letters, upper case for intrinsic rotations (about the moving "
        "axes, e.g. \"ZYX\") or lower case for extrinsic ones (about the fixed axes, e.g. \"xyz\"), "
        "with consecutive letters different";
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

// A sequence reduced to intrinsic form R = R_i(α) R_j(β) R_l(γ) with l = i (proper) or
// l = k (Tait–Bryan), k = 3 − i − j the remaining axis, and eps = +1 if (i, j, k) is cyclic.
struct IntrinsicAxes {
  int i, j, k, eps;
  bool proper;
  bool reversed;  // extrinsic input: user angles are (γ, β, α)
};

inline IntrinsicAxes intrinsic_axes(const EulerSequence& s) {
  const EulerSequence n = s.is_intrinsic() ? s : s.reversed();
  IntrinsicAxes a{};
  a.i = n.axis(0);
  a.j = n.axis(1);
  a.k = 3 - a.i - a.j;
  a.eps = ((a.j - a.i + 3) % 3 == 1) ? 1 : -1;
  a.proper = s.is_proper_euler();
  a.reversed = s.is_extrinsic();
  return a;
}

template <typename T>
Vec3<T> user_order(const IntrinsicAxes& ax, const T& alpha, const T& beta, const T& gamma) {
  return ax.reversed ? Vec3<T>(gamma, beta, alpha) : Vec3<T>(alpha, beta, gamma);
}

/// a + π wrapped to (−π, π], compensated.
template <typename T>
T add_pi(const T& a) {
  using R = real_t<T>;
  const R hi = pi_hi<R>(), lo = pi_lo<R>();
  return value_of(a) > 0 ? wrap_to_pi<T>((a - hi) - lo) : wrap_to_pi<T>((a + hi) + lo);
}

/// The other solution (see EulerSolution::alternate), from intrinsic-order angles.
template <typename T>
Vec3<T> alternate_solution(bool proper, const T& alpha, const T& beta, const T& gamma) {
  T b;
  if (proper) {
    b = -beta;
  } else {
    b = value_of(beta) >= 0 ? quarter_turns_minus<T>(2, beta) : -quarter_turns_minus<T>(2, -beta);
  }
  return Vec3<T>(add_pi<T>(alpha), b + T(0), add_pi<T>(gamma));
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
  using std::cos;
  using std::sin;
  if constexpr (detail::has_wider_v<T>) {  // computed in the wider working type, rounded once
    using W = detail::wide_t<T>;
    return RotationMatrix<T>::make_unchecked(
        euler_to_rotation_matrix<W>(seq, angles.template cast<W>()).matrix().template cast<T>());
  }
  detail::check_angles(angles, "euler_to_rotation_matrix");
  const detail::IntrinsicAxes ax = detail::intrinsic_axes(seq);
  const T a = ax.reversed ? angles[2] : angles[0];
  const T b = angles[1];
  const T g = ax.reversed ? angles[0] : angles[2];
  const T e(ax.eps);
  // R = P M Pᵀ with P e_x = e_i, P e_y = e_j, P e_z = e_k, and the angles' signs flipped
  // when P is a reflection (eps = −1): rotations conjugated by P turn the other way.
  const T ca = cos(a), sa = e * sin(a), cb = cos(b), sb = e * sin(b), cg = cos(g), sg = e * sin(g);
  Eigen::Matrix<T, 3, 3> M;
  if (ax.proper) {  // Rx(a) Ry(b) Rx(g)
    M << cb, sb * sg, sb * cg,                                 //
        sa * sb, ca * cg - sa * cb * sg, -ca * sg - sa * cb * cg,  //
        -ca * sb, sa * cg + ca * cb * sg, ca * cb * cg - sa * sg;
  } else {  // Rx(a) Ry(b) Rz(g)
    M << cb * cg, -cb * sg, sb,                                //
        ca * sg + sa * sb * cg, ca * cg - sa * sb * sg, -sa * cb,  //
        sa * sg - ca * sb * cg, sa * cg + ca * sb * sg, ca * cb;
  }
  const int p[3] = {ax.i, ax.j, ax.k};
  Eigen::Matrix<T, 3, 3> R;
  for (int m = 0; m < 3; ++m)
    for (int n = 0; n < 3; ++n) R(p[m], p[n]) = M(m, n);
  return RotationMatrix<T>::make_unchecked(R);
}

/// The unit quaternion of Euler angles (radians): the product of the three axis quaternions
/// in the same order as the matrices. @throws non_finite_input if an angle is NaN or Inf.
template <typename T>
UnitQuaternion<T> euler_to_quaternion(const EulerSequence& seq, const Eigen::Matrix<T, 3, 1>& angles) {
  if constexpr (detail::has_wider_v<T>) {  // computed in the wider working type, rounded once
    using W = detail::wide_t<T>;
    return euler_to_quaternion<W>(seq, angles.template cast<W>()).template cast<T>();
  }
  detail::check_angles(angles, "euler_to_quaternion");
  UnitQuaternion<T> q;
  const auto axis_quat = [](int axis, const T& angle) {
    return axis == 0 ? UnitQuaternion<T>::Rx(angle)
                     : axis == 1 ? UnitQuaternion<T>::Ry(angle) : UnitQuaternion<T>::Rz(angle);
  };
  for (int n = 0; n < 3; ++n) {
    const UnitQuaternion<T> qn = axis_quat(seq.axis(n), angles[n]);
    q = seq.is_intrinsic() ? q * qn : qn * q;
  }
  return q;
}

namespace detail {

// The two extractions below are computed in the wider working type W = wide_t<T> (numeric.hpp)
// and rounded once, which keeps the middle angle within ~0.5 ulp (in T, the atan2 and the
// half-norms it is formed from cost up to 1.5 ulp, 3.4e-16 rad). The gimbal-lock test is
// made against the tolerance of the caller's scalar T, so which inputs count as locked does
// not depend on the working type.

/// A solution in the working type rounded to T; outer angles stay in (−π, π] (−pi_hi, the
/// rounding of −π + tiny, is reported as +pi_hi exactly as wrap_to_pi does).
template <typename T, typename W>
EulerSolution<T> round_solution(const EulerSolution<W>& s) {
  if constexpr (std::is_same_v<T, W>) {
    return s;
  } else {
    const auto round = [](const Eigen::Matrix<W, 3, 1>& a) {
      const Eigen::Matrix<T, 3, 1> r = a.template cast<T>();
      return Eigen::Matrix<T, 3, 1>(wrap_to_pi<T>(r[0]), r[1] + T(0), wrap_to_pi<T>(r[2]));
    };
    EulerSolution<T> out;
    out.angles = round(s.angles);
    out.alternate = round(s.alternate);
    out.gimbal_lock = s.gimbal_lock;
    return out;
  }
}

/// euler_from_rotation_matrix in the working type T, lock tolerance `lock_tol`.
template <typename T>
EulerSolution<T> euler_from_matrix_impl(const Eigen::Matrix<T, 3, 3>& M, const EulerSequence& seq,
                                        GimbalLockPolicy policy, real_t<T> lock_tol) {
  using std::atan2;
  using std::cos;
  using std::hypot;
  using std::sin;
  const detail::IntrinsicAxes ax = detail::intrinsic_axes(seq);
  const int i = ax.i, j = ax.j, k = ax.k;
  const T e(ax.eps);
  const auto r = [&M](int row, int col) { return M(row, col); };
  // Zeroing the user's first angle means zeroing the intrinsic third one for extrinsic input.
  const bool zero_alpha = (policy == GimbalLockPolicy::zero_first) != ax.reversed;

  // γ from α through row j of R_i(α)ᵀ R, and α from γ through column j of R R_l(γ)ᵀ
  // (the residual rotations; see docs/derivations.md).
  const auto gamma_of = [&](const T& a) {
    const T ca = cos(a), sa = sin(a);
    return ax.proper ? atan2(-e * ca * r(j, k) - sa * r(k, k), ca * r(j, j) + e * sa * r(k, j))
                     : atan2(e * ca * r(j, i) + sa * r(k, i), ca * r(j, j) + e * sa * r(k, j));
  };
  const auto alpha_of = [&](const T& g) {
    const T cg = cos(g), sg = sin(g);
    return ax.proper ? atan2(e * cg * r(k, j) - sg * r(k, k), cg * r(j, j) - e * sg * r(j, k))
                     : atan2(sg * r(k, i) + e * cg * r(k, j), e * sg * r(j, i) + cg * r(j, j));
  };
  T alpha, beta, gamma, lock_measure;
  if (ax.proper) {
    lock_measure = hypot(r(i, j), r(i, k));  // sin β
    beta = atan2(lock_measure, r(i, i));
    alpha = atan2(r(j, i), -e * r(k, i));
  } else {
    lock_measure = hypot(r(j, k), r(k, k));  // cos β
    beta = atan2(e * r(i, k), lock_measure);
    alpha = atan2(-e * r(j, k), r(k, k));
  }
  EulerSolution<T> out;
  out.gimbal_lock = detail::value_of(lock_measure) <= lock_tol;
  if (!out.gimbal_lock) {
    alpha = detail::wrap_to_pi<T>(alpha);
    gamma = detail::wrap_to_pi<T>(gamma_of(alpha));
    out.angles = detail::user_order<T>(ax, alpha, beta + T(0), gamma);
    const detail::Vec3<T> alt = detail::alternate_solution<T>(ax.proper, alpha, beta, gamma);
    out.alternate = detail::user_order<T>(ax, alt[0], alt[1], alt[2]);
    return out;
  }
  const T a0(0), g0 = detail::wrap_to_pi<T>(gamma_of(T(0)));   // α = 0 solution
  const T g1(0), a1 = detail::wrap_to_pi<T>(alpha_of(T(0)));   // γ = 0 solution
  const detail::Vec3<T> s_alpha0 = detail::user_order<T>(ax, a0, beta + T(0), g0);
  const detail::Vec3<T> s_gamma0 = detail::user_order<T>(ax, a1, beta + T(0), g1);
  out.angles = zero_alpha ? s_alpha0 : s_gamma0;
  out.alternate = zero_alpha ? s_gamma0 : s_alpha0;
  return out;
}

/// euler_from_quaternion in the working type T, lock tolerance `lock_tol`.
template <typename T>
EulerSolution<T> euler_from_quaternion_impl(const UnitQuaternion<T>& q_AB, const EulerSequence& seq,
                                            GimbalLockPolicy policy, real_t<T> lock_tol) {
  using std::atan2;
  using std::hypot;
  const detail::IntrinsicAxes ax = detail::intrinsic_axes(seq);
  const T e(ax.eps);
  const T w = q_AB.w();
  const Eigen::Matrix<T, 3, 1> v = q_AB.vec();
  const T vi = v[ax.i], vj = v[ax.j], vk = v[ax.k];
  // Proper form: w = C cos σ, b = C sin σ, c = S cos δ, d = S sin δ with C = cos(β'/2),
  // S = sin(β'/2), σ = (α + γ')/2, δ = (α − γ')/2. Tait–Bryan input is first multiplied by
  // (1 + e_j) (a quarter turn about j, unnormalized), giving β' = β + π/2 and γ' = −eps γ.
  T a, b, c, d;
  if (ax.proper) {
    a = w;
    b = vi;
    c = vj;
    d = e * vk;
  } else {
    a = w - vj;
    b = vi - e * vk;
    c = vj + w;
    d = vi + e * vk;
  }
  const T h_ab = hypot(a, b), h_cd = hypot(c, d);
  const T sigma = atan2(b, a), delta = atan2(d, c);
  const bool near_zero = detail::value_of(h_cd) <= detail::value_of(h_ab);  // β' <= π/2
  T beta;
  if (ax.proper) {
    beta = near_zero ? 2 * atan2(h_cd, h_ab) : detail::quarter_turns_minus<T>(2, 2 * atan2(h_ab, h_cd));
  } else {
    // β = β' − π/2 = 2 atan2(h_cd − h_ab, h_cd + h_ab) = 2 atan2(h_cd² − h_ab², (h_ab + h_cd)²)
    // with h_cd² − h_ab² = 4 (w vj + eps vi vk) free of cancellation; near ±π/2 use the
    // complement of the small half-angle instead.
    const T num = 4 * (w * vj + e * vi * vk);
    const T den = (h_ab + h_cd) * (h_ab + h_cd);
    if (2 * std::fabs(detail::value_of(num)) <= detail::value_of(den)) {
      beta = 2 * atan2(num, den);
    } else if (detail::value_of(num) > 0) {
      beta = detail::quarter_turns_minus<T>(1, 2 * atan2(h_ab, h_cd));
    } else {
      beta = -detail::quarter_turns_minus<T>(1, 2 * atan2(h_cd, h_ab));
    }
  }
  // Lock measure: sin β' = 2 h_ab h_cd / (h_ab² + h_cd²), i.e. sin β (proper) or cos β (TB).
  const T lock_measure = 2 * (h_ab / (h_ab * h_ab + h_cd * h_cd)) * h_cd;
  const auto third = [&](const T& g_proper) { return ax.proper ? g_proper : -e * g_proper; };

  EulerSolution<T> out;
  out.gimbal_lock = detail::value_of(lock_measure) <= lock_tol;
  if (!out.gimbal_lock) {
    const T alpha = detail::wrap_to_pi<T>(sigma + delta);
    const T gamma = detail::wrap_to_pi<T>(third(sigma - delta));
    out.angles = detail::user_order<T>(ax, alpha, beta + T(0), gamma);
    const detail::Vec3<T> alt = detail::alternate_solution<T>(ax.proper, alpha, beta, gamma);
    out.alternate = detail::user_order<T>(ax, alt[0], alt[1], alt[2]);
    return out;
  }
  // Near β' = 0 only α + γ' = 2σ is defined; near β' = π only α − γ' = 2δ.
  const T free_angle = detail::wrap_to_pi<T>(near_zero ? 2 * sigma : 2 * delta);
  const T g_when_a0 = third(near_zero ? free_angle : -free_angle);
  const detail::Vec3<T> s_alpha0 =
      detail::user_order<T>(ax, T(0), beta + T(0), detail::wrap_to_pi<T>(g_when_a0));
  const detail::Vec3<T> s_gamma0 = detail::user_order<T>(ax, free_angle, beta + T(0), T(0));
  const bool zero_alpha = (policy == GimbalLockPolicy::zero_first) != ax.reversed;
  out.angles = zero_alpha ? s_alpha0 : s_gamma0;
  out.alternate = zero_alpha ? s_gamma0 : s_alpha0;
  return out;
}

}  // namespace detail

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
  using W = detail::wide_t<T>;
  return detail::round_solution<T, W>(detail::euler_from_matrix_impl<W>(
      R_AB.matrix().template cast<W>(), seq, policy, gimbal_lock_tolerance<T>()));
}

/// Euler angles of a unit quaternion (radians, canonical ranges, CONVENTIONS §2), by the
/// direct method of Bernardes & Viollet (2022): no matrix is formed, the middle angle is
/// 2·atan2 of two half-norms (with its complement taken near the lock for full accuracy),
/// and the outer angles are the sum and difference of two atan2 half-angles, accurate
/// arbitrarily close to the lock. Gimbal lock and `policy` as euler_from_rotation_matrix.
template <typename T>
EulerSolution<T> euler_from_quaternion(const UnitQuaternion<T>& q_AB, const EulerSequence& seq,
                                       GimbalLockPolicy policy = GimbalLockPolicy::zero_first) {
  using W = detail::wide_t<T>;
  return detail::round_solution<T, W>(detail::euler_from_quaternion_impl<W>(
      q_AB.template cast<W>(), seq, policy, gimbal_lock_tolerance<T>()));
}

/// Distance (radians, >= 0) of the middle angle of `angles` from the nearest gimbal-lock
/// value of `seq`: ±π/2 for Tait–Bryan, 0 or π (mod 2π) for proper Euler.
/// @throws non_finite_input if an angle is NaN or Inf.
template <typename T>
T euler_lock_distance(const EulerSequence& seq, const Eigen::Matrix<T, 3, 1>& angles) {
  using std::abs;
  detail::check_angles(angles, "euler_lock_distance");
  const T b = wrap_to_pi<T>(angles[1]);
  const detail::real_t<T> half_pi = detail::pi_hi<detail::real_t<T>>() / 2;
  if (seq.is_proper_euler()) {
    const T ab = abs(b);
    return detail::value_of(ab) <= half_pi ? ab : detail::quarter_turns_minus<T>(2, ab);
  }
  const T ab = abs(b);  // distance to ±π/2 within (−π, π]
  // Beyond π/2: ab − π/2 = (ab − hi/2) − lo/2, the first difference exact (Sterbenz), so the
  // distance keeps its relative accuracy on this side of the lock too.
  return detail::value_of(ab) <= half_pi
             ? detail::quarter_turns_minus<T>(1, ab)
             : (ab - T(half_pi)) - T(detail::pi_lo<detail::real_t<T>>() / 2);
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
