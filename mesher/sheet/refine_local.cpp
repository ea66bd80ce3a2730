// Local 3-refinement by dual sheet insertion; see refine_local.h.
#include "mesher/sheet/refine_local.h"

#include <Eigen/Geometry>
#include <cmath>
#include <numeric>
#include <string>

#include "mesher/core/hex_table.h"
#include "mesher/core/owner_rule.h"
#include "mesher/core/quality.h"
#include "mesher/core/topology.h"
#include "mesher/sheet/new_boundary_owner.h"
#include "mesher/sheet/dual.h"
#include "mesher/sheet/improve_held.h"
#include "mesher/sheet/pillow.h"
#include "mesher/volume/improve.h"

namespace geode {
namespace {

// Copies of the pillow `pr` (from `before` to `after`) that lie on the mesh boundary get their
// owner from the node and the edges they moved along, and are projected onto it with a CAD.
Index own_boundary_copies(const Mesh& before, const PillowReport& pr, double f, const CadQuery* cad,
                          Mesh& after, const Context& ctx) {
  const Index nn = before.nodes.size();
  std::vector<char> on_boundary(after.nodes.size(), 0);
  for (const Quad& q : boundary_faces(build_faces(after.hexes, ctx)).quads)
    for (Index v : q) on_boundary[v] = 1;
  Index failures = 0;
  std::vector<OwnerParent> par;
  for (std::size_t k = 0; k < pr.copied.size(); ++k) {
    const Index c = nn + static_cast<Index>(k), v = pr.copied[k];
    if (!on_boundary[c]) continue;
    const Index b = pr.parent_offsets[k], e = pr.parent_offsets[k + 1];
    par.assign(1, owner_parent(before.nodes, v, 1.0 - f * (e - b)));
    for (Index i = b; i < e; ++i) par.push_back(owner_parent(before.nodes, pr.parents[i], f));
    const Index vol = before.nodes.owner_dim[v] == OwnerDim::kVolume ? before.nodes.owner_id[v] : kNone;
    const Owner o = cad ? new_boundary_owner(par, after.nodes.point(c), *cad, vol)
                        : Owner{OwnerDim::kVolume, vol, 0, 0};
    if (o.dim == OwnerDim::kVolume || o.dim == OwnerDim::kNone) { ++failures; continue; }
    const ProjectedNode p = project_new_node(o, after.nodes.point(c), *cad);
    if (!p.ok) { ++failures; continue; }
    after.nodes.set_point(c, p.point);
    after.nodes.set_owner(c, p.owner);
  }
  return failures;
}

// The mean edge vector of direction d of hex h (its sheet direction).
Vec3 direction_vector(const Mesh& m, Index h, int d) {
  Vec3 t = Vec3::Zero();
  const auto p = m.hex_points(h);
  for (int e = 0; e < 12; ++e)
    if (kHexEdgeDirection[e] == d) t += p[kHexEdges[e][1]] - p[kHexEdges[e][0]];
  return t;
}

// Boundary sides of the shrink set that lie across the sheet (their normal within 60 degrees of
// the sheet direction of the original hex): the pillow sheet doubles the layer there too, and
// ends on the boundary at the others.
std::vector<std::pair<Index, int>> sides_across(const Mesh& original, const Mesh& cur,
                                                const std::vector<Index>& origin,
                                                const std::vector<char>& shrink, const SheetSet& sheets,
                                                Index s, const Context& ctx) {
  std::vector<std::pair<Index, int>> out;
  const BoundaryFaces bf = boundary_faces(build_faces(cur.hexes, ctx));
  for (std::size_t i = 0; i < bf.quads.size(); ++i) {
    const Index c = bf.hex[i];
    if (!shrink[c]) continue;
    const Index h = origin[c];
    int d = 0;
    while (d < 2 && sheets.hex_sheet[3 * h + d] != s) ++d;
    const Vec3 t = direction_vector(original, h, d).normalized();
    const auto& q = bf.quads[i];
    const Vec3 n = (cur.nodes.point(q[2]) - cur.nodes.point(q[0]))
                       .cross(cur.nodes.point(q[3]) - cur.nodes.point(q[1])).normalized();
    if (std::abs(n.dot(t)) > 0.5) out.push_back({c, bf.side[i]});
  }
  return out;
}

Index count_invalid(const Mesh& m) {
  Index n = 0;
  for (Index h = 0; h < m.num_hexes(); ++h) n += !hex_valid_exact(m.hex_points(h));
  return n;
}

}  // namespace

Status refine_region_local(const Mesh& mesh, const std::vector<Index>& region, const CadQuery* cad,
                           const LocalRefineOptions& o, Mesh& out, LocalRefineReport* report,
                           const Context& ctx) {
  const Index nh = mesh.num_hexes();
  if (region.empty()) return Status::BadInput("refine: the region holds no hex");
  std::vector<char> in(nh, 0);
  for (Index h : region) {
    if (h < 0 || h >= nh) return Status::BadInput("refine: hex " + std::to_string(h) + " does not exist");
    in[h] = 1;
  }
  const SheetSet sheets = extract_sheets(mesh, ctx);
  std::vector<char> through(sheets.num_sheets(), 0);
  for (Index h = 0; h < nh; ++h)
    if (in[h]) for (Index s : sheets.sheets_of_hex(h)) through[s] = 1;
  LocalRefineReport r;
  for (char c : in) r.region_hexes += c;
  Mesh cur = mesh;
  std::vector<Index> origin(nh);
  std::iota(origin.begin(), origin.end(), Index(0));
  PillowOptions po;
  po.at_boundary = false;  // the sheets end on the mesh boundary, whose quads are cut too
  po.edge_fraction = o.fraction;
  po.smoothing_passes = 0;
  po.follow_folds = true;
  for (Index s = 0; s < sheets.num_sheets(); ++s) {
    if (!through[s]) continue;
    std::vector<Index> shrink;
    std::vector<char> is_shrink(cur.num_hexes(), 0);
    for (Index c = 0; c < cur.num_hexes(); ++c) {
      const Index h = origin[c];
      const auto hs = sheets.sheets_of_hex(h);
      if (in[h] && (hs[0] == s || hs[1] == s || hs[2] == s)) { shrink.push_back(c); is_shrink[c] = 1; }
    }
    po.boundary_sides = sides_across(mesh, cur, origin, is_shrink, sheets, s, ctx);
    Mesh next;
    PillowReport pr;
    const Status st = pillow(cur, shrink, po, next, ctx, &pr);
    if (st.code == StatusCode::kBadInput) continue;  // no interior face: the layer spans the mesh
    if (!st.ok()) return st;
    ++r.sheets;
    for (Index src : pr.source_hex) origin.push_back(origin[src]);
    r.projection_failures += own_boundary_copies(cur, pr, o.fraction, cad, next, ctx);
    cur = std::move(next);
  }
  r.new_hexes = cur.num_hexes() - nh;
  if (o.improve) {
    r.invalid_before_improve = count_invalid(cur);
    r.invalid_after_improve = r.invalid_before_improve;
    if (r.invalid_before_improve > 0 || o.improve_min_sj > 0) {
      ImproveOptions io;
      io.target_min_sj = o.improve_min_sj;
      io.rings = o.improve_rings;
      io.patience = o.improve_patience;
      ImproveReport ir;
      // The nodes of the hexes outside the region are held, so the refinement stays local.
      std::vector<char> held(cur.nodes.size(), 0);
      for (Index h = 0; h < nh; ++h)
        if (!in[h]) for (Index v : mesh.hexes[h]) held[v] = 1;
      improve_holding(cur, held, cad, io, ir, ctx);  // the caller judges validity
      r.improved = true;
      r.invalid_after_improve = ir.invalid_after;
    }
  }
  for (Index h = 0; h < nh; ++h) {
    if (in[h]) continue;
    bool changed = false;
    for (Index v : mesh.hexes[h]) changed |= cur.nodes.point(v) != mesh.nodes.point(v);
    r.outside_changed += changed;
  }
  out = std::move(cur);
  if (report) *report = r;
  return Status::Ok();
}

}  // namespace geode
