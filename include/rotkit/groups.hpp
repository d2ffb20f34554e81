// rotkit — the finite rotation groups of 3-D space (the proper point groups) and the reduction
// of a rotation by them: the cyclic group C_n (n rotations about one axis), the dihedral group
// D_n (C_n and n half turns about axes perpendicular to it), and the rotation groups of the
// tetrahedron (T, 12), the octahedron/cube (O, 24) and the icosahedron/dodecahedron (I, 60).
// The same sets as scipy's Rotation.create_group (which the Python module's create_group
// returns), each element a canonical unit quaternion (CONVENTIONS §4: w >= 0, and where w = 0
// the first non-zero of x, y, z positive).
//
// Conventions: docs/CONVENTIONS.md §1 (active rotations) and §4 (quaternions).
//
// Construction:
//   C_n about the main axis e (x, y or z): q_k = (cos(πk/n), sin(πk/n) e), k = 0 … n − 1, with
//       k > n/2 written as k − n (the canonical sign); the half angle is evaluated as
//       sin(π m/(2n)) of an exact integer m in [0, n], so the exact values (0, ±1 at a half turn)
//       are exact and small components keep their relative accuracy.
//   D_n: C_n followed by the half turns about u_k = cos(πk/n) e' + sin(πk/n) e'' (k = 0 … n − 1),
//       where (e', e'', e) is (x, y, z) cyclically permuted so that e is the main axis.
//   T, O, I: the closure of two generators (T: the half turn about z and the 120° turn about
//       (1, 1, 1); O: the quarter turn about z and the same 120° turn; I: the 72° turn about
//       (φ, 0, 1), φ the golden ratio, and the same 120° turn), breadth first; components below
//       1e-14 (exact zeros of these groups, left as rounding by the products) are set to 0.
// Cost: C_n and D_n O(n) time, no work beyond writing the output; T, O, I at most 60 × 2
// products and a search among at most 60 elements each.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "errors.hpp"
#include "quaternion.hpp"

namespace rotkit {

/// The kinds of rotation point group (groups.hpp).
enum class PointGroup { cyclic, dihedral, tetrahedral, octahedral, icosahedral };

/// The largest order n accepted for C_n and D_n: their 2n quaternions of four doubles must fit
/// in memory addressable by std::ptrdiff_t.
inline constexpr std::size_t max_point_group_order = static_cast<std::size_t>(PTRDIFF_MAX) / 64;

namespace detail {

/// sin(π m / d) for integers 0 <= m <= d/2 (d > 0): an angle in [0, π/2], exact at 0 and π/2.
inline double sin_pi_ratio(std::size_t m, std::size_t d) {
  if (m == 0) return 0;
  if (2 * m == d) return 1;
  return std::sin(3.14159265358979323846 * (static_cast<double>(m) / static_cast<double>(d)));
}

/// (x, y, z) given for the main axis z, moved to `axis` (0, 1, 2) by the cyclic permutation.
inline Eigen::Vector3d on_main_axis(const Eigen::Vector3d& v, int axis) {
  if (axis == 0) return {v[2], v[0], v[1]};
  if (axis == 1) return {v[1], v[2], v[0]};
  return v;
}

/// The canonical sign of q (CONVENTIONS §4) with exact-zero snapping of |c| < 1e-14 (closure).
inline UnitQuaternion<double> canonical_snapped(const UnitQuaternion<double>& q) {
  Eigen::Vector4d c = q.coeffs_wxyz();
  for (int k = 0; k < 4; ++k)
    if (std::fabs(c[k]) < 1e-14) c[k] = 0;
  for (int k = 0; k < 4; ++k)
    if (c[k] != 0) {
      if (c[k] < 0) c = -c;
      break;
    }
  return UnitQuaternion<double>::make_unchecked(Quaternion<double>::from_wxyz(c[0], c[1], c[2], c[3]));
}

/// The closure of the generators under the Hamilton product, breadth first from the identity.
inline std::vector<UnitQuaternion<double>> group_closure(const std::vector<UnitQuaternion<double>>& generators) {
  std::vector<UnitQuaternion<double>> elements{UnitQuaternion<double>()};
  std::size_t begin = 0;
  while (begin < elements.size()) {
    const std::size_t end = elements.size();
    for (std::size_t i = begin; i < end; ++i)
      for (const auto& g : generators) {
        const UnitQuaternion<double> p = canonical_snapped(elements[i] * g);
        bool seen = false;
        for (const auto& e : elements)
          if (std::fabs(e.coeffs_wxyz().dot(p.coeffs_wxyz())) > 1 - 1e-9) {
            seen = true;
            break;
          }
        if (!seen) elements.push_back(p);
      }
    begin = end;
  }
  return elements;
}

inline UnitQuaternion<double> turn(const Eigen::Vector3d& axis, double angle) {
  const Eigen::Vector3d n = axis.normalized();
  const double s = std::sin(angle / 2);
  return UnitQuaternion<double>::normalized(Quaternion<double>::from_wxyz(std::cos(angle / 2), s * n[0], s * n[1], s * n[2]));
}

}  // namespace detail

/// The elements of a rotation point group as canonical unit quaternions (file comment for the
/// construction and the order): C_n (n elements) or D_n (2n) with the n-fold axis along
/// coordinate axis `axis` (0 = x, 1 = y, 2 = z), or T (12), O (24), I (60), for which n and
/// axis are ignored (their axes are fixed: scipy's orientation).
/// @param n the order of C_n / D_n, 1 <= n <= max_point_group_order.
/// @throws invalid_input for n outside that range (C_n, D_n) or an axis other than 0, 1, 2.
inline std::vector<UnitQuaternion<double>> point_group(PointGroup group, std::size_t n = 1, int axis = 2) {
  using Vector3 = Eigen::Vector3d;
  if (group == PointGroup::cyclic || group == PointGroup::dihedral) {
    if (n < 1 || n > max_point_group_order)
      throw invalid_input("point_group", "the order n = " + std::to_string(n) + " of C_n / D_n must be from 1 to " +
                                             std::to_string(max_point_group_order));
    if (axis < 0 || axis > 2)
      throw invalid_input("point_group", "axis must be 0 (x), 1 (y) or 2 (z), got " + std::to_string(axis));
    std::vector<UnitQuaternion<double>> out;
    out.reserve(group == PointGroup::dihedral ? 2 * n : n);
    const Vector3 e = detail::on_main_axis(Vector3(0, 0, 1), axis);
    for (std::size_t k = 0; k < n; ++k) {
      // Half angle πk/n, or π(k − n)/n past the half turn (w >= 0); cos(πj/n) = sin(π(n − 2j)/(2n)).
      const bool past = 2 * k > n;
      const std::size_t j = past ? n - k : k;  // |k − n| or k, in [0, n/2]
      const double c = detail::sin_pi_ratio(n - 2 * j, 2 * n);
      const double s = (past ? -1.0 : 1.0) * detail::sin_pi_ratio(j, n);
      out.push_back(UnitQuaternion<double>::make_unchecked(
          Quaternion<double>::from_wxyz(c, s * e[0], s * e[1], s * e[2])));
    }
    if (group == PointGroup::dihedral) {
      for (std::size_t k = 0; k < n; ++k) {
        // u_k = (cos(πk/n), sin(πk/n), 0): for k > n/2 the cosine is −sin(π(2k − n)/(2n)).
        const bool past = 2 * k > n;
        const double cx = past ? -detail::sin_pi_ratio(2 * k - n, 2 * n) : detail::sin_pi_ratio(n - 2 * k, 2 * n);
        const double sy = detail::sin_pi_ratio(past ? n - k : k, n);
        Vector3 u = detail::on_main_axis(Vector3(cx, sy, 0), axis);
        // Canonical for w = 0: the first non-zero of x, y, z positive.
        for (int m = 0; m < 3; ++m)
          if (u[m] != 0) {
            if (u[m] < 0) u = -u;
            break;
          }
        out.push_back(UnitQuaternion<double>::make_unchecked(Quaternion<double>::from_wxyz(0, u[0], u[1], u[2])));
      }
    }
    return out;
  }
  const double pi = 3.14159265358979323846;
  const UnitQuaternion<double> third = detail::turn(Vector3(1, 1, 1), 2 * pi / 3);
  if (group == PointGroup::tetrahedral) return detail::group_closure({detail::turn(Vector3(0, 0, 1), pi), third});
  if (group == PointGroup::octahedral) return detail::group_closure({detail::turn(Vector3(0, 0, 1), pi / 2), third});
  const double phi = (1 + std::sqrt(5.0)) / 2;
  return detail::group_closure({detail::turn(Vector3(phi, 0, 1), 2 * pi / 5), third});
}

/// The result of reduce_by_groups: q = l · p · r and the indices of l and r.
template <typename T>
struct GroupReduction {
  UnitQuaternion<T> q;
  std::size_t left = 0, right = 0;
};

/// The reduction of p by two rotation groups (scipy's Rotation.reduce): among all l_i · p · r_k
/// (l_i from `left`, r_k from `right`, each a list of unit quaternions; an empty list stands
/// for the identity alone) the one of smallest rotation angle, i.e. of largest |w|, the first
/// such (i, k) in the order i, then k, on ties. O(|left| |right|) products, no storage beyond
/// the result.
template <typename T>
GroupReduction<T> reduce_by_groups(const std::vector<UnitQuaternion<T>>& left, const UnitQuaternion<T>& p,
                                   const std::vector<UnitQuaternion<T>>& right) {
  GroupReduction<T> best;
  const UnitQuaternion<T> one;
  const std::size_t nl = left.empty() ? 1 : left.size(), nr = right.empty() ? 1 : right.size();
  T best_w(-1);
  for (std::size_t i = 0; i < nl; ++i) {
    const UnitQuaternion<T> lp = (left.empty() ? one : left[i]) * p;
    for (std::size_t k = 0; k < nr; ++k) {
      const UnitQuaternion<T> q = lp * (right.empty() ? one : right[k]);
      using std::abs;
      const T w = abs(q.w());
      if (w > best_w) {
        best_w = w;
        best = {q, i, k};
      }
    }
  }
  return best;
}

}  // namespace rotkit
