// rotkit kernels: Euler-angle rates <-> angular velocity, every sequence, both frames
// (CONVENTIONS §3; the derivation is in the comment of include/rotkit/euler_rates.hpp).
//
// With R = P1(t1) P2(t2) P3(t3) in multiplication order,
//   w_B = P3ᵀP2ᵀ e1 ṫ1 + P3ᵀ e2 ṫ2 + e3 ṫ3,      w_A = e1 ṫ1 + P1 e2 ṫ2 + P1P2 e3 ṫ3;
// the columns of E are these vectors placed in the column of the angle they multiply.
// Computed in the caller's scalar (compute_plain).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross()
#include <type_traits>

#include "../numeric.hpp"
#include "axis.hpp"
#include "euler.hpp"
#include "types.hpp"

namespace rotkit::detail {

/// The three factors P1 P2 P3 of an Euler sequence in multiplication order: axes and which
/// user angle each one takes.
struct EulerFactors {
  int axis[3];
  int angle_index[3];
};

inline EulerFactors euler_factors(const EulerAxes& s) {
  EulerFactors f{};
  for (int k = 0; k < 3; ++k) {
    const int n = s.intrinsic ? k : 2 - k;
    f.axis[k] = s.axis[n];
    f.angle_index[k] = n;
  }
  return f;
}

/// Columns of E (in multiplication order) and, if rates are given, of Ė.
template <typename T>
struct RateColumns {
  Vec3<T> c[3];   // the vector multiplying ṫ_k
  Vec3<T> dc[3];  // its time derivative (only if rates were given)
};

template <typename T>
RateColumns<T> rate_columns(const EulerFactors& f, const Vec3<T>& angles, const Vec3<T>* rates, bool fixed_frame) {
  RateColumns<T> out;
  T t[3], td[3];
  for (int k = 0; k < 3; ++k) {
    t[k] = angles[f.angle_index[k]];
    td[k] = rates ? (*rates)[f.angle_index[k]] : T(0);
  }
  const Vec3<T> e1 = axis_unit<T>(f.axis[0]), e2 = axis_unit<T>(f.axis[1]), e3 = axis_unit<T>(f.axis[2]);
  if (fixed_frame) {
    // w_A = e1 ṫ1 + P1 e2 ṫ2 + P1 P2 e3 ṫ3.
    const Mat3<T> P1 = axis_matrix<T>(f.axis[0], t[0]);
    const Mat3<T> P2 = axis_matrix<T>(f.axis[1], t[1]);
    out.c[0] = e1;
    out.c[1] = P1 * e2;
    out.c[2] = P1 * (P2 * e3);
    if (rates) {
      // d/dt (P1 x) = (e1 ṫ1) × P1 x; d/dt (P1 P2 x) = (e1 ṫ1 + P1 e2 ṫ2) × P1 P2 x.
      out.dc[0] = Vec3<T>::Zero();
      out.dc[1] = (e1 * td[0]).cross(out.c[1]);
      out.dc[2] = (e1 * td[0] + out.c[1] * td[1]).cross(out.c[2]);
    }
  } else {
    // w_B = P3ᵀ P2ᵀ e1 ṫ1 + P3ᵀ e2 ṫ2 + e3 ṫ3.
    const Mat3<T> P2 = axis_matrix<T>(f.axis[1], t[1]);
    const Mat3<T> P3 = axis_matrix<T>(f.axis[2], t[2]);
    out.c[2] = e3;
    out.c[1] = P3.transpose() * e2;
    out.c[0] = P3.transpose() * (P2.transpose() * e1);
    if (rates) {
      // d/dt (P3ᵀ x) = −(e3 ṫ3) × P3ᵀ x; d/dt ((P2 P3)ᵀ x) = −(P3ᵀ e2 ṫ2 + e3 ṫ3) × (P2 P3)ᵀ x.
      out.dc[2] = Vec3<T>::Zero();
      out.dc[1] = -(e3 * td[2]).cross(out.c[1]);
      out.dc[0] = -(out.c[1] * td[1] + e3 * td[2]).cross(out.c[0]);
    }
  }
  return out;
}

template <typename T>
Mat3<T> place_columns(const EulerFactors& f, const Vec3<T> (&c)[3]) {
  Mat3<T> E;
  for (int k = 0; k < 3; ++k) E.col(f.angle_index[k]) = c[k];
  return E;
}

/// E(Θ) with w = E(Θ) Θ̇, for w in the fixed frame or the body frame.
template <typename T>
Mat3<T> euler_rate_matrix(const EulerAxes& seq, const Vec3<T>& angles, bool fixed_frame) {
  const EulerFactors f = euler_factors(seq);
  return place_columns<T>(f, rate_columns<T>(f, angles, nullptr, fixed_frame).c);
}

/// Ė = dE/dt along angles Θ with rates Θ̇.
template <typename T>
Mat3<T> euler_rate_matrix_derivative(const EulerAxes& seq, const Vec3<T>& angles, const Vec3<T>& rates,
                                     bool fixed_frame) {
  const EulerFactors f = euler_factors(seq);
  return place_columns<T>(f, rate_columns<T>(f, angles, &rates, fixed_frame).dc);
}

/// E⁻¹ from the columns: the rows of the inverse are (c1 × c2, c2 × c0, c0 × c1) / det.
template <typename T>
Mat3<T> inverse_from_columns(const Mat3<T>& E) {
  const Vec3<T> r0 = E.col(1).cross(E.col(2)), r1 = E.col(2).cross(E.col(0)), r2 = E.col(0).cross(E.col(1));
  const T det = E.col(0).dot(r0);
  Mat3<T> inv;
  inv.row(0) = r0.transpose() / det;
  inv.row(1) = r1.transpose() / det;
  inv.row(2) = r2.transpose() / det;
  return inv;
}

/// Outcome of the inverse rate map E⁻¹ rhs.
enum class RateStatus {
  ok,
  singular,  ///< the middle angle is within the tolerance of gimbal lock
  overflow,  ///< away from the lock, but the result overflows the scalar type
};

template <typename T>
struct RateSolve {
  RateStatus status = RateStatus::singular;
  Vec3<T> value = Vec3<T>::Zero();  ///< the solution when ok; zero otherwise (never inf/NaN)
  T lock_distance{0};
};

template <typename T, typename W>
RateSolve<T> narrow(const RateSolve<W>& r) {
  static_assert(std::is_same_v<T, W>, "the rate maps are computed in the caller's scalar");
  return r;
}

/// Θ̇ = E(Θ)⁻¹ rhs, refused within `tol` (radians) of gimbal lock and where it overflows.
template <typename T>
RateSolve<T> euler_rates_solve(const EulerAxes& seq, const Vec3<T>& angles, const Vec3<T>& rhs, bool fixed_frame,
                               real_t<T> tol) {
  RateSolve<T> r;
  r.lock_distance = euler_lock_distance<T>(seq.axis[0] == seq.axis[2], angles[1]);
  if (value_of(r.lock_distance) <= tol) return r;
  const Vec3<T> v = inverse_from_columns<T>(euler_rate_matrix<T>(seq, angles, fixed_frame)) * rhs;
  for (int i = 0; i < 3; ++i) {
    if (!is_finite(v[i])) {  // overflow for huge inputs: refused too, never inf/NaN
      r.status = RateStatus::overflow;
      return r;
    }
  }
  r.value = v;
  r.status = RateStatus::ok;
  return r;
}

}  // namespace rotkit::detail
