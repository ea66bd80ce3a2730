// project_near: Newton in (u, v) from a hint, the global projection only when it cannot converge.
// Regression cases from paving l_bracket.stp face 1 (a 100 x 50 plane): a target on the plane was
// sent to the global search 93% of the time (the foot test was relative to a zero distance), and a
// target outside the face's (u, v) box always was (43% of the calls once the first was fixed).
#include "mesher/surface/project_near.h"

#include <gtest/gtest.h>

#include <random>

#include "tests/surface/analytic_faces.h"

namespace geode::test {
namespace {

using surface::project_near;
using surface::ProjectNearOptions;

// The analytic faces, with the plane's box set to [0, 100] x [0, 50] (an OCCT face's UV bounds)
// and a count of the calls that reach the global projection.
class CountingCad : public AnalyticCad {
 public:
  mutable int global_calls = 0;
  std::array<ParamRange, 2> face_range(Index f) const override {
    if (faces[f].kind == Surf::kPlane) return {{{0, 100, false, 0}, {0, 50, false, 0}}};
    return AnalyticCad::face_range(f);
  }
  Projection project_to_face(Index f, const Vec3& p,
                             std::optional<std::array<double, 2>> hint) const override {
    ++global_calls;
    return AnalyticCad::project_to_face(f, p, hint);
  }
};

TEST(ProjectNear, TargetsOnAPlaneNeedNoGlobalSearch) {
  CountingCad cad;
  cad.faces.push_back({Surf::kPlane, 1.0, 0});
  const auto range = cad.face_range(0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(2, 98), y(2, 48), step(-1.7, 1.7);
  for (int i = 0; i < 200; ++i) {
    const double u = x(rng), v = y(rng);
    const Vec3 target(u + step(rng), v + step(rng), 0.0);  // a paving step from the node at (u, v)
    const Projection pr = project_near(cad, 0, range, target, {u, v});
    ASSERT_TRUE(pr.ok);
    EXPECT_LE(pr.distance, 1e-11);
    EXPECT_NEAR(pr.u, target.x(), 1e-11);
    EXPECT_NEAR(pr.v, target.y(), 1e-11);
  }
  EXPECT_EQ(cad.global_calls, 0);
}

TEST(ProjectNear, TargetsOffACylinderConvergeLocally) {
  CountingCad cad;
  cad.faces.push_back({Surf::kCylinder, 2.0, 5.0});
  const auto range = cad.face_range(0);
  for (int i = 0; i < 50; ++i) {
    const double u = 0.1 * i, v = 1.0 + 0.05 * i;
    // A point in the tangent plane 0.3 from the node: off the surface by ~0.02.
    const FaceEval e = cad.eval_face(0, u, v);
    const Vec3 target = e.p + 0.3 * e.du.normalized();
    const Projection pr = project_near(cad, 0, range, target, {u, v});
    ASSERT_TRUE(pr.ok);
    EXPECT_NEAR((pr.p - Vec3(0, 0, pr.p.z())).norm(), 2.0, 1e-12);
    EXPECT_NEAR(pr.distance, std::hypot(2.0, 0.3) - 2.0, 1e-9);
  }
  EXPECT_EQ(cad.global_calls, 0);
}

TEST(ProjectNear, TargetOutsideTheFaceBoxFailsWithoutGlobalSearch) {
  CountingCad cad;
  cad.faces.push_back({Surf::kPlane, 1.0, 0});
  const auto range = cad.face_range(0);
  const Vec3 below(48.9, -0.15, 0.0);  // beyond the edge v = 0
  const Projection pr = project_near(cad, 0, range, below, {49.5, 1.5});
  EXPECT_FALSE(pr.ok);
  EXPECT_EQ(cad.global_calls, 0);
  ProjectNearOptions opt;
  opt.outside_fails = false;  // the old behaviour: the global search decides
  const Projection g = project_near(cad, 0, range, below, {49.5, 1.5}, opt);
  EXPECT_TRUE(g.ok);
  EXPECT_EQ(cad.global_calls, 1);
}

}  // namespace
}  // namespace geode::test
