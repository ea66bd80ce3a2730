#include "mesher/volume/sweep/sweep_volume.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <functional>
#include <set>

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

// FacesOnlyCad whose projection onto `face` puts a point at to(p) (the other faces keep the
// identity): the sweep's target nodes are then where `to` puts them, as on a curved target, not
// copies of the source's.
class ProjectingCad : public test::FacesOnlyCad {
 public:
  ProjectingCad(Index faces, Index face, std::function<Vec3(const Vec3&)> to)
      : FacesOnlyCad(faces), face_(face), to_(std::move(to)) {}
  Projection project_to_face(Index f, const Vec3& p,
                             std::optional<std::array<double, 2>> uv) const override {
    Projection r = FacesOnlyCad::project_to_face(f, p, uv);
    if (f == face_) r.p = to_(p);
    return r;
  }

 private:
  Index face_;
  std::function<Vec3(const Vec3&)> to_;
};

// The layers (hex / source quads: the sweep makes them layer by layer) of the invalid hexes.
std::set<Index> invalid_layers(const Mesh& out, Index source_quads) {
  std::set<Index> layers;
  for (Index h = 0; h < out.num_hexes(); ++h)
    if (!hex_valid_exact(out.hex_points(h))) layers.insert(h / source_quads);
  return layers;
}

// The folded quads of `out` on face `face`.
Index folded_quads_on(const Mesh& out, Index face) {
  Index n = 0;
  for (Index q = 0; q < out.num_quads(); ++q)
    if (out.quad_face[q] == face && !(quad_scaled_jacobian(out.quad_points(q)) > 0.0)) ++n;
  return n;
}

// The interior node of the 3 x 3 source lattice (face 0, z = 0) at (1, 1, 0).
Index source_node_at_1_1(const Mesh& surface) {
  for (Index n = 0; n < surface.nodes.size(); ++n)
    if ((surface.nodes.point(n) - Vec3(1, 1, 0)).norm() < 1e-12) return n;
  return kNone;
}

// A source quad folded by the surface (as the 2 x 2 refinement of a thin quad beside a Geode
// volume folds one, refine_surface.h): the hexes swept from it are invalid whatever the inner
// nodes do, since the source nodes stay fixed. The sweep is kept (Ok, the invalid hexes counted
// as from the surface) for the improvement of the whole mesh with the CAD, not failed. The target
// face's projection puts its nodes back on the unfolded lattice, so the target quads (the
// sweep's own) are not folded and only the source layer stays invalid.
TEST(SweepVolume, FoldedSourceQuadIsLeftToTheModelsImprovement) {
  Nodes nodes;
  std::vector<Quad> quads;
  Mesh surface = box_surface(3, 3, 3, 1.0, nodes, quads);
  // The source's interior node at (1, 1, 0) pulled towards the corner (0, 0, 0): the quad
  // (0,0)-(1,0)-(1,1)-(0,1) becomes a dart, reflex at that node.
  const Index moved = source_node_at_1_1(surface);
  ASSERT_NE(moved, kNone);
  surface.nodes.set_point(moved, Vec3(0.2, 0.2, 0));
  // The target's interior nodes on the lattice points 1..2 of x and y.
  auto lattice = [](double x) { return std::clamp(std::round(x), 1.0, 2.0); };
  const ProjectingCad cad(3, 1, [&](const Vec3& p) {
    return Vec3(lattice(p.x()), lattice(p.y()), p.z());
  });
  Mesh out;
  SweepReport rep;
  const Status s = mesh_volume_sweep(cad, 0, 0, 1, surface, {}, out, &rep);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_EQ(rep.hexes, 27);
  EXPECT_EQ(folded_quads_on(out, 0), 1);
  EXPECT_EQ(folded_quads_on(out, 1), 0);
  EXPECT_GT(rep.invalid, 0);
  EXPECT_EQ(rep.invalid_from_surface, rep.invalid);
  EXPECT_EQ(invalid_layers(out, rep.source_quads), std::set<Index>{0});
}

// A fold the sweep makes on its own target (here the target face's projection makes the dart the
// previous test's surface had) is not from the surface: the hexes on it are not excused and the
// sweep fails, to be rerouted. Counting every quad of `out` would have excused them.
TEST(SweepVolume, FoldOnTheSweepsOwnTargetIsNotFromTheSurface) {
  Nodes nodes;
  std::vector<Quad> quads;
  const Mesh surface = box_surface(3, 3, 3, 1.0, nodes, quads);
  ASSERT_NE(source_node_at_1_1(surface), kNone);
  const ProjectingCad cad(3, 1, [](const Vec3& p) {
    return (Vec3(p.x(), p.y(), 0) - Vec3(1, 1, 0)).norm() < 1e-9 ? Vec3(0.2, 0.2, p.z()) : p;
  });
  Mesh out;
  SweepReport rep;
  const Status s = mesh_volume_sweep(cad, 0, 0, 1, surface, {}, out, &rep);
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(rep.hexes, 27);
  EXPECT_EQ(folded_quads_on(out, 0), 0);
  EXPECT_EQ(folded_quads_on(out, 1), 1);
  EXPECT_GT(rep.invalid, 0);
  EXPECT_EQ(rep.invalid_from_surface, 0);
  EXPECT_EQ(invalid_layers(out, rep.source_quads), std::set<Index>{rep.layers - 1});
  EXPECT_EQ(volume::invalid_on_folded_quads(out, out.num_quads()), rep.invalid);
}

// Two unit hexes side by side in x: hex 0 with its corner (0, 0, 0) pulled to (0.8, 0.8, 0), which
// folds its bottom quad (a dart) and inverts it; hex 1 upside down (inverted, all its faces
// squares), off the fold. Only hex 0 is on a folded surface quad, so the check fails.
TEST(SweepVolume, InvalidHexOffTheFoldIsNotFromTheSurface) {
  Mesh m;
  auto id = [](int i, int j, int k) { return Index(i + 3 * (j + 2 * k)); };
  for (int k = 0; k <= 1; ++k)
    for (int j = 0; j <= 1; ++j)
      for (int i = 0; i <= 2; ++i) m.nodes.add(Vec3(i, j, k), {OwnerDim::kVolume, 0, 0.0, 0.0});
  m.nodes.set_point(id(0, 0, 0), Vec3(0.8, 0.8, 0));
  auto hex = [&](int i) {
    return Hex{id(i, 0, 0), id(i + 1, 0, 0), id(i + 1, 1, 0), id(i, 1, 0),
               id(i, 0, 1), id(i + 1, 0, 1), id(i + 1, 1, 1), id(i, 1, 1)};
  };
  const Hex h1 = hex(1);
  m.hexes = {hex(0), {h1[4], h1[5], h1[6], h1[7], h1[0], h1[1], h1[2], h1[3]}};
  m.hex_block = {0, 0};
  ASSERT_FALSE(hex_valid_exact(m.hex_points(0)));
  ASSERT_FALSE(hex_valid_exact(m.hex_points(1)));
  // The boundary quads (every side but the shared one), the bottom of hex 0 last.
  for (int h = 0; h < 2; ++h)
    for (int f = 0; f < 6; ++f) {
      const Hex& x = m.hexes[h];
      const Quad q{x[kHexFaces[f][0]], x[kHexFaces[f][1]], x[kHexFaces[f][2]], x[kHexFaces[f][3]]};
      const bool shared = std::all_of(q.begin(), q.end(), [](Index n) { return n % 3 == 1; });
      const bool bottom0 = h == 0 && std::all_of(q.begin(), q.end(), [](Index n) { return n < 6; });
      if (!shared && !bottom0) m.quads.push_back(q);
    }
  m.quads.push_back({id(0, 0, 0), id(0, 1, 0), id(1, 1, 0), id(1, 0, 0)});
  m.quad_face.assign(m.quads.size(), 0);
  ASSERT_EQ(m.num_quads(), 10);
  ASSERT_FALSE(quad_scaled_jacobian(m.quad_points(9)) > 0.0);
  EXPECT_EQ(volume::invalid_on_folded_quads(m, 10), 1);  // hex 0, not hex 1
  EXPECT_EQ(volume::invalid_on_folded_quads(m, 9), 0);   // the folded quad not the surface's
  SweepReport rep;
  const Status s = volume::check_volume_hexes(m, 10, false, 0.0, {}, "two hexes: ", rep);
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(rep.invalid, 2);
  EXPECT_EQ(rep.invalid_from_surface, 1);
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
