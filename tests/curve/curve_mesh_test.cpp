#include "mesher/curve/curve_mesh.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/curve/analytic_cad.h"

namespace geode {
namespace {

using test::make_box;
using test::make_cylinder;

TEST(CurveMesh, UniformSizeOnALineGivesEqualSpacing) {
  const auto cad = make_box(3.0, 1.0, 1.0);
  Nodes nodes;
  CurveMesh cm;
  std::vector<Index> count(cad.num_curves(), 7);
  ASSERT_TRUE(mesh_curves(cad, [](const Vec3&) { return 0.1; }, count, {}, nodes, cm, {}).ok());
  // Curve 0 runs from vertex 0 (0,0,0) to vertex 1 (3,0,0).
  ASSERT_EQ(cm.end(0) - cm.begin(0), 8);
  for (Index k = cm.begin(0); k + 1 < cm.end(0); ++k) {
    const double d = (nodes.point(cm.nodes[k + 1]) - nodes.point(cm.nodes[k])).norm();
    EXPECT_NEAR(d, 3.0 / 7.0, 1e-12);
  }
}

TEST(CurveMesh, GradedSizeGivesGeometricSpacing) {
  // h(x) = h0 + a x: the integral of dx / h is log(h(x) / h0) / a, so equidistributing it over n
  // intervals puts node k where h(x_k) = h0 (h(L) / h0)^(k / n): geometric spacing.
  const double L = 10.0, h0 = 0.1, a = 0.3;
  const Index n = 12;
  const auto cad = make_box(L, 1.0, 1.0);
  Nodes nodes;
  CurveMesh cm;
  std::vector<Index> count(cad.num_curves(), 3);
  count[0] = n;
  const SizeFn size = [&](const Vec3& p) { return h0 + a * p.x(); };
  ASSERT_TRUE(mesh_curves(cad, size, count, {}, nodes, cm, {}).ok());
  ASSERT_EQ(cm.end(0) - cm.begin(0), n + 1);
  const double ratio = std::pow((h0 + a * L) / h0, 1.0 / n);
  std::vector<double> x;
  for (Index k = cm.begin(0); k < cm.end(0); ++k) x.push_back(nodes.point(cm.nodes[k]).x());
  for (Index k = 0; k <= n; ++k) {
    const double expect = h0 / a * (std::pow(ratio, static_cast<double>(k)) - 1.0);
    EXPECT_NEAR(x[k], expect, 1e-9 * L) << "node " << k;
  }
  for (Index k = 1; k + 1 <= n; ++k)
    EXPECT_NEAR((x[k + 1] - x[k]) / (x[k] - x[k - 1]), ratio, 1e-7);
}

// Every node owned by a curve lies on it at its t; every vertex node is at its vertex.
void expect_owner_invariant(const CadQuery& cad, const Nodes& nodes) {
  for (Index i = 0; i < nodes.size(); ++i) {
    const Owner o = nodes.owner(i);
    if (o.dim == OwnerDim::kCurve) {
      EXPECT_LE((cad.eval_curve(o.id, o.u).p - nodes.point(i)).norm(), 1e-12) << "node " << i;
    } else {
      ASSERT_EQ(o.dim, OwnerDim::kVertex) << "node " << i;
      EXPECT_LE((cad.vertex_point(o.id) - nodes.point(i)).norm(), 1e-12) << "node " << i;
    }
  }
}

TEST(CurveMesh, NodesOnTheirCurvesAndVertexNodesShared) {
  const auto box = make_box(2.0, 1.0, 0.5);
  Nodes nodes;
  CurveMesh cm;
  std::vector<Index> count(box.num_curves());
  Index interior = 0;
  for (Index c = 0; c < box.num_curves(); ++c) interior += (count[c] = 1 + c % 4) - 1;
  const SizeFn size = [](const Vec3& p) { return 0.05 + 0.2 * p.norm(); };
  ASSERT_TRUE(mesh_curves(box, size, count, {}, nodes, cm, {}).ok());
  expect_owner_invariant(box, nodes);
  EXPECT_EQ(nodes.size(), 8 + interior);
  // Every curve starts and ends at its vertices' single nodes.
  for (Index c = 0; c < box.num_curves(); ++c) {
    const auto v = box.vertices_of_curve(c);
    EXPECT_EQ(cm.nodes[cm.begin(c)], cm.vertex_node[v[0]]);
    EXPECT_EQ(cm.nodes[cm.end(c) - 1], cm.vertex_node[v[1]]);
    EXPECT_EQ(cm.end(c) - cm.begin(c), count[c] + 1);
    for (Index k = cm.begin(c); k + 1 < cm.end(c); ++k) EXPECT_LT(cm.t[k], cm.t[k + 1]);
  }
  // Each vertex node is the end of exactly three curves of the box.
  std::vector<int> ends(nodes.size(), 0);
  for (Index c = 0; c < box.num_curves(); ++c) {
    ends[cm.nodes[cm.begin(c)]]++;
    ends[cm.nodes[cm.end(c) - 1]]++;
  }
  for (Index v = 0; v < 8; ++v) EXPECT_EQ(ends[cm.vertex_node[v]], 3);
}

TEST(CurveMesh, ClosedCurvesStartAtTheSeamVertex) {
  const auto cyl = make_cylinder(1.0, 2.0);
  Nodes nodes;
  CurveMesh cm;
  const std::vector<Index> count{12, 10, 4};
  ASSERT_TRUE(mesh_curves(cyl, [](const Vec3&) { return 0.3; }, count, {}, nodes, cm, {}).ok());
  expect_owner_invariant(cyl, nodes);
  EXPECT_EQ(nodes.size(), 2 + 11 + 9 + 3);  // no extra node where the circles meet the seam
  EXPECT_EQ(cm.nodes[cm.begin(0)], cm.vertex_node[0]);
  EXPECT_EQ(cm.nodes[cm.end(0) - 1], cm.vertex_node[0]);  // closed: first node repeated
  EXPECT_EQ(cm.nodes[cm.begin(1)], cm.vertex_node[1]);
  EXPECT_DOUBLE_EQ(cm.t[cm.end(0) - 1], 2.0 * M_PI);
  // Uniform size on a circle: equal angles.
  for (Index k = cm.begin(0); k < cm.end(0); ++k)
    EXPECT_NEAR(cm.t[k], 2.0 * M_PI * (k - cm.begin(0)) / 12.0, 1e-10);
}

// A torus's two seam circles meet at its only vertex: the vertex box has a zero diagonal, which
// once made the matching tolerance 0 and gave each circle its own start node (8 open edges on
// torus.brep).
TEST(CurveMesh, TwoClosedCurvesThroughTheOnlyVertexShareIt) {
  test::AnalyticCad cad;
  const double R = 3.0, r = 1.0;
  const Index v = cad.add_vertex(Vec3(R + r, 1e-13, 0));  // off by rounding, as in the file
  cad.add_circle(Vec3(0, 0, 0), Vec3::UnitX(), Vec3::UnitY(), R + r);
  cad.add_circle(Vec3(R, 0, 0), Vec3::UnitX(), Vec3::UnitZ(), r);
  Nodes nodes;
  CurveMesh cm;
  ASSERT_TRUE(mesh_curves(cad, [](const Vec3&) { return 0.5; }, {16, 8}, {}, nodes, cm, {}).ok());
  EXPECT_EQ(nodes.size(), 1 + 15 + 7);
  EXPECT_EQ(cm.nodes[cm.begin(0)], cm.vertex_node[v]);
  EXPECT_EQ(cm.nodes[cm.begin(1)], cm.vertex_node[v]);
  EXPECT_EQ(cm.nodes[cm.end(1) - 1], cm.vertex_node[v]);
}

TEST(CurveMesh, RejectsWrongCounts) {
  const auto box = make_box(1, 1, 1);
  Nodes nodes;
  CurveMesh cm;
  EXPECT_EQ(mesh_curves(box, [](const Vec3&) { return 1.0; }, {1, 2}, {}, nodes, cm, {}).code,
            StatusCode::kBadInput);
  std::vector<Index> zero(box.num_curves(), 1);
  zero[3] = 0;  // a line of length 1 cannot be degenerate
  EXPECT_EQ(mesh_curves(box, [](const Vec3&) { return 1.0; }, zero, {}, nodes, cm, {}).code,
            StatusCode::kBadInput);
}

}  // namespace
}  // namespace geode
