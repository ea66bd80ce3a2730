// Warm-started projections of points that lie on the entity (distance 0) converge locally: the
// Newton foot tests of geometry/project.cpp have an absolute part, so the global search
// (CadModel::global_projections counts it) is not run. With a foot test relative to the distance
// alone, every one of these projections fell through to the global search.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "tests/geometry/test_util.h"

namespace geode {
namespace {

using test::sample;

// Points on each face of `m` at a few parameters near the middle of its (u, v) box, projected with
// a hint a little off their own (u, v): each must come back onto itself, without a global search.
void expect_faces_warm(const CadModel& m) {
  Index tested = 0;
  for (Index f = 0; f < m.num_faces(); ++f) {
    const auto r = m.face_range(f);
    for (const double s : {0.45, 0.5, 0.55}) {
      const double u = r[0].lo + s * (r[0].hi - r[0].lo), v = r[1].lo + (1 - s) * (r[1].hi - r[1].lo);
      const Vec3 p = m.eval_face(f, u, v).p;
      // Outside the trim (an L-shaped face's box centre) the nearest face point is elsewhere.
      if (m.project_to_face(f, p).distance > 1e-9 * (1 + p.norm())) continue;
      ++tested;
      const std::uint64_t before = m.global_projections();
      const double du = 0.01 * (r[0].hi - r[0].lo), dv = -0.01 * (r[1].hi - r[1].lo);
      const Projection pr = m.project_to_face(f, p, std::array<double, 2>{u + du, v + dv});
      ASSERT_TRUE(pr.ok) << "face " << f;
      EXPECT_LT(pr.distance, 1e-9 * (1 + p.norm())) << "face " << f;
      EXPECT_EQ(m.global_projections(), before) << "face " << f << " at s " << s;
    }
  }
  EXPECT_GT(tested, m.num_faces());
}

TEST(ProjectWarm, PointsOnFacesConvergeWithoutGlobalSearch) {
  expect_faces_warm(test::load_ok(sample("cylinder.step")));  // a cylinder and two disks
  expect_faces_warm(test::load_ok(sample("l_bracket.step")));
}

TEST(ProjectWarm, PointsOnCurvesConvergeWithoutGlobalSearch) {
  const CadModel m = test::load_ok(sample("l_bracket.step"));
  Index tested = 0;
  for (Index c = 0; c < m.num_curves(); ++c) {
    const ParamRange r = m.curve_range(c);
    if (!(r.hi > r.lo)) continue;
    for (const double s : {0.3, 0.5, 0.7}) {
      const double t = r.lo + s * (r.hi - r.lo);
      const Vec3 p = m.eval_curve(c, t).p;
      const std::uint64_t before = m.global_projections();
      const Projection pr = m.project_to_curve(c, p, t + 0.02 * (r.hi - r.lo));
      ASSERT_TRUE(pr.ok) << "curve " << c;
      EXPECT_LT(pr.distance, 1e-9 * (1 + p.norm())) << "curve " << c;
      EXPECT_EQ(m.global_projections(), before) << "curve " << c << " at s " << s;
      ++tested;
    }
  }
  EXPECT_GT(tested, 0);
}

// The counter does count: a point far off the face with a hint on the far side is not kept
// locally (the warm foot is a maximum or no better than the start), so the global search runs.
TEST(ProjectWarm, BadWarmStartIsCounted) {
  const CadModel m = test::load_ok(sample("cylinder.step"));  // r = 20, h = 60, axis z
  const Index f = test::first_face_of_type(m, SurfaceType::kCylinder);
  ASSERT_NE(f, kNone);
  const std::uint64_t before = m.global_projections();
  const Projection pr = m.project_to_face(f, Vec3(30, 0.5, 10), std::array<double, 2>{M_PI, 55});
  ASSERT_TRUE(pr.ok);
  EXPECT_GT(m.global_projections(), before);
}

}  // namespace
}  // namespace geode
