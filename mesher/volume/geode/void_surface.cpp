// See void_surface.h.
#include "mesher/volume/geode/void_surface.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "mesher/core/hex_table.h"

namespace geode {

double triangle_min_angle(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 p[3] = {a, b, c};
  double mn = M_PI;
  for (int k = 0; k < 3; ++k) {
    const Vec3 u = p[(k + 1) % 3] - p[k], v = p[(k + 2) % 3] - p[k];
    const double s = u.cross(v).norm();
    if (!(s > 0)) return 0.0;
    mn = std::min(mn, std::atan2(s, u.dot(v)));
  }
  return mn;
}

namespace {

// The two triangles (host-local corners) of the top face split from corner `from` (4 or 5).
std::array<std::array<int, 3>, 2> split(int from) {
  const int a = from, b = 4 + (from - 4 + 1) % 4, c = 4 + (from - 4 + 2) % 4, d = 4 + (from - 4 + 3) % 4;
  return {{{a, b, c}, {a, c, d}}};
}

}  // namespace

std::vector<NecklaceHex> choose_void_split(const Mesh& host) {
  std::vector<NecklaceHex> out(host.num_hexes());
  for (Index h = 0; h < host.num_hexes(); ++h) {
    const auto p = host.hex_points(h);
    double best = -1;
    for (int from : {4, 5}) {
      double mn = M_PI;
      for (const auto& t : split(from)) mn = std::min(mn, triangle_min_angle(p[t[0]], p[t[1]], p[t[2]]));
      if (mn > best + 1e-12) { best = mn; out[h] = {h, 5, from}; }
    }
  }
  return out;
}

VoidSurface void_surface(const Mesh& host, const std::vector<NecklaceHex>& necklace) {
  VoidSurface vs;
  std::vector<Index> point_of(host.nodes.size(), kNone);
  double sum = 0, mn = M_PI;
  std::size_t edges = 0;
  for (const NecklaceHex& n : necklace) {
    const Hex& h = host.hexes[n.hex];
    for (const auto& t : split(n.diagonal_from)) {
      for (int k = 0; k < 3; ++k) {
        const Index g = h[t[k]];
        if (point_of[g] == kNone) {
          point_of[g] = static_cast<Index>(vs.host_node.size());
          vs.host_node.push_back(g);
          const Vec3 x = host.nodes.point(g);
          vs.input.points.insert(vs.input.points.end(), {x.x(), x.y(), x.z()});
        }
        vs.input.triangles.push_back(point_of[g]);
        sum += (host.nodes.point(h[t[(k + 1) % 3]]) - host.nodes.point(g)).norm();
        ++edges;
      }
      mn = std::min(mn, triangle_min_angle(host.nodes.point(h[t[0]]), host.nodes.point(h[t[1]]),
                                           host.nodes.point(h[t[2]])));
    }
  }
  vs.mean_edge = edges ? sum / edges : 0.0;
  vs.min_angle_deg = mn * 180.0 / M_PI;
  return vs;
}

}  // namespace geode
