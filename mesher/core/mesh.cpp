#include "mesher/core/mesh.h"

namespace geode {

Index Nodes::add(const Vec3& p, const Owner& o) {
  x.push_back(p.x()); y.push_back(p.y()); z.push_back(p.z());
  owner_dim.push_back(o.dim); owner_id.push_back(o.id); u.push_back(o.u); v.push_back(o.v);
  return size() - 1;
}

void Nodes::reserve(std::size_t n) {
  x.reserve(n); y.reserve(n); z.reserve(n);
  owner_dim.reserve(n); owner_id.reserve(n); u.reserve(n); v.reserve(n);
}

void Nodes::resize(std::size_t n) {
  x.resize(n); y.resize(n); z.resize(n);
  owner_dim.resize(n, OwnerDim::kNone); owner_id.resize(n, kNone); u.resize(n); v.resize(n);
}

std::array<Vec3, 8> Mesh::hex_points(Index h) const {
  std::array<Vec3, 8> p;
  for (int k = 0; k < 8; ++k) p[k] = nodes.point(hexes[h][k]);
  return p;
}

std::array<Vec3, 4> Mesh::quad_points(Index q) const {
  std::array<Vec3, 4> p;
  for (int k = 0; k < 4; ++k) p[k] = nodes.point(quads[q][k]);
  return p;
}

}  // namespace geode
