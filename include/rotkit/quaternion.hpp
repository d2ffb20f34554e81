// rotkit — Hamilton quaternions: the general algebra (Quaternion) and unit quaternions as
// rotations (UnitQuaternion).
//
// Conventions: docs/CONVENTIONS.md §4. Hamilton's algebra i² = j² = k² = ijk = −1,
// q = w + x i + y j + z k; a unit quaternion q_AB rotates v_A = q_AB v_B q_AB*, with the same
// matrix as RotationMatrix R_AB, and R(q1 ⊗ q2) = R(q1) R(q2). JPL quaternions are not used.
// Storage order is always named: there is no positional four-scalar constructor, only
// from_wxyz (scalar first) and from_xyzw (scalar last).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross(), used by UnitQuaternion::rotate
#include <cmath>
#include <string>

#include "detail/checks.hpp"
#include "detail/kernels/kernels.hpp"
#include "detail/numeric.hpp"
#include "errors.hpp"
#include "rotation_matrix.hpp"
#include "tolerances.hpp"

namespace rotkit {

/// A general quaternion w + x i + y j + z k (any norm, including zero). Default: zero.
/// All the algebra of CONVENTIONS §4; for rotations use UnitQuaternion.
template <typename T>
class Quaternion {
 public:
  using Scalar = T;
  using Vector3 = Eigen::Matrix<T, 3, 1>;
  using Vector4 = Eigen::Matrix<T, 4, 1>;

  /// The zero quaternion.
  Quaternion() : q_(Vector4::Zero()) {}

  /// From coefficients in scalar-first order.
  static Quaternion from_wxyz(const T& w, const T& x, const T& y, const T& z) {
    return Quaternion(Vector4(w, x, y, z));
  }
  /// From coefficients in scalar-last order (ROS, scipy, Eigen's storage).
  static Quaternion from_xyzw(const T& x, const T& y, const T& z, const T& w) {
    return Quaternion(Vector4(w, x, y, z));
  }
  /// From a scalar part and a vector part: w + v.
  static Quaternion from_scalar_vector(const T& w, const Vector3& v) {
    return Quaternion(Vector4(w, v[0], v[1], v[2]));
  }
  /// The pure quaternion (0, v).
  static Quaternion pure(const Vector3& v) { return from_scalar_vector(T(0), v); }
  /// The real quaternion (w, 0, 0, 0).
  static Quaternion real(const T& w) { return Quaternion(Vector4(w, T(0), T(0), T(0))); }

  /// The scalar part w and the vector components x, y, z.
  T w() const { return q_[0]; }
  T x() const { return q_[1]; }
  T y() const { return q_[2]; }
  T z() const { return q_[3]; }
  /// The vector part (x, y, z).
  Vector3 vec() const { return q_.template tail<3>(); }
  /// Coefficients in scalar-first order (w, x, y, z).
  Vector4 coeffs_wxyz() const { return q_; }
  /// Coefficients in scalar-last order (x, y, z, w).
  Vector4 coeffs_xyzw() const { return Vector4(q_[1], q_[2], q_[3], q_[0]); }

  /// Sum, difference, negation, and scaling by a real number: coefficient-wise.
  Quaternion operator+(const Quaternion& o) const { return Quaternion(q_ + o.q_); }
  Quaternion operator-(const Quaternion& o) const { return Quaternion(q_ - o.q_); }
  Quaternion operator-() const { return Quaternion(-q_); }
  Quaternion operator*(const T& s) const { return Quaternion(q_ * s); }
  friend Quaternion operator*(const T& s, const Quaternion& q) { return q * s; }
  Quaternion operator/(const T& s) const { return Quaternion(q_ / s); }
  /// Hamilton product (non-commutative): (a ⊗ b).
  Quaternion operator*(const Quaternion& o) const {
    return Quaternion(detail::compute_plain<T>([](const auto& a, const auto& b) { return detail::quat_mul(a, b); }, q_, o.q_));
  }
  bool operator==(const Quaternion& o) const { return q_ == o.q_; }
  bool operator!=(const Quaternion& o) const { return !(*this == o); }

  /// q* = w − x i − y j − z k.
  Quaternion conjugate() const { return Quaternion(Vector4(q_[0], -q_[1], -q_[2], -q_[3])); }
  /// ‖q‖² = w² + x² + y² + z².
  T squared_norm() const { return q_.squaredNorm(); }
  /// ‖q‖, without overflow or underflow.
  T norm() const { return detail::compute_plain<T>([](const auto& q) { return detail::norm4(q); }, q_); }
  /// Euclidean inner product of the coefficients (cosine of half the angle between two
  /// unit quaternions, up to sign).
  T dot(const Quaternion& o) const { return q_.dot(o.q_); }

  /// q⁻¹ = q* / ‖q‖². @throws invalid_quaternion for zero or non-finite q.
  Quaternion inverse() const {
    require_nonzero_finite("Quaternion::inverse");
    const T n = norm();
    return Quaternion((conjugate().q_ / n) / n);  // two divisions: no overflow of ‖q‖²
  }

  /// exp(q) = e^w (cos‖v‖ + sin‖v‖ v/‖v‖). @throws invalid_quaternion for non-finite q.
  Quaternion exp() const {
    require_finite("Quaternion::exp");
    return Quaternion(detail::compute_plain<T>([](const auto& q) { return detail::quat_exp(q); }, q_));
  }

  /// Principal logarithm log(q) = ln‖q‖ + atan2(‖v‖, w) v/‖v‖, with vector part of length
  /// in [0, π]. For a negative real q (v = 0, w < 0) the axis is ambiguous; x is used.
  /// @throws invalid_quaternion for zero or non-finite q.
  Quaternion log() const {
    require_nonzero_finite("Quaternion::log");
    return Quaternion(detail::compute_plain<T>([](const auto& q) { return detail::quat_log(q); }, q_));
  }

  /// q^t = exp(t log q) (principal branch). @throws invalid_quaternion for zero or
  /// non-finite q; non_finite_input for non-finite t.
  Quaternion pow(const T& t) const {
    detail::require_finite(t, "Quaternion::pow", "the exponent");
    require_nonzero_finite("Quaternion::pow");  // what log() would refuse, named for pow
    const Quaternion lt = log() * t;
    lt.require_finite("Quaternion::pow");  // what exp() would refuse (t log q overflows), named for pow
    return lt.exp();
  }

  /// Is every coefficient finite?
  bool is_finite() const {
    for (int i = 0; i < 4; ++i)
      if (!detail::is_finite(q_[i])) return false;
    return true;
  }

  /// Coefficients as text "(w, x, y, z)" in shortest round-trip form (for messages).
  std::string to_string() const {
    return "(w, x, y, z) = (" + detail::fmt(q_[0]) + ", " + detail::fmt(q_[1]) + ", " +
           detail::fmt(q_[2]) + ", " + detail::fmt(q_[3]) + ")";
  }

 private:
  explicit Quaternion(const Vector4& q) : q_(q) {}

  void require_finite(const char* who) const {
    if (!is_finite())
      throw invalid_quaternion(who, "the quaternion " + to_string() + " has a NaN or Inf component");
  }
  void require_nonzero_finite(const char* who) const {
    require_finite(who);
    if (detail::value_of(norm()) == 0)
      throw invalid_quaternion(who, "the quaternion is zero");
  }

  Vector4 q_;  // (w, x, y, z)
};

/// How far a quaternion is from unit norm (see UnitQuaternion::measure).
template <typename T>
struct QuaternionDefect {
  bool finite = true;  ///< all four components finite
  /// ‖q‖, computed without overflow or underflow in the intermediate squares (+Inf only where
  /// the norm itself exceeds the largest T; 0 only for the zero quaternion); NaN or Inf when
  /// not finite.
  T norm{1};
  /// |‖q‖ − 1| (of the value part, for jets).
  detail::real_t<T> defect{0};
  /// The zero quaternion (finite, ‖q‖ = 0): no direction, refused even by normalized().
  bool is_zero() const { return finite && detail::value_of(norm) == 0; }
  /// True when UnitQuaternion::normalized accepts q: finite and not zero.
  bool is_normalizable() const { return finite && detail::value_of(norm) != 0; }
  /// True when the checked factories (from_quaternion, from_wxyz, from_xyzw) accept q at
  /// tolerance `tol`: finite, not zero, |‖q‖ − 1| <= tol.
  bool is_unit(detail::real_t<T> tol) const { return is_normalizable() && defect <= tol; }
};

/// A unit quaternion q_AB: the rotation R_AB (CONVENTIONS §4), with
/// |‖q‖ − 1| <= unit_norm_tolerance<T>() as its invariant. q and −q are the same rotation;
/// functions that return a quaternion for a rotation (from_rotation_matrix, ...) return the
/// canonical one (w >= 0, and where w = 0 the first non-zero of x, y, z positive).
/// Default construction gives the identity.
template <typename T>
class UnitQuaternion {
 public:
  using Scalar = T;
  using Vector3 = Eigen::Matrix<T, 3, 1>;
  using Vector4 = Eigen::Matrix<T, 4, 1>;

  /// The identity rotation (1, 0, 0, 0).
  UnitQuaternion() : q_(Quaternion<T>::real(T(1))) {}

  /// Checked construction, scalar first.
  /// @throws invalid_quaternion if a coefficient is NaN/Inf, q is zero, or
  ///   |‖q‖ − 1| > unit_norm_tolerance (the message gives ‖q‖ and names
  ///   from_wxyz_normalized as the explicit repair).
  static UnitQuaternion from_wxyz(const T& w, const T& x, const T& y, const T& z) {
    return checked(Quaternion<T>::from_wxyz(w, x, y, z), "UnitQuaternion::from_wxyz");
  }
  /// Checked construction, scalar last (x, y, z, w). @throws as from_wxyz.
  static UnitQuaternion from_xyzw(const T& x, const T& y, const T& z, const T& w) {
    return checked(Quaternion<T>::from_wxyz(w, x, y, z), "UnitQuaternion::from_xyzw");
  }
  /// Checked construction from a general quaternion. @throws as from_wxyz.
  static UnitQuaternion from_quaternion(const Quaternion<T>& q) { return checked(q, "UnitQuaternion::from_quaternion"); }

  /// Measures how far q is from unit norm (finiteness, ‖q‖, |‖q‖ − 1|) without throwing. The
  /// checked factories decide by this measurement (is_unit(unit_norm_tolerance<T>())), and
  /// normalized() accepts exactly what is_normalizable() says, so a caller that must not throw
  /// (the conversion engine, the batch engine) asks it first.
  static QuaternionDefect<T> measure(const Quaternion<T>& q) {
    QuaternionDefect<T> d;
    d.finite = q.is_finite();
    d.norm = q.norm();
    d.defect = std::fabs(detail::value_of(d.norm) - 1);
    return d;
  }

  /// Explicit repair: q/‖q‖ for any non-zero finite q (tiny and huge norms included).
  /// @throws invalid_quaternion if q is zero or has a NaN/Inf component.
  static UnitQuaternion normalized(const Quaternion<T>& q) { return normalized(q, "UnitQuaternion::normalized"); }

 private:
  template <typename>
  friend class UnitQuaternion;  // cast<S>() normalizes through UnitQuaternion<S>::normalized(q, who)

  /// normalized(q), with `who` (the public function the caller called) named in the messages.
  static UnitQuaternion normalized(const Quaternion<T>& q, const char* who) {
    if (!q.is_finite())
      throw invalid_quaternion(who, "the quaternion " + q.to_string() +
                                        " has a NaN or Inf component; it cannot be normalized");
    if (detail::value_of(q.norm()) == 0)
      throw invalid_quaternion(who, "the quaternion is zero; it "
                                    "has no direction and represents no rotation");
    const Vector4 n = detail::compute_plain<T>([](const auto& c) { return detail::quat_normalized(c); }, q.coeffs_wxyz());
    return UnitQuaternion(Quaternion<T>::from_wxyz(n[0], n[1], n[2], n[3]));
  }

 public:
  /// normalized(), scalar first. @throws as normalized.
  static UnitQuaternion from_wxyz_normalized(const T& w, const T& x, const T& y, const T& z) {
    return normalized(Quaternion<T>::from_wxyz(w, x, y, z), "UnitQuaternion::from_wxyz_normalized");
  }
  /// normalized(), scalar last. @throws as normalized.
  static UnitQuaternion from_xyzw_normalized(const T& x, const T& y, const T& z, const T& w) {
    return normalized(Quaternion<T>::from_wxyz(w, x, y, z), "UnitQuaternion::from_xyzw_normalized");
  }

  /// (Advanced) Wraps q without any check; the caller promises ‖q‖ = 1.
  static UnitQuaternion make_unchecked(const Quaternion<T>& q) { return UnitQuaternion(q); }

  /// The canonical unit quaternion of a rotation matrix (Shepperd's four-branch method:
  /// accurate for every angle, including exactly π).
  static UnitQuaternion from_rotation_matrix(const RotationMatrix<T>& R_AB) {
    return from_coeffs(detail::compute<T>([](const auto& R) { return detail::matrix_to_quat(R); }, R_AB.matrix()));
  }

  /// Rotation by `angle` (radians, any finite value, reduced exactly) about the unit vector
  /// `axis`: (cos(θ/2), sin(θ/2) n/‖n‖) — an axis accepted within tolerance is divided by its norm.
  /// @throws non_finite_input for NaN/Inf; invalid_input for a non-unit axis.
  static UnitQuaternion from_axis_angle(const Vector3& axis, const T& angle) {
    const Vector3 n = detail::require_axis_angle<T>(axis, angle, "UnitQuaternion::from_axis_angle");
    return from_coeffs(
        detail::compute<T>([](const auto& a, const auto& t) { return detail::axis_angle_to_quat(a, t); }, n, angle));
  }

  /// exp map: rotation by |r| radians about r/|r|. Tiny vectors (down to subnormals) keep
  /// full relative precision. @throws non_finite_input for NaN/Inf components, or finite
  ///   ones whose length |r| overflows.
  static UnitQuaternion from_rotation_vector(const Vector3& r) {
    detail::require_rotation_vector(r, "UnitQuaternion::from_rotation_vector", "the rotation vector");
    return from_coeffs(rotvec_quat(r));
  }

  /// What every from_rotation_vector (UnitQuaternion, RotationMatrix, AxisAngle) checks of r,
  /// measured without throwing: they accept r exactly when the result is_valid() (finite
  /// components, a length that does not overflow, and not beyond rotation_vector_length_limit
  /// off the coordinate axes), so a caller that must not throw (the conversion engine, the
  /// batch engine) asks it first.
  static RotationVectorDefect<T> measure_rotation_vector(const Vector3& r) { return detail::measure_rotation_vector(r); }

  /// Rotation about x, y or z by `theta` radians. @throws non_finite_input for NaN/Inf.
  static UnitQuaternion Rx(const T& theta) { return about_axis(0, theta, "UnitQuaternion::Rx"); }
  static UnitQuaternion Ry(const T& theta) { return about_axis(1, theta, "UnitQuaternion::Ry"); }
  static UnitQuaternion Rz(const T& theta) { return about_axis(2, theta, "UnitQuaternion::Rz"); }

  /// The coefficients: scalar part w, vector part x, y, z (vec()), or all four in a named order.
  T w() const { return q_.w(); }
  T x() const { return q_.x(); }
  T y() const { return q_.y(); }
  T z() const { return q_.z(); }
  Vector3 vec() const { return q_.vec(); }
  Vector4 coeffs_wxyz() const { return q_.coeffs_wxyz(); }
  Vector4 coeffs_xyzw() const { return q_.coeffs_xyzw(); }
  /// The underlying general quaternion.
  const Quaternion<T>& quaternion() const { return q_; }

  /// R_AB as a matrix (orthonormal to ~1 ulp per entry).
  RotationMatrix<T> to_rotation_matrix() const {
    return RotationMatrix<T>::make_unchecked(
        detail::compute<T>([](const auto& q) { return detail::quat_to_matrix(q); }, q_.coeffs_wxyz()));
  }
  /// log map: rotation vector with length in [0, π] (sign at exactly π per the canonical form).
  Vector3 to_rotation_vector() const {
    return detail::compute<T>([](const auto& q) { return detail::quat_to_rotvec(q); }, q_.coeffs_wxyz());
  }

  /// q_BA = q_AB* (the inverse of a unit quaternion is its conjugate).
  UnitQuaternion inverse() const { return UnitQuaternion(q_.conjugate()); }
  UnitQuaternion conjugate() const { return inverse(); }

  /// Composition q_AC = q_AB ⊗ q_BC. The product is renormalized when rounding has moved
  /// its norm more than 8 eps from 1, so long chains keep the invariant.
  UnitQuaternion operator*(const UnitQuaternion& q_BC) const {
    return from_coeffs(detail::compute_plain<T>([](const auto& a, const auto& b) { return detail::unit_quat_mul(a, b); },
                                                q_.coeffs_wxyz(), q_BC.q_.coeffs_wxyz()));
  }
  UnitQuaternion& operator*=(const UnitQuaternion& q_BC) { return *this = *this * q_BC; }

  /// Rotates a vector: v_A = q_AB v_B q_AB* = v + 2w (u × v) + 2 u × (u × v), u = vec().
  Vector3 operator*(const Vector3& v_B) const { return rotate(v_B); }
  Vector3 rotate(const Vector3& v_B) const {
    return detail::compute_plain<T>([](const auto& q, const auto& v) { return detail::quat_rotate(q, v); },
                                    q_.coeffs_wxyz(), v_B);
  }

  /// The representative with w >= 0 (and, where w = 0, first non-zero of x, y, z > 0).
  UnitQuaternion canonical() const {
    return from_coeffs(detail::compute_plain<T>([](const auto& q) { return detail::quat_canonical(q); }, q_.coeffs_wxyz()));
  }

  /// Rotation angle in [0, π] radians: 2 atan2(‖v‖, |w|), the length of to_rotation_vector().
  T angle() const {
    return detail::compute<T>([](const auto& q) { return detail::quat_to_angle(q); }, q_.coeffs_wxyz());
  }
  /// Angular distance to `other` in [0, π] radians (q and −q are at distance 0).
  T angle_to(const UnitQuaternion& other) const { return (inverse() * other).angle(); }
  /// True when the angular distance to `other` is <= tol radians (default
  /// approx_tolerance<T>() = 1000 eps).
  bool is_approx(const UnitQuaternion& other, detail::real_t<T> tol = approx_tolerance<T>()) const {
    return detail::value_of(angle_to(other)) <= tol;
  }

  /// The rotation by t times this rotation's angle about the same axis (shortest path:
  /// computed from the canonical quaternion). @throws non_finite_input for non-finite t, or
  ///   when t times the angle overflows (|t| > ~5e307).
  UnitQuaternion pow(const T& t) const {
    detail::require_finite(t, "UnitQuaternion::pow", "the exponent");
    const Vector3 r = to_rotation_vector() * t;
    detail::require_rotation_vector(r, "UnitQuaternion::pow", "the exponent t times the rotation vector");
    return from_coeffs(rotvec_quat(r));
  }

  /// Spherical linear interpolation along the shorter arc: q0 ⊗ (q0* ⊗ q1)^t, with q1
  /// replaced by −q1 when q0 · q1 < 0. t = 0 gives q0, t = 1 gives q1 (as a rotation); t
  /// outside [0, 1] extrapolates. Computed through log/exp, so it is exact for tiny angles
  /// (no 0/0) and for nearly antipodal inputs (q1 ≈ −q0 is the same rotation as q0).
  /// @throws non_finite_input for non-finite t, or when t times the angle between q0 and
  ///   q1 overflows (|t| > ~5e307).
  static UnitQuaternion slerp(const UnitQuaternion& q0, const UnitQuaternion& q1, const T& t) {
    detail::require_finite(t, "UnitQuaternion::slerp", "t");
    const detail::SlerpResult<T> s = slerp_kernel(q0, q1, t);
    detail::require_rotation_vector(s.tangent, "UnitQuaternion::slerp", "t times the rotation vector from q0 to q1");
    return slerp_result(s);
  }

  /// slerp(q0, q1, t) without throwing: true where slerp returns (then `q` is its result,
  /// bit for bit), false where it throws (t NaN or Inf, or t times the angle between q0 and q1
  /// refused by measure_rotation_vector; `q` is then left as it was).
  static bool try_slerp(const UnitQuaternion& q0, const UnitQuaternion& q1, const T& t, UnitQuaternion& q) {
    if (!detail::is_finite(t)) return false;
    const detail::SlerpResult<T> s = slerp_kernel(q0, q1, t);
    if (!detail::measure_rotation_vector(s.tangent).is_valid()) return false;
    q = slerp_result(s);
    return true;
  }

 private:
  /// slerp's kernel along the shorter arc (the tangent is t times the rotation vector from q0 to q1).
  static detail::SlerpResult<T> slerp_kernel(const UnitQuaternion& q0, const UnitQuaternion& q1, const T& t) {
    const Vector4 a = q0.q_.coeffs_wxyz(), b = q1.q_.coeffs_wxyz();
    const bool flip = detail::slerp_flips<T>(a, b);
    return detail::compute<T>(
        [flip](const auto& qa, const auto& qb, const auto& tw) { return detail::slerp(qa, qb, tw, flip); }, a, b, t);
  }

  /// slerp's result from its kernel's (accepted tangent).
  static UnitQuaternion slerp_result(const detail::SlerpResult<T>& s) {
    // Safety net: built with clang, the kernel missed the unit norm by 3.8e-11 for nearly equal
    // inputs and t = 1.6e11 (fuzz_slerp; g++ builds are unit). Not yet root-caused: renormalize
    // whatever is not unit to rounding, so the invariant holds.
    const T n2 = s.q.squaredNorm();
    if (!(std::fabs(detail::value_of(n2) - 1) <= 8 * detail::eps<T>()))
      return from_coeffs(detail::compute_plain<T>([](const auto& c) { return detail::quat_normalized(c); }, s.q));
    return from_coeffs(s.q);
  }

 public:
  /// Casts to another scalar; casting to a more precise scalar renormalizes.
  /// @throws invalid_quaternion (naming UnitQuaternion::cast) only for a quaternion that
  ///   bypassed the checks through make_unchecked and is zero or not finite.
  template <typename S>
  UnitQuaternion<S> cast() const {
    const Vector4 c = q_.coeffs_wxyz();
    const Eigen::Matrix<S, 4, 1> s = c.template cast<S>();
    if constexpr (detail::eps<S>() < detail::eps<T>()) {
      return UnitQuaternion<S>::normalized(Quaternion<S>::from_wxyz(s[0], s[1], s[2], s[3]), "UnitQuaternion::cast");
    } else {
      return UnitQuaternion<S>::make_unchecked(Quaternion<S>::from_wxyz(s[0], s[1], s[2], s[3]));
    }
  }

 private:
  explicit UnitQuaternion(const Quaternion<T>& q) : q_(q) {}
  static UnitQuaternion from_coeffs(const Vector4& c) {
    return UnitQuaternion(Quaternion<T>::from_wxyz(c[0], c[1], c[2], c[3]));
  }

  static UnitQuaternion checked(const Quaternion<T>& q, const char* who) {
    // The common case inline and cheap: ‖q‖² summed plainly, whose rounding (< 4 eps) the
    // window leaves room for, is well inside [(1 − tol)², (1 + tol)²]. NaN, Inf, overflow and
    // every quaternion near the boundary fail it and are decided by the exact norm below.
    using R = detail::real_t<T>;
    const R w = detail::value_of(q.w()), x = detail::value_of(q.x()), y = detail::value_of(q.y()),
            z = detail::value_of(q.z());
    const R n2 = (w * w + x * x) + (y * y + z * z);
    constexpr R window = 2 * unit_norm_tolerance<T>() - 6 * detail::eps<T>();
    if (n2 >= 1 - window && n2 <= 1 + window) return UnitQuaternion(q);
    return checked_exactly(q, who);
  }

  /// checked's exact decision, with the messages (out of line: only unusual input gets here).
  [[gnu::noinline]] static UnitQuaternion checked_exactly(const Quaternion<T>& q, const char* who) {
    const QuaternionDefect<T> d = measure(q);
    if (!d.finite)
      throw invalid_quaternion(who, "the quaternion " + q.to_string() +
                               " has a NaN or Inf component; it is not a rotation");
    if (d.is_zero())
      throw invalid_quaternion(who, "the quaternion is zero; it represents no rotation "
                                    "(the identity is (w, x, y, z) = (1, 0, 0, 0))");
    const T& n = d.norm;
    const auto defect = d.defect;
    if (!d.is_unit(unit_norm_tolerance<T>()))
      throw invalid_quaternion(who, "the quaternion " + q.to_string() + " is not of unit norm: ‖q‖ = " +
                               detail::fmt(n) + ", |‖q‖ − 1| = " + detail::shortest(defect) +
                               " exceeds the tolerance " + detail::fmt(unit_norm_tolerance<T>()) +
                               ". Use UnitQuaternion::normalized() (or from_wxyz_normalized / from_xyzw_normalized) "
                               "to normalize it explicitly");
    return UnitQuaternion(q);
  }

  static UnitQuaternion about_axis(int axis, const T& theta, const char* who) {
    detail::require_finite(theta, who, "the angle");
    return from_coeffs(detail::compute_plain<T>([axis](const auto& t) { return detail::axis_quat(axis, t); }, theta));
  }

  static Vector4 rotvec_quat(const Vector3& r) {
    return detail::compute<T>([](const auto& v) { return detail::rotvec_to_quat(v); }, r);
  }

  Quaternion<T> q_;
};

using Quaternionf = Quaternion<float>;
using Quaterniond = Quaternion<double>;
using Quaternionld = Quaternion<long double>;
using UnitQuaternionf = UnitQuaternion<float>;
using UnitQuaterniond = UnitQuaternion<double>;
using UnitQuaternionld = UnitQuaternion<long double>;

}  // namespace rotkit
