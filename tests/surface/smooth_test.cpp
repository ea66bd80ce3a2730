// Smoothing and untangling keep nodes on the surface at their (u,v) and repair inverted quads.
#include "mesher/surface/smooth.h"

#include <gtest/gtest.h>

#include "tests/surface/analytic_faces.h"

namespace geode::test {
namespace {

using surface::LocalMesh;

// A 3 x 3 grid of quads on `face` with the centre 4 nodes free, placed by (u, v).
LocalMesh grid(const AnalyticCad& cad, Index face, double u0, double v0, double du, double dv) {
  LocalMesh lm;
  lm.face = face;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      const double u = u0 + du * i, v = v0 + dv * j;
      const bool fixed = i == 0 || j == 0 || i == 3 || j == 3;
      lm.add(cad.eval_face(face, u, v).p, surface::face_normal(cad, face, u, v), u, v,
             fixed ? 1000 + 4 * j + i : kNone);
    }
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) lm.quads.push_back({4 * j + i, 4 * j + i + 1, 4 * j + i + 5, 4 * j + i + 4});
  return lm;
}

TEST(Smooth, UntanglesAnInvertedNodeOnAPlane) {
  AnalyticCad cad;
  cad.faces.push_back({Surf::kPlane, 1.0, 0});
  LocalMesh lm = grid(cad, 0, 0, 0, 1, 1);
  // Drag free node 5 (grid (1,1)) beyond node 10 (grid (2,2)): quads around it invert.
  surface::place_node(cad, lm, 5, {2.6, 2.4, 0});
  double worst = 1;
  for (const auto& q : lm.quads) worst = std::min(worst, surface::local_quad_sj(lm, q));
  ASSERT_LT(worst, 0);
  const auto r = surface::smooth_local_mesh(cad, lm);
  EXPECT_EQ(r.inverted, 0u);
  EXPECT_GT(r.min_sj, 0.9);  // back to (nearly) the regular grid
}

TEST(Smooth, NodesStayOnTheSphereAtTheirParameters) {
  AnalyticCad cad;
  cad.faces.push_back({Surf::kSphere, 2.0, 0});
  LocalMesh lm = grid(cad, 0, 0.3, -0.4, 0.25, 0.25);
  // Perturb the free nodes in (u, v).
  for (Index i : {5, 6, 9, 10}) {
    lm.uv[i][0] += 0.08 * (i % 2 ? 1 : -1);
    lm.uv[i][1] += 0.05;
    lm.p[i] = cad.eval_face(0, lm.uv[i][0], lm.uv[i][1]).p;
  }
  const auto r = surface::smooth_local_mesh(cad, lm);
  EXPECT_EQ(r.inverted, 0u);
  EXPECT_GT(r.min_sj, 0.9);
  for (Index i = 0; i < lm.size(); ++i) {
    EXPECT_LE((cad.eval_face(0, lm.uv[i][0], lm.uv[i][1]).p - lm.p[i]).norm(), 1e-12);
    EXPECT_NEAR(lm.p[i].norm(), 2.0, 1e-12);
  }
}

}  // namespace
}  // namespace geode::test
