#include "mesher/surface/front_index.h"

#include <algorithm>
#include <cmath>

namespace geode::surface {

std::array<std::int64_t, 3> FrontIndex::cell_of(const Vec3& x) const {
  return {static_cast<std::int64_t>(std::floor(x.x() / cell_)),
          static_cast<std::int64_t>(std::floor(x.y() / cell_)),
          static_cast<std::int64_t>(std::floor(x.z() / cell_))};
}

// Spatial hashing of grid cells (Teschner et al., "Optimized spatial hashing for collision
// detection of deformable objects", VMV 2003: the three large primes), into a power-of-two table.
std::size_t FrontIndex::bucket_of(const std::array<std::int64_t, 3>& c) const {
  const std::uint64_t h = static_cast<std::uint64_t>(c[0]) * 73856093ULL ^
                          static_cast<std::uint64_t>(c[1]) * 19349663ULL ^
                          static_cast<std::uint64_t>(c[2]) * 83492791ULL;
  return static_cast<std::size_t>((h ^ (h >> 29)) & (bucket_start_.size() - 2));
}

void FrontIndex::build(const LocalMesh& lm, const std::vector<FrontLoop>& loops, double cell) {
  cell_ = cell > 0 && std::isfinite(cell) ? cell : 1.0;
  entries_.clear();
  max_edge_ = 0.0;
  for (Index l = 0; l < static_cast<Index>(loops.size()); ++l) {
    const FrontLoop& L = loops[l];
    for (Index k = 0; k < static_cast<Index>(L.size()); ++k) {
      entries_.push_back({l, k, L[k]});
      max_edge_ = std::max(max_edge_, (lm.p[L[(k + 1) % L.size()]] - lm.p[L[k]]).norm());
    }
  }
  const std::size_t n = entries_.size();
  std::size_t buckets = 16;
  while (buckets < 2 * n) buckets *= 2;
  bucket_start_.assign(buckets + 1, 0);  // size - 2 is the hash mask (bucket_of)
  cells_.resize(n);
  bucket_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    cells_[i] = cell_of(lm.p[entries_[i].node]);
    bucket_[i] = static_cast<Index>(bucket_of(cells_[i]));
    ++bucket_start_[bucket_[i] + 1];
  }
  for (std::size_t b = 0; b < buckets; ++b) bucket_start_[b + 1] += bucket_start_[b];
  items_.resize(n);
  fill_.assign(bucket_start_.begin(), bucket_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) items_[fill_[bucket_[i]]++] = static_cast<Index>(i);
}

void FrontIndex::query(const LocalMesh& lm, const Vec3& x, double radius,
                       std::vector<FrontEntry>& out) const {
  out.clear();
  if (entries_.empty() || !(radius >= 0)) return;
  const double r = radius * (1 + 1e-9) + 1e-300;
  const double r2 = r * r;
  const auto lo = cell_of(x - Vec3::Constant(r)), hi = cell_of(x + Vec3::Constant(r));
  double cells = 1;
  for (int d = 0; d < 3; ++d) cells *= static_cast<double>(hi[d] - lo[d] + 1);
  if (cells >= static_cast<double>(entries_.size())) {
    for (const FrontEntry& e : entries_)
      if ((lm.p[e.node] - x).squaredNorm() <= r2) out.push_back(e);
    return;  // already in (loop, position) order
  }
  std::vector<Index>& hits = hits_;
  hits.clear();
  std::array<std::int64_t, 3> c;
  for (c[0] = lo[0]; c[0] <= hi[0]; ++c[0])
    for (c[1] = lo[1]; c[1] <= hi[1]; ++c[1])
      for (c[2] = lo[2]; c[2] <= hi[2]; ++c[2]) {
        const std::size_t b = bucket_of(c);
        for (Index j = bucket_start_[b]; j < bucket_start_[b + 1]; ++j) {
          const Index i = items_[j];
          // Another cell hashed into this bucket is visited on its own turn (or is outside).
          const auto& ci = cells_[i];
          if (ci[0] != c[0] || ci[1] != c[1] || ci[2] != c[2] ||
              (lm.p[entries_[i].node] - x).squaredNorm() > r2)
            continue;
          hits.push_back(i);
        }
      }
  std::sort(hits.begin(), hits.end());  // entries_ is in (loop, position) order
  for (Index i : hits) out.push_back(entries_[i]);
}

}  // namespace geode::surface
