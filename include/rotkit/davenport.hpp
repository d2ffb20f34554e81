// rotkit — Davenport angles: three rotations about given unit axes, generalizing Euler angles.
//
// Conventions: docs/CONVENTIONS.md §5 (and §2, whose Euler angles are the case of coordinate
// axes). Axes n₁, n₂, n₃ with n₂ ⟂ n₁ and n₂ ⟂ n₃ (n₁ and n₃ may be equal, opposite or at any
// angle λ to each other); angles (α, β, γ) in radians, in the order the axes are given:
//   intrinsic:  R = R_{n₁}(α) R_{n₂}(β) R_{n₃}(γ)   (about the moving axes)
//   extrinsic:  R = R_{n₃}(γ) R_{n₂}(β) R_{n₁}(α)   (about the fixed axes, "in the reverse order")
// So extrinsic (n₁, n₂, n₃) with (α, β, γ) is intrinsic (n₃, n₂, n₁) with (γ, β, α), as for Euler.
//
// Extraction (Shuster & Markley, "Generalization of the Euler angles", J. Astronaut. Sci. 51(2),
// 2003; written out here for the intrinsic form). Let λ = atan2((n₁ × n₂)·n₃, n₁·n₃) ∈ (−π, π], the
// angle that takes n₁ to n₃ about −n₂: n₃ = R_{n₂}(−λ) n₁, so R_{n₃}(γ) = R_{n₂}(−λ) R_{n₁}(γ) R_{n₂}(λ)
// and R R_{n₂}(−λ) = R_{n₁}(α) R_{n₂}(β − λ) R_{n₁}(γ). In the frame C = [n₁  n₂  n₁ × n₂] this is the
// proper Euler sequence XYX: Cᵀ R R_{n₂}(−λ) C = Rx(α) Ry(β') Rx(γ) with β' = β − λ. rotkit's
// Euler extraction (euler_from_quaternion, the one source of that math: accuracy near the lock,
// the lock policy, the alternate solution) gives (α, β', γ), and β = λ + β'.
//
// Ranges returned (reducing to Euler's for coordinate axes): α, γ in (−π, π]; β in (−π, π] with
// β − λ ∈ [0, π] (mod 2π) when λ ∈ (−3π/4, π/4], and β − λ ∈ [−π, 0] otherwise. So β ∈ [0, π] for
// proper Euler axes (λ = 0, and λ = ±π where n₃ = −n₁) and β ∈ [−π/2, π/2] for Tait–Bryan axes
// (λ = ±π/2). (Which of the two solutions is canonical must switch somewhere between λ = 0 and
// π/2, and between −π/2 and −π; the switches are put at π/4 and −3π/4, as far as possible from
// the λ that coordinate axes and their rounding produce.) Gimbal lock: β − λ = 0 or π
// (mod 2π), i.e. R_{n₂}(β) n₃ = ±n₁: only α ± γ is defined; GimbalLockPolicy chooses which outer
// angle is set to 0 (the default zero_first sets α; for extrinsic axes, the user's first angle),
// and the reconstructed rotation is exact either way. The other solution is (α + π, 2λ − β, γ + π)
// (β wrapped to (−π, π]), or at the lock the solution of the other policy.
//
// Coordinate axes (each exactly x, y or z) are an Euler sequence and are extracted by
// euler_from_quaternion directly, so the answers are Euler's bit for bit. For other axes the lock
// test is made on the rotation in the frame C, which carries a few eps of rounding from the change
// of frame, with the wider band davenport_lock_tolerance (16 eps): a rotation built at the lock
// in double is then (nearly always) reported locked; one that is not has outer angles that are
// individually ill-conditioned but still reproduce the rotation to a few eps.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>

#include "angles.hpp"
#include "detail/checks.hpp"
#include "detail/numeric.hpp"
#include "errors.hpp"
#include "euler.hpp"
#include "quaternion.hpp"
#include "rotation_matrix.hpp"
#include "tolerances.hpp"

namespace rotkit {

/// Largest |n₁·n₂| and |n₂·n₃| (unit axes) that DavenportAxes accepts as perpendicular: 128 eps
/// (2.8e-14 for double), the orthonormality tolerance of a rotation matrix; the extraction then
/// reproduces the rotation to that order.
template <typename T>
constexpr detail::real_t<T> davenport_orthogonality_tolerance() {
  return orthonormality_tolerance<T>();
}

/// Davenport extraction about axes other than coordinate axes reports gimbal lock when the sine
/// of the middle angle's distance from the lock (β − λ from 0 or π) is <= this: 16 eps (3.6e-15
/// for double). Wider than Euler's 1 eps (gimbal_lock_tolerance) because the change of frame
/// rounds the rotation by a few eps; applying the lock policy then changes the reconstructed
/// rotation by at most ~2 · 16 eps rad.
template <typename T>
constexpr detail::real_t<T> davenport_lock_tolerance() {
  return 16 * detail::eps<T>();
}

/// Three rotation axes for Davenport angles, checked: unit (within unit_norm_tolerance, then
/// divided by their norms), finite, n₂ ⟂ n₁ and n₂ ⟂ n₃ within davenport_orthogonality_tolerance,
/// and intrinsic (moving axes) or extrinsic (fixed axes).
template <typename T>
class DavenportAxes {
 public:
  using Vector3 = Eigen::Matrix<T, 3, 1>;
  /// @throws non_finite_input for NaN/Inf; invalid_input for a non-unit axis (its norm is given;
  ///   normalize it first) or for n₂ not perpendicular to n₁ or n₃ (the dot product and the
  ///   angle's distance from 90° are given; make n₂ perpendicular, e.g. n₂ − (n₂·n₁) n₁
  ///   normalized, or choose other axes).
  DavenportAxes(const Vector3& n1, const Vector3& n2, const Vector3& n3, bool intrinsic = true)
      : n_{checked_axis(n1, "the first axis"), checked_axis(n2, "the second axis"), checked_axis(n3, "the third axis")},
        intrinsic_(intrinsic) {
    require_perpendicular(0, 1);
    require_perpendicular(2, 1);
  }
  /// The coordinate axes of an Euler sequence (x, y, z), intrinsic or extrinsic as the sequence.
  static DavenportAxes from_euler(const EulerSequence& seq) {
    return DavenportAxes(Vector3::Unit(seq.axis(0)), Vector3::Unit(seq.axis(1)), Vector3::Unit(seq.axis(2)),
                         seq.is_intrinsic());
  }
  /// Axis k (0, 1, 2) as given (unit).
  const Vector3& axis(int k) const { return n_[k]; }
  bool is_intrinsic() const { return intrinsic_; }
  /// λ = atan2((n₁ × n₂)·n₃, n₁·n₃) ∈ (−π, π] of the intrinsic form (axes reversed when
  /// extrinsic): the angle about −n₂ from the (intrinsic) first axis to the third.
  T lambda() const {
    const Vector3& m1 = n_[intrinsic_ ? 0 : 2];
    const Vector3& m3 = n_[intrinsic_ ? 2 : 0];
    using std::atan2;
    return atan2(m1.cross(n_[1]).dot(m3), m1.dot(m3));
  }

 private:
  static Vector3 checked_axis(const Vector3& n, const char* what) {
    detail::require_finite_vector(n, "DavenportAxes", what);
    const T len = detail::norm3(n[0], n[1], n[2]);
    if (!(std::fabs(detail::value_of(len) - 1) <= unit_norm_tolerance<T>()))
      throw invalid_input("DavenportAxes", std::string(what) + " is not a unit vector (‖n‖ = " + detail::fmt(len) +
                                               ", |‖n‖ − 1| exceeds the tolerance " +
                                               detail::fmt(unit_norm_tolerance<T>()) + "); normalize it first");
    Vector3 u = n;
    detail::normalize3(u[0], u[1], u[2]);
    return u;
  }
  void require_perpendicular(int a, int b) const {
    const T d = n_[a].dot(n_[b]);
    if (std::fabs(detail::value_of(d)) <= davenport_orthogonality_tolerance<T>()) return;
    // The angle itself, atan2(|n_a × n_b|, n_a·n_b) in [0°, 180°] (accurate also near 0° and
    // 180°, where acos of the dot product is not).
    using std::atan2;
    const T angle = atan2(n_[a].cross(n_[b]).norm(), d) * T(57.29577951308232);
    throw invalid_input("DavenportAxes",
                        "axis " + std::to_string(a + 1) + " and axis " + std::to_string(b + 1) +
                            " are not perpendicular: n" + std::to_string(a + 1) + "·n" + std::to_string(b + 1) + " = " +
                            detail::fmt(d) + " (the angle between them is " + detail::fmt(angle) +
                            "°, not 90°), beyond the tolerance " +
                            detail::fmt(davenport_orthogonality_tolerance<T>()) +
                            ". Davenport angles need the middle axis perpendicular to the other two; make it so "
                            "(e.g. n2 − (n2·n1) n1, normalized) or choose other axes");
  }

  Vector3 n_[3];
  bool intrinsic_;
};

/// The three axes that 1 to 3 Davenport axes stand for, as scipy's from_davenport takes them
/// (`count` rows of `axes`), the angles of the added rotations being 0: (n₁) is (n₁, m, n₁), m the
/// unit vector along n₁ × e_k with e_k the coordinate axis of n₁'s smallest |component| (the
/// first such), so m ⟂ n₁; (n₁, n₂) is (n₁, n₂, n₁); three axes are returned as given. A rotation
/// of angle 0 is the identity about any axis, so only validity matters: these keep the sequence
/// acceptable to DavenportAxes whenever the given axes are. Nothing else is checked here:
/// DavenportAxes checks the result (a non-unit or non-finite n₁ is refused there as "the first
/// axis", with its message).
/// @throws invalid_input if `count` is not 1, 2 or 3.
template <typename T>
std::array<Eigen::Matrix<T, 3, 1>, 3> davenport_padded_axes(const Eigen::Matrix<T, 3, 1>* axes, std::size_t count) {
  using Vector3 = Eigen::Matrix<T, 3, 1>;
  if (count < 1 || count > 3)
    throw invalid_input("davenport_padded_axes", "Davenport angles take 1 to 3 axes, got " + std::to_string(count));
  if (count == 3) return {axes[0], axes[1], axes[2]};
  const Vector3& n1 = axes[0];
  if (count == 2) return {n1, axes[1], n1};
  int k = 0;
  for (int j = 1; j < 3; ++j) {
    using std::fabs;
    if (fabs(detail::value_of(n1[j])) < fabs(detail::value_of(n1[k]))) k = j;
  }
  return {n1, n1.cross(Vector3::Unit(k)).normalized(), n1};
}

namespace detail {
/// True when every axis is exactly a (positive) coordinate axis; `index` receives 0, 1, 2 for x, y, z.
template <typename T>
bool davenport_coordinate_axes(const DavenportAxes<T>& axes, int index[3]) {
  for (int k = 0; k < 3; ++k) {
    index[k] = -1;
    for (int j = 0; j < 3; ++j)
      if (axes.axis(k) == Eigen::Matrix<T, 3, 1>::Unit(j)) index[k] = j;
    if (index[k] < 0) return false;
  }
  return true;
}
}  // namespace detail

/// The unit quaternion of Davenport angles (radians, in the order of the axes): intrinsic
/// q_{n₁}(α) ⊗ q_{n₂}(β) ⊗ q_{n₃}(γ), extrinsic q_{n₃}(γ) ⊗ q_{n₂}(β) ⊗ q_{n₁}(α).
/// @throws non_finite_input if an angle is NaN or Inf.
template <typename T>
UnitQuaternion<T> davenport_to_quaternion(const DavenportAxes<T>& axes, const Eigen::Matrix<T, 3, 1>& angles) {
  detail::require_finite_vector(angles, "davenport_to_quaternion", "the Davenport angles");
  const auto q = [&](int k) { return UnitQuaternion<T>::from_axis_angle(axes.axis(k), angles[k]); };
  return axes.is_intrinsic() ? q(0) * q(1) * q(2) : q(2) * q(1) * q(0);
}

/// The rotation matrix of Davenport angles (the same products as matrices).
/// @throws non_finite_input if an angle is NaN or Inf.
template <typename T>
RotationMatrix<T> davenport_to_rotation_matrix(const DavenportAxes<T>& axes, const Eigen::Matrix<T, 3, 1>& angles) {
  detail::require_finite_vector(angles, "davenport_to_rotation_matrix", "the Davenport angles");
  const auto R = [&](int k) { return RotationMatrix<T>::from_axis_angle(axes.axis(k), angles[k]); };
  return axes.is_intrinsic() ? R(0) * R(1) * R(2) : R(2) * R(1) * R(0);
}

/// Davenport angles of a unit quaternion (radians, in the order of the axes; ranges, lock and
/// alternate as in the file comment), through rotkit's Euler extraction in the frame of the
/// axes. The result type is Euler's: angles, gimbal_lock, alternate.
template <typename T>
EulerSolution<T> davenport_from_quaternion(const UnitQuaternion<T>& q_AB, const DavenportAxes<T>& axes,
                                           GimbalLockPolicy policy = GimbalLockPolicy::zero_first) {
  using Vector3 = Eigen::Matrix<T, 3, 1>;
  using Matrix3 = Eigen::Matrix<T, 3, 3>;
  // Coordinate axes are an Euler sequence: its extraction directly (no change of frame rounds).
  int coordinate[3];
  if (detail::davenport_coordinate_axes(axes, coordinate)) {
    char seq[4] = {0, 0, 0, 0};
    for (int k = 0; k < 3; ++k) seq[k] = static_cast<char>((axes.is_intrinsic() ? 'X' : 'x') + coordinate[k]);
    return euler_from_quaternion(q_AB, EulerSequence(std::string_view(seq, 3)), policy);
  }
  const bool in = axes.is_intrinsic();
  const Vector3& m1 = axes.axis(in ? 0 : 2);
  Vector3 m2 = axes.axis(1);
  m2 -= m2.dot(m1) * m1;  // exactly perpendicular (a change within the orthogonality tolerance)
  detail::normalize3(m2[0], m2[1], m2[2]);
  Matrix3 C;
  C.col(0) = m1;
  C.col(1) = m2;
  C.col(2) = m1.cross(m2);
  const UnitQuaternion<T> q_C = UnitQuaternion<T>::from_rotation_matrix(RotationMatrix<T>::nearest(C));
  const T lambda = axes.lambda();
  const UnitQuaternion<T> q_X = q_C.inverse() * q_AB * UnitQuaternion<T>::from_axis_angle(m2, -lambda) * q_C;
  // The user's first angle is the intrinsic third one for extrinsic axes.
  const bool zero_alpha = (policy == GimbalLockPolicy::zero_first) == in;
  // euler_from_quaternion's kernel (the same call as detail::extract), with the lock band of
  // davenport_lock_tolerance instead of 1 eps: the change of frame has rounded q_X.
  const detail::IntrinsicAxes xyx = detail::intrinsic_axes(detail::euler_axes(sequences::XYX));
  const detail::real_t<T> tol = davenport_lock_tolerance<T>();
  const EulerSolution<T> e = detail::to_solution<T>(detail::compute<T>(
      [&](const auto& x) { return detail::euler_from_quat(x, xyx, zero_alpha, tol); },
      detail::unit_quat_in(q_X.coeffs_wxyz())));
  EulerSolution<T> s;
  s.gimbal_lock = e.gimbal_lock;
  // β = λ + β' (plus) or λ − β' (minus, the other solution), by the range rule of the file comment.
  const auto lam = detail::value_of(lambda);
  const auto quarter = detail::pi_hi<detail::real_t<T>>() / 4;
  const bool minus = lam > quarter || lam <= -3 * quarter;
  Vector3 canon, alt;
  if (e.gimbal_lock) {
    canon = e.angles;
    alt = e.alternate;
    const T beta = wrap_to_pi(minus ? T(lambda - e.angles[1]) : T(lambda + e.angles[1]));
    canon[1] = beta;
    alt[1] = beta;
  } else {
    canon = minus ? e.alternate : e.angles;
    alt = minus ? e.angles : e.alternate;
    canon[1] = wrap_to_pi(T(lambda + canon[1]));
    alt[1] = wrap_to_pi(T(lambda + alt[1]));
  }
  s.angles = in ? canon : Vector3(canon[2], canon[1], canon[0]);
  s.alternate = in ? alt : Vector3(alt[2], alt[1], alt[0]);
  return s;
}

/// Davenport angles of a rotation matrix (through its quaternion). As davenport_from_quaternion.
template <typename T>
EulerSolution<T> davenport_from_rotation_matrix(const RotationMatrix<T>& R_AB, const DavenportAxes<T>& axes,
                                                GimbalLockPolicy policy = GimbalLockPolicy::zero_first) {
  return davenport_from_quaternion(UnitQuaternion<T>::from_rotation_matrix(R_AB), axes, policy);
}

}  // namespace rotkit
