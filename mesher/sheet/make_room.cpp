// Making room for an inserted sheet; see make_room.h.
#include "mesher/sheet/make_room.h"

#include <algorithm>
#include <limits>
#include <queue>

#include "mesher/core/owner_rule.h"
#include "mesher/core/quality.h"
#include "mesher/core/topology.h"

namespace geode {
namespace {

// Node adjacency (CSR) along the edges of `hexes`.
struct Adjacency {
  std::vector<Index> offsets, nodes;
};
Adjacency adjacency(const std::vector<Hex>& hexes, Index nn, const Context& ctx) {
  const EdgeTopology et = build_edges(hexes, ctx);
  Adjacency a;
  a.offsets.assign(nn + 1, 0);
  for (const auto& e : et.edges) { ++a.offsets[e[0] + 1]; ++a.offsets[e[1] + 1]; }
  for (Index v = 0; v < nn; ++v) a.offsets[v + 1] += a.offsets[v];
  a.nodes.resize(a.offsets[nn]);
  std::vector<Index> at(a.offsets.begin(), a.offsets.end() - 1);
  for (const auto& e : et.edges) { a.nodes[at[e[0]]++] = e[1]; a.nodes[at[e[1]]++] = e[0]; }
  return a;
}

// Multi-source Dijkstra from the sources at their original positions, up to each source's reach.
void spread(const Mesh& m, const Adjacency& adj, const std::vector<Index>& sources,
            const std::vector<Vec3>& disp, double reach, std::vector<double>& dist,
            std::vector<Index>& from) {
  const Index nn = m.nodes.size();
  dist.assign(nn, std::numeric_limits<double>::infinity());
  from.assign(nn, kNone);
  std::vector<char> is_source(nn, 0);
  using Item = std::pair<double, Index>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  for (std::size_t i = 0; i < sources.size(); ++i) {
    dist[sources[i]] = 0;
    from[sources[i]] = static_cast<Index>(i);
    is_source[sources[i]] = 1;
    q.push({0.0, sources[i]});
  }
  auto origin = [&](Index v) {
    return is_source[v] ? Vec3(m.nodes.point(v) - disp[from[v]]) : m.nodes.point(v);
  };
  while (!q.empty()) {
    const auto [d, v] = q.top();
    q.pop();
    if (d > dist[v]) continue;
    const double limit = reach * disp[from[v]].norm();
    const Vec3 pv = origin(v);
    for (Index i = adj.offsets[v]; i < adj.offsets[v + 1]; ++i) {
      const Index w = adj.nodes[i];
      if (is_source[w]) continue;
      const double nd = d + (m.nodes.point(w) - pv).norm();
      if (nd >= limit || nd >= dist[w]) continue;
      dist[w] = nd;
      from[w] = from[v];
      q.push({nd, w});
    }
  }
}

Index count_invalid(const Mesh& m, const std::vector<Index>& hexes) {
  Index n = 0;
  for (Index h : hexes) n += !hex_valid_exact(m.hex_points(h));
  return n;
}

// The morph at one reach: moves the nodes of the old hexes in place (flags in `moved`).
void morph(Mesh& mesh, const Adjacency& adj, const std::vector<Index>& sources,
           const std::vector<Vec3>& displacement, double reach, const std::vector<char>& on_boundary,
           const CadQuery* cad, std::vector<char>& moved, MakeRoomReport& r) {
  const Index nn = mesh.nodes.size();
  std::vector<double> dist;
  std::vector<Index> from;
  spread(mesh, adj, sources, displacement, reach, dist, from);
  std::vector<char> is_source(nn, 0);
  for (Index s : sources) is_source[s] = 1;
  moved.assign(nn, 0);
  for (Index v = 0; v < nn; ++v) {
    if (is_source[v] || from[v] == kNone) continue;
    const Vec3 d = displacement[from[v]];
    const double w = 1.0 - dist[v] / (reach * d.norm());
    if (!(w > 0) || mesh.nodes.owner_dim[v] == OwnerDim::kVertex) continue;
    const Vec3 x = mesh.nodes.point(v) + w * d;
    const OwnerDim od = mesh.nodes.owner_dim[v];
    if (on_boundary[v]) {
      if (!cad || (od != OwnerDim::kCurve && od != OwnerDim::kSurface)) continue;
      const ProjectedNode p = project_new_node(mesh.nodes.owner(v), x, *cad);
      if (!p.ok) { ++r.projection_failures; continue; }
      mesh.nodes.set_point(v, p.point);
      mesh.nodes.set_owner(v, p.owner);
    } else {
      mesh.nodes.set_point(v, x);
    }
    moved[v] = 1;
    ++r.moved;
  }
}

std::vector<Index> touched_hexes(const Mesh& mesh, Index first_new_hex, const std::vector<char>& moved) {
  std::vector<Index> touched;
  for (Index h = 0; h < first_new_hex; ++h)
    for (Index v : mesh.hexes[h])
      if (moved[v]) { touched.push_back(h); break; }
  return touched;
}

}  // namespace

Status make_room(Mesh& mesh, const std::vector<Index>& sources, const std::vector<Vec3>& displacement,
                 Index first_new_hex, const CadQuery* cad, const MakeRoomOptions& o,
                 MakeRoomReport* report, const Context& ctx) {
  const Index nn = mesh.nodes.size();
  if (sources.size() != displacement.size() || first_new_hex < 0 || first_new_hex > mesh.num_hexes())
    return Status::BadInput("make_room: sources and displacements differ in size, or bad hex range");
  for (Index s : sources)
    if (s < 0 || s >= nn) return Status::BadInput("make_room: source node out of range");
  const std::vector<Hex> old(mesh.hexes.begin(), mesh.hexes.begin() + first_new_hex);
  const Adjacency adj = adjacency(old, nn, ctx);
  std::vector<char> on_boundary(nn, 0);
  for (const Quad& q : boundary_faces(build_faces(mesh.hexes, ctx)).quads)
    for (Index v : q) on_boundary[v] = 1;
  const Nodes saved = mesh.nodes;
  MakeRoomReport r;
  r.reach = o.reach;
  std::vector<char> moved;
  morph(mesh, adj, sources, displacement, o.reach, on_boundary, cad, moved, r);
  std::vector<Index> touched = touched_hexes(mesh, first_new_hex, moved);
  const bool fallback = o.fallback_reach > 1 && o.fallback_reach != o.reach;
  if (o.guard || fallback) r.invalid_after = count_invalid(mesh, touched);
  if (fallback && r.invalid_after > 0) {
    Nodes first = std::move(mesh.nodes);
    mesh.nodes = saved;
    MakeRoomReport f;
    f.reach = o.fallback_reach;
    std::vector<char> fmoved;
    morph(mesh, adj, sources, displacement, o.fallback_reach, on_boundary, cad, fmoved, f);
    const std::vector<Index> ftouched = touched_hexes(mesh, first_new_hex, fmoved);
    f.invalid_after = count_invalid(mesh, ftouched);
    if (f.invalid_after < r.invalid_after) {
      r = f;
      touched = ftouched;
    } else {
      mesh.nodes = std::move(first);
    }
  }
  if (o.guard) {
    Nodes now = mesh.nodes;
    mesh.nodes = saved;
    r.invalid_before = count_invalid(mesh, touched);
    if (r.invalid_after <= r.invalid_before) mesh.nodes = std::move(now);
    else { r.kept = false; r.moved = 0; }
  }
  if (report) *report = r;
  return Status::Ok();
}

}  // namespace geode
