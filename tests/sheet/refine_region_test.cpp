#include "mesher/sheet/refine_region.h"

#include <gtest/gtest.h>

#include "mesher/core/quality.h"
#include "mesher/core/validate.h"
#include "tests/sheet/sheet_meshes.h"

namespace geode {
namespace {

TEST(RefineRegion, CornerBoxOfAGrid) {
  const Mesh m = test::grid_mesh(4, 4, 4, 0.15);
  const std::vector<Index> region = hexes_in_box(m, Vec3(0, 0, 0), Vec3(1, 1, 1));
  ASSERT_EQ(region, std::vector<Index>{0});
  const DiceTopology topo = build_dice_topology(m);
  Mesh out;
  RegionRefineReport r;
  ASSERT_TRUE(refine_region(m, topo, region, 2, nullptr, out, &r).ok());
  // Three sheets (one slab per axis) of 16 hexes each: the corner hex is split 2x2x2, the 3 rows
  // of 3 along the axes from it 4 times, the 3 slabs' other 27 hexes 2 times.
  EXPECT_EQ(r.sheets, 3);
  EXPECT_EQ(r.touched_hexes, 64 - 27);
  EXPECT_EQ(r.outside_touched, 64 - 27 - 1);
  EXPECT_EQ(out.num_hexes(), 27 + 1 * 8 + 9 * 4 + 27 * 2);
  for (Index h = 0; h < out.num_hexes(); ++h) ASSERT_TRUE(hex_valid_exact(out.hex_points(h))) << h;
  EXPECT_TRUE(check_conformity(out).ok());
  EXPECT_NEAR(hex_quality(out).volume, 64.0, 1e-9);
}

TEST(RefineRegion, EmptyRegionIsBadInput) {
  const Mesh m = test::grid_mesh(2, 2, 2);
  Mesh out;
  EXPECT_EQ(refine_region(m, build_dice_topology(m), {}, 2, nullptr, out).code, StatusCode::kBadInput);
  EXPECT_TRUE(hexes_in_box(m, Vec3(5, 5, 5), Vec3(6, 6, 6)).empty());
}

}  // namespace
}  // namespace geode
