#include "mesher/volume/map/lattice.h"

#include <gtest/gtest.h>

#include "tests/volume_map/toolbox_fixture.h"

namespace geode {
namespace {

TEST(Lattice, BoxSurfaceGetsItsGrid) {
  Nodes nodes;
  std::vector<Quad> quads;
  test::lattice_surface(3, 2, 4, 1.0, [](int, int, int) { return true; }, nodes, quads);
  volume::Lattice L;
  const Status s = volume::build_lattice(nodes, quads, {}, L);
  ASSERT_TRUE(s.ok()) << s.message;
  std::array<int, 3> d = L.dims;
  std::sort(d.begin(), d.end());
  EXPECT_EQ(d, (std::array<int, 3>{{2, 3, 4}}));
  EXPECT_TRUE(L.full_box());
  EXPECT_EQ(L.num_inside, 24);
}

TEST(Lattice, NotchedCubeIsASubmap) {
  Nodes nodes;
  std::vector<Quad> quads;
  // 2x2x2 cube with the cell (1,1,1) removed: the corner-notched cubes of boxes8.
  test::lattice_surface(2, 2, 2, 1.0, [](int i, int j, int k) { return !(i && j && k); }, nodes, quads);
  volume::Lattice L;
  const Status s = volume::build_lattice(nodes, quads, {}, L);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_FALSE(L.full_box());
  EXPECT_EQ(L.num_inside, 7);
}

TEST(Lattice, TwistedQuadIsRejected) {
  Nodes nodes;
  std::vector<Quad> quads;
  test::lattice_surface(2, 2, 2, 1.0, [](int, int, int) { return true; }, nodes, quads);
  // Reversing one quad breaks the orientation: no lattice.
  std::swap(quads[3][1], quads[3][3]);
  volume::Lattice L;
  EXPECT_FALSE(volume::build_lattice(nodes, quads, {}, L).ok());
}

TEST(Lattice, IrregularSurfaceIsRejected) {
  Nodes nodes;
  std::vector<Quad> quads;
  test::lattice_surface(2, 2, 2, 1.0, [](int, int, int) { return true; }, nodes, quads);
  // Collapse two opposite corners of one top quad into a degenerate valence pattern: split the
  // quad's node 0 away (a hole), which leaves an open edge.
  quads.pop_back();
  volume::Lattice L;
  EXPECT_FALSE(volume::build_lattice(nodes, quads, {}, L).ok());
}

}  // namespace
}  // namespace geode
