#include "mesher/core/validate.h"

#include <gtest/gtest.h>

#include <cmath>

#include "mesher/core/topology.h"
#include "tests/core/analytic_cylinder.h"
#include "tests/core/test_meshes.h"

namespace geode {
namespace {

Index centre_hex() { return 1 + 3 * (1 + 3 * 1); }  // hex (1,1,1) of a 3x3x3 grid

TEST(Conformity, GridIsConforming) {
  const Mesh m = test::grid_mesh(3, 3, 3, 0.1, 3);
  const ConformityReport r = check_conformity(m);
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(r.faces, 108u);
  EXPECT_EQ(r.interior_faces, 54u);
  EXPECT_EQ(r.boundary_faces, 54u);
  EXPECT_EQ(r.duplicate_nodes, 0u);
  EXPECT_EQ(r.unused_nodes, 0u);
}

TEST(Conformity, MirroredHexMismatchesItsSixNeighbours) {
  Mesh m = test::grid_mesh(3, 3, 3);
  Hex& h = m.hexes[centre_hex()];
  h = {h[4], h[5], h[6], h[7], h[0], h[1], h[2], h[3]};  // upside down: every face reversed
  const ConformityReport r = check_conformity(m);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.orientation_mismatch, 6u);
  EXPECT_EQ(r.face_topology_mismatch, 0u);
  EXPECT_NE(r.first_orientation_hex, kNone);
}

TEST(Conformity, TwistedFaceIsATopologyMismatch) {
  Mesh m = test::grid_mesh(2, 1, 1);
  std::swap(m.hexes[1][0], m.hexes[1][3]);  // hex 1 mirrored in y: its side on the shared face
  std::swap(m.hexes[1][4], m.hexes[1][7]);  // runs the same way as hex 0's, same cycle
  const ConformityReport r = check_conformity(m);
  EXPECT_EQ(r.nonmanifold_faces, 0u);
  EXPECT_EQ(r.orientation_mismatch, 1u);
  EXPECT_EQ(r.face_topology_mismatch, 0u);
  Mesh t = test::grid_mesh(2, 1, 1);
  std::swap(t.hexes[1][0], t.hexes[1][4]);  // crossing on face x = 1 (nodes 0, 3, 7, 4)
  const ConformityReport s = check_conformity(t);
  EXPECT_EQ(s.face_topology_mismatch, 1u);
  EXPECT_EQ(s.first_topology_hex, 0);
}

TEST(Conformity, DuplicateAndDegenerateHexes) {
  Mesh m = test::grid_mesh(3, 3, 3);
  m.hexes.push_back(m.hexes[centre_hex()]);
  ConformityReport r = check_conformity(m);
  EXPECT_EQ(r.duplicate_hexes, 1u);
  EXPECT_EQ(r.first_duplicate_hex, 27);
  EXPECT_EQ(r.nonmanifold_faces, 6u);
  m.hexes.pop_back();
  m.hexes[5][1] = m.hexes[5][0];
  r = check_conformity(m);
  EXPECT_EQ(r.hexes_with_repeated_nodes, 1u);
  EXPECT_EQ(r.first_repeated_hex, 5);
}

TEST(Conformity, DuplicateUnusedAndBadNodes) {
  Mesh m = test::grid_mesh(2, 2, 2);
  const Index centre = 13;  // node (1,1,1)
  const Index copy = m.nodes.add(m.nodes.point(centre) + Vec3(1e-13, 0, 0));
  for (Index c = 0; c < 8; ++c)
    if (m.hexes[0][c] == centre) m.hexes[0][c] = copy;  // a crack through a coincident node
  const Index lone = m.nodes.add(Vec3(5, 5, 5));
  ConformityReport r = check_conformity(m);
  EXPECT_EQ(r.duplicate_nodes, 1u);
  EXPECT_EQ(r.first_duplicate_node, copy);
  EXPECT_EQ(r.unused_nodes, 1u);
  EXPECT_EQ(r.first_unused_node, lone);
  EXPECT_GT(r.boundary_faces, 24u);  // the crack opened 3 interior faces
  m.hexes[3][2] = 1000;
  r = check_conformity(m);
  EXPECT_EQ(r.bad_node_index, 1u);
  EXPECT_EQ(r.first_bad_index_hex, 3);
}

TEST(Conformity, DuplicateNodeCountIsExactAcrossCells) {
  Nodes n;
  n.add(Vec3(0.3, 0, 0));
  n.add(Vec3(1.2, 0, 0));   // 0.9 from the first: a duplicate although the grid cells differ
  n.add(Vec3(2.4, 0, 0));   // 1.2 from the second: not
  n.add(Vec3(0.3, 0, 0));   // exact copy of node 0
  Index first = kNone;
  EXPECT_EQ(count_duplicate_nodes(n, {0, 1, 2, 3}, 1.0, &first), 2u);
  EXPECT_EQ(first, 1);
  EXPECT_EQ(count_duplicate_nodes(n, {0, 2}, 1.0), 0u);
}

TEST(Watertight, GridBoundaryIsAClosedOrientedSphere) {
  const Mesh m = test::grid_mesh(3, 2, 2, 0.2, 1);
  WatertightReport r = check_watertight(m);
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(r.euler_characteristic, 2);
  std::vector<Quad> quads = boundary_faces(build_faces(m.hexes)).quads;
  std::vector<Quad> open(quads.begin() + 1, quads.end());
  r = check_watertight(open);
  EXPECT_FALSE(r.closed());
  EXPECT_EQ(r.open_edges, 4u);
  std::vector<Quad> flipped = quads;
  std::reverse(flipped[3].begin(), flipped[3].end());
  r = check_watertight(flipped);
  EXPECT_TRUE(r.closed());
  EXPECT_FALSE(r.oriented());
  EXPECT_EQ(r.same_direction_edges, 4u);
  EXPECT_NE(r.first_bad_edge[0], kNone);
  std::vector<Quad> extra = quads;
  extra.push_back(quads[0]);
  EXPECT_GT(check_watertight(extra).nonmanifold_edges, 0u);
}

// The lateral face of the unit cylinder meshed by 8 x 2 quads wrapping round the seam, with
// owners: vertices at the seam ends, circles at the rims, the seam line, the face inside.
Mesh cylinder_quads() {
  Mesh m;
  const double step = test::UnitCylinder::kTwoPi / 8;
  for (int j = 0; j <= 2; ++j)
    for (int i = 0; i < 8; ++i) {
      const double u = i * step, v = 0.5 * j;
      Owner o{OwnerDim::kSurface, 0, u, v};
      if (j != 1) o = {OwnerDim::kCurve, j == 0 ? 0 : 1, u, 0.0};
      if (i == 0) o = j == 1 ? Owner{OwnerDim::kCurve, 2, v, 0.0} : Owner{OwnerDim::kVertex, j / 2, 0, 0};
      m.nodes.add(Vec3(std::cos(u), std::sin(u), v), o);
    }
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 8; ++i)
      m.quads.push_back({8 * j + i, 8 * j + (i + 1) % 8, 8 * (j + 1) + (i + 1) % 8, 8 * (j + 1) + i});
  return m;
}

TEST(CadCheck, OwnerInvariantAndDistanceOnTheCylinder) {
  const test::UnitCylinder cad;
  Mesh m = cylinder_quads();
  EXPECT_TRUE(check_watertight(m.quads).oriented());
  EXPECT_EQ(check_watertight(m.quads).open_edges, 16u);  // the two rims
  CadCheckReport r = check_cad(m, cad);
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(r.owned_nodes, 24u);
  EXPECT_EQ(r.boundary_nodes, 24u);
  EXPECT_NEAR(r.bbox_diagonal, 3.0, 1e-12);  // x and y in [-1, 1], z in [0, 1]
  EXPECT_LT(r.max_distance, 1e-15);
  EXPECT_LT(r.max_owner_error, 1e-15);
  // push a face node off the surface radially: off its owner, and 0.01 from the CAD
  const Index k = 8 + 3;
  const Vec3 pk = m.nodes.point(k);
  m.nodes.set_point(k, Vec3(1.01 * pk.x(), 1.01 * pk.y(), pk.z()));
  // and a node with no owner: measured against the nearest face
  m.nodes.set_owner(8 + 5, Owner{});
  m.nodes.set_point(8 + 5, 0.98 * m.nodes.point(8 + 5));
  CadCheckOptions opt;
  opt.bbox_diagonal = 2.0;
  Context two;
  two.threads = 2;
  r = check_cad(m, cad, opt, two);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.owned_nodes, 23u);
  EXPECT_EQ(r.off_owner, 1u);
  EXPECT_EQ(r.first_off_owner, k);
  EXPECT_NEAR(r.max_owner_error, 0.005, 1e-12);
  EXPECT_NEAR(r.max_distance, 0.01, 1e-12);  // 0.02 / 2 at node 8 + 5
  EXPECT_EQ(r.worst_node, 8 + 5);
  EXPECT_NEAR(r.mean_distance, (0.01 + 0.02) / 2.0 / 24, 1e-12);
}

}  // namespace
}  // namespace geode
