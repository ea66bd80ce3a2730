// See template_optimize.h for the method and its sources.
#include "mesher/volume/geode/template_optimize.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

#include "mesher/core/hex_table.h"
#include "mesher/core/quality.h"

namespace geode {

NodeMove NodeMove::plane(const Vec3& u, const Vec3& v) {
  NodeMove m;
  m.kind = Kind::kPlane;
  m.a = u.normalized();
  m.b = (v - v.dot(m.a) * m.a).normalized();
  return m;
}

NodeMove NodeMove::line(const Vec3& d) {
  NodeMove m;
  m.kind = Kind::kLine;
  m.a = d.normalized();
  return m;
}

NodeMove cad_face_move(const CadQuery& cad, Index face, const Vec3& start) {
  NodeMove m;
  m.kind = NodeMove::Kind::kProjected;
  const Projection pr = cad.project_to_face(face, start);
  const FaceEval ev = cad.eval_face(face, pr.u, pr.v);
  Vec3 n = ev.normal.normalized();
  Vec3 t = std::abs(n.x()) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  m.a = (t - t.dot(n) * n).normalized();
  m.b = n.cross(m.a);
  m.project = [&cad, face](const Vec3& p) { return cad.project_to_face(face, p).p; };
  return m;
}

namespace {

std::array<Vec3, 8> corners(const std::vector<Vec3>& pts, const std::array<int, 8>& h) {
  std::array<Vec3, 8> p;
  for (int k = 0; k < 8; ++k) p[k] = pts[h[k]];
  return p;
}

struct LocalScore {
  double tangle = 0.0;  // Knupp's untangling measure: sum of the negative corner Jacobians
  double min = 0.0, soft = 0.0;
};

LocalScore local_score(const std::vector<Vec3>& pts, const std::vector<std::array<int, 8>>& hexes,
                       const std::vector<int>& around, double beta) {
  double mn = std::numeric_limits<double>::infinity(), tangle = 0.0;
  std::vector<double> s(around.size());
  for (std::size_t i = 0; i < around.size(); ++i) {
    const std::array<Vec3, 8> p = corners(pts, hexes[around[i]]);
    s[i] = hex_scaled_jacobian(p);
    mn = std::min(mn, s[i]);
    if (s[i] <= 0.0) {
      for (int c = 0; c < 8; ++c) {
        const auto& nb = kHexCornerNeighbours[c];
        const double det = (p[nb[0]] - p[c]).dot((p[nb[1]] - p[c]).cross(p[nb[2]] - p[c]));
        tangle += std::max(0.0, -det);
      }
    }
  }
  double sum = 0.0;  // log-sum-exp shifted by the minimum for stability
  for (double v : s) sum += std::exp(-beta * (v - mn));
  return {tangle, mn, mn - std::log(sum) / beta};
}

// Untangle first (Knupp, "Hexahedral and tetrahedral mesh untangling", 2001), then raise the
// minimum, then the soft-min.
bool better(const LocalScore& n, const LocalScore& o) {
  if (o.tangle > 0.0 || n.tangle > 0.0) {
    if (n.tangle < o.tangle * (1 - 1e-9)) return true;
    if (n.tangle > o.tangle) return false;
  }
  if (n.min > o.min + 1e-12) return true;
  return n.min >= o.min && n.soft > o.soft + 1e-12;
}

// The trial directions of a node (empty when it may not move).
std::vector<Vec3> directions(const NodeMove& m) {
  switch (m.kind) {
    case NodeMove::Kind::kFixed: return {};
    case NodeMove::Kind::kFree: return {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
    case NodeMove::Kind::kLine: return {m.a};
    case NodeMove::Kind::kPlane:
    case NodeMove::Kind::kProjected: return {m.a, m.b};
  }
  return {};
}

}  // namespace

double min_scaled_jacobian(const std::vector<Vec3>& points,
                           const std::vector<std::array<int, 8>>& hexes) {
  double mn = std::numeric_limits<double>::infinity();
  for (const auto& h : hexes) mn = std::min(mn, hex_scaled_jacobian(corners(points, h)));
  return mn;
}

MinSjResult maximize_min_scaled_jacobian(std::vector<Vec3>& points,
                                         const std::vector<std::array<int, 8>>& hexes,
                                         const std::vector<NodeMove>& moves,
                                         const MinSjOptions& opt) {
  const int n = static_cast<int>(points.size());
  std::vector<std::vector<int>> around(n);
  std::vector<double> scale(n, 0.0);
  std::vector<int> nedges(n, 0);
  for (std::size_t h = 0; h < hexes.size(); ++h) {
    for (int k = 0; k < 8; ++k) around[hexes[h][k]].push_back(static_cast<int>(h));
    for (const auto& e : kHexEdges) {
      const double l = (points[hexes[h][e[0]]] - points[hexes[h][e[1]]]).norm();
      for (int c : {e[0], e[1]}) { scale[hexes[h][c]] += l; ++nedges[hexes[h][c]]; }
    }
  }
  std::vector<double> step(n, 0.0);
  for (int i = 0; i < n; ++i)
    if (nedges[i] > 0) step[i] = opt.start_step * scale[i] / nedges[i];
  MinSjResult res;
  res.before = min_scaled_jacobian(points, hexes);
  for (res.sweeps = 0; res.sweeps < opt.max_sweeps; ++res.sweeps) {
    bool moved = false, active = false;
    for (int i = 0; i < n; ++i) {
      const std::vector<Vec3> dirs = directions(moves[i]);
      if (dirs.empty() || around[i].empty()) continue;
      const double floor = opt.min_step * scale[i] / std::max(1, nedges[i]);
      if (step[i] < floor) continue;
      active = true;
      LocalScore cur = local_score(points, hexes, around[i], opt.softmin_beta);
      bool improved = false;
      for (const Vec3& d : dirs) {
        for (double sgn : {1.0, -1.0}) {
          const Vec3 old = points[i];
          Vec3 trial = old + sgn * step[i] * d;
          if (moves[i].kind == NodeMove::Kind::kProjected) trial = moves[i].project(trial);
          points[i] = trial;
          const LocalScore s = local_score(points, hexes, around[i], opt.softmin_beta);
          if (better(s, cur)) { cur = s; improved = true; break; }
          points[i] = old;
        }
      }
      step[i] = improved ? std::min(1.5 * step[i], opt.start_step * scale[i] / nedges[i])
                         : 0.5 * step[i];
      moved = moved || improved;
    }
    if (!active) break;
    (void)moved;
  }
  res.after = min_scaled_jacobian(points, hexes);
  return res;
}

}  // namespace geode
