// The map bar of a surface for Geode, per CAD face (mesh_assembly.h face_map_min_sj, review A
// finding 4 on 6472bd2): a face that bounds only Geode volumes paves a map below 0.5, a face of a
// map or sweep volume keeps its map down to 0.2 (its faces must map); and mesh_surfaces meshes
// each face with its own bar (SurfaceMeshOptions::face_map_min_sj).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "geometry/cad_model.h"
#include "mesher/surface/mesh_surfaces.h"
#include "mesher/volume/route/mesh_assembly.h"

namespace fs = std::filesystem;

namespace geode {
namespace {

// compsolid_blocks.brep: two blocks sharing one face. Volume 0 by map, volume 1 by Geode: the
// shared face and volume 0's own faces keep 0.2; volume 1's own faces get 0.5. With both by Geode
// every face gets 0.5 (the rule as it was for a model without a map volume).
TEST(GeodeMapBar, AFaceOfAMapVolumeKeepsTheToolboxBar) {
  const std::string model = std::string(GEODE_MODELS_DIR) + "/compsolid_blocks.brep";
  if (!fs::exists(model)) GTEST_SKIP() << model << " absent";
  CadModel cad;
  ASSERT_TRUE(CadModel::load(model, cad).ok());
  ASSERT_EQ(cad.num_volumes(), 2);
  std::vector<Index> f0 = cad.faces_of_volume(0), f1 = cad.faces_of_volume(1);
  std::sort(f0.begin(), f0.end());
  std::sort(f1.begin(), f1.end());
  std::vector<VolumeRoute> routes(2);
  routes[0].scheme = VolumeScheme::kMap;
  routes[1].scheme = VolumeScheme::kGeode;
  const std::vector<double> bar = face_map_min_sj(cad, routes, 0.5, 0.2);
  ASSERT_EQ(static_cast<Index>(bar.size()), cad.num_faces());
  int shared = 0, geode_only = 0, map_only = 0;
  for (Index f = 0; f < cad.num_faces(); ++f) {
    const bool in0 = std::binary_search(f0.begin(), f0.end(), f);
    const bool in1 = std::binary_search(f1.begin(), f1.end(), f);
    if (in0 && in1) ++shared;
    if (in1 && !in0) ++geode_only;
    if (in0 && !in1) ++map_only;
    EXPECT_EQ(bar[f], in0 ? 0.2 : 0.5) << "face " << f;
  }
  EXPECT_GT(shared, 0);
  EXPECT_GT(geode_only, 0);
  EXPECT_GT(map_only, 0);
  routes[0].scheme = VolumeScheme::kGeode;
  for (double b : face_map_min_sj(cad, routes, 0.5, 0.2)) EXPECT_EQ(b, 0.5);
  routes[0].scheme = VolumeScheme::kSweep;
  const std::vector<double> sweep_bar = face_map_min_sj(cad, routes, 0.5, 0.2);
  for (Index f : f0) EXPECT_EQ(sweep_bar[f], 0.2) << "face " << f;
}

// square_duct.brep's third-leg faces 8 and 10 (parallelograms with a 31-degree corner) are
// congruent with the same interval counts, so face 10's map is what face 8's would be. On a surface
// at size 40 both map below 0.5 (0.476; measured on the wedge rule's intervals, size_sources.cpp;
// at the Geode run's 2 x 24.88 they map at 0.484 and paving does no better, so the map is kept).
// With bar 0.5 on face 8 and 0.2 on face 10, face 8 is paved (0.514) and face 10 keeps its map: the
// paved face must beat it, which it cannot if both faces were meshed with one bar.
TEST(GeodeMapBar, EachFaceIsMeshedWithItsOwnBar) {
  const std::string model = std::string(GEODE_MODELS_DIR) + "/square_duct.brep";
  if (!fs::exists(model)) GTEST_SKIP() << model << " absent";
  CadModel cad;
  ASSERT_TRUE(CadModel::load(model, cad).ok());
  ASSERT_GT(cad.num_faces(), 10);
  SurfaceMeshOptions so;
  so.size.size = 40.0;
  so.size.max_angle_deg = so.interval_build.max_angle_deg = 25.0;  // cmd_mesh.cpp's Geode surface
  so.apex_fan = true;
  so.face_map_min_sj.assign(cad.num_faces(), 0.5);
  so.face_map_min_sj[10] = 0.2;
  so.only_faces = {8, 10};
  Mesh m;
  SurfaceMeshReport rep;
  Context ctx;
  ASSERT_TRUE(mesh_surfaces(cad, so, m, rep, ctx).ok());
  EXPECT_EQ(rep.faces[10].scheme, "map");
  EXPECT_LT(rep.faces[10].min_sj, 0.5);
  EXPECT_NE(rep.faces[8].scheme, "map");
  EXPECT_GT(rep.faces[8].min_sj, rep.faces[10].min_sj + 0.02);
}

}  // namespace
}  // namespace geode
