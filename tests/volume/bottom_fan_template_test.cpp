// The embedded bottom-fan transition template: the checker of template.h passes (26 hexes, 48
// nodes, the prescribed boundary, every hex valid by the exact test), and two necklace hosts
// sharing a side get the same nodes on it (conformal), whatever their diagonals.
#include "mesher/volume/geode/bottom_fan_template.h"

#include <gtest/gtest.h>

#include "mesher/core/quality.h"
#include "mesher/core/validate.h"
#include "mesher/volume/geode/necklace.h"
#include "mesher/volume/geode/template.h"

namespace geode {
namespace {

TEST(BottomFanTemplate, PassesTheTemplateChecker) {
  const CanonicalTemplate t = bottom_fan_template();
  ASSERT_EQ(t.points.size(), 48u);
  ASSERT_EQ(t.hexes.size(), 26u);
  const TemplateReport r = check_transition_template(t.points, t.hexes, 0);
  EXPECT_TRUE(r.ok()) << r.problem;
  EXPECT_TRUE(r.all_valid_exact);
  EXPECT_NEAR(r.volume, 1.0, 1e-9);
  EXPECT_GT(r.min_scaled_jacobian, 0.34);
  EXPECT_EQ(r.edges, 114);
  EXPECT_EQ(r.faces, 93);
}

TEST(BottomFanTemplate, NeighbouringHostsWithEitherDiagonalAreConformal) {
  // Two unit hosts side by side along x; each diagonal combination.
  for (int da : {4, 5})
    for (int db : {4, 5}) {
      Mesh host;
      for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 2; ++j)
          for (int i = 0; i < 3; ++i) host.nodes.add({double(i), double(j), double(k)});
      auto id = [](int i, int j, int k) { return i + 3 * j + 6 * k; };
      for (int i = 0; i < 2; ++i)
        host.hexes.push_back({id(i, 0, 0), id(i + 1, 0, 0), id(i + 1, 1, 0), id(i, 1, 0),
                              id(i, 0, 1), id(i + 1, 0, 1), id(i + 1, 1, 1), id(i, 1, 1)});
      std::vector<NecklaceHex> n = {{0, 5, da}, {1, 5, db}};
      NecklaceResult out;
      ASSERT_TRUE(fill_necklace(host, n, bottom_fan_template(), out).ok());
      EXPECT_EQ(out.mesh.num_hexes(), 52);
      EXPECT_EQ(out.mesh.nodes.size(), 48 * 2 - 9) << da << " " << db;  // the shared side once
      const ConformityReport c = check_conformity(out.mesh);
      EXPECT_TRUE(c.ok()) << da << " " << db;
      for (Index h = 0; h < out.mesh.num_hexes(); ++h)
        EXPECT_TRUE(hex_valid_exact(out.mesh.hex_points(h)));
    }
}

}  // namespace
}  // namespace geode
