// CadModel::face_loops, curve_uv_on_face, vertex_parameter_on_curve, curves_of_vertex on the
// sample models: loops chain end to start, the face lies on the left (positive signed uv area on
// outer loops about the outward normal), seams appear twice a period apart, pcurves evaluate to
// the 3D curve point.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "geometry/cad_model.h"
#include "test_util.h"

namespace geode {
namespace {

using test::load_ok;
using test::sample;

// Start and end vertex of a use in walking order.
std::array<Index, 2> use_ends(const CadModel& m, const FaceLoop::Use& u) {
  std::array<Index, 2> v = m.vertices_of_curve(u.curve);
  if (v[0] == kNone) v = m.curves()[u.curve].vertices;
  return u.reversed ? std::array<Index, 2>{v[1], v[0]} : v;
}

// Signed area in (u,v) of the loop sampled along its pcurves, times the sign that maps the
// (u,v) orientation to the outward normal (du x dv against eval_face's normal).
double oriented_area(const CadModel& m, Index f, const FaceLoop& loop) {
  std::vector<std::array<double, 2>> pts;
  for (const FaceLoop::Use& u : loop.uses) {
    const ParamRange r = m.curve_range(u.curve);
    for (int k = 0; k < 16; ++k) {
      double s = k / 16.0;
      if (u.reversed) s = 1.0 - s;
      pts.push_back(m.curve_uv_on_face(u.curve, r.lo + s * (r.hi - r.lo), f, u.seam_side));
    }
  }
  double a = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto& p = pts[i];
    const auto& q = pts[(i + 1) % pts.size()];
    a += p[0] * q[1] - q[0] * p[1];
  }
  const auto rg = m.face_range(f);
  const FaceEval e = m.eval_face(f, 0.5 * (rg[0].lo + rg[0].hi), 0.5 * (rg[1].lo + rg[1].hi));
  return 0.5 * a * (e.du.cross(e.dv).dot(e.normal) >= 0 ? 1.0 : -1.0);
}

void check_model(const CadModel& m) {
  const double diag = m.bbox().diagonal();
  for (Index f = 0; f < m.num_faces(); ++f) {
    const std::vector<FaceLoop> loops = m.face_loops(f);
    ASSERT_FALSE(loops.empty()) << "face " << f;
    EXPECT_TRUE(loops[0].outer);
    for (const FaceLoop& loop : loops) {
      const std::size_t n = loop.uses.size();
      for (std::size_t i = 0; i < n; ++i) {
        const auto a = use_ends(m, loop.uses[i]), b = use_ends(m, loop.uses[(i + 1) % n]);
        if (a[1] != kNone && b[0] != kNone) {
          EXPECT_EQ(a[1], b[0]) << "face " << f << " use " << i << " does not chain";
        }
        // The pcurve evaluates to the 3D curve point.
        const FaceLoop::Use& u = loop.uses[i];
        if (m.curves()[u.curve].degenerate) continue;
        const ParamRange r = m.curve_range(u.curve);
        for (double s : {0.0, 0.3, 0.77, 1.0}) {
          const double t = r.lo + s * (r.hi - r.lo);
          const auto uv = m.curve_uv_on_face(u.curve, t, f, u.seam_side);
          const Vec3 p = m.eval_face(f, uv[0], uv[1]).p;
          EXPECT_LT((p - m.eval_curve(u.curve, t).p).norm(), 1e-9 * std::max(diag, 1.0))
              << "face " << f << " curve " << u.curve;
        }
      }
      // Face on the left: outer loops counter-clockwise, holes clockwise about the normal.
      const double area = oriented_area(m, f, loop);
      if (loop.outer) EXPECT_GT(area, 0) << "face " << f;
      else EXPECT_LT(area, 0) << "face " << f;
    }
  }
  // Vertex queries agree with the curve ends.
  for (Index c = 0; c < m.num_curves(); ++c) {
    const auto v = m.curves()[c].vertices;
    for (Index vx : v) {
      if (vx == kNone) continue;
      const auto cs = m.curves_of_vertex(vx);
      EXPECT_NE(std::find(cs.begin(), cs.end(), c), cs.end());
      const double t = m.vertex_parameter_on_curve(vx, c);
      EXPECT_LT((m.eval_curve(c, t).p - m.vertex_point(vx)).norm(), 1e-6 * diag);
    }
  }
}

TEST(FaceLoops, CylinderSeamTwiceAPeriodApart) {
  CadModel m = load_ok(sample("cylinder.step"));
  check_model(m);
  Index lateral = kNone;
  for (Index f = 0; f < m.num_faces(); ++f)
    if (m.faces()[f].type == SurfaceType::kCylinder) lateral = f;
  ASSERT_NE(lateral, kNone);
  const auto loops = m.face_loops(lateral);
  ASSERT_EQ(loops.size(), 1u);
  Index seam = kNone;
  int sides = 0;
  for (const auto& u : loops[0].uses)
    for (const auto& w : loops[0].uses)
      if (&u != &w && u.curve == w.curve) {
        seam = u.curve;
        sides |= 1 << u.seam_side;
        EXPECT_NE(u.reversed, w.reversed);
      }
  ASSERT_NE(seam, kNone) << "no seam used twice";
  EXPECT_EQ(sides, 3);
  const ParamRange r = m.curve_range(seam);
  const double t = 0.5 * (r.lo + r.hi);
  const auto a = m.curve_uv_on_face(seam, t, lateral, 0), b = m.curve_uv_on_face(seam, t, lateral, 1);
  EXPECT_NEAR(std::abs(a[0] - b[0]), 2 * M_PI, 1e-9);
  EXPECT_NEAR(a[1], b[1], 1e-9);
}

TEST(FaceLoops, BoxHoleHasTwoLoopsOnHoledFaces) {
  CadModel m = load_ok(sample("box_hole.step"));
  check_model(m);
  int holed = 0;
  for (Index f = 0; f < m.num_faces(); ++f) {
    const auto loops = m.face_loops(f);
    if (loops.size() == 2) {
      ++holed;
      EXPECT_TRUE(loops[0].outer);
      EXPECT_FALSE(loops[1].outer);
    }
  }
  EXPECT_EQ(holed, 2);
}

TEST(FaceLoops, ConeAndCubeCircles) {
  for (const char* name : {"cone.step", "cube_circles.step", "l_bracket.step"}) {
    SCOPED_TRACE(name);
    check_model(load_ok(sample(name)));
  }
}

}  // namespace
}  // namespace geode

namespace geode {
namespace {

// Consecutive uses meet in (u, v) too (the pcurves chain), also on a doubly periodic torus.
void check_uv_chain(const CadModel& m) {
  for (Index f = 0; f < m.num_faces(); ++f)
    for (const FaceLoop& loop : m.face_loops(f)) {
      const std::size_t n = loop.uses.size();
      for (std::size_t i = 0; i < n; ++i) {
        const FaceLoop::Use& a = loop.uses[i];
        const FaceLoop::Use& b = loop.uses[(i + 1) % n];
        const ParamRange ra = m.curve_range(a.curve), rb = m.curve_range(b.curve);
        const auto pa = m.curve_uv_on_face(a.curve, a.reversed ? ra.lo : ra.hi, f, a.seam_side);
        const auto pb = m.curve_uv_on_face(b.curve, b.reversed ? rb.hi : rb.lo, f, b.seam_side);
        EXPECT_NEAR(pa[0], pb[0], 1e-7) << "face " << f << " use " << i;
        EXPECT_NEAR(pa[1], pb[1], 1e-7) << "face " << f << " use " << i;
      }
    }
}

TEST(FaceLoops, PcurvesChainInUv) {
  for (const char* name : {"cylinder.step", "box_hole.step", "cone.step"})
    check_uv_chain(test::load_ok(test::sample(name)));
  const std::string torus = test::shared("torus.brep");
  GEODE_REQUIRE_FILE(torus);
  check_uv_chain(test::load_ok(torus));
}

}  // namespace
}  // namespace geode
