#include "mesher/grid/graft.h"

#include <gtest/gtest.h>

#include <cmath>

#include "mesher/core/quality.h"
#include "mesher/core/validate.h"
#include "tests/core/test_meshes.h"
#include "tests/curve/analytic_cad.h"

namespace geode {
namespace {

// A 20 x 20 x 3 plate of unit cubes centred on the z axis, its top at z = 0 (the trunk; a box
// grid is what a one-to-one sweep of the plate gives).
Mesh plate() {
  Mesh m = test::grid_mesh(20, 20, 3);
  for (Index v = 0; v < m.nodes.size(); ++v) m.nodes.set_point(v, m.nodes.point(v) - Vec3(10, 10, 3));
  Block b;
  b.id = 1;
  b.name = "plate";
  b.scheme = "sweep";
  m.blocks = {b};
  return m;
}

TEST(Graft, CylinderBossOnAPlate) {
  const Mesh trunk = plate();
  const test::AnalyticCad boss = test::make_cylinder(3.3, 4.0);  // bottom disk at z = 0
  Mesh out;
  GraftReport r;
  const Status s = graft_branch(trunk, boss, 0, {}, out, &r);
  ASSERT_TRUE(s.ok() || s.code == StatusCode::kWarning) << s.message;
  EXPECT_EQ(r.footprint_face, 0);
  EXPECT_EQ(r.target_face, 1);
  EXPECT_GT(r.seed_quads, 20);
  EXPECT_EQ(r.shrink_hexes, r.seed_quads);
  EXPECT_EQ(r.footprint_quads, r.seed_quads + r.loop_nodes);  // the second sheet's ring
  EXPECT_GE(r.branch_layers, 3);  // height 4 over footprint edges of about 1
  EXPECT_LE(r.branch_layers, 5);
  EXPECT_EQ(r.branch_hexes, r.branch_layers * r.footprint_quads);
  EXPECT_EQ(out.num_hexes(), trunk.num_hexes() + r.pillow_hexes + r.branch_hexes);
  EXPECT_EQ(out.blocks.size(), 2u);
  EXPECT_LT(r.changed_hexes, trunk.num_hexes() / 10);
  EXPECT_GE(r.changed_hexes, r.shrink_hexes);
  const HexQuality q = hex_quality(out);
  EXPECT_EQ(q.invalid, 0u);
  EXPECT_GT(q.sj.min, 0.2);
  const double vol = 20.0 * 20.0 * 3.0 + M_PI * 3.3 * 3.3 * 4.0;
  EXPECT_NEAR(q.volume, vol, 0.02 * vol);  // the boss's sides are chords of the circle
  EXPECT_TRUE(check_conformity(out).ok());
  EXPECT_TRUE(check_watertight(out).ok());
  // Loop and side nodes on the cylinder, the boss top at z = 4, trunk nodes on the plate.
  for (Index v = 0; v < out.nodes.size(); ++v) {
    const Owner o = out.nodes.owner(v);
    const Vec3 p = out.nodes.point(v);
    if (o.dim == OwnerDim::kCurve && (o.id == 0 || o.id == 1)) {
      EXPECT_NEAR(std::hypot(p.x(), p.y()), 3.3, 1e-9) << v;
    }
    if (o.dim == OwnerDim::kSurface && o.id == 2) {
      EXPECT_NEAR(std::hypot(p.x(), p.y()), 3.3, 1e-9) << v;
    }
    if (o.dim == OwnerDim::kSurface && o.id == 1) {
      EXPECT_NEAR(p.z(), 4.0, 1e-9) << v;
    }
    EXPECT_TRUE(p.z() > -3 - 1e-9 && p.z() < 4 + 1e-9) << v;
  }
  Index on_circle = 0;
  for (Index v = 0; v < out.nodes.size(); ++v)
    on_circle += out.nodes.owner_dim[v] == OwnerDim::kCurve && out.nodes.owner_id[v] == 0;
  EXPECT_EQ(on_circle, r.loop_nodes);
}

TEST(Graft, TwoShrinkLayers) {
  const Mesh trunk = plate();
  const test::AnalyticCad boss = test::make_cylinder(2.6, 3.0);
  GraftOptions opt;
  opt.shrink_layers = 2;
  Mesh out;
  GraftReport r;
  const Status s = graft_branch(trunk, boss, 0, opt, out, &r);
  ASSERT_TRUE(s.ok() || s.code == StatusCode::kWarning) << s.message;
  EXPECT_EQ(r.shrink_hexes, 2 * r.seed_quads);
  EXPECT_EQ(hex_quality(out).invalid, 0u);
  EXPECT_TRUE(check_conformity(out).ok());
}

TEST(Graft, BranchOffTheTrunkIsBadInput) {
  Mesh trunk = plate();  // lowered by 1: the boss floats above it, no shared plane
  for (Index v = 0; v < trunk.nodes.size(); ++v) trunk.nodes.set_point(v, trunk.nodes.point(v) - Vec3(0, 0, 1));
  const test::AnalyticCad boss = test::make_cylinder(2.0, 3.0);
  Mesh out;
  EXPECT_EQ(graft_branch(trunk, boss, 0, {}, out).code, StatusCode::kBadInput);
}

}  // namespace
}  // namespace geode
