// Projection onto curves and trimmed faces: on the radius, inside the trim, global when the warm
// start is bad, onto the boundary when the foot is outside, no blow-up at apexes and poles, and
// the same results from several threads.
#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "tests/geometry/test_util.h"

namespace geode {
namespace {

using test::sample;
using test::shared;

// The surface point at the projection's (u, v) is the projection's point (node invariant).
void expect_on_face(const CadModel& m, Index f, const Projection& pr, double tol = 1e-6) {
  ASSERT_TRUE(pr.ok);
  EXPECT_LT((m.eval_face(f, pr.u, pr.v).p - pr.p).norm(), tol);
  const auto r = m.face_range(f);
  EXPECT_GE(pr.u, r[0].lo - 1e-9);
  EXPECT_LE(pr.u, r[0].hi + 1e-9);
  EXPECT_GE(pr.v, r[1].lo - 1e-9);
  EXPECT_LE(pr.v, r[1].hi + 1e-9);
}

TEST(Project, CylinderLandsOnRadius) {
  CadModel m = test::load_ok(sample("cylinder.step"));  // r = 20, h = 60, axis z
  const Index f = test::first_face_of_type(m, SurfaceType::kCylinder);
  ASSERT_NE(f, kNone);
  for (double a : {0.1, 1.0, 2.5, 4.0, 6.2}) {
    const Vec3 p(35 * std::cos(a), 35 * std::sin(a), 25);
    for (int hinted = 0; hinted < 2; ++hinted) {
      const Projection pr = hinted ? m.project_to_face(f, p, std::array<double, 2>{a + 2 * M_PI, 20})
                                   : m.project_to_face(f, p);
      expect_on_face(m, f, pr);
      EXPECT_NEAR(std::hypot(pr.p.x(), pr.p.y()), 20, 1e-7);
      EXPECT_NEAR(pr.p.z(), 25, 1e-7);
      EXPECT_NEAR(pr.distance, 15, 1e-7);
    }
  }
}

TEST(Project, BadWarmStartStillFindsGlobalNearest) {
  CadModel m = test::load_ok(sample("cylinder.step"));
  const Index f = test::first_face_of_type(m, SurfaceType::kCylinder);
  const Vec3 p(30, 0.5, 10);  // nearest at u ~ 0; start on the far side
  const Projection pr = m.project_to_face(f, p, std::array<double, 2>{M_PI, 55});
  EXPECT_NEAR(pr.distance, std::hypot(30, 0.5) - 20, 1e-7);
  EXPECT_NEAR(pr.p.z(), 10, 1e-7);
  // Same on the circular edge: start half way round.
  Index circle = kNone;
  for (Index c = 0; c < m.num_curves(); ++c)
    if (m.curves()[c].type == CurveType::kCircle) circle = c;
  ASSERT_NE(circle, kNone);
  const Vec3 on = m.eval_curve(circle, 1.0).p;
  const Vec3 q = on + 0.5 * Vec3(on.x(), on.y(), 0);  // 10 outside the r = 20 circle
  const Projection pc = m.project_to_curve(circle, q, 1.0 + M_PI);
  EXPECT_NEAR(pc.distance, 10, 1e-7);
  EXPECT_LT((m.eval_curve(circle, pc.u).p - pc.p).norm(), 1e-9);
}

TEST(Project, BeyondTrimProjectsOntoBoundary) {
  CadModel m = test::load_ok(sample("box_hole.step"));  // 100 x 60 x 40, hole r = 12 at (50, 30)
  Index top = kNone;
  for (Index f = 0; f < m.num_faces(); ++f)
    if (m.faces()[f].type == SurfaceType::kPlane && std::abs(m.eval_face(f, m.face_range(f)[0].lo,
                                                              m.face_range(f)[1].lo).p.z() - 40) < 1e-9)
      top = f;
  ASSERT_NE(top, kNone);
  // Above the hole: the untrimmed plane's foot is in the hole; the face's nearest is on its rim.
  const Projection in_hole = m.project_to_face(top, Vec3(53, 30, 45));
  expect_on_face(m, top, in_hole);
  EXPECT_NEAR(std::hypot(in_hole.p.x() - 50, in_hole.p.y() - 30), 12, 1e-6);
  EXPECT_NEAR(in_hole.p.x(), 62, 1e-6);
  EXPECT_NEAR(in_hole.p.z(), 40, 1e-9);
  // Beyond the outer boundary, with a warm start inside.
  const Projection out = m.project_to_face(top, Vec3(150, 20, 45), std::array<double, 2>{0.0, 0.0});
  EXPECT_NEAR((out.p - Vec3(100, 20, 40)).norm(), 0, 1e-6);
  // Beyond a line's end: the end point.
  for (Index c = 0; c < m.num_curves(); ++c) {
    if (m.curves()[c].type != CurveType::kLine) continue;
    const ParamRange r = m.curve_range(c);
    const Vec3 a = m.eval_curve(c, r.lo).p, b = m.eval_curve(c, r.hi).p;
    const Projection pe = m.project_to_curve(c, b + 2.0 * (b - a), r.lo);
    EXPECT_NEAR((pe.p - b).norm(), 0, 1e-9);
    EXPECT_NEAR(pe.u, r.hi, 1e-9);
  }
}

TEST(Project, PeriodicSeamNormalised) {
  CadModel m = test::load_ok(sample("cylinder.step"));
  const Index f = test::first_face_of_type(m, SurfaceType::kCylinder);
  const auto r = m.face_range(f);
  ASSERT_TRUE(r[0].periodic);
  // Just across the seam, warm-started on the other side of it.
  const Vec3 p(25 * std::cos(-0.01), 25 * std::sin(-0.01), 30);
  const Projection pr = m.project_to_face(f, p, std::array<double, 2>{r[0].lo + 0.02, 30});
  expect_on_face(m, f, pr);
  EXPECT_NEAR(pr.distance, 5, 1e-7);
}

TEST(Project, ConeApexDoesNotBlowUp) {
  const std::string p = shared("cone.brep");  // r = 100, h = 300, true apex
  GEODE_REQUIRE_FILE(p);
  CadModel m = test::load_ok(p);
  const Index f = test::first_face_of_type(m, SurfaceType::kCone);
  ASSERT_NE(f, kNone);
  Vec3 apex = Vec3::Zero();
  for (const CadCurve& c : m.curves())
    if (c.degenerate) apex = m.vertex_point(c.vertices[0]);
  const auto r = m.face_range(f);
  for (const Vec3& d : {Vec3(0, 0, 1), Vec3(0, 0, 0.01), Vec3(1, 1, 1), Vec3(3, 0, -2)}) {
    const Vec3 q = apex + d;
    for (int hinted = 0; hinted < 2; ++hinted) {
      const Projection pr = hinted ? m.project_to_face(f, q, std::array<double, 2>{r[0].lo, r[1].hi})
                                   : m.project_to_face(f, q);
      ASSERT_TRUE(pr.ok);
      EXPECT_TRUE(std::isfinite(pr.u) && std::isfinite(pr.v));
      EXPECT_LE(pr.distance, d.norm() + 1e-9);  // no worse than the apex itself
      expect_on_face(m, f, pr, 1e-5);
      const FaceEval e = m.eval_face(f, pr.u, pr.v);
      EXPECT_NEAR(e.normal.norm(), 1.0, 1e-9);
    }
  }
}

TEST(Project, SpherePoleDoesNotBlowUp) {
  const std::string p = shared("box_sphere_imprint.brep");  // sphere r = 10 before imprint
  GEODE_REQUIRE_FILE(p);
  CadModel m = test::load_ok(p);
  const Index f = test::first_face_of_type(m, SurfaceType::kSphere);
  ASSERT_NE(f, kNone);
  const auto r = m.face_range(f);
  const double vpole = r[1].hi;  // v = pi/2, the north pole
  const Vec3 pole = m.eval_face(f, 0.3, vpole).p, centre = m.eval_face(f, 0.0, r[1].lo).p * 0.5 +
                                                             m.eval_face(f, 0.0, r[1].hi).p * 0.5;
  const Vec3 q = pole + (pole - centre) * 0.5 + Vec3(1e-3, 0, 0);
  const Projection pr = m.project_to_face(f, q, std::array<double, 2>{2.0, vpole});
  expect_on_face(m, f, pr, 1e-5);
  EXPECT_NEAR((pr.p - centre).norm(), 10, 1e-6);
  EXPECT_NEAR(pr.distance, (q - centre).norm() - 10, 1e-6);
  const FaceEval e = m.eval_face(f, 0.7, vpole);
  EXPECT_NEAR(e.normal.norm(), 1.0, 1e-9);
  EXPECT_GT(e.normal.dot(pole - centre), 0.99 * 10);  // outward at the pole
  const auto k = m.face_curvatures(f, 0.7, vpole);
  EXPECT_TRUE(std::isfinite(k[0]) && std::isfinite(k[1]));
}

TEST(Project, ThreadSafeAndRepeatable) {
  CadModel m = test::load_ok(sample("l_bracket.step"));
  std::vector<Vec3> pts;
  for (int i = 0; i < 200; ++i)
    pts.emplace_back(std::fmod(i * 7.31, 90) - 5, std::fmod(i * 3.17, 50) - 5, std::fmod(i * 5.77, 70) - 5);
  auto run = [&](std::vector<Projection>& out) {
    for (const Vec3& p : pts)
      for (Index f = 0; f < m.num_faces(); ++f) out.push_back(m.project_to_face(f, p));
  };
  std::vector<Projection> serial, t1, t2;
  run(serial);
  std::thread a([&] { run(t1); }), b([&] { run(t2); });
  a.join();
  b.join();
  ASSERT_EQ(serial.size(), t1.size());
  for (std::size_t i = 0; i < serial.size(); ++i) {
    EXPECT_EQ(serial[i].u, t1[i].u);
    EXPECT_EQ(serial[i].v, t2[i].v);
    EXPECT_EQ(serial[i].distance, t2[i].distance);
  }
  // The nearest of all faces is never farther than any single face.
  const Projection all = m.project_to_faces(m.faces_of_volume(0), pts[3]);
  for (Index f = 0; f < m.num_faces(); ++f) EXPECT_LE(all.distance, serial[3 * m.num_faces() + f].distance + 1e-12);
}

}  // namespace
}  // namespace geode

namespace geode {
namespace {

// On a real part with trimmed cylinders, splines and sliver faces: a point offset by eps along
// the normal from a face point projects back within eps, whatever the warm start (a warm start
// at a corner of the uv box once stuck on the clamped box: regression), and the projected point
// is the surface point at its (u, v).
TEST(Project, OffsetPointsComeBackOnARealPart) {
  const std::string p = test::shared("piattello.stp");
  GEODE_REQUIRE_FILE(p);
  CadModel m = test::load_ok(p);
  const double eps = 1e-3 * m.bbox().diagonal();
  const Vec3 lo = m.bbox().lo, hi = m.bbox().hi;
  for (Index f = 0; f < m.num_faces(); ++f) {
    SCOPED_TRACE("face " + std::to_string(f));
    const auto r = m.face_range(f);
    const Projection q = m.project_to_face(f, lo + 0.3 * (hi - lo));
    ASSERT_TRUE(q.ok);
    EXPECT_LT((m.eval_face(f, q.u, q.v).p - q.p).norm(), 1e-9 * m.bbox().diagonal());
    const Vec3 p2 = q.p + eps * m.eval_face(f, q.u, q.v).normal;
    for (const auto& hint : {std::optional<std::array<double, 2>>{},
                             std::optional<std::array<double, 2>>{{q.u, q.v}},
                             std::optional<std::array<double, 2>>{{r[0].lo, r[1].hi}}}) {
      const Projection b = m.project_to_face(f, p2, hint);
      ASSERT_TRUE(b.ok);
      EXPECT_LE(b.distance, eps * (1 + 1e-6));
      EXPECT_TRUE(std::isfinite(b.u) && std::isfinite(b.v));
    }
  }
}

}  // namespace
}  // namespace geode
