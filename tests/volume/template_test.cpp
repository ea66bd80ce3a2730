// Tests of the transition template's prescribed boundary, the side-pattern enumeration and the
// checker. (The 26-hex connectivity is not derived yet: see template.h.)
#include "mesher/volume/geode/template.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <map>
#include <set>

#include "mesher/core/hex_table.h"

namespace geode {
namespace {

TEST(TemplateBoundary, CountsAndClosedSurface) {
  for (int d : {0, 1})
    for (SidePattern sp : {SidePattern::kTopFan, SidePattern::kBottomFan}) {
      const TemplateBoundary b = transition_template_boundary(d, sp);
      EXPECT_EQ(b.nodes.size(), 32u);
      ASSERT_EQ(b.quads.size(), 30u);
      std::map<std::pair<Index, Index>, int> directed;
      for (const Quad& q : b.quads)
        for (int i = 0; i < 4; ++i) ++directed[{q[i], q[(i + 1) % 4]}];
      for (const auto& [e, c] : directed) {
        EXPECT_EQ(c, 1);  // each directed edge once, its reverse once: closed and oriented
        EXPECT_EQ(directed.count({e.second, e.first}), 1u);
      }
      EXPECT_EQ(32 - static_cast<int>(directed.size()) / 2 + 30, 2);  // a sphere
      // Enclosed volume by the divergence theorem (quads split into two triangles).
      double vol = 0;
      for (const Quad& q : b.quads)
        for (int t : {1, 2}) {
          const Vec3 &a = b.nodes[q[0]], &p = b.nodes[q[t]], &c = b.nodes[q[t + 1]];
          vol += a.dot(p.cross(c)) / 6.0;
        }
      EXPECT_NEAR(vol, 1.0, 1e-12);
      std::array<int, 6> per_side{};
      std::array<std::set<Index>, 6> nodes_of_side;
      for (std::size_t q = 0; q < b.quads.size(); ++q) {
        ++per_side[b.side[q]];
        for (Index n : b.quads[q]) nodes_of_side[b.side[q]].insert(n);
      }
      for (int s = 0; s < 4; ++s) {
        EXPECT_EQ(per_side[s], 5);
        EXPECT_EQ(nodes_of_side[s].size(), 9u);
      }
      EXPECT_EQ(per_side[4], 4);
      EXPECT_EQ(nodes_of_side[4].size(), 9u);
      EXPECT_EQ(per_side[5], 6);
      EXPECT_EQ(nodes_of_side[5].size(), 11u);
    }
}

TEST(TemplateBoundary, DiagonalsDiffer) {
  const TemplateBoundary a = transition_template_boundary(0, SidePattern::kTopFan);
  const TemplateBoundary b = transition_template_boundary(1, SidePattern::kTopFan);
  auto centroids = [](const TemplateBoundary& t) {
    std::set<std::array<long, 3>> s;
    for (const Vec3& p : t.nodes)
      s.insert({std::lround(p.x() * 1e6), std::lround(p.y() * 1e6), std::lround(p.z() * 1e6)});
    return s;
  };
  EXPECT_NE(centroids(a), centroids(b));
  // The centroid of triangle (4,5,6) is on the top of diagonal 0 only.
  EXPECT_TRUE(centroids(a).count({666667, 333333, 1000000}));
  EXPECT_FALSE(centroids(b).count({666667, 333333, 1000000}));
}

TEST(TemplateSidePatterns, ExactlyTwoSymmetricPatterns) {
  const auto pats = symmetric_side_patterns();
  EXPECT_EQ(pats.size(), 2u);
  // Which middle node has 4 edges tells the two apart: Bm (4) in one, Am (1) in the other.
  std::set<int> hubs;
  for (const auto& p : pats) {
    std::map<int, std::set<int>> nb;
    for (const auto& q : p)
      for (int i = 0; i < 4; ++i) { nb[q[i]].insert(q[(i + 1) % 4]); nb[q[(i + 1) % 4]].insert(q[i]); }
    if (nb[4].size() == 4) hubs.insert(4);
    if (nb[1].size() == 4) hubs.insert(1);
  }
  EXPECT_EQ(hubs, (std::set<int>{1, 4}));
}

TEST(TemplateCheck, RejectsASingleHex) {
  std::vector<Vec3> pts;
  for (const auto& c : kHexCornerRef) pts.emplace_back(c[0], c[1], c[2]);
  const TemplateReport r = check_transition_template(pts, {{0, 1, 2, 3, 4, 5, 6, 7}}, 0);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.problem, "hex count is not 26");
  EXPECT_NEAR(r.volume, 1.0, 1e-12);
  EXPECT_TRUE(r.all_valid_exact);
  EXPECT_EQ(r.boundary_faces, 6);
  EXPECT_FALSE(r.bottom_is_2x2);
}

}  // namespace
}  // namespace geode
