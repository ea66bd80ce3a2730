// Tests of the necklace maps (necklace.h necklace_point, best_necklace_map): corners, the flat void-side triangles on
// the top, and the trilinear map on the sides, where neighbouring necklace hexes meet.
#include <gtest/gtest.h>

#include "mesher/volume/geode/necklace.h"
#include "mesher/volume/geode/template.h"
#include "mesher/volume/geode/trilinear.h"

namespace geode {
namespace {

// A unit-ish hex with a non-parallelogram bottom and a warped top (corner 6 raised).
std::array<Vec3, 8> warped() {
  return {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1.2, 0.9, 0), Vec3(0, 1, 0),
          Vec3(0, 0, 0.3), Vec3(1, 0, 0.25), Vec3(1.2, 0.9, 0.6), Vec3(0, 1, 0.3)};
}

TEST(NecklacePoint, CornersTopTrianglesAndSides) {
  const auto c = warped();
  for (int k = 0; k < 8; ++k) {
    const auto& r = kHexCornerRef[k];
    EXPECT_NEAR((necklace_point(c, Vec3(r[0], r[1], r[2])) - c[k]).norm(), 0, 1e-14) << k;
  }
  // The top centre is the middle of the 4-6 diagonal, not the mean of the four top corners.
  EXPECT_NEAR((necklace_point(c, {0.5, 0.5, 1}) - 0.5 * (c[4] + c[6])).norm(), 0, 1e-14);
  // Triangle centres on the top are the centroids of (4, 5, 6) and (4, 6, 7).
  EXPECT_NEAR((necklace_point(c, {2.0 / 3, 1.0 / 3, 1}) - (c[4] + c[5] + c[6]) / 3).norm(), 0, 1e-14);
  EXPECT_NEAR((necklace_point(c, {1.0 / 3, 2.0 / 3, 1}) - (c[4] + c[6] + c[7]) / 3).norm(), 0, 1e-14);
  // On the four sides and the bottom it is the trilinear map (the top's edges are straight).
  for (double s : {0.0, 0.3, 1.0})
    for (double t : {0.0, 0.45, 1.0}) {
      for (const Vec3& p : {Vec3(0, s, t), Vec3(1, s, t), Vec3(s, 0, t), Vec3(s, 1, t), Vec3(s, t, 0)})
        EXPECT_NEAR((necklace_point(c, p) - trilinear_point(c, p)).norm(), 0, 1e-14)
            << p.transpose();
    }
  // Template top points sit where the tet dicing puts them.
  EXPECT_EQ(template_top_parents({0.5, 0.5, 1}), (std::vector<int>{4, 6}));
  EXPECT_EQ(template_top_parents({0.5, 0, 1}), (std::vector<int>{4, 5}));
  EXPECT_TRUE(template_top_parents({0.5, 0.5, 0.5}).empty());
}

// best_necklace_map: on a box both maps place the template alike (a tie: the flat top); on a
// warped hex the map chosen fits at least as well as either, and its fit is the one reported.
TEST(NecklacePoint, BestMapIsTheBetterFit) {
  const CanonicalTemplate templ = transition_template(0);
  std::array<int, 8> frame;
  ASSERT_TRUE(necklace_frame(5, 4, frame));
  std::array<Vec3, 8> box;
  for (int k = 0; k < 8; ++k)
    box[k] = Vec3(2.0 * kHexCornerRef[k][0], kHexCornerRef[k][1], 0.5 * kHexCornerRef[k][2]);
  TemplateFit fit;
  EXPECT_EQ(best_necklace_map(box, frame, templ, &fit), NecklaceMap::kFlatTop);
  EXPECT_EQ(fit.invalid, 0);
  EXPECT_GT(fit.min_sj, 0.0);
  for (double lift : {0.05, 0.3, 0.6}) {
    auto c = warped();
    c[6].z() += lift;
    const TemplateFit flat = template_fit(map_template(c, frame, templ), templ);
    const TemplateFit tri = template_fit(map_template(c, frame, templ, NecklaceMap::kTrilinear), templ);
    const NecklaceMap m = best_necklace_map(c, frame, templ, &fit);
    const TemplateFit& want = m == NecklaceMap::kFlatTop ? flat : tri;
    EXPECT_EQ(fit.invalid, want.invalid);
    EXPECT_DOUBLE_EQ(fit.min_sj, want.min_sj);
    EXPECT_LE(fit.invalid, std::min(flat.invalid, tri.invalid));
    if (fit.invalid == flat.invalid && fit.invalid == tri.invalid)
      EXPECT_GE(fit.min_sj, std::max(flat.min_sj, tri.min_sj) - 1e-9);
  }
}

// fill_necklace places each hex's template by the map best_necklace_map picks, or by the flat top
// everywhere when best_fit_map is false (the retry of `geode mesh`); on warped hosts where the
// trilinear map fits better the two fills differ, and only inside the hex (the sides agree).
TEST(NecklacePoint, FillUsesTheMapAsked) {
  const CanonicalTemplate templ = transition_template(0);
  std::array<int, 8> frame;
  ASSERT_TRUE(necklace_frame(5, 4, frame));
  int trilinear_cases = 0;
  for (double lift : {0.05, 0.3, 0.6, 0.9}) {
    auto c = warped();
    c[6].z() += lift;
    Mesh host;
    Hex h;
    for (int k = 0; k < 8; ++k) h[k] = host.nodes.add(c[k]);
    host.hexes.push_back(h);
    host.hex_block.push_back(0);
    const std::vector<NecklaceHex> nk{{0, 5, 4}};
    const NecklaceMap m = best_necklace_map(c, frame, templ);
    trilinear_cases += m == NecklaceMap::kTrilinear;
    std::array<Vec3, 8> corners;
    for (int k = 0; k < 8; ++k) corners[k] = c[frame[k]];
    for (bool best : {true, false}) {
      NecklaceResult r;
      ASSERT_TRUE(fill_necklace(host, nk, templ, r, best).ok());
      ASSERT_EQ(r.template_nodes.size(), templ.points.size());
      EXPECT_EQ(r.trilinear_hexes, best && m == NecklaceMap::kTrilinear ? 1 : 0);
      const NecklaceMap used = best ? m : NecklaceMap::kFlatTop;
      for (size_t i = 0; i < templ.points.size(); ++i) {
        const Vec3 want = necklace_map_point(used, corners, templ.points[i]);
        EXPECT_NEAR((r.mesh.nodes.point(r.template_nodes[i]) - want).norm(), 0, 1e-14) << lift << " " << i;
      }
    }
  }
  EXPECT_GT(trilinear_cases, 0);  // the test would otherwise not tell the two fills apart
}

}  // namespace
}  // namespace geode
