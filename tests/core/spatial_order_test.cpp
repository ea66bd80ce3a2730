#include "mesher/core/spatial_order.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace geode {
namespace {

TEST(SpatialOrder, MortonOrderIsAPermutationAlongTheZCurve) {
  // A 4 x 4 x 4 lattice listed backwards: the Z curve visits the octant at the origin first, and
  // within it the corner (0, 0, 0), then (1, 0, 0), (0, 1, 0), (1, 1, 0), (0, 0, 1).
  std::vector<Vec3> p;
  for (int k = 3; k >= 0; --k)
    for (int j = 3; j >= 0; --j)
      for (int i = 3; i >= 0; --i) p.emplace_back(i, j, k);
  const std::vector<Index> o = morton_order(p);
  std::vector<Index> s = o;
  std::sort(s.begin(), s.end());
  for (Index i = 0; i < static_cast<Index>(s.size()); ++i) EXPECT_EQ(s[i], i);
  const Vec3 first[5] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 0, 1}};
  for (int k = 0; k < 5; ++k) EXPECT_EQ(p[o[k]], first[k]);
  for (int k = 0; k < 8; ++k) EXPECT_LE(p[o[k]].maxCoeff(), 1.0);  // the first octant, whole
}

TEST(SpatialOrder, EqualPointsKeepTheirIndexOrder) {
  const std::vector<Vec3> p = {{1, 1, 1}, {0, 0, 0}, {1, 1, 1}, {0, 0, 0}};
  EXPECT_EQ(morton_order(p), (std::vector<Index>{1, 3, 0, 2}));
  EXPECT_TRUE(morton_order({}).empty());
}

}  // namespace
}  // namespace geode
