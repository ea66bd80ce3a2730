#include "mesher/volume/sweep/lsq_projection.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

namespace geode {
namespace {

// A square loop of 8 boundary points in the plane z = 0 and interior points.
void square(std::vector<Vec3>& x, std::vector<std::array<Index, 2>>& edges) {
  x = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {2, 2, 0}, {1, 2, 0}, {0, 2, 0}, {0, 1, 0}};
  edges.clear();
  for (Index i = 0; i < 8; ++i) edges.push_back({i, (i + 1) % 8});
}

TEST(LsqProjection, RigidMotionIsExact) {
  std::vector<Vec3> x;
  std::vector<std::array<Index, 2>> edges;
  square(x, edges);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(1.1, Vec3(0.3, 1.0, 0.2).normalized()).toRotationMatrix();
  const Vec3 t(5, -2, 7);
  std::vector<Vec3> y;
  for (const Vec3& p : x) y.push_back(R * p + t);
  const volume::AffineFit f = volume::fit_affine(x, y, edges);
  EXPECT_LT(f.max_residual, 1e-12);
  const Vec3 inner(0.7, 1.3, 0.0);
  EXPECT_LT((volume::project_point(f, x, inner) - (R * inner + t)).norm(), 1e-12);
  // Off the plane too: the area vector pins the normal direction.
  const Vec3 above(1.0, 1.0, 0.5);
  EXPECT_LT((f(above) - (R * above + t)).norm(), 1e-12);
}

TEST(LsqProjection, ScaledSectionIsExact) {
  std::vector<Vec3> x;
  std::vector<std::array<Index, 2>> edges;
  square(x, edges);
  std::vector<Vec3> y;
  for (const Vec3& p : x) y.push_back(0.5 * p + Vec3(0, 0, 3));
  const volume::AffineFit f = volume::fit_affine(x, y, edges);
  EXPECT_LT(f.max_residual, 1e-12);
  EXPECT_LT((f(Vec3(1, 1, 0)) - Vec3(0.5, 0.5, 3)).norm(), 1e-12);
  EXPECT_GT(f.A.determinant(), 0.0);  // the mirror image would also fit the planar points
}

TEST(LsqProjection, NonAffineResidualReachesTheInterior) {
  std::vector<Vec3> x;
  std::vector<std::array<Index, 2>> edges;
  square(x, edges);
  std::vector<Vec3> y = x;
  y[5] += Vec3(0, 0.6, 0);  // one boundary node moves out: no affine map fits
  const volume::AffineFit f = volume::fit_affine(x, y, edges);
  EXPECT_GT(f.max_residual, 0.1);
  // At a boundary point the corrected projection is exact; near it, it moves with it.
  EXPECT_LT((volume::project_point(f, x, x[5]) - y[5]).norm(), 1e-12);
  const Vec3 near(1.0, 1.8, 0.0);
  EXPECT_GT(volume::project_point(f, x, near).y(), f(near).y());
}

}  // namespace
}  // namespace geode
