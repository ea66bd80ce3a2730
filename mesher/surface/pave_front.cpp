#include "mesher/surface/pave_front.h"

#include <algorithm>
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

namespace {

// What front_clear() tests at one front node: the quad, its new edges, and the tangent frame.
struct Clearance {
  const LocalMesh& lm;
  const std::vector<std::pair<Index, Index>>& new_edges;
  const LocalQuad& q;
  Index centre;
  double radius;
  Frame f = frame_at(lm, centre);
  std::array<Eigen::Vector2d, 4> qp{f(lm.p[q[0]]), f(lm.p[q[1]]), f(lm.p[q[2]]), f(lm.p[q[3]])};

  bool near(Index i) const {
    return (lm.p[i] - lm.p[centre]).norm() <= radius && lm.n[i].dot(lm.n[centre]) > 0.2;
  }
  // The front edge (u, w) is tested when an end is near, or when the segment itself passes within
  // the radius and an end faces the same way: a long front edge whose ends both lie beyond the
  // radius can still pass through the new quad (as1_assembly.stp face 110: a 6.6-long front edge
  // among 0.4-long ones was crossed by an insert's quad, which was laid over paved ground).
  bool edge_near(Index u, Index w) const {
    if (near(u) || near(w)) return true;
    const Vec3& x = lm.p[centre];
    if (!(lm.n[u].dot(lm.n[centre]) > 0.2 || lm.n[w].dot(lm.n[centre]) > 0.2)) return false;
    const Vec3 d = lm.p[w] - lm.p[u];
    const double len2 = d.squaredNorm();
    const double t = len2 > 0 ? std::clamp((x - lm.p[u]).dot(d) / len2, 0.0, 1.0) : 0.0;
    return (lm.p[u] + t * d - x).norm() <= radius;
  }
  bool crossed(Index u, Index w) const {
    const Eigen::Vector2d pu = f(lm.p[u]), pw = f(lm.p[w]);
    for (const auto& [s, e] : new_edges) {
      if (lm.same(s, u) || lm.same(s, w) || lm.same(e, u) || lm.same(e, w)) continue;
      if (crosses(f(lm.p[s]), f(lm.p[e]), pu, pw)) return true;
    }
    return false;
  }
  // True when front node L[k] is near and lies strictly inside the quad.
  bool inside(Index u) const {
    if (!near(u)) return false;
    if (lm.same(u, q[0]) || lm.same(u, q[1]) || lm.same(u, q[2]) || lm.same(u, q[3])) return false;
    // Strictly inside the (counter-clockwise) quad: left of all four edges.
    const Eigen::Vector2d pu = f(lm.p[u]);
    for (int e = 0; e < 4; ++e)
      if (!(orient(qp[e], qp[(e + 1) % 4], pu) > 0)) return false;
    return true;
  }
  // True when front node L[k] lies inside the quad or the front edge after it (tested per
  // edge_near) crosses a new edge.
  bool blocked_at(const FrontLoop& L, std::size_t k) const {
    const Index u = L[k], next = L[(k + 1) % L.size()];
    return inside(u) || (edge_near(u, next) && crossed(u, next));
  }
  bool blocked_by(const FrontLoop& L) const {
    for (std::size_t k = 0; k < L.size(); ++k)
      if (blocked_at(L, k)) return true;
    return false;
  }
};

// The nearest candidate (in order; the first of equal distances) that is not skipped and faces
// the same way, closer than radius.
template <class Each>
FrontHit nearest_of(const LocalMesh& lm, const Vec3& x, const Vec3& normal,
                    const std::vector<Index>& skip, double radius, Each&& each) {
  FrontHit hit;
  double best = radius;
  each([&](Index l, Index k, Index u) {
    bool skipped = false;
    for (Index s : skip) skipped = skipped || lm.same(u, s);
    if (skipped || lm.n[u].dot(normal) <= 0.2) return;
    const double d = (lm.p[u] - x).norm();
    if (d < best) { best = d; hit = {l, k, d}; }
  });
  return hit;
}

}  // namespace

double FrontAngleMemo::operator()(const LocalMesh& lm, Index a, Index b, Index c) {
  if (b >= static_cast<Index>(memo_.size())) memo_.resize(b + 1);
  Entry& e = memo_[b];
  if (e.a != a || e.c != c || e.pa != lm.p[a] || e.pb != lm.p[b] || e.pc != lm.p[c] ||
      e.nb != lm.n[b])
    e = {a, c, lm.p[a], lm.p[b], lm.p[c], lm.n[b], front_angle(lm, a, b, c)};
  return e.angle;
}

bool front_clear(const LocalMesh& lm, const std::vector<FrontLoop>& loops,
                 const std::vector<std::pair<Index, Index>>& new_edges, const LocalQuad& q,
                 Index centre, double radius) {
  const Clearance c{lm, new_edges, q, centre, radius};
  for (const FrontLoop& L : loops)
    if (c.blocked_by(L)) return false;
  return true;
}

bool front_clear(const LocalMesh& lm, const std::vector<FrontLoop>& loops, const FrontIndex& index,
                 const std::vector<std::pair<Index, Index>>& new_edges, const LocalQuad& q,
                 Index centre, double radius, const FrontLoop* extra) {
  const Clearance c{lm, new_edges, q, centre, radius};
  // Every front edge passing within the radius has an end within reach (FrontIndex::max_edge); the
  // edge before an entry is tested from it when its other end is out of reach (not queried).
  const double reach = radius + 0.5 * index.max_edge();
  thread_local std::vector<FrontEntry> near;
  index.query(lm, lm.p[centre], reach, near);
  for (const FrontEntry& e : near) {
    const FrontLoop& L = loops[e.loop];
    if (c.blocked_at(L, e.pos)) return false;
    const Index prev = L[(e.pos + L.size() - 1) % L.size()];
    if ((lm.p[prev] - lm.p[centre]).norm() > reach && c.edge_near(prev, e.node) &&
        c.crossed(prev, e.node))
      return false;
  }
  return !(extra && c.blocked_by(*extra));
}

bool quads_clear_at(const LocalMesh& lm, const std::vector<FrontLoop>& loops,
                    const std::vector<LocalQuad>& quads, Index v) {
  for (const LocalQuad& q : quads) {
    const int i = static_cast<int>(std::find(q.begin(), q.end(), v) - q.begin());
    if (i == 4) continue;
    // A front node inside q or a front edge crossing an edge at v lies within q's reach from v.
    double reach = 0;
    for (Index u : q) reach = std::max(reach, (lm.p[u] - lm.p[v]).norm());
    if (!front_clear(lm, loops, {{q[(i + 3) % 4], v}, {v, q[(i + 1) % 4]}}, q, v, 1.01 * reach))
      return false;
  }
  return true;
}

bool quad_in_wedges(const LocalMesh& lm, const std::vector<FrontLoop>& loops,
                    const FrontIndex& index, const LocalQuad& q) {
  thread_local std::vector<FrontEntry> at_v;
  for (int i = 0; i < 4; ++i) {
    const Index v = q[i], qn = q[(i + 1) % 4], qp = q[(i + 3) % 4];
    index.query(lm, lm.p[v], 0.0, at_v);
    bool on_front = false, inside = false;
    for (const FrontEntry& e : at_v) {
      if (e.node != v) continue;
      on_front = true;
      const FrontLoop& W = loops[e.loop];
      const std::size_t n = W.size();
      const Index prev = W[(e.pos + n - 1) % n], next = W[(e.pos + 1) % n];
      // Angles counter-clockwise from the front edge (v, next): the wedge ends at theta, the
      // quad's angle runs from a1 (its edge to qn) to a2 (its edge to qp).
      const double theta = front_angle(lm, prev, v, next);
      const double a1 = lm.same(qn, next) ? 0.0 : front_angle(lm, qn, v, next);
      const double a2 = lm.same(qp, prev) ? theta : front_angle(lm, qp, v, next);
      if (a1 <= a2 + 1e-9 && a2 <= theta + 1e-9) { inside = true; break; }
    }
    if (on_front && !inside) return false;
  }
  return true;
}

FrontHit nearest_front_node(const LocalMesh& lm, const std::vector<FrontLoop>& loops, const Vec3& x,
                            const Vec3& normal, const std::vector<Index>& skip, double radius) {
  return nearest_of(lm, x, normal, skip, radius, [&](auto&& f) {
    for (Index l = 0; l < static_cast<Index>(loops.size()); ++l)
      for (Index k = 0; k < static_cast<Index>(loops[l].size()); ++k) f(l, k, loops[l][k]);
  });
}

FrontHit nearest_front_node(const LocalMesh& lm, const FrontIndex& index, const Vec3& x,
                            const Vec3& normal, const std::vector<Index>& skip, double radius) {
  thread_local std::vector<FrontEntry> near;
  index.query(lm, x, radius, near);
  return nearest_of(lm, x, normal, skip, radius, [&](auto&& f) {
    for (const FrontEntry& e : near) f(e.loop, e.pos, e.node);
  });
}

}  // namespace geode::surface
