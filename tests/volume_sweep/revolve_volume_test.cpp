// The rotational sweep (revolve_volume.h, revolve_route.h) end to end without the CLI: the
// generated ring_shaft.step (one periodic face per surface of revolution, a seam each) and the
// shared sg1_revolved.stp (every face split in two halves) pass its routing test, their surfaces meshed
// with its interval constraints, and the section swept around: every hex valid by the exact test,
// the hex boundary closed, nodes on their CAD owners, layers = the circles' node count.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "io/mesh_io.h"
#include "geometry/cad_model.h"
#include "mesher/core/quality.h"
#include "mesher/core/validate.h"
#include "mesher/surface/mesh_surfaces.h"
#include "mesher/volume/route/assemble_volumes.h"
#include "mesher/volume/route/classify_volume.h"
#include "mesher/volume/route/mesh_volume_routed.h"
#include "mesher/volume/route/revolve_route.h"
#include "mesher/volume/route/sweep_constraints.h"
#include "mesher/volume/sweep/revolve_volume.h"

namespace geode {
namespace {

struct Revolved {
  Index hexes = 0, layers = 0, caps = 0;
  double min_sj = 0;
};

// Routes volume 0, meshes the surface at size h with the route's constraints and the volume by
// its route; asserts the revolve route and a valid, closed mesh on the CAD.
void mesh_revolved(const std::string& path, double h, Revolved& out) {
  CadModel cad;
  ASSERT_TRUE(CadModel::load(path, cad).ok());
  // The route as classify_volume() makes it (the revolve is tried before the multisweep), built
  // here from route::revolvable() itself.
  std::vector<route::FaceCorners> corners;
  std::vector<Index> faces = cad.faces_of_volume(0);
  std::sort(faces.begin(), faces.end());
  for (Index f : faces) corners.push_back(route::face_corners(cad, f));
  std::vector<VolumeRoute> routes(1);
  VolumeRoute& r = routes[0];
  std::string why;
  ASSERT_TRUE(route::revolvable(cad, 0, corners, r.revolve_spec, r.side_faces, why)) << why;
  r.scheme = VolumeScheme::kSweep;
  r.revolve = true;
  out.caps = static_cast<Index>(r.revolve_spec.caps.size());
  SurfaceMeshOptions so;
  so.size.size = h;
  so.extra_constraints = [&](IntervalProblem& pb) { add_sweep_constraints(cad, routes, pb); };
  Mesh surface;
  SurfaceMeshReport srep;
  Context ctx;
  ctx.threads = 2;
  ASSERT_TRUE(mesh_surfaces(cad, so, surface, srep, ctx).ok());
  Mesh vol;
  ToolboxReport rep;
  const Status s = mesh_volume_routed(cad, 0, r, surface, {}, vol, &rep, ctx);
  if (const char* dir = std::getenv("GEODE_REVOLVE_OUT")) {
    Mesh w = vol;
    w.quads.clear();
    w.quad_face.clear();
    write_mesh(std::string(dir) + "/" + std::filesystem::path(path).stem().string() + ".vtu", w);
  }
  ASSERT_TRUE(s.ok()) << s.message;
  Mesh all;
  start_assembly(surface, all);
  ASSERT_TRUE(append_volume_mesh(vol, surface.nodes.size(), all).ok());
  compact_unused_nodes(all);
  const HexQuality hq = hex_quality(all);
  EXPECT_EQ(hq.invalid, 0u);
  EXPECT_TRUE(check_watertight(all).ok());
  CadCheckOptions co;
  co.bbox_diagonal = cad.bbox().diagonal();
  EXPECT_EQ(check_cad(all, cad, co).off_owner, 0u);
  EXPECT_EQ(rep.hexes, all.num_hexes());
  EXPECT_EQ(rep.sweep.hexes, rep.sweep.layers * rep.sweep.source_quads);
  out.hexes = all.num_hexes();
  out.layers = rep.sweep.layers;
  out.min_sj = hq.sj.min;
  std::cout << path << ": revolve " << rep.sweep.layers << " layers x " << rep.sweep.source_quads
            << " section quads, " << out.hexes << " hexes, min sj " << hq.sj.min << ", mean "
            << hq.sj.mean << "\n";
}

TEST(RevolveVolume, GeneratedRingShaftSweepsItsSectionAround) {
  const std::string path = std::string(GEODE_SAMPLE_DIR) + "/ring_shaft.step";
  ASSERT_TRUE(std::filesystem::exists(path)) << "the sample models are built with the tests";
  Revolved r;
  mesh_revolved(path, 4.0, r);
  EXPECT_EQ(r.caps, 3);  // bottom, the collar's top, the top
  EXPECT_GE(r.layers, 12);
  // Measured 0.660 (1,988 hexes, hexq agrees) on main at 6f2cccf; 0.084 on the surface before it
  // (the worst hexes at the section's reflex corner where the cone meets the r = 18 cylinder).
  EXPECT_GE(r.min_sj, 0.05);
}

TEST(RevolveVolume, SharedSg1RevolvedSweepsItsSectionAround) {
  const std::string path = std::string(GEODE_MODELS_DIR) + "/sg1_revolved.stp";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " absent";
  Revolved r;
  mesh_revolved(path, 8.0, r);
  EXPECT_EQ(r.caps, 4);
  EXPECT_GE(r.layers, 12);
  EXPECT_GE(r.min_sj, 0.15);  // measured 0.569 (1,728 hexes; 0.216 before 6f2cccf)
}

}  // namespace
}  // namespace geode
