#include "mesher/sheet/pillow.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace geode
