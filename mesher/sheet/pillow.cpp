// Pillowing; see pillow.h.
#include "mesher/sheet/pillow.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "mesher/core/hex_table.h"
#include "mesher/core/quality.h"
#include "mesher/core/topology.h"

namespace geode {
namespace {

struct PillowQuad {
  Quad q;          // outward from the shrink set, original nodes
  Index hex;       // the shrink-set hex
  int side;
};

// The pillow surface: faces between the shrink set and the rest, plus (at_boundary) the shrink
// set's faces on the mesh boundary, in face order.
std::vector<PillowQuad> pillow_surface(const FaceTopology& faces, const std::vector<char>& in,
                                       bool at_boundary, const std::vector<char>& extra) {
  std::vector<PillowQuad> out;
  for (Index f = 0; f < faces.num_faces(); ++f) {
    const Index b = faces.offsets[f], n = faces.num_incidences(f);
    Index inside = kNone, count = 0;
    for (Index i = b; i < b + n; ++i)
      if (in[faces.inc_hex[i]]) { inside = i; ++count; }
    if (count != 1 || n > 2) continue;
    if (n == 1 && !at_boundary &&
        (extra.empty() || !extra[6 * static_cast<std::size_t>(faces.inc_hex[b]) + faces.inc_side[b]]))
      continue;
    out.push_back({Quad{}, faces.inc_hex[inside], faces.inc_side[inside]});
  }
  return out;
}

Vec3 quad_normal(const Nodes& n, const Quad& q) {  // area-weighted
  return 0.5 * (n.point(q[2]) - n.point(q[0])).cross(n.point(q[3]) - n.point(q[1]));
}

double min_sj_at(const Mesh& m, const NodeHexes& nh, Index node) {
  double s = 1.0;
  for (Index i = nh.offsets[node]; i < nh.offsets[node + 1]; ++i)
    s = std::min(s, hex_valid_exact(m.hex_points(nh.hexes[i])) ? hex_scaled_jacobian(m.hex_points(nh.hexes[i])) : -2.0);
  return s;
}

// Laplacian smoothing of the copies over their hex-edge neighbours, guarded by the local minimum
// scaled Jacobian (a move that lowers it is undone). Node order: deterministic.
Index smooth_copies(Mesh& m, Index first_copy, int passes) {
  const NodeHexes nh = node_to_hex(m.hexes, m.nodes.size());
  Index moves = 0;
  std::vector<Index> nb;
  for (int pass = 0; pass < passes; ++pass)
    for (Index v = first_copy; v < m.nodes.size(); ++v) {
      nb.clear();
      for (Index i = nh.offsets[v]; i < nh.offsets[v + 1]; ++i) {
        const Hex& h = m.hexes[nh.hexes[i]];
        for (const auto& e : kHexEdges) {
          if (h[e[0]] == v) nb.push_back(h[e[1]]);
          if (h[e[1]] == v) nb.push_back(h[e[0]]);
        }
      }
      std::sort(nb.begin(), nb.end());
      nb.erase(std::unique(nb.begin(), nb.end()), nb.end());
      if (nb.empty()) continue;
      Vec3 c = Vec3::Zero();
      for (Index w : nb) c += m.nodes.point(w);
      c /= static_cast<double>(nb.size());
      const Vec3 old = m.nodes.point(v);
      const double before = min_sj_at(m, nh, v);
      m.nodes.set_point(v, 0.5 * (old + c));
      if (min_sj_at(m, nh, v) < before) m.nodes.set_point(v, old);
      else ++moves;
    }
  return moves;
}

// The far end of the hex edge at v, in a shrink-set hex, that points most against n (ties: the
// lowest node id); kNone when v has no shrink-set hex.
Index edge_against(const Mesh& mesh, const NodeHexes& nh, const std::vector<char>& in, Index v,
                   const Vec3& n) {
  Index best = kNone;
  double bd = -2;
  for (Index i = nh.offsets[v]; i < nh.offsets[v + 1]; ++i) {
    const Hex& h = mesh.hexes[nh.hexes[i]];
    if (!in[nh.hexes[i]]) continue;
    for (const auto& e : kHexEdges) {
      const Index w = h[e[0]] == v ? h[e[1]] : h[e[1]] == v ? h[e[0]] : kNone;
      if (w == kNone) continue;
      const Vec3 d = mesh.nodes.point(w) - mesh.nodes.point(v);
      const double c2 = -d.normalized().dot(n);
      if (c2 > bd || (c2 == bd && w < best)) { bd = c2; best = w; }
    }
  }
  return best;
}

// The smallest extent along -n of the hex edges at v, in shrink-set hexes, that point within 60
// degrees of -n (0 when none does): how deep the shallowest cell at v reaches into the set.
double inward_depth(const Mesh& mesh, const NodeHexes& nh, const std::vector<char>& in, Index v,
                    const Vec3& n) {
  double depth = 0;
  for (Index i = nh.offsets[v]; i < nh.offsets[v + 1]; ++i) {
    if (!in[nh.hexes[i]]) continue;
    const Hex& h = mesh.hexes[nh.hexes[i]];
    for (const auto& e : kHexEdges) {
      const Index w = h[e[0]] == v ? h[e[1]] : h[e[1]] == v ? h[e[0]] : kNone;
      if (w == kNone) continue;
      const Vec3 d = mesh.nodes.point(w) - mesh.nodes.point(v);
      const double a = -d.dot(n);
      if (a > 0.5 * d.norm() && (depth == 0 || a < depth)) depth = a;
    }
  }
  return depth;
}

// Copies along the shrink set's hex edges (PillowOptions::edge_fraction). `copy` maps a surface
// node to its copy id (>= nn), others kNone.
void place_along_edges(const Mesh& mesh, const std::vector<PillowQuad>& surface,
                       const std::vector<char>& in, const std::vector<Index>& copy, double f,
                       bool follow_folds, Mesh& out, PillowReport& rep) {
  const Index nn = mesh.nodes.size();
  const NodeHexes nh = node_to_hex(mesh.hexes, nn);
  std::vector<std::vector<Vec3>> normals(out.nodes.size() - nn);
  for (const PillowQuad& p : surface) {
    const Vec3 n = quad_normal(mesh.nodes, p.q).normalized();
    for (Index v : p.q) {
      auto& cs = normals[copy[v] - nn];
      bool merged = false;
      for (Vec3& c : cs)
        if (c.normalized().dot(n) > std::cos(40.0 * M_PI / 180.0)) { c += n; merged = true; break; }
      if (!merged) cs.push_back(n);
    }
  }
  rep.parent_offsets.assign(1, 0);
  rep.parents.clear();
  for (Index v = 0; v < nn; ++v) {
    if (copy[v] == kNone) continue;
    std::vector<Index> far;
    Vec3 x = mesh.nodes.point(v);
    for (const Vec3& c : normals[copy[v] - nn]) {
      const Vec3 n = c.normalized();
      const Index best = edge_against(mesh, nh, in, v, n);
      if (best == kNone || std::find(far.begin(), far.end(), best) != far.end()) continue;
      far.push_back(best);
      const Vec3 e = mesh.nodes.point(best) - mesh.nodes.point(v);
      const double depth = follow_folds ? inward_depth(mesh, nh, in, v, n) : 0.0;
      if (follow_folds && depth > 0 && -e.dot(n) > 0) x += e * (f * depth / -e.dot(n));
      else x += f * e;
    }
    out.nodes.set_point(copy[v], x);
    rep.parents.insert(rep.parents.end(), far.begin(), far.end());
    rep.parent_offsets.push_back(static_cast<Index>(rep.parents.size()));
  }
}

}  // namespace

Status pillow(const Mesh& mesh, const std::vector<Index>& shrink_set, const PillowOptions& options,
              Mesh& out, const Context& ctx, PillowReport* report) {
  const Index nh = mesh.num_hexes(), nn = mesh.nodes.size();
  if (shrink_set.empty()) return Status::BadInput("pillow: the shrink set is empty");
  std::vector<char> in(nh, 0);
  for (Index h : shrink_set) {
    if (h < 0 || h >= nh) return Status::BadInput("pillow: hex " + std::to_string(h) + " does not exist");
    in[h] = 1;
  }
  const FaceTopology faces = build_faces(mesh.hexes, ctx);
  std::vector<char> extra;
  if (!options.boundary_sides.empty()) {
    extra.assign(6 * static_cast<std::size_t>(nh), 0);
    for (const auto& [h, s] : options.boundary_sides)
      if (h >= 0 && h < nh && s >= 0 && s < 6) extra[6 * static_cast<std::size_t>(h) + s] = 1;
  }
  std::vector<PillowQuad> surface = pillow_surface(faces, in, options.at_boundary, extra);
  if (surface.empty()) return Status::BadInput("pillow: the shrink set has no boundary quad to pillow");
  for (PillowQuad& p : surface)
    for (int c = 0; c < 4; ++c) p.q[c] = mesh.hexes[p.hex][kHexFaces[p.side][c]];

  // Copies of the surface nodes, numbered in node order; normals and lengths accumulated.
  std::vector<Index> copy(nn, kNone);
  for (const PillowQuad& p : surface)
    for (Index v : p.q) copy[v] = 0;
  out = mesh;
  Index next = nn;
  for (Index v = 0; v < nn; ++v)
    if (copy[v] == 0) copy[v] = next++;
  std::vector<Vec3> normal(next - nn, Vec3::Zero());
  std::vector<double> length(next - nn, 0.0);
  std::vector<int> uses(next - nn, 0);
  for (const PillowQuad& p : surface) {
    const Vec3 nq = quad_normal(mesh.nodes, p.q);
    for (int c = 0; c < 4; ++c) {
      const Index k = copy[p.q[c]] - nn;
      normal[k] += nq;
      length[k] += (mesh.nodes.point(p.q[(c + 1) % 4]) - mesh.nodes.point(p.q[c])).norm() +
                   (mesh.nodes.point(p.q[(c + 3) % 4]) - mesh.nodes.point(p.q[c])).norm();
      uses[k] += 2;
    }
  }
  out.nodes.resize(next);
  for (Index v = 0; v < nn; ++v) {
    if (copy[v] == kNone) continue;
    const Index k = copy[v] - nn;
    const double len = length[k] / uses[k];
    const Vec3 dir = normal[k].norm() > 0 ? Vec3(normal[k].normalized()) : Vec3::Zero();
    out.nodes.set_point(copy[v], mesh.nodes.point(v) - options.offset * len * dir);
    const Index vol = mesh.blocks.empty() ? kNone : mesh.blocks[0].volume;
    out.nodes.set_owner(copy[v], {OwnerDim::kVolume, vol, 0.0, 0.0});
  }
  PillowReport rep;
  for (Index v = 0; v < nn; ++v)
    if (copy[v] != kNone) rep.copied.push_back(v);
  if (options.edge_fraction > 0) place_along_edges(mesh, surface, in, copy, options.edge_fraction, options.follow_folds, out, rep);
  // The shrink set takes the copies; one new hex per pillow quad, copy below and original above.
  for (Index h = 0; h < nh; ++h)
    if (in[h])
      for (Index& v : out.hexes[h])
        if (copy[v] != kNone) v = copy[v];
  for (const PillowQuad& p : surface) {
    const Quad& q = p.q;
    out.hexes.push_back({copy[q[0]], copy[q[1]], copy[q[2]], copy[q[3]], q[0], q[1], q[2], q[3]});
    out.hex_block.push_back(p.hex < static_cast<Index>(mesh.hex_block.size()) ? mesh.hex_block[p.hex] : 0);
    rep.source_hex.push_back(p.hex);
  }
  // Boundary sides of the shrink set moved to the pillow hexes' outer side.
  if (options.at_boundary && !mesh.side_sets.empty()) {
    std::vector<Index> pillow_of(6 * static_cast<std::size_t>(nh), kNone);
    for (std::size_t i = 0; i < surface.size(); ++i)
      pillow_of[6 * surface[i].hex + surface[i].side] = nh + static_cast<Index>(i);
    for (SideSet& ss : out.side_sets)
      for (std::size_t i = 0; i < ss.hex.size(); ++i) {
        const Index p = pillow_of[6 * static_cast<std::size_t>(ss.hex[i]) + ss.side[i]];
        if (p != kNone) { ss.hex[i] = p; ss.side[i] = 5; }
      }
  }
  const bool smooth = options.smoothing_passes > 0 && options.edge_fraction <= 0;
  rep.smoothing_moves = smooth ? smooth_copies(out, nn, options.smoothing_passes) : 0;
  rep.pillow_quads = static_cast<Index>(surface.size());
  rep.new_nodes = next - nn;
  if (report) *report = std::move(rep);
  return Status::Ok();
}

}  // namespace geode
