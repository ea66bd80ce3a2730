// See sweep_levels.h.
#include "mesher/volume/sweep/sweep_levels.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <string>

#include "mesher/volume/map/volume_boundary.h"
#include "mesher/volume/sweep/sweep_columns.h"

namespace geode::volume {

Vec3 quad_normal(const Nodes& n, const Quad& q) {
  const Vec3 c = (n.point(q[2]) - n.point(q[0])).cross(n.point(q[3]) - n.point(q[1]));
  const double l = c.norm();
  return l > 0 ? Vec3(c / l) : Vec3(Vec3::Zero());
}

std::vector<Quad> quads_of_face(const std::vector<Quad>& quads, const std::vector<Index>& face,
                                Index f) {
  std::vector<Quad> out;
  for (std::size_t q = 0; q < quads.size(); ++q)
    if (face[q] == f) out.push_back(quads[q]);
  return out;
}

std::vector<std::array<Index, 2>> rim_edges(const std::vector<Quad>& quads) {
  QuadEdgeMap em;
  em.build(quads);
  std::vector<std::array<Index, 2>> out;
  for (const Quad& q : quads)
    for (int e = 0; e < 4; ++e) {
      const QuadEdgeMap::Uses* u = em.find(q[e], q[(e + 1) % 4]);
      if (u && u->n == 1) out.push_back({q[e], q[(e + 1) % 4]});
    }
  return out;
}

namespace {

struct CapQuads {
  std::vector<Quad> side;                              // side quads
  std::vector<Quad> cap;                               // cap quads
  std::vector<Index> cap_of;                           // per cap quad: its cap (index in caps)
  std::vector<std::vector<std::array<Index, 2>>> rim;  // per cap: boundary edges p->q as its
                                                       // outward quads run through them
  QuadEdgeMap side_em, cap_em;
};

Status split(const std::vector<Quad>& quads, const std::vector<Index>& face,
             const std::vector<Index>& caps, CapQuads& cq) {
  cq.rim.assign(caps.size(), {});
  for (std::size_t q = 0; q < quads.size(); ++q) {
    const auto it = std::find(caps.begin(), caps.end(), face[q]);
    if (it == caps.end()) { cq.side.push_back(quads[q]); continue; }
    cq.cap.push_back(quads[q]);
    cq.cap_of.push_back(static_cast<Index>(it - caps.begin()));
  }
  if (!cq.side_em.build(cq.side) || !cq.cap_em.build(cq.cap))
    return Status::Failed("non-manifold edge");
  for (std::size_t c = 0; c < caps.size(); ++c) {
    std::vector<Quad> own;
    for (std::size_t q = 0; q < cq.cap.size(); ++q)
      if (cq.cap_of[q] == static_cast<Index>(c)) own.push_back(cq.cap[q]);
    if (own.empty()) return Status::Failed("cap face " + std::to_string(caps[c]) + " has no quads");
    cq.rim[c] = rim_edges(own);
  }
  return Status::Ok();
}

Vec3 mid(const Nodes& n, Index a, Index b) { return 0.5 * (n.point(a) + n.point(b)); }

// Records the column's nodes in `up`; false if a node already had another node above it.
bool record(const std::vector<Index>& col, std::unordered_map<Index, Index>& up) {
  for (std::size_t i = 0; i + 1 < col.size(); ++i) {
    const auto [it, added] = up.emplace(col[i], col[i + 1]);
    if (!added && it->second != col[i + 1]) return false;
  }
  return true;
}

// Walks every column leaving cap c upward; new caps reached go on `queue`.
Status walk_from(const CapQuads& cq, const Nodes& nodes, const std::vector<Index>& caps, Index c,
                 std::vector<char>& used, std::vector<Index>& queue, SweepLevels& out) {
  for (const auto& [p, q] : cq.rim[c]) {
    const Index s = cq.side_em.other(p, q, kNone);
    if (s == kNone) {
      // Two caps meeting along an edge (a face imprinted into another, as a block's footprint
      // on a plate's top) are one cap of the sweep: same level, same kind.
      const QuadEdgeMap::Uses* u = cq.cap_em.find(p, q);
      const Index d = u && u->n == 2 ? cq.cap_of[u->quad[cq.cap_of[u->quad[0]] == c ? 1 : 0]] : kNone;
      if (d == kNone || d == c)
        return Status::Failed("cap face " + std::to_string(caps[c]) +
                              " ends on an edge with neither a side quad nor another cap");
      if (out.level[d] == kNone) {
        out.level[d] = out.level[c];
        out.source[d] = out.source[c];
        queue.push_back(d);
      } else if (out.level[d] != out.level[c] || out.source[d] != out.source[c]) {
        return Status::Failed("caps " + std::to_string(caps[c]) + " and " + std::to_string(caps[d]) +
                              " meet but lie at different layers or kinds");
      }
      continue;
    }
    if (used[s]) continue;
    Vec3 far = Vec3::Zero();
    for (Index n : cq.side[s])
      if (n != p && n != q) far += 0.5 * nodes.point(n);
    const Vec3 into = far - mid(nodes, p, q);
    const Vec3 n = quad_normal(nodes, cq.cap[cq.cap_em.find(p, q)->quad[0]]);
    // The sweep runs against a source's outward normal and along a target's.
    if ((out.source[c] ? -1.0 : 1.0) * n.dot(into) <= 0) continue;  // a column arriving here
    std::vector<Index> ua, ub;
    Status st = walk_column(cq.side, cq.side_em, used, p, q, ua, ub);
    if (!st.ok()) return st;
    const std::size_t L = ua.size() - 1;
    if (!record(ua, out.up) || !record(ub, out.up))
      return Status::Failed("two side columns run through one node");
    const QuadEdgeMap::Uses* top = cq.cap_em.find(ua[L], ub[L]);
    if (!top) return Status::Failed("a side column does not end on a cap");
    const Index d = cq.cap_of[top->quad[0]];
    const Vec3 arrive = mid(nodes, ua[L], ub[L]) - mid(nodes, ua[L - 1], ub[L - 1]);
    const char src = quad_normal(nodes, cq.cap[top->quad[0]]).dot(arrive) < 0 ? 1 : 0;
    const Index lvl = out.level[c] + static_cast<Index>(L);
    if (out.level[d] == kNone) {
      out.level[d] = lvl;
      out.source[d] = src;
      queue.push_back(d);
    } else if (out.level[d] != lvl || out.source[d] != src) {
      return Status::Failed("cap face " + std::to_string(caps[d]) + " is reached at layers " +
                            std::to_string(out.level[d]) + " and " + std::to_string(lvl) +
                            (out.source[d] != src ? " as source and target" : ""));
    }
  }
  return Status::Ok();
}

Status try_start(const CapQuads& cq, const Nodes& nodes, const std::vector<Index>& caps, Index s0,
                 const std::vector<Index>& keep, SweepLevels& out) {
  out.source.assign(caps.size(), 0);
  out.level.assign(caps.size(), kNone);
  out.up.clear();
  out.source[s0] = 1;
  out.level[s0] = 0;
  std::vector<char> used(cq.side.size(), 0);
  std::vector<Index> queue{s0};
  for (std::size_t i = 0; i < queue.size(); ++i) {
    const Status s = walk_from(cq, nodes, caps, queue[i], used, queue, out);
    if (!s.ok()) return s;
  }
  if (queue.size() != caps.size())
    return Status::Failed(std::to_string(caps.size() - queue.size()) + " caps not reached");
  const auto unused = std::count(used.begin(), used.end(), 0);
  if (unused > 0) return Status::Failed(std::to_string(unused) + " side quads in no column");
  out.layers = *std::max_element(out.level.begin(), out.level.end());
  for (std::size_t c = 0; c < caps.size(); ++c) {
    if (out.level[c] == 0 && !out.source[c])
      return Status::Failed("target face " + std::to_string(caps[c]) + " at layer 0");
    if (out.level[c] == out.layers && out.source[c])
      return Status::Failed("source face " + std::to_string(caps[c]) + " at the top layer");
    if (!out.source[c] && std::find(keep.begin(), keep.end(), caps[c]) != keep.end())
      return Status::Failed("face " + std::to_string(caps[c]) + " must keep its quads but is a target");
  }
  out.start = caps[s0];
  return Status::Ok();
}

}  // namespace

Status sweep_levels(const std::vector<Quad>& quads, const std::vector<Index>& face,
                    const Nodes& nodes, const std::vector<Index>& caps, SweepLevels& out,
                    const std::vector<Index>& keep) {
  out = SweepLevels{};
  out.caps = caps;
  CapQuads cq;
  Status s = split(quads, face, caps, cq);
  if (!s.ok()) return s;
  std::string why;
  for (std::size_t s0 = 0; s0 < caps.size(); ++s0) {
    s = try_start(cq, nodes, caps, static_cast<Index>(s0), keep, out);
    if (s.ok()) return s;
    if (why.empty()) why = "from face " + std::to_string(caps[s0]) + ": " + s.message;
  }
  out.start = kNone;
  return Status::Failed("no cap starts a consistent multisweep (" + why + ")");
}

}  // namespace geode::volume
