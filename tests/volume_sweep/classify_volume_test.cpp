// Routing (mesher/volume/route/classify_volume.h, face_corners.h) on catalogue models; kept with
// the sweep tests since the sweep's source and target come from it.
#include "mesher/volume/route/classify_volume.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "geometry/cad_model.h"
#include "mesher/core/quality.h"
#include "mesher/curve/interval_problem.h"
#include "mesher/volume/route/face_shared.h"
#include "mesher/volume/route/sweep_constraints.h"
#include "mesher/volume/sweep/multisweep.h"
#include "tests/volume_map/toolbox_fixture.h"

namespace geode {
namespace {

bool load(const std::string& name, CadModel& cad) {
  const std::string path = test::model_path(name);
  if (!std::filesystem::exists(path)) return false;
  return CadModel::load(path, cad).ok();
}

TEST(ClassifyVolume, Boxes8AllMap) {
  CadModel cad;
  if (!load("boxes8.brep", cad)) GTEST_SKIP() << "boxes8.brep absent";
  ASSERT_EQ(cad.num_volumes(), 8);
  for (Index v = 0; v < 8; ++v) {
    const VolumeRoute r = classify_volume(cad, v);
    EXPECT_EQ(r.scheme, VolumeScheme::kMap) << r.reason;
  }
  // With map disallowed the notched cube is not a one-to-one sweep either (its L-shaped faces
  // are not four-sided), so it goes to Geode.
  RouteOptions no_map;
  no_map.allow_map = false;
  EXPECT_EQ(classify_volume(cad, 0, no_map).scheme, VolumeScheme::kGeode);
}

TEST(ClassifyVolume, CylinderSweepsBetweenItsDisks) {
  CadModel cad;
  if (!load("cylinder.brep", cad)) GTEST_SKIP() << "cylinder.brep absent";
  const VolumeRoute r = classify_volume(cad, 0);
  ASSERT_EQ(r.scheme, VolumeScheme::kSweep) << r.reason;
  EXPECT_EQ(cad.faces()[r.source].type, SurfaceType::kPlane);
  EXPECT_EQ(cad.faces()[r.target].type, SurfaceType::kPlane);
  ASSERT_EQ(r.side_faces.size(), 1u);
  EXPECT_EQ(cad.faces()[r.side_faces[0]].type, SurfaceType::kCylinder);
  // The two circles run across the sweep, the seam along it.
  EXPECT_EQ(r.cross_curves.size(), 2u);
  ASSERT_EQ(r.along_curves.size(), 1u);
  EXPECT_EQ(cad.curves()[r.along_curves[0]].type, CurveType::kLine);
  // The lateral face has four ends (its seam junctions) and cannot be a sweep source.
  const route::FaceCorners fc = route::face_corners(cad, r.side_faces[0]);
  EXPECT_TRUE(fc.four_sided());
  for (const route::Junction& j : fc.junctions[0]) EXPECT_NEAR(j.angle_deg, 90.0, 1.0);
  std::vector<route::FaceCorners> all;
  for (Index f : cad.faces_of_volume(0)) all.push_back(route::face_corners(cad, f));
  VolumeRoute t;
  EXPECT_FALSE(sweepable(cad, 0, r.side_faces[0], r.source, all, t));
  EXPECT_FALSE(t.reason.empty());
}

TEST(ClassifyVolume, SquareDuctSweepsThroughThreeSegments) {
  CadModel cad;
  if (!load("square_duct.brep", cad)) GTEST_SKIP() << "square_duct.brep absent";
  const VolumeRoute r = classify_volume(cad, 0);
  ASSERT_EQ(r.scheme, VolumeScheme::kSweep) << r.reason;
  EXPECT_EQ(r.side_faces.size(), 12u);
  // 4 curves on each cap, 4 on each of the two miter sections; 4 x 3 along.
  EXPECT_EQ(r.cross_curves.size(), 16u);
  EXPECT_EQ(r.along_curves.size(), 12u);
}

// auto tries the rotational sweep before the multisweep: sg1_revolved revolves (its 4 annuli are
// the re-meshed caps, the 12 half cylinders and cones the sides).
TEST(ClassifyVolume, SteppedRevolvedShaftRevolves) {
  CadModel cad;
  if (!load("sg1_revolved.stp", cad)) GTEST_SKIP() << "sg1_revolved.stp absent";
  const VolumeRoute r = classify_volume(cad, 0);
  EXPECT_EQ(r.scheme, VolumeScheme::kSweep) << r.reason;
  EXPECT_TRUE(r.revolve) << r.reason;
  EXPECT_EQ(r.revolve_spec.caps.size(), 4u);
  EXPECT_EQ(r.side_faces.size(), 12u);
  EXPECT_TRUE(r.caps.empty());
  EXPECT_NE(r.reason.find("revolve"), std::string::npos) << r.reason;
}

TEST(ClassifyVolume, SteppedRevolvedShaftIsAMultisweepWithoutTheRevolve) {
  CadModel cad;
  if (!load("sg1_revolved.stp", cad)) GTEST_SKIP() << "sg1_revolved.stp absent";
  RouteOptions opt;
  opt.allow_revolve = false;
  const VolumeRoute r = classify_volume(cad, 0, opt);
  // Four planar annuli (two ends, the collar's two sides): no single source/target pair, but a
  // multisweep along the axis through the 12 half cylinders and cones.
  EXPECT_FALSE(r.revolve);
  EXPECT_EQ(r.scheme, VolumeScheme::kSweep) << r.reason;
  EXPECT_EQ(r.caps.size(), 4u);
  EXPECT_EQ(r.side_faces.size(), 12u);
  EXPECT_NE(r.reason.find("multisweep"), std::string::npos) << r.reason;
  // Its interval equations: past the CAD faces, among them the bore (one curve) against the
  // five along curves of the stepped outside, and the collar's inner rims (two curves each).
  IntervalProblem pb;
  pb.faces.resize(cad.num_faces());
  pb.curves.resize(cad.num_curves());
  add_sweep_constraints(cad, {r}, pb);
  bool bore = false, ring = false;
  for (std::size_t f = cad.num_faces(); f < pb.faces.size(); ++f) {
    const auto& sd = pb.faces[f].sides;
    const std::size_t a = sd[0].size(), b = sd[2].size();
    bore = bore || (std::min(a, b) == 1 && std::max(a, b) == 5);
    ring = ring || (a == 2 && b == 2);
  }
  EXPECT_TRUE(bore);
  EXPECT_TRUE(ring);
}

// The sweep's side-face constraints reach the interval program through the surface pipeline's
// hook, and the swept cylinder's lateral face then has equal circles.
TEST(SweepConstraints, CylinderSideFaceThroughTheHook) {
  CadModel cad;
  if (!load("cylinder.brep", cad)) GTEST_SKIP() << "cylinder.brep absent";
  const std::vector<VolumeRoute> routes{classify_volume(cad, 0)};
  ASSERT_EQ(routes[0].scheme, VolumeScheme::kSweep);
  IntervalProblem pb;
  pb.faces.resize(cad.num_faces());
  EXPECT_EQ(add_sweep_constraints(cad, routes, pb), 1);
  const IntervalProblem::Face& side = pb.faces[routes[0].side_faces[0]];
  ASSERT_TRUE(side.mapped());
  // Opposite sides: the seam against itself, and the two circles.
  for (int s = 0; s < 4; ++s) ASSERT_EQ(side.sides[s].size(), 1u);
  const int seam_pair = side.sides[0] == side.sides[2] ? 0 : 1;
  EXPECT_EQ(side.sides[seam_pair], side.sides[seam_pair + 2]);
  const Index c0 = side.sides[1 - seam_pair][0], c1 = side.sides[3 - seam_pair][0];
  EXPECT_NE(c0, c1);
  EXPECT_EQ(cad.curves()[c0].type, CurveType::kCircle);
  EXPECT_EQ(cad.curves()[c1].type, CurveType::kCircle);
  SurfaceMeshOptions opt;
  opt.size.size = 20.0;
  opt.map_constraints = false;  // only the hook's constraint maps the lateral face
  Index calls = 0;
  opt.extra_constraints = [&](IntervalProblem& p) { ++calls; add_sweep_constraints(cad, routes, p); };
  Mesh surface;
  SurfaceMeshReport rep;
  Context ctx;
  ASSERT_TRUE(mesh_surfaces(cad, opt, surface, rep, ctx).ok());
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(rep.intervals.count[c0], rep.intervals.count[c1]);
  EXPECT_EQ(rep.faces[routes[0].side_faces[0]].scheme, "map");
}

// The along curves of `r` joined by the rows of `pb`: a mapped side face joins each side with
// its opposite, an equation row (past the CAD faces) all its curves. How many groups they form.
std::size_t along_groups(const VolumeRoute& r, const IntervalProblem& pb, Index num_curves) {
  std::vector<Index> up(num_curves);
  for (Index c = 0; c < num_curves; ++c) up[c] = c;
  auto find = [&](Index c) {
    while (up[c] != c) c = up[c] = up[up[c]];
    return c;
  };
  auto join = [&](const std::vector<Index>& a, const std::vector<Index>& b) {
    for (Index x : a)
      for (Index y : b) up[find(x)] = find(y);
  };
  for (const IntervalProblem::Face& f : pb.faces) {
    join(f.sides[0], f.sides[2]);
    join(f.sides[1], f.sides[3]);
  }
  std::set<Index> groups;
  for (Index c : r.along_curves) groups.insert(find(c));
  return groups.size();
}

// A one-to-one sweep from a face with a hole: the box's four walls and the hole's wall are two
// rings of side faces whose along curves the mapped sides alone do not tie together; the level
// equations must (exhaust_manifold.brep's duct had 62 layers outside and 60 inside without them).
TEST(SweepConstraints, SourceWithAHoleTiesBothRings) {
  const std::string path = std::string(GEODE_SAMPLE_DIR) + "/box_hole.step";
  ASSERT_TRUE(std::filesystem::exists(path)) << "the sample models are built with the project";
  CadModel cad;
  ASSERT_TRUE(CadModel::load(path, cad).ok());
  const VolumeRoute r = classify_volume(cad, 0);
  ASSERT_EQ(r.scheme, VolumeScheme::kSweep) << r.reason;
  ASSERT_TRUE(r.caps.empty());
  ASSERT_EQ(cad.face_loops(r.source).size(), 2u);
  ASSERT_GE(r.along_curves.size(), 5u);  // 4 box edges and the hole's seam
  IntervalProblem sides_only;
  sides_only.faces.resize(cad.num_faces());
  for (Index f : r.side_faces) {  // the mapped sides alone: two groups, one per ring
    const route::FaceCorners fc = route::face_corners(cad, f);
    for (int k = 0; k < 4; ++k)
      for (Index u : fc.side_uses(k)) sides_only.faces[f].sides[k].push_back(fc.loops[0].uses[u].curve);
  }
  EXPECT_EQ(along_groups(r, sides_only, cad.num_curves()), 2u);
  IntervalProblem pb;
  pb.faces.resize(cad.num_faces());
  pb.curves.resize(cad.num_curves());
  add_sweep_constraints(cad, {r}, pb);
  EXPECT_GT(pb.faces.size(), static_cast<std::size_t>(cad.num_faces()));
  EXPECT_EQ(along_groups(r, pb, cad.num_curves()), 1u);
}

// box_sphere_imprint.brep under --overlap subtract: volume 2 is the sphere outside the blocks
// (three quarter disks shared with the block and the spherical face), whose faces are all caps.
TEST(ClassifyVolume, AVolumeWithoutSideFacesIsNotAMultisweep) {
  CadModel cad;
  if (!load("box_sphere_imprint.brep", cad)) GTEST_SKIP() << "box_sphere_imprint.brep absent";
  ImprintOptions io;
  io.overlap = OverlapPolicy::kSubtract;
  ImprintReport rep;
  ASSERT_TRUE(cad.imprint_merge(io, rep).ok());
  ASSERT_EQ(cad.num_volumes(), 3);
  const VolumeRoute r = classify_volume(cad, 2);
  EXPECT_EQ(r.scheme, VolumeScheme::kGeode) << r.reason;
  EXPECT_NE(r.reason.find("no side faces"), std::string::npos) << r.reason;
}

// The cap order of a multisweep (multisweep_constraints.h): exhaust_manifold.brep's transition
// (volume 1) has its cavity ceiling (face 44) 2 mm under its top (face 0). At the size field's
// goals the slanted cavity walls (50 mm) give the ceiling more layers than the outer walls (36 mm)
// give the top, and the walk failed ("source face 44 at the top layer"). Order rows are added, at
// least one of them is violated at the goals, and the counts meet every one.
TEST(SweepConstraints, CapsAreOrderedAlongTheSweep) {
  CadModel cad;
  if (!load("exhaust_manifold.brep", cad)) GTEST_SKIP() << "exhaust_manifold.brep absent";
  ImprintOptions io;
  io.overlap = OverlapPolicy::kKeep;
  ImprintReport ir;
  ASSERT_TRUE(cad.imprint_merge(io, ir).ok());
  ASSERT_EQ(cad.num_volumes(), 3);
  std::vector<VolumeRoute> routes;
  for (Index v = 0; v < cad.num_volumes(); ++v) routes.push_back(classify_volume(cad, v));
  ASSERT_EQ(routes[1].scheme, VolumeScheme::kSweep) << routes[1].reason;
  const std::vector<Index>& caps = routes[1].caps;
  ASSERT_NE(std::find(caps.begin(), caps.end(), 44), caps.end());
  ASSERT_NE(std::find(caps.begin(), caps.end(), 0), caps.end());
  SurfaceMeshOptions opt;
  opt.size.size = 2.4;
  opt.only_faces = {44};
  IntervalProblem seen;
  opt.extra_constraints = [&](IntervalProblem& p) {
    add_sweep_constraints(cad, {VolumeRoute{}, routes[1]}, p);
    seen = p;
  };
  Mesh surface;
  SurfaceMeshReport rep;
  Context ctx;
  ASSERT_TRUE(mesh_surfaces(cad, opt, surface, rep, ctx).ok());
  ASSERT_FALSE(seen.at_least.empty());
  Index violated_at_goals = 0;
  for (const IntervalProblem::AtLeast& row : seen.at_least) {
    double goals = 0.0;
    Index counts = 0;
    for (Index c : row.more) { goals += seen.curves[c].goal; counts += rep.intervals.count[c]; }
    for (Index c : row.less) { goals -= seen.curves[c].goal; counts -= rep.intervals.count[c]; }
    if (goals < row.gap) ++violated_at_goals;
    EXPECT_GE(counts, row.gap);
  }
  EXPECT_GT(violated_at_goals, 0);
}

// as1_assembly.stp's plate (volume 10) is a multisweep between 10 caps: the nuts' footprints and
// the rest of the bottom, the l-brackets' footprints and the rest of the top, with bolt holes
// through it. Its bottom caps are the top faces of nuts of lower id, whose normals point into the
// plate, and the rest of the top meets the footprints along curves only (no side face between):
// the side faces were oriented upside down from the nuts' faces and the rest of the top, the
// outer walls and three holes were reached from no cap, so the holes got 6 layers and the outer
// walls 2 (the walk failed: "caps 102 and 109 meet but lie at different layers"). Every along side
// of every side face must span the one plate thickness: the same count.
TEST(SweepConstraints, PlateBetweenImprintedCapsHasOneLayerCount) {
  CadModel cad;
  if (!load("as1_assembly.stp", cad)) GTEST_SKIP() << "as1_assembly.stp absent";
  ImprintOptions io;
  io.overlap = OverlapPolicy::kKeep;
  ImprintReport ir;
  ASSERT_TRUE(cad.imprint_merge(io, ir).ok());
  ASSERT_EQ(cad.num_volumes(), 18);
  ASSERT_EQ(cad.volumes()[10].name, "plate");
  std::vector<VolumeRoute> routes(cad.num_volumes());
  routes[10] = classify_volume(cad, 10);
  const VolumeRoute& r = routes[10];
  ASSERT_EQ(r.scheme, VolumeScheme::kSweep) << r.reason;
  ASSERT_EQ(r.caps.size(), 10u);
  // A size graded along x (1 at x = 0 to 7 at the far end, x = 180), so that the along curves'
  // goals differ from hole to hole and wall to wall: only the level equations make them agree.
  IntervalProblem pb;
  const SizeFn graded = [](const Vec3& p) { return 1.0 + std::max(0.0, p.x()) / 30.0; };
  ASSERT_TRUE(build_interval_problem(cad, graded, {}, pb, {}).ok());
  add_sweep_constraints(cad, routes, pb);
  IntervalResult rep;
  ASSERT_TRUE(assign_intervals(pb, {}, rep, {}).ok());
  const std::set<Index> along(r.along_curves.begin(), r.along_curves.end());
  std::set<Index> layers;
  for (Index f : r.side_faces) {
    const route::FaceCorners fc = route::face_corners(cad, f);
    ASSERT_TRUE(fc.four_sided()) << "face " << f;
    for (int k = 0; k < 4; ++k) {
      Index n = 0;
      bool all_along = true;
      for (Index u : fc.side_uses(k)) {
        const Index c = fc.loops[0].uses[u].curve;
        all_along = all_along && along.count(c);
        n += rep.count[c];
      }
      if (all_along) layers.insert(n);
    }
  }
  ASSERT_FALSE(layers.empty());
  EXPECT_EQ(layers.size(), 1u) << "layer counts from " << *layers.begin() << " to "
                                << *layers.rbegin();
}

// The same order in the project's own sample (review B6 of the eleventh session: the test above
// skips without the shared models): ceiling_block.step, a cylinder with a cone-shaped cavity from
// below whose ceiling lies 4 under the top. The cavity's slanted wall (41.2 long) is longer than
// the outer wall (40), so at the goals the ceiling's level is at or past the top's; with the order
// rows the multisweep walks (bottom and ceiling sources, top target) and meshes valid hexes;
// without them it does not.
TEST(SweepConstraints, CeilingUnderTheTopIsOrderedAndSweeps) {
  const std::string path = std::string(GEODE_SAMPLE_DIR) + "/ceiling_block.step";
  ASSERT_TRUE(std::filesystem::exists(path)) << "the sample models are built with the project";
  CadModel cad;
  ASSERT_TRUE(CadModel::load(path, cad).ok());
  const VolumeRoute r = classify_volume(cad, 0);
  ASSERT_EQ(r.scheme, VolumeScheme::kSweep) << r.reason;
  ASSERT_EQ(r.caps.size(), 3u) << r.reason;
  auto sweep = [&](bool order_rows, IntervalProblem& seen, SurfaceMeshReport& rep, Mesh& out) {
    SurfaceMeshOptions opt;
    opt.size.size = 1.7;  // geode mesh ceiling_block.step --hexes 8000: H 1.70, 7,572 hexes
    opt.extra_constraints = [&](IntervalProblem& p) {
      add_sweep_constraints(cad, {r}, p);
      if (!order_rows) p.at_least.clear();
      seen = p;
    };
    Mesh surface;
    Context ctx;
    ctx.threads = 2;
    if (!mesh_surfaces(cad, opt, surface, rep, ctx).ok()) return Status::Failed("surface");
    SweepReport sr;
    return mesh_volume_multisweep(cad, 0, r.caps, surface, {}, out, &sr, ctx, r.keep_caps);
  };
  IntervalProblem seen;
  SurfaceMeshReport rep;
  Mesh out;
  const Status s = sweep(true, seen, rep, out);
  ASSERT_FALSE(seen.at_least.empty());
  Index violated_at_goals = 0;
  for (const IntervalProblem::AtLeast& row : seen.at_least) {
    double goals = 0.0;
    for (Index c : row.more) goals += seen.curves[c].goal;
    for (Index c : row.less) goals -= seen.curves[c].goal;
    if (goals < row.gap) ++violated_at_goals;
  }
  EXPECT_GT(violated_at_goals, 0);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_GT(out.num_hexes(), 0u);
  EXPECT_EQ(hex_quality(out).invalid, 0u);
  Mesh without;
  EXPECT_FALSE(sweep(false, seen, rep, without).ok());
}

// The cap with the lowest node of `surface`.
Index lowest_cap(const Mesh& surface, const std::vector<Index>& caps) {
  Index bottom = kNone;
  double zmin = 0.0;
  for (std::size_t q = 0; q < surface.quads.size(); ++q)
    for (Index n : surface.quads[q])
      if (std::find(caps.begin(), caps.end(), surface.quad_face[q]) != caps.end() &&
          (bottom == kNone || surface.nodes.point(n).z() < zmin - 1e-9)) {
        bottom = surface.quad_face[q];
        zmin = surface.nodes.point(n).z();
      }
  return bottom;
}

// Target-boundary imprinting (target_imprint.h): the boss's foot circle lies inside the section
// swept from the bottom, so the bottom is re-meshed with the circle projected onto it, whose nodes
// are the tracks pinned to the circle. Without the imprint the sweep fails.
TEST(Multisweep, BossFootIsImprintedOnTheBottom) {
  const std::string path = std::string(GEODE_SAMPLE_DIR) + "/boss_block.step";
  ASSERT_TRUE(std::filesystem::exists(path)) << "the sample models are built with the project";
  CadModel cad;
  ASSERT_TRUE(CadModel::load(path, cad).ok());
  const VolumeRoute r = classify_volume(cad, 0);
  ASSERT_EQ(r.scheme, VolumeScheme::kSweep) << r.reason;
  ASSERT_EQ(r.caps.size(), 3u) << r.reason;
  SurfaceMeshOptions opt;
  opt.size.size = 2.5;
  opt.extra_constraints = [&](IntervalProblem& p) { add_sweep_constraints(cad, {r}, p); };
  Mesh surface;
  SurfaceMeshReport rep;
  Context ctx;
  ctx.threads = 2;
  ASSERT_TRUE(mesh_surfaces(cad, opt, surface, rep, ctx).ok());
  const Index bottom = lowest_cap(surface, r.caps);
  SweepOptions so;
  Mesh out;
  SweepReport sr;
  const Status s = mesh_volume_multisweep(cad, 0, r.caps, surface, so, out, &sr, ctx, {bottom});
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_EQ(sr.imprinted_loops, 1);
  EXPECT_EQ(sr.imprinted_sources, std::vector<Index>{bottom});
  EXPECT_EQ(sr.not_imprinted, "");
  EXPECT_EQ(sr.sources, std::vector<Index>{bottom});
  EXPECT_EQ(hex_quality(out).invalid, 0u);
  EXPECT_GT(sr.min_sj, 0.3);
  // The bottom's new quads: every node on the bottom face; the new ones (the projected loop and
  // the re-meshed interior) owned by it, and every node it owns lying on it at its (u, v) (the
  // house rule: a face-owned node is eval_face(face, u, v)).
  for (std::size_t q = 0; q < out.quads.size(); ++q) {
    if (out.quad_face[q] != bottom) continue;
    for (Index n : out.quads[q]) {
      EXPECT_NEAR(out.nodes.point(n).z(), 0.0, 1e-9);
      if (n >= surface.nodes.size()) {
        EXPECT_EQ(out.nodes.owner_dim[n], OwnerDim::kSurface) << "node " << n;
        EXPECT_EQ(out.nodes.owner_id[n], bottom) << "node " << n;
      }
      if (out.nodes.owner_dim[n] != OwnerDim::kSurface) continue;
      const FaceEval fe = cad.eval_face(bottom, out.nodes.u[n], out.nodes.v[n]);
      EXPECT_LT((fe.p - out.nodes.point(n)).norm(), 1e-7) << "node " << n;
    }
  }
  so.imprint_targets = false;
  Mesh without;
  EXPECT_FALSE(
      mesh_volume_multisweep(cad, 0, r.caps, surface, so, without, &sr, ctx, {bottom}).ok());
}

// A rim loop that cannot be imprinted falls back to proximity pinning with its reason, without
// throwing (review B9 of session 13): in boss_plate.step the boss's foot circle projects onto
// boss_block's bottom, which the plate shares (its mesh stays), so the multisweep refuses the
// imprint, the proximity pinning does not meet the circle, and the failure names both.
TEST(Multisweep, FootOverASharedSourceFallsBackWithItsReason) {
  const std::string path = std::string(GEODE_SAMPLE_DIR) + "/boss_plate.step";
  ASSERT_TRUE(std::filesystem::exists(path)) << "the sample models are built with the project";
  CadModel cad;
  ASSERT_TRUE(CadModel::load(path, cad).ok());
  ImprintReport ir;
  ASSERT_TRUE(cad.imprint_merge({}, ir).ok());  // as geode mesh does: the disk is shared
  ASSERT_EQ(cad.num_volumes(), 2);
  const Index v = 1;  // boss_block (the plate is volume 0)
  const VolumeRoute r = classify_volume(cad, v);
  ASSERT_EQ(r.scheme, VolumeScheme::kSweep) << r.reason;
  ASSERT_EQ(r.caps.size(), 3u) << r.reason;
  SurfaceMeshOptions opt;
  opt.size.size = 2.5;
  opt.extra_constraints = [&](IntervalProblem& p) { add_sweep_constraints(cad, {r}, p); };
  Mesh surface;
  SurfaceMeshReport rep;
  Context ctx;
  ctx.threads = 2;
  ASSERT_TRUE(mesh_surfaces(cad, opt, surface, rep, ctx).ok());
  // The bottom, shared with the plate, stays a source (as mesh_assembly keeps it).
  const Index bottom = lowest_cap(surface, r.caps);
  ASSERT_TRUE(route::face_shared(cad, v, bottom));
  Mesh out;
  SweepReport sr;
  Status s;
  EXPECT_NO_THROW(s = mesh_volume_multisweep(cad, v, r.caps, surface, {}, out, &sr, ctx, {bottom}));
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(sr.imprinted_loops, 0);
  EXPECT_NE(sr.not_imprinted.find("which another volume shares"), std::string::npos)
      << sr.not_imprinted;
  EXPECT_NE(s.message.find("not imprinted: the rim through node"), std::string::npos) << s.message;
  EXPECT_NE(s.message.find("lands on source face " + std::to_string(bottom) +
                           ", which another volume shares"),
            std::string::npos)
      << s.message;
}

TEST(ClassifyVolume, LBracketGoesToGeode) {
  CadModel cad;
  if (!load("l_bracket.stp", cad)) GTEST_SKIP() << "l_bracket.stp absent";
  EXPECT_EQ(classify_volume(cad, 0).scheme, VolumeScheme::kGeode);
}

}  // namespace
}  // namespace geode
