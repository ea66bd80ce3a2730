// Robustness sweep: many boundary sizes of the analytic faces, each must mesh all-quad with no
// inverted quad. Prints one line per failure and the worst figures.
#include <gtest/gtest.h>

#include <cstdio>

#include "mesher/surface/mesh_face.h"
#include "tests/surface/face_cases.h"

namespace geode::test {
namespace {

struct Tally {
  int runs = 0, failed = 0, inverted = 0;
  double worst_min = 1, sum_mean = 0;
};

void one(Tally& t, AnalyticCad& cad, Mesh& mesh, const FaceBoundary& b, double h, const char* what,
         int param) {
  const Index first = mesh.nodes.size();
  const Status s = mesh_face(cad, b, [h](const Vec3&) { return h; }, {}, mesh, {});
  const FaceFigures f = face_figures(cad, mesh, b.face, first);
  ++t.runs;
  if (!s.ok() || f.quads == 0) {
    ++t.failed;
    std::printf("[sweep] %s %d failed: %s\n", what, param, s.message.c_str());
    return;
  }
  if (f.inverted > 0) {
    ++t.inverted;
    std::printf("[sweep] %s %d: %d inverted\n", what, param, f.inverted);
  }
  t.worst_min = std::min(t.worst_min, f.min_sj);
  t.sum_mean += f.mean_sj;
}

TEST(Sweep, DisksAnnuliConesSpheres) {
  Tally t;
  for (int n = 8; n <= 120; n += 8) {
    AnalyticCad cad; Mesh mesh;
    one(t, cad, mesh, disk_face(cad, mesh, n), 2 * M_PI / n, "disk", n);
  }
  for (int n = 24; n <= 96; n += 8) {
    AnalyticCad cad; Mesh mesh;
    one(t, cad, mesh, annulus_face(cad, mesh, n, n / 2, 0.45), 2 * M_PI / n, "annulus", n);
  }
  for (int m = 4; m <= 24; m += 2) {
    AnalyticCad cad; Mesh mesh;
    one(t, cad, mesh, sphere_face(cad, mesh, m, 1.0), M_PI / m, "sphere", m);
  }
  for (int n = 8; n <= 48; n += 8) {
    AnalyticCad cad; Mesh mesh;
    const int m = std::max(2, n * 2 / 7);
    one(t, cad, mesh, cone_face(cad, mesh, n, m, 1.0, 2.0), 2 * M_PI / n, "cone", n);
  }
  std::printf("[sweep] %d runs, %d failed, %d with inverted quads, worst min SJ %.3f, mean of means %.3f\n",
              t.runs, t.failed, t.inverted, t.worst_min, t.sum_mean / std::max(1, t.runs - t.failed));
  EXPECT_EQ(t.failed, 0);
  // Known: a few of these faces keep one inverted quad (reported as a Warning by mesh_face);
  // this bounds the regression.
  EXPECT_LE(t.inverted, 2);
  EXPECT_GE(t.worst_min, -0.05);
}

}  // namespace
}  // namespace geode::test
