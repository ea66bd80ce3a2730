#include "mesher/sheet/refine_local.h"

#include <gtest/gtest.h>

#include "mesher/core/quality.h"
#include "mesher/core/validate.h"
#include "mesher/sheet/refine_region.h"
#include "tests/sheet/sheet_meshes.h"

namespace geode {
namespace {

Vec3 centroid(const Mesh& m, Index h) {
  Vec3 c = Vec3::Zero();
  for (const Vec3& p : m.hex_points(h)) c += p / 8.0;
  return c;
}

void expect_valid_conformal(const Mesh& m) {
  Index invalid = 0;
  for (Index h = 0; h < m.num_hexes(); ++h) invalid += !hex_valid_exact(m.hex_points(h));
  EXPECT_EQ(invalid, 0);
  const ConformityReport c = check_conformity(m);
  EXPECT_TRUE(c.ok()) << "nonmanifold " << c.nonmanifold_faces << " orient "
                      << c.orientation_mismatch << " dup nodes " << c.duplicate_nodes;
  EXPECT_TRUE(check_watertight(m).ok());
}

// Every hex of `before` outside `region` is in `after` with the same nodes at the same places.
void expect_outside_kept(const Mesh& before, const Mesh& after, const std::vector<Index>& region) {
  std::vector<char> in(before.num_hexes(), 0);
  for (Index h : region) in[h] = 1;
  for (Index h = 0; h < before.num_hexes(); ++h) {
    if (in[h]) continue;
    ASSERT_EQ(after.hexes[h], before.hexes[h]) << h;
    for (Index v : before.hexes[h]) ASSERT_EQ(after.nodes.point(v), before.nodes.point(v)) << v;
  }
}

// A 3 x 3 x 3 block in the middle of a 5 x 5 x 5 grid: the 98 hexes around it keep their nodes,
// the block's centre hex becomes the 27 cubes of its 3-subdivision, the volume is kept, and the
// untangling leaves every hex valid.
TEST(RefineLocal, InnerBlockOfAGrid) {
  const Mesh m = test::grid_mesh(5, 5, 5);
  const std::vector<Index> region = hexes_in_box(m, Vec3(1, 1, 1), Vec3(4, 4, 4));
  ASSERT_EQ(region.size(), 27u);
  Mesh out;
  LocalRefineReport r;
  ASSERT_TRUE(refine_region_local(m, region, nullptr, LocalRefineOptions{}, out, &r).ok());
  EXPECT_EQ(r.sheets, 9);
  EXPECT_EQ(r.outside_changed, 0);
  EXPECT_EQ(out.num_hexes(), 779);  // the 98 outside + 681 inside the block
  EXPECT_GT(r.invalid_before_improve, 0);  // the folds of the later directions (refine_local.h)
  EXPECT_EQ(r.invalid_after_improve, 0);
  expect_valid_conformal(out);
  expect_outside_kept(m, out, region);
  EXPECT_NEAR(hex_quality(out).volume, 125.0, 1e-9);
  Index in_centre = 0, outside = 0;
  for (Index h = 0; h < out.num_hexes(); ++h) {
    const Vec3 c = centroid(out, h);
    if ((c.array() > 2).all() && (c.array() < 3).all()) {
      ++in_centre;
      EXPECT_NEAR(hex_volume(out.hex_points(h)), 1.0 / 27, 1e-12);
    }
    if (!((c.array() > 1).all() && (c.array() < 4).all())) ++outside;
  }
  EXPECT_EQ(in_centre, 27);
  EXPECT_EQ(outside, 125 - 27);  // every new hex lies inside the region
  std::printf("inner block: %d hexes, min SJ %.4f, invalid before improve %d\n",
              static_cast<int>(out.num_hexes()), hex_quality(out).sj.min,
              static_cast<int>(r.invalid_before_improve));
}

// A corner block touching the boundary: the sheets end on it, so its boundary quads are cut
// too, and the cut nodes stay on the box faces (projected onto the analytic CAD).
TEST(RefineLocal, CornerBlockOnTheBoundaryWithCad) {
  Mesh m = test::grid_mesh(4, 4, 4);
  const test::AnalyticCad cad = test::make_box(4, 4, 4);
  test::own_by_box(m, cad, 4, 4, 4);
  const std::vector<Index> region = hexes_in_box(m, Vec3(0, 0, 0), Vec3(2, 2, 2));
  ASSERT_EQ(region.size(), 8u);
  Mesh out;
  LocalRefineReport r;
  ASSERT_TRUE(refine_region_local(m, region, &cad, LocalRefineOptions{}, out, &r).ok());
  EXPECT_EQ(r.sheets, 6);
  EXPECT_EQ(r.projection_failures, 0);
  EXPECT_EQ(r.outside_changed, 0);
  expect_valid_conformal(out);
  expect_outside_kept(m, out, region);
  EXPECT_NEAR(hex_quality(out).volume, 64.0, 1e-9);
  const CadCheckReport c = check_cad(out, cad);
  EXPECT_TRUE(c.ok()) << c.off_owner << " first " << c.first_off_owner;
  EXPECT_LT(c.max_distance, 1e-12);
  Index in_corner = 0;  // the corner hex [0,1]^3 is cut into 27
  for (Index h = 0; h < out.num_hexes(); ++h) {
    const Vec3 x = centroid(out, h);
    in_corner += (x.array() > 0).all() && (x.array() < 1).all();
  }
  EXPECT_EQ(in_corner, 27);
}

TEST(RefineLocal, BadInput) {
  const Mesh m = test::grid_mesh(2, 2, 2);
  Mesh out;
  EXPECT_EQ(refine_region_local(m, {}, nullptr, {}, out).code, StatusCode::kBadInput);
  EXPECT_EQ(refine_region_local(m, {9}, nullptr, {}, out).code, StatusCode::kBadInput);
}

}  // namespace
}  // namespace geode
