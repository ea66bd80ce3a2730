#include "mesher/grid/wall_rays.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <utility>

#include "mesher/grid/cut_surface.h"

namespace geode {

WallRays::WallRays(const std::vector<Vec3>& points, const std::vector<std::array<Index, 3>>& triangles,
                   double cell)
    : pts_(points), tris_(triangles) {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max()), hi = -lo;
  for (const Vec3& p : pts_) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
  if (pts_.empty()) lo = hi = Vec3::Zero();
  lo_ = lo;
  // At most 128 cells an axis: the cell grows for a coarse call on a large part.
  cell_ = std::max({cell, 1e-300, (hi - lo).maxCoeff() / 128});
  for (int a = 0; a < 3; ++a) dims_[a] = std::max(1, static_cast<int>(std::ceil((hi[a] - lo[a]) / cell_)));
  TriangleBuckets tb = bucket_triangles(pts_, tris_, lo_, Vec3::Constant(cell_), dims_);
  offsets_ = std::move(tb.offsets);
  bucket_ = std::move(tb.tris);
}

double WallRays::exit_distance(const Vec3& x, const Vec3& dir, double max_len) const {
  double best = std::numeric_limits<double>::infinity();
  if (tris_.empty() || !(max_len > 0)) return best;
  const Vec3 y = x + max_len * dir;
  std::array<int, 3> i0, i1;
  for (int d = 0; d < 3; ++d) {
    i0[d] = std::clamp(static_cast<int>(std::floor((std::min(x[d], y[d]) - lo_[d]) / cell_)), 0, dims_[d] - 1);
    i1[d] = std::clamp(static_cast<int>(std::floor((std::max(x[d], y[d]) - lo_[d]) / cell_)), 0, dims_[d] - 1);
  }
  const double eps = 1e-9 * max_len;
  for (int k = i0[2]; k <= i1[2]; ++k)
    for (int j = i0[1]; j <= i1[1]; ++j)
      for (int i = i0[0]; i <= i1[0]; ++i) {
        const Index c = i + dims_[0] * (j + static_cast<Index>(dims_[1]) * k);
        for (Index q = offsets_[c]; q < offsets_[c + 1]; ++q) {
          const auto& t = tris_[bucket_[q]];
          const Vec3 &a = pts_[t[0]], e1 = pts_[t[1]] - a, e2 = pts_[t[2]] - a;
          if (e1.cross(e2).dot(dir) <= 0) continue;  // entered, not left
          const Vec3 p = dir.cross(e2);
          const double det = e1.dot(p);
          if (det == 0) continue;
          const Vec3 s = x - a;
          const double u = s.dot(p) / det;
          if (u < 0 || u > 1) continue;
          const Vec3 qv = s.cross(e1);
          const double v = dir.dot(qv) / det;
          if (v < 0 || u + v > 1) continue;
          const double tt = e2.dot(qv) / det;
          if (tt > eps && tt <= max_len) best = std::min(best, tt);
        }
      }
  return best;
}

}  // namespace geode
