// rotkit kernels: rotation matrices — the nearest rotation (orthogonal polar factor,
// CONVENTIONS §6), power-of-two scaling to the unit range, and the angle between two rotations.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/SVD>

#include "../numeric.hpp"
#include "norm.hpp"
#include "types.hpp"

namespace rotkit::detail {

/// M / 2^e with the largest |entry| of M in [0.5, 1) (exact); e = 0 for a zero matrix.
/// `max_abs` receives the largest |entry| (0 for a zero matrix, NaN-free for finite M).
template <typename T>
Mat3<T> scaled_to_unit_max(const Mat3<T>& M, int& e, real_t<T>* max_abs = nullptr) {
  real_t<T> m = 0;
  for (int i = 0; i < 9; ++i) m = std::fmax(m, std::fabs(value_of(M(i))));
  if (max_abs) *max_abs = m;
  e = 0;
  if (m > 0) std::frexp(m, &e);
  Mat3<T> Ms;
  for (int i = 0; i < 9; ++i) Ms(i) = times_pow2(M(i), -e);
  return Ms;
}

/// How far a finite M is from a rotation: max|MᵀM − I|, det M and its sign, computed on M
/// scaled to unit max (exact) and scaled back, so nothing overflows or underflows in the
/// intermediate products: the results saturate to ±Inf or round towards 0 only at the end,
/// never NaN, and the sign is that of the scaled determinant (always right). Scaling by
/// powers of two is exact in the normal range, so near a rotation these are bit for bit the
/// unscaled MᵀM and det M. In the caller's scalar (compute_plain).
template <typename T>
struct Defect {
  T orthonormality{0};
  T determinant{1};
  int determinant_sign = 1;
};

template <typename T, typename W>
Defect<T> narrow(const Defect<W>& d) {
  return {T(d.orthonormality), T(d.determinant), d.determinant_sign};
}

template <typename T>
Defect<T> rotation_defect(const Mat3<T>& M) {
  Defect<T> d;
  // Entries within 2^±400 (every matrix near a rotation): the products neither overflow nor
  // lose anything that could change a rounding, so the unscaled MᵀM and det M are bit for bit
  // the scaled ones, without the 28 calls of ldexp/frexp the scaling costs.
  real_t<T> m = 0;
  for (int i = 0; i < 9; ++i) m = std::fmax(m, std::fabs(value_of(M(i))));
  int e = 0;
  const bool in_range = m >= 0x1p-400 && m <= 0x1p400;
  const Mat3<T> Ms = in_range ? M : scaled_to_unit_max<T>(M, e);
  const Mat3<T> G = Ms.transpose() * Ms;
  Mat3<T> D = G;
  if (!in_range)
    for (int i = 0; i < 9; ++i) D(i) = times_pow2(G(i), 2 * e);
  d.orthonormality = (D - Mat3<T>::Identity()).cwiseAbs().maxCoeff();
  const T det_s = Ms.determinant();
  const auto sv = value_of(det_s);
  d.determinant_sign = sv > 0 ? 1 : sv < 0 ? -1 : 0;
  d.determinant = in_range ? det_s : times_pow2(det_s, 3 * e);
  return d;
}

/// Angular distance (radians, in [0, π]) between rotations A and B: the angle of M = AᵀB,
/// atan2(‖vee(M − Mᵀ)‖/2, (tr M − 1)/2), accurate at every angle.
template <typename T>
T matrix_angle_between(const Mat3<T>& A, const Mat3<T>& B) {
  using std::atan2;
  const Mat3<T> M = A.transpose() * B;
  const T sx = M(2, 1) - M(1, 2), sy = M(0, 2) - M(2, 0), sz = M(1, 0) - M(0, 1);
  const T s = norm3(sx, sy, sz) / T(2);
  const T c = (M(0, 0) + M(1, 1) + M(2, 2) - T(1)) / T(2);
  return atan2(s, c);
}

/// Why a polar factor is not a rotation.
enum class PolarStatus { ok, rank_deficient, reflection };

/// The orthogonal polar factor Q = U Vᵀ of M = U Σ Vᵀ, the singular values Σ, and whether Q
/// is the nearest *rotation*.
template <typename T>
struct PolarResult {
  PolarStatus status = PolarStatus::ok;
  Mat3<T> Q = Mat3<T>::Zero();
  Vec3<T> singular_values = Vec3<T>::Zero();
};

template <typename T, typename W>
PolarResult<T> narrow(const PolarResult<W>& p) {
  PolarResult<T> out;
  out.status = p.status;
  out.Q = narrow<T>(p.Q);
  out.singular_values = narrow<T>(p.singular_values);
  return out;
}

/// One Björck step Q (I + E/2), E = I − QᵀQ, for a Q that is orthogonal to within a few eps:
/// it moves Q to the orthogonal polar factor of itself, with a defect of O(‖E‖²) plus the
/// final rounding. U Vᵀ from Jacobi factors computed in double is up to ~19 eps from
/// orthonormal (measured over 2·10⁵ perturbed rotations); E is formed from exact products
/// (dd_prod) so that its own rounding, of the size of E itself in plain arithmetic, does not
/// come back in: the result is within 1 eps (measured: 0.83 eps, same inputs).
template <typename T>
Mat3<T> orthonormality_refined(const Mat3<T>& Q) {
  Mat3<T> half_E;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i <= j; ++i) {
      DD<T> g = dd_prod(Q(0, i), Q(0, j));
      g = dd_add(g, dd_prod(Q(1, i), Q(1, j)));
      g = dd_add(g, dd_prod(Q(2, i), Q(2, j)));
      if (i == j) g = dd_add(g, T(-1));  // exact for g.hi near 1 (Sterbenz)
      half_E(i, j) = half_E(j, i) = -(g.hi + g.lo) / T(2);
    }
  return Q + Q * half_E;
}

/// Nearest rotation to a finite M scaled to unit max (scaled_to_unit_max). Rank-deficient
/// when σ3 <= rank_tol · σ1, the singular values being compared as rounded to the caller's
/// real type R (so the verdict does not depend on the working type); a reflection when
/// det U · det V < 0, which is reliable where det M (of size σ1σ2σ3) is below its rounding
/// error. Called through compute<T>: in double the product of the two Jacobi factors ends up
/// to 1.7e-15 from the polar factor.
template <typename R, typename T>
PolarResult<T> polar_factor(const Mat3<T>& Ms, R rank_tol) {
  PolarResult<T> out;
  Eigen::JacobiSVD<Mat3<T>> svd(Ms, Eigen::ComputeFullU | Eigen::ComputeFullV);
  // Eigen's early return for non-finite input leaves the singular values unset, which
  // g++ -O2 reports as maybe-uninitialized; Ms is finite here, so copy them explicitly.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
  out.singular_values = svd.singularValues();
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
  const Vec3<T>& sv = out.singular_values;
  if (static_cast<R>(value_of(sv[2])) <= rank_tol * static_cast<R>(value_of(sv[0]))) {
    out.status = PolarStatus::rank_deficient;
    return out;
  }
  out.Q = orthonormality_refined(Mat3<T>(svd.matrixU() * svd.matrixV().transpose()));
  if (value_of(out.Q.determinant()) < 0) out.status = PolarStatus::reflection;
  return out;
}

}  // namespace rotkit::detail
