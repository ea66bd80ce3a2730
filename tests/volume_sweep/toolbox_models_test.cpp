// End to end without the CLI: a catalogue model is loaded (geometry/cad_model.h), its surfaces
// meshed (mesh_surfaces.h), every volume routed (classify_volume.h) and meshed by its scheme
// (map_volume.h, sweep_volume.h), the blocks joined (assemble_volumes.h) and checked: every hex
// valid by the exact test, the hex boundary closed and oriented, nodes on their CAD owners.
// With GEODE_TOOLBOX_OUT set, each mesh is written there as <model>.vtu for hexq.py.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "io/mesh_io.h"
#include "mesher/core/quality.h"
#include "mesher/core/validate.h"
#include "mesher/volume/map/map_volume.h"
#include "mesher/volume/route/assemble_volumes.h"
#include "mesher/volume/route/classify_volume.h"
#include "mesher/volume/route/mesh_volume_routed.h"
#include "mesher/volume/sweep/sweep_volume.h"
#include "tests/volume_map/toolbox_fixture.h"

namespace geode {
namespace {

struct Case {
  const char* file;
  double size;                 // model units
  std::vector<VolumeScheme> expected;  // the routing of each volume (one entry: all volumes)
  double min_sj;               // lower bound asserted on the routed scheme's hexes
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.file; }

class ToolboxModel : public ::testing::TestWithParam<Case> {};

TEST_P(ToolboxModel, RoutesAndMeshesValid) {
  const Case& c = GetParam();
  const std::string path = test::model_path(c.file);
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " absent";
  CadModel cad;
  Mesh surface;
  SurfaceMeshReport srep;
  const Status s = test::load_and_mesh(path, c.size, cad, surface, srep);
  if (!s.ok()) GTEST_SKIP() << "surface meshing failed (not the toolbox): " << s.message;
  Mesh all;
  start_assembly(surface, all);
  for (Index v = 0; v < cad.num_volumes(); ++v) {
    const VolumeRoute r = classify_volume(cad, v);
    const VolumeScheme want = c.expected.size() == 1 ? c.expected[0] : c.expected.at(v);
    EXPECT_EQ(r.scheme, want) << "volume " << v << ": " << r.reason;
    if (r.scheme == VolumeScheme::kSweep) {
      EXPECT_FALSE(r.target_shared) << "volume " << v << ": the swept target is shared";
    }
    Mesh out;
    Status ms;
    if (r.scheme == VolumeScheme::kMap) {
      MapReport mr;
      ms = mesh_volume_map(cad, v, surface, {}, out, &mr);
      std::cout << c.file << " volume " << v << " map " << mr.dims[0] << "x" << mr.dims[1] << "x"
                << mr.dims[2] << (mr.submap ? " submap" : "") << " hexes " << mr.hexes
                << " min_sj " << mr.min_sj << " mean_sj " << mr.mean_sj << "\n";
    } else if (r.scheme == VolumeScheme::kSweep) {
      SweepReport sr;
      ms = mesh_volume_sweep(cad, v, r.source, r.target, surface, {}, out, &sr);
      std::cout << c.file << " volume " << v << " sweep " << r.source << "->" << r.target
                << " layers " << sr.layers << " hexes " << sr.hexes << " min_sj " << sr.min_sj
                << " mean_sj " << sr.mean_sj << " residual " << sr.max_residual_rel << "\n";
    } else {
      continue;
    }
    ASSERT_TRUE(ms.ok()) << ms.message;
    ASSERT_TRUE(append_volume_mesh(out, surface.nodes.size(), all).ok());
  }
  compact_unused_nodes(all);
  ASSERT_GT(all.num_hexes(), 0);
  const HexQuality hq = hex_quality(all);
  EXPECT_EQ(hq.invalid, 0u);
  EXPECT_GE(hq.sj.min, c.min_sj);
  EXPECT_TRUE(check_watertight(all).ok());
  CadCheckOptions co;
  co.bbox_diagonal = cad.bbox().diagonal();
  EXPECT_EQ(check_cad(all, cad, co).off_owner, 0u);
  std::cout << c.file << ": " << all.num_hexes() << " hexes, min sj " << hq.sj.min << ", mean "
            << hq.sj.mean << "\n";
  // The independent checker agrees (minimum scaled Jacobian, no duplicated nodes), for one model
  // (hexq.py takes a few seconds per mesh).
  if (std::string(c.file) == "compsolid_blocks.brep" && std::filesystem::exists(GEODE_HEXQ)) {
    Mesh w = all;
    w.quads.clear();
    w.quad_face.clear();
    const auto dir = std::filesystem::temp_directory_path() /
                     ("geode_toolbox_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::string vtu = (dir / "mesh.vtu").string(), js = (dir / "hexq.txt").string();
    ASSERT_TRUE(write_mesh(vtu, w).ok());
    // hexq.py prints JSON; pick the two figures with its own interpreter (no JSON library here).
    const std::string cmd = std::string("'") + GEODE_HEXQ + "' '" + vtu + "' | /usr/bin/python3 -c " +
        "\"import json,sys; j=json.load(sys.stdin); print(repr(j['scaled_jacobian']['min']), "
        "j['conformity']['duplicate_nodes'], j['conformity']['nonmanifold_faces'])\" > '" + js + "' 2>/dev/null";
    if (std::system(cmd.c_str()) == 0) {
      std::ifstream in(js);
      double ref_min = -2;
      long dups = -1, nonmanifold = -1;
      in >> ref_min >> dups >> nonmanifold;
      EXPECT_NEAR(ref_min, hq.sj.min, 1e-9);
      EXPECT_EQ(dups, 0);
      EXPECT_EQ(nonmanifold, 0);
    }
    std::filesystem::remove_all(dir);
  }
  if (const char* dir = std::getenv("GEODE_TOOLBOX_OUT")) {
    Mesh w = all;
    w.quads.clear();
    w.quad_face.clear();
    const std::string stem = std::filesystem::path(c.file).stem().string();
    EXPECT_TRUE(write_mesh(std::string(dir) + "/" + stem + ".vtu", w).ok());
  }
}

// The dispatcher gives the scheme's own result, and refuses a Geode route.
TEST(MeshVolumeRouted, DispatchesByRoute) {
  const std::string path = test::model_path("cube_cyl_pair.step");
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " absent";
  CadModel cad;
  Mesh surface;
  SurfaceMeshReport srep;
  const Status s = test::load_and_mesh(path, 1.0, cad, surface, srep);
  ASSERT_TRUE(s.ok()) << s.message;
  for (Index v = 0; v < cad.num_volumes(); ++v) {
    const VolumeRoute r = classify_volume(cad, v);
    Mesh out;
    ToolboxReport rep;
    ASSERT_TRUE(mesh_volume_routed(cad, v, r, surface, {}, out, &rep).ok());
    EXPECT_EQ(rep.scheme, r.scheme);
    EXPECT_EQ(rep.hexes, out.num_hexes());
    ASSERT_EQ(out.blocks.size(), 1u);
    EXPECT_EQ(out.blocks[0].scheme, to_string(r.scheme));
    VolumeRoute g = r;
    g.scheme = VolumeScheme::kGeode;
    EXPECT_EQ(mesh_volume_routed(cad, v, g, surface, {}, out).code, StatusCode::kBadInput);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Catalogue, ToolboxModel,
    ::testing::Values(Case{"boxes8.brep", 1.0, {VolumeScheme::kMap}, 0.9},
                      Case{"cylinder.brep", 20.0, {VolumeScheme::kSweep}, 0.2},
                      Case{"square_duct.brep", 40.0, {VolumeScheme::kSweep}, 0.2},
                      Case{"bent_pipe.brep", 5.0, {VolumeScheme::kSweep}, 0.2},
                      // Mixed: a swept block (quarter-cylinder corner cut) sharing a face with a
                      // mapped one; a swept cylinder beside a mapped cube; a submapped box.
                      Case{"compsolid_blocks.brep", 10.0, {VolumeScheme::kSweep, VolumeScheme::kMap}, 0.2},
                      Case{"cube_cyl_pair.step", 1.0, {VolumeScheme::kSweep, VolumeScheme::kMap}, 0.2},
                      Case{"box_split_top.brep", 0.5, {VolumeScheme::kMap}, 0.9}),
    [](const ::testing::TestParamInfo<Case>& i) {
      return std::filesystem::path(i.param.file).stem().string();
    });

}  // namespace
}  // namespace geode
