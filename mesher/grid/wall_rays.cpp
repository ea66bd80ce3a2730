#include "mesher/grid/wall_rays.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <utility>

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
  const std::size_t ncell = static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2];
  std::vector<std::pair<Index, Index>> pairs;  // (cell, triangle)
  for (Index t = 0; t < static_cast<Index>(tris_.size()); ++t) {
    Vec3 a = pts_[tris_[t][0]], b = a;
    for (int k = 1; k < 3; ++k) { a = a.cwiseMin(pts_[tris_[t][k]]); b = b.cwiseMax(pts_[tris_[t][k]]); }
    std::array<int, 3> i0, i1;
    for (int d = 0; d < 3; ++d) {
      i0[d] = std::clamp(static_cast<int>(std::floor((a[d] - lo_[d]) / cell_)), 0, dims_[d] - 1);
      i1[d] = std::clamp(static_cast<int>(std::floor((b[d] - lo_[d]) / cell_)), 0, dims_[d] - 1);
    }
    for (int k = i0[2]; k <= i1[2]; ++k)
      for (int j = i0[1]; j <= i1[1]; ++j)
        for (int i = i0[0]; i <= i1[0]; ++i)
          pairs.push_back({static_cast<Index>(i + dims_[0] * (j + static_cast<Index>(dims_[1]) * k)), t});
  }
  std::sort(pairs.begin(), pairs.end());
  offsets_.assign(ncell + 1, 0);
  for (const auto& pr : pairs) ++offsets_[pr.first + 1];
  for (std::size_t c = 0; c < ncell; ++c) offsets_[c + 1] += offsets_[c];
  bucket_.reserve(pairs.size());
  for (const auto& pr : pairs) bucket_.push_back(pr.second);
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
