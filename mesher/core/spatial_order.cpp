// See spatial_order.h.
#include "mesher/core/spatial_order.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace geode {
namespace {

// The 21 low bits of x spread to every third bit (bit i to bit 3 i).
std::uint64_t spread3(std::uint64_t x) {
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffULL;
  x = (x | x << 16) & 0x1f0000ff0000ffULL;
  x = (x | x << 8) & 0x100f00f00f00f00fULL;
  x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
  x = (x | x << 2) & 0x1249249249249249ULL;
  return x;
}

}  // namespace

std::vector<Index> morton_order(const std::vector<Vec3>& points) {
  const std::size_t n = points.size();
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const Vec3& p : points) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
  const double extent = n ? (hi - lo).maxCoeff() : 0.0;
  const double scale = extent > 0.0 ? double((1 << 21) - 1) / extent : 0.0;
  std::vector<std::pair<std::uint64_t, Index>> keys(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t code = 0;
    for (int a = 0; a < 3; ++a) {
      const double q = std::floor((points[i][a] - lo[a]) * scale);
      const std::uint64_t c = q > 0.0 ? static_cast<std::uint64_t>(std::min(q, double((1 << 21) - 1))) : 0;
      code |= spread3(c) << a;
    }
    keys[i] = {code, static_cast<Index>(i)};
  }
  std::sort(keys.begin(), keys.end());
  std::vector<Index> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = keys[i].second;
  return order;
}

}  // namespace geode
