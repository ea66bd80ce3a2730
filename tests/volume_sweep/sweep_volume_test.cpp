#include "mesher/volume/sweep/sweep_volume.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>

#include "mesher/core/hex_table.h"
#include "mesher/core/quality.h"
#include "mesher/core/validate.h"
#include "mesher/volume/map/check_hexes.h"
#include "mesher/volume/route/classify_volume.h"
#include "tests/volume_map/toolbox_fixture.h"

namespace geode {
namespace {

// A lattice box: face 0 the bottom (z = 0), 1 the top, 2 the sides.
Mesh box_surface(int I, int J, int K, double h, Nodes& nodes, std::vector<Quad>& quads) {
  test::lattice_surface(I, J, K, h, [](int, int, int) { return true; }, nodes, quads);
  return test::surface_mesh(nodes, quads, [&](std::size_t q) {
    double zmin = 1e300, zmax = -1e300;
    for (Index n : quads[q]) { zmin = std::min(zmin, nodes.z[n]); zmax = std::max(zmax, nodes.z[n]); }
    return zmax == 0 ? Index(0) : zmin == K * h ? Index(1) : Index(2);
  });
}

TEST(SweepVolume, BoxIsSweptLayerByLayer) {
  Nodes nodes;
  std::vector<Quad> quads;
  const Mesh surface = box_surface(4, 3, 5, 1.0, nodes, quads);
  test::FacesOnlyCad cad(3);
  Mesh out;
  SweepReport rep;
  const Status s = mesh_volume_sweep(cad, 0, 0, 1, surface, {}, out, &rep);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_EQ(rep.layers, 5);
  EXPECT_EQ(rep.source_quads, 12);
  EXPECT_EQ(rep.hexes, 60);
  EXPECT_NEAR(rep.min_sj, 1.0, 1e-9);
  EXPECT_LT(rep.max_residual_rel, 1e-12);
  // Interior source nodes (2 of them per layer... (4-1)*(3-1) = 6) copied on 5 layers.
  EXPECT_EQ(rep.new_nodes, 6 * 5);
  EXPECT_TRUE(check_watertight(out).ok());
  EXPECT_NEAR(hex_quality(out).volume, 60.0, 1e-9);
  // The new target quads replace face 1's: as many as the source's.
  EXPECT_EQ(std::count(out.quad_face.begin(), out.quad_face.end(), 1), 12);
}

TEST(SweepVolume, TwistedAndScaledLayersStayExact) {
  Nodes nodes;
  std::vector<Quad> quads;
  const int K = 6;
  Mesh surface = box_surface(4, 4, K, 1.0, nodes, quads);
  // Layer z = k: rotated by 10 degrees per layer about the z axis through the section's centre
  // and shrunk by 5 % per layer: every layer is an affine image of the source.
  for (Index n = 0; n < surface.nodes.size(); ++n) {
    const Vec3 p = surface.nodes.point(n);
    const double k = p.z();
    const Eigen::Matrix3d R = Eigen::AngleAxisd(k * 10.0 * M_PI / 180, Vec3::UnitZ()).toRotationMatrix();
    const Vec3 c(2, 2, 0);
    Vec3 q = c + std::pow(0.95, k) * (R * (Vec3(p.x(), p.y(), 0) - c));
    q.z() = k;
    surface.nodes.set_point(n, q);
  }
  test::FacesOnlyCad cad(3);
  Mesh out;
  SweepReport rep;
  const Status s = mesh_volume_sweep(cad, 0, 0, 1, surface, {}, out, &rep);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_LT(rep.max_residual_rel, 1e-9);
  // The interior layer nodes are where the affine motion puts them: compare with the original
  // lattice nodes of the same positions (the box surface generator's interior nodes moved too).
  double worst = 0.0;
  for (Index n = surface.nodes.size(); n < out.nodes.size(); ++n) {
    double best = 1e300;
    for (Index m = 0; m < surface.nodes.size(); ++m)
      best = std::min(best, (out.nodes.point(n) - surface.nodes.point(m)).norm());
    worst = std::max(worst, best);
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_EQ(rep.invalid, 0);
}

// A face the surface mesher failed on is left out of the surface mesh: as the target it is not
// needed; as the source the sweep runs from the other end.
TEST(SweepVolume, MissingTargetOrSourceFace) {
  for (Index missing : {1, 0}) {
    Nodes nodes;
    std::vector<Quad> quads;
    Mesh full = box_surface(3, 4, 5, 1.0, nodes, quads);
    Mesh surface = full;
    surface.quads.clear();
    surface.quad_face.clear();
    for (std::size_t q = 0; q < full.quads.size(); ++q)
      if (full.quad_face[q] != missing) {
        surface.quads.push_back(full.quads[q]);
        surface.quad_face.push_back(full.quad_face[q]);
      }
    test::FacesOnlyCad cad(3);
    Mesh out;
    SweepReport rep;
    const Status s = mesh_volume_sweep(cad, 0, 0, 1, surface, {}, out, &rep);
    ASSERT_TRUE(s.ok()) << s.message;
    EXPECT_EQ(rep.swapped, missing == 0);
    EXPECT_EQ(rep.hexes, 60);
    EXPECT_NEAR(hex_quality(out).volume, 60.0, 1e-9);
    EXPECT_TRUE(check_watertight(out).ok());
  }
}

// A source quad folded by the surface (as the 2 x 2 refinement of a thin quad beside a Geode
// volume folds one, refine_surface.h): the hexes swept from it are invalid whatever the inner
// nodes do, since the source nodes stay fixed. The sweep is kept (Ok, the invalid hexes counted
// as inherited) for the improvement of the whole mesh with the CAD, not failed.
TEST(SweepVolume, FoldedSourceQuadIsLeftToTheModelsImprovement) {
  Nodes nodes;
  std::vector<Quad> quads;
  Mesh surface = box_surface(3, 3, 3, 1.0, nodes, quads);
  // The source's interior node at (1, 1, 0) pulled towards the corner (0, 0, 0): the quad
  // (0,0)-(1,0)-(1,1)-(0,1) becomes a dart, reflex at that node.
  Index moved = kNone;
  for (Index n = 0; n < surface.nodes.size(); ++n)
    if ((surface.nodes.point(n) - Vec3(1, 1, 0)).norm() < 1e-12) moved = n;
  ASSERT_NE(moved, kNone);
  surface.nodes.set_point(moved, Vec3(0.2, 0.2, 0));
  test::FacesOnlyCad cad(3);
  Mesh out;
  SweepReport rep;
  const Status s = mesh_volume_sweep(cad, 0, 0, 1, surface, {}, out, &rep);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_GT(rep.invalid, 0);
  EXPECT_EQ(rep.inherited_invalid, rep.invalid);
  EXPECT_EQ(rep.hexes, 27);
  EXPECT_EQ(volume::invalid_on_folded_quads(out), rep.invalid);
}

// An inverted hex with no folded boundary quad is not inherited from the surface.
TEST(SweepVolume, InvalidHexWithoutAFoldIsNotInherited) {
  Mesh m;
  for (int c = 0; c < 8; ++c) {
    const Vec3 p((c == 1 || c == 2 || c == 5 || c == 6) ? 1 : 0, (c == 2 || c == 3 || c == 6 || c == 7) ? 1 : 0,
                 c >= 4 ? 1 : 0);
    m.nodes.add(p, {OwnerDim::kVolume, 0, 0.0, 0.0});
  }
  m.hexes.push_back({4, 5, 6, 7, 0, 1, 2, 3});  // upside down: inverted, its faces all square
  m.hex_block.push_back(0);
  for (const auto& f : kHexFaces) m.quads.push_back({m.hexes[0][f[0]], m.hexes[0][f[1]], m.hexes[0][f[2]], m.hexes[0][f[3]]});
  EXPECT_EQ(volume::invalid_on_folded_quads(m), 0);
}

TEST(SweepVolume, UnmappedSidesFail) {
  Nodes nodes;
  std::vector<Quad> quads;
  Mesh surface = box_surface(3, 3, 3, 1.0, nodes, quads);
  // Give one side quad to the source: a column then starts on a side and the columns break.
  for (std::size_t q = 0; q < surface.quads.size(); ++q)
    if (surface.quad_face[q] == 2) { surface.quad_face[q] = 0; break; }
  test::FacesOnlyCad cad(3);
  Mesh out;
  EXPECT_FALSE(mesh_volume_sweep(cad, 0, 0, 1, surface, {}, out).ok());
}

// The cylinder of the catalogue (r 100, h 300): routed to sweep between its two disks, swept
// valid with the target disk a copy of the source.
TEST(SweepVolume, Cylinder) {
  const std::string path = test::model_path("cylinder.brep");
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " absent";
  CadModel cad;
  Mesh surface;
  SurfaceMeshReport srep;
  const Status s = test::load_and_mesh(path, 25.0, cad, surface, srep);
  ASSERT_TRUE(s.ok()) << s.message;
  const VolumeRoute r = classify_volume(cad, 0);
  ASSERT_EQ(r.scheme, VolumeScheme::kSweep) << r.reason;
  EXPECT_EQ(cad.faces()[r.source].type, SurfaceType::kPlane);
  EXPECT_EQ(cad.faces()[r.target].type, SurfaceType::kPlane);
  Mesh out;
  SweepReport rep;
  const Status ss = mesh_volume_sweep(cad, 0, r.source, r.target, surface, {}, out, &rep);
  ASSERT_TRUE(ss.ok()) << ss.message;
  EXPECT_EQ(rep.invalid, 0);
  EXPECT_GT(rep.min_sj, 0.3);
  EXPECT_EQ(rep.hexes, rep.source_quads * rep.layers);
  EXPECT_TRUE(check_watertight(out).ok());
  // The swept target nodes lie on the target face (z = const plane).
  CadCheckOptions co;
  const CadCheckReport cr = check_cad(out, cad, co);
  EXPECT_EQ(cr.off_owner, 0u);
}

}  // namespace
}  // namespace geode
