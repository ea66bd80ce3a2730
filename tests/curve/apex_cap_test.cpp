// The quad fan at a cone apex (mesher/surface/apex_cap.h) in the whole surface pipeline, on the
// analytic cone of tests/curve/analytic_cad.h: the apex node gets 4 quads, none folded, and the
// mesh stays valid. It lives in tests/curve because tests/surface has its own test::AnalyticCad
// (analytic_faces.h), and the two classes of one name in one executable break the ODR.
#include "mesher/surface/apex_cap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "mesher/core/quality.h"
#include "mesher/surface/mesh_surfaces.h"
#include "tests/curve/analytic_cad.h"

namespace geode {
namespace {

struct ApexFigures {
  Index apex_quads = 0;
  double min_sj = 1.0;        // over all quads
  double apex_min_sj = 1.0;   // over the apex quads
  std::size_t inverted = 0;
};

ApexFigures run_cone(double r, double h, double size, bool fan) {
  const auto cad = test::make_cone(r, h);
  SurfaceMeshOptions so;
  so.size.size = size;
  so.apex_fan = fan;
  Mesh mesh;
  SurfaceMeshReport rep;
  EXPECT_TRUE(mesh_surfaces(cad, so, mesh, rep, {}).ok());
  const QuadQuality qq = quad_quality(mesh);
  ApexFigures f;
  f.inverted = qq.inverted;
  f.min_sj = qq.sj.min;
  const Vec3 apex(0, 0, h);
  for (Index i = 0; i < mesh.num_quads(); ++i) {
    for (Index n : mesh.quads[i]) {
      if ((mesh.nodes.point(n) - apex).norm() > 1e-9 * h) continue;
      ++f.apex_quads;
      f.apex_min_sj = std::min(f.apex_min_sj, qq.scaled_jacobian[i]);
    }
  }
  return f;
}

// cone.brep's proportions (r 100, h 300: semi-angle 18.4 degrees, total angle 114 degrees at the
// apex) at its 2H surface size and at half of it.
TEST(ApexCap, ConeApexGetsFourUnfoldedQuads) {
  for (double size : {10.8, 5.4}) {
    const ApexFigures f = run_cone(100, 300, size, true);
    EXPECT_EQ(f.apex_quads, 4) << "size " << size;
    EXPECT_EQ(f.inverted, 0u) << "size " << size;
    // The kites span 114 / 4 = 28.5 degrees at the apex: corner scaled Jacobian sin(28.5) = 0.48.
    EXPECT_GE(f.apex_min_sj, 0.3) << "size " << size;
    EXPECT_GT(f.min_sj, 0.2) << "size " << size;
  }
}

TEST(ApexCap, WideConeToo) {
  // Semi-angle 45 degrees: total angle 255 degrees at the apex.
  const ApexFigures f = run_cone(50, 50, 6.0, true);
  EXPECT_EQ(f.apex_quads, 4);
  EXPECT_EQ(f.inverted, 0u);
  EXPECT_GT(f.min_sj, 0.2);
}

// Off by default (geode surface). Paving then closed this apex with two quads folded onto each
// other (measured when the fan was written; not asserted, paving may change).
TEST(ApexCap, OffByDefault) {
  EXPECT_FALSE(SurfaceMeshOptions{}.apex_fan);
  const ApexFigures f = run_cone(100, 300, 10.8, false);
  std::printf("[figures] paved apex: %d quads\n", static_cast<int>(f.apex_quads));
  EXPECT_EQ(f.inverted, 0u);
}

TEST(ApexCap, NoApexNoCap) {
  const auto cad = test::make_cylinder(10, 20);
  Mesh mesh;
  SurfaceMeshOptions so;
  so.size.size = 3.0;
  SurfaceMeshReport rep;
  ASSERT_TRUE(mesh_surfaces(cad, so, mesh, rep, {}).ok());
  // Nothing to find on a face without a degenerate edge: apex_cap leaves the mesh alone.
  FaceBoundary b;
  b.face = 2;
  b.loop_offsets = {0, 4};
  b.loop_nodes = {0, 1, 2, 3};
  b.u = b.v = {0, 0, 0, 0};
  surface::ApexCap cap;
  const Index before = mesh.nodes.size();
  EXPECT_FALSE(surface::apex_cap(cad, b, mesh, {}, cap));
  EXPECT_EQ(mesh.nodes.size(), before);
}

}  // namespace
}  // namespace geode
