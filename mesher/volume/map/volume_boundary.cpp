#include "mesher/volume/map/volume_boundary.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <map>
#include <string>

namespace geode::volume {

bool QuadEdgeMap::build(const std::vector<Quad>& quads) {
  map.clear();
  map.reserve(quads.size() * 2);
  for (Index q = 0; q < static_cast<Index>(quads.size()); ++q)
    for (int e = 0; e < 4; ++e) {
      Uses& u = map[edge_key(quads[q][e], quads[q][(e + 1) % 4])];
      if (u.n == 2) return false;
      u.quad[u.n] = q;
      u.pos[u.n] = e;
      ++u.n;
    }
  return true;
}

Index QuadEdgeMap::other(Index a, Index b, Index q) const {
  const Uses* u = find(a, b);
  if (!u) return kNone;
  for (int i = 0; i < u->n; ++i)
    if (u->quad[i] != q) return u->quad[i];
  return kNone;
}

namespace {

// Divergence theorem on the quads split into two triangles each.
double enclosed_volume(const Nodes& nodes, const std::vector<Quad>& quads) {
  double v = 0.0;
  for (const Quad& q : quads) {
    const Vec3 p0 = nodes.point(q[0]), p1 = nodes.point(q[1]), p2 = nodes.point(q[2]),
               p3 = nodes.point(q[3]);
    v += p0.dot(p1.cross(p2)) + p0.dot(p2.cross(p3));
  }
  return v / 6.0;
}

// Per-face flips (BFS over faces through shared edges): quads of two faces meeting at an edge
// must run through it in opposite directions.
Status orient_faces(const std::vector<Index>& faces, VolumeBoundary& b, const QuadEdgeMap& em) {
  std::map<Index, int> flip;  // face -> 0/1, -1 unknown
  for (Index f : faces) flip[f] = -1;
  // Face adjacency with the relation "same direction" (flip differs) per shared edge.
  std::map<Index, std::vector<std::pair<Index, int>>> adj;
  for (const auto& [key, u] : em.map) {
    if (u.n != 2) continue;
    const Index q0 = u.quad[0], q1 = u.quad[1];
    const Index f0 = b.face[q0], f1 = b.face[q1];
    if (f0 == f1) continue;
    const Index a0 = b.quads[q0][u.pos[0]], a1 = b.quads[q1][u.pos[1]];
    const int differ = a0 == a1 ? 1 : 0;  // same start node: same direction
    adj[f0].push_back({f1, differ});
    adj[f1].push_back({f0, differ});
  }
  for (Index f0 : faces) {
    if (flip[f0] != -1) continue;
    flip[f0] = 0;
    std::vector<Index> stack{f0};
    while (!stack.empty()) {
      const Index f = stack.back();
      stack.pop_back();
      for (const auto& [g, differ] : adj[f]) {
        const int want = flip[f] ^ differ;
        if (flip[g] == -1) { flip[g] = want; stack.push_back(g); continue; }
        if (flip[g] != want)
          return Status::Failed("faces " + std::to_string(f) + " and " + std::to_string(g) +
                                " cannot be oriented consistently");
      }
    }
  }
  for (std::size_t q = 0; q < b.quads.size(); ++q)
    if (flip[b.face[q]] == 1) std::swap(b.quads[q][1], b.quads[q][3]);
  return Status::Ok();
}

}  // namespace

Status volume_boundary(const CadQuery& cad, Index volume, const Mesh& surface,
                       VolumeBoundary& out, Index open_face) {
  out = VolumeBoundary{};
  std::vector<Index> faces = cad.faces_of_volume(volume);
  std::sort(faces.begin(), faces.end());
  std::vector<Index> per_face(faces.size(), 0);
  for (Index q = 0; q < surface.num_quads(); ++q) {
    const Index f = q < static_cast<Index>(surface.quad_face.size()) ? surface.quad_face[q] : kNone;
    auto it = std::lower_bound(faces.begin(), faces.end(), f);
    if (it == faces.end() || *it != f) continue;
    ++per_face[it - faces.begin()];
    out.quads.push_back(surface.quads[q]);
    out.face.push_back(f);
    out.source.push_back(q);
  }
  for (std::size_t i = 0; i < faces.size(); ++i) {
    if (per_face[i] == 0 && faces[i] == open_face) { out.closed = false; continue; }
    if (per_face[i] == 0)
      return Status::Failed("volume " + std::to_string(volume) + ": face " +
                            std::to_string(faces[i]) + " has no quads");
  }
  QuadEdgeMap em;
  if (!em.build(out.quads))
    return Status::Failed("volume " + std::to_string(volume) + ": non-manifold boundary edge");
  for (const auto& [key, u] : em.map)
    if (u.n != 2 && out.closed)
      return Status::Failed("volume " + std::to_string(volume) + ": open boundary edge " +
                            std::to_string(key >> 32) + "-" + std::to_string(key & 0xffffffffu));
  Status s = orient_faces(faces, out, em);
  if (!s.ok()) return Status::Failed("volume " + std::to_string(volume) + ": " + s.message);
  out.signed_volume = enclosed_volume(surface.nodes, out.quads);
  if (out.closed && out.signed_volume < 0) {
    for (Quad& q : out.quads) std::swap(q[1], q[3]);
    out.signed_volume = -out.signed_volume;
  }
  return Status::Ok();
}

}  // namespace geode::volume
