#include "mesher/sheet/dice.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "mesher/core/quality.h"
#include "mesher/core/validate.h"
#include "tests/sheet/sheet_meshes.h"

namespace geode {
namespace {

void expect_valid_conformal(const Mesh& m) {
  for (Index h = 0; h < m.num_hexes(); ++h) ASSERT_TRUE(hex_valid_exact(m.hex_points(h))) << h;
  const ConformityReport c = check_conformity(m);
  EXPECT_TRUE(c.ok()) << "nonmanifold " << c.nonmanifold_faces << " orient "
                      << c.orientation_mismatch << " dup nodes " << c.duplicate_nodes
                      << " unused " << c.unused_nodes;
  EXPECT_TRUE(check_watertight(m).ok());
}

TEST(Dice, AllSheetsByTwoAndThree) {
  const Mesh m = test::grid_mesh(3, 2, 2, 0.2);
  for (int n : {2, 3}) {
    Mesh out;
    DiceOptions o;
    o.copies = n;
    ASSERT_TRUE(dice(m, o, nullptr, out).ok());
    EXPECT_EQ(out.num_hexes(), n * n * n * m.num_hexes());
    EXPECT_EQ(out.nodes.size(), (3 * n + 1) * (2 * n + 1) * (2 * n + 1));
    expect_valid_conformal(out);
    EXPECT_NEAR(hex_quality(out).volume, hex_quality(m).volume, 1e-9);
  }
}

TEST(Dice, OneSheetByThree) {
  const Mesh m = test::grid_mesh(3, 3, 3, 0.15);
  const SheetSet s = extract_sheets(m);
  for (Index sheet : {Index(0), Index(4), Index(8)}) {
    Mesh out;
    DiceOptions o;
    o.copies = 3;
    o.sheets = {sheet};
    ASSERT_TRUE(dice(m, o, nullptr, out).ok());
    const Index k = s.size(sheet);
    EXPECT_EQ(out.num_hexes(), m.num_hexes() - k + 3 * k);
    expect_valid_conformal(out);
    // Dicing again the same sheet set: the diced sheet is now 3 sheets.
    EXPECT_EQ(extract_sheets(out).num_sheets(), s.num_sheets() + 2);
  }
  Mesh out;
  DiceOptions bad;
  bad.sheets = {99};
  EXPECT_EQ(dice(m, bad, nullptr, out).code, StatusCode::kBadInput);
}

TEST(Dice, GradedCutsAlongOneSheet) {
  const Mesh m = test::grid_mesh(1, 1, 2);  // z = 0, 1, 2
  const SheetSet s = extract_sheets(m);
  DiceOptions o;
  o.copies = 3;
  o.sheets = {s.hex_sheet[2]};  // the z sheet of hex 0
  o.cuts = {0.1, 0.4};
  Mesh out;
  ASSERT_TRUE(dice(m, o, nullptr, out).ok());
  EXPECT_EQ(out.num_hexes(), 1 + 3);  // the sheet is hex 0 alone; hex 1 is not crossed along z
  EXPECT_EQ(out.nodes.size(), m.nodes.size() + 4 * 2);
  expect_valid_conformal(out);
  std::vector<long> z;
  for (Index i = m.nodes.size(); i < out.nodes.size(); ++i) z.push_back(std::lround(out.nodes.z[i] * 100));
  std::sort(z.begin(), z.end());
  EXPECT_EQ(z.front(), 10);
  EXPECT_EQ(z.back(), 40);
  o.cuts = {0.5, 0.4};
  EXPECT_EQ(dice(m, o, nullptr, out).code, StatusCode::kBadInput);
  o.cuts = {0.5};
  EXPECT_EQ(dice(m, o, nullptr, out).code, StatusCode::kBadInput);
}

TEST(Dice, SelfIntersectingSheet) {
  const Mesh m = test::twisted_ring(8);
  const SheetSet s = extract_sheets(m);
  const Index si = self_intersecting_sheets(s)[0];
  Mesh out;
  DiceOptions o;
  o.copies = 2;
  o.sheets = {si};
  ASSERT_TRUE(dice(m, o, nullptr, out).ok());
  EXPECT_EQ(out.num_hexes(), 4 * m.num_hexes());  // each hex crossed twice: split along 2 axes
  expect_valid_conformal(out);
}

TEST(Dice, OwnersOnTheBoxBoundary) {
  Mesh m = test::grid_mesh(2, 2, 3, 0.1);
  const test::AnalyticCad cad = test::make_box(2, 2, 3);
  test::own_by_box(m, cad, 2, 2, 3);
  ASSERT_TRUE(check_cad(m, cad).ok());
  for (int n : {2, 3}) {
    Mesh out;
    DiceOptions o;
    o.copies = n;
    DiceReport r;
    ASSERT_TRUE(dice(m, o, &cad, out, {}, &r).ok());
    EXPECT_EQ(out.num_hexes(), n * n * n * m.num_hexes());
    EXPECT_GT(r.projected, 0);
    EXPECT_EQ(r.projection_failures, 0);
    const CadCheckReport c = check_cad(out, cad);
    EXPECT_TRUE(c.ok()) << c.off_owner;
    EXPECT_LT(c.max_distance, 1e-9);
    Index boundary = 0, curve = 0;
    for (Index i = 0; i < out.nodes.size(); ++i) {
      const Vec3 p = out.nodes.point(i);
      int ext = 0;
      for (int a = 0; a < 3; ++a) {
        const double L = a == 2 ? 3 : 2;
        if (std::abs(p[a]) < 1e-12 || std::abs(p[a] - L) < 1e-12) ++ext;
      }
      const OwnerDim d = out.nodes.owner_dim[i];
      if (ext == 1) { ++boundary; EXPECT_EQ(d, OwnerDim::kSurface) << i; }
      if (ext == 2) { ++curve; EXPECT_EQ(d, OwnerDim::kCurve) << i; }
      if (ext == 0) { EXPECT_EQ(d, OwnerDim::kVolume) << i; }
    }
    EXPECT_GT(boundary, 0);
    EXPECT_GT(curve, 0);
    expect_valid_conformal(out);
  }
}

TEST(Dice, DeterministicAcrossThreads) {
  const Mesh m = test::grid_mesh(6, 5, 4, 0.2);
  Mesh a, b;
  DiceOptions o;
  o.copies = 3;
  Context c1, c2;
  c1.threads = 1;
  c2.threads = 2;
  ASSERT_TRUE(dice(m, o, nullptr, a, c1).ok());
  ASSERT_TRUE(dice(m, o, nullptr, b, c2).ok());
  EXPECT_EQ(a.hexes, b.hexes);
  EXPECT_EQ(a.nodes.x, b.nodes.x);
  EXPECT_EQ(a.nodes.y, b.nodes.y);
  EXPECT_EQ(a.nodes.z, b.nodes.z);
  EXPECT_EQ(a.nodes.owner_dim, b.nodes.owner_dim);
}

TEST(Dice, SideSetsAndQuadsFollow) {
  Mesh m = test::grid_mesh(2, 1, 1);
  SideSet ss;
  ss.id = 1;
  ss.hex = {0, 1};
  ss.side = {4, 4};  // z = 0
  m.side_sets.push_back(ss);
  m.quads.push_back({m.hexes[0][0], m.hexes[0][3], m.hexes[0][2], m.hexes[0][1]});
  m.quad_face.push_back(7);
  Mesh out;
  DiceOptions o;
  o.copies = 3;
  ASSERT_TRUE(dice(m, o, nullptr, out).ok());
  ASSERT_EQ(out.side_sets[0].hex.size(), 18u);
  for (std::size_t i = 0; i < 18; ++i) {
    const Hex& h = out.hexes[out.side_sets[0].hex[i]];
    for (int c : kHexFaces[4]) EXPECT_NEAR(out.nodes.z[h[c]], 0.0, 1e-12);
  }
  ASSERT_EQ(out.quads.size(), 9u);
  const QuadQuality qq = quad_quality(out);
  EXPECT_NEAR(qq.area, 1.0, 1e-12);
  EXPECT_EQ(qq.inverted, 0u);
  EXPECT_EQ(out.quad_face[0], 7);
}

}  // namespace
}  // namespace geode
