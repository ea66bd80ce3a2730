// Untangling by line-search moves and hexagon re-splits (untangle.h) on tiny inline plane meshes.
#include "mesher/surface/untangle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/surface/analytic_faces.h"

namespace geode::test {
namespace {

using surface::LocalMesh;

// The one-plane CAD (face 0) every case here is drawn on, and an empty local mesh on that face.
AnalyticCad plane_cad() {
  AnalyticCad cad;
  cad.faces.push_back({Surf::kPlane, 1.0, 0});
  return cad;
}
LocalMesh plane_local_mesh() {
  LocalMesh lm;
  lm.face = 0;
  return lm;
}

Index add(const AnalyticCad& cad, LocalMesh& lm, double x, double y, bool fixed) {
  return lm.add(cad.eval_face(0, x, y).p, {0, 0, 1}, x, y, fixed ? lm.size() + 1000 : kNone);
}

// A 3 x 1 rectangle whose top side has four nodes on one straight line (three edges) and whose
// bottom has two: every split into two quads (and every split around one centre node) puts two
// of the top edges into one quad, a 180-degree corner (scaled Jacobian 0), as gmsh_part.step face
// 23's paving did next to an acute corner. Untangling must find the four-quad split on two new
// nodes, where each top edge has its own quad.
TEST(Untangle, ResplitsARunOfThreeStraightBoundaryEdges) {
  const AnalyticCad cad = plane_cad();
  LocalMesh lm = plane_local_mesh();
  const Index b0 = add(cad, lm, 0, 0, true), b1 = add(cad, lm, 3, 0, true),
              t3 = add(cad, lm, 3, 1, true), t2 = add(cad, lm, 2, 1, true),
              t1 = add(cad, lm, 1, 1, true), t0 = add(cad, lm, 0, 1, true);
  lm.quads = {{b0, b1, t3, t2}, {t2, t1, t0, b0}};
  ASSERT_NEAR(surface::local_quad_sj(lm, lm.quads[1]), 0.0, 1e-12);  // t1 is flat in its quad
  const auto r = surface::untangle_local_mesh(cad, lm, {});
  EXPECT_EQ(r.inverted, 0u);
  EXPECT_GT(r.min_sj, 0.2);
  Index live = 0;
  for (const auto& q : lm.quads) {
    if (q[0] == kNone) continue;
    ++live;
    EXPECT_GT(surface::local_quad_sj(lm, q), 0.2);
    // No quad has two of the top edges: at most two of its nodes lie on the top line.
    EXPECT_LE(std::count_if(q.begin(), q.end(), [&](Index i) { return lm.p[i].y() == 1.0; }), 2);
  }
  EXPECT_EQ(live, 4);
  EXPECT_EQ(lm.size(), 8);  // two new nodes
  EXPECT_GE(r.swaps, 1);
}

// A face whose worst quad is above UntangleOptions::below is left exactly as it was.
TEST(Untangle, LeavesAGoodFaceAlone) {
  const AnalyticCad cad = plane_cad();
  LocalMesh lm = plane_local_mesh();
  const Index a = add(cad, lm, 0, 0, true), b = add(cad, lm, 1, 0, true),
              c = add(cad, lm, 1.2, 1, true), d = add(cad, lm, 0, 1, true);
  lm.quads = {{a, b, c, d}};
  const LocalMesh before = lm;
  const auto r = surface::untangle_local_mesh(cad, lm, {});
  EXPECT_EQ(r.moves + r.swaps, 0);
  EXPECT_EQ(lm.quads, before.quads);
  EXPECT_EQ(lm.p, before.p);
}

// The shared score (local_mesh.h guarded_quad_sj, used by untangling and by mesh_face's choice
// between paving variants): a quad with an edge 1e-5 of its longest is a triangle, whose plain
// scaled Jacobian (the sine at each corner) is 0.707; the score puts it at or below 0.
TEST(Untangle, ScoreSeesANearZeroEdge) {
  const AnalyticCad cad = plane_cad();
  LocalMesh lm = plane_local_mesh();
  const Index a = add(cad, lm, 0, 0, true), b = add(cad, lm, 1, 0, true),
              c = add(cad, lm, 1, 1, true), d = add(cad, lm, 1 - 1e-5, 1, true),
              e = add(cad, lm, 0, 1, true);
  lm.quads = {{a, b, c, d}};
  EXPECT_GT(surface::local_quad_sj(lm, lm.quads[0]), 0.7);
  EXPECT_LE(surface::guarded_quad_sj(lm, lm.quads[0]), 0.0);
  EXPECT_LE(surface::guarded_min_sj(lm), 0.0);
  lm.quads = {{a, b, c, e}};  // the unit square scores 1
  EXPECT_NEAR(surface::guarded_min_sj(lm), 1.0, 1e-12);
}

// A needle: a quad whose corners are all 55 or 125 degrees (plain scaled Jacobian 0.81)
// but whose top edge is 0.005 of its longest (two interior nodes 0.05 apart in quads of 10, as on
// pocket_block.stp face 0 at 2H = 13.04). The score ramps it down to 0.81 x 0.005 / 0.1, a poor quad
// for the repair; a 10:1 rectangle keeps its 1.
TEST(Untangle, ScoreSeesANeedleEdge) {
  const AnalyticCad cad = plane_cad();
  LocalMesh lm = plane_local_mesh();
  const Index a = add(cad, lm, 0, 0, true), b = add(cad, lm, 10, 0, true),
              c = add(cad, lm, 5.025, 7, true), d = add(cad, lm, 4.975, 7, true);
  lm.quads = {{a, b, c, d}};
  const double sj = surface::local_quad_sj(lm, lm.quads[0]);
  ASSERT_GT(sj, 0.8);
  EXPECT_LT(surface::guarded_quad_sj(lm, lm.quads[0]), 0.3);
  EXPECT_NEAR(surface::guarded_quad_sj(lm, lm.quads[0]), sj * 0.05 / 10 / 0.1, 1e-3);
  const Index e = add(cad, lm, 10, 1, true), f = add(cad, lm, 0, 1, true);
  lm.quads = {{a, b, e, f}};
  EXPECT_NEAR(surface::guarded_quad_sj(lm, lm.quads[0]), 1.0, 1e-12);
  // Inverted (c and d crossed over a-b): scored by its plain SJ, not lifted toward 0 by the short
  // edge, so shortening the edge further cannot look like progress to the untangling.
  const Index g = add(cad, lm, 5.025, -7, true), k = add(cad, lm, 4.975, -7, true);
  lm.quads = {{a, b, g, k}};
  const double inv = surface::local_quad_sj(lm, lm.quads[0]);
  ASSERT_LT(inv, -0.8);
  EXPECT_DOUBLE_EQ(surface::guarded_quad_sj(lm, lm.quads[0]), inv);
}

// A quad with two boundary edges at a boundary node of 165 degrees scores sin(165) = 0.26 whatever
// its free node does (pump_housing.stp face 2 at 2H = 23.9 kept two such quads after paving and
// smoothing). The flat-quad untangling leaves it (nothing at or below flat); with the quality
// repair on (poor = 0.3) a re-split gives the node an interior edge and every quad passes 0.3.
TEST(Untangle, QualityRepairGivesANearFlatBoundaryNodeAnInteriorEdge) {
  const AnalyticCad cad = plane_cad();
  LocalMesh lm = plane_local_mesh();
  const double dip = std::tan(7.5 * M_PI / 180.0);  // the angle at b1 is 180 - 2 x 7.5 degrees
  const Index b0 = add(cad, lm, 0, 0, true), b1 = add(cad, lm, 1, -dip, true),
              b2 = add(cad, lm, 2, 0, true), t2 = add(cad, lm, 2, 1, true),
              t1 = add(cad, lm, 1, 1, true), t0 = add(cad, lm, 0, 1, true),
              c = add(cad, lm, 1, 0.5, false);
  lm.quads = {{b0, b1, b2, c}, {b2, t2, t1, c}, {b0, c, t1, t0}};
  ASSERT_LT(surface::guarded_min_sj(lm), 0.27);
  surface::UntangleOptions off;
  off.below = 0.3;  // the moves alone cannot open the corner at b1
  LocalMesh moved = lm;
  surface::untangle_local_mesh(cad, moved, {}, off);
  EXPECT_LT(surface::guarded_min_sj(moved), 0.27);
  surface::UntangleOptions on = off;
  on.poor = 0.3;
  const auto r = surface::untangle_local_mesh(cad, lm, {}, on);
  EXPECT_GE(r.swaps, 1);
  EXPECT_GT(surface::guarded_min_sj(lm), 0.3);
  // b1 is in two quads now (an interior edge at it).
  int at_b1 = 0;
  for (const auto& q : lm.quads)
    if (q[0] != kNone && std::find(q.begin(), q.end(), b1) != q.end()) ++at_b1;
  EXPECT_GE(at_b1, 2);
}

}  // namespace
}  // namespace geode::test
