// merge_touching_loops: loop order of the merged boundary, and a face whose hole is tangent to its
// edge paved without a quad across the zero gap (as1_assembly.stp faces 107 and 190).
#include "mesher/surface/merge_touching_loops.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "mesher/surface/mesh_face.h"
#include "tests/surface/face_cases.h"

namespace geode::test {
namespace {

TEST(MergeTouchingLoops, HoleSharingANodeJoinsTheOuterLoopThere) {
  FaceBoundary b;
  b.face = 0;
  b.loop_nodes = {0, 1, 2, 3, 4, 5, /*hole*/ 10, 3, 11, 12, /*second hole*/ 20, 21, 22, 23};
  b.loop_offsets = {0, 6, 10, 14};
  for (std::size_t i = 0; i < b.loop_nodes.size(); ++i) {
    b.u.push_back(double(i));
    b.v.push_back(-double(i));
  }
  b.vertex_positions = {0, 3, 7, 10};
  const FaceBoundary r = surface::merge_touching_loops(b);
  // Outer up to node 3, the hole from the entry after its 3 round to its 3, the rest; the second
  // hole shares nothing and stays a loop of its own.
  EXPECT_EQ(r.loop_nodes, (std::vector<Index>{0, 1, 2, 3, 11, 12, 10, 3, 4, 5, 20, 21, 22, 23}));
  EXPECT_EQ(r.loop_offsets, (std::vector<Index>{0, 10, 14}));
  // Each entry keeps its own (u, v): the two entries of node 3 are old entries 3 and 7.
  EXPECT_EQ(r.u[3], 3.0);
  EXPECT_EQ(r.u[7], 7.0);
  EXPECT_EQ(r.v[4], -8.0);
  EXPECT_EQ(r.vertex_positions, (std::vector<Index>{0, 3, 7, 10}));
  // No shared node: unchanged.
  FaceBoundary c = b;
  c.loop_nodes[7] = 13;
  const FaceBoundary s = surface::merge_touching_loops(c);
  EXPECT_EQ(s.loop_nodes, c.loop_nodes);
  EXPECT_EQ(s.loop_offsets, c.loop_offsets);
}

// The square [0, 2]^2 with a hole of radius 0.5 about (1.5, 1), tangent to the side x = 2 at the
// vertex (2, 1), which both loops share: two cusps of angle 0 there.
FaceBoundary tangent_hole_face(AnalyticCad& cad, Mesh& mesh, int n_side, int n_hole) {
  cad.faces.push_back({Surf::kPlane, 1.0, 0});
  LoopBuilder lb(cad, mesh, cad.num_faces() - 1);
  const Index touch = lb.node(2, 1);
  const auto add = [&](double x, double y, bool vtx) {
    const bool at_touch = std::abs(x - 2) < 1e-12 && std::abs(y - 1) < 1e-12;
    lb.entry(at_touch ? touch : lb.node(x, y), x, y, vtx || at_touch);
  };
  const double h = 2.0 / n_side;
  for (int i = 0; i < n_side; ++i) add(i * h, 0, i == 0);
  for (int i = 0; i < n_side; ++i) add(2, i * h, i == 0);
  for (int i = 0; i < n_side; ++i) add(2 - i * h, 2, i == 0);
  for (int i = 0; i < n_side; ++i) add(0, 2 - i * h, i == 0);
  lb.end_loop();
  for (int i = 0; i < n_hole; ++i) {  // clockwise from the touch point
    const double t = -2 * M_PI * i / n_hole;
    add(1.5 + 0.5 * std::cos(t), 1 + 0.5 * std::sin(t), i == 0);
  }
  lb.end_loop();
  return lb.b;
}

TEST(MergeTouchingLoops, TangentHolePavesWithoutAQuadAcrossTheGap) {
  AnalyticCad cad;
  Mesh mesh;
  const FaceBoundary b = tangent_hole_face(cad, mesh, 8, 16);
  const Index first = mesh.nodes.size();
  FaceMeshReport rep;
  const Status s = mesh_face(cad, b, [](const Vec3&) { return 0.25; }, FaceMeshOptions{}, mesh, {},
                             &rep);
  ASSERT_TRUE(s.ok()) << s.message;
  const FaceFigures f = face_figures(cad, mesh, b.face, first);
  EXPECT_GT(f.quads, 40);
  EXPECT_EQ(f.inverted, 0);
  EXPECT_TRUE(f.closed);
  // No quad has two corners on one mesh node (a triangle or a fold across the gap has SJ 0), and
  // the touch node is in exactly one quad per cusp.
  int at_touch = 0;
  for (Index q = 0; q < mesh.num_quads(); ++q) {
    const auto& c = mesh.quads[q];
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) EXPECT_NE(c[i], c[j]) << "quad " << q;
    for (Index n : c) at_touch += n == b.loop_nodes[12];  // the side x = 2 at y = 1
  }
  EXPECT_EQ(at_touch, 2);
  // A quad at a cusp of angle 0 has at most the angle between its two boundary chords there: the
  // circle's chord leaves the tangent at half its central angle, 11.25 degrees (SJ 0.195).
  EXPECT_GT(f.min_sj, 0.1);
  EXPECT_LE(f.min_sj, std::sin(11.25 * M_PI / 180) + 1e-6);
}

}  // namespace
}  // namespace geode::test
