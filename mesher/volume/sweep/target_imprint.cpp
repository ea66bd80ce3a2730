// See target_imprint.h.
#include "mesher/volume/sweep/target_imprint.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "mesher/surface/mesh_face.h"
#include "mesher/volume/route/face_shared.h"

namespace geode::volume {
namespace {

using UV = std::array<double, 2>;
using Loop = std::vector<Index>;

// Closed loops of undirected edges in which every node has two edges; open or branching chains are
// dropped. Each loop starts at its lowest node and goes on to its lower neighbour (deterministic).
std::vector<Loop> closed_loops(const std::set<std::pair<Index, Index>>& edges) {
  std::map<Index, std::vector<Index>> adj;
  for (const auto& [a, b] : edges) {
    adj[a].push_back(b);
    adj[b].push_back(a);
  }
  std::vector<Loop> out;
  std::set<Index> seen;
  for (auto& [start, nb] : adj) {
    if (seen.count(start)) continue;
    Loop loop{start};
    seen.insert(start);
    bool closed = nb.size() == 2;
    Index prev = start, cur = nb.size() == 2 ? std::min(nb[0], nb[1]) : kNone;
    while (closed && cur != start) {
      const std::vector<Index>& n = adj[cur];
      if (n.size() != 2 || seen.count(cur)) {
        closed = false;
        break;
      }
      seen.insert(cur);
      loop.push_back(cur);
      const Index next = n[0] == prev ? n[1] : n[0];
      prev = cur;
      cur = next;
    }
    if (closed) out.push_back(loop);
  }
  return out;
}

// Face loops of one face's quads, face on the left (rim_edges, chained).
Status face_loops_of(const std::vector<Quad>& quads, std::vector<Loop>& loops) {
  std::map<Index, Index> next;
  for (const auto& e : rim_edges(quads))
    if (!next.emplace(e[0], e[1]).second) return Status::Failed("the face's rim touches itself");
  std::set<Index> seen;
  for (const auto& [start, n] : next) {
    if (seen.count(start)) continue;
    Loop loop;
    for (Index c = start; !seen.count(c);) {
      seen.insert(c);
      loop.push_back(c);
      const auto it = next.find(c);
      if (it == next.end()) return Status::Failed("the face's rim is open");
      c = it->second;
    }
    loops.push_back(loop);
  }
  return Status::Ok();
}

double signed_area(const std::vector<UV>& p) {
  double a = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const UV& s = p[i];
    const UV& t = p[(i + 1) % p.size()];
    a += s[0] * t[1] - t[0] * s[1];
  }
  return 0.5 * a;
}

bool inside(const std::vector<UV>& poly, const UV& q) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const UV& a = poly[i];
    const UV& b = poly[j];
    if ((a[1] > q[1]) != (b[1] > q[1]) &&
        q[0] < (b[0] - a[0]) * (q[1] - a[1]) / (b[1] - a[1]) + a[0])
      in = !in;
  }
  return in;
}

// A projected rim loop on its source face.
struct Projected {
  Index level = kNone;  // the target's
  Index face = kNone;   // the source it lands on
  Loop rim;             // target rim nodes
  std::vector<Vec3> p;  // their projections onto the face
  std::vector<UV> uv;
};

// The side columns from layer b down to layer a: the column nodes on the rims of the caps at b
// that a column reaches, each walked down b - a layers (xb at b, xa at a).
void columns_down(const std::unordered_map<Index, Index>& down, const Nodes& nodes,
                  const std::set<Index>& arriving_at_b, Index b, Index a, std::vector<Vec3>& xb,
                  std::vector<Vec3>& xa) {
  for (Index n : arriving_at_b) {
    Index m = n;
    for (Index k = 0; k < b - a && m != kNone; ++k) {
      const auto it = down.find(m);
      m = it == down.end() ? kNone : it->second;
    }
    if (m == kNone) continue;
    xb.push_back(nodes.point(n));
    xa.push_back(nodes.point(m));
  }
}

// The point where the line from p along the sweep meets `cap`: the direction is the columns'
// b -> a displacement weighted by inverse squared distance from p (the local sweep, as
// lsq_projection.h carries residuals), the foot found by Newton on the cap's tangent plane. `off`:
// how far the cap's nearest point stays off that line (0 when the line meets the trimmed cap).
Projection along_sweep(const CadQuery& cad, Index cap, const Vec3& p, const std::vector<Vec3>& xb,
                       const std::vector<Vec3>& xa, double& off) {
  Vec3 d = Vec3::Zero();
  double w = 0.0;
  for (std::size_t i = 0; i < xb.size(); ++i) {
    const double r2 = (xb[i] - p).squaredNorm();
    const double wi = 1.0 / std::max(r2, 1e-300);
    d += wi * (xa[i] - xb[i]);
    w += wi;
  }
  Projection pr;
  off = 0.0;
  if (w <= 0 || d.norm() <= 0) return pr;
  d /= w;
  const double len = d.norm();
  const Vec3 u = d / len;
  Vec3 r = p + d;
  for (int it = 0; it < 4; ++it) {
    pr = cad.project_to_face(cap, r);
    if (!pr.ok) return pr;
    const Vec3 n = face_normal(cad, cap, pr.u, pr.v);
    const double un = u.dot(n);
    if (std::abs(un) < 1e-3) break;  // the sweep runs along the cap: no foot
    r = p + ((pr.p - p).dot(n) / un) * u;
  }
  pr = cad.project_to_face(cap, r);
  const Vec3 o = pr.p - r;
  off = o.norm();
  return pr;
}

// The mean edge length of the face's quads (the re-meshed regions' size: their boundary spacing
// rules paving, and the surface mesher's size field is not at hand here).
double mean_edge(const Nodes& nodes, const std::vector<Quad>& quads) {
  double s = 0.0;
  for (const Quad& q : quads)
    for (int e = 0; e < 4; ++e) s += (nodes.point(q[e]) - nodes.point(q[(e + 1) % 4])).norm();
  return quads.empty() ? 1.0 : s / (4.0 * double(quads.size()));
}

// Meshes one region of `face` bounded by `loops` (outer first; node ids of `out`, (u, v) given)
// into `out`, as mesh_surfaces() does a face: on a local mesh of the boundary nodes.
Status mesh_region(const CadQuery& cad, Index face, const std::vector<Loop>& loops,
                   const std::vector<std::vector<UV>>& uv, double size, Mesh& out,
                   const Context& ctx) {
  FaceBoundary b;
  b.face = face;
  Mesh local;
  std::vector<Index> global;
  std::unordered_map<Index, Index> id;
  b.loop_offsets = {0};
  for (std::size_t l = 0; l < loops.size(); ++l) {
    for (std::size_t i = 0; i < loops[l].size(); ++i) {
      const Index g = loops[l][i];
      auto [it, added] = id.emplace(g, static_cast<Index>(global.size()));
      if (added) {
        global.push_back(g);
        local.nodes.add(out.nodes.point(g), out.nodes.owner(g));
      }
      if (out.nodes.owner_dim[g] == OwnerDim::kVertex)
        b.vertex_positions.push_back(static_cast<Index>(b.loop_nodes.size()));
      b.loop_nodes.push_back(it->second);
      b.u.push_back(uv[l][i][0]);
      b.v.push_back(uv[l][i][1]);
    }
    b.loop_offsets.push_back(static_cast<Index>(b.loop_nodes.size()));
  }
  FaceMeshReport rep;
  const Status s = mesh_face(
      cad, b, [size](const Vec3&) { return size; }, FaceMeshOptions{}, local, ctx, &rep);
  if (!s.ok()) return s;
  if (rep.inverted > 0) return Status::Failed(std::to_string(rep.inverted) + " inverted quads");
  for (Index n = static_cast<Index>(global.size()); n < local.nodes.size(); ++n)
    global.push_back(out.nodes.add(local.nodes.point(n), local.nodes.owner(n)));
  for (const Quad& q : local.quads) {
    Quad g;
    for (int c = 0; c < 4; ++c) g[c] = global[q[c]];
    out.quads.push_back(g);
    out.quad_face.push_back(face);
  }
  return Status::Ok();
}

// Re-meshes source `face` of `out` with the loops `proj` (all landed on it) as hard curves.
Status remesh_source(const CadQuery& cad, Index face, std::vector<Projected*> proj, Mesh& out,
                     TargetImprint& imp, const Context& ctx) {
  const std::string where = "source face " + std::to_string(face) + ": ";
  const std::vector<Quad> old = quads_of_face(out.quads, out.quad_face, face);
  std::vector<Loop> loops;
  Status s = face_loops_of(old, loops);
  if (!s.ok()) return Status::Failed(where + s.message);
  std::vector<std::vector<UV>> uv(loops.size());
  for (std::size_t l = 0; l < loops.size(); ++l)
    for (Index n : loops[l]) uv[l].push_back(owner_uv_on_face(cad, out.nodes.owner(n), face));
  // Counter-clockwise about the outward normal is clockwise in (u, v) on a reversed face.
  const UV uv0 = uv.empty() || uv[0].empty() ? UV{0.0, 0.0} : uv[0][0];
  const FaceEval fe = cad.eval_face(face, uv0[0], uv0[1]);
  const double orient = fe.du.cross(fe.dv).dot(fe.normal) < 0 ? -1.0 : 1.0;
  auto area = [&](const std::vector<UV>& p) { return orient * signed_area(p); };
  Index outer = kNone;
  for (std::size_t l = 0; l < loops.size(); ++l) {
    if (area(uv[l]) > 0) {
      if (outer != kNone) return Status::Failed(where + "two outer loops in (u, v)");
      outer = static_cast<Index>(l);
    }
  }
  if (outer == kNone) return Status::Failed(where + "no outer loop in (u, v)");
  // Every projected loop lies inside the outer loop, outside the holes and the other projected
  // loops, and each hole lies wholly inside one projected loop or outside all.
  for (Projected* p : proj) {
    if (area(p->uv) < 0) {
      std::reverse(p->rim.begin(), p->rim.end());
      std::reverse(p->p.begin(), p->p.end());
      std::reverse(p->uv.begin(), p->uv.end());
    }
    for (const UV& q : p->uv)
      for (std::size_t l = 0; l < loops.size(); ++l)
        if (inside(uv[l], q) != (static_cast<Index>(l) == outer))
          return Status::Failed(where + "the projection of the rim through node " +
                                std::to_string(p->rim[0]) + " crosses the face's boundary");
    for (const Projected* o : proj)
      if (o != p && inside(o->uv, p->uv[0]))
        return Status::Failed(where + "projected rims nest (not imprinted)");
  }
  std::vector<Index> region(loops.size(), kNone);  // per face loop: the projected loop it is in
  for (std::size_t l = 0; l < loops.size(); ++l)
    for (std::size_t k = 0; k < proj.size(); ++k) {
      std::size_t in = 0;
      for (const UV& q : uv[l]) in += inside(proj[k]->uv, q);
      if (in > 0 && in < uv[l].size())
        return Status::Failed(where + "a projected rim crosses the face's loop through node " +
                              std::to_string(loops[l][0]));
      if (in > 0) region[l] = static_cast<Index>(k);
    }
  if (region[outer] != kNone) return Status::Failed(where + "a projected rim encloses the face");
  const double size = mean_edge(out.nodes, old);
  // The old quads go; the projected nodes are the face's own.
  std::vector<Quad> quads;
  std::vector<Index> qf;
  for (std::size_t q = 0; q < out.quads.size(); ++q)
    if (out.quad_face[q] != face) {
      quads.push_back(out.quads[q]);
      qf.push_back(out.quad_face[q]);
    }
  out.quads = std::move(quads);
  out.quad_face = std::move(qf);
  std::vector<Loop> nodes_of(proj.size());
  for (std::size_t k = 0; k < proj.size(); ++k)
    for (std::size_t i = 0; i < proj[k]->rim.size(); ++i) {
      const Index n = out.nodes.add(
          proj[k]->p[i], {OwnerDim::kSurface, face, proj[k]->uv[i][0], proj[k]->uv[i][1]});
      nodes_of[k].push_back(n);
      imp.pins.push_back({proj[k]->rim[i], n});
    }
  // Regions: outside every projected loop (reversed, as holes), and inside each.
  for (Index k = -1; k < static_cast<Index>(proj.size()); ++k) {
    std::vector<Loop> rl;
    std::vector<std::vector<UV>> ru;
    if (k < 0) {
      rl.push_back(loops[outer]);
      ru.push_back(uv[outer]);
      for (std::size_t j = 0; j < proj.size(); ++j) {
        rl.emplace_back(nodes_of[j].rbegin(), nodes_of[j].rend());
        ru.emplace_back(proj[j]->uv.rbegin(), proj[j]->uv.rend());
      }
    } else {
      rl.push_back(nodes_of[k]);
      ru.push_back(proj[k]->uv);
    }
    for (std::size_t l = 0; l < loops.size(); ++l)
      if (static_cast<Index>(l) != outer && region[l] == k) {
        rl.push_back(loops[l]);
        ru.push_back(uv[l]);
      }
    std::size_t count = 0;
    for (const Loop& l : rl) count += l.size();
    const std::string which =
        k < 0 ? "outside the projected rims"
              : "inside the projected rim through node " + std::to_string(proj[k]->rim[0]);
    if (count % 2)
      return Status::Failed(where + "the region " + which + " has an odd boundary (" +
                            std::to_string(count) + " edges): no all-quad mesh");
    s = mesh_region(cad, face, rl, ru, size, out, ctx);
    if (!s.ok()) return Status::Failed(where + "the region " + which + ": " + s.message);
  }
  imp.remeshed.push_back(face);
  return Status::Ok();
}

}  // namespace

Status imprint_target_rims(const CadQuery& cad, Index volume, const VolumeBoundary& vb,
                           const SweepLevels& lv, const Mesh& surface, Mesh& out,
                           TargetImprint& imp, const Context& ctx) {
  imp = {};
  out = Mesh{};
  const Nodes& nodes = surface.nodes;
  std::unordered_set<Index> arriving;
  std::unordered_map<Index, Index> down;
  for (const auto& [n, m] : lv.up) {
    arriving.insert(m);
    down[m] = n;
  }
  // Per level: the rim edges of its targets that no column reaches at either end, and the column
  // nodes on its caps' rims.
  std::map<Index, std::set<std::pair<Index, Index>>> free_edges;
  std::vector<std::set<Index>> arriving_at(lv.layers + 1);
  for (std::size_t c = 0; c < lv.caps.size(); ++c)
    for (const auto& e : rim_edges(quads_of_face(vb.quads, vb.face, lv.caps[c]))) {
      const bool a0 = arriving.count(e[0]) > 0, a1 = arriving.count(e[1]) > 0;
      if (a0) arriving_at[lv.level[c]].insert(e[0]);
      if (a1) arriving_at[lv.level[c]].insert(e[1]);
      if (!lv.source[c] && !a0 && !a1)
        free_edges[lv.level[c]].insert({std::min(e[0], e[1]), std::max(e[0], e[1])});
    }
  std::vector<Projected> proj;
  for (const auto& [b, edges] : free_edges)
    for (const Loop& rim : closed_loops(edges)) {
      Projected p;
      p.level = b;
      p.rim = rim;
      // The caps below b, highest first: the first that the projection meets is where the section
      // over the loop comes from (a source), or where it ended (a target: not imprintable).
      std::vector<std::pair<Index, Index>> below;  // (level, cap index)
      for (std::size_t c = 0; c < lv.caps.size(); ++c)
        if (lv.level[c] < b) below.push_back({lv.level[c], static_cast<Index>(c)});
      std::sort(below.begin(), below.end(), std::greater<>());
      double spacing = 0.0;
      for (std::size_t i = 0; i < rim.size(); ++i)
        spacing += (nodes.point(rim[i]) - nodes.point(rim[(i + 1) % rim.size()])).norm();
      spacing /= double(rim.size());
      for (std::size_t i = 0; i < below.size() && p.face == kNone;) {
        const Index a = below[i].first;
        std::vector<Vec3> xb, xa;
        columns_down(down, nodes, arriving_at[b], b, a, xb, xa);
        // The cap at this level the whole loop lands on (the nearest, where coplanar caps meet).
        Index hit = kNone;
        double hit_d = 0.25 * spacing;
        std::vector<Projection> hit_pr;
        for (; i < below.size() && below[i].first == a; ++i) {
          if (xb.empty()) continue;
          const Index cap = lv.caps[below[i].second];
          double worst = 0.0;
          std::vector<Projection> prs;
          for (Index n : rim) {
            double off = 0.0;
            prs.push_back(along_sweep(cad, cap, nodes.point(n), xb, xa, off));
            worst = std::max(worst, prs.back().ok ? off : 2.0 * hit_d + 1.0);
          }
          if (worst <= hit_d) {
            hit = below[i].second;
            hit_d = worst;
            hit_pr = std::move(prs);
          }
        }
        if (hit == kNone) continue;
        if (!lv.source[hit])
          return Status::Failed("the rim through node " + std::to_string(rim[0]) + " at layer " +
                                std::to_string(b) + " lies over target face " +
                                std::to_string(lv.caps[hit]) + ": not imprinted");
        p.face = lv.caps[hit];
        for (const Projection& pr : hit_pr) {
          p.p.push_back(pr.p);
          p.uv.push_back({pr.u, pr.v});
        }
      }
      // No cap below takes the whole loop (it lands across a cap's edge, or on none): refuse, so
      // the caller falls back to proximity pinning (review B1: eval_face(kNone) threw).
      if (p.face == kNone)
        return Status::Failed("the rim through node " + std::to_string(rim[0]) + " at layer " +
                              std::to_string(b) + " lands on no single cap below it");
      if (route::face_shared(cad, volume, p.face))
        return Status::Failed("the rim through node " + std::to_string(rim[0]) + " at layer " +
                              std::to_string(b) + " lands on source face " +
                              std::to_string(p.face) +
                              ", which another volume shares (its mesh stays)");
      // remesh_source rebuilds the face's loops from its quads with no seam sides, so on a
      // periodic (u, v) the polygons jump at the seam and its inside tests mean nothing (review B3
      // of session 13; face_boundary() handles seams, this code does not).
      const std::array<ParamRange, 2> range = cad.face_range(p.face);
      if (range[0].periodic || range[1].periodic)
        return Status::Failed("the rim through node " + std::to_string(rim[0]) + " at layer " +
                              std::to_string(b) + " lands on source face " +
                              std::to_string(p.face) + ", which is periodic in (u, v)");
      proj.push_back(std::move(p));
    }
  if (proj.empty()) return Status::Ok();
  out = surface;
  std::map<Index, std::vector<Projected*>> by_face;
  for (Projected& p : proj) by_face[p.face].push_back(&p);
  for (auto& [face, ps] : by_face) {
    const Status s = remesh_source(cad, face, ps, out, imp, ctx);
    if (!s.ok()) return s;
    imp.loops += static_cast<Index>(ps.size());
  }
  std::sort(imp.pins.begin(), imp.pins.end());
  return Status::Ok();
}

}  // namespace geode::volume
