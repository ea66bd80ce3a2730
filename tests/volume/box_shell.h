// A box shell of necklace hexes for the necklace and transition-template tests.
#pragma once
#include <array>
#include <map>
#include <vector>

#include "mesher/volume/geode/necklace.h"

namespace geode {

// The shell around the void [1,2]^3 out to the box scaled by `outer` about its centre (3: [0,3]^3),
// m x m quads per box face; the necklace hex of each void quad has its top (side 5) on the void.
inline Mesh box_shell(int m, std::vector<NecklaceHex>& necklace, double outer = 3.0) {
  Mesh mesh;
  std::map<std::array<int, 3>, Index> inner, outer_nodes;
  const Vec3 c(1.5, 1.5, 1.5);
  auto node = [&](std::map<std::array<int, 3>, Index>& set, std::array<int, 3> ijk, double s) {
    auto it = set.find(ijk);
    if (it != set.end()) return it->second;
    const Vec3 p = Vec3(1 + double(ijk[0]) / m, 1 + double(ijk[1]) / m, 1 + double(ijk[2]) / m);
    return set[ijk] = mesh.nodes.add(c + s * (p - c));
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side <= m; side += m)
      for (int a = 0; a < m; ++a)
        for (int b = 0; b < m; ++b) {
          std::array<std::array<int, 3>, 4> q;
          const int u = (axis + 1) % 3, v = (axis + 2) % 3;
          const int du[4] = {0, 1, 1, 0}, dv[4] = {0, 0, 1, 1};
          for (int k = 0; k < 4; ++k) {
            q[k][axis] = side;
            q[k][u] = a + du[k];
            q[k][v] = b + dv[k];
          }
          // (u, v, axis) is right-handed: the quad's normal is +axis; the void is at -axis when
          // side == m, so reverse there to face the void.
          if (side == m) std::swap(q[1], q[3]);
          Hex h;
          for (int k = 0; k < 4; ++k) {
            h[k] = node(outer_nodes, q[k], outer);
            h[4 + k] = node(inner, q[k], 1.0);
          }
          necklace.push_back({mesh.num_hexes(), 5, -1});
          mesh.hexes.push_back(h);
          mesh.hex_block.push_back(0);
        }
  return mesh;
}

}  // namespace geode
