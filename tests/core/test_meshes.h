// Small meshes built inline for the core tests.
#pragma once
#include <random>

#include "mesher/core/hex_table.h"
#include "mesher/core/mesh.h"

namespace geode::test {

// An nx x ny x nz grid of unit cubes, node (i, j, k) at index i + (nx+1)(j + (ny+1) k); the
// interior nodes moved by up to `jitter` in each coordinate.
inline Mesh grid_mesh(int nx, int ny, int nz, double jitter = 0.0, unsigned seed = 1) {
  Mesh m;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-jitter, jitter);
  auto id = [&](int i, int j, int k) { return static_cast<Index>(i + (nx + 1) * (j + (ny + 1) * k)); };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        const bool inner = i > 0 && j > 0 && k > 0 && i < nx && j < ny && k < nz;
        Vec3 p(i, j, k);
        if (inner && jitter > 0) p += Vec3(d(rng), d(rng), d(rng));
        m.nodes.add(p);
      }
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        Hex h;
        for (int c = 0; c < 8; ++c)
          h[c] = id(i + kHexCornerRef[c][0], j + kHexCornerRef[c][1], k + kHexCornerRef[c][2]);
        m.hexes.push_back(h);
        m.hex_block.push_back(0);
      }
  return m;
}

}  // namespace geode::test
