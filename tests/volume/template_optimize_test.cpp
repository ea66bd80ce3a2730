// Tests of the local min-scaled-Jacobian optimizer on small meshes built inline.
#include "mesher/volume/geode/template_optimize.h"

#include <gtest/gtest.h>

#include <cmath>

namespace geode {
namespace {

// The 2x2x2 dicing of the unit cube: 27 nodes (i + 3j + 9k at (i,j,k)/2), 8 hexes.
struct Grid {
  std::vector<Vec3> pts;
  std::vector<std::array<int, 8>> hexes;
};
Grid grid2() {
  Grid g;
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) g.pts.emplace_back(0.5 * i, 0.5 * j, 0.5 * k);
  auto id = [](int i, int j, int k) { return i + 3 * j + 9 * k; };
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i)
        g.hexes.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
                           id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1),
                           id(i, j + 1, k + 1)});
  return g;
}

TEST(TemplateOptimize, UntanglesAndRestoresTheCentreNode) {
  Grid g = grid2();
  std::vector<NodeMove> moves(27, NodeMove::fixed());
  moves[13] = NodeMove::free();
  g.pts[13] = Vec3(0.93, 0.9, 0.2);  // outside the octant cube: some hexes inverted
  const double start = min_scaled_jacobian(g.pts, g.hexes);
  ASSERT_LT(start, 0.0);
  const MinSjResult r = maximize_min_scaled_jacobian(g.pts, g.hexes, moves);
  EXPECT_DOUBLE_EQ(r.before, start);
  EXPECT_GT(r.after, 0.999);
  EXPECT_NEAR((g.pts[13] - Vec3(0.5, 0.5, 0.5)).norm(), 0.0, 1e-3);
}

TEST(TemplateOptimize, PlaneAndLineNodesStayOnTheirEntities) {
  Grid g = grid2();
  std::vector<NodeMove> moves(27, NodeMove::fixed());
  moves[13] = NodeMove::free();
  moves[4] = NodeMove::plane(Vec3::UnitX(), Vec3::UnitY());  // centre of the face z = 0
  moves[1] = NodeMove::line(Vec3::UnitX());                  // midpoint of the edge y = z = 0
  g.pts[4] = Vec3(0.8, 0.3, 0.0);
  g.pts[1] = Vec3(0.85, 0.0, 0.0);
  g.pts[13] = Vec3(0.3, 0.7, 0.6);
  const MinSjResult r = maximize_min_scaled_jacobian(g.pts, g.hexes, moves);
  EXPECT_GT(r.after, r.before);
  EXPECT_GT(r.after, 0.99);
  EXPECT_EQ(g.pts[4].z(), 0.0);
  EXPECT_EQ(g.pts[1].y(), 0.0);
  EXPECT_EQ(g.pts[1].z(), 0.0);
  EXPECT_EQ(g.pts[0], Vec3(0, 0, 0));  // fixed nodes do not move
}

TEST(TemplateOptimize, ProjectedNodesStayOnTheSurface) {
  // The top layer of the grid bulged onto a sphere of radius 2 centred below the cube; the
  // top-centre node slides on the sphere.
  Grid g = grid2();
  const Vec3 c(0.5, 0.5, -1.0);
  const double radius = 2.0;
  auto project = [c, radius](const Vec3& p) -> Vec3 { return c + radius * (p - c).normalized(); };
  for (int i = 18; i < 27; ++i) g.pts[i] = project(g.pts[i]);
  std::vector<NodeMove> moves(27, NodeMove::fixed());
  moves[22].kind = NodeMove::Kind::kProjected;
  moves[22].a = Vec3::UnitX();
  moves[22].b = Vec3::UnitY();
  moves[22].project = project;
  const double at_centre = min_scaled_jacobian(g.pts, g.hexes);
  g.pts[22] = project(Vec3(0.85, 0.2, 1.0));
  const MinSjResult r = maximize_min_scaled_jacobian(g.pts, g.hexes, moves);
  EXPECT_GT(r.after, r.before);
  EXPECT_NEAR((g.pts[22] - c).norm(), radius, 1e-12);
  EXPECT_GE(r.after, at_centre - 1e-3);  // as good as the symmetric position
}

TEST(TemplateOptimize, Deterministic) {
  Grid a = grid2(), b = grid2();
  std::vector<NodeMove> moves(27, NodeMove::fixed());
  moves[13] = NodeMove::free();
  a.pts[13] = b.pts[13] = Vec3(0.2, 0.8, 0.4);
  maximize_min_scaled_jacobian(a.pts, a.hexes, moves);
  maximize_min_scaled_jacobian(b.pts, b.hexes, moves);
  EXPECT_EQ(a.pts[13], b.pts[13]);
}

}  // namespace
}  // namespace geode
