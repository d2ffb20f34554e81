// rotkit — weighted means of rotations: the chordal L2 mean (Markley et al. 2007) and the
// geodesic (Karcher) mean.
//
// Conventions: docs/CONVENTIONS.md §4 (unit quaternions q_AB; q and −q the same rotation;
// results in canonical form, w >= 0) and §5 (rotation vectors, Exp/Log with |Log| <= π). Angles
// in radians. Weights are dimensionless, non-negative and finite, not all zero; only their
// ratios matter (an empty weight list means equal weights).
//
// Chordal L2 mean: the rotation q minimizing Σ w_i ‖R(q) − R(q_i)‖_F². Since
// ‖R(q) − R(q_i)‖_F² = 8 (1 − (q·q_i)²), it maximizes qᵀ M q with M = Σ w_i q_i q_iᵀ (4×4,
// symmetric, positive semidefinite): the mean is the unit eigenvector of M's largest eigenvalue
// (F. L. Markley, Y. Cheng, J. L. Crassidis, Y. Oshman, "Averaging quaternions", J. Guidance,
// Control, and Dynamics 30(4), 2007, eq. 13). M is unchanged by q_i -> −q_i, so the mean does
// not depend on the signs of the inputs; it is the same as scipy's Rotation.mean.
//
// Geodesic (Karcher, Riemannian L2) mean: the rotation q minimizing Σ w_i θ_i², θ_i = the angle
// between q and q_i. Found by Riemannian gradient descent with unit step (Manton 2004; Hartley,
// Trumpf, Dai, Li, "Rotation averaging", IJCV 103, 2013, Algorithm 1), started at the chordal
// mean:
//     δ = Σ w_i Log(q* ⊗ q_i) / Σ w_i,   q <- q ⊗ Exp(δ),
// stopping when |δ| <= tolerance (radians; the first-order optimality condition Σ w_i Log(q* ⊗
// q_i) = 0 then holds to tolerance · Σ w_i). The mean is unique, and the iteration converges to
// it, when all q_i lie in an open geodesic ball of radius π/2 (Hartley et al. 2013, §5): the
// result reports the largest angle from the mean to an input, so the caller can see whether
// that sufficient condition holds (max_angle < π/2 implies it).
//
// Autodiff scalars (ceres::Jet): Eigen's eigensolver does not work on jets, and differentiating
// through an iteration does not give the derivative of its limit. So for a scalar T whose value
// type differs from T, both means are computed on the values with the real code (same values as
// the real functions), then one Newton step in T carries the exact first-order perturbation:
// - chordal: v = v0 − B⁻¹ (M v0 − (v0ᵀ M v0) v0), B = M0 − λ1 I + v0 v0ᵀ (M0, v0, λ1 the real
//   matrix, eigenvector, eigenvalue), giving v' = −(M0 − λ1 I)⁺ (I − v0 v0ᵀ) M' v0, the
//   classical eigenvector perturbation; λ1' = v0ᵀ M' v0, λ2' = u2ᵀ M' u2;
// - Karcher: ξ = A⁻¹ Σ w_i Log(q0* ⊗ q_i) / Σ w_i, A = Σ w_i J_l⁻¹(φ_i) / Σ w_i (the Jacobian of
//   the optimality condition, so3.hpp), q = q0 ⊗ Exp(ξ): the implicit-function derivative of the
//   fixed point. last_step has zero derivative.
// The value part of each correction (a rounding residual) is dropped, and every division on the
// way (weights by the largest, M by the weight sum, the relative gap) rounds the values as the
// real path does (mean_quotient: a jet's division multiplies by a reciprocal), so the values are
// exactly those of the real path. Derivatives exist only where the mean is a smooth function of the
// data: for a non-unique chordal mean (repeated top eigenvalue, unique = false) or a Karcher
// mean outside the uniqueness ball they are meaningless (terms with an exactly zero eigenvalue
// gap are left out instead of dividing by zero).
#pragma once

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <type_traits>
#include <vector>

#include "detail/checks.hpp"
#include "errors.hpp"
#include "quaternion.hpp"
#include "so3.hpp"

namespace rotkit {

/// The outcome of chordal_mean.
template <typename T>
struct ChordalMean {
  /// The mean rotation, canonical (w >= 0). When not unique: one unit vector of the top
  /// eigenspace (every one of them minimizes the cost equally).
  UnitQuaternion<T> q_mean;
  /// λ1 >= λ2: the two largest eigenvalues of M = Σ w_i q_i q_iᵀ / Σ w_i (normalized weights,
  /// so λ1 in [1/4, 1]; λ1 = 1 exactly when all inputs are the same rotation).
  T top_eigenvalue, second_eigenvalue;
  /// (λ1 − λ2) / λ1 in [0, 1].
  T relative_gap;
  /// relative_gap > the uniqueness tolerance: the top eigenvalue is simple, so the mean is
  /// unique (and the returned eigenvector accurate to ~eps/relative_gap rad).
  bool unique;
};

namespace detail {
/// The checks of mean_weights on n raw weights (nullptr: equal weights); returns max w (1 for
/// equal weights). @throws invalid_input (no rotations, negative, all zero), non_finite_input.
template <typename T>
T max_mean_weight(std::size_t n, const T* weights, const char* who) {
  if (n == 0) throw invalid_input(who, "got no rotations; the mean of an empty set is not defined");
  if (!weights) return T(1);
  T wmax = T(0);
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_finite(weights[i]))
      throw non_finite_input(who, "weights[" + std::to_string(i) + "] is NaN or Inf (" + fmt(weights[i]) +
                                      "); weights must be finite");
    if (value_of(weights[i]) < 0)
      throw invalid_input(who, "weights[" + std::to_string(i) + "] = " + fmt(weights[i]) +
                                   " is negative; weights must be non-negative (>= 0)");
    if (value_of(weights[i]) > value_of(wmax)) wmax = weights[i];
  }
  if (value_of(wmax) == 0)
    throw invalid_input(who, "all " + std::to_string(n) + " weights are zero; at least one must be positive");
  return wmax;
}

/// a / b, with the value part exactly value_of(a) / value_of(b), the real path's one correctly
/// rounded division. A jet's operator/ multiplies by the reciprocal of b's value, which can
/// round differently (by an ulp), and the means promise the real functions' values (file
/// comment). For a real T, a / b itself.
template <typename T>
T mean_quotient(const T& a, const T& b) {
  if constexpr (std::is_same_v<T, real_t<T>>) {
    return a / b;
  } else {
    T q = a / b;
    q.a = mean_quotient(a.a, b.a);  // nested jets: the inner jet by the same rule
    return q;
  }
}

/// The raw weights of a weight list: nullptr for an empty one (equal weights).
/// @throws invalid_input for a size other than n.
template <typename T>
const T* weights_of(std::size_t n, const std::vector<T>& weights, const char* who) {
  if (weights.empty()) return nullptr;
  if (weights.size() != n)
    throw invalid_input(who, "got " + std::to_string(n) + " rotations and " + std::to_string(weights.size()) +
                                 " weights; give one weight per rotation (or none for equal weights)");
  return weights.data();
}

/// Normalized weights ŵ_i = w_i / max w (in [0, 1], no overflow of the sum), or all 1 for an
/// empty list. @throws as max_mean_weight and weights_of.
template <typename T>
std::vector<T> mean_weights(std::size_t n, const std::vector<T>& weights, const char* who) {
  const T* raw = weights_of(n, weights, who);
  const T wmax = max_mean_weight(n, raw, who);
  std::vector<T> w(n, T(1));
  if (raw)
    for (std::size_t i = 0; i < n; ++i) w[i] = mean_quotient(raw[i], wmax);
  return w;
}

/// Σ ŵ_i c_r c_c over the n rotations, for the 10 entries r <= c of the upper triangle (row
/// by row), summed in input order, and Σ ŵ_i in wsum. The products c_r c_c are symmetric
/// exactly, so these are the entries of Σ ŵ_i c_i c_iᵀ bit for bit. Unweighted (ŵ = 1), the
/// products by 1 are exact and left out. The ten sums are plain locals so that they stay in
/// registers.
template <bool Weighted, typename T, typename Coeffs>
std::array<T, 10> outer_product_sums(std::size_t n, const Coeffs& coeffs, const T* weights, const T& wmax, T& wsum) {
  T s00(0), s01(0), s02(0), s03(0), s11(0), s12(0), s13(0), s22(0), s23(0), s33(0), sw(0);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Matrix<T, 4, 1> c = coeffs(i);
    const T w = Weighted ? mean_quotient(weights[i], wmax) : T(1);
    const auto term = [&w](const T& a, const T& b) { return Weighted ? T((a * b) * w) : T(a * b); };
    s00 += term(c[0], c[0]), s01 += term(c[0], c[1]), s02 += term(c[0], c[2]), s03 += term(c[0], c[3]);
    s11 += term(c[1], c[1]), s12 += term(c[1], c[2]), s13 += term(c[1], c[3]);
    s22 += term(c[2], c[2]), s23 += term(c[2], c[3]), s33 += term(c[3], c[3]);
    if constexpr (Weighted) sw += w;
  }
  wsum = Weighted ? sw : T(static_cast<real_t<T>>(n));
  return {s00, s01, s02, s03, s11, s12, s13, s22, s23, s33};
}

/// chordal_mean of n rotations given by `coeffs(i)` (q_i as (w, x, y, z), unit) and n raw
/// weights (nullptr: equal), read in place: the Python module's arrays go through here
/// without a copy. The body of chordal_mean.
template <typename T, typename Coeffs>
ChordalMean<T> chordal_mean_of(std::size_t n, Coeffs coeffs, const T* weights, real_t<T> uniqueness_tolerance);
}  // namespace detail

/// Default relative eigenvalue gap at or below which chordal_mean reports the mean as not
/// unique: sqrt(eps) (1.5e-8 for double). The eigenvector of a top eigenvalue separated by a
/// relative gap g is computed to ~eps/g rad, so below sqrt(eps) at least half its digits are
/// noise: the top eigenvalue is repeated within what the scalar can resolve.
template <typename T>
detail::real_t<T> mean_uniqueness_tolerance() {
  using std::sqrt;
  return sqrt(detail::eps<T>());
}

/// Weighted chordal L2 mean of rotations (file comment): the top eigenvector of
/// M = Σ w_i q_i q_iᵀ, independent of the signs of the q_i, returned canonical (w >= 0).
/// Not unique exactly when M's largest eigenvalue is repeated — e.g. two rotations π apart
/// with equal weights, or inputs spread symmetrically over SO(3) — reported by
/// `unique = relative_gap > uniqueness_tolerance` (relative_gap = (λ1 − λ2)/λ1).
/// Cost: one 4×4 symmetric eigendecomposition (Eigen's SelfAdjointEigenSolver) after O(n).
/// @param weights w_i >= 0, finite, not all zero; empty = equal weights.
/// @throws invalid_input for no rotations, a size mismatch, a negative weight or all weights
///   zero; non_finite_input for a NaN/Inf weight.
template <typename T>
ChordalMean<T> chordal_mean(const std::vector<UnitQuaternion<T>>& q, const std::vector<T>& weights = {},
                            detail::real_t<T> uniqueness_tolerance = mean_uniqueness_tolerance<T>()) {
  return detail::chordal_mean_of(
      q.size(), [&q](std::size_t i) { return q[i].coeffs_wxyz(); },
      detail::weights_of(q.size(), weights, "chordal_mean"), uniqueness_tolerance);
}

template <typename T, typename Coeffs>
ChordalMean<T> detail::chordal_mean_of(std::size_t n, Coeffs coeffs, const T* weights,
                                       real_t<T> uniqueness_tolerance) {
  const T wmax = max_mean_weight(n, weights, "chordal_mean");
  using Matrix4 = Eigen::Matrix<T, 4, 4>;
  using Vector4 = Eigen::Matrix<T, 4, 1>;
  T wsum = T(0);
  const std::array<T, 10> m = weights ? outer_product_sums<true>(n, coeffs, weights, wmax, wsum)
                                      : outer_product_sums<false>(n, coeffs, weights, wmax, wsum);
  Matrix4 M;
  for (int r = 0, k = 0; r < 4; ++r)
    for (int col = r; col < 4; ++col, ++k) M(r, col) = M(col, r) = mean_quotient(m[k], wsum);
  using R = detail::real_t<T>;
  if constexpr (std::is_same_v<T, R>) {
    const Eigen::SelfAdjointEigenSolver<Matrix4> es(M);  // eigenvalues ascending
    const Vector4 v = es.eigenvectors().col(3);
    ChordalMean<T> out{UnitQuaternion<T>::normalized(Quaternion<T>::from_wxyz(v[0], v[1], v[2], v[3])).canonical(),
                       es.eigenvalues()[3], es.eigenvalues()[2], T(0), false};
    out.relative_gap = (out.top_eigenvalue - out.second_eigenvalue) / out.top_eigenvalue;
    out.unique = detail::value_of(out.relative_gap) > uniqueness_tolerance;
    return out;
  } else {
    // Jets (file comment): eigendecomposition of the value matrix, then one Newton step in T.
    using RMatrix4 = Eigen::Matrix<R, 4, 4>;
    using RVector4 = Eigen::Matrix<R, 4, 1>;
    RMatrix4 M0;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) M0(r, c) = detail::value_of(M(r, c));
    const Eigen::SelfAdjointEigenSolver<RMatrix4> es(M0);  // eigenvalues ascending
    const RMatrix4 U = es.eigenvectors();
    const RVector4 lam0 = es.eigenvalues();
    const auto derivative_part = [](const T& x) { return x - T(detail::value_of(x)); };
    const Vector4 v0 = U.col(3).template cast<T>();
    const Vector4 Mv0 = M * v0;
    const T l1 = v0.dot(Mv0);
    const Vector4 res = Mv0 - v0 * l1;  // value ~0, derivative (I − v0 v0ᵀ) M' v0
    // B⁻¹ res through the eigenbasis: B u_k = (λ_k − λ1) u_k (k < 3), B v0 = v0.
    Vector4 corr = v0 * v0.dot(res);
    for (int k = 0; k < 3; ++k) {
      const R gap = lam0[k] - lam0[3];
      if (gap != 0) corr += U.col(k).template cast<T>() * (U.col(k).template cast<T>().dot(res) / gap);
    }
    Vector4 v = v0;
    for (int k = 0; k < 4; ++k) v[k] -= derivative_part(corr[k]);
    const Vector4 u2 = U.col(2).template cast<T>();
    // Values exactly those of the real path: the real normalization, plus T's derivatives.
    const RVector4 nr =
        UnitQuaternion<R>::normalized(Quaternion<R>::from_wxyz(U(0, 3), U(1, 3), U(2, 3), U(3, 3)))
            .coeffs_wxyz();
    const Vector4 nt = UnitQuaternion<T>::normalized(Quaternion<T>::from_wxyz(v[0], v[1], v[2], v[3])).coeffs_wxyz();
    Vector4 n;
    for (int k = 0; k < 4; ++k) n[k] = T(nr[k]) + derivative_part(nt[k]);
    ChordalMean<T> out{UnitQuaternion<T>::make_unchecked(Quaternion<T>::from_wxyz(n[0], n[1], n[2], n[3])).canonical(),
                       T(lam0[3]) + derivative_part(l1), T(lam0[2]) + derivative_part(u2.dot(M * u2)), T(0), false};
    out.relative_gap = mean_quotient(T(out.top_eigenvalue - out.second_eigenvalue), out.top_eigenvalue);
    out.unique = detail::value_of(out.relative_gap) > uniqueness_tolerance;
    return out;
  }
}

/// Options of karcher_mean.
template <typename T>
struct KarcherMeanOptions {
  /// The iteration stops when the step |δ| is at most this many radians. Default 64 eps
  /// (1.4e-14 rad for double): above the rounding floor of δ (a few eps times the spread).
  detail::real_t<T> tolerance = 64 * detail::eps<T>();
  /// Iteration cap (each iteration costs n Log/Exp and products).
  int max_iterations = 100;
};

/// The outcome of karcher_mean.
template <typename T>
struct KarcherMean {
  /// The geodesic mean (canonical, w >= 0): the last iterate, also when not converged.
  UnitQuaternion<T> q_mean;
  /// True when the step fell to options.tolerance within options.max_iterations.
  bool converged;
  /// Iterations done (>= 1: the chordal start is always refined at least once).
  int iterations;
  /// |δ| of the last iteration, radians.
  T last_step;
  /// The largest angle from q_mean to an input with positive weight, radians in [0, π]. Below
  /// π/2 the inputs lie in an open ball of radius π/2 about the mean, which guarantees that the
  /// geodesic mean is unique (file comment).
  T max_angle;
};

/// Weighted geodesic (Karcher) mean of rotations (file comment): minimizes Σ w_i θ_i², by
/// gradient descent from the chordal mean, with the stopping rule |δ| <= options.tolerance and
/// at most options.max_iterations iterations. Non-convergence is reported in the result
/// (converged = false, with the last step), not thrown: the last iterate is still a rotation
/// that lowers the cost. Inputs exactly π from an iterate have an ambiguous Log (two opposite
/// rotation vectors); the canonical one is used (CONVENTIONS §5) — such data are outside the
/// uniqueness ball anyway.
/// @throws as chordal_mean (weights and sizes), and invalid_input for options.max_iterations < 1
///   or a non-positive tolerance.
template <typename T>
KarcherMean<T> karcher_mean(const std::vector<UnitQuaternion<T>>& q, const std::vector<T>& weights = {},
                            const KarcherMeanOptions<T>& options = {}) {
  const char* who = "karcher_mean";
  const std::vector<T> w = detail::mean_weights(q.size(), weights, who);
  if (!(options.max_iterations >= 1))
    throw invalid_input(who, "options.max_iterations = " + std::to_string(options.max_iterations) +
                                 " must be at least 1");
  if (!(options.tolerance > 0))
    throw invalid_input(who, "options.tolerance = " + detail::fmt(options.tolerance) + " must be positive");
  using Vector3 = Eigen::Matrix<T, 3, 1>;
  T wsum = T(0);
  for (const T& wi : w) wsum += wi;
  using R = detail::real_t<T>;
  if constexpr (!std::is_same_v<T, R>) {
    // Jets (file comment): the real iteration on the values, then one Newton step in T.
    std::vector<UnitQuaternion<R>> q0(q.size());
    std::vector<R> w0(q.size());
    for (std::size_t i = 0; i < q.size(); ++i) {
      const Eigen::Matrix<T, 4, 1> c = q[i].coeffs_wxyz();
      q0[i] = UnitQuaternion<R>::make_unchecked(Quaternion<R>::from_wxyz(
          detail::value_of(c[0]), detail::value_of(c[1]), detail::value_of(c[2]), detail::value_of(c[3])));
      w0[i] = detail::value_of(w[i]);
    }
    KarcherMeanOptions<R> options0;
    options0.tolerance = options.tolerance;
    options0.max_iterations = options.max_iterations;
    const KarcherMean<R> r0 = karcher_mean(q0, w0, options0);
    const Eigen::Matrix<R, 4, 1> m0 = r0.q_mean.coeffs_wxyz();
    const UnitQuaternion<T> m = UnitQuaternion<T>::make_unchecked(Quaternion<T>::from_wxyz(T(m0[0]), T(m0[1]), T(m0[2]), T(m0[3])));
    const UnitQuaternion<T> inv = m.inverse();
    Vector3 delta = Vector3::Zero();
    Eigen::Matrix<R, 3, 3> A = Eigen::Matrix<R, 3, 3>::Zero();
    for (std::size_t i = 0; i < q.size(); ++i)
      if (w0[i] > 0) {
        const Vector3 phi = (inv * q[i]).to_rotation_vector();
        delta += phi * w[i];
        const Eigen::Matrix<R, 3, 1> phi0(detail::value_of(phi[0]), detail::value_of(phi[1]), detail::value_of(phi[2]));
        A += so3::left_jacobian_inverse(phi0) * w0[i];
      }
    delta /= wsum;
    A /= detail::value_of(wsum);
    Vector3 xi = A.inverse().template cast<T>() * delta;
    for (int k = 0; k < 3; ++k) xi[k] -= T(detail::value_of(xi[k]));  // keep the real value exactly
    KarcherMean<T> out{(m * UnitQuaternion<T>::from_rotation_vector(xi)).canonical(), r0.converged, r0.iterations,
                       T(r0.last_step), T(0)};
    for (std::size_t i = 0; i < q.size(); ++i)
      if (w0[i] > 0) {
        const T a = out.q_mean.angle_to(q[i]);
        if (detail::value_of(a) > detail::value_of(out.max_angle)) out.max_angle = a;
      }
    return out;
  }
  KarcherMean<T> out{chordal_mean(q, w).q_mean, false, 0, T(0), T(0)};
  for (int it = 1; it <= options.max_iterations; ++it) {
    const UnitQuaternion<T> inv = out.q_mean.inverse();
    Vector3 delta = Vector3::Zero();
    for (std::size_t i = 0; i < q.size(); ++i)
      if (detail::value_of(w[i]) > 0) delta += (inv * q[i]).to_rotation_vector() * w[i];
    delta /= wsum;
    out.q_mean = (out.q_mean * UnitQuaternion<T>::from_rotation_vector(delta)).canonical();
    out.iterations = it;
    out.last_step = delta.norm();
    if (detail::value_of(out.last_step) <= options.tolerance) {
      out.converged = true;
      break;
    }
  }
  for (std::size_t i = 0; i < q.size(); ++i)
    if (detail::value_of(w[i]) > 0) {
      const T a = out.q_mean.angle_to(q[i]);
      if (detail::value_of(a) > detail::value_of(out.max_angle)) out.max_angle = a;
    }
  return out;
}

}  // namespace rotkit
