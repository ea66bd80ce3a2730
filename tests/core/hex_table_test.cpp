// The hex table checked against itself and against the reference cube (hex_table.h).
#include "mesher/core/hex_table.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

namespace geode {
namespace {

using V = std::array<int, 3>;
V sub(const V& a, const V& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
int det(const V& a, const V& b, const V& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
         a[2] * (b[0] * c[1] - b[1] * c[0]);
}

TEST(HexTable, EdgesJoinNeighboursAlongTheirDirection) {
  std::set<std::pair<int, int>> seen;
  for (int e = 0; e < 12; ++e) {
    const V d = sub(kHexCornerRef[kHexEdges[e][1]], kHexCornerRef[kHexEdges[e][0]]);
    V expect{0, 0, 0};
    expect[kHexEdgeDirection[e]] = 1;
    EXPECT_EQ(d, expect) << e;  // edges point along +axis
    seen.insert({std::min(kHexEdges[e][0], kHexEdges[e][1]), std::max(kHexEdges[e][0], kHexEdges[e][1])});
  }
  EXPECT_EQ(seen.size(), 12u);
}

TEST(HexTable, FacesAreOutwardAndOpposite) {
  std::set<std::set<int>> faces;
  for (int f = 0; f < 6; ++f) {
    const auto& q = kHexFaces[f];
    const int axis = kHexFaceAxis[f];
    const int level = kHexCornerRef[q[0]][axis];
    for (int k : q) EXPECT_EQ(kHexCornerRef[k][axis], level) << f;  // planar, normal to axis
    // right-hand normal of (q1 - q0) x (q3 - q0) points away from the cube
    const V a = sub(kHexCornerRef[q[1]], kHexCornerRef[q[0]]);
    const V b = sub(kHexCornerRef[q[3]], kHexCornerRef[q[0]]);
    V n{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    EXPECT_EQ(n[axis], level == 1 ? 1 : -1) << f;
    const int o = kHexOppositeFace[f];
    EXPECT_EQ(kHexOppositeFace[o], f);
    EXPECT_EQ(kHexFaceAxis[o], axis);
    EXPECT_NE(kHexCornerRef[kHexFaces[o][0]][axis], level);
    faces.insert(std::set<int>(q.begin(), q.end()));
  }
  EXPECT_EQ(faces.size(), 6u);
}

TEST(HexTable, CornerNeighboursArePositiveEdgeTriples) {
  for (int c = 0; c < 8; ++c) {
    const auto& nb = kHexCornerNeighbours[c];
    for (int k : nb) {
      const V d = sub(kHexCornerRef[k], kHexCornerRef[c]);
      EXPECT_EQ(std::abs(d[0]) + std::abs(d[1]) + std::abs(d[2]), 1) << c;  // an edge neighbour
    }
    EXPECT_EQ(det(sub(kHexCornerRef[nb[0]], kHexCornerRef[c]), sub(kHexCornerRef[nb[1]], kHexCornerRef[c]),
                  sub(kHexCornerRef[nb[2]], kHexCornerRef[c])),
              1)
        << c;
  }
}

TEST(HexTable, FaceEdgesJoinTheFaceCorners) {
  for (int s = 0; s < 6; ++s) {
    for (int e = 0; e < 4; ++e) {
      const int a = kHexFaces[s][e], b = kHexFaces[s][(e + 1) % 4];
      const auto& edge = kHexEdges[kHexFaceEdges[s][e]];
      EXPECT_TRUE((edge[0] == a && edge[1] == b) || (edge[0] == b && edge[1] == a))
          << "side " << s << " edge " << e;
    }
  }
}

}  // namespace
}  // namespace geode
