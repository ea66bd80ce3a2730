// The chord split of a stuck paving loop (pave_split.h) on planar loops built inline: the chord's
// ends, its new nodes at the target size, two even parts of at least 4 nodes that together use
// every loop node and the chord, and a chord that crosses no front edge of a non-convex loop.
// A sliver along one long edge (the stuck front of gmsh_part.step face 24) has no chord at the
// usual angles but one nearer the front edges (kSplitInsideRelaxed).
#include "mesher/surface/pave_split.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "tests/surface/analytic_faces.h"

namespace geode::test {
namespace {

using surface::FrontLoop;
using surface::LocalMesh;

// A closed polygon (counter-clockwise corners, integer coordinates, axis-parallel sides) walked
// with unit spacing, or `steps[c]` intervals on side c, as one loop of fixed nodes on z = 0.
FrontLoop polygon_loop(LocalMesh& lm, const std::vector<std::array<int, 2>>& corners,
                       const std::vector<int>& steps_of = {}) {
  FrontLoop L;
  for (std::size_t c = 0; c < corners.size(); ++c) {
    const auto a = corners[c], b = corners[(c + 1) % corners.size()];
    const int steps = c < steps_of.size() ? steps_of[c] : std::abs(b[0] - a[0]) + std::abs(b[1] - a[1]);
    for (int s = 0; s < steps; ++s) {
      const double x = a[0] + double(b[0] - a[0]) * s / steps, y = a[1] + double(b[1] - a[1]) * s / steps;
      L.push_back(lm.add({x, y, 0}, {0, 0, 1}, x, y, static_cast<Index>(lm.size())));
    }
  }
  return L;
}

double cross2(const Vec3& a, const Vec3& b, const Vec3& c) {
  return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
}

bool proper_cross(const Vec3& p, const Vec3& q, const Vec3& r, const Vec3& s) {
  const double e = 1e-12;
  const double d1 = cross2(p, q, r), d2 = cross2(p, q, s), d3 = cross2(r, s, p), d4 = cross2(r, s, q);
  return ((d1 > e && d2 < -e) || (d1 < -e && d2 > e)) && ((d3 > e && d4 < -e) || (d3 < -e && d4 > e));
}

struct Split {
  FrontLoop loop;
  std::array<FrontLoop, 2> parts;
  std::vector<Index> chord;  // the new nodes
};

// Splits `corners`' loop with unit target size and checks what holds for every split.
Split split_and_check(const std::vector<std::array<int, 2>>& corners, AnalyticCad& cad, LocalMesh& lm,
                      const std::vector<int>& steps = {}) {
  cad.faces.push_back({Surf::kPlane, 1.0, 0});
  lm.face = 0;
  Split r;
  r.loop = polygon_loop(lm, corners, steps);
  const Index before = lm.size();
  const auto parts = surface::split_loop_by_chord(cad, lm, {r.loop}, 0, [](Index) { return 1.0; });
  EXPECT_TRUE(parts.has_value());
  if (!parts) return r;
  r.parts = *parts;
  for (Index i = before; i < lm.size(); ++i) r.chord.push_back(i);
  const std::size_t n = r.loop.size(), k = r.chord.size();
  std::map<Index, int> uses;
  for (const FrontLoop& p : r.parts) {
    EXPECT_EQ(p.size() % 2, 0u);
    EXPECT_GE(p.size(), 4u);
    for (Index i : p) ++uses[i];
  }
  // Every loop node once, except the chord's two ends and the new nodes, which are in both parts.
  EXPECT_EQ(r.parts[0].size() + r.parts[1].size(), n + 2 + 2 * k);
  int twice = 0;
  for (const auto& [i, c] : uses) {
    EXPECT_TRUE(c == 1 || c == 2);
    if (c == 2) ++twice;
  }
  EXPECT_EQ(twice, static_cast<int>(k) + 2);
  for (Index i : r.chord) {
    EXPECT_FALSE(lm.fixed(i));
    EXPECT_EQ(uses[i], 2);
    EXPECT_NEAR(lm.p[i].z(), 0.0, 1e-12);
  }
  // Part one is [i .. j] then the chord back: its first and last loop nodes are the chord's ends.
  const Index a = r.parts[0].front(), b = r.parts[0][r.parts[0].size() - 1 - k];
  // New nodes evenly spaced on the segment, at about the target size.
  std::vector<Index> path{b};
  path.insert(path.end(), r.chord.begin(), r.chord.end());
  path.push_back(a);
  for (std::size_t s = 0; s + 1 < path.size(); ++s) {
    const double len = (lm.p[path[s + 1]] - lm.p[path[s]]).norm();
    EXPECT_GT(len, 0.6);
    EXPECT_LT(len, 1.6);
    EXPECT_NEAR(std::abs(cross2(lm.p[a], lm.p[b], lm.p[path[s]])), 0.0, 1e-9);
  }
  // The chord crosses no edge of the loop.
  for (std::size_t e = 0; e < n; ++e)
    EXPECT_FALSE(proper_cross(lm.p[a], lm.p[b], lm.p[r.loop[e]], lm.p[r.loop[(e + 1) % n]]));
  return r;
}

TEST(PaveSplit, RectangleCutAcrossItsMiddle) {
  AnalyticCad cad;
  LocalMesh lm;
  // 6 x 2 rectangle, 16 nodes: the most even cut for its length is the short chord x = 3, with
  // one new node at (3, 1); both parts have 10 nodes.
  const Split s = split_and_check({{{0, 0}}, {{6, 0}}, {{6, 2}}, {{0, 2}}}, cad, lm);
  ASSERT_EQ(s.chord.size(), 1u);
  EXPECT_NEAR((lm.p[s.chord[0]] - Vec3(3, 1, 0)).norm(), 0.0, 1e-12);
  EXPECT_EQ(s.parts[0].size(), 10u);
  EXPECT_EQ(s.parts[1].size(), 10u);
}

TEST(PaveSplit, ParityOfTheChordMakesBothPartsEven) {
  AnalyticCad cad;
  LocalMesh lm;
  // 4 x 2 rectangle, 4 intervals below but 2 above (10 nodes): the chord (2, 0)-(2, 2) is the most
  // even cut; one new node (its length over the size, minus one) would leave parts of 7 and 5
  // nodes, so it gets two, at a third of its length each, and two parts of 8.
  const Split s = split_and_check({{{0, 0}}, {{4, 0}}, {{4, 2}}, {{0, 2}}}, cad, lm, {4, 2, 2, 2});
  ASSERT_EQ(s.chord.size(), 2u);
  EXPECT_NEAR(lm.p[s.chord[0]].x(), 2.0, 1e-12);
  EXPECT_NEAR(lm.p[s.chord[1]].x(), 2.0, 1e-12);
  EXPECT_EQ(s.parts[0].size(), 8u);
  EXPECT_EQ(s.parts[1].size(), 8u);
}

TEST(PaveSplit, NonConvexLoopChordStaysInside) {
  AnalyticCad cad;
  LocalMesh lm;
  // A U: the slot between x = 2 and 3 reaches down to y = 1; a chord across the slot's mouth would
  // leave the face.
  split_and_check({{{0, 0}}, {{5, 0}}, {{5, 4}}, {{3, 4}}, {{3, 1}}, {{2, 1}}, {{2, 4}}, {{0, 4}}},
                  cad, lm);
}

TEST(PaveSplit, SmallLoopIsNotSplit) {
  AnalyticCad cad;
  cad.faces.push_back({Surf::kPlane, 1.0, 0});
  LocalMesh lm;
  lm.face = 0;
  const FrontLoop L = polygon_loop(lm, {{{0, 0}}, {{2, 0}}, {{2, 1}}, {{0, 1}}});  // 6 nodes
  const FrontLoop four = polygon_loop(lm, {{{5, 0}}, {{6, 0}}, {{6, 1}}, {{5, 1}}});
  EXPECT_TRUE(surface::split_loop_by_chord(cad, lm, {L, four}, 0, [](Index) { return 1.0; }));
  EXPECT_FALSE(surface::split_loop_by_chord(cad, lm, {L, four}, 1, [](Index) { return 1.0; }));
}

// The 16-node front every paving variant of gmsh_part.step face 24 was stuck on (plane z = 61.9252,
// shifted by (-57.15, -25.4); counter-clockwise): a sliver 28.6 long and 0.17 to 1.9 wide between a
// boundary curve of one interval (the edge from node 4 to node 5, on y = 0) and a zigzag paved front.
const std::vector<std::array<double, 2>> kSliver = {
    {11.6901, -1.6214}, {13.1266, -1.9167}, {17.3446, -0.6105}, {18.8548, -1.9335},
    {28.5750, 0.0000},  {0.0000, 0.0000},   {1.1927, -0.7485},  {2.1808, -0.6527},
    {3.1242, -0.3209},  {4.0024, -0.2449},  {4.8805, -0.1689},  {5.4803, -0.3678},
    {5.4355, -1.4546},  {7.4488, -0.9666},  {9.4854, -0.7658},  {10.5878, -1.1936}};

TEST(PaveSplit, SliverAlongALongEdgeNeedsTheRelaxedChord) {
  AnalyticCad cad;
  cad.faces.push_back({Surf::kPlane, 1.0, 0});
  LocalMesh lm;
  lm.face = 0;
  FrontLoop L;
  for (const auto& [x, y] : kSliver) L.push_back(lm.add({x, y, 0}, {0, 0, 1}, x, y, lm.size()));
  const auto size = [](Index) { return 1.0; };
  EXPECT_FALSE(surface::split_loop_by_chord(cad, lm, {L}, 0, size));  // no chord at 0.2
  const Index before = lm.size();
  const auto parts = surface::split_loop_by_chord(cad, lm, {L}, 0, size, surface::kSplitInsideRelaxed);
  ASSERT_TRUE(parts.has_value());
  for (const FrontLoop& p : *parts) {
    EXPECT_EQ(p.size() % 2, 0u);
    EXPECT_GE(p.size(), 4u);
  }
  const std::size_t k = static_cast<std::size_t>(lm.size() - before);
  EXPECT_EQ((*parts)[0].size() + (*parts)[1].size(), L.size() + 2 + 2 * k);
  // The chord runs inside the sliver: it crosses no edge of the loop.
  const Index a = (*parts)[0].front(), b = (*parts)[0][(*parts)[0].size() - 1 - k];
  for (std::size_t e = 0; e < L.size(); ++e)
    EXPECT_FALSE(proper_cross(lm.p[a], lm.p[b], lm.p[L[e]], lm.p[L[(e + 1) % L.size()]]));
}

}  // namespace
}  // namespace geode::test
