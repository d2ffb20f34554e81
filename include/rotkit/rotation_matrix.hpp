// rotkit — validated 3-D rotation matrices.
//
// Conventions: docs/CONVENTIONS.md §1 (frames, R_AB, axis rotations) and §6 (bad input).
//
// R_AB (ᴬ_B R) describes frame B seen from frame A: its columns are B's unit vectors
// expressed in A, and it maps coordinates  p_A = R_AB * p_B.  Composition chains frames,
// R_AC = R_AB * R_BC, and R_BA = R_AB.inverse() = R_ABᵀ.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <string>

#include "detail/checks.hpp"
#include "detail/kernels/kernels.hpp"
#include "detail/numeric.hpp"
#include "errors.hpp"
#include "tolerances.hpp"

namespace rotkit {

/// How far a 3x3 matrix is from being a rotation (see RotationMatrix::measure).
template <typename T>
struct RotationDefect {
  bool finite = true;         ///< all nine entries finite
  /// max over entries of |MᵀM − I|; +Inf when MᵀM overflows (entries beyond ~1e154), never NaN.
  T orthonormality{0};
  /// det M, computed on M scaled by a power of two and scaled back, so its sign is always
  /// right: ±Inf when |det M| overflows and ±0 or subnormal when it underflows, never NaN
  /// for finite M. Use determinant_sign for decisions.
  T determinant{1};
  /// The sign of det M (−1, 0 or +1), reliable also where `determinant` overflows or underflows.
  int determinant_sign = 1;
  /// True when the matrix passes the checked constructor at tolerance `tol`:
  /// finite, orthonormality <= tol and det > 0.
  bool is_rotation(detail::real_t<T> tol) const {
    return finite && detail::value_of(orthonormality) <= tol && determinant_sign > 0;
  }
};

/// Why RotationMatrix::nearest refuses a matrix (RotationMatrix::try_nearest), or none.
enum class NearestRefusal {
  none,            ///< accepted: the nearest rotation exists and is unique
  non_finite,      ///< a NaN or Inf entry
  zero,            ///< the zero matrix
  rank_deficient,  ///< smallest singular value <= rank_tolerance() × largest
  reflection,      ///< det < 0: the nearest orthogonal matrix is a reflection
};

/// What RotationMatrix::try_nearest decided for a matrix M, with what its message reports.
template <typename T>
struct NearestDefect {
  NearestRefusal refusal = NearestRefusal::none;
  /// The singular values of M·2^-scale_exponent (largest first), scaled so that M's largest
  /// entry lies in [0.5, 1) (rank_deficient, reflection; zero otherwise).
  Eigen::Matrix<T, 3, 1> singular_values = Eigen::Matrix<T, 3, 1>::Zero();
  int scale_exponent = 0;
  /// True when nearest accepts M.
  bool ok() const { return refusal == NearestRefusal::none; }
  /// The message nearest throws for the refusal (without the function name; "" when ok()):
  /// what was wrong (the singular values, or det, of M itself) and what to check.
  std::string message() const {
    using detail::fmt;
    const Eigen::Matrix<T, 3, 1>& sv = singular_values;
    const int e = scale_exponent;
    switch (refusal) {
      case NearestRefusal::none: return std::string();
      case NearestRefusal::non_finite: return "the matrix has a NaN or Inf entry; no rotation can be recovered from it";
      case NearestRefusal::zero: return "the matrix is zero; it has no nearest rotation";
      case NearestRefusal::rank_deficient:
        return "the matrix is rank-deficient (singular values " + fmt(detail::times_pow2(sv[0], e)) + ", " +
               fmt(detail::times_pow2(sv[1], e)) + ", " + fmt(detail::times_pow2(sv[2], e)) +
               "; smallest/largest = " + fmt(sv[2] / sv[0]) + " <= " + fmt(rank_tolerance<T>()) +
               "), so its nearest rotation is not unique";
      case NearestRefusal::reflection:
        return "det = " + fmt(detail::times_pow2(T(-(sv[0] * sv[1] * sv[2])), 3 * e)) +
               " < 0: the matrix is (close to) a reflection, and its nearest orthogonal matrix is not a rotation. "
               "Check the handedness of the input (e.g. a flipped axis)";
    }
    return std::string();
  }
};

/// A 3x3 rotation matrix R_AB: orthonormal (max|RᵀR − I| <= orthonormality_tolerance<T>())
/// with det = +1.
///
/// The invariant is established by every constructor except `make_unchecked`, which is for
/// trusted hot loops. Default construction gives the identity. Scalars: float, double,
/// long double, and autodiff jets (validation then looks at the value part only).
template <typename T>
class RotationMatrix {
 public:
  using Scalar = T;
  using Matrix3 = Eigen::Matrix<T, 3, 3>;
  using Vector3 = Eigen::Matrix<T, 3, 1>;

  /// The identity rotation.
  RotationMatrix() : R_(Matrix3::Identity()) {}

  /// Checked construction from a matrix.
  /// @throws not_a_rotation if an entry is NaN/Inf, max|MᵀM − I| > orthonormality_tolerance,
  ///   or det M <= 0; the message gives the measured defect, the determinant and the
  ///   tolerance, and names `nearest` (projection) as the remedy.
  explicit RotationMatrix(const Matrix3& M) : R_(M) { throw_unless_rotation(M, "RotationMatrix"); }

  /// (Advanced) Wraps M without any check. The caller promises M is a rotation; use only
  /// for matrices that rotkit produced or that were validated before.
  static RotationMatrix make_unchecked(const Matrix3& M) { return RotationMatrix(M, Unchecked{}); }

  /// Checked construction from the unit vectors of frame B expressed in frame A (the columns
  /// of R_AB): R_AB = [Bx_A  By_A  Bz_A].
  /// @throws not_a_rotation as the matrix constructor (e.g. a left-handed triad has det −1).
  static RotationMatrix from_columns(const Vector3& Bx_A, const Vector3& By_A, const Vector3& Bz_A) {
    Matrix3 M;
    M.col(0) = Bx_A;
    M.col(1) = By_A;
    M.col(2) = Bz_A;
    return checked(M, "RotationMatrix::from_columns");
  }

  /// Checked construction from the direction cosines between two frames whose unit vectors
  /// are all expressed in a common frame C: [R_AB]ᵢⱼ = Bⱼ · Aᵢ (CONVENTIONS §1).
  /// @throws not_a_rotation if the six vectors do not form two right-handed orthonormal triads.
  static RotationMatrix from_direction_cosines(const Vector3& Ax_C, const Vector3& Ay_C,
                                               const Vector3& Az_C, const Vector3& Bx_C,
                                               const Vector3& By_C, const Vector3& Bz_C) {
    const Vector3* A[3] = {&Ax_C, &Ay_C, &Az_C};
    const Vector3* B[3] = {&Bx_C, &By_C, &Bz_C};
    Matrix3 M;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) M(i, j) = B[j]->dot(*A[i]);
    return checked(M, "RotationMatrix::from_direction_cosines");
  }

  /// The rotation nearest to M in the Frobenius norm: the orthogonal polar factor U Vᵀ of
  /// M = U Σ Vᵀ (scale-invariant: nearest(2M) == nearest(M)). This is the explicit repair
  /// for matrices that are almost rotations (noise, rounding, float precision).
  /// @throws not_a_rotation for non-finite entries, for rank-deficient M (smallest singular
  ///   value <= rank_tolerance() × largest: no unique answer), and for det M < 0 (the nearest
  ///   orthogonal matrix is a reflection, not a rotation).
  static RotationMatrix nearest(const Matrix3& M) { return nearest(M, "RotationMatrix::nearest"); }

  /// nearest(M) without throwing: on ok(), `R` is nearest(M) (bit for bit); otherwise `R` is
  /// left as it was and the result says why nearest refuses M (message() is its message).
  static NearestDefect<T> try_nearest(const Matrix3& M, RotationMatrix& R) {
    NearestDefect<T> d;
    if (!detail::all_finite(M)) {
      d.refusal = NearestRefusal::non_finite;
      return d;
    }
    // The answer is scale-invariant, so first scale by a power of two (exact) to make the
    // largest entry lie in [0.5, 1): the determinant of entries near 1e103 and beyond would
    // overflow (to NaN, hiding a reflection), and subnormal entries would lose precision.
    detail::real_t<T> m = 0;
    const Matrix3 Ms = detail::scaled_to_unit_max<T>(M, d.scale_exponent, &m);
    if (!(m > 0)) {
      d.refusal = NearestRefusal::zero;
      return d;
    }
    using Real = detail::real_t<T>;
    const Real tol = rank_tolerance<T>();
    const detail::PolarResult<T> p =
        detail::compute<T>([tol](const auto& A) { return detail::polar_factor<Real>(A, tol); }, Ms);
    if (p.status == detail::PolarStatus::rank_deficient) d.refusal = NearestRefusal::rank_deficient;
    if (p.status == detail::PolarStatus::reflection) d.refusal = NearestRefusal::reflection;
    if (!d.ok()) {
      d.singular_values = p.singular_values;
      return d;
    }
    R = RotationMatrix(p.Q, Unchecked{});
    return d;
  }

  /// The rotation that a matrix meant to be one has drifted from: for M whose only defect is
  /// the rounding accumulated by step-by-step integration or long chains of products
  /// (orthonormality_tolerance < max|MᵀM − I| <= tol, det M > 0), its nearest rotation
  /// (the polar factor, as `nearest`); M within orthonormality_tolerance is returned as it is
  /// (exactly what the checked constructor returns). Unlike `nearest`, which repairs any
  /// matrix of positive determinant, this refuses what drift cannot produce.
  /// @param tol the largest defect taken for drift, >= 0 (default drift_tolerance<T>():
  ///   1e-6 for double; see tolerances.hpp for why).
  /// @param repair the name of the explicit repair as the caller's users spell it, quoted in
  ///   the messages (a front end passes its own function's name).
  /// @throws invalid_input if tol is NaN or negative.
  /// @throws not_a_rotation for a NaN or Inf entry, for det M < 0 (a reflection: drift never
  ///   flips handedness), for det M = 0, and for max|MᵀM − I| > tol (no drifted rotation; the
  ///   message gives the defect, the tolerance and `repair` for a matrix known to approximate
  ///   a rotation).
  static RotationMatrix from_drifted(const Matrix3& M, detail::real_t<T> tol = drift_tolerance<T>(),
                                     const char* repair = "RotationMatrix::nearest") {
    using detail::fmt;
    using detail::value_of;
    const char* who = "RotationMatrix::from_drifted";
    if (!(tol >= 0))
      throw invalid_input(who, "the drift tolerance must be a number >= 0, got " + fmt(tol));
    const RotationDefect<T> d = measure(M);
    if (d.is_rotation(orthonormality_tolerance<T>())) return RotationMatrix(M, Unchecked{});
    if (!d.finite)
      throw not_a_rotation(who, "the matrix has a NaN or Inf entry; it is not a rotation");
    if (d.determinant_sign < 0)
      throw not_a_rotation(who, "det = " + fmt(d.determinant) + " < 0 (max|RᵀR − I| = " + fmt(d.orthonormality) +
                           "): the matrix is (close to) a reflection, not a rotation, and no rounding drift "
                           "reverses handedness. Check the handedness of its axes (e.g. a flipped axis)");
    if (d.determinant_sign == 0)
      throw not_a_rotation(who, "det = 0: the matrix is singular, not a rotation (max|RᵀR − I| = " +
                           fmt(d.orthonormality) + ")");
    if (!(value_of(d.orthonormality) <= tol))
      throw not_a_rotation(who, "the matrix is no rotation, nor a rotation drifted by rounding: max|RᵀR − I| = " +
                           fmt(d.orthonormality) + " exceeds the drift tolerance " + fmt(tol) + " (det = " +
                           fmt(d.determinant) + "), while integration or chained products add about one eps "
                           "per step. Check its entries (a scale, a shear, a wrong sign, values given to few "
                           "digits); if it is known to approximate a rotation, project it explicitly with " +
                           std::string(repair));
    return nearest(M, who);
  }

 private:
  template <class, class, class>
  friend class Rot;  // typed.hpp: Rot::from_matrix checks through checked(M, "Rot::from_matrix")

  /// nearest(M), with `who` (the public function the caller called) named in the messages:
  /// try_nearest's decision and message.
  static RotationMatrix nearest(const Matrix3& M, const char* who) {
    RotationMatrix R;
    const NearestDefect<T> d = try_nearest(M, R);
    if (!d.ok()) throw not_a_rotation(who, d.message());
    return R;
  }

 public:
  /// Rotation by `theta` (radians, any finite value) about x: Rx(θ) = [1 0 0; 0 c −s; 0 s c].
  /// @throws non_finite_input for NaN/Inf.
  static RotationMatrix Rx(const T& theta) { return axis_rotation(0, theta, "RotationMatrix::Rx"); }
  /// Ry(θ) = [c 0 s; 0 1 0; −s 0 c]. @throws non_finite_input for NaN/Inf.
  static RotationMatrix Ry(const T& theta) { return axis_rotation(1, theta, "RotationMatrix::Ry"); }
  /// Rz(θ) = [c −s 0; s c 0; 0 0 1]. @throws non_finite_input for NaN/Inf.
  static RotationMatrix Rz(const T& theta) { return axis_rotation(2, theta, "RotationMatrix::Rz"); }

  /// Rotation by `angle` (radians, right-hand rule) about the unit vector `axis`
  /// (Rodrigues: R = I + sin θ S(n) + (1 − cos θ) S(n)², computed through the half-angle
  /// quaternion for accuracy at every angle). An axis accepted within tolerance is divided by
  /// its norm, and any finite angle (even 1e300) is reduced exactly.
  /// @throws non_finite_input for NaN/Inf; invalid_input if |‖axis‖ − 1| > unit_norm_tolerance
  ///   (normalize the axis first, or use from_rotation_vector(angle * axis.normalized())).
  static RotationMatrix from_axis_angle(const Vector3& axis, const T& angle) {
    const Vector3 n = detail::require_axis_angle<T>(axis, angle, "RotationMatrix::from_axis_angle");
    return RotationMatrix(
        detail::compute<T>([](const auto& a, const auto& t) { return detail::axis_angle_to_matrix(a, t); }, n, angle),
        Unchecked{});
  }

  /// exp map: the rotation by |r| radians about r/|r| (identity for r = 0). Accurate for
  /// tiny vectors (down to subnormals) and at |r| = π. @throws non_finite_input for NaN/Inf
  ///   components, or finite ones whose length |r| overflows.
  static RotationMatrix from_rotation_vector(const Vector3& r) {
    detail::require_rotation_vector(r, "RotationMatrix::from_rotation_vector", "the rotation vector");
    // One kernel for both steps, so the quaternion in between is not rounded (with a rounded
    // quaternion, tiny angles lost up to 2 ulp of relative accuracy).
    return RotationMatrix(detail::compute<T>([](const auto& v) { return detail::rotvec_to_matrix(v); }, r),
                          Unchecked{});
  }

  /// log map: rotation vector θ n with θ in [0, π] (at exactly π the sign of n follows the
  /// canonical quaternion, CONVENTIONS §4). Relative accuracy is kept for tiny angles.
  Vector3 to_rotation_vector() const {
    // Both steps in one kernel, rounded once with the length kept <= π.
    return detail::compute<T>([](const auto& R) { return detail::matrix_to_rotvec(R); }, R_);
  }

  /// The underlying 3x3 matrix.
  const Matrix3& matrix() const { return R_; }
  /// Entry (i, j), 0-based.
  T operator()(int i, int j) const { return R_(i, j); }
  /// Column j: frame B's j-th unit vector expressed in A.
  Vector3 col(int j) const { return R_.col(j); }

  /// R_BA = R_ABᵀ (exact: no arithmetic).
  RotationMatrix inverse() const { return RotationMatrix(R_.transpose(), Unchecked{}); }
  /// Same as inverse().
  RotationMatrix transpose() const { return inverse(); }

  /// Composition R_AC = R_AB * R_BC. The product of rotations is a rotation (its defect
  /// grows by ~eps per product; `nearest` restores it after very long chains).
  RotationMatrix operator*(const RotationMatrix& R_BC) const {
    return RotationMatrix(R_ * R_BC.R_, Unchecked{});
  }
  RotationMatrix& operator*=(const RotationMatrix& R_BC) { return *this = *this * R_BC; }

  /// Re-expresses (or actively rotates) a vector: p_A = R_AB * p_B.
  Vector3 operator*(const Vector3& p_B) const { return R_ * p_B; }

  /// Angular distance (radians, in [0, π]): the angle of the rotation R_ABᵀ R_other.
  /// Computed as atan2(‖vee(M − Mᵀ)‖/2, (tr M − 1)/2), accurate at every angle.
  T angle_to(const RotationMatrix& other) const {
    return detail::compute_plain<T>([](const auto& A, const auto& B) { return detail::matrix_angle_between(A, B); },
                                    R_, other.R_);
  }

  /// The rotation angle of R itself (radians, in [0, π]).
  T angle() const { return RotationMatrix().angle_to(*this); }

  /// True when the angular distance to `other` is <= `tol` radians (default
  /// approx_tolerance<T>() = 1000 eps).
  bool is_approx(const RotationMatrix& other, detail::real_t<T> tol = approx_tolerance<T>()) const {
    return detail::value_of(angle_to(other)) <= tol;
  }

  /// Measures how far M is from a rotation (max|MᵀM − I|, det, finiteness). The checked
  /// constructor and is_valid both use this measurement, so they always agree.
  ///
  /// Entries of any magnitude are measured without overflow or underflow in the
  /// intermediate products: M is first scaled by a power of two (exact) so that its largest
  /// entry lies in [0.5, 1), MᵀM and det are computed on that, and the results are scaled
  /// back (saturating to Inf or rounding towards 0 only in the final value). So 1e200·R
  /// measures orthonormality = Inf and det = +Inf (positive: `nearest` repairs it), not NaN.
  static RotationDefect<T> measure(const Matrix3& M) {
    RotationDefect<T> d;
    d.finite = detail::all_finite(M);
    if (!d.finite) {
      d.determinant_sign = 0;
      return d;
    }
    const detail::Defect<T> k = detail::compute_plain<T>([](const auto& A) { return detail::rotation_defect(A); }, M);
    d.orthonormality = k.orthonormality;
    d.determinant = k.determinant;
    d.determinant_sign = k.determinant_sign;
    return d;
  }

  /// Would RotationMatrix(M) accept M at tolerance `tol`?
  static bool is_valid(const Matrix3& M, detail::real_t<T> tol = orthonormality_tolerance<T>()) {
    return measure(M).is_rotation(tol);
  }

  /// Casts to another scalar (float, long double, jets). Casting to a more precise scalar
  /// re-projects with nearest() so the result meets the new scalar's tolerance.
  /// @throws not_a_rotation (naming RotationMatrix::cast) only for a matrix that bypassed the
  ///   checks through make_unchecked and is not finite or not close to a rotation.
  template <typename S>
  RotationMatrix<S> cast() const {
    if constexpr (std::is_same_v<S, T>) {
      return *this;
    } else if constexpr (detail::eps<S>() < detail::eps<T>()) {
      return RotationMatrix<S>::nearest(R_.template cast<S>(), "RotationMatrix::cast");
    } else {
      return RotationMatrix<S>::make_unchecked(R_.template cast<S>());
    }
  }

 private:
  struct Unchecked {};
  RotationMatrix(const Matrix3& M, Unchecked) : R_(M) {}

  static void throw_unless_rotation(const Matrix3& M, const char* who) {
    const RotationDefect<T> d = measure(M);
    const auto tol = orthonormality_tolerance<T>();
    if (d.is_rotation(tol)) return;
    using detail::fmt;
    if (!d.finite)
      throw not_a_rotation(who, "the matrix has a NaN or Inf entry; it is not a rotation");
    if (detail::value_of(d.orthonormality) > tol)
      throw not_a_rotation(who, "the matrix is not orthonormal: max|RᵀR − I| = " +
                           fmt(d.orthonormality) + " exceeds the tolerance " + fmt(tol) +
                           " (det = " + fmt(d.determinant) +
                           "). Use RotationMatrix::nearest() to project it onto the nearest "
                           "rotation, or RotationMatrix::make_unchecked() if it is trusted");
    throw not_a_rotation(who, "det = " + fmt(d.determinant) +
                         " is not +1: the matrix is a reflection (an improper rotation), "
                         "not a rotation. Check the handedness of its axes");
  }

  /// The checked construction of a factory: throw_unless_rotation naming `who`.
  static RotationMatrix checked(const Matrix3& M, const char* who) {
    throw_unless_rotation(M, who);
    return RotationMatrix(M, Unchecked{});
  }

  static RotationMatrix axis_rotation(int axis, const T& theta, const char* who) {
    detail::require_finite(theta, who, "the angle");
    return RotationMatrix(
        detail::compute_plain<T>([axis](const auto& t) { return detail::axis_matrix(axis, t); }, theta), Unchecked{});
  }

  template <typename>
  friend class RotationMatrix;

  Matrix3 R_;
};

using RotationMatrixf = RotationMatrix<float>;
using RotationMatrixd = RotationMatrix<double>;
using RotationMatrixld = RotationMatrix<long double>;

}  // namespace rotkit
