// See section_residual.h.
#include "mesher/volume/sweep/section_residual.h"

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
  for (Index i = 0; i < n; ++i) {
    if (!fixed[i]) continue;
    Index& g = group[find(i)];
    if (g == kNone) {
      g = static_cast<Index>(groups_.size());
      groups_.emplace_back();
    }
    groups_[g].push_back(i);
  }
}

std::vector<Vec3> SectionResidual::spread(const std::vector<Vec3>& pos,
                                          const std::vector<Vec3>& val) const {
  std::vector<Vec3> out = val;
  for (std::size_t i = 0; i < pos.size(); ++i) {
    if (fixed_[i]) continue;
    Vec3 num = Vec3::Zero();
    double den = 0.0;
    bool hit = false;
    for (const std::vector<Index>& g : groups_) {
      Vec3 gn = Vec3::Zero();
      double gd = 0.0, dmin = std::numeric_limits<double>::max();
      for (Index j : g) {
        const double d2 = (pos[i] - pos[j]).squaredNorm();
        if (d2 <= 0) { out[i] = val[j]; hit = true; break; }
        gn += val[j] / d2;
        gd += 1.0 / d2;
        dmin = std::min(dmin, d2);
      }
      if (hit) break;
      const double w = 1.0 / std::sqrt(dmin);
      num += w * gn / gd;
      den += w;
    }
    if (!hit) out[i] = den > 0 ? Vec3(num / den) : Vec3(Vec3::Zero());
  }
  return out;
}

}  // namespace geode::volume
