// Mid-edge nodes by the owner rule and projection onto the CAD; see order2.h.
#include "mesher/core/order2.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cstdint>

#include "mesher/core/hex_table.h"
#include "mesher/core/owner_rule.h"
#include "mesher/core/topology.h"

namespace geode {
namespace {

using Key = std::uint64_t;

Key edge_key(Index a, Index b) {
  if (a > b) std::swap(a, b);
  return (static_cast<Key>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}
Index key_lo(Key k) { return static_cast<Index>(k >> 32); }
Index key_hi(Key k) { return static_cast<Index>(k & 0xffffffffu); }

Index find_edge(const std::vector<Key>& keys, Index a, Index b) {
  return static_cast<Index>(std::lower_bound(keys.begin(), keys.end(), edge_key(a, b)) -
                            keys.begin());
}

bool indices_valid(const Mesh& mesh) {
  const Index n = mesh.nodes.size();
  auto ok = [n](Index v) { return v >= 0 && v < n; };
  for (const Hex& h : mesh.hexes)
    if (!std::all_of(h.begin(), h.end(), ok)) return false;
  for (const Quad& q : mesh.quads)
    if (!std::all_of(q.begin(), q.end(), ok)) return false;
  return true;
}

// The sorted unique edges of the hexes and quads.
std::vector<Key> all_edges(const Mesh& mesh) {
  std::vector<Key> keys;
  keys.reserve(12 * mesh.hexes.size() + 4 * mesh.quads.size());
  for (const Hex& h : mesh.hexes)
    for (const auto& e : kHexEdges) keys.push_back(edge_key(h[e[0]], h[e[1]]));
  for (const Quad& q : mesh.quads)
    for (int k = 0; k < 4; ++k) keys.push_back(edge_key(q[k], q[(k + 1) % 4]));
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  return keys;
}

// 1 for the edges of quads and of boundary hex faces.
std::vector<char> boundary_flags(const Mesh& mesh, const std::vector<Key>& keys,
                                 const Context& ctx) {
  std::vector<char> flag(keys.size(), 0);
  for (const Quad& q : mesh.quads)
    for (int k = 0; k < 4; ++k) flag[find_edge(keys, q[k], q[(k + 1) % 4])] = 1;
  if (!mesh.hexes.empty()) {
    const BoundaryFaces b = boundary_faces(build_faces(mesh.hexes, ctx));
    for (const Quad& q : b.quads)
      for (int k = 0; k < 4; ++k) flag[find_edge(keys, q[k], q[(k + 1) % 4])] = 1;
  }
  return flag;
}

// The CAD volume of the lowest-index hex using each edge (kNone for quad-only edges).
std::vector<Index> edge_volumes(const Mesh& mesh, const std::vector<Key>& keys) {
  std::vector<Index> vol(keys.size(), kNone);
  std::vector<char> set(keys.size(), 0);
  for (std::size_t h = 0; h < mesh.hexes.size(); ++h) {
    const Index v = mesh.hex_block.empty() || mesh.blocks.empty()
                        ? kNone
                        : mesh.blocks[mesh.hex_block[h]].volume;
    for (const auto& e : kHexEdges) {
      const Index k = find_edge(keys, mesh.hexes[h][e[0]], mesh.hexes[h][e[1]]);
      if (!set[k]) { set[k] = 1; vol[k] = v; }
    }
  }
  return vol;
}

enum class Kind : std::int8_t { kVolume, kCad, kFailed, kRefused };

struct MidNode {
  Vec3 p = Vec3::Zero();
  Owner owner;
  Kind kind = Kind::kVolume;
  double move_rel = 0.0;
};

MidNode mid_node(const Nodes& nd, Index a, Index b, bool boundary, Index volume,
                 const CadQuery* cad, const Order2Options& opt) {
  MidNode m;
  const Vec3 pa = nd.point(a), pb = nd.point(b);
  m.p = 0.5 * (pa + pb);
  m.owner = {OwnerDim::kVolume, volume, 0.0, 0.0};
  if (!boundary || !cad) return m;
  const Owner o = derive_owner({owner_parent(nd, a), owner_parent(nd, b)}, *cad, volume);
  if (o.dim == OwnerDim::kVolume || o.dim == OwnerDim::kNone) return m;
  const ProjectedNode pr = project_new_node(o, m.p, *cad);
  if (!pr.ok) { m.kind = Kind::kFailed; return m; }
  const double len = (pb - pa).norm();
  const double rel = len > 0.0 ? pr.distance / len : 0.0;
  if (rel > opt.max_move) { m.kind = Kind::kRefused; return m; }
  m.p = pr.point;
  m.owner = pr.owner;
  m.kind = Kind::kCad;
  m.move_rel = rel;
  return m;
}

}  // namespace

Status make_order2(Mesh& mesh, const CadQuery* cad, const Order2Options& options,
                   MidEdgeNodes& out, Order2Report& report, const Context& ctx) {
  if (!indices_valid(mesh))
    return Status::BadInput("make_order2: an element names a node that does not exist");
  report = {};
  const std::vector<Key> keys = all_edges(mesh);
  const std::vector<char> boundary = boundary_flags(mesh, keys, ctx);
  const std::vector<Index> volume = edge_volumes(mesh, keys);
  const Index ne = static_cast<Index>(keys.size());
  std::vector<MidNode> mids(ne);
  tbb::task_arena arena(std::max(1, ctx.threads));
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<Index>(0, ne, 256), [&](const tbb::blocked_range<Index>& r) {
      for (Index e = r.begin(); e != r.end(); ++e)
        mids[e] = mid_node(mesh.nodes, key_lo(keys[e]), key_hi(keys[e]), boundary[e] != 0,
                           volume[e], cad, options);
    });
  });
  const Index first = mesh.nodes.size();
  mesh.nodes.reserve(static_cast<std::size_t>(first) + ne);
  for (Index e = 0; e < ne; ++e) {
    const MidNode& m = mids[e];
    mesh.nodes.add(m.p, m.owner);
    report.boundary_edges += boundary[e] != 0;
    report.on_curve += m.owner.dim == OwnerDim::kCurve;
    report.on_face += m.owner.dim == OwnerDim::kSurface;
    report.in_volume += m.owner.dim == OwnerDim::kVolume;
    report.projection_failures += m.kind == Kind::kFailed;
    report.refused += m.kind == Kind::kRefused;
    report.max_move_rel = std::max(report.max_move_rel, m.move_rel);
  }
  report.edges = ne;
  out.hex.resize(mesh.hexes.size());
  for (std::size_t h = 0; h < mesh.hexes.size(); ++h)
    for (int e = 0; e < 12; ++e)
      out.hex[h][e] = first + find_edge(keys, mesh.hexes[h][kHexEdges[e][0]],
                                        mesh.hexes[h][kHexEdges[e][1]]);
  out.quad.resize(mesh.quads.size());
  for (std::size_t q = 0; q < mesh.quads.size(); ++q)
    for (int k = 0; k < 4; ++k)
      out.quad[q][k] = first + find_edge(keys, mesh.quads[q][k], mesh.quads[q][(k + 1) % 4]);
  if (report.projection_failures > 0 || report.refused > 0)
    return Status::Warning(std::to_string(report.projection_failures) + " projection failures and " +
                           std::to_string(report.refused) +
                           " refused moves: those mid-edge nodes are straight midpoints");
  return Status::Ok();
}

}  // namespace geode
