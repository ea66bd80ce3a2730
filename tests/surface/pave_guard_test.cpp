// The overrun guard of pave_face (PaveOptions::max_area_ratio): paving stops when its quads cover
// more than the face's area estimated from the boundary. The estimate must be close to the true
// area, on a plane with a hole and on a curved (periodic) face: a bar below the area covered by a
// complete paving stops it, the default bar lets it finish.
#include <gtest/gtest.h>

#include <string>

#include "mesher/surface/pave.h"
#include "tests/surface/face_cases.h"

namespace geode::test {
namespace {

// Paves `b` with the given area bar; returns the status and the sum of the quads' areas.
Status pave_with_bar(const AnalyticCad& cad, const Mesh& mesh, const FaceBoundary& b, double h,
                     double ratio, double& area) {
  surface::PaveOptions opt;
  opt.max_area_ratio = ratio;
  surface::LocalMesh lm;
  const Status s = surface::pave_face(cad, b, mesh, [h](const Vec3&) { return h; }, opt, lm, {});
  area = 0;
  for (const surface::LocalQuad& q : lm.quads) {
    if (q[0] == kNone) continue;
    const Vec3 d = lm.p[q[2]] - lm.p[q[0]];
    area += 0.5 * (d.cross(lm.p[q[1]] - lm.p[q[0]]).norm() + d.cross(lm.p[q[3]] - lm.p[q[0]]).norm());
  }
  return s;
}

void expect_guard_brackets(const AnalyticCad& cad, const Mesh& mesh, const FaceBoundary& b,
                           double h, double true_area, const char* name) {
  double full = 0, cut = 0;
  const Status ok = pave_with_bar(cad, mesh, b, h, surface::PaveOptions{}.max_area_ratio, full);
  ASSERT_TRUE(ok.ok()) << name << ": " << ok.message;
  EXPECT_NEAR(full, true_area, 0.05 * true_area) << name;  // the paving covers the face once
  // A bar at 70% of the face (plus the guard's slack of 8 edges squared, small here) is passed
  // before paving ends: the guard fires, near the bar (within a row), not at the end.
  const Status stopped = pave_with_bar(cad, mesh, b, h, 0.7, cut);
  EXPECT_FALSE(stopped.ok()) << name;
  EXPECT_NE(stopped.message.find("overran"), std::string::npos) << name << ": " << stopped.message;
  EXPECT_LT(cut, 0.9 * true_area) << name;
  EXPECT_GT(cut, 0.6 * true_area) << name;
}

TEST(PaveGuard, AnnulusAreaBracketed) {
  AnalyticCad cad;
  Mesh mesh;
  const FaceBoundary b = annulus_face(cad, mesh, 96, 48, 0.5);
  expect_guard_brackets(cad, mesh, b, 2 * M_PI / 96, M_PI * (1 - 0.25), "annulus");
}

TEST(PaveGuard, CylinderAreaBracketed) {
  AnalyticCad cad;
  Mesh mesh;
  const double r = 1.0, h = 2.0;
  const FaceBoundary b = cylinder_face(cad, mesh, 48, 16, r, h);
  expect_guard_brackets(cad, mesh, b, 2 * M_PI * r / 48, 2 * M_PI * r * h, "cylinder");
}

}  // namespace
}  // namespace geode::test
