// Smoothing and untangling keep nodes on the surface at their (u,v) and repair inverted quads.
#include "mesher/surface/smooth.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "mesher/surface/hexagon_split.h"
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

// The plane z = 0 (u = x, v = y) with a circular hole: the CadQuery contract of a trimmed face.
// project_to_face gives the nearest point of the trimmed face (the hole's rim for a point above the
// hole), project_to_face_local is not ok when the foot lies in the hole (as CadModel's is not).
class HoledPlane : public AnalyticCad {
 public:
  Vec3 centre{1, 1, 0};
  double radius = 0.25;
  HoledPlane() { faces.push_back({Surf::kPlane, 1.0, 0}); }
  bool in_hole(const Vec3& p) const { return (Vec3(p.x(), p.y(), 0) - centre).norm() < radius; }
  Projection project_to_face(Index f, const Vec3& p,
                             std::optional<std::array<double, 2>> hint) const override {
    Projection pr = AnalyticCad::project_to_face(f, p, hint);
    if (!in_hole(pr.p)) return pr;
    const Vec3 d = pr.p - centre;
    const Vec3 rim = centre + radius * (d.norm() > 0 ? d.normalized() : Vec3(1, 0, 0));
    return AnalyticCad::project_to_face(f, rim, hint);
  }
  Projection project_to_face_local(Index f, const Vec3& p,
                                   const std::array<double, 2>& uv) const override {
    const Projection pr = AnalyticCad::project_to_face(f, p, uv);
    return in_hole(pr.p) ? Projection{} : pr;
  }
};

TEST(Smooth, PlaceNodeRejectsAPointInTheFacesHole) {
  HoledPlane cad;
  LocalMesh lm = grid(cad, 0, 0, 0, 1, 1);
  const Vec3 p5 = lm.p[5];
  EXPECT_TRUE(surface::inside_trim(cad, 0, {1.6, 1.5, 0}, {1.6, 1.5}));
  EXPECT_FALSE(surface::inside_trim(cad, 0, {1.1, 1.0, 0}, {1.1, 1.0}));
  EXPECT_FALSE(surface::place_node(cad, lm, 5, {1.1, 0.9, 0.2}));  // foot in the hole
  EXPECT_EQ(lm.p[5], p5);
  EXPECT_TRUE(surface::place_node(cad, lm, 5, {1.4, 1.3, 0.2}));
  EXPECT_NEAR((lm.p[5] - Vec3(1.4, 1.3, 0)).norm(), 0, 1e-15);
  // A paving node aimed into the hole stays at its hint (outside), not in the hole.
  const Index k = surface::add_free_node(cad, lm, {0.95, 1.05, 0}, lm.uv[6]);
  EXPECT_FALSE(cad.in_hole(lm.p[k]));
}

// Node 5's smoothing target, the regular grid point (1,1), is the hole's centre: the
// unconstrained Laplacian puts it there (checked with check_trim off), the trimmed one must not.
TEST(Smooth, SmoothingKeepsNodesOutOfTheFacesHole) {
  HoledPlane cad;
  for (bool check : {false, true}) {
    LocalMesh lm = grid(cad, 0, 0, 0, 1, 1);
    lm.check_trim = check;
    ASSERT_TRUE(surface::place_node(cad, lm, 5, {1.45, 1.45, 0}));
    for (const auto& q : lm.quads) ASSERT_GT(surface::local_quad_sj(lm, q), 0.1);  // not a tangle
    const auto r = surface::smooth_local_mesh(cad, lm);
    EXPECT_EQ(r.inverted, 0u);
    bool any_in_hole = false;
    for (Index i = 0; i < lm.size(); ++i) any_in_hole = any_in_hole || cad.in_hole(lm.p[i]);
    EXPECT_EQ(any_in_hole, !check) << "check_trim " << check;
    if (check) EXPECT_GE((lm.p[5] - cad.centre).norm(), cad.radius);
  }
}

// The 2 x 1 rectangle's hexagon (h0 the middle of the bottom side) split into four quads on two
// free nodes p, q (hexagon_split.h) that start 0.02 apart. The plain scaled Jacobian (the sine at
// each corner, blind to edge lengths) is no better with them apart, so maximising it left the
// needle edge p-q (as on pocket_block.stp's 2H faces); the guarded score (local_mesh.h) the
// smoothing maximises moves them apart, to every edge at 0.1 of its quad's longest or more.
TEST(Smooth, SmoothingDoesNotRunANodeIntoItsNeighbour) {
  AnalyticCad cad;
  cad.faces.push_back({Surf::kPlane, 1.0, 0});
  LocalMesh lm;
  lm.face = 0;
  const double xy[6][2] = {{1, 0}, {2, 0}, {2, 1}, {1, 1}, {0, 1}, {0, 0}};
  std::array<Index, 6> h;
  for (int k = 0; k < 6; ++k) h[k] = lm.add({xy[k][0], xy[k][1], 0}, {0, 0, 1}, xy[k][0], xy[k][1], 1000 + k);
  // p and q start 0.02 apart (paving put them so); the plain objective left them 0.018 of the
  // longest edge of their quad apart.
  const Index p = lm.add({0.99, 0.5, 0}, {0, 0, 1}, 0.99, 0.5, kNone);
  const Index q = lm.add({1.01, 0.5, 0}, {0, 0, 1}, 1.01, 0.5, kNone);
  for (const auto& quad : surface::four_quad_split(h, p, q)) lm.quads.push_back(quad);
  const auto r = surface::smooth_local_mesh(cad, lm);
  EXPECT_EQ(r.inverted, 0u);
  for (const auto& quad : lm.quads) {
    double lo = 1e300, hi = 0;
    for (int k = 0; k < 4; ++k) {
      const double l = (lm.p[quad[(k + 1) % 4]] - lm.p[quad[k]]).norm();
      lo = std::min(lo, l);
      hi = std::max(hi, l);
    }
    EXPECT_GE(lo, 0.1 * hi) << "p (" << lm.p[p].transpose() << ") q (" << lm.p[q].transpose() << ")";
  }
}

}  // namespace
}  // namespace geode::test
