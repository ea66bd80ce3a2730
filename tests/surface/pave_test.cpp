// Paving on harder planar cases: a large disk (time and quality), a thin annulus (two elements
// across), a face with two holes, and a sharp corner.
#include "mesher/surface/pave.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "mesher/surface/mesh_face.h"
#include "tests/surface/face_cases.h"

namespace geode::test {
namespace {

FaceFigures mesh_and_measure(AnalyticCad& cad, Mesh& mesh, const FaceBoundary& b, double h,
                             const char* name, Status* status = nullptr) {
  const Index first = mesh.nodes.size();
  const auto t0 = std::chrono::steady_clock::now();
  FaceMeshOptions opt;
  opt.scheme = FaceScheme::kPave;
  const Status s = mesh_face(cad, b, [h](const Vec3&) { return h; }, opt, mesh, {});
  const double t = seconds_since(t0);
  const FaceFigures f = face_figures(cad, mesh, b.face, first);
  if (const char* dir = std::getenv("SURFACE_SVG_DIR"))
    write_svg(cad, mesh, b.face, (std::string(dir) + "/" + name + ".svg").c_str());
  std::printf("[figures] %-22s pave quads %5d  minSJ %.3f  meanSJ %.3f  val4 %.2f  %.3fs  %s\n",
              name, f.quads, f.min_sj, f.mean_sj, f.valence4, t, s.message.c_str());
  if (status) *status = s;
  EXPECT_TRUE(s.ok()) << name << ": " << s.message;
  EXPECT_EQ(f.inverted, 0) << name;
  EXPECT_LE(f.max_off_surface, 1e-12) << name;
  EXPECT_TRUE(f.owners_ok) << name;
  return f;
}

TEST(Pave, LargeDisk) {
  AnalyticCad cad;
  Mesh mesh;
  const int n = 160;
  const FaceFigures f = mesh_and_measure(cad, mesh, disk_face(cad, mesh, n), 2 * M_PI / n, "disk n=160");
  EXPECT_GE(f.min_sj, 0.3);
  EXPECT_GE(f.mean_sj, 0.85);
  // Area of the unit disk / h^2 is about 2040 quads of the target size.
  EXPECT_GT(f.quads, 1500);
  EXPECT_LT(f.quads, 3500);
}

TEST(Pave, ThinAnnulusTwoAcross) {
  AnalyticCad cad;
  Mesh mesh;
  // Width 0.1, boundary spacing about 0.05: two elements across.
  const FaceFigures f = mesh_and_measure(cad, mesh, annulus_face(cad, mesh, 126, 114, 0.9),
                                         2 * M_PI / 126, "thin annulus");
  EXPECT_GE(f.min_sj, 0.3);
}

TEST(Pave, TwoHoles) {
  AnalyticCad cad;
  Mesh mesh;
  cad.faces.push_back({Surf::kPlane, 1.0, 0});
  LoopBuilder lb(cad, mesh, 0);
  circle_loop(lb, 64, 1.0, 1.0, true);
  // Two holes of radius 0.25 centred at x = -0.5 and x = +0.5 (clockwise).
  for (double cx : {-0.5, 0.5}) {
    for (int i = 0; i < 16; ++i) {
      const double t = -2 * M_PI * i / 16;
      const double x = cx + 0.25 * std::cos(t), y = 0.25 * std::sin(t);
      lb.entry(lb.node(x, y), x, y, i == 0);
    }
    lb.end_loop();
  }
  const FaceFigures f = mesh_and_measure(cad, mesh, lb.b, 2 * M_PI / 64, "two holes");
  EXPECT_GE(f.min_sj, 0.2);
}

TEST(Pave, SharpCorner) {
  AnalyticCad cad;
  Mesh mesh;
  cad.faces.push_back({Surf::kPlane, 1.0, 0});
  LoopBuilder lb(cad, mesh, 0);
  // A 30-degree wedge of a disk: corners of 30, 90 and 90 degrees.
  const int nr = 10, na = 6;
  for (int i = 0; i < nr; ++i) lb.entry(lb.node(double(i) / nr, 0), double(i) / nr, 0, i == 0);
  for (int i = 0; i < na; ++i) {
    const double t = M_PI / 6 * i / na;
    lb.entry(lb.node(std::cos(t), std::sin(t)), std::cos(t), std::sin(t), i == 0);
  }
  for (int i = 0; i < nr; ++i) {
    const double r = 1.0 - double(i) / nr, c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
    lb.entry(lb.node(r * c, r * s), r * c, r * s, i == 0);
  }
  lb.end_loop();
  const FaceFigures f = mesh_and_measure(cad, mesh, lb.b, 0.1, "30-degree wedge");
  EXPECT_GT(f.min_sj, 0.0);
}

}  // namespace
}  // namespace geode::test
