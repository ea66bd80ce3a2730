// See front_proximity.h.
#include "mesher/volume/geode/front_proximity.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>

namespace geode {
namespace {

// Distance along the unit ray o + s d to triangle (a, b, c), or +inf.
double ray_triangle(const Vec3& o, const Vec3& d, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 e1 = b - a, e2 = c - a;
  const Vec3 p = d.cross(e2);
  const double det = e1.dot(p);
  const double scale = e1.norm() * e2.norm();
  if (std::abs(det) <= 1e-14 * scale) return INFINITY;
  const Vec3 t = o - a;
  const double u = t.dot(p) / det;
  if (u < 0 || u > 1) return INFINITY;
  const Vec3 q = t.cross(e1);
  const double v = d.dot(q) / det;
  if (v < 0 || u + v > 1) return INFINITY;
  const double s = e2.dot(q) / det;
  return s > 0 ? s : INFINITY;
}

struct Grid {
  Vec3 lo;
  double cell = 1;
  std::array<int, 3> dims{1, 1, 1};
  std::vector<Index> offsets, items;  // CSR: quads per cell
  std::array<int, 3> cell_of(const Vec3& p) const {
    std::array<int, 3> c;
    for (int k = 0; k < 3; ++k)
      c[k] = std::clamp(static_cast<int>(std::floor((p[k] - lo[k]) / cell)), 0, dims[k] - 1);
    return c;
  }
  Index id(int i, int j, int k) const { return i + dims[0] * (j + dims[1] * k); }
};

Grid build_grid(const Mesh& mesh) {
  Grid g;
  Vec3 lo = Vec3::Constant(INFINITY), hi = -lo;
  double len = 0;
  for (Index q = 0; q < mesh.num_quads(); ++q) {
    const auto p = mesh.quad_points(q);
    for (int k = 0; k < 4; ++k) {
      lo = lo.cwiseMin(p[k]); hi = hi.cwiseMax(p[k]);
      len += (p[(k + 1) % 4] - p[k]).norm();
    }
  }
  len /= std::max<Index>(1, 4 * mesh.num_quads());
  const Vec3 ext = hi - lo;
  g.cell = std::max({2 * len, ext.maxCoeff() / 200, 1e-300});
  g.lo = lo;
  for (int k = 0; k < 3; ++k) g.dims[k] = std::max(1, static_cast<int>(std::ceil(ext[k] / g.cell)));
  const Index ncell = static_cast<Index>(g.dims[0]) * g.dims[1] * g.dims[2];
  g.offsets.assign(ncell + 1, 0);
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<Index> fill;
    if (pass == 1) {
      for (Index c = 0; c < ncell; ++c) g.offsets[c + 1] += g.offsets[c];
      g.items.assign(g.offsets.back(), kNone);
      fill.assign(g.offsets.begin(), g.offsets.end() - 1);
    }
    for (Index q = 0; q < mesh.num_quads(); ++q) {
      const auto p = mesh.quad_points(q);
      Vec3 a = p[0], b = p[0];
      for (const Vec3& x : p) { a = a.cwiseMin(x); b = b.cwiseMax(x); }
      const auto ca = g.cell_of(a), cb = g.cell_of(b);
      for (int k = ca[2]; k <= cb[2]; ++k)
        for (int j = ca[1]; j <= cb[1]; ++j)
          for (int i = ca[0]; i <= cb[0]; ++i) {
            if (pass == 0) ++g.offsets[g.id(i, j, k) + 1];
            else g.items[fill[g.id(i, j, k)]++] = q;
          }
    }
  }
  return g;
}

}  // namespace

std::vector<double> ray_clearance(const Mesh& mesh, const std::vector<Vec3>& dirs,
                                  const std::vector<double>& max_dist) {
  const Grid g = build_grid(mesh);
  std::vector<double> out(max_dist.begin(), max_dist.end());
  std::vector<Index> seen;
  for (Index n = 0; n < mesh.nodes.size() && n < static_cast<Index>(dirs.size()); ++n) {
    if (dirs[n].norm() == 0 || !(max_dist[n] > 0)) continue;
    const Vec3 o = mesh.nodes.point(n), d = dirs[n].normalized();
    const Vec3 e = o + max_dist[n] * d;
    const auto ca = g.cell_of(o.cwiseMin(e)), cb = g.cell_of(o.cwiseMax(e));
    seen.clear();
    for (int k = ca[2]; k <= cb[2]; ++k)
      for (int j = ca[1]; j <= cb[1]; ++j)
        for (int i = ca[0]; i <= cb[0]; ++i) {
          const Index c = g.id(i, j, k);
          for (Index t = g.offsets[c]; t < g.offsets[c + 1]; ++t) seen.push_back(g.items[t]);
        }
    std::sort(seen.begin(), seen.end());
    seen.erase(std::unique(seen.begin(), seen.end()), seen.end());
    for (Index q : seen) {
      const Quad& qd = mesh.quads[q];
      if (std::find(qd.begin(), qd.end(), n) != qd.end()) continue;
      const auto p = mesh.quad_points(q);
      out[n] = std::min({out[n], ray_triangle(o, d, p[0], p[1], p[2]),
                         ray_triangle(o, d, p[0], p[2], p[3])});
    }
  }
  return out;
}

}  // namespace geode
