#include "mesher/volume/map/lattice.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "mesher/volume/map/volume_boundary.h"

namespace geode::volume {
namespace {

constexpr double kPi = 3.14159265358979323846;
using LP = LatticePoint;

LP add(const LP& a, const LP& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
LP sub(const LP& a, const LP& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
LP neg(const LP& a) { return {-a[0], -a[1], -a[2]}; }
LP cross(const LP& a, const LP& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
int axis_of(const LP& unit) {
  for (int a = 0; a < 3; ++a)
    if (unit[a] != 0) return a;
  return -1;
}
std::uint64_t pack(const LP& p) {  // after normalization to >= 0
  return (std::uint64_t(p[0]) << 42) | (std::uint64_t(p[1]) << 21) | std::uint64_t(p[2]);
}

Vec3 quad_normal(const Nodes& n, const Quad& q) {
  const Vec3 v = (n.point(q[2]) - n.point(q[0])).cross(n.point(q[3]) - n.point(q[1]));
  const double l = v.norm();
  return l > 0 ? Vec3(v / l) : Vec3::Zero();
}

struct Grower {
  const Nodes& nodes;
  const std::vector<Quad>& quads;
  double cos_flat;
  std::vector<LP> point;         // per node
  std::vector<char> has;         // per node
  std::vector<char> visited;     // per quad
  std::vector<Vec3> normal;      // per quad
  QuadEdgeMap em;

  // Gives node n the lattice point p, or checks that it already has it.
  Status place(Index n, const LP& p) {
    if (!has[n]) { has[n] = 1; point[n] = p; return Status::Ok(); }
    if (point[n] != p)
      return Status::Failed("node " + std::to_string(n) + " is reached at two lattice points");
    return Status::Ok();
  }

  // Places the two far nodes of quad q2 (across edge a-b of q, x the node of q before a).
  Status cross_edge(Index q, int e, Index q2) {
    const Quad& Q = quads[q];
    const Index a = Q[e], b = Q[(e + 1) % 4], x = Q[(e + 3) % 4];
    const LP dir = sub(point[a], point[x]);
    const LP N = cross(sub(point[Q[1]], point[Q[0]]), sub(point[Q[3]], point[Q[0]]));
    const Quad& R = quads[q2];
    int k = 0;
    while (k < 4 && R[k] != b) ++k;
    if (k == 4 || R[(k + 1) % 4] != a)
      return Status::Failed("quads " + std::to_string(q) + " and " + std::to_string(q2) +
                            " are not consistently oriented");
    const double c = normal[q].dot(normal[q2]);
    LP d2;
    if (c >= cos_flat) {
      d2 = dir;
    } else if (c <= -cos_flat) {
      return Status::Failed("quads " + std::to_string(q) + " and " + std::to_string(q2) +
                            " fold onto each other");
    } else if (std::abs(c) > std::cos(kPi / 2 - std::acos(cos_flat))) {
      return Status::Failed("edge " + std::to_string(a) + "-" + std::to_string(b) +
                            ": dihedral angle neither flat nor a right angle");
    } else {
      const Vec3 m = nodes.point(a) - nodes.point(x);
      d2 = normal[q2].dot(m) > 0 ? neg(N) : N;  // convex: down into the volume; reflex: up
    }
    Status s = place(R[(k + 2) % 4], add(point[a], d2));
    if (s.ok()) s = place(R[(k + 3) % 4], add(point[b], d2));
    return s;
  }

  Status grow() {
    const Index nq = static_cast<Index>(quads.size());
    normal.resize(nq);
    for (Index q = 0; q < nq; ++q) normal[q] = quad_normal(nodes, quads[q]);
    const LP start[4] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    for (int c = 0; c < 4; ++c) place(quads[0][c], start[c]);
    visited.assign(nq, 0);
    visited[0] = 1;
    std::vector<Index> queue{0};
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const Index q = queue[head];
      for (int e = 0; e < 4; ++e) {
        const Index q2 = em.other(quads[q][e], quads[q][(e + 1) % 4], q);
        if (q2 == kNone) return Status::Failed("open edge at quad " + std::to_string(q));
        Status s = cross_edge(q, e, q2);  // also re-checks quads already placed
        if (!s.ok()) return s;
        if (!visited[q2]) { visited[q2] = 1; queue.push_back(q2); }
      }
    }
    if (static_cast<Index>(queue.size()) != nq)
      return Status::Failed("the boundary has more than one connected shell");
    return Status::Ok();
  }
};

// Parity along x: the quads normal to x, per (j, k) row, at their x.
void mark_inside(const std::vector<Quad>& quads, const std::vector<LP>& point, Lattice& L) {
  const int I = L.dims[0], J = L.dims[1], K = L.dims[2];
  std::vector<std::vector<int>> rows(static_cast<std::size_t>(J) * K);
  for (const Quad& q : quads) {
    const LP u = sub(point[q[1]], point[q[0]]), v = sub(point[q[3]], point[q[0]]);
    if (axis_of(cross(u, v)) != 0) continue;
    int j = J, k = K;
    for (Index n : q) { j = std::min(j, point[n][1]); k = std::min(k, point[n][2]); }
    rows[j + J * k].push_back(point[q[0]][0]);
  }
  L.inside.assign(static_cast<std::size_t>(I) * J * K, 0);
  L.num_inside = 0;
  for (int k = 0; k < K; ++k)
    for (int j = 0; j < J; ++j) {
      std::vector<int>& xs = rows[j + J * k];
      std::sort(xs.begin(), xs.end());
      for (int i = 0; i < I; ++i) {
        const auto above = xs.end() - std::upper_bound(xs.begin(), xs.end(), i);
        if (above % 2 == 1) { L.inside[L.cell(i, j, k)] = 1; ++L.num_inside; }
      }
    }
}

// Every face between an inside and an outside cell is one of the quads, and nothing else is.
Status check_cover(const std::vector<Quad>& quads, const std::vector<LP>& point,
                   const std::unordered_map<std::uint64_t, Index>& at, const Lattice& L) {
  std::unordered_set<std::uint64_t> quad_keys;
  auto key4 = [](std::array<Index, 4> s) {
    std::sort(s.begin(), s.end());
    std::uint64_t h = 1469598103934665603ull;
    for (Index n : s) h = (h ^ std::uint64_t(std::uint32_t(n))) * 1099511628211ull;
    return h;
  };
  for (const Quad& q : quads) quad_keys.insert(key4(q));
  const int I = L.dims[0], J = L.dims[1], K = L.dims[2];
  auto in = [&](int i, int j, int k) {
    return i >= 0 && j >= 0 && k >= 0 && i < I && j < J && k < K && L.inside[L.cell(i, j, k)];
  };
  std::size_t faces = 0;
  for (int k = 0; k < K; ++k)
    for (int j = 0; j < J; ++j)
      for (int i = 0; i < I; ++i) {
        if (!in(i, j, k)) continue;
        for (int ax = 0; ax < 3; ++ax)
          for (int side = 0; side < 2; ++side) {
            LP nb{i, j, k};
            nb[ax] += side ? 1 : -1;
            if (in(nb[0], nb[1], nb[2])) continue;
            ++faces;
            std::array<Index, 4> ids;
            const int u = (ax + 1) % 3, w = (ax + 2) % 3;
            for (int c = 0; c < 4; ++c) {
              LP p{i, j, k};
              p[ax] += side;
              p[u] += (c == 1 || c == 2) ? 1 : 0;
              p[w] += (c >= 2) ? 1 : 0;
              auto it = at.find(pack(p));
              if (it == at.end())
                return Status::Failed("cell (" + std::to_string(i) + "," + std::to_string(j) +
                                      "," + std::to_string(k) + ") has a boundary face off the mesh");
              ids[c] = it->second;
            }
            if (!quad_keys.count(key4(ids)))
              return Status::Failed("a boundary face of the lattice is not a quad of the mesh");
          }
      }
  if (faces != quads.size())
    return Status::Failed("the lattice cells are bounded by " + std::to_string(faces) +
                          " faces, the mesh has " + std::to_string(quads.size()) + " quads");
  (void)point;
  return Status::Ok();
}

}  // namespace

Status build_lattice(const Nodes& nodes, const std::vector<Quad>& quads, const LatticeOptions& opt,
                     Lattice& out) {
  out = Lattice{};
  if (quads.empty()) return Status::Failed("no quads");
  Grower g{nodes, quads, std::cos(opt.flat_angle_deg * kPi / 180.0), {}, {}, {}, {}, {}};
  g.point.assign(nodes.size(), LP{-1, -1, -1});
  g.has.assign(nodes.size(), 0);
  if (!g.em.build(quads)) return Status::Failed("non-manifold edge");
  Status s = g.grow();
  if (!s.ok()) return s;
  LP lo{1 << 30, 1 << 30, 1 << 30}, hi{-(1 << 30), -(1 << 30), -(1 << 30)};
  for (Index n = 0; n < nodes.size(); ++n)
    if (g.has[n])
      for (int a = 0; a < 3; ++a) { lo[a] = std::min(lo[a], g.point[n][a]); hi[a] = std::max(hi[a], g.point[n][a]); }
  for (int a = 0; a < 3; ++a) {
    out.dims[a] = hi[a] - lo[a];
    if (out.dims[a] <= 0 || out.dims[a] >= (1 << 20)) return Status::Failed("flat lattice");
  }
  std::unordered_map<std::uint64_t, Index> at;
  for (Index n = 0; n < nodes.size(); ++n) {
    if (!g.has[n]) continue;
    g.point[n] = sub(g.point[n], lo);
    if (!at.emplace(pack(g.point[n]), n).second)
      return Status::Failed("nodes " + std::to_string(at[pack(g.point[n])]) + " and " +
                            std::to_string(n) + " fall on one lattice point");
  }
  mark_inside(quads, g.point, out);
  s = check_cover(quads, g.point, at, out);
  if (!s.ok()) return s;
  // Orientation: the cell behind each quad (against its outward lattice normal) is inside.
  for (const Quad& q : quads) {
    const LP N = cross(sub(g.point[q[1]], g.point[q[0]]), sub(g.point[q[3]], g.point[q[0]]));
    LP c = g.point[q[0]];
    for (Index n : q)
      for (int a = 0; a < 3; ++a) c[a] = std::min(c[a], g.point[n][a]);
    const int ax = axis_of(N);
    if (N[ax] > 0) c[ax] -= 1;
    if (c[ax] < 0 || !out.inside[out.cell(c[0], c[1], c[2])])
      return Status::Failed("lattice orientation is inconsistent with the quads");
  }
  out.point = std::move(g.point);
  return Status::Ok();
}

}  // namespace geode::volume
