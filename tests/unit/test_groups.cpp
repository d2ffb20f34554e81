// Rotation point groups and the reduction by them (groups.hpp; CONVENTIONS §4 for the canonical
// sign): the sizes, closure under the product, the exact values where the group has them, the
// canonical sign of every element, and reduce_by_groups against a brute-force search.
#include <gtest/gtest.h>

#include <cmath>
#include <rotkit/groups.hpp>
#include <rotkit/rotkit.hpp>

#include "reference.hpp"

namespace {

using rotkit::PointGroup;
using rotkit::UnitQuaterniond;
using ref::ld;

bool contains_rotation(const std::vector<UnitQuaterniond>& g, const UnitQuaterniond& q) {
  for (const auto& e : g)
    if (std::fabs(e.coeffs_wxyz().dot(q.coeffs_wxyz())) > 1 - 1e-12) return true;
  return false;
}

void expect_canonical(const UnitQuaterniond& q) {
  const Eigen::Vector4d c = q.coeffs_wxyz();
  EXPECT_LE(std::fabs(c.norm() - 1), 2 * ref::eps);
  for (int k = 0; k < 4; ++k)
    if (c[k] != 0) {
      EXPECT_GT(c[k], 0) << c.transpose();
      break;
    }
}

TEST(PointGroup, SizesClosureAndCanonicalSign) {
  struct Case {
    PointGroup g;
    std::size_t n;
    std::size_t size;
  };
  const Case cases[] = {{PointGroup::cyclic, 1, 1},   {PointGroup::cyclic, 2, 2},    {PointGroup::cyclic, 7, 7},
                        {PointGroup::cyclic, 12, 12}, {PointGroup::dihedral, 1, 2},  {PointGroup::dihedral, 2, 4},
                        {PointGroup::dihedral, 5, 10}, {PointGroup::dihedral, 6, 12}, {PointGroup::tetrahedral, 1, 12},
                        {PointGroup::octahedral, 1, 24}, {PointGroup::icosahedral, 1, 60}};
  for (const Case& c : cases)
    for (int axis = 0; axis < 3; ++axis) {
      const auto g = rotkit::point_group(c.g, c.n, axis);
      ASSERT_EQ(g.size(), c.size);
      for (const auto& a : g) {
        expect_canonical(a);
        for (const auto& b : g) EXPECT_TRUE(contains_rotation(g, a * b));  // a group: closed
      }
      for (std::size_t i = 0; i < g.size(); ++i)  // distinct
        for (std::size_t j = 0; j < i; ++j)
          EXPECT_LT(std::fabs(g[i].coeffs_wxyz().dot(g[j].coeffs_wxyz())), 1 - 1e-9);
    }
}

// C_n about each axis: exactly (cos(πk/n), sin(πk/n) e) with k > n/2 as k − n, exact zeros off
// the axis and an exact half turn; large n in O(n).
TEST(PointGroup, CyclicValuesAreExactWhereExact) {
  for (const std::size_t n : {2u, 3u, 4u, 6u, 1000u, 1000000u})
    for (int axis = 0; axis < 3; ++axis) {
      const auto g = rotkit::point_group(PointGroup::cyclic, n, axis);
      for (std::size_t k = 0; k < n; k += (n > 1000 ? 997 : 1)) {
        const ld j = 2 * k > n ? static_cast<ld>(k) - static_cast<ld>(n) : static_cast<ld>(k);
        const ld half = ref::pi * j / static_cast<ld>(n);
        const Eigen::Vector4d c = g[k].coeffs_wxyz();
        EXPECT_LE(std::fabs(c[0] - std::cos(half)), ref::eps) << n << " " << k;
        EXPECT_LE(std::fabs(c[1 + axis] - std::sin(half)), ref::eps) << n << " " << k;
        for (int m = 0; m < 3; ++m) {
          if (m != axis) {
            EXPECT_EQ(c[1 + m], 0);
          }
        }
      }
      if (n % 2 == 0) {
        const Eigen::Vector4d half_turn = g[n / 2].coeffs_wxyz();
        EXPECT_EQ(half_turn, Eigen::Vector4d::Unit(1 + axis));
      }
    }
}

TEST(PointGroup, BadArguments) {
  const auto msg = ref::thrown_message<rotkit::invalid_input>([] { rotkit::point_group(PointGroup::cyclic, 0, 2); });
  EXPECT_TRUE(ref::contains(msg, "rotkit::point_group: the order n = 0 of C_n / D_n must be from 1 to ")) << msg;
  EXPECT_THROW(rotkit::point_group(PointGroup::dihedral, rotkit::max_point_group_order + 1, 2), rotkit::invalid_input);
  EXPECT_THROW(rotkit::point_group(PointGroup::cyclic, 3, 3), rotkit::invalid_input);
  EXPECT_THROW(rotkit::point_group(PointGroup::cyclic, 3, -1), rotkit::invalid_input);
}

// reduce_by_groups is the brute-force argmax of |w| over l · p · r, first (i, k) on ties.
TEST(PointGroup, ReduceIsTheSmallestAngleOfTheDoubleCoset) {
  ref::Rng rng(77);
  const auto O = rotkit::point_group(PointGroup::octahedral);
  const auto D3 = rotkit::point_group(PointGroup::dihedral, 3, 0);
  for (int t = 0; t < 200; ++t) {
    const ref::Vec4 v = rng.quat();
    const UnitQuaterniond p = UnitQuaterniond::normalized(rotkit::Quaterniond::from_wxyz(
        static_cast<double>(v[0]), static_cast<double>(v[1]), static_cast<double>(v[2]), static_cast<double>(v[3])));
    for (const auto* L : {&O, &D3})
      for (const auto* R : {&O, &D3}) {
        const auto r = rotkit::reduce_by_groups(*L, p, *R);
        double best = -1;
        std::size_t bi = 0, bk = 0;
        for (std::size_t i = 0; i < L->size(); ++i)
          for (std::size_t k = 0; k < R->size(); ++k) {
            const double w = std::fabs(((*L)[i] * p * (*R)[k]).w());
            if (w > best) {
              best = w;
              bi = i;
              bk = k;
            }
          }
        EXPECT_EQ(r.left, bi);
        EXPECT_EQ(r.right, bk);
        EXPECT_EQ(std::fabs(r.q.w()), best);
      }
    // An empty side is the identity alone.
    const auto one_sided = rotkit::reduce_by_groups({}, p, O);
    EXPECT_EQ(one_sided.left, 0u);
    EXPECT_GE(std::fabs(one_sided.q.w()), std::fabs(p.w()));
  }
}

}  // namespace
