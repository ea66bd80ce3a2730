// Sizing of a revolved shaft whose cylinder and cone meet nearly tangentially (revolved_cad.h):
// the shared circle is no thin wall, so the size there stays at H, the seams are not graded down
// to the floor towards it, and the quads of the revolved faces keep an aspect near 1.
// sg1_revolved.stp had the size at the floor (0.05 H) along such circles: ~10 rings of quads 11.4
// around by 0.34 along (aspect up to 33) on its 2H surface, under flat Geode template hexes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "mesher/curve/size_field.h"
#include "mesher/surface/mesh_surfaces.h"
#include "tests/curve/revolved_cad.h"

namespace geode {
namespace {

using test::make_revolved_shaft;

// OCCT's projection of a point that lies on the face returns a foot ~1e-12 away (7.6e-12 for the
// samples on sg1_revolved.stp's shared circle), while the analytic one returns the point itself or
// a foot along an arbitrary round-off direction. This stand-in moves such a foot by 1e-11 along the
// face normal, the direction that passes the size field's facing tests at a near-tangent junction,
// so that the test sees what the CAD kernel gives.
struct RoundOffCad : test::AnalyticCad {
  explicit RoundOffCad(test::AnalyticCad c) : test::AnalyticCad(std::move(c)) {}
  Projection project_to_face(Index f, const Vec3& p, std::optional<UV> hint) const override {
    Projection pr = test::AnalyticCad::project_to_face(f, p, hint);
    if (pr.ok && pr.distance < 1e-9) {
      pr.p += 1e-11 * eval_face(f, pr.u, pr.v).normal;
      pr.distance = (pr.p - p).norm();
    }
    return pr;
  }
};

// r 40, cylinder 20 long, cone semi-angle atan(40 / 140) = 16 degrees cut at r 30: every CAD size
// (curvature 25 degrees x radius >= 13, thickness / 2 >= 30) is above H, so h = H everywhere.
constexpr double kR = 40, kL = 20, kH = 140, kCut = 0.25, kSize = 6.5;

TEST(RevolvedSizing, TangentJunctionCircleIsNoWall) {
  const RoundOffCad cad(make_revolved_shaft(kR, kL, kH, kCut));
  SizeOptions so;
  so.size = kSize;
  SizeField sf;
  ASSERT_TRUE(build_size_field(cad, so, sf, {}).ok());
  double worst = kSize;
  for (int k = 0; k < 360; ++k) {
    const double t = test::AnalyticCad::kTwoPi * k / 360;
    worst = std::min(worst, sf.at(cad.eval_curve(1, t).p));
  }
  EXPECT_GE(worst, 0.99 * kSize) << "the junction circle was sized as a thin wall";
  EXPECT_EQ(sf.num_sources(), 0);
}

// Physical aspect of a quad: the longer mean of two opposite sides over the shorter.
double quad_aspect(const Mesh& m, const Quad& q) {
  double e[4];
  for (int k = 0; k < 4; ++k) e[k] = (m.nodes.point(q[(k + 1) % 4]) - m.nodes.point(q[k])).norm();
  const double a = 0.5 * (e[0] + e[2]), b = 0.5 * (e[1] + e[3]);
  return std::max(a, b) / std::min(a, b);
}

TEST(RevolvedSizing, RevolvedFacesKeepQuadAspectNearOne) {
  const RoundOffCad cad(make_revolved_shaft(kR, kL, kH, kCut));
  SurfaceMeshOptions so;
  so.size.size = kSize;
  Mesh mesh;
  SurfaceMeshReport rep;
  ASSERT_TRUE(mesh_surfaces(cad, so, mesh, rep, {}).ok());
  // Seams: no interval far below H (the floor is 0.05 H).
  for (Index seam : {3, 4}) {
    const double len = cad.curve_range(seam).hi - cad.curve_range(seam).lo;
    const Index n = rep.intervals.count[seam];
    EXPECT_LE(n, std::lround(len / kSize) + 2) << "seam " << seam;
  }
  // The mapped cone's circumference follows both circles (r 40 and 30), so up to 40 / 30 of
  // stretch on top of the axial size; 2.5 leaves room for that and for smoothing.
  double worst = 0.0;
  Index counted = 0;
  for (Index i = 0; i < mesh.num_quads(); ++i) {
    if (mesh.quad_face[i] != 2 && mesh.quad_face[i] != 3) continue;
    worst = std::max(worst, quad_aspect(mesh, mesh.quads[i]));
    ++counted;
  }
  EXPECT_GT(counted, 100);
  EXPECT_LE(worst, 2.5) << "sliver quads on the revolved faces";
}

}  // namespace
}  // namespace geode
