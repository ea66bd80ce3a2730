// Validation of a hex mesh; see validate.h.
#include "mesher/core/validate.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>

#include "mesher/core/face_incidences.h"
#include "mesher/core/hex_table.h"
#include "mesher/core/topology.h"

namespace geode {
namespace {

std::uint64_t pack(Index a, Index b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint32_t>(b);
}

void note(std::size_t& count, Index& first, Index what) {
  if (count++ == 0) first = what;
}

bool bad_indices(const Mesh& mesh, ConformityReport& r) {
  const Index n = mesh.nodes.size();
  for (Index h = 0; h < mesh.num_hexes(); ++h)
    for (Index v : mesh.hexes[h])
      if (v < 0 || v >= n) {
        note(r.bad_node_index, r.first_bad_index_hex, h);
        break;
      }
  return r.bad_node_index > 0;
}

// Repeated corners within a hex, and hexes with the node set of an earlier hex (sorted 8 ids as
// four 64-bit keys, sorted with the hex index as the last key).
void check_hex_sets(const Mesh& mesh, ConformityReport& r) {
  struct Key {
    std::array<std::uint64_t, 4> k;
    Index h;
    bool operator<(const Key& o) const { return k != o.k ? k < o.k : h < o.h; }
  };
  std::vector<Key> keys(mesh.hexes.size());
  for (Index h = 0; h < mesh.num_hexes(); ++h) {
    Hex s = mesh.hexes[h];
    std::sort(s.begin(), s.end());
    if (std::adjacent_find(s.begin(), s.end()) != s.end())
      note(r.hexes_with_repeated_nodes, r.first_repeated_hex, h);
    keys[h] = {{pack(s[0], s[1]), pack(s[2], s[3]), pack(s[4], s[5]), pack(s[6], s[7])}, h};
  }
  std::sort(keys.begin(), keys.end());
  std::vector<Index> dup;
  for (std::size_t i = 1; i < keys.size(); ++i)
    if (keys[i].k == keys[i - 1].k) dup.push_back(keys[i].h);
  r.duplicate_hexes = dup.size();
  if (!dup.empty()) r.first_duplicate_hex = *std::min_element(dup.begin(), dup.end());
}

// hexq.py's test of an interior face: rotate each hex's view of it to start at its lowest node;
// the same successor means the same direction (orientation mismatch), a different opposite node
// means a different cycle (topology mismatch).
void check_face_pairs(const FaceTopology& t, const Mesh& mesh, ConformityReport& r) {
  auto view = [&](Index inc, Index& next, Index& opp) {
    Quad q;
    for (int c = 0; c < 4; ++c) q[c] = mesh.hexes[t.inc_hex[inc]][kHexFaces[t.inc_side[inc]][c]];
    const int k = static_cast<int>(std::min_element(q.begin(), q.end()) - q.begin());
    next = q[(k + 1) % 4];
    opp = q[(k + 2) % 4];
  };
  const Index faces = static_cast<Index>(t.offsets.size()) - 1;  // also of build_face_incidences
  for (Index f = 0; f < faces; ++f) {
    const Index n = t.num_incidences(f);
    ++r.faces;
    if (n == 1) ++r.boundary_faces;
    if (n > 2) note(r.nonmanifold_faces, r.first_nonmanifold_hex, t.inc_hex[t.offsets[f]]);
    if (n != 2) continue;
    ++r.interior_faces;
    Index n0, o0, n1, o1;
    view(t.offsets[f], n0, o0);
    view(t.offsets[f] + 1, n1, o1);
    if (o0 != o1) note(r.face_topology_mismatch, r.first_topology_hex, t.inc_hex[t.offsets[f]]);
    else if (n0 == n1) note(r.orientation_mismatch, r.first_orientation_hex, t.inc_hex[t.offsets[f]]);
  }
}

Index find_root(std::vector<Index>& parent, Index i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

}  // namespace

std::size_t count_duplicate_nodes(const Nodes& nodes, const std::vector<Index>& which, double tol,
                                  Index* first) {
  if (first) *first = kNone;
  if (which.size() < 2 || !(tol > 0.0)) return 0;
  Vec3 lo = nodes.point(which[0]), hi = lo;
  for (Index i : which) {
    lo = lo.cwiseMin(nodes.point(i));
    hi = hi.cwiseMax(nodes.point(i));
  }
  // Cells of size >= tol hold every pair within tol in 27 neighbouring cells; coarsen them so the
  // integer cell coordinates stay far from overflow (distances are still compared exactly).
  const double cell = std::max(tol, 1e-15 * (hi - lo).maxCoeff());
  struct Cell {
    std::int64_t x, y, z;
    Index node;
    bool operator<(const Cell& o) const {
      if (x != o.x) return x < o.x;
      if (y != o.y) return y < o.y;
      if (z != o.z) return z < o.z;
      return node < o.node;
    }
  };
  std::vector<Cell> cells(which.size());
  for (std::size_t k = 0; k < which.size(); ++k) {
    const Vec3 q = (nodes.point(which[k]) - lo) / cell;
    cells[k] = {static_cast<std::int64_t>(std::floor(q.x())), static_cast<std::int64_t>(std::floor(q.y())),
                static_cast<std::int64_t>(std::floor(q.z())), which[k]};
  }
  std::sort(cells.begin(), cells.end());
  std::vector<Index> parent(nodes.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto join = [&](const Cell& c, const Cell& o) {
    if ((nodes.point(o.node) - nodes.point(c.node)).cwiseAbs().maxCoeff() > tol) return;
    const Index a = find_root(parent, o.node), b = find_root(parent, c.node);
    parent[std::max(a, b)] = std::min(a, b);  // the root is the lowest index
  };
  // Every pair in neighbouring cells once: the cells after c in its own (x, y) column up to z + 1
  // (contiguous in the sorted order), and the cells z - 1 .. z + 1 of the four columns after it
  // (one search each; a column's cells are contiguous too). The clusters depend only on the pairs.
  constexpr int kAhead[4][2] = {{0, 1}, {1, -1}, {1, 0}, {1, 1}};
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const Cell& c = cells[i];
    for (std::size_t j = i + 1;
         j < cells.size() && cells[j].x == c.x && cells[j].y == c.y && cells[j].z <= c.z + 1; ++j)
      join(c, cells[j]);
    for (const auto& d : kAhead) {
      const Cell probe{c.x + d[0], c.y + d[1], c.z - 1, std::numeric_limits<Index>::min()};
      for (auto it = std::lower_bound(cells.begin(), cells.end(), probe);
           it != cells.end() && it->x == probe.x && it->y == probe.y && it->z <= c.z + 1; ++it)
        join(c, *it);
    }
  }
  std::size_t count = 0;
  Index lowest = kNone;
  for (Index i : which)
    if (find_root(parent, i) != i) {
      ++count;
      if (lowest == kNone || i < lowest) lowest = i;
    }
  if (first) *first = lowest;
  return count;
}

namespace {

// Unused nodes, and duplicates among the used ones.
void check_nodes(const Mesh& mesh, const ConformityOptions& options, ConformityReport& r) {
  std::vector<char> used(mesh.nodes.size(), 0);
  for (const Hex& h : mesh.hexes)
    for (Index v : h) used[v] = 1;
  std::vector<Index> which;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (Index v = 0; v < mesh.nodes.size(); ++v) {
    if (!used[v]) {
      note(r.unused_nodes, r.first_unused_node, v);
      continue;
    }
    which.push_back(v);
    lo = lo.cwiseMin(mesh.nodes.point(v));
    hi = hi.cwiseMax(mesh.nodes.point(v));
  }
  if (!which.empty())
    r.duplicate_nodes = count_duplicate_nodes(mesh.nodes, which,
                                              options.duplicate_tol * (hi - lo).norm(),
                                              &r.first_duplicate_node);
}

}  // namespace

ConformityReport check_conformity(const Mesh& mesh, const ConformityOptions& options,
                                  const Context& ctx) {
  ConformityReport r;
  if (bad_indices(mesh, r)) return r;
  check_hex_sets(mesh, r);
  check_face_pairs(build_faces(mesh.hexes, ctx), mesh, r);
  check_nodes(mesh, options, r);
  return r;
}

WatertightReport check_watertight(const std::vector<Quad>& quads) {
  WatertightReport r;
  r.faces = quads.size();
  const QuadEdges e = quad_edges(quads);
  r.edges = e.edges.size();
  std::vector<Index> nodes;
  nodes.reserve(4 * quads.size());
  for (const Quad& q : quads) nodes.insert(nodes.end(), q.begin(), q.end());
  std::sort(nodes.begin(), nodes.end());
  r.nodes = static_cast<std::size_t>(std::unique(nodes.begin(), nodes.end()) - nodes.begin());
  for (std::size_t i = 0; i < e.edges.size(); ++i) {
    const Index uses = e.forward[i] + e.backward[i];
    const bool open = uses == 1, over = uses > 2, same = e.forward[i] > 1 || e.backward[i] > 1;
    r.open_edges += open;
    r.nonmanifold_edges += over;
    r.same_direction_edges += same;
    if ((open || over || same) && r.first_bad_edge[0] == kNone) r.first_bad_edge = e.edges[i];
  }
  r.euler_characteristic = static_cast<long>(r.nodes) - static_cast<long>(r.edges) +
                           static_cast<long>(r.faces);
  return r;
}

WatertightReport check_watertight(const Mesh& mesh, const Context& ctx) {
  return check_watertight(boundary_faces(build_faces(mesh.hexes, ctx)).quads);
}

// ---------------------------------------------------------------------------- CAD
namespace {

// |eval(owner params) - node| for a node owned by a vertex, curve or face; -1 otherwise.
double owner_error(const Nodes& nodes, Index i, const CadQuery& cad) {
  const Vec3 p = nodes.point(i);
  switch (nodes.owner_dim[i]) {
    case OwnerDim::kVertex: return (cad.vertex_point(nodes.owner_id[i]) - p).norm();
    case OwnerDim::kCurve: return (cad.eval_curve(nodes.owner_id[i], nodes.u[i]).p - p).norm();
    case OwnerDim::kSurface:
      return (cad.eval_face(nodes.owner_id[i], nodes.u[i], nodes.v[i]).p - p).norm();
    default: return -1.0;
  }
}

// Distance to the CAD by projection onto the owner (warm-started from the stored parameters), or
// onto the nearest of `faces` when the node has no vertex/curve/face owner; -1 if it failed.
double cad_distance(const Nodes& nodes, Index i, const CadQuery& cad,
                    const std::vector<Index>& faces) {
  const Vec3 p = nodes.point(i);
  Projection pr;
  switch (nodes.owner_dim[i]) {
    case OwnerDim::kVertex: return (cad.vertex_point(nodes.owner_id[i]) - p).norm();
    case OwnerDim::kCurve: pr = cad.project_to_curve(nodes.owner_id[i], p, nodes.u[i]); break;
    case OwnerDim::kSurface:
      pr = cad.project_to_face(nodes.owner_id[i], p, std::array<double, 2>{nodes.u[i], nodes.v[i]});
      break;
    default: pr = cad.project_to_faces(faces, p); break;
  }
  return pr.ok ? (pr.p - p).norm() : -1.0;
}

std::vector<Index> boundary_node_list(const std::vector<Quad>& quads) {
  std::vector<Index> nodes;
  nodes.reserve(4 * quads.size());
  for (const Quad& q : quads) nodes.insert(nodes.end(), q.begin(), q.end());
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  return nodes;
}

template <class Body>
void for_each_index(std::size_t n, const Context& ctx, const Body& body) {
  tbb::task_arena arena(std::max(1, ctx.threads));
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t i = r.begin(); i != r.end(); ++i) body(i);
                      });
  });
}

// check_cad with the boundary quads given (the hexes' boundary faces, or mesh.quads).
CadCheckReport check_cad_on(const Mesh& mesh, const std::vector<Quad>& boundary, const CadQuery& cad,
                            const CadCheckOptions& options, const Context& ctx) {
  CadCheckReport r;
  const Nodes& nodes = mesh.nodes;
  const Index n = nodes.size();
  r.bbox_diagonal = options.bbox_diagonal;
  if (!(r.bbox_diagonal > 0.0) && n > 0) {
    Vec3 lo = nodes.point(0), hi = lo;
    for (Index i = 1; i < n; ++i) {
      lo = lo.cwiseMin(nodes.point(i));
      hi = hi.cwiseMax(nodes.point(i));
    }
    r.bbox_diagonal = (hi - lo).norm();
  }
  const double diag = r.bbox_diagonal > 0.0 ? r.bbox_diagonal : 1.0;
  std::vector<double> err(n);
  for_each_index(n, ctx, [&](std::size_t i) { err[i] = owner_error(nodes, static_cast<Index>(i), cad); });
  for (Index i = 0; i < n; ++i) {
    if (err[i] < 0.0) continue;
    ++r.owned_nodes;
    r.max_owner_error = std::max(r.max_owner_error, err[i] / diag);
    if (!(err[i] <= options.tol * diag)) note(r.off_owner, r.first_off_owner, i);
  }
  std::vector<Index> faces = options.faces;
  if (faces.empty())
    for (Index f = 0; f < cad.num_faces(); ++f) faces.push_back(f);
  const std::vector<Index> bnd = boundary_node_list(boundary);
  std::vector<double> dist(bnd.size());
  for_each_index(bnd.size(), ctx, [&](std::size_t k) { dist[k] = cad_distance(nodes, bnd[k], cad, faces); });
  double sum = 0.0;
  for (std::size_t k = 0; k < bnd.size(); ++k) {
    if (dist[k] < 0.0) {
      ++r.projection_failures;
      continue;
    }
    ++r.boundary_nodes;
    sum += dist[k];
    if (r.worst_node == kNone || dist[k] / diag > r.max_distance) {
      r.max_distance = dist[k] / diag;
      r.worst_node = bnd[k];
    }
  }
  r.mean_distance = r.boundary_nodes ? sum / diag / static_cast<double>(r.boundary_nodes) : 0.0;
  return r;
}

}  // namespace

CadCheckReport check_cad(const Mesh& mesh, const CadQuery& cad, const CadCheckOptions& options,
                         const Context& ctx) {
  return check_cad_on(mesh, mesh.hexes.empty() ? mesh.quads : boundary_faces(build_faces(mesh.hexes, ctx)).quads,
                      cad, options, ctx);
}

MeshChecks check_mesh(const Mesh& mesh, const CadQuery& cad, const CadCheckOptions& cad_options,
                      const ConformityOptions& options, const Context& ctx) {
  MeshChecks r;
  std::vector<Quad> boundary;
  if (!bad_indices(mesh, r.conformity)) {
    {
      const FaceTopology t = build_face_incidences(mesh.hexes, ctx);
      check_face_pairs(t, mesh, r.conformity);
      for (std::size_t f = 0; f + 1 < t.offsets.size(); ++f) {  // boundary_faces' quads
        if (t.num_incidences(static_cast<Index>(f)) != 1) continue;
        const Index i = t.offsets[f];
        Quad q;
        for (int c = 0; c < 4; ++c) q[c] = mesh.hexes[t.inc_hex[i]][kHexFaces[t.inc_side[i]][c]];
        boundary.push_back(q);
      }
    }
    check_hex_sets(mesh, r.conformity);
    check_nodes(mesh, options, r.conformity);
    r.watertight = check_watertight(boundary);
  }
  r.cad = check_cad_on(mesh, mesh.hexes.empty() ? mesh.quads : boundary, cad, cad_options, ctx);
  return r;
}

}  // namespace geode
