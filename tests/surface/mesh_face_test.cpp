// mesh_face on analytic faces: mapping, paving, periodic and degenerate faces, invariants.
#include "mesher/surface/mesh_face.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "tests/surface/face_cases.h"

namespace geode::test {
namespace {

struct FaceRun {
  Status status;
  FaceMeshReport report;
  FaceFigures fig;
  double seconds = 0;
};

FaceRun run(AnalyticCad& cad, Mesh& mesh, const FaceBoundary& b, const char* name, double h,
        FaceScheme scheme = FaceScheme::kAuto) {
  FaceMeshOptions opt;
  opt.scheme = scheme;
  FaceRun r;
  const Index first = mesh.nodes.size();
  std::vector<Vec3> boundary;
  for (Index g : b.loop_nodes) boundary.push_back(mesh.nodes.point(g));
  const auto t0 = std::chrono::steady_clock::now();
  r.status = mesh_face(cad, b, [h](const Vec3&) { return h; }, opt, mesh, {}, &r.report);
  r.seconds = seconds_since(t0);
  r.fig = face_figures(cad, mesh, b.face, first);
  if (const char* dir = std::getenv("SURFACE_SVG_DIR"))
    write_svg(cad, mesh, b.face, (std::string(dir) + "/" + name + ".svg").c_str());
  for (std::size_t k = 0; k < boundary.size(); ++k)
    EXPECT_EQ(boundary[k], mesh.nodes.point(b.loop_nodes[k])) << name << ": boundary moved";
  std::printf("[figures] %-22s %-4s quads %5d  minSJ %.3f  meanSJ %.3f  val4 %.2f  %.3fs  %s\n",
              name, r.report.scheme.c_str(), r.fig.quads, r.fig.min_sj, r.fig.mean_sj,
              r.fig.valence4, r.seconds, r.status.message.c_str());
  return r;
}

void expect_valid(const FaceRun& r, double min_sj) {
  EXPECT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_GT(r.fig.quads, 0);
  EXPECT_EQ(r.fig.inverted, 0);
  EXPECT_GE(r.fig.min_sj, min_sj);
  EXPECT_TRUE(r.fig.owners_ok);
  EXPECT_LE(r.fig.max_off_surface, 1e-12);
}

TEST(MeshFace, PlanarSquareMapsToTheRegularGrid) {
  for (double stretch : {1.0, 100.0}) {
    AnalyticCad cad;
    Mesh mesh;
    const FaceBoundary b = square_face(cad, mesh, 8, stretch);
    const Index first = mesh.nodes.size();
    const FaceRun r = run(cad, mesh, b, stretch == 1 ? "square" : "square u*100", 0.125);
    expect_valid(r, 1.0 - 1e-12);
    EXPECT_EQ(r.report.scheme, "map");
    EXPECT_EQ(r.fig.quads, 64);
    ASSERT_EQ(mesh.nodes.size() - first, 49);
    // Every grid node at (i/8, j/8) exactly: each appears once.
    std::set<std::pair<int, int>> seen;
    for (Index i = first; i < mesh.nodes.size(); ++i) {
      const Vec3 p = mesh.nodes.point(i);
      const double x = p.x() * 8, y = p.y() * 8;
      EXPECT_NEAR(x, std::round(x), 1e-12);
      EXPECT_NEAR(y, std::round(y), 1e-12);
      EXPECT_NEAR(mesh.nodes.u[i], p.x() * stretch, 1e-12);
      seen.insert({int(std::lround(x)), int(std::lround(y))});
    }
    EXPECT_EQ(seen.size(), 49u);
    EXPECT_EQ(r.fig.valence4, 1.0);
  }
}

TEST(MeshFace, MapSidesFindsTheCorners) {
  AnalyticCad cad;
  Mesh mesh;
  const FaceBoundary sq = square_face(cad, mesh, 4);
  const auto s = map_sides(cad, sq, mesh);
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->corners, (std::array<Index, 4>{0, 4, 8, 12}));
  EXPECT_TRUE(s->counts_match());
  EXPECT_NEAR(s->angles[0], M_PI / 2, 1e-12);
  const FaceBoundary disk = disk_face(cad, mesh, 16);
  EXPECT_FALSE(map_sides(cad, disk, mesh).has_value());
  const FaceBoundary l = l_face(cad, mesh, 4);
  EXPECT_FALSE(map_sides(cad, l, mesh).has_value());  // six corners
  const FaceBoundary cone = cone_face(cad, mesh, 16, 6, 1, 2);
  EXPECT_FALSE(map_sides(cad, cone, mesh).has_value());  // degenerate side at the apex
}

TEST(MeshFace, DiskPavesAllQuad) {
  AnalyticCad cad;
  Mesh mesh;
  const int n = 48;
  const FaceBoundary b = disk_face(cad, mesh, n);
  const FaceRun r = run(cad, mesh, b, "disk", 2 * M_PI / n);
  expect_valid(r, 0.3);
  EXPECT_EQ(r.report.scheme, "pave");
  EXPECT_GE(r.fig.mean_sj, 0.85);
  EXPECT_GE(r.fig.valence4, 0.7);
}

TEST(MeshFace, StretchedParameterizationPavesLikeTheUnstretchedOne) {
  AnalyticCad cad;
  Mesh m1, m2;
  const int n = 40;
  const FaceRun r1 = run(cad, m1, disk_face(cad, m1, n, 1.0), "disk", 2 * M_PI / n);
  const FaceRun r2 = run(cad, m2, disk_face(cad, m2, n, 100.0), "disk u*100", 2 * M_PI / n);
  expect_valid(r2, 0.3);
  EXPECT_EQ(r1.fig.quads, r2.fig.quads);
  EXPECT_NEAR(r1.fig.min_sj, r2.fig.min_sj, 0.02);
  EXPECT_NEAR(r1.fig.mean_sj, r2.fig.mean_sj, 0.01);
}

TEST(MeshFace, AnnulusWithAHole) {
  AnalyticCad cad;
  Mesh mesh;
  const FaceRun r = run(cad, mesh, annulus_face(cad, mesh, 48, 24, 0.4), "annulus", 2 * M_PI / 48);
  expect_valid(r, 0.3);
  EXPECT_GE(r.fig.mean_sj, 0.8);
}

TEST(MeshFace, LShape) {
  AnalyticCad cad;
  Mesh mesh;
  const FaceRun r = run(cad, mesh, l_face(cad, mesh, 6), "L-shape", 1.0 / 6);
  expect_valid(r, 0.3);
  EXPECT_GE(r.fig.mean_sj, 0.85);
}

TEST(MeshFace, CylinderMapsAndPaves) {
  for (FaceScheme s : {FaceScheme::kAuto, FaceScheme::kPave}) {
    AnalyticCad cad;
    Mesh mesh;
    const FaceBoundary b = cylinder_face(cad, mesh, 24, 8, 1.0, 2.0);
    const FaceRun r = run(cad, mesh, b, s == FaceScheme::kAuto ? "cylinder" : "cylinder paved",
                      2 * M_PI / 24, s);
    expect_valid(r, 0.3);
    EXPECT_EQ(r.report.scheme, s == FaceScheme::kAuto ? "map" : "pave");
    if (s == FaceScheme::kAuto) { EXPECT_EQ(r.fig.quads, 24 * 8); }
  }
}

TEST(MeshFace, ConeWithApex) {
  AnalyticCad cad;
  Mesh mesh;
  const FaceBoundary b = cone_face(cad, mesh, 32, 12, 1.0, 2.0);
  const FaceRun r = run(cad, mesh, b, "cone", std::hypot(1.0, 2.0) / 12);
  expect_valid(r, 0.2);
  EXPECT_EQ(r.report.scheme, "pave");
}

// A sharp apex (developed angle 2 pi sin(atan(1/4)) = 87 degrees, sharper than cone.brep's 114)
// with a fine seam: the seam operation there merges nodes that other loops still used (an open
// quad-shaped hole on cone.brep, fixed in Paver::seam).
TEST(MeshFace, SharpConeApex) {
  AnalyticCad cad;
  Mesh mesh;
  const FaceBoundary b = cone_face(cad, mesh, 16, 16, 1.0, 4.0);
  const FaceRun r = run(cad, mesh, b, "sharp cone", std::hypot(1.0, 4.0) / 16);
  expect_valid(r, 0.2);
  EXPECT_TRUE(r.fig.closed) << "open edges inside the face";
}

TEST(MeshFace, Sphere) {
  AnalyticCad cad;
  Mesh mesh;
  const FaceBoundary b = sphere_face(cad, mesh, 12, 1.0);
  const FaceRun r = run(cad, mesh, b, "sphere", M_PI / 12);
  expect_valid(r, 0.2);
  EXPECT_EQ(r.report.scheme, "pave");
}

TEST(MeshFace, TorusMaps) {
  AnalyticCad cad;
  Mesh mesh;
  const FaceBoundary b = torus_face(cad, mesh, 32, 12, 2.0, 0.6);
  const FaceRun r = run(cad, mesh, b, "torus", 2 * M_PI * 2 / 32);
  expect_valid(r, 0.3);
  EXPECT_EQ(r.report.scheme, "map");
  EXPECT_EQ(r.fig.quads, 32 * 12);
}

TEST(MeshFace, Deterministic) {
  AnalyticCad cad;
  Mesh m1, m2;
  run(cad, m1, annulus_face(cad, m1, 40, 20, 0.45), "annulus (1)", 2 * M_PI / 40);
  run(cad, m2, annulus_face(cad, m2, 40, 20, 0.45), "annulus (2)", 2 * M_PI / 40);
  ASSERT_EQ(m1.nodes.size(), m2.nodes.size());
  EXPECT_EQ(m1.nodes.x, m2.nodes.x);
  EXPECT_EQ(m1.nodes.y, m2.nodes.y);
  EXPECT_EQ(m1.nodes.u, m2.nodes.u);
  EXPECT_EQ(m1.quads, m2.quads);
}

// The strip [0, 7] x [0, 0.1] of a plane: 7 even intervals below, above 7 from x = 7 back to 0
// of 0.1 and then 1.15 each, one across each end. Its map is valid but poor (the columns lean,
// the last one is a sliver), and it has no free node for smoothing to move.
FaceBoundary skewed_strip(AnalyticCad& cad, Mesh& mesh) {
  cad.faces.push_back({Surf::kPlane, 1.0, 0});
  LoopBuilder lb(cad, mesh, cad.num_faces() - 1);
  const auto add = [&](double x, double y, bool vertex) { lb.entry(lb.node(x, y), x, y, vertex); };
  for (int i = 0; i < 7; ++i) add(i, 0, i == 0);
  add(7, 0, true);
  add(7, 0.1, true);
  for (int i = 0; i < 6; ++i) add(6.9 - 1.15 * i, 0.1, false);
  add(0, 0.1, true);
  lb.end_loop();
  return lb.b;
}

// A four-sided face whose map is valid but below map_min_sj is paved; when paving fails, the map
// is kept (piattello.stp face 46, a fillet strip where every paving variant is stuck). Paving is
// made to fail here by max_quads = 0: with the map refused (kPave) the face then fails.
TEST(MeshFace, PoorMapIsKeptWhenPavingFails) {
  FaceMeshOptions opt;
  opt.pave.max_quads = 0;
  {
    AnalyticCad cad;
    Mesh mesh;
    const FaceBoundary b = skewed_strip(cad, mesh);
    FaceMeshReport rep;
    const Status s = mesh_face(cad, b, [](const Vec3&) { return 1.0; }, opt, mesh, {}, &rep);
    ASSERT_TRUE(s.ok()) << s.message;
    EXPECT_EQ(rep.scheme, "map");
    EXPECT_EQ(rep.quads, 7);
    EXPECT_EQ(rep.inverted, 0u);
    EXPECT_GT(rep.min_sj, 0.0);
    EXPECT_LT(rep.min_sj, opt.map_min_sj);  // the map really was below the bar
  }
  AnalyticCad cad;
  Mesh mesh;
  const FaceBoundary b = skewed_strip(cad, mesh);
  opt.scheme = FaceScheme::kPave;
  EXPECT_FALSE(mesh_face(cad, b, [](const Vec3&) { return 1.0; }, opt, mesh, {}).ok());
}

// sides_at(): the MapSides between given corners (a caller's, mesh_face.h map_corners).
TEST(MeshFace, SidesAtCountsBetweenTheGivenCorners) {
  AnalyticCad cad;
  Mesh mesh;
  const FaceBoundary sq = square_face(cad, mesh, 4);
  const auto s = surface::sides_at(cad, sq, mesh, {0, 5, 8, 12});
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->corners, (std::array<Index, 4>{0, 5, 8, 12}));
  EXPECT_EQ(s->counts, (std::array<Index, 4>{5, 3, 4, 4}));
  EXPECT_FALSE(s->counts_match());
  EXPECT_NEAR(s->angles[0], M_PI / 2, 1e-12);
  EXPECT_NEAR(s->angles[1], M_PI, 1e-12);  // a straight node, as asked
  EXPECT_FALSE(surface::sides_at(cad, sq, mesh, {4, 0, 8, 12}).has_value());   // out of order
  EXPECT_FALSE(surface::sides_at(cad, sq, mesh, {0, 4, 8, 16}).has_value());   // out of range
  // A cone's apex side (two consecutive entries of the apex node) cannot be mapped, whatever
  // corners are given (map_sides() refuses it too).
  const int n = 16, m = 6;
  const FaceBoundary cone = cone_face(cad, mesh, n, m, 1, 2);
  ASSERT_EQ(cone.loop_nodes[0], cone.loop_nodes[1]);
  EXPECT_FALSE(surface::sides_at(cad, cone, mesh, {0, 1, m + 1, m + n + 1}).has_value());
}

// A plane pentagon A(0,0) B(4,0) C(4,2) D(0.6,2) E(0,1.5) with 4, 2, 4, 1, 1 intervals: its
// sharpest four vertices (map_sides(), chord angles 90, 90, 90 at A B C and 130 at E, 140 at D)
// are A B C E, whose counts 4 2 5 1 do not match; between A B C D (4 2 4 2) it maps.
FaceBoundary pentagon(AnalyticCad& cad, Mesh& mesh) {
  cad.faces.push_back({Surf::kPlane, 1.0, 0});
  LoopBuilder lb(cad, mesh, cad.num_faces() - 1);
  const auto add = [&](double x, double y, bool vertex) { lb.entry(lb.node(x, y), x, y, vertex); };
  for (int i = 0; i < 4; ++i) add(i, 0, i == 0);                   // A..B, positions 0-3
  add(4, 0, true);                                                 // B, 4
  add(4, 1, false);
  for (int i = 0; i < 4; ++i) add(4 - 0.85 * i, 2, i == 0);        // C..D, 6-9
  add(0.6, 2, true);                                               // D, 10
  add(0, 1.5, true);                                               // E, 11
  lb.end_loop();
  return lb.b;
}

TEST(MeshFace, GivenCornersMapWhereTheChordCornersDiffer) {
  const std::array<Index, 4> given{0, 4, 6, 10};
  AnalyticCad cad;
  Mesh mesh;
  const FaceBoundary b = pentagon(cad, mesh);
  const auto chord = map_sides(cad, b, mesh);
  ASSERT_TRUE(chord.has_value());
  EXPECT_EQ(chord->corners, (std::array<Index, 4>{0, 4, 6, 11}));
  EXPECT_FALSE(chord->counts_match());
  const auto s = surface::sides_at(cad, b, mesh, given);
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->counts, (std::array<Index, 4>{4, 2, 4, 2}));
  FaceMeshOptions opt;
  opt.map_corners = given;
  FaceMeshReport rep;
  const Index before = mesh.nodes.size();
  const Status st = mesh_face(cad, b, [](const Vec3&) { return 1.0; }, opt, mesh, {}, &rep);
  ASSERT_TRUE(st.ok()) << st.message;
  EXPECT_EQ(rep.scheme, "map");
  EXPECT_EQ(rep.quads, 8);                              // the 4 x 2 lattice
  EXPECT_EQ(mesh.nodes.size() - before, 3);             // its (4 - 1) x (2 - 1) inner nodes
  EXPECT_EQ(rep.inverted, 0u);
  EXPECT_GT(rep.min_sj, 0.0);
}

// Corners given at straight nodes of a square (one past each vertex) map it with a 180-degree
// quad corner at each, a folded map (scaled Jacobian 0): it is not kept, the square submaps or
// paves as without the corners.
TEST(MeshFace, FoldedMapBetweenGivenCornersIsNotKept) {
  AnalyticCad cad;
  Mesh mesh;
  const FaceBoundary sq = square_face(cad, mesh, 4);
  FaceMeshOptions opt;
  opt.map_corners = std::array<Index, 4>{1, 5, 9, 13};
  ASSERT_TRUE(surface::sides_at(cad, sq, mesh, *opt.map_corners)->counts_match());
  FaceMeshReport rep;
  const Status st = mesh_face(cad, sq, [](const Vec3&) { return 0.25; }, opt, mesh, {}, &rep);
  ASSERT_TRUE(st.ok()) << st.message;
  EXPECT_NE(rep.scheme, "map");
  EXPECT_EQ(rep.inverted, 0u);
  EXPECT_GT(rep.min_sj, 0.5);
}

TEST(MeshFace, OddBoundaryFailsCleanly) {
  AnalyticCad cad;
  Mesh mesh;
  const FaceBoundary b = disk_face(cad, mesh, 17);
  const Index nodes = mesh.nodes.size();
  const Status s = mesh_face(cad, b, {}, {}, mesh, {});
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(mesh.nodes.size(), nodes);
  EXPECT_TRUE(mesh.quads.empty());
}

}  // namespace
}  // namespace geode::test
