// See merge_volumes.h.
#include "mesher/volume/geode/merge_volumes.h"

#include <cmath>
#include <unordered_map>

namespace geode {
namespace {

struct CellHash {
  std::size_t operator()(const std::array<long long, 3>& c) const {
    std::uint64_t h = 1469598103934665603ull;
    for (long long v : c) h = (h ^ static_cast<std::uint64_t>(v)) * 1099511628211ull;
    return static_cast<std::size_t>(h);
  }
};

}  // namespace

void append_volume_mesh(Mesh& out, const Mesh& part, double tol) {
  using Cell = std::array<long long, 3>;
  std::unordered_map<Cell, std::vector<Index>, CellHash> grid;
  auto cell = [&](const Vec3& p) {
    return Cell{std::llround(std::floor(p.x() / tol)), std::llround(std::floor(p.y() / tol)),
                std::llround(std::floor(p.z() / tol))};
  };
  auto on_cad = [](OwnerDim d) { return d == OwnerDim::kVertex || d == OwnerDim::kCurve || d == OwnerDim::kSurface; };
  if (tol > 0)
    for (Index n = 0; n < out.nodes.size(); ++n)
      if (on_cad(out.nodes.owner_dim[n])) grid[cell(out.nodes.point(n))].push_back(n);
  std::vector<Index> map(part.nodes.size(), kNone);
  for (Index n = 0; n < part.nodes.size(); ++n) {
    const Vec3 p = part.nodes.point(n);
    if (tol > 0 && on_cad(part.nodes.owner_dim[n])) {
      const Cell c = cell(p);
      for (int dx = -1; dx <= 1 && map[n] == kNone; ++dx)
        for (int dy = -1; dy <= 1 && map[n] == kNone; ++dy)
          for (int dz = -1; dz <= 1 && map[n] == kNone; ++dz) {
            auto it = grid.find({c[0] + dx, c[1] + dy, c[2] + dz});
            if (it == grid.end()) continue;
            for (Index m : it->second)
              if ((out.nodes.point(m) - p).cwiseAbs().maxCoeff() <= tol) { map[n] = m; break; }
          }
    }
    if (map[n] == kNone) map[n] = out.nodes.add(p, part.nodes.owner(n));
  }
  const Index hex0 = out.num_hexes();
  const Index block0 = static_cast<Index>(out.blocks.size());
  for (Index h = 0; h < part.num_hexes(); ++h) {
    Hex g;
    for (int k = 0; k < 8; ++k) g[k] = map[part.hexes[h][k]];
    out.hexes.push_back(g);
    out.hex_block.push_back(block0 + part.hex_block[h]);
  }
  for (Block b : part.blocks) {
    b.id = static_cast<Index>(out.blocks.size()) + 1;
    out.blocks.push_back(b);
  }
  for (SideSet s : part.side_sets) {
    s.id = static_cast<Index>(out.side_sets.size()) + 1;
    for (Index& h : s.hex) h += hex0;
    out.side_sets.push_back(std::move(s));
  }
}

}  // namespace geode
