// Topological cleanup on tiny inline meshes (local meshes on the plane z = 0).
#include "mesher/surface/cleanup.h"

#include <gtest/gtest.h>

#include "tests/surface/analytic_faces.h"

namespace geode::test {
namespace {

using surface::LocalMesh;

Index add(LocalMesh& lm, double x, double y, bool fixed) {
  return lm.add({x, y, 0}, {0, 0, 1}, x, y, fixed ? lm.size() + 1000 : kNone);
}

Index live_quads(const LocalMesh& lm) {
  Index n = 0;
  for (const auto& q : lm.quads) n += q[0] != kNone;
  return n;
}

// A unit square split into two quads through a doublet node d at the centre:
// (0, 1, 2, d) and (2, 3, 0, d). Removal leaves the square as one quad.
TEST(Cleanup, RemovesADoublet) {
  LocalMesh lm;
  lm.face = 0;
  const Index a = add(lm, 0, 0, true), b = add(lm, 1, 0, true), c = add(lm, 1, 1, true),
              e = add(lm, 0, 1, true), d = add(lm, 0.5, 0.5, false);
  lm.quads = {{a, b, c, d}, {c, e, a, d}};
  std::vector<int> ideal(lm.size(), 2);
  const auto r = surface::cleanup_local_mesh(lm, ideal);
  EXPECT_EQ(r.doublets, 1);
  ASSERT_EQ(live_quads(lm), 1);
  for (const auto& q : lm.quads)
    if (q[0] != kNone) {
      EXPECT_EQ(std::count(q.begin(), q.end(), d), 0);
      EXPECT_GT(surface::local_quad_sj(lm, q), 0.99);
    }
}

// Two quads sharing an edge whose ends have too many quads: a 2 x 1 strip (0,1,4,3) (1,2,5,4)
// seen with boundary ideals asking for the other diagonal is swapped; a regular strip is left.
TEST(Cleanup, SwapsOnlyWhenValenceImproves) {
  LocalMesh lm;
  lm.face = 0;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 3; ++i) add(lm, i, j, true);
  lm.quads = {{0, 1, 4, 3}, {1, 2, 5, 4}};
  // Ideal valences of a 2 x 1 strip: corners 2, middle nodes 3. Nothing to gain.
  std::vector<int> ideal{2, 3, 2, 2, 3, 2};
  auto before = lm.quads;
  EXPECT_EQ(surface::cleanup_local_mesh(lm, ideal).swaps, 0);
  EXPECT_EQ(lm.quads, before);
  // Asking nodes 1 and 4 for valence 2 and nodes 0 and 5 (or 2 and 3) for 3 favours a swap, but
  // both alternative splits of this hexagon are degenerate rectangles' diagonals with a 180 degree
  // corner, so the quality guard refuses it.
  ideal = {3, 2, 2, 2, 2, 3};
  EXPECT_EQ(surface::cleanup_local_mesh(lm, ideal).swaps, 0);
  EXPECT_EQ(lm.quads, before);
}

}  // namespace
}  // namespace geode::test

namespace geode::test {
namespace {

// gmsh_part.step face 24's closure: a centre node m that fell back onto boundary vertex v, a folded
// quad (f, m, w, m) and two quads (m, v, x, w), (w, y, v, m) around it. The fold is deleted, m is
// then a doublet, and its removal leaves the one quad (v, x, w, y).
TEST(Cleanup, RemovesAFoldedQuadAndTheDoubletItLeaves) {
  LocalMesh lm;
  lm.face = 0;
  const Index y = add(lm, 0, 0, true), v = add(lm, 4, 0, true), x = add(lm, 3, 1.5, true),
              w = add(lm, 1, 1.5, true), m = add(lm, 4, 0, false), f = add(lm, 2, 0.7, false);
  lm.quads = {{m, v, x, w}, {w, y, v, m}, {f, m, w, m}};
  std::vector<int> ideal(lm.size(), 2);
  const auto r = surface::cleanup_local_mesh(lm, ideal);
  EXPECT_EQ(r.doublets, 2);  // the fold, then the doublet
  ASSERT_EQ(live_quads(lm), 1);
  for (const auto& q : lm.quads)
    if (q[0] != kNone) {
      std::array<Index, 4> s = q, want{y, v, x, w};
      std::sort(s.begin(), s.end());
      std::sort(want.begin(), want.end());
      EXPECT_EQ(s, want);
      EXPECT_GT(surface::local_quad_sj(lm, q), 0.5);
    }
}

}  // namespace
}  // namespace geode::test
