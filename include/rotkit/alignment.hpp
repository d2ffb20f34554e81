// rotkit — rotations from vector observations: Wahba's problem (align_vectors), the TRIAD
// construction, and the shortest rotation taking one direction onto another.
//
// Conventions: docs/CONVENTIONS.md §1 and §4. Frames are explicit: the same physical vectors are
// observed as a_A (expressed in frame A) and b_B (expressed in frame B), and every function here
// returns R_AB with a_A ≈ R_AB b_B — the convention of scipy's Rotation.align_vectors(a, b)
// (its result "transforms b to a").
//
// Method (align_vectors). The loss L(R) = ½ Σ wᵢ ‖aᵢ − R bᵢ‖² is minimized by maximizing
// tr(Rᵀ B) with the attitude profile matrix B = Σ wᵢ aᵢ bᵢᵀ. With the SVD B = U S Vᵀ the optimum
// is R = U diag(1, 1, d) Vᵀ, d = det(U) det(V) = ±1 (the "det correction": without it a
// reflection can come out). This is the SVD method (Markley 1988; Kabsch), chosen over
// Davenport's q-method, QUEST and ESOQ because it is the most robust of them near degenerate
// geometry (no characteristic polynomial or Newton iteration; Eigen's JacobiSVD is accurate to
// a few eps relative to the largest singular value), it is what scipy 1.10 does (so results
// can be compared entry by entry), and the singular values give both the degeneracy test and
// the sensitivity matrix directly. The cost (one 3×3 SVD) does not matter for this problem.
//
// Accuracy. The SVD alone is not enough for nearly parallel observations: the answer itself is
// well conditioned (two unit pairs δ rad apart fix it to ~eps/δ, which is what TRIAD achieves),
// but the rotation about the common direction is the weak singular direction of B, whose
// singular values s₂, s₃ shrink like δ², so the SVD's own rounding moves the result by about
// eps·s₁/(s₂ + d s₃) ~ eps/δ² rad (measured: 1e-8 rad at δ = 2e-4, 0.3 rad at δ = 1e-7). So
// the SVD's answer is refined: (1) the angle about u₁, the dominant left singular vector (the
// common direction), is re-solved in closed form, φ = atan2(Σ wᵢ aᵢ⊥·(u₁ × cᵢ⊥), Σ wᵢ aᵢ⊥·cᵢ⊥)
// with cᵢ = R bᵢ and ⊥ the parts perpendicular to u₁, formed before any product so that their
// rounding is eps absolute on parts of size δ; (2) Newton steps on the loss, R ← Exp(ω) R with
// H ω = g, g = Σ wᵢ cᵢ × (aᵢ − cᵢ) (the residuals, not cᵢ × aᵢ, so the weak component of g
// keeps its relative accuracy) and H = Σ wᵢ ((aᵢ·cᵢ) I − ½(aᵢcᵢᵀ + cᵢaᵢᵀ)), until the step is
// at the rounding level. The result is within ~eps·√(s₁/(s₂ + d s₃)) rad of the exact optimum.
//
// Degeneracy. The rotation is unique exactly when s₂ + d·s₃ > 0 (singular values s₁ ≥ s₂ ≥ s₃
// of B). It fails in two ways: the pairs with positive weight are all collinear (s₂ ≈ s₃ ≈ 0),
// or d = −1 with s₂ = |s₃| (det B < 0 and the two smallest singular values equal: the a
// vectors look like a mirror image of the b vectors, e.g. an orthonormal basis against its
// negation; a one-parameter family of rotations is then optimal). align_vectors estimates the
// error of its answer from the conditioning and refuses when that exceeds
// AlignmentOptions::degeneracy_tolerance (default alignment_degeneracy_tolerance<T>() = sqrt(eps),
// 1.5e-8 rad for double: beyond it, half of the digits would be noise), saying which of the two
// causes it is:
//  - nearly collinear (s₂ <= sqrt(eps) s₁): eps·√(s₁/λ), with λ = |Σ wᵢ aᵢ⊥·R cᵢ⊥| the curvature
//    about u₁ from step (1) above, accurate where s₂ + d s₃ from the SVD is at its rounding level
//    (~eps s₁; for δ below ~1e-7 the SVD cannot tell the data from exactly collinear ones).
//    For two unit pairs δ rad apart λ ≈ δ²/2 and the estimate ~2 eps/δ: the default accepts δ
//    down to ~3e-8 rad, like triad's own collinearity test;
//  - otherwise eps·s₁/(s₂ + d s₃), the SVD's conditioning (only small for d = −1): a gap
//    within 64 eps s₁ of 0 is the det B < 0 tie.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "detail/checks.hpp"
#include "detail/kernels/norm.hpp"
#include "detail/numeric.hpp"
#include "errors.hpp"
#include "quaternion.hpp"
#include "rotation_matrix.hpp"

namespace rotkit {

/// Default of AlignmentOptions::degeneracy_tolerance and of triad's collinearity test: sqrt(eps)
/// (1.5e-8 for double). See the file comment for why.
template <typename T>
detail::real_t<T> alignment_degeneracy_tolerance() {
  using std::sqrt;
  return sqrt(detail::eps<T>());
}

/// How align_vectors treats its input.
template <typename T>
struct AlignmentOptions {
  /// Match the first pair exactly: R_AB b̂₀ = â₀ (directions; lengths are ignored for it), and
  /// choose the rotation about â₀ that minimizes the weighted loss of the other pairs (weights[0]
  /// is then ignored). This is what scipy >= 1.11 does for an infinite weight; scipy 1.10 has no
  /// such option (an infinite weight makes its SVD fail with "SVD did not converge"), and rotkit
  /// refuses infinite weights, so this flag is the way to ask for it. No sensitivity matrix is
  /// computed in this mode (Alignment::has_sensitivity is false).
  bool exact_primary = false;
  /// The degeneracy test (file comment, "Degeneracy"), in radians: refuse when the estimated
  /// error of the answer exceeds tol; in exact_primary mode when eps·√(size/lever) exceeds it,
  /// with lever the other pairs' weighted lever about â₀ and size their total weighted size
  /// Σ wᵢ ‖aᵢ‖ ‖bᵢ‖.
  /// (In exact_primary mode weights[0] is ignored and may be +Inf, scipy >= 1.11's spelling.)
  detail::real_t<T> degeneracy_tolerance = alignment_degeneracy_tolerance<T>();
};

/// The result of align_vectors.
template <typename T>
struct Alignment {
  using Matrix3 = Eigen::Matrix<T, 3, 3>;
  using Vector3 = Eigen::Matrix<T, 3, 1>;
  /// The optimal rotation: a_A ≈ R_AB b_B.
  RotationMatrix<T> R_AB;
  /// Root of the weighted sum of squared residuals, sqrt(Σ wᵢ ‖aᵢ − R_AB bᵢ‖²) = sqrt(2 L_min)
  /// (scipy's `rssd`). Computed from the residuals themselves, not as scipy does from
  /// Σ wᵢ(‖aᵢ‖² + ‖bᵢ‖²) − 2 Σ sᵢ, which cancels to ~sqrt(eps) for a near-perfect fit. In
  /// exact_primary mode the sum runs over the other pairs only (the primary pair's weight is
  /// "infinite"; its own residual is ‖â₀‖a₀‖ − R b₀‖ = |‖a₀‖ − ‖b₀‖|).
  T rssd{0};
  /// scipy's sensitivity matrix (return_sensitivity=True): mean(w) / ζ · (κ I + B Bᵀ), with the
  /// sign-corrected singular values s of B, ζ = (s₁+s₂)(s₂+s₃)(s₃+s₁), κ = s₁s₂ + s₂s₃ + s₃s₁
  /// (Markley 1993). It is proportional to the covariance of the small rotation vector, in frame
  /// A, by which the estimate is off: multiplied by the harmonic mean of the observation
  /// variances σᵢ² (with weights wᵢ ∝ 1/σᵢ²) it is that covariance. Zero when has_sensitivity
  /// is false.
  Matrix3 sensitivity = Matrix3::Zero();
  bool has_sensitivity = false;
  /// The singular values of B = Σ wᵢ aᵢ bᵢᵀ, the third with the sign d of the det correction
  /// (s₁ >= s₂ >= |s₃|). Zero in exact_primary mode.
  Vector3 singular_values = Vector3::Zero();
};

namespace detail {

template <typename T>
using Vectors3 = std::vector<Eigen::Matrix<T, 3, 1>>;

/// Observations as raw arrays: n vectors of three T (x, y, z) in each frame, row i at 3i, and n
/// weights or none (w == nullptr: every weight 1). A std::vector of Eigen 3-vectors is such an
/// array (fixed-size Eigen vectors have no padding), and so are numpy's (n, 3) rows, which the
/// Python module passes without copying them.
template <typename T>
struct Observations {
  std::size_t n = 0;
  const T* a = nullptr;
  const T* b = nullptr;
  const T* w = nullptr;
  Eigen::Matrix<T, 3, 1> a_A(std::size_t i) const { return {a[3 * i], a[3 * i + 1], a[3 * i + 2]}; }
  Eigen::Matrix<T, 3, 1> b_B(std::size_t i) const { return {b[3 * i], b[3 * i + 1], b[3 * i + 2]}; }
};

template <typename T>
Observations<T> observations(const Vectors3<T>& a_A, const Vectors3<T>& b_B, const std::vector<T>& w) {
  static_assert(sizeof(Eigen::Matrix<T, 3, 1>) == 3 * sizeof(T), "Eigen 3-vectors are three packed scalars");
  return {a_A.size(), a_A.empty() ? nullptr : a_A.front().data(), b_B.empty() ? nullptr : b_B.front().data(),
          w.empty() ? nullptr : w.data()};
}

/// The sizes: as many vectors in each frame, and one weight per pair or none.
template <typename T>
void check_sizes(const Vectors3<T>& a_A, const Vectors3<T>& b_B, const std::vector<T>& w, const char* who) {
  if (a_A.size() != b_B.size())
    throw invalid_input(who, "a_A has " + std::to_string(a_A.size()) + " vectors and b_B " +
                                 std::to_string(b_B.size()) + "; give one vector in each frame per observation");
  if (!w.empty() && w.size() != a_A.size())
    throw invalid_input(who, "there are " + std::to_string(w.size()) + " weights for " + std::to_string(a_A.size()) +
                                 " vector pairs; give one weight per pair, or none for equal weights");
}

/// The common input checks of align_vectors and triad: finiteness, non-zero vectors, weights
/// finite and >= 0, at least two pairs. Messages name the pair (0-based) and the value.
template <typename T>
void check_observations(const Observations<T>& obs, const char* who, bool primary) {
  const auto where = [](std::size_t i, const char* which) {
    return std::string(which) + "[" + std::to_string(i) + "]";
  };
  for (std::size_t i = 0; i < obs.n; ++i) {
    for (const T* v : {obs.a + 3 * i, obs.b + 3 * i}) {
      // The name is built only for the message: per pair it would cost more than the solve.
      const auto name = [&] { return where(i, v == obs.a + 3 * i ? "a_A" : "b_B"); };
      if (!is_finite(v[0]) || !is_finite(v[1]) || !is_finite(v[2]))
        throw non_finite_input(who, name() + " = (" + fmt(v[0]) + ", " + fmt(v[1]) + ", " + fmt(v[2]) +
                                        ") has a NaN or Inf component; finite vectors are required");
      if (value_of(v[0]) == 0 && value_of(v[1]) == 0 && value_of(v[2]) == 0)
        throw invalid_input(who, name() + " is the zero vector: it has no direction to align; drop the pair " +
                                     std::to_string(i) + " (or give it weight 0 and a non-zero vector)");
    }
    if (!obs.w) continue;
    const T& wi = obs.w[i];
    if (primary && i == 0) {  // exact_primary: weights[0] is ignored; +Inf says the same
      if (std::isnan(value_of(wi)) || value_of(wi) < 0)
        throw invalid_input(who, "weights[0] = " + fmt(wi) + " must be >= 0 or +Inf (it is ignored: the primary pair "
                                 "is matched exactly)");
    } else {
      if (!is_finite(wi))
        throw non_finite_input(who, where(i, "weights") + " = " + fmt(wi) +
                                        " is not finite; weights must be finite and >= 0" +
                                        " (to match a pair exactly, put it first and set exact_primary)");
      if (value_of(wi) < 0)
        throw invalid_input(who, where(i, "weights") + " = " + fmt(wi) + " is negative; weights must be >= 0");
    }
  }
  const std::size_t needed = 2;
  if (obs.n < needed)
    throw invalid_input(who, "got " + std::to_string(obs.n) +
                                 " vector pair(s); at least two non-collinear pairs are needed to fix a rotation" +
                                 (primary ? "" : " (for one pair, shortest_rotation gives the smallest rotation)"));
}

/// The body of shortest_rotation (documented there), for finite non-zero vectors.
template <typename T>
UnitQuaternion<T> shortest_rotation_of(const Eigen::Matrix<T, 3, 1>& from_B, const Eigen::Matrix<T, 3, 1>& to_A) {
  using Vector3 = Eigen::Matrix<T, 3, 1>;
  Vector3 u = from_B, v = to_A;
  normalize3(u[0], u[1], u[2]);
  normalize3(v[0], v[1], v[2]);
  // The half-way formula for û -> t (û·t >= 0): q = (û·h, û × h), h = (û + t)/‖û + t‖, ‖û + t‖ >= √2.
  const auto half_way = [](const Vector3& a, const Vector3& t) {
    Vector3 h = a + t;
    normalize3(h[0], h[1], h[2]);
    const Vector3 c = a.cross(h);
    return Quaternion<T>::from_wxyz(a.dot(h), c[0], c[1], c[2]);
  };
  if (value_of(u.dot(v)) >= 0) return UnitQuaternion<T>::normalized(half_way(u, v)).canonical();
  Vector3 p = u.cross(v);
  p -= p.dot(u) * u;  // exactly (to rounding) perpendicular to û, so the half turn maps û to −û
  if (value_of(p[0]) == 0 && value_of(p[1]) == 0 && value_of(p[2]) == 0) {
    int k = 0;
    for (int m = 1; m < 3; ++m)
      if (std::fabs(value_of(u[m])) < std::fabs(value_of(u[k]))) k = m;
    p = u.cross(Vector3::Unit(k));
  }
  normalize3(p[0], p[1], p[2]);
  const Quaternion<T> q = half_way(Vector3(-u), v) * Quaternion<T>::pure(p);
  return UnitQuaternion<T>::normalized(q).canonical();
}

}  // namespace detail

namespace detail {

/// The refinement of the SVD's rotation R (file comment, "Accuracy"): the angle about the
/// dominant direction u1 re-solved in closed form, then Newton steps on the weighted loss.
/// as(i), bs(i), w(i) give the (scaled) pairs; `lever` receives the curvature about u1 (the
/// amplitude of the loss as a function of that angle, of the scaled pairs).
template <typename T, typename A, typename B, typename W>
Eigen::Matrix<T, 3, 3> refine_alignment(Eigen::Matrix<T, 3, 3> R, Eigen::Matrix<T, 3, 1> u1, std::size_t n,
                                        const A& as, const B& bs, const W& w, real_t<T>& lever) {
  using Vector3 = Eigen::Matrix<T, 3, 1>;
  using Matrix3 = Eigen::Matrix<T, 3, 3>;
  using std::atan2;
  normalize3(u1[0], u1[1], u1[2]);
  T cos_sum(0), sin_sum(0);
  for (std::size_t i = 0; i < n; ++i) {
    const Vector3 a = as(i), c = R * bs(i);
    const Vector3 ap = a - a.dot(u1) * u1, cp = c - c.dot(u1) * u1;
    cos_sum += w(i) * ap.dot(cp);
    sin_sum += w(i) * ap.dot(u1.cross(cp));
  }
  using std::hypot;
  lever = value_of(hypot(cos_sum, sin_sum));  // Σ wᵢ aᵢ⊥·R_φ cᵢ⊥ at the best φ
  if (value_of(cos_sum) != 0 || value_of(sin_sum) != 0)
    R = RotationMatrix<T>::from_axis_angle(u1, atan2(sin_sum, cos_sum)).matrix() * R;
  // Newton converges quadratically from here (what is left is the error of the well-conditioned
  // directions): a few steps at most, stopped once the step is at the rounding level.
  real_t<T> last = std::numeric_limits<real_t<T>>::infinity();
  for (int step = 0; step < 6; ++step) {
    Vector3 g = Vector3::Zero();
    Matrix3 H = Matrix3::Zero();
    for (std::size_t i = 0; i < n; ++i) {
      const Vector3 a = as(i), c = R * bs(i);
      const T wi = w(i);
      g += wi * c.cross(a - c);
      H += wi * (a.dot(c) * Matrix3::Identity() - T(0.5) * (a * c.transpose() + c * a.transpose()));
    }
    const Vector3 omega = H.inverse() * g;
    const real_t<T> size = value_of(omega.norm());
    if (!(size < last) || !(size < 1)) break;  // not contracting (or not finite): keep R
    R = RotationMatrix<T>::from_rotation_vector(omega).matrix() * R;
    if (size <= 4 * eps<T>()) break;
    last = size;
  }
  return R;
}

/// align_vectors on raw arrays (Observations; sizes already checked).
template <typename T>
Alignment<T> align_observations(const Observations<T>& obs, const AlignmentOptions<T>& options) {
  using Vector3 = Eigen::Matrix<T, 3, 1>;
  using Matrix3 = Eigen::Matrix<T, 3, 3>;
  using detail::fmt;
  const char* who = "align_vectors";
  detail::check_observations<T>(obs, who, options.exact_primary);
  // B = Σ wᵢ aᵢ bᵢᵀ must neither overflow (vectors near 1e200) nor underflow (near 1e-200).
  // Outside a safe range, vectors are scaled by a power of two (exact) to a largest component
  // in [0.5, 1) and weights by an even power to the same range; the rotation does not depend
  // on the scales, and rssd, the sensitivity and the singular values are scaled back at the
  // end. Inside it nothing is scaled: power-of-two scaling commutes with every rounding in the
  // normal range (and Eigen's SVD divides by the largest entry), so the results are the same
  // bits either way, without the scaled copies.
  const std::size_t n = obs.n;
  const std::size_t first = options.exact_primary ? 1 : 0;
  detail::real_t<T> max_v = 0, max_w = 0;
  for (std::size_t i = 0; i < 3 * n; ++i)
    max_v = std::max({max_v, std::fabs(detail::value_of(obs.a[i])), std::fabs(detail::value_of(obs.b[i]))});
  if (obs.w)
    for (std::size_t i = first; i < n; ++i) max_w = std::max(max_w, std::fabs(detail::value_of(obs.w[i])));
  int kv = 0, kw = 0;
  if (!(max_v >= 0x1p-100 && max_v <= 0x1p100)) std::frexp(max_v, &kv);
  if (max_w > 0 && !(max_w >= 0x1p-200 && max_w <= 0x1p200)) std::frexp(max_w, &kw);
  kw += kw & 1;  // even: sqrt(w) scales by 2^(kw/2)
  const auto scaled = [](Vector3 v, int k) {
    if (k != 0)
      for (int j = 0; j < 3; ++j) v[j] = detail::times_pow2(v[j], -k);
    return v;
  };
  const auto as = [&](std::size_t i) { return scaled(obs.a_A(i), kv); };
  const auto bs = [&](std::size_t i) { return scaled(obs.b_B(i), kv); };
  const auto w = [&](std::size_t i) {
    return obs.w && i >= first ? (kw != 0 ? detail::times_pow2(obs.w[i], -kw) : obs.w[i]) : T(1);
  };
  // sqrt(Σ wᵢ ‖aᵢ − R bᵢ‖²) of the scaled values, scaled back by 2^(kv + kw/2).
  const auto residual = [&](const Matrix3& R, std::size_t from) {
    T sum(0);
    for (std::size_t i = from; i < n; ++i) sum += w(i) * (as(i) - R * bs(i)).squaredNorm();
    using std::sqrt;
    return detail::times_pow2(T(sqrt(sum)), kv + kw / 2);
  };
  Alignment<T> out;
  if (options.exact_primary) {
    // R = R_φ(â₀) R₁ with R₁ the shortest rotation b̂₀ → â₀; the angle φ about n = â₀ maximizes
    // Σ wᵢ aᵢ · R_φ cᵢ (cᵢ = R₁ bᵢ) = Σ wᵢ [cos φ (aᵢ·cᵢ − (aᵢ·n)(cᵢ·n)) + sin φ aᵢ·(n × cᵢ)] + const.
    Vector3 nA = as(0);
    detail::normalize3(nA[0], nA[1], nA[2]);
    const Matrix3 R1 = detail::shortest_rotation_of<T>(bs(0), as(0)).to_rotation_matrix().matrix();
    T cos_sum(0), sin_sum(0), size(0);
    for (std::size_t i = 1; i < n; ++i) {
      const Vector3 a = as(i), c = R1 * bs(i);
      const T wi = w(i);
      // The parts perpendicular to â₀ first (accuracy: file comment), then their products.
      const Vector3 ap = a - a.dot(nA) * nA, cp = c - c.dot(nA) * nA;
      cos_sum += wi * ap.dot(cp);
      sin_sum += wi * ap.dot(nA.cross(cp));
      size += wi * a.norm() * c.norm();
    }
    using std::atan2;
    using std::hypot;
    const T lever = hypot(cos_sum, sin_sum);
    const detail::real_t<T> lever_v = detail::value_of(lever), size_v = detail::value_of(size);
    using std::sqrt;
    const detail::real_t<T> error = lever_v > 0 ? detail::eps<T>() * sqrt(size_v / lever_v)
                                                : std::numeric_limits<detail::real_t<T>>::infinity();
    if (!(error <= options.degeneracy_tolerance))
      throw invalid_input(who, "the rotation about the primary direction a_A[0] is not determined: the other pairs "
                               "with positive weight are (nearly) parallel to the primary pair (their lever about it is " +
                                   fmt(size_v > 0 ? lever_v / size_v : detail::real_t<T>(0)) +
                                   " of their weighted size, so the angle about a_A[0] is " +
                                   (lever_v > 0 ? "uncertain by about " + fmt(error) + " rad, beyond the tolerance " +
                                                      fmt(options.degeneracy_tolerance) + " rad"
                                                : std::string("not determined")) +
                                   "); add a pair that is not parallel to the primary one");
    const T phi = atan2(sin_sum, cos_sum);
    const Matrix3 R = RotationMatrix<T>::from_axis_angle(nA, phi).matrix() * R1;
    out.R_AB = RotationMatrix<T>::make_unchecked(R);
    out.rssd = residual(R, 1);
    return out;
  }
  Matrix3 B = Matrix3::Zero();
  T total(0);
  for (std::size_t i = 0; i < n; ++i) {
    const T wi = w(i);
    B += wi * as(i) * bs(i).transpose();
    total += wi;
  }
  if (!(detail::value_of(total) > 0))
    throw invalid_input(who, "every weight is 0; at least two non-collinear pairs need a positive weight");
  const Eigen::JacobiSVD<Matrix3> svd(B, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Matrix3 U = svd.matrixU();
  const Matrix3 V = svd.matrixV();
  Vector3 s = svd.singularValues();
  if (detail::value_of(U.determinant() * V.determinant()) < 0) {
    U.col(2) = -U.col(2);
    s[2] = -s[2];
  }
  const auto sv = [&](int k) { return fmt(detail::times_pow2(s[k], 2 * kv + kw)); };
  // The conditioning test (file comment, "Degeneracy"): the estimated error of the answer.
  using std::sqrt;
  using real = detail::real_t<T>;
  const real s1 = detail::value_of(s[0]), s2 = detail::value_of(s[1]), s3 = detail::value_of(s[2]);
  const real e = detail::eps<T>(), inf = std::numeric_limits<real>::infinity();
  const real gap = s2 + s3;  // s₂ + d s₃ (s₃ carries d)
  const bool collinear_regime = !(s2 > sqrt(e) * s1);
  // Not collinear, and the gap at the SVD's rounding level (~eps s₁): the det B < 0 tie.
  if (!collinear_regime && s3 < 0 && !(gap > 64 * e * s1))
    throw invalid_input(
        who, "the optimal rotation is not unique: B = Σ wᵢ aᵢ bᵢᵀ has det B < 0 and its two smallest singular "
             "values are equal (singular values " + sv(0) + ", " + sv(1) + ", " + sv(2) +
                 ", the last with the sign of det B), so a whole family of rotations fits equally well: the a_A "
                 "vectors are a mirror image of the b_B vectors (e.g. an orthonormal basis against its negation), "
                 "and no rotation maps a set onto its mirror image. Check the handedness of both frames and the "
                 "signs of the vectors");
  real lever = 0;
  const Matrix3 R = refine_alignment<T>(Matrix3(U * V.transpose()), Vector3(U.col(0)), n, as, bs, w, lever);
  // Collinear regime: the curvature about the common direction from the refinement's lever
  // (accurate to eps·δ where s₂ + d s₃ from the SVD is only accurate to eps·s₁); error ~
  // eps·√(s₁/lever). Otherwise the SVD's own conditioning, eps·s₁/(s₂ + d s₃).
  const real error = collinear_regime ? (lever > 0 ? e * sqrt(s1 / lever) : inf) : (gap > 0 ? e * s1 / gap : inf);
  if (!(error <= options.degeneracy_tolerance)) {
    const std::string estimate = error < inf ? "uncertain by about " + fmt(error) + " rad, beyond the tolerance " +
                                                   fmt(options.degeneracy_tolerance) + " rad"
                                             : std::string("not determined");
    if (!collinear_regime)
      throw invalid_input(who, "the optimal rotation is nearly not unique: B = Σ wᵢ aᵢ bᵢᵀ has det B < 0 and its two "
                               "smallest singular values nearly equal (singular values " + sv(0) + ", " + sv(1) + ", " +
                                   sv(2) + ", the last with the sign of det B), so the answer is " + estimate +
                                   ": the a_A vectors are nearly a mirror image of the b_B vectors. Check the "
                                   "handedness of both frames and the signs of the vectors");
    throw invalid_input(who, "the vectors do not determine the rotation: the pairs with positive weight are (nearly) "
                             "collinear (singular values of B = Σ wᵢ aᵢ bᵢᵀ: " + sv(0) + ", " + sv(1) + ", " + sv(2) +
                                 "), so the rotation about their common direction is " + estimate +
                                 ". Add a pair that is not parallel to the others; for a single direction, "
                                 "shortest_rotation gives the smallest rotation onto it");
  }
  // U Vᵀ of an accurate SVD and the refinement are orthonormal to a few eps; nearest() makes the
  // invariant certain.
  out.R_AB = RotationMatrix<T>::nearest(R);
  out.rssd = residual(out.R_AB.matrix(), 0);
  const T zeta = (s[0] + s[1]) * (s[1] + s[2]) * (s[2] + s[0]);
  const T kappa = s[0] * s[1] + s[1] * s[2] + s[2] * s[0];
  const Matrix3 S = (total / T(static_cast<double>(n))) / zeta * (kappa * Matrix3::Identity() + B * B.transpose());
  for (int i = 0; i < 9; ++i) out.sensitivity(i) = detail::times_pow2(S(i), -2 * kv);  // S ∝ 1/(‖a‖ ‖b‖)
  for (int i = 0; i < 3; ++i) out.singular_values[i] = detail::times_pow2(s[i], 2 * kv + kw);
  out.has_sensitivity = true;
  return out;
}

}  // namespace detail

/// Wahba's problem: the rotation R_AB minimizing L(R) = ½ Σ wᵢ ‖a_Aᵢ − R b_Bᵢ‖², i.e. the one
/// that best maps the vectors b_B (observed in frame B) onto a_A (the same vectors observed in
/// frame A): a_A ≈ R_AB b_B, as scipy's Rotation.align_vectors(a, b, weights). Solved by the SVD
/// of B = Σ wᵢ aᵢ bᵢᵀ with the det correction (file comment). Vectors need not be unit: longer
/// vectors count more, as in scipy. Weights default to 1 (empty `weights`); zero weights are
/// allowed (the pair is ignored, but its vectors are still checked).
/// Returns the rotation, the residual rssd and scipy's sensitivity matrix (Alignment).
/// @throws invalid_input if the sizes differ, fewer than two pairs are given, a vector is zero,
///   a weight is negative, or the observations do not fix the rotation (all pairs with positive
///   weight collinear — the message gives (s₂ + d s₃)/s₁ and the tolerance); non_finite_input
///   for NaN/Inf in a vector or weight.
template <typename T>
Alignment<T> align_vectors(const std::vector<Eigen::Matrix<T, 3, 1>>& a_A, const std::vector<Eigen::Matrix<T, 3, 1>>& b_B,
                           const std::vector<T>& weights = {}, const AlignmentOptions<T>& options = {}) {
  detail::check_sizes(a_A, b_B, weights, "align_vectors");
  return detail::align_observations(detail::observations(a_A, b_B, weights), options);
}

/// The TRIAD construction (Black 1964): the rotation R_AB that maps b_B[0] exactly onto the
/// direction of a_A[0] and puts b_B[1] in the half-plane of a_A[1] about it:
///   t₁ = â₀, t₂ = (a₀ × a₁)/‖a₀ × a₁‖, t₃ = t₁ × t₂ (the same from b), R_AB = [tᴬ₁ tᴬ₂ tᴬ₃][tᴮ₁ tᴮ₂ tᴮ₃]ᵀ.
/// The first pair is trusted more (matched exactly); it equals align_vectors with exact_primary
/// for two pairs. Lengths are ignored.
/// @throws non_finite_input for NaN/Inf; invalid_input for a zero vector or a collinear pair in
///   either frame (‖u × v‖ <= alignment_degeneracy_tolerance · ‖u‖ ‖v‖; the message gives the ratio).
template <typename T>
RotationMatrix<T> triad(const std::array<Eigen::Matrix<T, 3, 1>, 2>& a_A, const std::array<Eigen::Matrix<T, 3, 1>, 2>& b_B) {
  using Vector3 = Eigen::Matrix<T, 3, 1>;
  using Matrix3 = Eigen::Matrix<T, 3, 3>;
  const char* who = "triad";
  const detail::Vectors3<T> a2{a_A[0], a_A[1]}, b2{b_B[0], b_B[1]};
  detail::check_observations<T>(detail::observations<T>(a2, b2, {}), who, true);
  const auto frame = [who](const Vector3& u, const Vector3& v, const char* name) {
    Vector3 t1 = u, t2 = u.cross(v);
    const T ratio = t2.norm() / (u.norm() * v.norm());
    if (!(detail::value_of(ratio) > alignment_degeneracy_tolerance<T>()))
      throw invalid_input(who, std::string("the two vectors ") + name + " are (nearly) collinear: |sin angle| = " +
                                   detail::fmt(ratio) + " <= the tolerance " +
                                   detail::fmt(alignment_degeneracy_tolerance<T>()) +
                                   "; the rotation about them is not determined. Give two directions that are not "
                                   "parallel");
    detail::normalize3(t1[0], t1[1], t1[2]);
    detail::normalize3(t2[0], t2[1], t2[2]);
    Matrix3 M;
    M.col(0) = t1;
    M.col(1) = t2;
    M.col(2) = t1.cross(t2);
    return M;
  };
  const Matrix3 TA = frame(a_A[0], a_A[1], "a_A[0], a_A[1]");
  const Matrix3 TB = frame(b_B[0], b_B[1], "b_B[0], b_B[1]");
  return RotationMatrix<T>::nearest(TA * TB.transpose());
}

/// The shortest rotation taking the direction of `from_B` onto the direction of `to_A`:
/// q_AB with q_AB · (from_B/‖from_B‖) = to_A/‖to_A‖, about the axis from × to by the angle
/// θ = atan2(‖from × to‖, from · to) ∈ [0, π] between them (lengths are ignored; Eigen's
/// Quaternion::FromTwoVectors(from, to) is the same rotation away from 180°).
///  - θ <= 90°: q = (û·h, û × h) with the half-way direction h = (û + v̂)/‖û + v̂‖.
///  - θ > 90°: the half turn about p = the unit vector along û × v̂ (made exactly ⟂ û) taking û to
///    −û, followed by the small rotation −û → v̂ by the half-way formula. Both steps are
///    well conditioned, so v̂ is hit to a few eps even where the axis itself is ill-conditioned
///    (near 180° the axis of the shortest rotation depends on the inputs like 1/(π − θ)).
///  - Exactly 180° (û × v̂ = 0 with û·v̂ < 0: every axis ⟂ û is "shortest"): the axis is the unit
///    vector along û × e_k, where e_k is the coordinate axis with the smallest |û_k| (the first
///    such k on ties), with the canonical sign of the quaternion (first non-zero of x, y, z
///    positive). E.g. from (1, 0, 0) to (−1, 0, 0): e_k = y, axis x × y = z, so q = (0, 0, 0, 1).
/// Returned canonical (w >= 0; w > 0 unless θ = 180°).
/// @throws non_finite_input for NaN/Inf; invalid_input for a zero vector (no direction).
template <typename T>
UnitQuaternion<T> shortest_rotation(const Eigen::Matrix<T, 3, 1>& from_B, const Eigen::Matrix<T, 3, 1>& to_A) {
  const char* who = "shortest_rotation";
  for (const auto* v : {&from_B, &to_A}) {
    const char* name = v == &from_B ? "from_B" : "to_A";
    detail::require_finite_vector(*v, who, name);
    if (detail::value_of((*v)[0]) == 0 && detail::value_of((*v)[1]) == 0 && detail::value_of((*v)[2]) == 0)
      throw invalid_input(who, std::string(name) + " is the zero vector; it has no direction to rotate onto");
  }
  return detail::shortest_rotation_of<T>(from_B, to_A);
}

}  // namespace rotkit
