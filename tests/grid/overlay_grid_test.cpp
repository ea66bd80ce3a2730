#include "mesher/grid/overlay_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "mesher/core/quality.h"
#include "mesher/core/topology.h"
#include "mesher/core/validate.h"
#include "mesher/grid/cut_surface.h"
#include "mesher/grid/triangle_cad.h"
#include "tests/curve/analytic_cad.h"
#include "tests/grid/box_triangles.h"

namespace geode {
namespace {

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

// One part as block 1 of volume 0, meshed by the overlay grid.
Status mesh_one_part(const TriangulatedPart& part, const CadQuery* cad, const GridOptions& o,
                     Mesh& m, GridReport& r) {
  Block b;
  b.id = 1;
  b.volume = 0;
  return overlay_grid_mesh({part}, {b}, cad, o, m, &r);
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
  GridOptions o;
  o.size = 0.5;
  Mesh m;
  GridReport r;
  const Status s = mesh_one_part(box_triangles(cad), &cad, o, m, r);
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
          const Vec3 x = g.point(i + (c & 1), j + (c >> 1 & 1), k + (c >> 2 & 1));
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
  GridOptions o;
  o.size = 0.3;
  Mesh m;
  GridReport r;
  const Status s = mesh_one_part(part, &tc, o, m, r);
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
  GridOptions o;
  o.size = 0.5;
  o.wall_fraction = 0.35;
  o.refine_features = false;  // the uniform grid's one layer is what is tested
  Mesh m;
  GridReport r;
  Status s = mesh_one_part(box_triangles(cad), &cad, o, m, r);
  ASSERT_NE(s.code, StatusCode::kBadInput) << s.message;
  EXPECT_EQ(r.part_cells, 8 * 6);  // one layer of cells
  EXPECT_EQ(r.improve.invalid_before, 0);
  expect_valid(m);
  EXPECT_NEAR(hex_quality(m).volume, 4.0 * 3.0 * 0.4, 2e-3 * 4.0 * 3.0 * 0.4);
  o.wall_fraction = 0.0;
  o.improve.max_rounds = 0;
  s = mesh_one_part(box_triangles(cad), &cad, o, m, r);
  EXPECT_GT(r.improve.invalid_before, 0);
}

// A narrow box [a,b] x [0,ly] x [0,z1] (part 0) under a wide one [0,lx] x [0,ly] x [z1,z2]
// (part 1), as an imprinted CAD gives them: the wide box's bottom split into the shared face
// (listed last) and two strips, its y sides passing through the shared face's corners.
struct TouchingBoxes {
  test::AnalyticCad cad;
  std::vector<TriangulatedPart> parts{2};
  Index shared = kNone;
};

TouchingBoxes touching_boxes(double a, double b, double lx, double ly, double z1, double z2) {
  TouchingBoxes tb;
  test::AnalyticCad& cad = tb.cad;
  std::map<std::array<double, 3>, Index> ids;
  auto vx = [&](double x, double y, double z) {
    const auto it = ids.find({x, y, z});
    if (it != ids.end()) return it->second;
    return ids[{x, y, z}] = cad.add_vertex(Vec3(x, y, z));
  };
  std::array<std::vector<Index>, 2> vol;
  // A convex planar face, corners in order from one off the straight runs (the triangle fan's
  // centre), outward normal n for part `in` (and reversed for part `also`, when >= 0).
  auto face = [&](std::vector<Index> c, const Vec3& n, int in, int also) {
    const Vec3 o = cad.verts[c[0]];
    if ((cad.verts[c[1]] - o).cross(cad.verts[c.back()] - o).dot(n) < 0) std::reverse(c.begin() + 1, c.end());
    for (std::size_t k = 0; k < c.size(); ++k) {
      const Index u = c[k], w = c[(k + 1) % c.size()];
      bool have = false;
      for (const auto& cv : cad.curves) have |= (cv.v[0] == u && cv.v[1] == w) || (cv.v[0] == w && cv.v[1] == u);
      if (!have) cad.add_line(u, w);
    }
    const Index f = cad.add_plane_polygon(c);
    for (int part : {in, also}) {
      if (part < 0) continue;
      TriangulatedPart& tp = tb.parts[part];
      for (std::size_t k = 1; k + 1 < c.size(); ++k) {
        tp.triangles.push_back(part == also ? std::array<Index, 3>{c[0], c[k + 1], c[k]}
                                            : std::array<Index, 3>{c[0], c[k], c[k + 1]});
        tp.triangle_face.push_back(f);
      }
      vol[part].push_back(f);
    }
    return f;
  };
  const Vec3 X = Vec3::UnitX(), Y = Vec3::UnitY(), Z = Vec3::UnitZ();
  face({vx(a, 0, 0), vx(b, 0, 0), vx(b, ly, 0), vx(a, ly, 0)}, -Z, 0, -1);
  for (double x : {a, b}) face({vx(x, 0, 0), vx(x, ly, 0), vx(x, ly, z1), vx(x, 0, z1)}, x == a ? -X : X, 0, -1);
  for (double y : {0.0, ly}) face({vx(a, y, 0), vx(b, y, 0), vx(b, y, z1), vx(a, y, z1)}, y == 0 ? -Y : Y, 0, -1);
  face({vx(0, 0, z1), vx(a, 0, z1), vx(a, ly, z1), vx(0, ly, z1)}, -Z, 1, -1);
  face({vx(b, 0, z1), vx(lx, 0, z1), vx(lx, ly, z1), vx(b, ly, z1)}, -Z, 1, -1);
  face({vx(0, 0, z2), vx(lx, 0, z2), vx(lx, ly, z2), vx(0, ly, z2)}, Z, 1, -1);
  for (double x : {0.0, lx}) face({vx(x, 0, z1), vx(x, ly, z1), vx(x, ly, z2), vx(x, 0, z2)}, x == 0 ? -X : X, 1, -1);
  for (double y : {0.0, ly})
    face({vx(lx, y, z2), vx(0, y, z2), vx(0, y, z1), vx(a, y, z1), vx(b, y, z1), vx(lx, y, z1)}, y == 0 ? -Y : Y, 1, -1);
  tb.shared = face({vx(a, 0, z1), vx(b, 0, z1), vx(b, ly, z1), vx(a, ly, z1)}, Z, 0, 1);
  for (auto& p : tb.parts) p.points = cad.verts;
  cad.add_volume(vol[0]);
  cad.add_volume(vol[1]);
  return tb;
}

// Pairs of distinct nodes of m nearer than tol.
int coincident_nodes(const Mesh& m, double tol) {
  int n = 0;
  for (Index a = 0; a < m.nodes.size(); ++a)
    for (Index b = a + 1; b < m.nodes.size(); ++b)
      n += (m.nodes.point(a) - m.nodes.point(b)).norm() < tol;
  return n;
}

// The narrow box's sides 0.3 h inside the staircase (grid_around: planes at (k - 2.207) h from
// the wide box's corner, cell centres at (k - 1.707) h, -1.577 in z) and the shared face 0.05 h
// above a row of cell centres: the narrow box's side quads in the row under the interface have
// their centres 0.05 h from the shared face and 0.3 h from their own sides. Labelled with the
// nearest face of all the part's triangles, they took the shared face, and their lower nodes went
// onto the interface's rim curve, onto the interface nodes above them (as1_assembly: an
// L-bracket's foot on the plate, 16 duplicate nodes). Outer quads take free faces only
// (grid_labels.h free_faces): no two skin nodes meet.
TEST(Grid, TouchingBoxesKeepTheirSidesOffTheInterface) {
  for (double h : {0.5, 0.4}) {
    const double a = (3 - 1.507) * h, b = (8 - 1.907) * h, z1 = (4 - 1.577 + 0.05) * h;
    TouchingBoxes tb = touching_boxes(a, b, 10 * h, 1.7, z1, z1 + 4 * h);
    std::vector<Block> blocks(2);
    for (int p = 0; p < 2; ++p) { blocks[p].id = p + 1; blocks[p].volume = p; }
    GridOptions o;
    o.size = h;
    o.improve.max_rounds = 0;
    Mesh m;
    GridReport r;
    const Status s = overlay_grid_mesh(tb.parts, blocks, &tb.cad, o, m, &r);
    ASSERT_NE(s.code, StatusCode::kBadInput) << s.message;
    EXPECT_GT(r.interface_quads, 0);
    EXPECT_EQ(coincident_nodes(m, 1e-6 * h), 0) << "h " << h;
    // Improved, h 0.4 ends valid; h 0.5 still ends with 2 invalid hexes at a rim corner (not fixed).
    if (h == 0.4) {
      o.improve.max_rounds = ImproveOptions{}.max_rounds;
      overlay_grid_mesh(tb.parts, blocks, &tb.cad, o, m, &r);
      EXPECT_EQ(r.invalid, 0);
      expect_valid(m);
    }
  }
}

// The narrow box stands 0.3 h below the wide one (as1_assembly: bolts 1 below 3-thick nuts under
// h 3.37), its sides 0.3 h off the uniform grid's planes. On the uniform grid no cell centre
// lies in the band, so the narrow part gets no cell. On the aligned grid (grid_labels.h
// GridAlignOptions) the band is a cell layer and the box's sides are grid planes: both parts get
// cells and the mesh is valid.
TEST(Grid, AlignedGridGivesABandThinnerThanACellItsLayer) {
  const double h = 0.5;
  const double a = (3 - 1.507) * h, b = (8 - 1.907) * h, z1 = 0.3 * h;
  TouchingBoxes tb = touching_boxes(a, b, 10 * h, 1.7, z1, z1 + 4 * h);
  std::vector<Block> blocks(2);
  for (int p = 0; p < 2; ++p) { blocks[p].id = p + 1; blocks[p].volume = p; }
  GridOptions o;
  o.size = h;
  Mesh m;
  GridReport r;
  overlay_grid_mesh(tb.parts, blocks, &tb.cad, o, m, &r);
  EXPECT_EQ(r.empty_parts, std::vector<Index>{0});
  o.align.enabled = true;
  const Status s = overlay_grid_mesh(tb.parts, blocks, &tb.cad, o, m, &r);
  ASSERT_NE(s.code, StatusCode::kBadInput) << s.message;
  EXPECT_TRUE(r.empty_parts.empty());
  // The band's cell is the narrowest but for a cell a little narrower beside it, cut so that
  // neighbouring cells stay within the ratio.
  EXPECT_NEAR(r.min_width, z1, 0.02 * z1);
  EXPECT_EQ(r.invalid, 0);
  expect_valid(m);
  const HexQuality q = hex_quality(m);
  const double vol = (b - a) * 1.7 * z1 + 10 * h * 1.7 * 4 * h;
  EXPECT_NEAR(q.volume, vol, 1e-6 * vol);
}

// A skin quad a b c d on the bottom face z = 0 of a box (face 4) whose corners a and c lie on
// the edge y = z = 0 (curve between faces 4 and 2, y = 0) while b and d lie on face 4 on one side
// of it is folded over its diagonal a c: b and d cannot both stay on face 4. The nearer of them
// to the edge (d) goes onto face 2, 0.1 of its quad edges up it, and is held (skin_owners.cpp
// demote_across_diagonal); without that d stays on face 4 and the quad stays folded.
TEST(Grid, FoldAcrossTheDiagonalDemoted) {
  const test::AnalyticCad cad = test::make_box(2.0, 2.0, 2.0);
  Mesh m;
  const Index a = m.nodes.add(Vec3(0.8, 0.0, 0.0)), b = m.nodes.add(Vec3(1.0, 0.1, 0.0));
  const Index c = m.nodes.add(Vec3(1.2, 0.0, 0.0)), d = m.nodes.add(Vec3(1.0, 0.05, 0.0));
  std::vector<SkinQuad> skin(3);
  skin[0].q = {a, b, c, d};
  skin[0].face = 4;
  // a and c also carry face 2 (y = 0), through a quad each up that face: they own the edge.
  for (int k = 0; k < 2; ++k) {
    const Index e = k ? c : a;
    const Vec3 x = m.nodes.point(e);
    const double s = k ? 0.2 : -0.2;
    skin[1 + k].q = {e, m.nodes.add(x + Vec3(s, 0, 0.05)), m.nodes.add(x + Vec3(s, 0, 0.25)),
                     m.nodes.add(x + Vec3(0, 0, 0.2))};
    skin[1 + k].face = 2;
  }
  SkinOwnerReport rep;
  own_skin_nodes(m, skin, cad, 0.2, rep);
  EXPECT_EQ(m.nodes.owner_dim[a], OwnerDim::kCurve);
  EXPECT_EQ(m.nodes.owner_dim[c], OwnerDim::kCurve);
  EXPECT_EQ(m.nodes.owner(b).dim, OwnerDim::kSurface);
  EXPECT_EQ(m.nodes.owner_id[b], 4);
  EXPECT_EQ(m.nodes.owner_id[d], 2);  // d demoted onto face 2
  EXPECT_NEAR(m.nodes.point(d).y(), 0.0, 1e-12);
  EXPECT_GT(m.nodes.point(d).z(), 0.01);
  EXPECT_EQ(rep.demoted, 1);
  EXPECT_NE(std::find(rep.held.begin(), rep.held.end(), d), rep.held.end());
}

// A staircase corner on the edge y = z = 0 of a box (curve c between face 2, y = 0, and face 4,
// z = 0), as on as1_assembly's bolt-head rims under --align: the curve nodes a, x, c follow the
// diagonals of the quads a g1 x y0 and x g2 c y1 (labelled face 4), while the row y0 zz y1 on face
// 2 lies within a fraction of a cell of the edge, and the quad y0 x y1 zz between them would be a
// sliver standing on edge. The row takes the curve and x goes onto face 4 (skin_owners.cpp
// chain_along_row): the curve is then the edge path a y0 y1 c, across that quad's diagonal y0 y1,
// and zz stays on face 2, moved up it off the curve (widen_hinges; zz starts on the curve). Given
// the curve too, zz would be the middle of three curve nodes of one quad, flat at it (180 degrees
// on this straight edge; 167 on as1_assembly's bolt-head rims, the pillow hex's scaled Jacobian
// 0.22). Without the repair, y0 and y1 are demoted onto face 2 (each was flat between a or c and x)
// and x stays alone on the curve.
TEST(Grid, CurveAlongQuadDiagonalsGivenToTheRowBesideIt) {
  const test::AnalyticCad cad = test::make_box(4.0, 4.0, 4.0);
  Mesh m;
  auto add = [&](double x, double y, double z) { return m.nodes.add(Vec3(x, y, z)); };
  const Index a = add(1.0, 0, 0), x = add(2.0, 0, 0), c = add(3.0, 0, 0);
  const Index g1 = add(1.6, 0.8, 0), g2 = add(2.4, 0.8, 0), g3 = add(2.0, 1.4, 0);
  const Index y0 = add(1.6, 0, 0.08), zz = add(1.85, 0, 0.0), y1 = add(2.4, 0, 0.07);
  Index b[5];
  for (int k = 0; k < 5; ++k) b[k] = add(1.0 + 0.5 * k, 0, 1.0);
  std::vector<SkinQuad> skin;
  auto quad = [&](Quad q, Index face) {
    SkinQuad s;
    s.q = q;
    s.face = face;
    skin.push_back(s);
  };
  quad({a, g1, x, y0}, 4);
  quad({x, g2, c, y1}, 4);
  quad({g1, g3, g2, x}, 4);
  quad({y0, x, y1, zz}, 2);
  quad({b[0], a, y0, b[1]}, 2);
  quad({b[1], y0, zz, b[2]}, 2);
  quad({b[2], zz, y1, b[3]}, 2);
  quad({b[3], y1, c, b[4]}, 2);
  SkinOwnerReport rep;
  own_skin_nodes(m, skin, cad, 0.5, rep);
  ASSERT_EQ(m.nodes.owner_dim[a], OwnerDim::kCurve);
  const Index curve = m.nodes.owner_id[a];
  for (const Index v : {y0, y1, c}) {
    EXPECT_EQ(m.nodes.owner_dim[v], OwnerDim::kCurve) << v;
    EXPECT_EQ(m.nodes.owner_id[v], curve) << v;
    EXPECT_NEAR(m.nodes.point(v).y(), 0.0, 1e-12);
    EXPECT_NEAR(m.nodes.point(v).z(), 0.0, 1e-12);
  }
  EXPECT_EQ(m.nodes.owner_dim[zz], OwnerDim::kSurface);
  EXPECT_EQ(m.nodes.owner_id[zz], 2);
  EXPECT_NEAR(m.nodes.point(zz).y(), 0.0, 1e-12);
  EXPECT_GT(m.nodes.point(zz).z(), 0.1);  // a quarter of the hinge quad's mean edge up face 2
  EXPECT_EQ(m.nodes.owner_dim[x], OwnerDim::kSurface);
  EXPECT_EQ(m.nodes.owner_id[x], 4);
  EXPECT_GT(m.nodes.point(x).y(), 0.1);  // half way towards g1 and g2
  EXPECT_NEAR(m.nodes.point(x).z(), 0.0, 1e-12);
  EXPECT_EQ(rep.rerouted, 1);
}

// A skin node at p owned by o (the chain repairs' tests below build their skins node by node).
Index add_owned(Mesh& m, const Vec3& p, Owner o) {
  const Index v = m.nodes.add(p);
  m.nodes.set_owner(v, o);
  return v;
}

// The skin quads of (quad, face) pairs, in order.
std::vector<SkinQuad> skin_of(const std::vector<std::pair<Quad, Index>>& quads) {
  std::vector<SkinQuad> skin;
  for (const auto& [q, face] : quads) {
    SkinQuad s;
    s.q = q;
    s.face = face;
    skin.push_back(s);
  }
  return skin;
}

// A sharp curve that leaves its vertex node only across a quad's diagonal (screw --align, the
// slot's corner vertices): box corner V (vertex 0), curve 0 along x (faces 2, y = 0, and 4, z = 0).
// Its node w at x 0.5 is diagonal to V across quad V b w d, and joined to no node of curve 0, while
// b (face 2, 0.1 above the curve) shares a quad with the curve's next node n at x 2. The curve is
// given to b, so that V b n is a path of skin edges, and w goes onto b's face.
TEST(Grid, CurveLeavingItsVertexAcrossADiagonalGivenToTheNodeBetween) {
  const test::AnalyticCad cad = test::make_box(4.0, 4.0, 4.0);
  Mesh m;
  const Index V = add_owned(m, Vec3(0, 0, 0), {OwnerDim::kVertex, 0, 0, 0});
  const Index b = add_owned(m, Vec3(1, 0, 0.1), {OwnerDim::kSurface, 2, 0, 0});
  const Index w = add_owned(m, Vec3(0.5, 0, 0), {OwnerDim::kCurve, 0, 0.5, 0});
  const Index d = add_owned(m, Vec3(0.4, 0.4, 0), {OwnerDim::kSurface, 4, 0, 0});
  const Index n = add_owned(m, Vec3(2, 0, 0), {OwnerDim::kCurve, 0, 2, 0});
  const Index k = add_owned(m, Vec3(2, 0, 1), {OwnerDim::kSurface, 2, 0, 0});
  const Index g = add_owned(m, Vec3(1, 0, 1), {OwnerDim::kSurface, 2, 0, 0});
  const Index e = add_owned(m, Vec3(1.2, 0.4, 0), {OwnerDim::kSurface, 4, 0, 0});
  const Index f = add_owned(m, Vec3(0.8, 0.9, 0), {OwnerDim::kSurface, 4, 0, 0});
  const std::vector<SkinQuad> skin =
      skin_of({{{V, b, w, d}, 2}, {{b, n, k, g}, 2}, {{w, e, f, d}, 4}});
  std::vector<Index> held;
  EXPECT_EQ(reroute_at_vertices(m, skin, cad, 30.0, held), 1);
  EXPECT_EQ(m.nodes.owner_dim[b], OwnerDim::kCurve);
  EXPECT_EQ(m.nodes.owner_id[b], 0);
  EXPECT_NEAR(m.nodes.point(b).y(), 0.0, 1e-12);
  EXPECT_NEAR(m.nodes.point(b).z(), 0.0, 1e-12);
  EXPECT_EQ(m.nodes.owner_dim[w], OwnerDim::kSurface);
  EXPECT_EQ(m.nodes.owner_id[w], 2);
  EXPECT_NEAR(m.nodes.point(w).y(), 0.0, 1e-12);
  EXPECT_GT(m.nodes.point(w).z(), 0.0);  // half way towards the quad's centre, off the curve
  EXPECT_EQ(held, std::vector<Index>{w});
}

// A skin quad bent over a sharp curve along its diagonal (curve 0 of the box, along x: c1 c2 on
// it, b on face 4, z = 0, d on face 2, y = 0) whose corner d lies 0.05 from the curve, under a mean
// edge of about 0.6, has a sliver half (gmsh_part --align, curve 58): d is moved up face 2 to a
// quarter of the mean edge; b, 0.5 away, stays.
TEST(Grid, HingeQuadsFaceCornerMovedOffItsCurve) {
  const test::AnalyticCad cad = test::make_box(4.0, 4.0, 4.0);
  Mesh m;
  const Index c1 = add_owned(m, Vec3(1, 0, 0), {OwnerDim::kCurve, 0, 1, 0});
  const Index b = add_owned(m, Vec3(1.5, 0.5, 0), {OwnerDim::kSurface, 4, 0, 0});
  const Index c2 = add_owned(m, Vec3(2, 0, 0), {OwnerDim::kCurve, 0, 2, 0});
  const Index d = add_owned(m, Vec3(1.5, 0, 0.05), {OwnerDim::kSurface, 2, 0, 0});
  SkinQuad s;
  s.q = {c1, b, c2, d};
  s.face = 4;
  double edge = 0;
  for (int e = 0; e < 4; ++e)
    edge += 0.25 * (m.nodes.point(s.q[e]) - m.nodes.point(s.q[(e + 1) % 4])).norm();
  EXPECT_EQ(widen_hinge_quads(m, {s}, cad, 30.0), 1);
  EXPECT_NEAR(m.nodes.point(d).z(), 0.25 * edge, 1e-9);
  EXPECT_NEAR(m.nodes.point(d).y(), 0.0, 1e-12);
  EXPECT_NEAR(m.nodes.point(d).x(), 1.5, 1e-9);
  EXPECT_EQ(m.nodes.owner_id[d], 2);
  EXPECT_EQ(m.nodes.point(b), Vec3(1.5, 0.5, 0));
}

// A hinge quad's face corner that lies on the curve itself (a grid node projected onto the face's
// rim; as1_assembly --align, the bolt heads' top rims) has no direction from the curve to it: it
// is stepped up its face across the curve's tangent, to a quarter of the mean edge (skin_owners.cpp
// step_off_curve). Without that it stays on the curve and the quad on it is flat there.
TEST(Grid, HingeQuadsFaceCornerOnItsCurveSteppedOntoItsFace) {
  const test::AnalyticCad cad = test::make_box(4.0, 4.0, 4.0);
  Mesh m;
  const Index c1 = add_owned(m, Vec3(1, 0, 0), {OwnerDim::kCurve, 0, 1, 0});
  const Index b = add_owned(m, Vec3(1.5, 0.5, 0), {OwnerDim::kSurface, 4, 0, 0});
  const Index c2 = add_owned(m, Vec3(2, 0, 0), {OwnerDim::kCurve, 0, 2, 0});
  const Index d = add_owned(m, Vec3(1.5, 0, 0), {OwnerDim::kSurface, 2, 0, 0});
  SkinQuad s;
  s.q = {c1, b, c2, d};
  s.face = 4;
  double edge = 0;
  for (int e = 0; e < 4; ++e)
    edge += 0.25 * (m.nodes.point(s.q[e]) - m.nodes.point(s.q[(e + 1) % 4])).norm();
  EXPECT_EQ(widen_hinge_quads(m, {s}, cad, 30.0), 1);
  EXPECT_NEAR(m.nodes.point(d).z(), 0.25 * edge, 1e-9);  // up face 2, not down out of the box
  EXPECT_NEAR(m.nodes.point(d).y(), 0.0, 1e-12);
  EXPECT_NEAR(m.nodes.point(d).x(), 1.5, 1e-9);
  EXPECT_EQ(m.nodes.owner_id[d], 2);
  EXPECT_EQ(m.nodes.point(b), Vec3(1.5, 0.5, 0));
}

// Round a vertex node each of its sharp curves keeps one place, and the quads between two curves
// lie on the face these share. Box corner V (vertex 0) with five quads round it, spokes in order
// px (curve 0, x), py (curve 1, y), pz (curve 2, z), s (on face 4, z = 0) and t (curve 0 again, a
// node 0.3 from V joined to nothing further on the curve); px goes on to curve 0's next node n. The
// quads from pz round to px lie between curves 2 and 0, on face 2 (y = 0): s and t go onto it.
TEST(Grid, QuadsRoundAVertexNodeGoOntoTheFaceBetweenItsCurves) {
  const test::AnalyticCad cad = test::make_box(4.0, 4.0, 4.0);
  Mesh m;
  const Index V = add_owned(m, Vec3(0, 0, 0), {OwnerDim::kVertex, 0, 0, 0});
  const Index px = add_owned(m, Vec3(1, 0, 0), {OwnerDim::kCurve, 0, 1, 0});
  const Index py = add_owned(m, Vec3(0, 1, 0), {OwnerDim::kCurve, 1, 1, 0});
  const Index pz = add_owned(m, Vec3(0, 0, 1), {OwnerDim::kCurve, 2, 1, 0});
  const Index s = add_owned(m, Vec3(0.7, 0.05, 0.6), {OwnerDim::kSurface, 4, 0, 0});
  const Index t = add_owned(m, Vec3(0.3, 0, 0.05), {OwnerDim::kCurve, 0, 0.3, 0});
  const Index a0 = add_owned(m, Vec3(1, 1, 0), {OwnerDim::kSurface, 4, 0, 0});
  const Index a1 = add_owned(m, Vec3(0, 1, 1), {OwnerDim::kSurface, 0, 0, 0});
  const Index a2 = add_owned(m, Vec3(0.5, 0, 1.2), {OwnerDim::kSurface, 2, 0, 0});
  const Index a3 = add_owned(m, Vec3(0.9, 0, 0.8), {OwnerDim::kSurface, 2, 0, 0});
  const Index a4 = add_owned(m, Vec3(0.8, 0, 0.3), {OwnerDim::kSurface, 2, 0, 0});
  const Index n = add_owned(m, Vec3(2, 0, 0), {OwnerDim::kCurve, 0, 2, 0});
  const Index k = add_owned(m, Vec3(2, 0, 0.8), {OwnerDim::kSurface, 2, 0, 0});
  const std::vector<SkinQuad> skin = skin_of({{{V, py, a0, px}, 4},
                                              {{V, pz, a1, py}, 0},
                                              {{V, s, a2, pz}, 2},
                                              {{V, t, a3, s}, 2},
                                              {{V, px, a4, t}, 2},
                                              {{px, n, k, a4}, 2}});
  std::vector<Index> held;
  EXPECT_EQ(reroute_at_vertices(m, skin, cad, 30.0, held), 2);
  for (const Index v : {s, t}) {
    EXPECT_EQ(m.nodes.owner_dim[v], OwnerDim::kSurface) << v;
    EXPECT_EQ(m.nodes.owner_id[v], 2) << v;
    EXPECT_NEAR(m.nodes.point(v).y(), 0.0, 1e-12) << v;
  }
  for (const auto& [v, c] : {std::make_pair(px, 0), std::make_pair(py, 1), std::make_pair(pz, 2)}) {
    EXPECT_EQ(m.nodes.owner_dim[v], OwnerDim::kCurve) << v;
    EXPECT_EQ(m.nodes.owner_id[v], c) << v;
  }
}

// Two vertex nodes joined by a skin edge along a curve shorter than a cell are one unit: that edge
// is the short curve's place round either of them. Box 4 x 4 x 0.3, vertex 0's node V with its
// curves 0 (x, faces 2 and 4), 1 (y, faces 0 and 4) and 2 (z, the 0.3-long edge to vertex 4,
// faces 0 and 2), whose other end is the node W next to V. The spoke s between curves 0 and 2
// was put on face 4 (z = 0); the face those curves share is 2 (y = 0). Without W taken as curve
// 2's place, the fan has curve 2 nowhere and is left as it is (pump_housing --align, vertices 81
// and 88).
TEST(Grid, ShortCurveBetweenTwoVertexNodesIsTheirSpoke) {
  const test::AnalyticCad cad = test::make_box(4.0, 4.0, 0.3);
  Mesh m;
  const Index V = add_owned(m, Vec3(0, 0, 0), {OwnerDim::kVertex, 0, 0, 0});
  const Index W = add_owned(m, Vec3(0, 0, 0.3), {OwnerDim::kVertex, 4, 0, 0});
  const Index px = add_owned(m, Vec3(1, 0, 0), {OwnerDim::kCurve, 0, 1, 0});
  const Index py = add_owned(m, Vec3(0, 1, 0), {OwnerDim::kCurve, 1, 1, 0});
  const Index s = add_owned(m, Vec3(0.6, 0.05, 0), {OwnerDim::kSurface, 4, 0, 0});
  const Index a0 = add_owned(m, Vec3(1, 1, 0), {OwnerDim::kSurface, 4, 0, 0});
  const Index a1 = add_owned(m, Vec3(0, 1, 0.3), {OwnerDim::kSurface, 0, 0, 0});
  const Index a2 = add_owned(m, Vec3(1, 0, 0.2), {OwnerDim::kSurface, 2, 0, 0});
  const Index a3 = add_owned(m, Vec3(0.5, 0, 0.3), {OwnerDim::kSurface, 2, 0, 0});
  const std::vector<SkinQuad> skin =
      skin_of({{{V, py, a0, px}, 4}, {{V, W, a1, py}, 0}, {{V, s, a3, W}, 2}, {{V, px, a2, s}, 2}});
  std::vector<Index> held;
  EXPECT_EQ(reroute_at_vertices(m, skin, cad, 30.0, held), 1);
  EXPECT_EQ(m.nodes.owner_dim[s], OwnerDim::kSurface);
  EXPECT_EQ(m.nodes.owner_id[s], 2);
  EXPECT_NEAR(m.nodes.point(s).y(), 0.0, 1e-12);
  EXPECT_EQ(m.nodes.owner(W).dim, OwnerDim::kVertex);
  EXPECT_EQ(m.nodes.owner_id[W], 4);
}

// The same fan, but spoke s owns curve 2 too and goes on along it (a quad of s outside V's ring
// has a node z of curve 2), so W's spoke is a place curve 2 left. Such a place goes onto the
// sector's face, except that a vertex node is never moved: W keeps vertex 4, and nothing moves
// (without the vertex-node guard in between_curves, W went onto face 0).
TEST(Grid, ShortCurveOtherEndVertexNodeAtALeftPlaceStaysOnItsVertex) {
  const test::AnalyticCad cad = test::make_box(4.0, 4.0, 0.3);
  Mesh m;
  const Index V = add_owned(m, Vec3(0, 0, 0), {OwnerDim::kVertex, 0, 0, 0});
  const Index W = add_owned(m, Vec3(0, 0, 0.3), {OwnerDim::kVertex, 4, 0, 0});
  const Index px = add_owned(m, Vec3(1, 0, 0), {OwnerDim::kCurve, 0, 1, 0});
  const Index py = add_owned(m, Vec3(0, 1, 0), {OwnerDim::kCurve, 1, 1, 0});
  const Index s = add_owned(m, Vec3(0, 0, 0.1), {OwnerDim::kCurve, 2, 0.1, 0});
  const Index a0 = add_owned(m, Vec3(1, 1, 0), {OwnerDim::kSurface, 4, 0, 0});
  const Index a1 = add_owned(m, Vec3(0, 1, 0.3), {OwnerDim::kSurface, 0, 0, 0});
  const Index a2 = add_owned(m, Vec3(1, 0, 0.2), {OwnerDim::kSurface, 2, 0, 0});
  const Index a3 = add_owned(m, Vec3(0.5, 0, 0.3), {OwnerDim::kSurface, 2, 0, 0});
  const Index z = add_owned(m, Vec3(0, 0, 0.2), {OwnerDim::kCurve, 2, 0.2, 0});
  const Index b = add_owned(m, Vec3(1.5, 0, 0.25), {OwnerDim::kSurface, 2, 0, 0});
  const std::vector<SkinQuad> skin = skin_of({{{V, py, a0, px}, 4},
                                              {{V, W, a1, py}, 0},
                                              {{V, s, a3, W}, 2},
                                              {{V, px, a2, s}, 2},
                                              {{s, a2, b, z}, 2}});
  const Vec3 w0 = m.nodes.point(W);
  std::vector<Index> held;
  EXPECT_EQ(reroute_at_vertices(m, skin, cad, 30.0, held), 0);
  EXPECT_EQ(m.nodes.owner(W).dim, OwnerDim::kVertex);
  EXPECT_EQ(m.nodes.owner_id[W], 4);
  EXPECT_EQ(m.nodes.point(W), w0);
}

// A CAD vertex goes to a node with the skin quads it needs: one per face, two where a face's
// corner at it is reflex. The top face 0 (z = 0) is the square [0, 2]^2 less the notch x, y > 1;
// vertex 0 at (1, 1, 0) is its reflex corner (270 degrees), between curve 0 (+x, faces 0 and 1,
// the wall y = 1) and curve 1 (+y, faces 0 and 2, the wall x = 1); curve 2 runs down the notch's
// inner edge (faces 1 and 2). Node P at the vertex has three quads, one on the top, whose corner
// at P would have to span the 270 degrees (pump_housing --align, vertex 4); node Q, 0.5 along
// curve 1, has five, three of them on the top. P has the most curve neighbours; Q takes the
// vertex. AnalyticCad trims a plane to the intersection of its edges' half-planes (convex trims
// only), so face 0 as built is [0, 1]^2, not the L: the top nodes t1 and t3 and the arms of
// curves 0 and 1 lie off it. The bisector probe at vertex 0 still sees a reflex corner (the point
// along the bisector, (1 + e, 1 + e), is off [0, 1]^2 and the one the other way is on it), as it
// would on the true L.
TEST(Grid, VertexAtAReflexFaceCornerGoesToANodeWithQuadsForIt) {
  test::AnalyticCad cad;
  const Index x = cad.add_vertex(Vec3(1, 1, 0)), ea = cad.add_vertex(Vec3(2, 1, 0));
  const Index eb = cad.add_vertex(Vec3(1, 2, 0)), xd = cad.add_vertex(Vec3(1, 1, -1));
  const Index ead = cad.add_vertex(Vec3(2, 1, -1)), ebd = cad.add_vertex(Vec3(1, 2, -1));
  const Index o = cad.add_vertex(Vec3(0, 0, 0)), ox = cad.add_vertex(Vec3(2, 0, 0));
  const Index oy = cad.add_vertex(Vec3(0, 2, 0));
  ASSERT_EQ(cad.add_line(x, ea), 0);
  ASSERT_EQ(cad.add_line(x, eb), 1);
  ASSERT_EQ(cad.add_line(x, xd), 2);
  for (const auto& [p, q] : std::vector<std::pair<Index, Index>>{
           {ea, ead}, {ead, xd}, {eb, ebd}, {ebd, xd}, {o, ox}, {ox, ea}, {eb, oy}, {oy, o}})
    cad.add_line(p, q);
  ASSERT_EQ(cad.add_plane_polygon({o, ox, ea, x, eb, oy}), 0);  // the top, outward +z
  ASSERT_EQ(cad.add_plane_polygon({x, ea, ead, xd}), 1);        // the wall y = 1, outward +y
  ASSERT_EQ(cad.add_plane_polygon({x, xd, ebd, eb}), 2);        // the wall x = 1, outward +x
  Mesh m;
  const Index P = m.nodes.add(Vec3(1.02, 1.02, 0)), Q = m.nodes.add(Vec3(1, 1.5, 0));
  const Index below_p = m.nodes.add(Vec3(1, 1, -0.6)), on_a = m.nodes.add(Vec3(1.5, 1, 0));
  const Index wall_a = m.nodes.add(Vec3(1.5, 1, -0.6)), below_q = m.nodes.add(Vec3(1, 1.5, -0.6));
  const Index wall_b = m.nodes.add(Vec3(1, 1.9, -0.6)), on_b = m.nodes.add(Vec3(1, 1.9, 0));
  const Index t0 = m.nodes.add(Vec3(0.6, 0.6, 0)), t1 = m.nodes.add(Vec3(0.3, 1.6, 0));
  const Index t2 = m.nodes.add(Vec3(0.4, 0.9, 0)), t3 = m.nodes.add(Vec3(0.5, 1.9, 0));
  const std::vector<SkinQuad> skin = skin_of({{{Q, t0, on_a, P}, 0},
                                              {{below_q, Q, P, below_p}, 2},
                                              {{wall_a, below_p, P, on_a}, 1},
                                              {{below_q, wall_b, on_b, Q}, 2},
                                              {{t3, t1, Q, on_b}, 0},
                                              {{t1, t2, t0, Q}, 0}});
  SkinOwnerReport rep;
  own_skin_nodes(m, skin, cad, 1.0, rep);
  EXPECT_EQ(m.nodes.owner(Q).dim, OwnerDim::kVertex);
  EXPECT_EQ(m.nodes.owner_id[Q], x);
  EXPECT_NEAR((m.nodes.point(Q) - Vec3(1, 1, 0)).norm(), 0.0, 1e-12);
  EXPECT_NE(m.nodes.owner(P).dim, OwnerDim::kVertex);
}

// A quad of one face flat at a node of a curve that runs on through a vertex which is no corner
// into a curve of that face: the node is past the join, and goes onto the far face of its own
// curve. The top z = 1 of the block [0, 2] x [0, 1] x [0, 1] is split at x = 1 into faces 0
// (x < 1) and 1 (x > 1) across the smooth line curve 2; the front y = 0 is face 2; its top edge
// is curve 0 (x < 1, faces 0 and 2) running on into curve 1 (x > 1, faces 1 and 2) at vertex 1.
// The face-1 quad a b c d has a and b on curve 0 and c on curve 1: two edges on the edge chain,
// flat at b. b goes onto face 2, below the edge (pump_housing --align, vertex 145: the circles
// C188 and C190, an F46 quad flat at a C188 node); the quad's face is not one of curve 0's.
TEST(Grid, FlatAtANodePastAJoinDemotedOntoItsCurvesFarFace) {
  test::AnalyticCad cad;
  const Index A = cad.add_vertex(Vec3(0, 0, 1)), v = cad.add_vertex(Vec3(1, 0, 1));
  const Index B = cad.add_vertex(Vec3(2, 0, 1)), A1 = cad.add_vertex(Vec3(0, 1, 1));
  const Index v1 = cad.add_vertex(Vec3(1, 1, 1)), B1 = cad.add_vertex(Vec3(2, 1, 1));
  const Index D = cad.add_vertex(Vec3(0, 0, 0)), E = cad.add_vertex(Vec3(2, 0, 0));
  ASSERT_EQ(cad.add_line(A, v), 0);
  ASSERT_EQ(cad.add_line(v, B), 1);
  ASSERT_EQ(cad.add_line(v, v1), 2);
  for (const auto& [p, q] : std::vector<std::pair<Index, Index>>{
           {A, A1}, {A1, v1}, {v1, B1}, {B1, B}, {D, E}, {E, B}, {A, D}})
    cad.add_line(p, q);
  ASSERT_EQ(cad.add_plane_polygon({A, v, v1, A1}), 0);   // top, x < 1, outward +z
  ASSERT_EQ(cad.add_plane_polygon({v, B, B1, v1}), 1);   // top, x > 1, outward +z
  ASSERT_EQ(cad.add_plane_polygon({D, E, B, v, A}), 2);  // front y = 0, outward -y
  Mesh m;
  const Index a = m.nodes.add(Vec3(0.5, 0.02, 1)), b = m.nodes.add(Vec3(0.9, 0.02, 1));
  const Index c = m.nodes.add(Vec3(1.5, 0.02, 1)), d = m.nodes.add(Vec3(1.2, 0.5, 1));
  const Index fa = m.nodes.add(Vec3(0.5, 0, 0.6)), fb = m.nodes.add(Vec3(0.9, 0, 0.6));
  const Index fc = m.nodes.add(Vec3(1.5, 0, 0.6));
  const std::vector<SkinQuad> skin =
      skin_of({{{a, b, c, d}, 1}, {{b, a, fa, fb}, 2}, {{c, b, fb, fc}, 2}});
  SkinOwnerReport rep;
  own_skin_nodes(m, skin, cad, 0.3, rep);  // a and c more than 1.5 h from the corners 0 and 2
  EXPECT_EQ(m.nodes.owner(a).dim, OwnerDim::kCurve);
  EXPECT_EQ(m.nodes.owner_id[a], 0);
  EXPECT_EQ(m.nodes.owner(c).dim, OwnerDim::kCurve);
  EXPECT_EQ(m.nodes.owner_id[c], 1);
  EXPECT_EQ(m.nodes.owner(b).dim, OwnerDim::kSurface);
  EXPECT_EQ(m.nodes.owner_id[b], 2);
  EXPECT_NEAR(m.nodes.point(b).y(), 0.0, 1e-12);
  EXPECT_LT(m.nodes.point(b).z(), 0.99);
}

// Where three faces meet at a curve (a part junction) a demoted node goes onto the face on its own
// part's side. Part 0 is a block x in [1, 2], z in [1, 2] beside part 1, a pin x < 1, z in [0, 2]:
// the line x = 1, z = 1 (curve 0) bounds part 0's free bottom (face 0, z = 1), the contact face
// (face 2, x = 1, z in [1, 2]) and the pin's free side below the block (face 1, x = 1, z < 1). A
// bottom quad a b c d of part 0 folded over its diagonal a c (on curve 0) has its d demoted onto
// face 2, up the contact, which part 0's interface quads at a and c carry; face 1, the pin's, lies
// outside the block (as1_assembly: a nut's bottom node went down the bolt's shaft, and the nut's
// hex there stayed inverted). The pin's side has the lower id, so only the part filter, not the
// lowest other face of the curve, picks the contact.
TEST(Grid, FoldAtAPartJunctionDemotedOntoItsOwnPart) {
  test::AnalyticCad cad;
  const Index v0 = cad.add_vertex(Vec3(1, 0, 1)), v1 = cad.add_vertex(Vec3(1, 2, 1));
  const Index v2 = cad.add_vertex(Vec3(2, 0, 1)), v3 = cad.add_vertex(Vec3(2, 2, 1));
  const Index v4 = cad.add_vertex(Vec3(1, 0, 2)), v5 = cad.add_vertex(Vec3(1, 2, 2));
  const Index v6 = cad.add_vertex(Vec3(1, 0, 0)), v7 = cad.add_vertex(Vec3(1, 2, 0));
  ASSERT_EQ(cad.add_line(v0, v1), 0);
  for (const auto& [p, q] : std::vector<std::pair<Index, Index>>{
           {v1, v3}, {v3, v2}, {v2, v0}, {v0, v4}, {v4, v5}, {v5, v1}, {v0, v6}, {v6, v7}, {v7, v1}})
    cad.add_line(p, q);
  ASSERT_EQ(cad.add_plane_polygon({v0, v1, v3, v2}), 0);  // part 0's bottom, outward -z
  ASSERT_EQ(cad.add_plane_polygon({v0, v6, v7, v1}), 1);  // the pin's side below, outward +x
  ASSERT_EQ(cad.add_plane_polygon({v0, v4, v5, v1}), 2);  // the contact, outward -x of part 0
  ASSERT_EQ(cad.faces_of_curve(0), (std::vector<Index>{0, 1, 2}));
  Mesh m;
  const Index a = m.nodes.add(Vec3(1.0, 0.8, 1.0)), b = m.nodes.add(Vec3(1.1, 1.0, 1.0));
  const Index c = m.nodes.add(Vec3(1.0, 1.2, 1.0)), d = m.nodes.add(Vec3(1.05, 1.0, 1.0));
  std::vector<SkinQuad> skin(5);
  skin[0].q = {a, b, c, d};
  skin[0].part = 0;
  skin[0].face = 0;
  // a and c also carry the contact (interface quads of parts 0 and 1 up x = 1) and the pin's side
  // (outer quads of part 1 down x = 1): they own curve 0.
  for (int k = 0; k < 2; ++k) {
    const Index e = k ? c : a;
    const Vec3 x = m.nodes.point(e);
    const double s = k ? 0.2 : -0.2;
    for (int up = 0; up < 2; ++up) {
      const double z = up ? 1.0 : -1.0;
      SkinQuad& q = skin[1 + 2 * k + up];
      q.q = {e, m.nodes.add(x + Vec3(0, s, 0.05 * z)), m.nodes.add(x + Vec3(0, s, 0.25 * z)),
             m.nodes.add(x + Vec3(0, 0, 0.2 * z))};
      q.part = up ? 0 : 1;
      q.other = up ? 1 : -1;
      q.face = up ? 2 : 1;
    }
  }
  SkinOwnerReport rep;
  own_skin_nodes(m, skin, cad, 0.2, rep);
  EXPECT_EQ(m.nodes.owner(a).dim, OwnerDim::kCurve);
  EXPECT_EQ(m.nodes.owner(c).dim, OwnerDim::kCurve);
  EXPECT_EQ(m.nodes.owner(b).dim, OwnerDim::kSurface);
  EXPECT_EQ(m.nodes.owner_id[b], 0);
  EXPECT_EQ(rep.demoted, 1);
  EXPECT_EQ(m.nodes.owner(d).dim, OwnerDim::kSurface);
  EXPECT_EQ(m.nodes.owner_id[d], 2);  // the contact, not the pin's side
  EXPECT_NEAR(m.nodes.point(d).x(), 1.0, 1e-12);
  EXPECT_GT(m.nodes.point(d).z(), 1.01);  // up into the block's side of the rim
}

// A node on the skin of two parts takes a curve that bounds both. Part 1 (a bracket, z < 0) has
// its top face 1 (z = 0, x in [0, 0.3]) and side face 0 (x = 0) meeting at curve 0 (x = z = 0);
// part 0 (a bolt head on it, x in [0.3, 2], z in [0, 1]) has the contact face 2 (z = 0) with the
// bracket and its side face 3 (x = 0.3), meeting the bracket's top at curve 1 (x = 0.3, z = 0).
// Node n at (0, 1, 0), on curve 0, is a corner of both parts' skins (as1_assembly --align: a bolt
// head's staircase corner on the L-bracket's edge x = 125 where the head's rim, tangent to that
// edge, runs 3 inside it; the bolt's three hexes there 0.19). Nearest, curve 0 bounds none of the
// bolt's faces and would put a bolt node off the bolt: n takes curve 1.
TEST(Grid, NodeOfTwoPartsTakesACurveOfBoth) {
  test::AnalyticCad cad;
  const Index v0 = cad.add_vertex(Vec3(0, 0, 0)), v1 = cad.add_vertex(Vec3(0, 2, 0));
  const Index v2 = cad.add_vertex(Vec3(0.3, 0, 0)), v3 = cad.add_vertex(Vec3(0.3, 2, 0));
  const Index v4 = cad.add_vertex(Vec3(0, 0, -1)), v5 = cad.add_vertex(Vec3(0, 2, -1));
  const Index v6 = cad.add_vertex(Vec3(2, 0, 0)), v7 = cad.add_vertex(Vec3(2, 2, 0));
  const Index v8 = cad.add_vertex(Vec3(0.3, 0, 1)), v9 = cad.add_vertex(Vec3(0.3, 2, 1));
  ASSERT_EQ(cad.add_line(v0, v1), 0);
  ASSERT_EQ(cad.add_line(v2, v3), 1);
  for (const auto& [p, q] : std::vector<std::pair<Index, Index>>{{v0, v2},
                                                                 {v3, v1},
                                                                 {v1, v5},
                                                                 {v5, v4},
                                                                 {v4, v0},
                                                                 {v2, v6},
                                                                 {v6, v7},
                                                                 {v7, v3},
                                                                 {v2, v8},
                                                                 {v8, v9},
                                                                 {v9, v3}})
    cad.add_line(p, q);
  ASSERT_EQ(cad.add_plane_polygon({v0, v1, v5, v4}), 0);  // bracket side, outward -x
  ASSERT_EQ(cad.add_plane_polygon({v0, v2, v3, v1}), 1);  // bracket top, outward +z
  ASSERT_EQ(cad.add_plane_polygon({v2, v6, v7, v3}), 2);  // the contact
  ASSERT_EQ(cad.add_plane_polygon({v2, v8, v9, v3}), 3);  // bolt side, outward -x
  ASSERT_EQ(cad.faces_of_curve(1), (std::vector<Index>{1, 2, 3}));
  Mesh m;
  const Index n = m.nodes.add(Vec3(0, 1, 0));
  std::vector<SkinQuad> skin;
  // Each quad: n and three nodes stepped from it along the quad's face (d1, d2).
  for (const auto& [part, other, face, d1, d2] :
       std::vector<std::tuple<int, int, Index, Vec3, Vec3>>{
           {1, -1, 0, Vec3(0, 0.2, 0), Vec3(0, 0, -0.2)},
           {1, -1, 1, Vec3(0, 0.2, 0), Vec3(0.1, 0, 0)},
           {0, 1, 2, Vec3(0, -0.2, 0), Vec3(0.45, 0, 0)},
           {0, -1, 3, Vec3(0, -0.2, 0), Vec3(0.3, 0, 0.2)}}) {
    SkinQuad s;
    const Vec3 x = m.nodes.point(n);
    s.q = {n, m.nodes.add(x + d1), m.nodes.add(x + d1 + d2), m.nodes.add(x + d2)};
    s.part = part;
    s.other = other;
    s.face = face;
    skin.push_back(s);
  }
  SkinOwnerReport rep;
  own_skin_nodes(m, skin, cad, 0.2, rep);
  EXPECT_EQ(m.nodes.owner_dim[n], OwnerDim::kCurve);
  EXPECT_EQ(m.nodes.owner_id[n], 1);
  EXPECT_NEAR((m.nodes.point(n) - Vec3(0.3, 1, 0)).norm(), 0.0, 1e-9);
}

// The skin of the short-curve cases below, at a corner of the box 2 x 2 x 0.15 (faces: 0 x = 0,
// 2 y = 0, 4 z = 0, 5 z = 0.15): n1 near vertex 0 on faces 0, 2, 4, n2 near vertex 4 on 0, 2, 5,
// the quad n1 x n2 y bent over the vertical edge (curve 2), y on that edge below vertex 4. A case
// adds its own nodes and quads, then calls own().
struct ShortCurveSkin {
  Mesh m;
  std::vector<SkinQuad> skin;
  Index n1, n2, x, y;
  Index at(double px, double py, double pz) { return m.nodes.add(Vec3(px, py, pz)); }
  void quad(std::array<Index, 4> q, Index face) {
    SkinQuad s;
    s.q = q;
    s.face = face;
    skin.push_back(s);
  }
  ShortCurveSkin() {
    n1 = at(0.01, 0.01, -0.01);
    n2 = at(0.01, 0.01, 0.12);
    x = at(0.0, 0.2, 0.07);
    y = at(0.02, 0.0, 0.1);
    quad({n1, x, n2, y}, 0);
    quad({n1, y, at(0.2, 0.0, 0.1), at(0.2, 0.0, -0.01)}, 2);
    quad({n1, at(0.2, 0.01, 0.0), at(0.2, 0.2, 0.0), at(0.01, 0.2, 0.0)}, 4);
    quad({n2, at(0.01, 0.2, 0.15), at(0.2, 0.2, 0.15), at(0.2, 0.01, 0.15)}, 5);
    quad({y, n2, at(0.2, 0.0, 0.16), at(0.2, 0.0, 0.1)}, 2);
  }
  void own(const CadQuery& cad) {
    SkinOwnerReport rep;
    own_skin_nodes(m, skin, cad, 0.2, rep);
  }
};

// A sharp curve shorter than a cell whose end vertices went to two skin nodes with no edge between
// them: the box 2 x 2 x 0.15 has its vertical edge x = y = 0 (curve 2, vertices 0 and 4) under the
// cell size 0.2. n1 holds vertex 0 and n2 vertex 4, diagonal in the quad q = n1 x n2 y bent over
// that edge; y, on the edge 0.05 below vertex 4, is their common neighbour. Without a skin edge of
// its own the curve runs across q's diagonal (pump_housing's 2-long curves at vertices 72 and 88).
// y takes vertex 4 (skin_owners.cpp pair_short_curve_ends), so the curve is the skin edge n1 y,
// and n2 goes onto a curve of vertex 4 other than curve 2 (on curve 2, which is shorter than h,
// it would end on top of n1 or mid-curve, and the curve would not be one edge).
TEST(Grid, ShortCurveBetweenTwoVertexNodesBecomesOneEdge) {
  const test::AnalyticCad cad = test::make_box(2.0, 2.0, 0.15);
  ASSERT_EQ(cad.vertices_of_curve(2), (std::array<Index, 2>{0, 4}));
  ShortCurveSkin k;
  Mesh& m = k.m;
  const Index n1 = k.n1, n2 = k.n2, y = k.y;
  k.own(cad);
  EXPECT_EQ(m.nodes.owner_dim[n1], OwnerDim::kVertex);
  EXPECT_EQ(m.nodes.owner_id[n1], 0);
  EXPECT_EQ(m.nodes.owner_dim[y], OwnerDim::kVertex);
  EXPECT_EQ(m.nodes.owner_id[y], 4);
  EXPECT_NE(m.nodes.owner_dim[n2], OwnerDim::kVertex);
  EXPECT_FALSE(m.nodes.owner_dim[n2] == OwnerDim::kCurve && m.nodes.owner_id[n2] == 2);
  EXPECT_GT((m.nodes.point(n2) - cad.vertex_point(4)).norm(), 0.05);
  EXPECT_GT((m.nodes.point(n2) - m.nodes.point(n1)).norm(), 0.05);  // 0.25 h: not collapsed
  EXPECT_GT((m.nodes.point(n2) - m.nodes.point(y)).norm(), 0.05);
}

// The same skin with one more common neighbour of n1 and n2, w, a node of face 0 alone (its
// quad n1 w n2 z is on face 0) and nearer vertex 4 than y: it carries neither curve 2's face 2 nor
// lies on a curve of vertex 4, so it is not snapped onto the vertex (a face node moved up to a
// cell folds its other quads); y, on curve 2, takes vertex 4 as before and w stays on face 0.
TEST(Grid, ShortCurveVertexNotGivenToANodeOfAnotherFace) {
  const test::AnalyticCad cad = test::make_box(2.0, 2.0, 0.15);
  ShortCurveSkin k;
  Mesh& m = k.m;
  const Index n1 = k.n1, y = k.y;
  const Index w = k.at(0.0, 0.03, 0.14), z = k.at(0.0, 0.1, 0.07);
  k.quad({n1, w, k.n2, z}, 0);
  k.own(cad);
  EXPECT_EQ(m.nodes.owner_dim[n1], OwnerDim::kVertex);
  EXPECT_EQ(m.nodes.owner_id[n1], 0);
  EXPECT_EQ(m.nodes.owner_dim[y], OwnerDim::kVertex);
  EXPECT_EQ(m.nodes.owner_id[y], 4);
  EXPECT_EQ(m.nodes.owner_dim[w], OwnerDim::kSurface);
  EXPECT_EQ(m.nodes.owner_id[w], 0);
}

// The short edge of the box 2 x 2 x 0.15 again (curve 2, vertices 0 and 4, under the cell 0.2),
// its vertex nodes n1 and n2 with no common neighbour: y, on curve 2 beside n1, is across the quad
// n2 s y t (face 2) from n2. y takes vertex 4, so the curve is the
// skin edge n1 y, and n2 goes onto another curve of vertex 4 (pump_housing --align, the 2-long
// line C67: vertex 65's node beside a C69 node across a quad from vertex 64's, 3 invalid hexes).
TEST(Grid, ShortCurveVertexGivenToTheNeighbourAcrossAQuadFromIt) {
  const test::AnalyticCad cad = test::make_box(2.0, 2.0, 0.15);
  ASSERT_EQ(cad.vertices_of_curve(2), (std::array<Index, 2>{0, 4}));
  ShortCurveSkin k;  // for its helpers: its own quads are replaced
  k.skin.clear();
  const Index n1 = k.n1, n2 = k.n2, y = k.at(0.0, 0.0, 0.05);
  const Index s = k.at(0.05, 0.0, 0.14), t = k.at(0.1, 0.0, 0.12);
  k.quad({n2, s, y, t}, 2);
  k.quad({n2, k.at(0.0, 0.1, 0.15), k.at(0.0, 0.2, 0.14), k.at(0.0, 0.1, 0.1)}, 0);
  k.quad({n1, y, k.at(0.1, 0.0, 0.05), k.at(0.1, 0.0, -0.01)}, 2);
  k.quad({n1, k.at(0.1, 0.01, 0.0), k.at(0.1, 0.1, 0.0), k.at(0.01, 0.1, 0.0)}, 4);
  k.quad({n1, k.at(0.0, 0.1, -0.01), k.at(0.0, 0.1, 0.05), y}, 0);
  k.quad({n2, k.at(0.01, 0.1, 0.15), k.at(0.1, 0.1, 0.15), k.at(0.1, 0.01, 0.15)}, 5);
  k.quad({n2, t, k.at(0.2, 0.0, 0.12), k.at(0.2, 0.0, 0.15)}, 2);
  k.own(cad);
  Mesh& m = k.m;
  EXPECT_EQ(m.nodes.owner_dim[n1], OwnerDim::kVertex);
  EXPECT_EQ(m.nodes.owner_id[n1], 0);
  EXPECT_EQ(m.nodes.owner_dim[y], OwnerDim::kVertex);
  EXPECT_EQ(m.nodes.owner_id[y], 4);
  EXPECT_NE(m.nodes.owner_dim[n2], OwnerDim::kVertex);
  EXPECT_GT((m.nodes.point(n2) - cad.vertex_point(4)).norm(), 0.05);
}

// The same box, but y shares its two neighbours s and t with n2 without being across a quad from
// it: n2 s p t is one quad, y s and y t edges of two others (a staircase node). y is not given
// vertex 4 (review A1: two common neighbours alone let it snap from two quads away), and n2
// keeps it.
TEST(Grid, ShortCurveVertexNotGivenToANodeSharingTwoNeighboursOutsideAQuad) {
  const test::AnalyticCad cad = test::make_box(2.0, 2.0, 0.15);
  ASSERT_EQ(cad.vertices_of_curve(2), (std::array<Index, 2>{0, 4}));
  ShortCurveSkin k;  // for its helpers: its own quads are replaced
  k.skin.clear();
  const Index n1 = k.n1, n2 = k.n2, y = k.at(0.0, 0.0, 0.05);
  const Index s = k.at(0.05, 0.0, 0.14), t = k.at(0.1, 0.0, 0.12);
  k.quad({n2, s, k.at(0.09, 0.0, 0.14), t}, 2);
  k.quad({y, k.at(0.02, 0.0, 0.08), k.at(0.04, 0.0, 0.1), s}, 2);
  k.quad({y, t, k.at(0.12, 0.0, 0.08), k.at(0.08, 0.0, 0.05)}, 2);
  k.quad({n2, k.at(0.0, 0.1, 0.15), k.at(0.0, 0.2, 0.14), k.at(0.0, 0.1, 0.1)}, 0);
  k.quad({n1, y, k.at(0.1, 0.0, 0.03), k.at(0.1, 0.0, -0.01)}, 2);
  k.quad({n1, k.at(0.1, 0.01, 0.0), k.at(0.1, 0.1, 0.0), k.at(0.01, 0.1, 0.0)}, 4);
  k.quad({n1, k.at(0.0, 0.1, -0.01), k.at(0.0, 0.1, 0.05), y}, 0);
  k.quad({n2, k.at(0.01, 0.1, 0.15), k.at(0.1, 0.1, 0.15), k.at(0.1, 0.01, 0.15)}, 5);
  k.quad({n2, t, k.at(0.2, 0.0, 0.12), k.at(0.2, 0.0, 0.15)}, 2);
  k.own(cad);
  Mesh& m = k.m;
  EXPECT_EQ(m.nodes.owner_dim[n1], OwnerDim::kVertex);
  EXPECT_EQ(m.nodes.owner_id[n1], 0);
  EXPECT_NE(m.nodes.owner_dim[y], OwnerDim::kVertex);
  EXPECT_EQ(m.nodes.owner_dim[n2], OwnerDim::kVertex);
  EXPECT_EQ(m.nodes.owner_id[n2], 4);
}

// The same skin, but curve 2 is a half-circle of radius 0.075 from vertex 0 to vertex 4 (its
// geometry alone is changed, bulging into x > 0 where the nodes are): its chord, 0.15, is under
// the cell size 0.2 but its length, 0.236, is over it, so it is not made one skin edge (one edge
// would cut the arc): y stays off the vertex and n2 keeps vertex 4.
TEST(Grid, ShortChordArcLongerThanACellKeepsItsNodes) {
  test::AnalyticCad cad = test::make_box(2.0, 2.0, 0.15);
  ASSERT_EQ(cad.vertices_of_curve(2), (std::array<Index, 2>{0, 4}));
  test::AnalyticCad::Curve& arc = cad.curves[2];
  arc.kind = test::AnalyticCad::CurveKind::kCircle;
  arc.c = Vec3(0, 0, 0.075);
  arc.ex = Vec3(0, 0, -1);
  arc.ey = Vec3(1, 0, 0);
  arc.r = 0.075;
  arc.lo = 0.0;
  arc.hi = std::acos(-1.0);
  ASSERT_NEAR((cad.eval_curve(2, arc.hi).p - cad.vertex_point(4)).norm(), 0.0, 1e-12);
  ShortCurveSkin k;
  Mesh& m = k.m;
  const Index n1 = k.n1, n2 = k.n2, y = k.y;
  k.own(cad);
  EXPECT_EQ(m.nodes.owner_dim[n1], OwnerDim::kVertex);
  EXPECT_EQ(m.nodes.owner_id[n1], 0);
  EXPECT_EQ(m.nodes.owner_dim[n2], OwnerDim::kVertex);
  EXPECT_EQ(m.nodes.owner_id[n2], 4);
  EXPECT_NE(m.nodes.owner_dim[y], OwnerDim::kVertex);
}

// A skin quad a b c d labelled with face 2 (y = 0) of a box, a and b on the edge y = z = 0 (curve
// 0, between faces 2 and 4), c on face 4 (z = 0) 0.002 across the edge and d up face 2: the
// corner at b is 179.6 degrees and c, sliding on face 4, cannot open it. demote_flat_corners puts
// c onto face 2, 0.03 (a tenth of its quad edges) towards d. With the corner at 141 degrees
// nothing moves.
TEST(Grid, FlatCornerAtACurveNodeDemoted) {
  const test::AnalyticCad cad = test::make_box(2.0, 2.0, 2.0);
  for (const double cy : {0.002, 0.25}) {
    Mesh m;
    const CadQuery& q = cad;
    auto add = [&](const Vec3& x, OwnerDim dim, Index id) {
      const Projection p = dim == OwnerDim::kCurve ? q.project_to_curve(id, x) : q.project_to_face(id, x);
      EXPECT_TRUE(p.ok);
      return m.nodes.add(p.p, {dim, id, p.u, p.v});
    };
    const Index a = add(Vec3(0.7, 0, 0), OwnerDim::kCurve, 0), b = add(Vec3(1.0, 0, 0), OwnerDim::kCurve, 0);
    const Index c = add(Vec3(1.3, cy, 0), OwnerDim::kSurface, 4), d = add(Vec3(1.2, 0, 0.25), OwnerDim::kSurface, 2);
    std::vector<SkinQuad> skin(1);
    skin[0].q = {a, b, c, d};
    skin[0].face = 2;
    std::vector<Index> held;
    const Index moved = demote_flat_corners(m, skin, cad, held);
    if (cy > 0.1) {
      EXPECT_EQ(moved, 0);
      EXPECT_EQ(m.nodes.owner_id[c], 4);
      continue;
    }
    EXPECT_EQ(moved, 1);
    EXPECT_EQ(m.nodes.owner_dim[c], OwnerDim::kSurface);
    EXPECT_EQ(m.nodes.owner_id[c], 2);
    EXPECT_NEAR(m.nodes.point(c).y(), 0.0, 1e-12);
    EXPECT_GT(m.nodes.point(c).z(), 0.02);
    EXPECT_EQ(held, std::vector<Index>{c});
    // The corner at b is no longer flat.
    const Vec3 ea = m.nodes.point(a) - m.nodes.point(b), ec = m.nodes.point(c) - m.nodes.point(b);
    EXPECT_LT(std::acos(ea.dot(ec) / ea.norm() / ec.norm()) * 180 / std::acos(-1.0), 176.0);
  }
}


// A box L x W x D whose front face y = 0 is split by the line x = s into two coplanar faces: the
// vertices (s, 0, 0) and (s, 0, D) end two sharp rim curves that continue each other (180 degrees)
// and the smooth split line. They are no corners (skin_owners.cpp sharp_corner): no node holds
// them, the rim chains run on through them, every node on a rim curve owns a rim curve.
struct SplitBox {
  test::AnalyticCad cad;
  TriangulatedPart part;
};
SplitBox split_box(double L, double W, double D, double s) {
  SplitBox b;
  test::AnalyticCad& c = b.cad;
  for (int i = 0; i < 8; ++i) c.add_vertex(Vec3((i & 1) ? L : 0.0, (i & 2) ? W : 0.0, (i & 4) ? D : 0.0));
  const Index v8 = c.add_vertex(Vec3(s, 0, 0)), v9 = c.add_vertex(Vec3(s, 0, D));
  for (int a = 0; a < 8; ++a)
    for (int bit = 1; bit < 8; bit <<= 1)
      if (!(a & bit) && !(bit == 1 && (a == 0 || a == 4))) c.add_line(a, a | bit);
  c.add_line(0, v8); c.add_line(v8, 1); c.add_line(4, v9); c.add_line(v9, 5); c.add_line(v8, v9);
  // Corners counter-clockwise about the outward normal.
  const std::vector<std::vector<Index>> polys = {
      {0, 2, 3, 1, v8}, {4, v9, 5, 7, 6}, {0, v8, v9, 4}, {v8, 1, 5, v9},
      {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  std::vector<Index> fs;
  b.part.points = c.verts;
  for (const auto& poly : polys) {
    const Index f = c.add_plane_polygon(poly);
    fs.push_back(f);
    for (std::size_t k = 1; k + 1 < poly.size(); ++k) {
      const Vec3 &p0 = c.verts[poly[0]], &p1 = c.verts[poly[k]], &p2 = c.verts[poly[k + 1]];
      if ((p1 - p0).cross(p2 - p0).norm() < 1e-12) continue;
      b.part.triangles.push_back({poly[0], poly[k], poly[k + 1]});
      b.part.triangle_face.push_back(f);
    }
  }
  c.add_volume(fs);
  return b;
}

// Skin nodes past such a vertex whose quads carry only the faces of the curve before it: two
// nodes at x = 1.8 and 2.0 near the bottom front rim of split_box(3.3, 2.7, 2.1, 1.61), each on a
// quad of the bottom (face 0) and one of the front face left of the split (face 2), which share
// only the rim curve x < 1.61. Projected onto that curve they both ran to its end, the vertex
// (1.61, 0, 0), which no node holds: a collapsed edge. They take the continuing curve instead
// (skin_owners.cpp node_owner) and keep their own x.
TEST(Grid, NodePastAContinuingVertexTakesTheNextCurve) {
  const SplitBox sb = split_box(3.3, 2.7, 2.1, 1.61);
  const Index first_rim = static_cast<Index>(sb.cad.curves.size()) - 5;  // (0, v8), then (v8, 1)
  Mesh m;
  auto at = [&](double x, double y, double z) { return m.nodes.add(Vec3(x, y, z)); };
  const Index n0 = at(1.8, 0.05, 0.05), n1 = at(2.0, 0.05, 0.05);
  std::vector<SkinQuad> skin(2);
  skin[0].q = {n0, n1, at(2.0, 0.25, 0.05), at(1.8, 0.25, 0.05)};
  skin[0].face = 0;
  skin[1].q = {n0, at(1.8, 0.05, 0.25), at(2.0, 0.05, 0.25), n1};
  skin[1].face = 2;
  SkinOwnerReport rep;
  own_skin_nodes(m, skin, sb.cad, 0.2, rep);
  for (const auto& [n, x] : std::vector<std::pair<Index, double>>{{n0, 1.8}, {n1, 2.0}}) {
    EXPECT_EQ(m.nodes.owner_dim[n], OwnerDim::kCurve);
    EXPECT_EQ(m.nodes.owner_id[n], first_rim + 1);
    EXPECT_NEAR((m.nodes.point(n) - Vec3(x, 0, 0)).norm(), 0.0, 1e-9);
  }
  EXPECT_GT((m.nodes.point(n0) - m.nodes.point(n1)).norm(), 0.19);
}

// A skin quad straddling such a vertex: a bottom quad (face 0) of split_box(3.3, 2.7, 2.1, 1.61)
// whose corners a, b, c run along the bottom front rim across the split, a on the curve left of
// it, b and c on the curve right of it, is flat at b. The two curves are one edge chain through
// the vertex (skin_owners.cpp continues, on_curve), so b is demoted: onto the front face right of
// the split (face 3), up from the rim. Were the chain cut at the vertex, a would not count as on
// b's curve and the quad would stay flat.
TEST(Grid, FlatQuadAcrossAContinuingVertexDemoted) {
  const double s = 1.61;
  const SplitBox sb = split_box(3.3, 2.7, 2.1, s);
  const Index first_rim = static_cast<Index>(sb.cad.curves.size()) - 5;
  Mesh m;
  auto at = [&](double x, double y, double z) { return m.nodes.add(Vec3(x, y, z)); };
  const Index a = at(s - 0.2, 0, 0), b = at(s + 0.05, 0, 0), c = at(s + 0.25, 0, 0);
  const Index d = at(s + 0.05, 0.2, 0);
  std::vector<SkinQuad> skin(3);
  skin[0].q = {a, b, c, d};
  skin[0].face = 0;
  skin[1].q = {a, at(s - 0.2, 0, 0.2), at(s - 0.4, 0, 0.2), at(s - 0.4, 0, 0)};
  skin[1].face = 2;
  skin[2].q = {b, at(s + 0.05, 0, 0.2), at(s + 0.25, 0, 0.2), c};
  skin[2].face = 3;
  SkinOwnerReport rep;
  own_skin_nodes(m, skin, sb.cad, 0.2, rep);
  EXPECT_EQ(m.nodes.owner_dim[a], OwnerDim::kCurve);
  EXPECT_EQ(m.nodes.owner_id[a], first_rim);
  EXPECT_EQ(m.nodes.owner_dim[c], OwnerDim::kCurve);
  EXPECT_EQ(m.nodes.owner_id[c], first_rim + 1);
  EXPECT_EQ(rep.demoted, 1);
  EXPECT_EQ(m.nodes.owner_dim[b], OwnerDim::kSurface);
  EXPECT_EQ(m.nodes.owner_id[b], 3);
  EXPECT_NEAR(m.nodes.point(b).y(), 0.0, 1e-12);
  EXPECT_GT(m.nodes.point(b).z(), 0.01);
}

TEST(Grid, VertexWhereTwoSharpCurvesContinueIsNoCorner) {
  const double L = 3.3, W = 2.7, D = 2.1;
  const SplitBox sb = split_box(L, W, D, 1.61);
  ASSERT_NEAR(enclosed_volume(sb.part), L * W * D, 1e-12);
  GridOptions o;
  o.size = 0.5;
  Mesh m;
  GridReport r;
  const Status s = mesh_one_part(sb.part, &sb.cad, o, m, r);
  ASSERT_NE(s.code, StatusCode::kBadInput) << s.message;
  expect_valid(m);
  EXPECT_EQ(r.skin.vertices, 8);  // the box corners, not the split's ends 8 and 9
  EXPECT_EQ(r.skin.vertices_captured, 8);
  // The box's 12 edges with the two front ones split: 14 sharp curves (the split line is smooth),
  // each owned by a node.
  EXPECT_EQ(r.skin.curves, 14);
  EXPECT_EQ(r.skin.curves_captured, 14);
  EXPECT_EQ(r.skin.projection_failures, 0);
  CadCheckOptions co;
  co.bbox_diagonal = std::sqrt(L * L + W * W + D * D);
  const CadCheckReport d = check_cad(m, sb.cad, co);
  EXPECT_LT(d.max_distance, 1e-9);
  EXPECT_EQ(d.off_owner, 0);
  for (Index v = 0; v < m.nodes.size(); ++v)
    if (m.nodes.owner_dim[v] == OwnerDim::kVertex) {
      EXPECT_LT(m.nodes.owner_id[v], 8);
    }
  // Every skin node on the front rims (y = 0, z = 0 or D) owns one of their four curves or a box
  // corner.
  const Index first_rim = static_cast<Index>(sb.cad.curves.size()) - 5;
  Index on_rims = 0;
  for (Index v = 0; v < m.nodes.size(); ++v) {
    const Vec3 p = m.nodes.point(v);
    if (std::abs(p.y()) > 1e-9 || (std::abs(p.z()) > 1e-9 && std::abs(p.z() - D) > 1e-9)) continue;
    ++on_rims;
    if (m.nodes.owner_dim[v] == OwnerDim::kVertex) continue;
    EXPECT_EQ(m.nodes.owner_dim[v], OwnerDim::kCurve) << p.transpose();
    EXPECT_GE(m.nodes.owner_id[v], first_rim);
    EXPECT_LT(m.nodes.owner_id[v], first_rim + 4);
  }
  EXPECT_GT(on_rims, 2 * static_cast<Index>(L / 0.5));
  EXPECT_GE(hex_quality(m).sj.min, 0.3);
}

// A prism over the convex pentagon (0, 0), (1.6, 0), (3.2, 0.28), (3.2, 2.7), (0, 2.7), 2.1 tall: at
// (1.6, 0) its front turns by 9.9 degrees, so the two side faces there meet smoothly (the vertical
// line is no sharp curve) while the bottom and top rims turn by 9.9 degrees at its ends. Those two
// vertices are corners (skin_owners.cpp sharp_corner: rims continue each other only within 5
// degrees of straight, not within --sharp-angle): all 10 vertices are held by nodes.
TEST(Grid, RimTurningByTenDegreesIsACorner) {
  const std::vector<Vec3> p = {{0, 0, 0}, {1.6, 0, 0}, {3.2, 0.28, 0}, {3.2, 2.7, 0}, {0, 2.7, 0}};
  const double D = 2.1;
  const Index n = static_cast<Index>(p.size());
  test::AnalyticCad c;
  for (const Vec3& x : p) c.add_vertex(x);
  for (const Vec3& x : p) c.add_vertex(x + Vec3(0, 0, D));
  for (Index i = 0; i < n; ++i) {
    c.add_line(i, (i + 1) % n);
    c.add_line(n + i, n + (i + 1) % n);
    c.add_line(i, n + i);
  }
  std::vector<std::vector<Index>> polys = {{0, 4, 3, 2, 1}, {5, 6, 7, 8, 9}};
  for (Index i = 0; i < n; ++i) polys.push_back({i, (i + 1) % n, n + (i + 1) % n, n + i});
  TriangulatedPart part;
  part.points = c.verts;
  std::vector<Index> fs;
  for (const auto& poly : polys) {
    const Index f = c.add_plane_polygon(poly);
    fs.push_back(f);
    for (std::size_t k = 1; k + 1 < poly.size(); ++k) {
      part.triangles.push_back({poly[0], poly[k], poly[k + 1]});
      part.triangle_face.push_back(f);
    }
  }
  c.add_volume(fs);
  const double area = 3.2 * 2.7 - 0.5 * 1.6 * 0.28;
  ASSERT_NEAR(enclosed_volume(part), area * D, 1e-12);
  GridOptions o;
  o.size = 0.5;
  Mesh m;
  GridReport r;
  const Status s = mesh_one_part(part, &c, o, m, r);
  ASSERT_NE(s.code, StatusCode::kBadInput) << s.message;
  EXPECT_EQ(r.skin.vertices, 10);
  EXPECT_EQ(r.skin.vertices_captured, 10);
  EXPECT_EQ(r.skin.curves, 14);  // 15 lines less the smooth vertical at the turn
  EXPECT_EQ(r.skin.curves_captured, 14);
  for (const Index v : {Index{1}, Index{6}}) {
    Index held = 0;
    for (Index k = 0; k < m.nodes.size(); ++k)
      held += m.nodes.owner_dim[k] == OwnerDim::kVertex && m.nodes.owner_id[k] == v;
    EXPECT_EQ(held, 1) << "vertex " << v;
  }
  expect_valid(m);
  EXPECT_GE(hex_quality(m).sj.min, 0.25);  // 0.3033 measured
}
}  // namespace
}  // namespace geode
