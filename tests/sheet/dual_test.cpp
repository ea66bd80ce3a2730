#include "mesher/sheet/dual.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "mesher/core/quality.h"
#include "tests/sheet/sheet_meshes.h"

namespace geode {
namespace {

std::vector<Index> sizes(const SheetSet& s) {
  std::vector<Index> z;
  for (Index i = 0; i < s.num_sheets(); ++i) z.push_back(s.size(i));
  return z;
}

TEST(Dual, Grid2x2x2HasSixSheetsOfFour) {
  const Mesh m = test::grid_mesh(2, 2, 2);
  const SheetSet s = extract_sheets(m);
  ASSERT_EQ(s.num_sheets(), 6);
  for (Index i = 0; i < 6; ++i) {
    EXPECT_EQ(s.size(i), 4);
    EXPECT_EQ(s.hexes(i).size(), 4u);
  }
  EXPECT_TRUE(self_intersecting_sheets(s).empty());
  EXPECT_TRUE(self_touching_sheets(s, build_faces(m.hexes)).empty());
  // Deterministic ids: sheet 0 is hex 0 along x, sheet 1 hex 0 along y, sheet 2 hex 0 along z.
  EXPECT_EQ(s.sheets_of_hex(0), (std::array<Index, 3>{0, 1, 2}));
}

TEST(Dual, Grid2x3x4SheetSizes) {
  const Mesh m = test::grid_mesh(2, 3, 4);
  const SheetSet s = extract_sheets(m);
  // x sheets: 2 of 3*4 hexes; y: 3 of 2*4; z: 4 of 2*3.
  ASSERT_EQ(s.num_sheets(), 2 + 3 + 4);
  std::vector<Index> z = sizes(s);
  std::sort(z.begin(), z.end());
  EXPECT_EQ(z, (std::vector<Index>{6, 6, 6, 6, 8, 8, 8, 12, 12}));
  // Every hex in exactly three distinct sheets; the x sheet of hex (i,j,k) depends on i only.
  for (Index h = 0; h < m.num_hexes(); ++h) {
    const auto t = s.sheets_of_hex(h);
    EXPECT_NE(t[0], t[1]);
    EXPECT_NE(t[1], t[2]);
    EXPECT_EQ(t[0], s.hex_sheet[3 * (h % 2)]);
  }
  const EdgeTopology e = build_edges(m.hexes);
  EXPECT_EQ(sheet_of_edge(s, e, 0, 1), s.hex_sheet[0]);
  EXPECT_EQ(sheet_of_edge(s, e, 0, 3), s.hex_sheet[1]);  // node 3 is (0,1,0)
  EXPECT_EQ(sheet_of_edge(s, e, 0, 5), kNone);
}

TEST(Dual, TwistedRingSheetSelfIntersects) {
  const Mesh m = test::twisted_ring(8);
  for (Index h = 0; h < m.num_hexes(); ++h) ASSERT_TRUE(hex_valid_exact(m.hex_points(h))) << h;
  const SheetSet s = extract_sheets(m);
  // The two sheets along the ring are one; the edges along the ring give one sheet per hex (a
  // cross-section slab of one hex).
  ASSERT_EQ(s.num_sheets(), 9);
  const std::vector<Index> si = self_intersecting_sheets(s);
  ASSERT_EQ(si.size(), 1u);
  EXPECT_EQ(s.size(si[0]), 16);                       // 8 hexes, each crossed twice
  EXPECT_EQ(s.hexes(si[0]).size(), 8u);
  const Mesh plain = test::grid_mesh(3, 1, 1);
  EXPECT_TRUE(self_intersecting_sheets(extract_sheets(plain)).empty());
}

TEST(Dual, BoundaryChordsOfAGrid) {
  const Mesh m = test::grid_mesh(2, 3, 4);
  const ChordSet c = extract_boundary_chords(m, build_faces(m.hexes), build_edges(m.hexes));
  // Each sheet meets the box boundary in one closed chord: 9 chords; 2*(6+8+12) = 52 quads.
  ASSERT_EQ(c.boundary.quads.size(), 52u);
  EXPECT_EQ(c.num_chords(), 9);
  Index total = 0;
  for (Index i = 0; i < c.num_chords(); ++i) total += c.size(i);
  EXPECT_EQ(total, 2 * 52);
}

}  // namespace
}  // namespace geode
