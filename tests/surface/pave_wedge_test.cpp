// quad_in_wedges (pave_front.h): a new paving quad must lie, at each of its corners that is a front
// node, inside one of that node's front wedges. Two fronts that touch at a node v (loops split by
// a join share one): the unpaved wedges at v are the first quadrant (loop one) and the third
// (loop two); the second and fourth quadrants are paved. A quad turned about v into the fourth
// quadrant crosses no front edge and holds no front node, so front_clear() accepts it; it lies on
// paved ground, and quad_in_wedges() must reject it.
//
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

struct TwoFronts {
  LocalMesh lm;
  Index v, n1, p1, n2, p2;
  std::vector<FrontLoop> loops;
  FrontIndex index;
  TwoFronts() {
    v = plane_node(lm, 0, 0);
    n1 = plane_node(lm, 1, 0);
    p1 = plane_node(lm, 0, 1);
    n2 = plane_node(lm, -1, 0);
    p2 = plane_node(lm, 0, -1);
    // Counter-clockwise squares (face on the left) sharing the corner v.
    loops.push_back({v, n1, plane_node(lm, 2, 0), plane_node(lm, 2, 2), plane_node(lm, 0, 2), p1});
    loops.push_back(
        {v, n2, plane_node(lm, -2, 0), plane_node(lm, -2, -2), plane_node(lm, 0, -2), p2});
    index.build(lm, loops, 1.5);
  }
};

TEST(PaveWedge, QuadTurnedIntoPavedGroundIsRejected) {
  TwoFronts f;
  LocalMesh& lm = f.lm;
  // The quad (v, c, b, a) in the fourth quadrant, all its other nodes new.
  const Index c = plane_node(lm, 0.2, -0.8), b = plane_node(lm, 0.8, -0.8),
              a = plane_node(lm, 0.8, -0.2);
  const LocalQuad q{f.v, c, b, a};
  ASSERT_GT(surface::local_quad_sj(lm, q), 0.5);  // a good quad, so only the fronts can reject it
  const std::vector<std::pair<Index, Index>> edges{{f.v, c}, {c, b}, {b, a}, {a, f.v}};
  // What front_clear() alone decides: clear (the gap this test guards).
  EXPECT_TRUE(surface::front_clear(lm, f.loops, f.index, edges, q, f.v, 3.0));
  EXPECT_FALSE(surface::quad_in_wedges(lm, f.loops, f.index, q));
  // The same quad mirrored into the second quadrant (also paved) is rejected too.
  const Index c2 = plane_node(lm, -0.2, 0.8), b2 = plane_node(lm, -0.8, 0.8),
              a2 = plane_node(lm, -0.8, 0.2);
  EXPECT_FALSE(surface::quad_in_wedges(lm, f.loops, f.index, {f.v, c2, b2, a2}));
}

TEST(PaveWedge, QuadsInsideTheWedgesAreAccepted) {
  TwoFronts f;
  LocalMesh& lm = f.lm;
  // The quad on both front edges of v in loop one, closing its corner: (v, n1, x, p1).
  const Index x = plane_node(lm, 1, 1);
  EXPECT_TRUE(surface::quad_in_wedges(lm, f.loops, f.index, {f.v, f.n1, x, f.p1}));
  // A quad on the edge (p2, v) of loop two, inside its wedge (the third quadrant).
  const Index c = plane_node(lm, -0.9, -0.1), b = plane_node(lm, -0.9, -0.9);
  EXPECT_TRUE(surface::quad_in_wedges(lm, f.loops, f.index, {f.v, c, b, f.p2}));
  // The same quad with its corner at v opened past n2 into the second quadrant: rejected.
  const Index c3 = plane_node(lm, -0.9, 0.3);
  EXPECT_FALSE(surface::quad_in_wedges(lm, f.loops, f.index, {f.v, c3, b, f.p2}));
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
