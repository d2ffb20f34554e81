// rotkit kernels: integration on SO(3) (CONVENTIONS §3; derivation and measurements in
// docs/kinematics.md). Computed in the caller's scalar (the integrators are called per step
// with the caller's own ω(t); no wider type is involved).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross()

#include "precision.hpp"
#include "types.hpp"

namespace rotkit::detail {

/// dexp⁻¹ truncated after the θ² term, enough for a 4th-order RKMK step:
/// body (right) form w + ½ θ × w + (1/12) θ × (θ × w); fixed (left) form with −½.
template <typename T>
Vec3<T> dexpinv(const Vec3<T>& theta, const Vec3<T>& w, bool body) {
  const Vec3<T> tw = theta.cross(w);
  const T half = body ? T(0.5) : T(-0.5);
  return w + half * tw + theta.cross(tw) / T(12);
}

/// The RKMK4 increment θ = (h/6)(k1 + 2 k2 + 2 k3 + k4) of one step of length h, from the
/// angular velocity at t, t + h/2 and t + h (w_of_t returns it; it may check and throw), with
/// the stages pulled back through dexp⁻¹ (Munthe-Kaas 1999).
template <typename T, typename W>
Vec3<T> rkmk4_increment(W&& w_of_t, const T& t, const T& h, bool body) {
  const T h2 = h / T(2);
  const Vec3<T> k1 = w_of_t(t);
  const Vec3<T> k2 = dexpinv<T>(h2 * k1, w_of_t(t + h2), body);
  const Vec3<T> k3 = dexpinv<T>(h2 * k2, w_of_t(t + h2), body);
  const Vec3<T> k4 = dexpinv<T>(h * k3, w_of_t(t + h), body);
  return (h / T(6)) * (k1 + T(2) * k2 + T(2) * k3 + k4);
}

/// One Newton–Schulz step towards the orthogonal polar factor, X ← X (3I − XᵀX)/2: for X
/// within ~eps of SO(3) it removes the drift of a product to second order, so repeated
/// products keep max|XᵀX − I| at a few eps.
template <typename T>
Mat3<T> newton_schulz_step(const Mat3<T>& X) {
  const Mat3<T> XtX = X.transpose() * X;
  return X * (Mat3<T>::Identity() * T(1.5) - XtX * T(0.5));
}

}  // namespace rotkit::detail
