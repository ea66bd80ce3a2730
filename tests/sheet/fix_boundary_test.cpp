#include "mesher/sheet/fix_boundary.h"

#include <gtest/gtest.h>

#include "mesher/core/quality.h"
#include "mesher/core/topology.h"
#include "mesher/core/validate.h"
#include "tests/sheet/sheet_meshes.h"

namespace geode {
namespace {

void expect_valid(const Mesh& m) {
  for (Index h = 0; h < m.num_hexes(); ++h) ASSERT_TRUE(hex_valid_exact(m.hex_points(h))) << h;
  EXPECT_TRUE(check_conformity(m).ok());
  EXPECT_TRUE(check_watertight(m).ok());
}

TEST(FixBoundary, FlatDihedralIsPillowed) {
  Mesh m = test::grid_mesh(1, 1, 1);
  m.nodes.set_point(2, Vec3(-3, 1, 0));  // faces y = 0 and x = 0 of the hex meet at about 162 deg
  m.nodes.set_point(6, Vec3(-3, 1, 1));
  ASSERT_TRUE(hex_valid_exact(m.hex_points(0)));
  const BoundaryDefects before = find_boundary_defects(m);
  EXPECT_EQ(before.bad_dihedral_hexes, 1);
  EXPECT_EQ(before.bad_dihedral_edges, 2);  // 162 and 18 degrees
  Mesh out;
  FixBoundaryReport r;
  ASSERT_TRUE(fix_boundary(m, nullptr, {}, out, &r).ok());
  EXPECT_TRUE(r.changed);
  EXPECT_EQ(out.num_hexes(), 7);
  EXPECT_EQ(r.after.bad_dihedral_hexes, 0);
  EXPECT_EQ(r.after.same_face_hexes, 0);
  expect_valid(out);
}

TEST(FixBoundary, TwoFacesOnOneCadFace) {
  Mesh m = test::grid_mesh(3, 2, 1);
  const BoundaryFaces bf = boundary_faces(build_faces(m.hexes));
  m.quads = bf.quads;
  m.quad_face.assign(bf.quads.size(), 0);
  for (std::size_t i = 0; i < bf.quads.size(); ++i) m.quad_face[i] = bf.side[i];  // face = side
  // Hex 0's bottom and front sides said to be on one CAD face: a fold as Geode leaves them.
  for (std::size_t i = 0; i < bf.quads.size(); ++i)
    if (bf.hex[i] == 0 && bf.side[i] == 4) m.quad_face[i] = 0;
  const BoundaryDefects before = find_boundary_defects(m);
  EXPECT_EQ(before.same_face_hexes, 1);
  EXPECT_EQ(before.hexes, std::vector<Index>{0});
  EXPECT_EQ(before.faces, (std::vector<Index>{0, 3, 5}));
  Mesh out;
  FixBoundaryReport r;
  ASSERT_TRUE(fix_boundary(m, nullptr, {}, out, &r).ok());
  EXPECT_EQ(r.after.same_face_hexes, 0);
  EXPECT_EQ(r.after.bad_dihedral_hexes, 0);
  EXPECT_EQ(out.num_hexes(), 6 + static_cast<Index>(bf.quads.size()));  // one hex per quad
  expect_valid(out);
}

TEST(FixBoundary, CleanMeshIsLeftAlone) {
  Mesh m = test::grid_mesh(2, 2, 2);
  const test::AnalyticCad cad = test::make_box(2, 2, 2);
  test::own_by_box(m, cad, 2, 2, 2);
  Mesh out;
  FixBoundaryReport r;
  ASSERT_TRUE(fix_boundary(m, &cad, {}, out, &r).ok());
  EXPECT_FALSE(r.changed);
  EXPECT_EQ(out.num_hexes(), 8);
  EXPECT_EQ(r.before.hexes.size(), 0u);
}

}  // namespace
}  // namespace geode
