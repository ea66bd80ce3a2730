// The boundary quad mesh of an axis-aligned box [0,a]x[0,b]x[0,c] with nx x ny x nz cells per
// direction, quads counter-clockwise about the outward normal, quad_face 0..5 (x=0, x=a, y=0,
// y=b, z=0, z=a), node owners by dimension (vertex, curve, face; ids are not CAD ids).
#pragma once
#include <map>

#include "mesher/core/mesh.h"

namespace geode::test {

inline Mesh box_surface(double a, double b, double c, int nx, int ny, int nz) {
  Mesh m;
  std::map<std::array<int, 3>, Index> id;
  const int n[3] = {nx, ny, nz};
  const double L[3] = {a, b, c};
  auto node = [&](std::array<int, 3> g) {
    auto it = id.find(g);
    if (it != id.end()) return it->second;
    int on = 0;
    for (int k = 0; k < 3; ++k) on += (g[k] == 0 || g[k] == n[k]);
    const OwnerDim d = on == 3 ? OwnerDim::kVertex : on == 2 ? OwnerDim::kCurve : OwnerDim::kSurface;
    const Index i = m.nodes.add({L[0] * g[0] / n[0], L[1] * g[1] / n[1], L[2] * g[2] / n[2]}, {d, 0, 0, 0});
    return id[g] = i;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      for (int i = 0; i < n[u]; ++i)
        for (int j = 0; j < n[v]; ++j) {
          std::array<std::array<int, 3>, 4> g;
          const int du[4] = {0, 1, 1, 0}, dv[4] = {0, 0, 1, 1};
          for (int k = 0; k < 4; ++k) {
            g[k][axis] = side ? n[axis] : 0;
            g[k][u] = i + du[k];
            g[k][v] = j + dv[k];
          }
          Quad q{node(g[0]), node(g[1]), node(g[2]), node(g[3])};
          // (u, v, axis) is right-handed: counter-clockwise in (u, v) has normal +axis.
          if (!side) std::swap(q[1], q[3]);
          m.quads.push_back(q);
          m.quad_face.push_back(2 * axis + side);
        }
    }
  return m;
}

}  // namespace geode::test
