// See section_residual.h.
#include "mesher/volume/sweep/section_residual.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace geode::volume {

void SectionResidual::build(Index n, const std::vector<std::array<Index, 2>>& edges,
                            const std::vector<char>& fixed) {
  fixed_ = fixed;
  std::vector<Index> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](Index a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (const auto& e : edges)
    if (fixed[e[0]] && fixed[e[1]]) parent[find(e[0])] = find(e[1]);
  std::vector<Index> group(n, kNone);
  groups_.clear();
  group_edges_.clear();
  for (Index i = 0; i < n; ++i) {
    if (!fixed[i]) continue;
    Index& g = group[find(i)];
    if (g == kNone) {
      g = static_cast<Index>(groups_.size());
      groups_.emplace_back();
      group_edges_.emplace_back();
    }
    groups_[g].push_back(i);
  }
  for (const auto& e : edges)
    if (fixed[e[0]] && fixed[e[1]]) group_edges_[group[find(e[0])]].push_back(e);
}

namespace {

// The nearest point of the segment ab to p: its parameter in [0, 1].
double nearest_on_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double l2 = d.squaredNorm();
  return l2 > 0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
}

}  // namespace

std::vector<Vec3> SectionResidual::spread(const std::vector<Vec3>& pos,
                                          const std::vector<Vec3>& val) const {
  std::vector<Vec3> out = val;
  for (std::size_t i = 0; i < pos.size(); ++i) {
    if (fixed_[i]) continue;
    Vec3 num = Vec3::Zero();
    double den = 0.0;
    bool hit = false;
    for (std::size_t g = 0; g < groups_.size() && !hit; ++g) {
      double best = std::numeric_limits<double>::max();
      Vec3 u = Vec3::Zero();
      for (Index j : groups_[g]) {  // nodes (a group may have no edges)
        const double d2 = (pos[i] - pos[j]).squaredNorm();
        if (d2 < best) { best = d2; u = val[j]; }
      }
      for (const auto& e : group_edges_[g]) {
        const double t = nearest_on_segment(pos[i], pos[e[0]], pos[e[1]]);
        const double d2 = (pos[i] - ((1 - t) * pos[e[0]] + t * pos[e[1]])).squaredNorm();
        if (d2 < best) { best = d2; u = (1 - t) * val[e[0]] + t * val[e[1]]; }
      }
      if (best <= 0) { out[i] = u; hit = true; break; }
      const double w = 1.0 / std::sqrt(best);
      num += w * u;
      den += w;
    }
    if (!hit) out[i] = den > 0 ? Vec3(num / den) : Vec3(Vec3::Zero());
  }
  return out;
}

}  // namespace geode::volume
