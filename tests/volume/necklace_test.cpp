// The necklace machinery on a box's shell: one hex per quad of the void (an inner box) boundary,
// projected onto an outer box, each filled with a template. The transition template's connectivity
// is not derived yet (template.h), so these tests use the 2x2x2 dicing as the template: they check
// the mapping, the frames, the node merging by weights and the void triangulation, not the
// transition template itself.
#include "mesher/volume/geode/necklace.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <map>
#include <set>

#include "mesher/core/hex_table.h"
#include "mesher/core/quality.h"
#include "tests/volume/box_shell.h"
#include "tests/volume/dicing_template.h"

namespace geode {
namespace {

TEST(Necklace, BoxShellWithTheDicingIsConformalAndValid) {
  const int m = 2;
  std::vector<NecklaceHex> nk;
  Mesh host = box_shell(m, nk);
  for (Index h = 0; h < host.num_hexes(); ++h) ASSERT_TRUE(hex_valid_exact(host.hex_points(h)));
  choose_void_diagonals(host, nk);
  NecklaceResult r;
  ASSERT_TRUE(fill_necklace(host, nk, dicing2(), r).ok());
  EXPECT_EQ(r.mesh.num_hexes(), 6 * m * m * 8);
  EXPECT_EQ(r.mesh.nodes.size(), 3 * (6 * 4 * m * m + 2));  // three diced layers of box surface
  std::map<std::array<Index, 4>, int> faces;
  for (Index h = 0; h < r.mesh.num_hexes(); ++h) {
    EXPECT_TRUE(hex_valid_exact(r.mesh.hex_points(h)));
    for (const auto& f : kHexFaces) {
      std::array<Index, 4> k;
      for (int i = 0; i < 4; ++i) k[i] = r.mesh.hexes[h][f[i]];
      std::sort(k.begin(), k.end());
      ++faces[k];
    }
  }
  int boundary = 0;
  std::set<std::array<Index, 4>> inner_faces;
  for (const auto& [k, n] : faces) {
    ASSERT_LE(n, 2);
    if (n != 1) continue;
    ++boundary;
    bool on_inner = true;
    for (Index v : k) {
      const Vec3 p = r.mesh.nodes.point(v);
      on_inner = on_inner && (p.array() >= 1 - 1e-12).all() && (p.array() <= 2 + 1e-12).all();
    }
    if (on_inner) inner_faces.insert(k);
  }
  EXPECT_EQ(boundary, 2 * 6 * 4 * m * m);  // outer and inner diced surfaces, nothing else
  // The inner boundary is the void surface diced, node for node.
  std::set<std::array<Index, 4>> vq;
  for (Quad q : r.void_quads) {
    std::sort(q.begin(), q.end());
    vq.insert(q);
  }
  EXPECT_EQ(vq, inner_faces);
  EXPECT_EQ(vq.size(), 6u * 4 * m * m);
}

TEST(Necklace, VoidTrianglesAreClosedAndFaceTheVoid) {
  std::vector<NecklaceHex> nk;
  Mesh host = box_shell(3, nk);
  choose_void_diagonals(host, nk);
  NecklaceResult r;
  ASSERT_TRUE(fill_necklace(host, nk, dicing2(), r).ok());
  ASSERT_EQ(r.void_triangles.size(), 2u * 6 * 9);
  std::map<std::pair<Index, Index>, int> directed;
  for (const auto& t : r.void_triangles) {
    for (int i = 0; i < 3; ++i) ++directed[{t[i], t[(i + 1) % 3]}];
    const Vec3 a = host.nodes.point(t[0]), b = host.nodes.point(t[1]), c = host.nodes.point(t[2]);
    const Vec3 n = (b - a).cross(c - a);
    EXPECT_LT(n.dot((a + b + c) / 3 - Vec3(1.5, 1.5, 1.5)), 0);  // normal towards the box centre
  }
  for (const auto& [e, n] : directed) {
    EXPECT_EQ(n, 1);
    EXPECT_EQ(directed.count({e.second, e.first}), 1u);
  }
}

TEST(Necklace, RejectsABadDiagonalCorner) {
  std::vector<NecklaceHex> nk;
  Mesh host = box_shell(1, nk);
  nk[0].diagonal_from = 0;  // corner 0 is on the bottom, not the top side
  NecklaceResult r;
  EXPECT_EQ(fill_necklace(host, nk, dicing2(), r).code, StatusCode::kBadInput);
}

}  // namespace
}  // namespace geode
