// split_flat_boundary on an inline local mesh of the plane z = 0: the flat boundary node b in a
// single quad whose two neighbours along the boundary both have a boundary edge (the case the
// diagonal swap of cleanup.h only moves along the curve; l_bracket.stp faces 1 and 14).
#include "mesher/surface/split_flat_boundary.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "mesher/surface/cleanup.h"
#include "mesher/surface/smooth.h"
#include "tests/surface/analytic_faces.h"

namespace geode::test {
namespace {

using surface::LocalMesh;
using surface::LocalQuad;

Index add(LocalMesh& lm, double x, double y) {
  return lm.add({x, y, 0}, {0, 0, 1}, x, y, lm.size() + 1000);  // all given nodes fixed
}

// Boundary y = 0 from h (-2, 0) to e (2, 0) through a, b, c; above it d, f, g (fixed too, so only
// the repair's two new nodes move). Q = (b, c, d, a) has a 180-degree corner at b; R = (d, c, e, f)
// and R2 = (a, d, g, h) each have a boundary edge at c and at a.
struct FlatCase {
  AnalyticCad cad;
  LocalMesh lm;
  Index h, a, b, c, e, d, f, g;
  FlatCase() {
    cad.faces.push_back({Surf::kPlane, 1.0, 0});
    lm.face = 0;
    h = add(lm, -2, 0); a = add(lm, -1, 0); b = add(lm, 0, 0); c = add(lm, 1, 0); e = add(lm, 2, 0);
    d = add(lm, 0, 1); f = add(lm, 1.5, 1); g = add(lm, -1.5, 1);
    lm.quads = {{b, c, d, a}, {d, c, e, f}, {a, d, g, h}};
  }
  std::vector<int> ideal() const {
    std::vector<int> v(lm.size(), 2);
    v[a] = v[b] = v[c] = 3;  // flat boundary nodes
    return v;
  }
};

int quads_at(const LocalMesh& lm, Index i) {
  int n = 0;
  for (const LocalQuad& q : lm.quads)
    if (q[0] != kNone) n += static_cast<int>(std::count(q.begin(), q.end(), i));
  return n;
}

TEST(SplitFlatBoundary, SwapsCannotRepairThisCase) {
  FlatCase fc;
  surface::cleanup_local_mesh(fc.lm, fc.ideal());
  // Whatever the cleanup did, some quad still has a corner of about 180 degrees.
  double worst = 1;
  for (const LocalQuad& q : fc.lm.quads)
    if (q[0] != kNone) worst = std::min(worst, surface::local_quad_sj(fc.lm, q));
  EXPECT_LT(worst, 0.05);
}

TEST(SplitFlatBoundary, GivesTheFlatNodeTwoQuadsAndSmoothsValid) {
  FlatCase fc;
  EXPECT_LT(surface::local_quad_sj(fc.lm, fc.lm.quads[0]), 1e-9);
  ASSERT_EQ(surface::split_flat_boundary(fc.cad, fc.lm, fc.ideal()), 1);
  EXPECT_EQ(fc.lm.size(), 10);  // two new free nodes
  EXPECT_FALSE(fc.lm.fixed(8));
  EXPECT_FALSE(fc.lm.fixed(9));
  ASSERT_EQ(fc.lm.quads.size(), 5u);
  EXPECT_EQ(quads_at(fc.lm, fc.b), 2);
  EXPECT_EQ(quads_at(fc.lm, fc.a), 2);
  EXPECT_EQ(quads_at(fc.lm, fc.c), 2);
  EXPECT_EQ(quads_at(fc.lm, 8), 3);
  EXPECT_EQ(quads_at(fc.lm, 9), 3);
  // Every boundary edge is in exactly one quad, every interior edge in two, same direction never.
  std::map<std::pair<Index, Index>, int> dir;
  for (const LocalQuad& q : fc.lm.quads)
    for (int k = 0; k < 4; ++k) ++dir[{q[k], q[(k + 1) % 4]}];
  for (const auto& [edge, n] : dir) EXPECT_EQ(n, 1) << edge.first << "-" << edge.second;
  surface::smooth_local_mesh(fc.cad, fc.lm);
  for (const LocalQuad& q : fc.lm.quads) EXPECT_GT(surface::local_quad_sj(fc.lm, q), 0.2);
}

TEST(SplitFlatBoundary, LeavesGoodQuadsAndCornersAlone) {
  FlatCase fc;
  std::vector<int> ideal = fc.ideal();
  ideal[fc.b] = 2;  // b a corner: one quad is its ideal
  EXPECT_EQ(surface::split_flat_boundary(fc.cad, fc.lm, ideal), 0);
  fc.lm.p[fc.d] = {0, 1, 0};
  fc.lm.quads = {{fc.b, fc.c, fc.f, fc.d}};  // b's one quad is not flat (a 90-degree corner)
  EXPECT_EQ(surface::split_flat_boundary(fc.cad, fc.lm, fc.ideal()), 0);
  EXPECT_EQ(fc.lm.size(), 8);
}

}  // namespace
}  // namespace geode::test
