#include "mesher/sheet/pillow.h"

#include <gtest/gtest.h>

#include <cmath>

#include "mesher/core/quality.h"
#include "mesher/core/validate.h"
#include "mesher/sheet/dual.h"
#include "tests/sheet/sheet_meshes.h"

namespace geode {
namespace {

void expect_valid_conformal(const Mesh& m) {
  for (Index h = 0; h < m.num_hexes(); ++h) ASSERT_TRUE(hex_valid_exact(m.hex_points(h))) << h;
  const ConformityReport c = check_conformity(m);
  EXPECT_TRUE(c.ok()) << "nonmanifold " << c.nonmanifold_faces << " orient "
                      << c.orientation_mismatch << " dup nodes " << c.duplicate_nodes
                      << " unused " << c.unused_nodes << " dup hexes " << c.duplicate_hexes;
  EXPECT_TRUE(check_watertight(m).ok());
}

TEST(Pillow, OneHexGivesSeven) {
  const Mesh m = test::grid_mesh(1, 1, 1);
  Mesh out;
  PillowReport r;
  ASSERT_TRUE(pillow(m, {0}, {}, out, {}, &r).ok());
  EXPECT_EQ(out.num_hexes(), 7);
  EXPECT_EQ(out.nodes.size(), 16);
  EXPECT_EQ(r.pillow_quads, 6);
  expect_valid_conformal(out);
  EXPECT_NEAR(hex_quality(out).volume, 1.0, 1e-12);
  // The boundary keeps the original 8 nodes; the new sheet is one sheet through the 6 new hexes.
  const BoundaryFaces b = boundary_faces(build_faces(out.hexes));
  for (const Quad& q : b.quads)
    for (Index v : q) EXPECT_LT(v, 8);
  const SheetSet s = extract_sheets(out);
  EXPECT_EQ(s.num_sheets(), 4);
  EXPECT_TRUE(self_intersecting_sheets(s).empty());
}

TEST(Pillow, CentreOfAGrid) {
  const Mesh m = test::grid_mesh(3, 3, 3, 0.1);
  Mesh out;
  ASSERT_TRUE(pillow(m, {13}, {}, out).ok());
  EXPECT_EQ(out.num_hexes(), 27 - 1 + 7);
  EXPECT_EQ(out.nodes.size(), 64 + 8);
  expect_valid_conformal(out);
  EXPECT_NEAR(hex_quality(out).volume, hex_quality(m).volume, 1e-9);
}

TEST(Pillow, BoundaryRegionOfAGrid) {
  // A 2 x 2 x 1 block at a corner of the top layer of a 4 x 4 x 2 grid: 4 interior faces to each
  // of the two sides inside, 4 below, and 4 top + 2 + 2 side faces on the boundary.
  const Mesh m = test::grid_mesh(4, 4, 2);
  std::vector<Index> set;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) set.push_back(i + 4 * j + 16);
  Mesh out;
  PillowReport r;
  ASSERT_TRUE(pillow(m, set, {}, out, {}, &r).ok());
  EXPECT_EQ(r.pillow_quads, 2 + 2 + 4 + 4 + 2 + 2);
  EXPECT_EQ(out.num_hexes(), m.num_hexes() + r.pillow_quads);
  expect_valid_conformal(out);
  EXPECT_NEAR(hex_quality(out).volume, 32.0, 1e-9);
  // Without the boundary faces: only the 8 faces towards the rest of the grid.
  Mesh inner;
  PillowOptions o;
  o.at_boundary = false;
  ASSERT_TRUE(pillow(m, set, o, inner, {}, &r).ok());
  EXPECT_EQ(r.pillow_quads, 2 + 2 + 4);
  EXPECT_EQ(inner.num_hexes(), m.num_hexes() + 8);
  EXPECT_TRUE(check_conformity(inner).ok());
}

TEST(Pillow, WholeGridAtTheBoundaryKeepsOwners) {
  Mesh m = test::grid_mesh(2, 2, 2, 0.1);
  const test::AnalyticCad cad = test::make_box(2, 2, 2);
  test::own_by_box(m, cad, 2, 2, 2);
  std::vector<Index> all(8);
  for (Index h = 0; h < 8; ++h) all[h] = h;
  Mesh out;
  ASSERT_TRUE(pillow(m, all, {}, out).ok());
  EXPECT_EQ(out.num_hexes(), 8 + 24);
  expect_valid_conformal(out);
  EXPECT_TRUE(check_cad(out, cad).ok());
  for (Index v = 0; v < m.nodes.size(); ++v) EXPECT_EQ(out.nodes.owner_dim[v], m.nodes.owner_dim[v]);
  for (Index v = m.nodes.size(); v < out.nodes.size(); ++v)
    EXPECT_EQ(out.nodes.owner_dim[v], OwnerDim::kVolume);
}

TEST(Pillow, BadInput) {
  const Mesh m = test::grid_mesh(2, 1, 1);
  Mesh out;
  EXPECT_EQ(pillow(m, {}, {}, out).code, StatusCode::kBadInput);
  EXPECT_EQ(pillow(m, {5}, {}, out).code, StatusCode::kBadInput);
  PillowOptions o;
  o.at_boundary = false;
  EXPECT_EQ(pillow(m, {0, 1}, o, out).code, StatusCode::kBadInput);
}

// A layer of 9 hexes in a 5 x 5 x 5 grid pillowed with the copies 1/3 along the hex edges: the
// pillow sheet cuts the layer in three across it (the step of a 3-refinement), every copy at a
// node of the 3-subdivision, 18 pillow hexes on the layer's two sides and 12 at its rim.
TEST(Pillow, AlongEdgesCutsALayerInThree) {
  const Mesh m = test::grid_mesh(5, 5, 5);
  std::vector<Index> slab;
  for (Index h = 0; h < m.num_hexes(); ++h) {
    Vec3 c = Vec3::Zero();
    for (const Vec3& p : m.hex_points(h)) c += p / 8.0;
    if (c.x() > 1 && c.x() < 2 && c.y() > 1 && c.y() < 4 && c.z() > 1 && c.z() < 4) slab.push_back(h);
  }
  ASSERT_EQ(slab.size(), 9u);
  PillowOptions o;
  o.at_boundary = false;
  o.edge_fraction = 1.0 / 3.0;
  Mesh out;
  PillowReport r;
  ASSERT_TRUE(pillow(m, slab, o, out, {}, &r).ok());
  EXPECT_EQ(out.num_hexes(), 125 + 30);
  EXPECT_EQ(r.source_hex.size(), 30u);
  ASSERT_EQ(r.copied.size(), 32u);
  for (Index h = 0; h < out.num_hexes(); ++h) ASSERT_TRUE(hex_valid_exact(out.hex_points(h))) << h;
  EXPECT_TRUE(check_conformity(out).ok());
  EXPECT_NEAR(hex_quality(out).volume, 125.0, 1e-9);
  for (std::size_t k = 0; k < r.copied.size(); ++k) {
    const Vec3 p = out.nodes.point(m.nodes.size() + static_cast<Index>(k)) * 3.0;
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(p[a], std::round(p[a]), 1e-12) << k;
    EXPECT_EQ(r.parent_offsets[k + 1] - r.parent_offsets[k],
              1 + (m.nodes.y[r.copied[k]] == 1 || m.nodes.y[r.copied[k]] == 4) +
                  (m.nodes.z[r.copied[k]] == 1 || m.nodes.z[r.copied[k]] == 4));
  }
}

}  // namespace
}  // namespace geode
