#include "mesher/curve/face_boundaries.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/curve/analytic_cad.h"

namespace geode {
namespace {

using test::make_box;
using test::make_cone;
using test::make_cylinder;

// (u, v) of every entry evaluates to the node's position on the face.
void expect_uv_on_nodes(const CadQuery& cad, const Nodes& nodes, const FaceBoundary& fb, double tol) {
  ASSERT_EQ(fb.u.size(), fb.loop_nodes.size());
  ASSERT_EQ(fb.v.size(), fb.loop_nodes.size());
  for (std::size_t k = 0; k < fb.loop_nodes.size(); ++k) {
    const Vec3 p = cad.eval_face(fb.face, fb.u[k], fb.v[k]).p;
    EXPECT_LE((p - nodes.point(fb.loop_nodes[k])).norm(), tol) << "face " << fb.face << " entry " << k;
  }
}

struct Meshed {
  Nodes nodes;
  CurveMesh cm;
  std::vector<FaceBoundary> fb;
};

Meshed mesh(const CadQuery& cad, const std::vector<Index>& count) {
  Meshed m;
  EXPECT_TRUE(mesh_curves(cad, [](const Vec3& p) { return 0.1 + 0.05 * p.x() * p.x(); }, count,
                          {}, m.nodes, m.cm, {}).ok());
  EXPECT_TRUE(face_boundaries(cad, m.cm, m.nodes, m.fb).ok());
  return m;
}

TEST(FaceBoundaries, BoxFacesHaveFourCornersAndConsistentCounts) {
  const auto box = make_box(2.0, 1.0, 0.7);
  std::vector<Index> count(box.num_curves());
  for (Index c = 0; c < box.num_curves(); ++c) count[c] = 2 + c % 3;
  const Meshed m = mesh(box, count);
  ASSERT_EQ(m.fb.size(), 6u);
  for (const FaceBoundary& fb : m.fb) {
    ASSERT_EQ(fb.num_loops(), 1);
    EXPECT_EQ(fb.vertex_positions.size(), 4u);
    Index sum = 0;
    for (Index c : box.curves_of_face(fb.face)) sum += count[c];
    EXPECT_EQ(static_cast<Index>(fb.loop_nodes.size()), sum);
    // No node twice on a face without seams; corners are the vertex nodes.
    std::vector<Index> sorted = fb.loop_nodes;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(std::unique(sorted.begin(), sorted.end()), sorted.end());
    for (Index k : fb.vertex_positions) EXPECT_EQ(m.nodes.owner_dim[fb.loop_nodes[k]], OwnerDim::kVertex);
    expect_uv_on_nodes(box, m.nodes, fb, 1e-12);
    // The loop is counter-clockwise in (u, v): positive signed area.
    double area = 0.0;
    const std::size_t n = fb.u.size();
    for (std::size_t k = 0; k < n; ++k)
      area += fb.u[k] * fb.v[(k + 1) % n] - fb.u[(k + 1) % n] * fb.v[k];
    EXPECT_GT(area, 0.0) << "face " << fb.face;
  }
}

TEST(FaceBoundaries, CylinderSeamAppearsTwiceTwoPiApart) {
  const auto cyl = make_cylinder(1.0, 2.0);
  const std::vector<Index> count{16, 16, 5};
  const Meshed m = mesh(cyl, count);
  const FaceBoundary& lat = m.fb[2];
  EXPECT_EQ(static_cast<Index>(lat.loop_nodes.size()), 16 + 16 + 2 * 5);
  expect_uv_on_nodes(cyl, m.nodes, lat, 1e-12);
  // Every seam node (owned by curve 2 or the two vertices) appears twice, u 2 pi apart.
  int seam_pairs = 0;
  for (std::size_t a = 0; a < lat.loop_nodes.size(); ++a)
    for (std::size_t b = a + 1; b < lat.loop_nodes.size(); ++b)
      if (lat.loop_nodes[a] == lat.loop_nodes[b]) {
        ++seam_pairs;
        EXPECT_NEAR(std::abs(lat.u[a] - lat.u[b]), 2.0 * M_PI, 1e-12);
        EXPECT_NEAR(lat.v[a], lat.v[b], 1e-12);
      }
  EXPECT_EQ(seam_pairs, 5 + 1);  // 4 interior seam nodes + 2 vertices
  // The disks: one loop of the circle's nodes, its vertex once.
  for (int f = 0; f < 2; ++f) {
    EXPECT_EQ(m.fb[f].loop_nodes.size(), 16u);
    EXPECT_EQ(m.fb[f].vertex_positions.size(), 1u);
    expect_uv_on_nodes(cyl, m.nodes, m.fb[f], 1e-12);
  }
  // Top and bottom disks' loops are counter-clockwise in their own (u, v).
  for (int f = 0; f < 2; ++f) {
    double area = 0.0;
    const auto& fb = m.fb[f];
    for (std::size_t k = 0; k < fb.u.size(); ++k)
      area += fb.u[k] * fb.v[(k + 1) % fb.u.size()] - fb.u[(k + 1) % fb.u.size()] * fb.v[k];
    EXPECT_GT(area, 0.0);
  }
}

TEST(FaceBoundaries, ConeApexIsADegenerateSideInParameterSpace) {
  const auto cone = make_cone(1.0, 1.5);
  const std::vector<Index> count{12, 4, 0};
  const Meshed m = mesh(cone, count);
  const FaceBoundary& lat = m.fb[1];
  // Circle 12 + seam 4 + apex (its node once) + seam back 4.
  ASSERT_EQ(lat.loop_nodes.size(), 12u + 4u + 1u + 4u);
  expect_uv_on_nodes(cone, m.nodes, lat, 1e-12);
  const Index apex = m.cm.vertex_node[1];
  // The apex entry pair: same node, consecutive, at u = 2 pi and u = 0, v = 1.
  const std::size_t k = 16;
  EXPECT_EQ(lat.loop_nodes[k], apex);
  EXPECT_EQ(lat.loop_nodes[k + 1], apex);
  EXPECT_NEAR(lat.u[k], 2.0 * M_PI, 1e-12);
  EXPECT_NEAR(lat.u[k + 1], 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(lat.v[k], 1.0);
  // Nodes along the loop: no node appears more than twice.
  for (Index n : lat.loop_nodes) EXPECT_LE(std::count(lat.loop_nodes.begin(), lat.loop_nodes.end(), n), 2);
}

TEST(FaceBoundaries, NoLoopsIsAFailure) {
  auto box = make_box(1, 1, 1);
  box.faces[3].loops.clear();
  Nodes nodes;
  CurveMesh cm;
  ASSERT_TRUE(mesh_curves(box, [](const Vec3&) { return 0.5; }, std::vector<Index>(12, 2), {},
                          nodes, cm, {}).ok());
  std::vector<FaceBoundary> fb;
  const Status st = face_boundaries(box, cm, nodes, fb);
  EXPECT_EQ(st.code, StatusCode::kFailed);
  EXPECT_NE(st.message.find("face 3"), std::string::npos);
  EXPECT_EQ(fb[0].loop_nodes.size(), 8u);
}

}  // namespace
}  // namespace geode

#include "mesher/curve/interval_problem.h"
#include "mesher/curve/size_field.h"

namespace geode {
namespace {

// The whole stage as the lead calls it: size field, interval program, curve mesh, boundaries.
// Every face boundary is even once the degenerate (repeated pole) entries are dropped.
TEST(FaceBoundaries, PipelineGivesEvenBoundariesOnEveryFace) {
  for (const auto& cad : {test::make_box(1.0, 0.7, 0.3), test::make_cylinder(0.5, 1.3),
                          test::make_cone(0.6, 0.9)}) {
    SizeOptions so;
    so.size = 0.17;
    SizeField sf;
    ASSERT_TRUE(build_size_field(cad, so, sf, {}).ok());
    IntervalProblem pb;
    ASSERT_TRUE(build_interval_problem(cad, sf.fn(), {}, pb, {}).ok());
    IntervalResult r;
    ASSERT_TRUE(assign_intervals(pb, {}, r, {}).ok());
    Nodes nodes;
    CurveMesh cm;
    ASSERT_TRUE(mesh_curves(cad, sf.fn(), r.count, {}, nodes, cm, {}).ok());
    std::vector<FaceBoundary> fbs;
    ASSERT_TRUE(face_boundaries(cad, cm, nodes, fbs).ok());
    for (const FaceBoundary& fb : fbs) {
      std::size_t n = fb.loop_nodes.size();
      for (std::size_t k = 0; k < fb.loop_nodes.size(); ++k)
        if (fb.loop_nodes[k] == fb.loop_nodes[(k + 1) % fb.loop_nodes.size()]) --n;
      EXPECT_EQ(n % 2, 0u) << "face " << fb.face;
      EXPECT_GE(n, 2u);
      expect_uv_on_nodes(cad, nodes, fb, 1e-12);
    }
  }
}

}  // namespace
}  // namespace geode
