#include "mesher/core/topology.h"

#include <algorithm>

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <set>

#include "mesher/core/face_incidences.h"
#include "tests/core/test_meshes.h"

namespace geode {
namespace {

TEST(Topology, GridCounts) {
  const Mesh m = test::grid_mesh(3, 2, 4);
  const FaceTopology f = build_faces(m.hexes);
  // faces normal to x: (nx+1) ny nz, etc.; boundary 2 (nx ny + ny nz + nz nx)
  EXPECT_EQ(f.num_faces(), 4 * 2 * 4 + 3 * 3 * 4 + 3 * 2 * 5);
  Index boundary = 0, interior = 0;
  for (Index i = 0; i < f.num_faces(); ++i) {
    boundary += f.num_incidences(i) == 1;
    interior += f.num_incidences(i) == 2;
  }
  EXPECT_EQ(boundary, 2 * (3 * 2 + 2 * 4 + 4 * 3));
  EXPECT_EQ(boundary + interior, f.num_faces());
  const EdgeTopology e = build_edges(m.hexes);
  EXPECT_EQ(e.num_edges(), 3 * 3 * 5 + 4 * 2 * 5 + 4 * 3 * 4);
  for (std::size_t h = 0; h < m.hexes.size(); ++h)
    for (int k = 0; k < 12; ++k) {
      const auto& ed = e.edges[e.hex_edge[12 * h + k]];
      std::set<Index> want{m.hexes[h][kHexEdges[k][0]], m.hexes[h][kHexEdges[k][1]]};
      EXPECT_EQ(std::set<Index>(ed.begin(), ed.end()), want);
      EXPECT_LT(ed[0], ed[1]);
    }
  for (std::size_t h = 0; h < m.hexes.size(); ++h)
    for (int s = 0; s < 6; ++s) {
      const Quad& q = f.quads[f.hex_face[6 * h + s]];
      std::set<Index> want;
      for (int c = 0; c < 4; ++c) want.insert(m.hexes[h][kHexFaces[s][c]]);
      EXPECT_EQ(std::set<Index>(q.begin(), q.end()), want);
    }
}

TEST(Topology, NeighboursAcrossFaces) {
  const Mesh m = test::grid_mesh(3, 2, 4);
  const FaceTopology f = build_faces(m.hexes);
  const std::vector<Index> nb = hex_neighbours(f);
  auto hid = [](int i, int j, int k) { return i + 3 * (j + 2 * k); };
  // hex (1,1,2): side 1 is x = 1 -> (2,1,2); side 3 x = 0 -> (0,1,2); side 0 y = 0 -> (1,0,2);
  // side 2 y = 1 -> boundary (ny = 2); side 4 z = 0 -> (1,1,1); side 5 z = 1 -> (1,1,3).
  const Index h = hid(1, 1, 2);
  EXPECT_EQ(nb[6 * h + 1], hid(2, 1, 2));
  EXPECT_EQ(nb[6 * h + 3], hid(0, 1, 2));
  EXPECT_EQ(nb[6 * h + 0], hid(1, 0, 2));
  EXPECT_EQ(nb[6 * h + 2], kNone);
  EXPECT_EQ(nb[6 * h + 4], hid(1, 1, 1));
  EXPECT_EQ(nb[6 * h + 5], hid(1, 1, 3));
  // symmetric
  for (std::size_t i = 0; i < nb.size(); ++i)
    if (nb[i] != kNone) {
      bool back = false;
      for (int s = 0; s < 6; ++s) back |= nb[6 * nb[i] + s] == static_cast<Index>(i / 6);
      EXPECT_TRUE(back);
    }
}

TEST(Topology, BoundaryQuadsPointOutwardAndClose) {
  const Mesh m = test::grid_mesh(2, 3, 2, 0.2, 4);
  const BoundaryFaces b = boundary_faces(build_faces(m.hexes));
  ASSERT_EQ(b.quads.size(), 2u * (2 * 3 + 3 * 2 + 2 * 2));
  const Vec3 centre(1.0, 1.5, 1.0);
  for (const Quad& q : b.quads) {
    const Vec3 p0 = m.nodes.point(q[0]), p1 = m.nodes.point(q[1]), p2 = m.nodes.point(q[2]),
               p3 = m.nodes.point(q[3]);
    const Vec3 n = (p2 - p0).cross(p3 - p1);
    EXPECT_GT(n.dot((p0 + p1 + p2 + p3) / 4 - centre), 0.0);
  }
  const QuadEdges e = quad_edges(b.quads);
  for (std::size_t i = 0; i < e.edges.size(); ++i) {
    EXPECT_EQ(e.forward[i], 1);
    EXPECT_EQ(e.backward[i], 1);
  }
  // Euler characteristic of a sphere: V - E + F = 2
  std::set<Index> nodes;
  for (const Quad& q : b.quads) nodes.insert(q.begin(), q.end());
  EXPECT_EQ(static_cast<long>(nodes.size()) - static_cast<long>(e.edges.size()) +
                static_cast<long>(b.quads.size()),
            2);
}

TEST(Topology, NodeToHex) {
  const Mesh m = test::grid_mesh(2, 2, 2);
  const NodeHexes nh = node_to_hex(m.hexes, m.nodes.size());
  EXPECT_EQ(nh.offsets.back(), 64);
  EXPECT_EQ(nh.offsets[1] - nh.offsets[0], 1);   // a grid corner
  EXPECT_EQ(nh.offsets[14] - nh.offsets[13], 8); // the centre node (1,1,1) = 1 + 3 (1 + 3)
  for (Index v = 0; v < m.nodes.size(); ++v)
    for (Index k = nh.offsets[v]; k < nh.offsets[v + 1]; ++k) {
      const Hex& h = m.hexes[nh.hexes[k]];
      EXPECT_NE(std::find(h.begin(), h.end(), v), h.end());
      if (k > nh.offsets[v]) {
        EXPECT_LE(nh.hexes[k - 1], nh.hexes[k]);
      }
    }
}

TEST(Topology, NonManifoldFaceHasThreeIncidences) {
  Mesh m = test::grid_mesh(2, 1, 1);
  m.hexes.push_back(m.hexes[1]);  // a third hex on the face between hexes 0 and 1
  const FaceTopology f = build_faces(m.hexes);
  const Index shared = f.hex_face[6 * 0 + 1];
  EXPECT_EQ(f.num_incidences(shared), 3);
  const std::vector<Index> nb = hex_neighbours(f);
  EXPECT_EQ(nb[6 * 0 + 1], kNone);
}

TEST(Topology, SameResultAtAnyThreadCount) {
  const Mesh m = test::grid_mesh(20, 20, 20, 0.1, 2);
  Context one, two;
  one.threads = 1;
  two.threads = 2;
  const FaceTopology a = build_faces(m.hexes, one), b = build_faces(m.hexes, two);
  EXPECT_EQ(a.quads, b.quads);
  EXPECT_EQ(a.offsets, b.offsets);
  EXPECT_EQ(a.inc_hex, b.inc_hex);
  EXPECT_EQ(a.hex_face, b.hex_face);
  const EdgeTopology c = build_edges(m.hexes, one), d = build_edges(m.hexes, two);
  EXPECT_EQ(c.edges, d.edges);
  EXPECT_EQ(c.hex_edge, d.hex_edge);
}

// The documented order, whatever the build does inside: faces ascending by their sorted node ids,
// each face's incidences ascending by (hex, side); here with node ids shuffled so that a hex's
// lowest node is not its corner 0.
TEST(Topology, FacesInSortedNodeOrder) {
  Mesh m = test::grid_mesh(6, 5, 4);
  const Index nn = m.nodes.size();
  std::vector<Index> perm(nn);
  for (Index i = 0; i < nn; ++i) perm[i] = (i * 37) % nn;  // nn = 7 * 6 * 5 = 210, coprime to 37
  for (Hex& h : m.hexes)
    for (Index& v : h) v = perm[v];
  const FaceTopology f = build_faces(m.hexes);
  auto sorted = [](Quad q) { std::sort(q.begin(), q.end()); return q; };
  for (Index k = 1; k < f.num_faces(); ++k) EXPECT_LT(sorted(f.quads[k - 1]), sorted(f.quads[k]));
  for (Index k = 0; k < f.num_faces(); ++k)
    for (Index i = f.offsets[k] + 1; i < f.offsets[k + 1]; ++i)
      EXPECT_LT(std::make_pair(f.inc_hex[i - 1], f.inc_side[i - 1]),
                std::make_pair(f.inc_hex[i], f.inc_side[i]));
  for (Index h = 0; h < m.num_hexes(); ++h)
    for (int s = 0; s < 6; ++s) {
      const Index face = f.hex_face[6 * h + s];
      Quad q;
      for (int c = 0; c < 4; ++c) q[c] = m.hexes[h][kHexFaces[s][c]];
      EXPECT_EQ(sorted(q), sorted(f.quads[face]));
    }
}

TEST(Topology, FaceIncidencesAreThoseOfBuildFaces) {
  const Mesh m = test::grid_mesh(7, 6, 5, 0.1, 3);
  const FaceTopology a = build_faces(m.hexes), b = build_face_incidences(m.hexes);
  EXPECT_EQ(a.offsets, b.offsets);
  EXPECT_EQ(a.inc_hex, b.inc_hex);
  EXPECT_EQ(a.inc_side, b.inc_side);
  EXPECT_TRUE(b.quads.empty());
  EXPECT_TRUE(b.hex_face.empty());
}

}  // namespace
}  // namespace geode
