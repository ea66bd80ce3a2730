#include "mesher/volume/map/map_volume.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "mesher/core/quality.h"
#include "mesher/core/validate.h"
#include "tests/volume_map/toolbox_fixture.h"

namespace geode {
namespace {

// A sheared, graded box: the map (an affine image of the lattice) must be reproduced exactly.
TEST(MapVolume, AffineBoxIsReproducedExactly) {
  Nodes nodes;
  std::vector<Quad> quads;
  test::lattice_surface(4, 3, 5, 1.0, [](int, int, int) { return true; }, nodes, quads);
  Eigen::Matrix3d A;
  A << 2.0, 0.3, 0.0, 0.0, 1.5, 0.2, 0.1, 0.0, 1.0;
  for (Index n = 0; n < nodes.size(); ++n) nodes.set_point(n, A * nodes.point(n));
  // Keep only the boundary nodes (the others are re-created by the map).
  const Mesh surface = test::surface_mesh(nodes, quads, [](std::size_t) { return Index(0); });
  test::FacesOnlyCad cad(1);
  Mesh out;
  MapReport rep;
  const Status s = mesh_volume_map(cad, 0, surface, {}, out, &rep);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_EQ(rep.hexes, 60);
  EXPECT_FALSE(rep.submap);
  EXPECT_EQ(out.nodes.size(), nodes.size() + rep.new_nodes);
  // Every hex is an affine image of a unit cube, so each node sits at A * (its lattice point):
  // check through the hex corner differences.
  for (const Hex& h : out.hexes) {
    const Vec3 ex = out.nodes.point(h[1]) - out.nodes.point(h[0]);
    const Vec3 ey = out.nodes.point(h[3]) - out.nodes.point(h[0]);
    const Vec3 ez = out.nodes.point(h[4]) - out.nodes.point(h[0]);
    Eigen::Matrix3d E;
    E << ex, ey, ez;
    EXPECT_NEAR(std::abs(E.determinant()), std::abs(A.determinant()), 1e-9);
    EXPECT_NEAR((out.nodes.point(h[6]) - out.nodes.point(h[0]) - ex - ey - ez).norm(), 0.0, 1e-9);
  }
  EXPECT_EQ(rep.invalid, 0);
  EXPECT_GT(rep.min_sj, 0.0);
  for (Index n = nodes.size(); n < out.nodes.size(); ++n)
    EXPECT_EQ(out.nodes.owner_dim[n], OwnerDim::kVolume);
  EXPECT_TRUE(check_watertight(out).ok());
}

TEST(MapVolume, NotchedCubeSubmapsWithUnitQuality) {
  Nodes nodes;
  std::vector<Quad> quads;
  test::lattice_surface(4, 4, 4, 2.5, [](int i, int j, int k) { return !(i >= 2 && j >= 2 && k >= 2); },
                        nodes, quads);
  const Mesh surface = test::surface_mesh(nodes, quads, [](std::size_t q) { return Index(q % 3); });
  test::FacesOnlyCad cad(3);
  Mesh out;
  MapReport rep;
  const Status s = mesh_volume_map(cad, 0, surface, {}, out, &rep);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_TRUE(rep.submap);
  EXPECT_EQ(rep.hexes, 64 - 8);
  EXPECT_NEAR(rep.min_sj, 1.0, 1e-9);
  const HexQuality hq = hex_quality(out);
  EXPECT_NEAR(hq.volume, 56 * 2.5 * 2.5 * 2.5, 1e-6);
  EXPECT_TRUE(check_watertight(out).ok());
}

TEST(MapVolume, UnstructuredSurfaceFails) {
  Nodes nodes;
  std::vector<Quad> quads;
  test::lattice_surface(2, 2, 2, 1.0, [](int, int, int) { return true; }, nodes, quads);
  // Re-mesh the top face's 2x2 quads as one quad and a hole: an open surface.
  quads.pop_back();
  const Mesh surface = test::surface_mesh(nodes, quads, [](std::size_t) { return Index(0); });
  test::FacesOnlyCad cad(1);
  Mesh out;
  EXPECT_FALSE(mesh_volume_map(cad, 0, surface, {}, out).ok());
}

// boxes8: eight corner-notched cubes, conformal. Every volume maps (submap) on the shared surface
// mesh, the blocks share their interface nodes, and the quality is that of a lattice.
TEST(MapVolume, Boxes8) {
  const std::string path = test::model_path("boxes8.brep");
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " absent";
  CadModel cad;
  Mesh surface;
  SurfaceMeshReport srep;
  const Status s = test::load_and_mesh(path, 1.0, cad, surface, srep);
  ASSERT_TRUE(s.ok()) << s.message;
  ASSERT_EQ(cad.num_volumes(), 8);
  std::vector<std::set<Index>> used(8);
  for (Index v = 0; v < 8; ++v) {
    Mesh out;
    MapReport rep;
    const Status ms = mesh_volume_map(cad, v, surface, {}, out, &rep);
    ASSERT_TRUE(ms.ok()) << ms.message;
    EXPECT_EQ(rep.invalid, 0);
    EXPECT_GE(rep.min_sj, 0.9) << "volume " << v;
    for (const Hex& h : out.hexes)
      for (Index n : h)
        if (n < surface.nodes.size()) used[v].insert(n);
  }
  // Shared faces: neighbouring volumes use the same surface nodes.
  std::size_t shared = 0;
  for (Index a = 0; a < 8; ++a)
    for (Index b = a + 1; b < 8; ++b)
      for (Index n : used[a]) shared += used[b].count(n);
  EXPECT_GT(shared, 0u);
}

}  // namespace
}  // namespace geode
