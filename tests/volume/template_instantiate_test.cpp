// Instantiation of a canonical template into a host hex. The transition template's connectivity is
// not derived yet (template.h); the 2x2x2 dicing stands in for it here.
#include "mesher/volume/geode/template_instantiate.h"

#include <gtest/gtest.h>

#include <random>

#include "mesher/core/hex_table.h"
#include "mesher/core/quality.h"
#include "tests/volume/dicing_template.h"

namespace geode {
namespace {

std::array<Vec3, 8> unit_cube() {
  std::array<Vec3, 8> h;
  for (int c = 0; c < 8; ++c) h[c] = Vec3(kHexCornerRef[c][0], kHexCornerRef[c][1], kHexCornerRef[c][2]);
  return h;
}

TEST(TemplateInstantiate, DistortedHostKeepsNodesOnTheirEntities) {
  // Issue 4's moderately distorted hex: the top face scaled by 0.8 about its centre, sheared 0.2.
  std::array<Vec3, 8> h = unit_cube();
  for (int c = 4; c < 8; ++c) h[c] = Vec3(0.5, 0.5, 1) + 0.8 * (h[c] - Vec3(0.5, 0.5, 1)) + Vec3(0.2, 0, 0);
  const CanonicalTemplate t = dicing2();
  const InstantiateResult r = instantiate_template(h, t);
  EXPECT_GE(r.min_sj, r.mapped_min_sj);
  EXPECT_GT(r.min_sj, 0.0);
  EXPECT_EQ(r.points[0], h[0]);  // corners stay
  EXPECT_EQ(r.points[26], h[6]);
  // Face-centre node of side 1 (x = 1 in the canonical cube: point 14) stays on the host face.
  std::array<Vec3, 4> q;
  for (int k = 0; k < 4; ++k) q[k] = h[kHexFaces[1][k]];
  EXPECT_LT((project_to_bilinear(q, r.points[14]) - r.points[14]).norm(), 1e-9);
  // Edge midpoint 1 (on the edge 0-1) stays on that straight edge.
  const Vec3 d = (h[1] - h[0]).normalized();
  EXPECT_LT(((r.points[1] - h[0]) - (r.points[1] - h[0]).dot(d) * d).norm(), 1e-12);
}

TEST(TemplateInstantiate, SideProjectorIsHonoured) {
  InstantiateOptions opt;
  opt.side_projector[5] = [](const Vec3& p) -> Vec3 { return {p.x(), p.y(), 1.0 + 0.05 * p.x()}; };
  const InstantiateResult r = instantiate_template(unit_cube(), dicing2(), opt);
  for (int i = 18; i < 27; ++i)
    if (i != 18 && i != 20 && i != 24 && i != 26 && i % 3 == 1 && (i / 3) % 3 == 1)
    {
      EXPECT_NEAR(r.points[i].z(), 1.0 + 0.05 * r.points[i].x(), 1e-12);  // top-centre node
    }
}

TEST(TemplateInstantiate, RandomHostsNeverGetWorse) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  const CanonicalTemplate t = dicing2();
  for (int trial = 0; trial < 300; ++trial) {
    std::array<Vec3, 8> h = unit_cube();
    for (Vec3& p : h) p += Vec3(u(rng), u(rng), u(rng));
    const InstantiateResult r = instantiate_template(h, t);
    ASSERT_GE(r.min_sj, r.mapped_min_sj) << trial;
  }
}

}  // namespace
}  // namespace geode
