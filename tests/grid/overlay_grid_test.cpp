#include "mesher/grid/overlay_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "mesher/core/quality.h"
#include "mesher/core/topology.h"
#include "mesher/core/validate.h"
#include "mesher/grid/cut_surface.h"
#include "mesher/grid/triangle_cad.h"
#include "tests/curve/analytic_cad.h"

namespace geode {
namespace {

// The 6 faces of test::make_box as 12 triangles (face 2 axis + side), outward.
TriangulatedPart box_triangles(const test::AnalyticCad& cad) {
  TriangulatedPart p;
  p.points = cad.verts;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const int b1 = 1 << ((axis + 1) % 3), b2 = 1 << ((axis + 2) % 3), base = side ? 1 << axis : 0;
      std::array<Index, 4> c{base, base | b1, base | b1 | b2, base | b2};
      Vec3 n = Vec3::Zero();
      n[axis] = side ? 1.0 : -1.0;
      if ((p.points[c[1]] - p.points[c[0]]).cross(p.points[c[3]] - p.points[c[0]]).dot(n) < 0)
        std::swap(c[1], c[3]);
      p.triangles.push_back({c[0], c[1], c[2]});
      p.triangles.push_back({c[0], c[2], c[3]});
      p.triangle_face.push_back(2 * axis + side);
      p.triangle_face.push_back(2 * axis + side);
    }
  return p;
}

// The cylinder of test::make_cylinder as a triangle fan / band (faces 0 bottom, 1 top, 2 lateral).
TriangulatedPart cylinder_triangles(double r, double h, int n) {
  TriangulatedPart p;
  const double pi = std::acos(-1.0);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 2; ++k)
      p.points.emplace_back(r * std::cos(2 * pi * i / n), r * std::sin(2 * pi * i / n), k * h);
  const Index c0 = static_cast<Index>(p.points.size());
  p.points.emplace_back(0, 0, 0);
  p.points.emplace_back(0, 0, h);
  for (int i = 0; i < n; ++i) {
    const Index a = 2 * i, b = 2 * ((i + 1) % n);
    p.triangles.push_back({a, b, b + 1});
    p.triangles.push_back({a, b + 1, a + 1});
    p.triangle_face.push_back(2);
    p.triangle_face.push_back(2);
    p.triangles.push_back({c0, b, a});
    p.triangle_face.push_back(0);
    p.triangles.push_back({c0 + 1, a + 1, b + 1});
    p.triangle_face.push_back(1);
  }
  return p;
}

void expect_valid(const Mesh& m) {
  const HexQuality q = hex_quality(m);
  EXPECT_EQ(q.invalid, 0u);
  EXPECT_TRUE(check_conformity(m).ok());
  EXPECT_TRUE(check_watertight(m).ok());
}

TEST(Grid, EnclosedVolumeOfABox) {
  const test::AnalyticCad cad = test::make_box(3.3, 2.7, 2.1);
  EXPECT_NEAR(enclosed_volume(box_triangles(cad)), 3.3 * 2.7 * 2.1, 1e-12);
}

TEST(Grid, BoxCornersAndEdgesCaptured) {
  const test::AnalyticCad cad = test::make_box(3.3, 2.7, 2.1);
  Block b;
  b.id = 1;
  b.volume = 0;
  GridOptions o;
  o.size = 0.5;
  Mesh m;
  GridReport r;
  const Status s = overlay_grid_mesh({box_triangles(cad)}, {b}, &cad, o, m, &r);
  ASSERT_TRUE(s.ok()) << s.message;
  expect_valid(m);
  EXPECT_EQ(r.skin.vertices_captured, 8);
  EXPECT_EQ(r.skin.curves_captured, 12);
  EXPECT_EQ(r.skin.projection_failures, 0);
  // The boundary quads lie in the box faces; the edge nodes moved off a flat corner of a quad
  // (skin_owners.h) cut the edges slightly.
  EXPECT_NEAR(hex_quality(m).volume, 3.3 * 2.7 * 2.1, 1e-3 * 3.3 * 2.7 * 2.1);
  CadCheckOptions co;
  co.bbox_diagonal = std::sqrt(3.3 * 3.3 + 2.7 * 2.7 + 2.1 * 2.1);
  const CadCheckReport d = check_cad(m, cad, co);
  EXPECT_LT(d.max_distance, 1e-9);
  EXPECT_EQ(d.off_owner, 0);
}

TEST(Grid, TriangleSurfaceWithoutCad) {
  Block b;
  b.id = 1;
  GridOptions o;
  o.size = 0.3;
  const TriangulatedPart cyl = cylinder_triangles(1.2, 2.0, 48);
  TriangulatedPart part = cyl;
  part.triangle_face.assign(part.triangles.size(), kNone);
  Mesh m;
  GridReport r;
  const Status s = overlay_grid_mesh({part}, {b}, nullptr, o, m, &r);
  ASSERT_TRUE(s.code != StatusCode::kFailed && s.code != StatusCode::kBadInput) << s.message;
  expect_valid(m);
  const TriangleSurface ts(part.points, part.triangles);
  const BoundaryFaces bf = boundary_faces(build_faces(m.hexes));
  for (const Quad& q : bf.quads)
    for (Index n : q) EXPECT_LT(std::abs(ts.signed_distance(m.nodes.point(n))), 1e-9) << n;
}

// The sharp edges of a box's 12 triangles: 6 faces, 12 curves, 8 corners; of a faceted cylinder
// (48 sides, 7.5 degrees between neighbours): 3 faces and its two rims as closed curves.
TEST(TriangleCad, FeaturesOfABoxAndACylinder) {
  const test::AnalyticCad cad = test::make_box(3.3, 2.7, 2.1);
  const TriangulatedPart box = box_triangles(cad);
  const TriangleCad tb(box.points, box.triangles);
  EXPECT_EQ(tb.num_faces(), 6);
  EXPECT_EQ(tb.num_curves(), 12);
  EXPECT_EQ(tb.num_vertices(), 8);
  for (Index c = 0; c < tb.num_curves(); ++c) {
    EXPECT_EQ(tb.faces_of_curve(c).size(), 2u);
    EXPECT_NE(tb.vertices_of_curve(c)[0], kNone);
    EXPECT_NE(tb.vertices_of_curve(c)[0], tb.vertices_of_curve(c)[1]);
  }
  // Projection onto a face stays on that face's triangles: the x = 0 side.
  const Index f = tb.triangle_face()[0];
  const Projection pr = tb.project_to_face(f, Vec3(-1, 1, 1), std::nullopt);
  ASSERT_TRUE(pr.ok);
  EXPECT_NEAR(pr.distance, 1.0, 1e-12);
  const TriangulatedPart cyl = cylinder_triangles(1.2, 2.0, 48);
  const TriangleCad tc(cyl.points, cyl.triangles);
  EXPECT_EQ(tc.num_faces(), 3);
  ASSERT_EQ(tc.num_curves(), 2);
  EXPECT_EQ(tc.num_vertices(), 0);
  for (Index c = 0; c < 2; ++c) {
    EXPECT_TRUE(tc.curve_range(c).periodic);
    EXPECT_EQ(tc.vertices_of_curve(c)[0], kNone);
    // The rim polygon's length: 48 chords of the circle of radius 1.2.
    EXPECT_NEAR(tc.curve_range(c).hi, 48 * 2 * 1.2 * std::sin(std::acos(-1.0) / 48), 1e-12);
  }
}

// The inset leaves every staircase node at least inset inside the surface.
TEST(Grid, InsetKeepsTheStaircaseInside) {
  const TriangulatedPart cyl = cylinder_triangles(1.2, 2.0, 48);
  const GridSpec g = grid_around({cyl}, 0.2);
  std::vector<int> label = label_cells(g, {cyl});
  const Index before = std::count(label.begin(), label.end(), 0);
  const Index dropped = inset_labels(g, {cyl}, 0.05, label);
  EXPECT_GT(dropped, 0);
  EXPECT_EQ(std::count(label.begin(), label.end(), 0), before - dropped);
  const TriangleSurface ts(cyl.points, cyl.triangles);
  for (int k = 0; k < g.cells[2]; ++k)
    for (int j = 0; j < g.cells[1]; ++j)
      for (int i = 0; i < g.cells[0]; ++i) {
        if (label[g.cell(i, j, k)] != 0) continue;
        for (int c = 0; c < 8; ++c) {
          const Vec3 x = g.origin + g.h * Vec3(i + (c & 1), j + (c >> 1 & 1), k + (c >> 2 & 1));
          EXPECT_LT(ts.signed_distance(x), -0.05 + 1e-12);
        }
      }
}

// An STL-like input with its sharp edges found: the cylinder's rims are captured (every rim
// node on a rim polygon), the mesh valid, every boundary node on the triangles.
TEST(Grid, TriangleSurfaceWithFeatures) {
  TriangulatedPart part = cylinder_triangles(1.2, 2.0, 48);
  const TriangleCad tc(part.points, part.triangles);
  part.triangle_face = tc.triangle_face();
  Block b;
  b.id = 1;
  b.volume = 0;
  GridOptions o;
  o.size = 0.3;
  Mesh m;
  GridReport r;
  const Status s = overlay_grid_mesh({part}, {b}, &tc, o, m, &r);
  ASSERT_TRUE(s.code != StatusCode::kFailed && s.code != StatusCode::kBadInput) << s.message;
  expect_valid(m);
  EXPECT_EQ(r.skin.curves, 2);
  EXPECT_EQ(r.skin.curves_captured, 2);
  const TriangleSurface ts(part.points, part.triangles);
  for (const Quad& q : boundary_faces(build_faces(m.hexes)).quads)
    for (Index n : q) {
      EXPECT_LT(std::abs(ts.signed_distance(m.nodes.point(n))), 1e-9) << n;
      if (m.nodes.owner_dim[n] == OwnerDim::kCurve) {  // on a rim: z 0 or 2
        EXPECT_LT(std::min(std::abs(m.nodes.point(n).z()), std::abs(m.nodes.point(n).z() - 2.0)), 1e-12);
      }
    }
}

// A slab 0.4 thick under cells of 0.5 is one cell thick: its inner sheet nodes at depth 0.25 from
// both sides would cross (a core of -0.1, every core hex inverted before the improvement); capped
// at 0.35 of the wall they leave a core of 0.12. Without the cap (wall_fraction 0, the default)
// the skin as placed has inverted hexes, which is what the cap is for.
TEST(Grid, ThinSlabKeepsACoreBetweenItsSheets) {
  const test::AnalyticCad cad = test::make_box(4.0, 3.0, 0.4);
  Block b;
  b.id = 1;
  b.volume = 0;
  GridOptions o;
  o.size = 0.5;
  o.wall_fraction = 0.35;
  Mesh m;
  GridReport r;
  Status s = overlay_grid_mesh({box_triangles(cad)}, {b}, &cad, o, m, &r);
  ASSERT_NE(s.code, StatusCode::kBadInput) << s.message;
  EXPECT_EQ(r.part_cells, 8 * 6);  // one layer of cells
  EXPECT_EQ(r.improve.invalid_before, 0);
  expect_valid(m);
  EXPECT_NEAR(hex_quality(m).volume, 4.0 * 3.0 * 0.4, 2e-3 * 4.0 * 3.0 * 0.4);
  o.wall_fraction = 0.0;
  o.improve.max_rounds = 0;
  s = overlay_grid_mesh({box_triangles(cad)}, {b}, &cad, o, m, &r);
  EXPECT_GT(r.improve.invalid_before, 0);
}

}  // namespace
}  // namespace geode
