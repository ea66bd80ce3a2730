// front_clear() and quads_clear_at() (pave_front.h) against a long front edge: a front whose one
// edge is many times longer than its others (a coarse front meeting a fine one, as1_assembly.stp
// face 110). A small quad laid across the middle of the long edge has no front node within its
// radius, and both ends of the long edge lie beyond it; the edge must still be tested.
#include <gtest/gtest.h>

#include "mesher/surface/front_index.h"
#include "mesher/surface/pave_front.h"

namespace geode::test {
namespace {

using surface::FrontIndex;
using surface::FrontLoop;
using surface::LocalMesh;
using surface::LocalQuad;

Index plane_node(LocalMesh& lm, double x, double y) {
  return lm.add(Vec3(x, y, 0), Vec3(0, 0, 1), x, y, kNone);
}

// A counter-clockwise loop: the long edge from (0, 0) to (10, 0) along y = 0, closed by unit
// edges along x = 10, y = 1 and x = 0 (the strip 0 <= y <= 1 is unpaved).
FrontLoop strip(LocalMesh& lm) {
  FrontLoop L;
  L.push_back(plane_node(lm, 0, 0));
  L.push_back(plane_node(lm, 10, 0));
  for (int x = 10; x >= 0; --x) L.push_back(plane_node(lm, x, 1));
  return L;
}

TEST(PaveClear, QuadAcrossTheMiddleOfALongFrontEdgeIsRejected) {
  LocalMesh lm;
  const std::vector<FrontLoop> loops{strip(lm)};
  FrontIndex index;
  index.build(lm, loops, 6.0);
  EXPECT_DOUBLE_EQ(index.max_edge(), 10.0);
  // A unit quad at x 5 .. 5.6 reaching from y 0.3 down to y -0.3: across the long edge, onto the
  // paved ground beyond it. Its nodes are new; the nearest front nodes ((5, 1), (6, 1)) do not lie
  // in it, and the long edge's ends are 5 away.
  const Index a = plane_node(lm, 5, 0.3), b = plane_node(lm, 5, -0.3), c = plane_node(lm, 5.6, -0.3),
              d = plane_node(lm, 5.6, 0.3);
  const LocalQuad q{a, b, c, d};
  ASSERT_GT(surface::local_quad_sj(lm, q), 0.9);
  const std::vector<std::pair<Index, Index>> edges{{a, b}, {b, c}, {c, d}, {d, a}};
  const double radius = 1.5;  // about 2.5 quad sizes, as paving's operations use
  EXPECT_FALSE(surface::front_clear(lm, loops, edges, q, a, radius));
  EXPECT_FALSE(surface::front_clear(lm, loops, index, edges, q, a, radius));
  // The same quad moved up inside the strip (y 0.2 .. 0.8) is clear in both.
  const Index a2 = plane_node(lm, 5, 0.8), b2 = plane_node(lm, 5, 0.2),
              c2 = plane_node(lm, 5.6, 0.2), d2 = plane_node(lm, 5.6, 0.8);
  const LocalQuad q2{a2, b2, c2, d2};
  const std::vector<std::pair<Index, Index>> edges2{{a2, b2}, {b2, c2}, {c2, d2}, {d2, a2}};
  EXPECT_TRUE(surface::front_clear(lm, loops, edges2, q2, a2, radius));
  EXPECT_TRUE(surface::front_clear(lm, loops, index, edges2, q2, a2, radius));
}

TEST(PaveClear, MovedQuadOverTheFrontIsRejected) {
  LocalMesh lm;
  const std::vector<FrontLoop> loops{strip(lm)};
  // A paved quad below the long edge whose corner v was moved (as a seam moves the node it keeps)
  // up across the long edge into the strip: its edges at v cross the front.
  const Index p = plane_node(lm, 4, -0.5), s = plane_node(lm, 4.5, -1), t = plane_node(lm, 5, -0.5);
  const Index v = plane_node(lm, 4.5, 0.5);
  const LocalQuad q{v, p, s, t};
  ASSERT_GT(surface::local_quad_sj(lm, q), 0.5);
  EXPECT_FALSE(surface::quads_clear_at(lm, loops, {q}, v));
  // With v below the long edge the quad is clear.
  const Index w = plane_node(lm, 4.5, -0.1);
  EXPECT_TRUE(surface::quads_clear_at(lm, loops, {{w, p, s, t}}, w));
}

}  // namespace
}  // namespace geode::test
