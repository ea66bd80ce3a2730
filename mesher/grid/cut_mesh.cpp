#include "mesher/grid/cut_mesh.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <map>

#include "mesher/core/hex_table.h"
#include "mesher/core/quality.h"
#include "mesher/core/topology.h"
#include "mesher/grid/place_on_boundary.h"
#include "mesher/sheet/associate.h"
#include "mesher/sheet/dice.h"
#include "mesher/sheet/pillow.h"

namespace geode {
namespace {

Vec3 centroid(const Mesh& m, Index h) {
  Vec3 c = Vec3::Zero();
  for (Index n : m.hexes[h]) c += m.nodes.point(n);
  return c / 8.0;
}

// Pillows the shrink set (the sheet ends on the mesh boundary) and dices the pillow sheets in two.
// copy_of[v]: the copy of input node v (kNone if v is not on the pillow surface); mid_of[v]: the
// node between v and its copy.
Status pillow_and_split(const Mesh& mesh, const std::vector<Index>& shrink, Mesh& out,
                        std::vector<Index>& copy_of, std::vector<Index>& mid_of,
                        Index& pillow_quads, const Context& ctx) {
  PillowOptions po;
  po.at_boundary = false;
  po.smoothing_passes = 0;
  Mesh pil;
  PillowReport pr;
  Status s = pillow(mesh, shrink, po, pil, ctx, &pr);
  if (!s.ok()) return s;
  pillow_quads = pr.pillow_quads;
  const Index nh = mesh.num_hexes(), nn = mesh.nodes.size(), n1 = pil.nodes.size();
  copy_of.assign(nn, kNone);
  for (Index h = nh; h < pil.num_hexes(); ++h)
    for (int c = 0; c < 4; ++c) copy_of[pil.hexes[h][c + 4]] = pil.hexes[h][c];
  const DiceTopology topo = build_dice_topology(pil, ctx);
  DiceOptions d;
  d.copies = 2;
  d.project = false;
  for (Index h = nh; h < pil.num_hexes(); ++h) d.sheets.push_back(topo.sheets.hex_sheet[3 * h + 2]);
  std::sort(d.sheets.begin(), d.sheets.end());
  d.sheets.erase(std::unique(d.sheets.begin(), d.sheets.end()), d.sheets.end());
  s = dice(pil, topo, d, nullptr, out, ctx);
  if (!s.ok()) return s;
  // The new nodes lie on the pillow edges (copy, original): find them through the hex edges.
  std::vector<Index> orig_of(n1, kNone);
  for (Index v = 0; v < nn; ++v)
    if (copy_of[v] != kNone) orig_of[copy_of[v]] = v;
  mid_of.assign(nn, kNone);
  for (const Hex& h : out.hexes)
    for (const auto& e : kHexEdges) {
      Index a = h[e[0]], b = h[e[1]];
      if ((a < n1) == (b < n1)) continue;  // not a half of a pillow edge
      if (a >= n1) std::swap(a, b);
      const Index v = a < nn ? a : orig_of[a];
      if (v == kNone) return Status::Internal("cut: a new node off the pillow edges");
      mid_of[v] = b;
    }
  return Status::Ok();
}

// Mean length of the hex edges at each node (each hex edge counted once per hex using it).
std::vector<double> mean_edge_length(const Mesh& m) {
  std::vector<double> sum(m.nodes.size(), 0.0);
  std::vector<int> cnt(m.nodes.size(), 0);
  for (const Hex& h : m.hexes)
    for (const auto& e : kHexEdges) {
      const double l = (m.nodes.point(h[e[0]]) - m.nodes.point(h[e[1]])).norm();
      for (int k = 0; k < 2; ++k) { sum[h[e[k]]] += l; ++cnt[h[e[k]]]; }
    }
  for (std::size_t i = 0; i < sum.size(); ++i) sum[i] = cnt[i] ? sum[i] / cnt[i] : 0.0;
  return sum;
}

// Room on each side of the surface at each node: the deepest node (by signed distance) of the
// input hexes at the node on that side (shrink set: negative). Where the surface passes close to a
// mesh corner the side's hexes are slivers, and the new sheets must fit inside them.
void side_room(const Mesh& m, const std::vector<Index>& shrink, const CutSurface& surface,
               std::vector<double>& below, std::vector<double>& above) {
  std::vector<double> sd(m.nodes.size());
  for (Index v = 0; v < m.nodes.size(); ++v) sd[v] = surface.signed_distance(m.nodes.point(v));
  std::vector<char> in(m.num_hexes(), 0);
  for (Index h : shrink) in[h] = 1;
  below.assign(m.nodes.size(), 0.0);
  above.assign(m.nodes.size(), 0.0);
  for (Index h = 0; h < m.num_hexes(); ++h) {
    double deep = 0.0;
    for (Index n : m.hexes[h]) deep = in[h] ? std::max(deep, -sd[n]) : std::max(deep, sd[n]);
    for (Index n : m.hexes[h]) {
      double& r = in[h] ? below[n] : above[n];
      r = std::max(r, deep);
    }
  }
}

// The side set and node set "cut": the cut-layer faces of the negative-side hexes.
void record_cut_layer(Mesh& out, const std::vector<char>& is_cut, const std::vector<char>& below) {
  SideSet ss;
  NodeSet ns;
  for (const SideSet& o : out.side_sets) ss.id = std::max(ss.id, o.id);
  for (const NodeSet& o : out.node_sets) ns.id = std::max(ns.id, o.id);
  ++ss.id;
  ++ns.id;
  ss.name = ns.name = "cut";
  for (Index h = 0; h < out.num_hexes(); ++h)
    for (int s = 0; s < 6; ++s) {
      bool all = true, under = true;
      for (int c = 0; c < 4; ++c) {
        all = all && is_cut[out.hexes[h][kHexFaces[s][c]]];
        under = under && below[out.hexes[h][kHexFaces[kHexOppositeFace[s]][c]]];
      }
      if (all && under) { ss.hex.push_back(h); ss.side.push_back(static_cast<std::int8_t>(s)); }
    }
  for (Index n = 0; n < out.nodes.size(); ++n)
    if (is_cut[n]) ns.nodes.push_back(n);
  out.side_sets.push_back(std::move(ss));
  out.node_sets.push_back(std::move(ns));
}

}  // namespace

std::vector<Index> negative_side_hexes(const Mesh& mesh, const CutSurface& surface,
                                       const Context& ctx) {
  std::vector<char> in(mesh.num_hexes(), 0);
  for (Index h = 0; h < mesh.num_hexes(); ++h) in[h] = surface.signed_distance(centroid(mesh, h)) < 0;
  // Where the surface passes within a fraction of a cell of a mesh corner or edge, a hex's
  // centroid can lie on one side while one of its boundary faces lies wholly on the other: the
  // pillow would then put cut nodes on that face's edges, whose lines the surface meets only
  // outside the mesh. Such a hex changes sides; repeated until none does (at most 8 passes).
  std::vector<double> sd(mesh.nodes.size());
  for (Index v = 0; v < mesh.nodes.size(); ++v) sd[v] = surface.signed_distance(mesh.nodes.point(v));
  const BoundaryFaces bf = boundary_faces(build_faces(mesh.hexes, ctx));
  // The same for a mesh edge on two boundary faces of one hex (a box edge at a corner hex).
  std::vector<std::array<Index, 2>> edges;
  std::vector<Index> edge_hex;
  std::vector<int> sides_of(mesh.num_hexes(), 0);
  for (std::size_t f = 0; f < bf.quads.size(); ++f) sides_of[bf.hex[f]] |= 1 << bf.side[f];
  for (Index h = 0; h < mesh.num_hexes(); ++h)
    for (const auto& e : kHexEdges) {
      int on = 0;
      for (int sd6 = 0; sd6 < 6; ++sd6) {
        if (!(sides_of[h] >> sd6 & 1)) continue;
        int hit = 0;
        for (int c : kHexFaces[sd6]) hit += c == e[0] || c == e[1];
        on += hit == 2;
      }
      if (on >= 2) { edges.push_back({mesh.hexes[h][e[0]], mesh.hexes[h][e[1]]}); edge_hex.push_back(h); }
    }
  auto flip = [&](Index h, bool pos, bool neg) {
    char& x = in[h];
    if ((x && pos) || (!x && neg)) { x = !x; return true; }
    return false;
  };
  for (int pass = 0; pass < 8; ++pass) {
    bool changed = false;
    for (std::size_t f = 0; f < bf.quads.size(); ++f) {
      bool pos = true, neg = true;
      for (Index v : bf.quads[f]) { pos = pos && sd[v] > 0; neg = neg && sd[v] < 0; }
      changed = flip(bf.hex[f], pos, neg) || changed;
    }
    for (std::size_t e = 0; e < edges.size(); ++e) {
      const Index a = edges[e][0], b = edges[e][1];
      changed = flip(edge_hex[e], sd[a] > 0 && sd[b] > 0, sd[a] < 0 && sd[b] < 0) || changed;
    }
    if (!changed) break;
  }
  std::vector<Index> s;
  for (Index h = 0; h < mesh.num_hexes(); ++h)
    if (in[h]) s.push_back(h);
  return s;
}

Status cut_mesh(const Mesh& mesh, const CutSurface& surface, const CadQuery* cad,
                const CutOptions& options, Mesh& out, CutReport* report, const Context& ctx) {
  return cut_mesh(mesh, negative_side_hexes(mesh, surface, ctx), surface, cad, options, out,
                  report, ctx);
}

Status cut_mesh(const Mesh& input, const std::vector<Index>& shrink, const CutSurface& surface,
                const CadQuery* base_cad, const CutOptions& options, Mesh& out, CutReport* report,
                const Context& ctx) {
  PlanarCad planar(base_cad);
  Mesh mesh = input;
  own_flat_boundary(mesh, planar, options.flat_angle_deg);
  const CadQuery* cad = &planar;
  // A cutting plane meets a flat boundary face in a line the cut nodes there may slide on.
  const auto* cut_plane = dynamic_cast<const PlaneSurface*>(&surface);
  const Index plane_face = cut_plane ? planar.add_plane(cut_plane->point(), cut_plane->normal()) : kNone;
  std::map<Index, Index> face_line;
  CutReport local;
  CutReport& rep = report ? *report : local;
  rep = {};
  rep.shrink_hexes = static_cast<Index>(shrink.size());
  if (shrink.empty() || rep.shrink_hexes >= mesh.num_hexes())
    return Status::BadInput("cut: the surface leaves " + std::to_string(shrink.size()) + " of " +
                            std::to_string(mesh.num_hexes()) + " hexes on its negative side");
  std::vector<Index> copy_of, mid_of;
  Status s = pillow_and_split(mesh, shrink, out, copy_of, mid_of, rep.cut_quads, ctx);
  if (!s.ok()) return s;
  const BoundaryPlacer placer(mesh, cad, options.flat_angle_deg, options.projection_steps);
  const std::vector<double> len = mean_edge_length(mesh);
  std::vector<double> room_below, room_above;
  side_room(mesh, shrink, surface, room_below, room_above);
  std::vector<char> is_cut(out.nodes.size(), 0), below(out.nodes.size(), 0), held(out.nodes.size(), 0);
  const Index vol = mesh.blocks.empty() ? kNone : mesh.blocks[0].volume;
  for (Index a = 0; a < mesh.nodes.size(); ++a) {
    if (copy_of[a] == kNone) continue;
    const Index ac = copy_of[a], m = mid_of[a];
    is_cut[m] = 1;
    below[ac] = 1;
    ++rep.cut_nodes;
    if (placer.on_boundary(a)) ++rep.boundary_cut_nodes;
    SurfacePoint sp;
    const auto mp = placer.place(a, mesh.nodes.point(a), &surface, &sp);
    if (!mp) { ++rep.projection_failures; continue; }
    out.nodes.set_point(m, *mp);
    const bool interior = !placer.on_boundary(a);
    if (interior && sp.owner.dim != OwnerDim::kNone) {
      out.nodes.set_owner(m, sp.owner);
    } else {
      out.nodes.set_owner(m, {OwnerDim::kVolume, vol, 0, 0});
      held[m] = interior;  // on the surface but without an owner to slide on
      const Owner ao = mesh.nodes.owner(a);
      if (!interior && plane_face != kNone && ao.dim == OwnerDim::kSurface && ao.id >= planar.base_faces()) {
        const Vec3 dir = planar.eval_face(ao.id, 0, 0).normal.cross(cut_plane->normal());
        if (dir.norm() > 1e-6) {
          auto it = face_line.find(ao.id);
          if (it == face_line.end()) it = face_line.emplace(ao.id, planar.add_line(*mp, dir, ao.id, plane_face)).first;
          const Projection pr = planar.project_to_curve(it->second, *mp, std::nullopt);
          out.nodes.set_point(m, pr.p);
          out.nodes.set_owner(m, {OwnerDim::kCurve, it->second, pr.u, 0});
        }
      }
    }
    // Each side keeps the old position when it is deep enough on its own side, else goes to
    // the offset height.
    // The sheets' height: offset * the edges at the node, at most half the room on each side.
    const double d_below = std::min(options.offset * len[a], 0.5 * room_below[a]);
    const double d = std::min(options.offset * len[a], 0.5 * room_above[a]);
    const double side = (mesh.nodes.point(a) - *mp).dot(sp.normal);
    const Vec3 below = side <= -d_below ? mesh.nodes.point(a) : Vec3(*mp - d_below * sp.normal);
    if (const auto cp = placer.place(a, below, nullptr)) out.nodes.set_point(ac, *cp);
    out.nodes.set_owner(ac, placer.owner_at(a, out.nodes.point(ac)));
    if (side < d) {
      if (const auto up = placer.place(a, *mp + d * sp.normal, nullptr)) {
        out.nodes.set_point(a, *up);
        out.nodes.set_owner(a, placer.owner_at(a, *up));
        ++rep.raised_nodes;
      }
    }
  }
  record_cut_layer(out, is_cut, below);
  if (!mesh.quads.empty()) {
    const BoundaryFaces bf = boundary_faces(build_faces(out.hexes, ctx));
    out.quad_face = boundary_cad_faces(out, bf.quads);
    out.quads = bf.quads;
  }
  if (options.improve) {
    std::vector<Owner> saved;
    for (Index n = 0; n < out.nodes.size(); ++n)
      if (held[n]) { saved.push_back(out.nodes.owner(n)); out.nodes.set_owner(n, {OwnerDim::kVertex, 0, 0, 0}); }
    s = improve_hex_mesh(out, cad, options.improve_options, rep.improve, ctx);
    std::size_t k = 0;
    for (Index n = 0; n < out.nodes.size(); ++n)
      if (held[n]) out.nodes.set_owner(n, saved[k++]);
    if (s.code == StatusCode::kBadInput || s.code == StatusCode::kInternal) return s;
  }
  drop_planar_owners(out, planar, base_cad ? base_cad->num_faces() : 0);
  for (Index n = 0; n < out.nodes.size(); ++n)
    if (is_cut[n])
      rep.max_surface_distance =
          std::max(rep.max_surface_distance, std::abs(surface.signed_distance(out.nodes.point(n))));
  const HexQuality hq = hex_quality(out, ctx);
  rep.invalid = static_cast<Index>(hq.invalid);
  if (hq.invalid > 0)
    return Status::Failed("cut: " + std::to_string(hq.invalid) + " hexes invalid after improvement");
  if (hq.sj.min < options.improve_options.target_min_sj)
    return Status::Warning("cut: min scaled Jacobian " + std::to_string(hq.sj.min) + " below " +
                           std::to_string(options.improve_options.target_min_sj));
  return Status::Ok();
}

}  // namespace geode
