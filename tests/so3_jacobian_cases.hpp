// The Jacobians of rotkit/so3.hpp as maps δ ↦ tangent, shared by the finite-difference tests
// (tests/unit/test_so3.cpp, long double) and the autodiff tests (tests/jet/test_so3_jet.cpp,
// ceres::Jet): one definition of what each analytic Jacobian is the derivative of.
//
// Every Jacobian J of so3.hpp is the derivative at δ = 0 of a map g: R³ -> R³ written with the
// library's own operations (CONVENTIONS §5, the right/local convention of so3.hpp's file
// comment): for a group-valued f, g(δ) = Log(f(x)⁻¹ f(x ⊕ δ)); for a vector-valued f,
// g(δ) = f(x ⊕ δ). The maps are generic lambdas over the scalar S of δ, so the same map is
// evaluated in long double (finite differences) and on jets (autodiff).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <rotkit/so3.hpp>

namespace so3cases {

template <typename S>
using V3 = Eigen::Matrix<S, 3, 1>;

/// Exp in group type G (RotationMatrix or UnitQuaternion) with scalar S.
template <template <typename> class G, typename S>
G<S> Exp(const V3<S>& t) {
  if constexpr (std::is_same_v<G<S>, rotkit::RotationMatrix<S>>) {
    return rotkit::so3::exp_matrix(t);
  } else {
    return rotkit::so3::exp_quaternion(t);
  }
}

/// The test points: rotation vectors at random and at every branch threshold ± 1 ulp of the
/// angle (Exp kernel: θ = 1e-4; the Jacobians' series: θ = 1; Log kernel: |v| = 1e-4 w, i.e.
/// θ = 2 atan(1e-4), and the near-π regime w = 1e-6 |v|, i.e. θ = π − 2 atan(1e-6); and π − ulp,
/// π itself, 0 and a subnormal-scale angle).
inline std::vector<V3<double>> points() {
  std::vector<V3<double>> out;
  const V3<double> n = V3<double>(0.36, -0.48, 0.8);  // unit (0.36² + 0.48² + 0.8² = 1)
  const double pi = 3.14159265358979323846;
  const double thresholds[] = {1e-4, 1.0, 2 * std::atan(1e-4), pi - 2 * std::atan(1e-6)};
  for (const double t : thresholds)
    for (const double a : {std::nextafter(t, 0.0), t, std::nextafter(t, 4.0)}) out.push_back(a * n);
  out.push_back(std::nextafter(pi, 0.0) * n);
  out.push_back(std::nextafter(std::nextafter(pi, 0.0), 0.0) * V3<double>(1, 0, 0));
  out.push_back(V3<double>::Zero());
  out.push_back(1e-300 * n);
  out.push_back(1e-8 * n);
  out.push_back(0.5 * n);
  out.push_back(3.0 * n);
  // Random points, angles in (0, π).
  unsigned s = 12345;
  const auto uni = [&s] {
    s = s * 1103515245u + 12345u;
    return ((s >> 8) & 0xFFFFFF) / double(0x1000000);
  };
  for (int k = 0; k < 24; ++k) {
    V3<double> d(2 * uni() - 1, 2 * uni() - 1, 2 * uni() - 1);
    if (d.norm() < 0.1) continue;
    out.push_back(d.normalized() * (pi * (0.02 + 0.97 * uni())));
  }
  return out;
}

/// Calls visit(name, analytic J (double), map) for every Jacobian of so3.hpp at the point
/// τ (the group element x = Exp(τ) where one is needed), with y = Exp(σ) a second element and
/// p a point. The maps return V3<S> for a δ of scalar S.
template <template <typename> class G, typename Visit>
void for_each_jacobian(const V3<double>& tau, const V3<double>& sigma, const V3<double>& p, Visit&& visit) {
  namespace so3 = rotkit::so3;
  using M = Eigen::Matrix3d;
  const G<double> X = Exp<G>(tau), Y = Exp<G>(sigma);
  M A, B;

  // The four Jacobians of Exp (formulas in so3.hpp), each the derivative of its defining map.
  visit("right_jacobian", so3::right_jacobian(tau), [tau](const auto& d) {
    using S = typename std::decay_t<decltype(d)>::Scalar;
    const V3<S> t = tau.cast<S>();
    return so3::minus_right(Exp<G>(V3<S>(t + d)), Exp<G>(t));  // Log(Exp(τ)⁻¹ Exp(τ + δ))
  });
  visit("left_jacobian", so3::left_jacobian(tau), [tau](const auto& d) {
    using S = typename std::decay_t<decltype(d)>::Scalar;
    const V3<S> t = tau.cast<S>();
    return so3::minus_left(Exp<G>(V3<S>(t + d)), Exp<G>(t));  // Log(Exp(τ + δ) Exp(τ)⁻¹)
  });
  if (tau.norm() < 3.1) {  // the inverses' maps go through Log of τ ⊕ δ: keep them off π
    visit("right_jacobian_inverse", so3::right_jacobian_inverse(tau), [tau](const auto& d) {
      using S = typename std::decay_t<decltype(d)>::Scalar;
      const V3<S> t = tau.cast<S>();
      return so3::log(so3::compose(Exp<G>(t), Exp<G>(V3<S>(d))));  // Log(Exp(τ) Exp(δ))
    });
    visit("left_jacobian_inverse", so3::left_jacobian_inverse(tau), [tau](const auto& d) {
      using S = typename std::decay_t<decltype(d)>::Scalar;
      const V3<S> t = tau.cast<S>();
      return so3::log(so3::compose(Exp<G>(V3<S>(d)), Exp<G>(t)));  // Log(Exp(δ) Exp(τ))
    });
  }

  // Exp and Log with their optional outputs.
  if constexpr (std::is_same_v<G<double>, rotkit::RotationMatrix<double>>) {
    so3::exp_matrix(tau, &A);
  } else {
    so3::exp_quaternion(tau, &A);
  }
  visit("exp J_X_tau", A, [tau](const auto& d) {
    using S = typename std::decay_t<decltype(d)>::Scalar;
    const V3<S> t = tau.cast<S>();
    return so3::log(so3::compose(so3::inverse(Exp<G>(t)), Exp<G>(V3<S>(t + d))));
  });
  so3::log(X, &A);
  visit("log J_tau_X", A, [tau](const auto& d) {
    using S = typename std::decay_t<decltype(d)>::Scalar;
    return so3::log(so3::plus_right(Exp<G>(V3<S>(tau.cast<S>())), d));  // Log(X Exp(δ))
  });

  // compose, inverse, act.
  so3::compose(X, Y, &A, &B);
  const auto XY_delta = [tau, sigma](bool first) {
    return [tau, sigma, first](const auto& d) {
      using S = typename std::decay_t<decltype(d)>::Scalar;
      const G<S> x = Exp<G>(V3<S>(tau.cast<S>())), y = Exp<G>(V3<S>(sigma.cast<S>()));
      const G<S> moved = first ? so3::compose(so3::plus_right(x, d), y) : so3::compose(x, so3::plus_right(y, d));
      return so3::minus_right(moved, so3::compose(x, y));
    };
  };
  visit("compose J_XY_X", A, XY_delta(true));
  visit("compose J_XY_Y", B, XY_delta(false));
  so3::inverse(X, &A);
  visit("inverse J_Xinv_X", A, [tau](const auto& d) {
    using S = typename std::decay_t<decltype(d)>::Scalar;
    const G<S> x = Exp<G>(V3<S>(tau.cast<S>()));
    return so3::minus_right(so3::inverse(so3::plus_right(x, d)), so3::inverse(x));
  });
  so3::act(X, p, &A, &B);
  visit("act J_pA_X", A, [tau, p](const auto& d) {
    using S = typename std::decay_t<decltype(d)>::Scalar;
    return so3::act(so3::plus_right(Exp<G>(V3<S>(tau.cast<S>())), d), V3<S>(p.cast<S>()));
  });
  visit("act J_pA_p", B, [tau, p](const auto& d) {
    using S = typename std::decay_t<decltype(d)>::Scalar;
    return so3::act(Exp<G>(V3<S>(tau.cast<S>())), V3<S>(p.cast<S>() + d));
  });

  // ⊕ and ⊖, right and left: x = X, τ = σ (so x ⊕ σ is a generic element).
  so3::plus_right(X, sigma, &A, &B);
  visit("plus_right J_out_X", A, [tau, sigma](const auto& d) {
    using S = typename std::decay_t<decltype(d)>::Scalar;
    const G<S> x = Exp<G>(V3<S>(tau.cast<S>()));
    const V3<S> s = sigma.cast<S>();
    return so3::minus_right(so3::plus_right(so3::plus_right(x, d), s), so3::plus_right(x, s));
  });
  visit("plus_right J_out_tau", B, [tau, sigma](const auto& d) {
    using S = typename std::decay_t<decltype(d)>::Scalar;
    const G<S> x = Exp<G>(V3<S>(tau.cast<S>()));
    const V3<S> s = sigma.cast<S>();
    return so3::minus_right(so3::plus_right(x, V3<S>(s + d)), so3::plus_right(x, s));
  });
  so3::plus_left(X, sigma, &A, &B);
  visit("plus_left J_out_X", A, [tau, sigma](const auto& d) {
    using S = typename std::decay_t<decltype(d)>::Scalar;
    const G<S> x = Exp<G>(V3<S>(tau.cast<S>()));
    const V3<S> s = sigma.cast<S>();
    return so3::minus_right(so3::plus_left(so3::plus_right(x, d), s), so3::plus_left(x, s));
  });
  visit("plus_left J_out_tau", B, [tau, sigma](const auto& d) {
    using S = typename std::decay_t<decltype(d)>::Scalar;
    const G<S> x = Exp<G>(V3<S>(tau.cast<S>()));
    const V3<S> s = sigma.cast<S>();
    return so3::minus_right(so3::plus_left(x, V3<S>(s + d)), so3::plus_left(x, s));
  });
  // Y ⊖ X with Y = X ⊕ σ (right) or σ ⊕ X (left), so the difference is σ (|σ| < π).
  const G<double> Yr = so3::plus_right(X, sigma), Yl = so3::plus_left(X, sigma);
  so3::minus_right(Yr, X, &A, &B);
  visit("minus_right J_tau_Y", A, [tau, sigma](const auto& d) {
    using S = typename std::decay_t<decltype(d)>::Scalar;
    const G<S> x = Exp<G>(V3<S>(tau.cast<S>()));
    const G<S> y = so3::plus_right(x, V3<S>(sigma.cast<S>()));
    return so3::minus_right(so3::plus_right(y, d), x);
  });
  visit("minus_right J_tau_X", B, [tau, sigma](const auto& d) {
    using S = typename std::decay_t<decltype(d)>::Scalar;
    const G<S> x = Exp<G>(V3<S>(tau.cast<S>()));
    const G<S> y = so3::plus_right(x, V3<S>(sigma.cast<S>()));
    return so3::minus_right(y, so3::plus_right(x, d));
  });
  so3::minus_left(Yl, X, &A, &B);
  visit("minus_left J_tau_Y", A, [tau, sigma](const auto& d) {
    using S = typename std::decay_t<decltype(d)>::Scalar;
    const G<S> x = Exp<G>(V3<S>(tau.cast<S>()));
    const G<S> y = so3::plus_left(x, V3<S>(sigma.cast<S>()));
    return so3::minus_left(so3::plus_right(y, d), x);
  });
  visit("minus_left J_tau_X", B, [tau, sigma](const auto& d) {
    using S = typename std::decay_t<decltype(d)>::Scalar;
    const G<S> x = Exp<G>(V3<S>(tau.cast<S>()));
    const G<S> y = so3::plus_left(x, V3<S>(sigma.cast<S>()));
    return so3::minus_left(y, so3::plus_right(x, d));
  });
}

}  // namespace so3cases
