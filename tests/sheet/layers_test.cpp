#include "mesher/sheet/layers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "mesher/core/quality.h"
#include "mesher/core/topology.h"
#include "mesher/core/validate.h"
#include "tests/sheet/sheet_meshes.h"

namespace geode {
namespace {

void expect_valid_conformal(const Mesh& m) {
  for (Index h = 0; h < m.num_hexes(); ++h) ASSERT_TRUE(hex_valid_exact(m.hex_points(h))) << h;
  const ConformityReport c = check_conformity(m);
  EXPECT_TRUE(c.ok()) << "nonmanifold " << c.nonmanifold_faces << " orient "
                      << c.orientation_mismatch << " dup nodes " << c.duplicate_nodes;
  EXPECT_TRUE(check_watertight(m).ok());
}

TEST(Layers, GradedLayersOnTheTopOfABox) {
  Mesh m = test::grid_mesh(2, 2, 2);
  const test::AnalyticCad cad = test::make_box(2, 2, 2);
  test::own_by_box(m, cad, 2, 2, 2);
  const std::vector<HexSide> top = boundary_sides_on_faces(m, {5});  // z = 2
  ASSERT_EQ(top.size(), 4u);
  LayerOptions o;
  o.count = 3;
  o.first_height = 0.1;
  o.ratio = 1.5;
  o.make_room = false;  // the old nodes stay, so the levels below are exact
  Mesh out;
  LayerReport r;
  ASSERT_TRUE(insert_layers(m, top, o, &cad, out, &r).ok());
  EXPECT_EQ(out.num_hexes(), 8 + 3 * 4);
  EXPECT_EQ(out.nodes.size(), 27 + 3 * 9);
  EXPECT_EQ(r.border_nodes, 8);
  EXPECT_EQ(r.projection_failures, 0);
  EXPECT_NEAR(r.first_min, 0.1, 1e-9);
  EXPECT_NEAR(r.first_max, 0.1, 1e-9);
  expect_valid_conformal(out);
  EXPECT_NEAR(hex_quality(out).volume, 8.0, 1e-9);
  // Levels at z = 2 - 0.1, 2 - 0.25, 2 - 0.475; the boundary keeps its nodes and owners.
  std::set<long> z;
  for (Index i = 0; i < out.nodes.size(); ++i) z.insert(std::lround(out.nodes.z[i] * 1000));
  EXPECT_EQ(z, (std::set<long>{0, 1000, 1525, 1750, 1900, 2000}));
  for (Index i = 0; i < m.nodes.size(); ++i) {
    EXPECT_EQ(out.nodes.point(i), m.nodes.point(i));
    EXPECT_EQ(out.nodes.owner_dim[i], m.nodes.owner_dim[i]);
  }
  const CadCheckReport c = check_cad(out, cad);
  EXPECT_TRUE(c.ok()) << c.off_owner << " first " << c.first_off_owner;
  EXPECT_LT(c.max_distance, 1e-12);
  // CAD faces of the result's boundary quads: all known, 4 * 3 new side quads on the side faces.
  Index known = 0;
  for (Index f : out.quad_face) known += f != kNone;
  EXPECT_EQ(known, out.num_quads());
  EXPECT_EQ(out.num_quads(), 24 + 4 * 2 * 3);
}

// Five layers 1.2 apart 1.49 deep in a grid of unit hexes: without room the top row of old hexes
// is turned inside out; with make_room they are all valid, the layers exact and on the CAD.
TEST(Layers, ThickLayersMakeRoomBehindTheSheet) {
  Mesh m = test::grid_mesh(3, 3, 3);
  const test::AnalyticCad cad = test::make_box(3, 3, 3);
  test::own_by_box(m, cad, 3, 3, 3);
  const std::vector<HexSide> top = boundary_sides_on_faces(m, {5});
  ASSERT_EQ(top.size(), 9u);
  LayerOptions o;
  o.count = 5;
  o.first_height = 0.2;
  o.ratio = 1.2;
  o.make_room = false;
  o.improve = false;
  Mesh crushed;
  ASSERT_TRUE(insert_layers(m, top, o, &cad, crushed).ok());
  Index invalid = 0;
  for (Index h = 0; h < crushed.num_hexes(); ++h) invalid += !hex_valid_exact(crushed.hex_points(h));
  EXPECT_EQ(invalid, 9);  // the old top row: 1.49 of its height 1 taken
  o.make_room = true;
  Mesh out;
  LayerReport r;
  ASSERT_TRUE(insert_layers(m, top, o, &cad, out, &r).ok());
  EXPECT_TRUE(r.room.kept);
  EXPECT_GT(r.room.moved, 0);
  EXPECT_EQ(out.num_hexes(), 27 + 5 * 9);
  EXPECT_NEAR(r.first_min, 0.2, 1e-9);
  EXPECT_NEAR(r.first_max, 0.2, 1e-9);
  EXPECT_NEAR(r.total_max, 0.2 * (std::pow(1.2, 5) - 1) / 0.2, 1e-9);
  expect_valid_conformal(out);
  EXPECT_NEAR(hex_quality(out).volume, 27.0, 1e-9);
  const CadCheckReport c = check_cad(out, cad);
  EXPECT_TRUE(c.ok()) << c.off_owner << " first " << c.first_off_owner;
  EXPECT_LT(c.max_distance, 1e-12);
}

TEST(Layers, WithoutCadTheCopiesStayOnTheSidePlanes) {
  const Mesh m = test::grid_mesh(3, 2, 2, 0.15);
  std::vector<HexSide> bottom;
  for (Index h = 0; h < 6; ++h) bottom.push_back({h, 4});  // z = 0, sides 4
  LayerOptions o;
  o.count = 2;
  o.first_height = 0.05;
  o.ratio = 2.0;
  Mesh out;
  LayerReport r;
  ASSERT_TRUE(insert_layers(m, bottom, o, nullptr, out, &r).ok());
  EXPECT_EQ(out.num_hexes(), 12 + 2 * 6);
  EXPECT_EQ(r.border_nodes, 10);
  EXPECT_NEAR(r.first_min, 0.05, 1e-12);
  EXPECT_NEAR(r.first_max, 0.05, 1e-12);
  expect_valid_conformal(out);
  for (Index i = m.nodes.size(); i < out.nodes.size(); ++i) {
    const Vec3 p = out.nodes.point(i);
    EXPECT_TRUE(std::abs(p.z() - 0.05) < 1e-12 || std::abs(p.z() - 0.15) < 1e-12) << p.transpose();
    EXPECT_GE(p.x(), -1e-12);
    EXPECT_LE(p.x(), 3 + 1e-12);
  }
}

TEST(Layers, AllSidesOfOneHexIsAPillow) {
  const Mesh m = test::grid_mesh(1, 1, 1);
  std::vector<HexSide> all;
  for (int s = 0; s < 6; ++s) all.push_back({0, s});
  Mesh out;
  LayerOptions o;  // one layer, 0.3 of the edge length
  LayerReport r;
  ASSERT_TRUE(insert_layers(m, all, o, nullptr, out, &r).ok());
  EXPECT_EQ(out.num_hexes(), 7);
  EXPECT_EQ(out.nodes.size(), 16);
  expect_valid_conformal(out);
  EXPECT_NEAR(r.first_min, 0.3, 1e-12);
  EXPECT_NEAR(hex_quality(out).volume, 1.0, 1e-12);
  // The inner hex is the cube [0.3, 0.7]^3.
  EXPECT_NEAR(hex_volume(out.hex_points(0)), 0.4 * 0.4 * 0.4, 1e-12);
}

// A boss on a base (two blocks): a 3 x 3 x 1 base and, on its middle hex, a 1 x 1 x 1 boss.
// Layers on the boss's four sides reach its foot, where the boundary turns concave: the sheet
// closes along the boss/base interface instead (one more pillow quad, the interface), the base
// keeps its nodes, and every hex is valid.
TEST(Layers, BossOnABaseClosesAlongTheInterface) {
  Mesh m = test::grid_mesh(3, 3, 2);
  std::vector<Hex> kept;
  std::vector<Index> block;
  for (Index h = 0; h < m.num_hexes(); ++h) {
    Vec3 c = Vec3::Zero();
    for (const Vec3& p : m.hex_points(h)) c += p / 8.0;
    if (c.z() > 1 && !(c.x() > 1 && c.x() < 2 && c.y() > 1 && c.y() < 2)) continue;
    kept.push_back(m.hexes[h]);
    block.push_back(c.z() > 1 ? 1 : 0);
  }
  m.hexes = kept;
  m.hex_block = block;
  m.blocks.resize(2);
  m.blocks[0].id = 1;
  m.blocks[1].id = 2;
  ASSERT_EQ(m.num_hexes(), 10);
  std::vector<HexSide> sides;
  const Index boss = 9;  // the last kept hex
  ASSERT_EQ(m.hex_block[boss], 1);
  for (int s : {0, 1, 2, 3}) sides.push_back({boss, s});
  LayerOptions o;
  o.count = 2;
  o.first_height = 0.05;
  o.ratio = 1.5;
  Mesh out;
  LayerReport r;
  ASSERT_TRUE(insert_layers(m, sides, o, nullptr, out, &r).ok());
  EXPECT_EQ(r.interface_quads, 1);
  EXPECT_EQ(r.pillow_quads, 5);
  EXPECT_EQ(out.num_hexes(), 10 + 2 * 5);
  EXPECT_EQ(r.border_nodes, 4);  // the top of the boss only: its foot is not a border any more
  for (Index h = 0; h < out.num_hexes(); ++h) ASSERT_TRUE(hex_valid_exact(out.hex_points(h))) << h;
  const ConformityReport c = check_conformity(out);  // (the grid's unused top nodes aside)
  EXPECT_EQ(c.nonmanifold_faces + c.orientation_mismatch + c.face_topology_mismatch +
                c.duplicate_nodes + c.duplicate_hexes, 0u);
  EXPECT_TRUE(check_watertight(out).ok());
  for (Index h = 0; h < 9; ++h)  // the base keeps its nodes
    for (Index v : m.hexes[h]) EXPECT_EQ(out.nodes.point(v), m.nodes.point(v)) << v;
  EXPECT_NEAR(r.first_min, 0.05, 1e-12);
  EXPECT_NEAR(r.first_max, 0.05, 1e-12);
}

TEST(Layers, BadInput) {
  const Mesh m = test::grid_mesh(2, 1, 1);
  Mesh out;
  LayerOptions o;
  EXPECT_EQ(insert_layers(m, {{0, 1}}, o, nullptr, out).code, StatusCode::kBadInput);  // interior
  EXPECT_EQ(insert_layers(m, {}, o, nullptr, out).code, StatusCode::kBadInput);
  o.count = 0;
  EXPECT_EQ(insert_layers(m, {{0, 3}}, o, nullptr, out).code, StatusCode::kBadInput);
}

}  // namespace
}  // namespace geode
