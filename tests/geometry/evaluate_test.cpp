// Evaluation: derivatives agree with finite differences, normals point out of the solid (the
// face's orientation applied), principal curvatures of a cylinder.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "tests/geometry/test_util.h"

namespace geode {
namespace {

using test::sample;

TEST(Evaluate, DerivativesMatchFiniteDifferences) {
  CadModel m = test::load_ok(sample("square_duct.step"));
  const double h = 1e-5;
  for (Index f = 0; f < m.num_faces(); ++f) {
    const auto r = m.face_range(f);
    const double u = 0.37 * r[0].lo + 0.63 * r[0].hi, v = 0.52 * r[1].lo + 0.48 * r[1].hi;
    const FaceEval e = m.eval_face(f, u, v);
    const Vec3 du = (m.eval_face(f, u + h, v).p - m.eval_face(f, u - h, v).p) / (2 * h);
    const Vec3 dv = (m.eval_face(f, u, v + h).p - m.eval_face(f, u, v - h).p) / (2 * h);
    EXPECT_LT((du - e.du).norm(), 1e-4 * (1 + e.du.norm()));
    EXPECT_LT((dv - e.dv).norm(), 1e-4 * (1 + e.dv.norm()));
    EXPECT_NEAR(std::abs(e.normal.dot(e.du.cross(e.dv).normalized())), 1.0, 1e-9);
  }
  for (Index c = 0; c < m.num_curves(); ++c) {
    const ParamRange r = m.curve_range(c);
    const double t = 0.5 * (r.lo + r.hi);
    const CurveEval e = m.eval_curve(c, t);
    const Vec3 d = (m.eval_curve(c, t + h).p - m.eval_curve(c, t - h).p) / (2 * h);
    EXPECT_LT((d - e.d1).norm(), 1e-4 * (1 + e.d1.norm()));
  }
}

TEST(Evaluate, NormalsPointOutOfTheSolid) {
  CadModel m = test::load_ok(sample("box_hole.step"));  // hole r = 12 about (50, 30)
  const Vec3 centre(50, 30, 20);
  for (Index f = 0; f < m.num_faces(); ++f) {
    // A point inside the face's trim: the projection of a point near the corner (0, 0, 0).
    const Projection pr = m.project_to_face(f, Vec3(1, 1, 1));
    ASSERT_TRUE(pr.ok);
    const FaceEval e = m.eval_face(f, pr.u, pr.v);
    EXPECT_NEAR(e.normal.norm(), 1.0, 1e-12);
    if (m.faces()[f].type == SurfaceType::kCylinder) {
      // The hole's wall: outward of the solid is towards the hole's axis.
      const Vec3 radial(e.p.x() - 50, e.p.y() - 30, 0);
      EXPECT_LT(e.normal.dot(radial), 0);
    } else {
      // Box faces: away from the centre. (e.p - centre) is dominated by the face's offset.
      const Vec3 d = e.p - centre;
      EXPECT_GT(e.normal.dot(d), 0) << "face " << f;
    }
  }
}

TEST(Evaluate, CylinderCurvatures) {
  CadModel m = test::load_ok(sample("cylinder.step"));  // r = 20, outer face of a solid
  const Index f = test::first_face_of_type(m, SurfaceType::kCylinder);
  ASSERT_NE(f, kNone);
  const auto k = m.face_curvatures(f, 1.0, 10.0);
  EXPECT_NEAR(std::abs(k[0]), 1.0 / 20, 1e-12);
  EXPECT_NEAR(k[1], 0.0, 1e-12);
  const FaceEval e = m.eval_face(f, 1.0, 10.0);
  EXPECT_NEAR(e.normal.dot(Vec3(std::cos(1.0), std::sin(1.0), 0)), 1.0, 1e-12);
  // A planar face has no curvature.
  const Index pl = test::first_face_of_type(m, SurfaceType::kPlane);
  const auto kp = m.face_curvatures(pl, 0.1, 0.2);
  EXPECT_NEAR(kp[0], 0.0, 1e-12);
}

}  // namespace
}  // namespace geode
