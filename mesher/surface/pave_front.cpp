#include "mesher/surface/pave_front.h"

#include <cmath>

namespace geode::surface {
namespace {

struct Frame {
  Vec3 o, t1, t2;
  Eigen::Vector2d operator()(const Vec3& x) const {
    const Vec3 d = x - o;
    return {d.dot(t1), d.dot(t2)};
  }
};

Frame frame_at(const LocalMesh& lm, Index c) {
  const Vec3 t1 = lm.n[c].unitOrthogonal();
  return {lm.p[c], t1, lm.n[c].cross(t1)};
}

double orient(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
}

// Proper crossing of segments pq and rs (touching within a relative tolerance does not count).
bool crosses(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r,
             const Eigen::Vector2d& s) {
  const double scale = 1e-10 * ((q - p).squaredNorm() + (s - r).squaredNorm());
  const double d1 = orient(p, q, r), d2 = orient(p, q, s), d3 = orient(r, s, p), d4 = orient(r, s, q);
  return ((d1 > scale && d2 < -scale) || (d1 < -scale && d2 > scale)) &&
         ((d3 > scale && d4 < -scale) || (d3 < -scale && d4 > scale));
}

}  // namespace

double front_angle(const LocalMesh& lm, Index a, Index b, Index c) {
  const Vec3& n = lm.n[b];
  Vec3 e_next = lm.p[c] - lm.p[b], e_prev = lm.p[a] - lm.p[b];
  const double scale = e_next.norm() + e_prev.norm();
  if (lm.same(a, c) || (lm.p[a] - lm.p[c]).norm() <= 1e-9 * scale) return 2 * M_PI;
  e_next -= e_next.dot(n) * n;
  e_prev -= e_prev.dot(n) * n;
  double t = std::atan2(n.dot(e_next.cross(e_prev)), e_next.dot(e_prev));
  if (t < 0) t += 2 * M_PI;
  return t;
}

bool front_clear(const LocalMesh& lm, const std::vector<FrontLoop>& loops,
                 const std::vector<std::pair<Index, Index>>& new_edges, const LocalQuad& q,
                 Index centre, double radius) {
  const Frame f = frame_at(lm, centre);
  const Vec3& nc = lm.n[centre];
  const auto near = [&](Index i) {
    return (lm.p[i] - lm.p[centre]).norm() <= radius && lm.n[i].dot(nc) > 0.2;
  };
  std::array<Eigen::Vector2d, 4> qp;
  for (int k = 0; k < 4; ++k) qp[k] = f(lm.p[q[k]]);
  for (const FrontLoop& L : loops) {
    const std::size_t n = L.size();
    for (std::size_t k = 0; k < n; ++k) {
      const Index u = L[k], w = L[(k + 1) % n];
      if (near(u) || near(w)) {
        const Eigen::Vector2d pu = f(lm.p[u]), pw = f(lm.p[w]);
        for (const auto& [s, e] : new_edges) {
          if (lm.same(s, u) || lm.same(s, w) || lm.same(e, u) || lm.same(e, w)) continue;
          if (crosses(f(lm.p[s]), f(lm.p[e]), pu, pw)) return false;
        }
      }
      if (!near(u) || lm.same(u, q[0]) || lm.same(u, q[1]) || lm.same(u, q[2]) || lm.same(u, q[3]))
        continue;
      // Strictly inside the (counter-clockwise) quad: left of all four edges.
      const Eigen::Vector2d pu = f(lm.p[u]);
      bool inside = true;
      for (int e = 0; e < 4 && inside; ++e) inside = orient(qp[e], qp[(e + 1) % 4], pu) > 0;
      if (inside) return false;
    }
  }
  return true;
}

FrontHit nearest_front_node(const LocalMesh& lm, const std::vector<FrontLoop>& loops, const Vec3& x,
                            const Vec3& normal, const std::vector<Index>& skip, double radius) {
  FrontHit hit;
  double best = radius;
  for (Index l = 0; l < static_cast<Index>(loops.size()); ++l) {
    for (Index k = 0; k < static_cast<Index>(loops[l].size()); ++k) {
      const Index u = loops[l][k];
      bool skipped = false;
      for (Index s : skip) skipped = skipped || lm.same(u, s);
      if (skipped || lm.n[u].dot(normal) <= 0.2) continue;
      const double d = (lm.p[u] - x).norm();
      if (d < best) { best = d; hit = {l, k, d}; }
    }
  }
  return hit;
}

}  // namespace geode::surface
