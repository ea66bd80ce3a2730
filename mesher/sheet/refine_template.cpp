// Template 3-refinement of a region; see refine_template.h.
#include "mesher/sheet/refine_template.h"

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <utility>

#include "mesher/core/hex_table.h"
#include "mesher/core/owner_rule.h"
#include "mesher/core/quality.h"
#include "mesher/core/topology.h"
#include "mesher/sheet/new_boundary_owner.h"
#include "mesher/sheet/improve_held.h"
#include "mesher/sheet/refine_templates.h"
#include "mesher/sheet/side_sets.h"

namespace geode {
namespace {

std::uint8_t hex_mask(const Hex& h, const std::vector<char>& marked) {
  std::uint8_t m = 0;
  for (int k = 0; k < 8; ++k)
    if (marked[h[k]]) m |= static_cast<std::uint8_t>(1 << k);
  return m;
}

// A new node's parents: the parent hex's corners with a non-zero trilinear weight (in 216ths),
// sorted by node id. The same point of an edge or face has the same key from every hex around it.
using NodeKey = std::vector<std::pair<Index, int>>;

NodeKey node_key(const Hex& h, const std::array<int, 3>& q) {
  NodeKey key;
  for (int k = 0; k < 8; ++k) {
    int w = 1;
    for (int a = 0; a < 3; ++a) w *= kHexCornerRef[k][a] ? q[a] : 6 - q[a];
    if (w > 0) key.emplace_back(h[k], w);
  }
  std::sort(key.begin(), key.end());
  return key;
}

template <std::size_t N>
std::array<Index, N> sorted_ids(std::array<Index, N> a) {
  std::sort(a.begin(), a.end());
  return a;
}

// The owner of a node made from `parents` without a CAD: their common curve or face with the
// parameters averaged (weights), else the volume.
Owner common_owner(const std::vector<OwnerParent>& parents, Index volume) {
  const Owner& first = parents[0].owner;
  Owner out{first.dim, first.id, 0.0, 0.0};
  double w = 0;
  for (const OwnerParent& p : parents) {
    if (p.owner.dim != first.dim || p.owner.id != first.id ||
        (first.dim != OwnerDim::kCurve && first.dim != OwnerDim::kSurface))
      return {OwnerDim::kVolume, volume, 0.0, 0.0};
    out.u += p.weight * p.owner.u;
    out.v += p.weight * p.owner.v;
    w += p.weight;
  }
  out.u /= w;
  out.v /= w;
  return out;
}

class Refiner {
 public:
  Refiner(const Mesh& mesh, const CadQuery* cad, Mesh& out, TemplateRefineReport& r)
      : mesh_(mesh), cad_(cad), out_(out), r_(r) {
    for (const Quad& q : boundary_faces(build_faces(mesh.hexes)).quads) {
      boundary_quads_.insert(sorted_ids(q));
      for (int e = 0; e < 4; ++e) boundary_edges_.insert(sorted_ids<2>({q[e], q[(e + 1) % 4]}));
    }
  }

  // The output node at reference point q of hex h (an existing corner or a new node).
  Index node(Index h, const std::array<int, 3>& q) {
    const Hex& c = mesh_.hexes[h];
    NodeKey key = node_key(c, q);
    if (key.size() == 1) return key[0].first;
    const bool inside = key.size() == 8;
    auto [it, added] = nodes_.emplace(std::move(key), out_.nodes.size());
    if (added) make_node(h, it->first);
    if (inside) inside_.push_back(it->second);
    return it->second;
  }
  // The new nodes inside the hex being refined (owned by it alone); cleared per hex.
  std::vector<Index>& inside() { return inside_; }

 private:
  bool on_boundary(const NodeKey& key) const {
    if (key.size() == 2) return boundary_edges_.count({key[0].first, key[1].first}) > 0;
    if (key.size() != 4) return false;
    return boundary_quads_.count({key[0].first, key[1].first, key[2].first, key[3].first}) > 0;
  }

  void make_node(Index h, const NodeKey& key) {
    Vec3 x = Vec3::Zero();
    parents_.clear();
    for (const auto& [id, w] : key) {
      x += mesh_.nodes.point(id) * (w / 216.0);
      parents_.push_back(owner_parent(mesh_.nodes, id, w / 216.0));
    }
    Index volume = kNone;
    if (h < static_cast<Index>(mesh_.hex_block.size()) && mesh_.hex_block[h] >= 0 &&
        mesh_.hex_block[h] < static_cast<Index>(mesh_.blocks.size()))
      volume = mesh_.blocks[mesh_.hex_block[h]].volume;
    Owner o{OwnerDim::kVolume, volume, 0.0, 0.0};
    if (on_boundary(key)) {
      o = cad_ ? new_boundary_owner(parents_, x, *cad_, volume) : common_owner(parents_, volume);
      if (cad_ && o.dim != OwnerDim::kVolume && o.dim != OwnerDim::kNone) {
        const ProjectedNode p = project_new_node(o, x, *cad_);
        if (p.ok) { x = p.point; o = p.owner; ++r_.projected; }
        else ++r_.projection_failures;
      }
    }
    out_.nodes.add(x, o);
    ++r_.new_nodes;
  }

  const Mesh& mesh_;
  const CadQuery* cad_;
  Mesh& out_;
  TemplateRefineReport& r_;
  std::set<std::array<Index, 4>> boundary_quads_;
  std::set<std::array<Index, 2>> boundary_edges_;
  std::map<NodeKey, Index> nodes_;
  std::vector<OwnerParent> parents_;
  std::vector<Index> inside_;
};

double min_scaled_jacobian(const Mesh& m, Index first, Index last) {
  double q = 1.0;
  for (Index c = first; c < last; ++c) q = std::min(q, hex_scaled_jacobian(m.hex_points(c)));
  return q;
}

Index all_valid_count(const Mesh& m, Index first, Index last) {
  Index n = 0;
  for (Index c = first; c < last; ++c) n += hex_valid_exact(m.hex_points(c));
  return n;
}

bool all_valid(const Mesh& m, Index first, Index last) {
  for (Index c = first; c < last; ++c)
    if (!hex_valid_exact(m.hex_points(c))) return false;
  return true;
}

// Where the parent is far from an affine map (a Geode hex whose det J varies a hundredfold), a
// child of the trilinear placement can come out inverted. The nodes inside the parent belong to
// it alone, so moving them changes nothing outside: a compass search (axis moves, step halved
// when no move helps) raises the children's minimum scaled Jacobian until they are all valid.
// Returns whether they are.
bool repair_children(Mesh& m, Index first, Index last, const std::vector<Index>& inside,
                     double length) {
  if (all_valid(m, first, last)) return true;
  if (inside.empty()) return false;
  double best = min_scaled_jacobian(m, first, last);
  for (double step = 0.1 * length; step > 1e-4 * length; step *= 0.5) {
    for (int round = 0; round < 20; ++round) {
      bool moved = false;
      for (Index v : inside)
        for (int d = 0; d < 6; ++d) {
          const Vec3 x = m.nodes.point(v);
          Vec3 y = x;
          y[d / 2] += d % 2 ? -step : step;
          m.nodes.set_point(v, y);
          const double q = min_scaled_jacobian(m, first, last);
          if (q > best) { best = q; moved = true; }
          else m.nodes.set_point(v, x);
        }
      if (!moved) break;
      if (best > 0.05 && all_valid(m, first, last)) return true;
    }
  }
  return all_valid(m, first, last);
}

// The children (template hex index, its side) of a refined hex that lie on its side `s`.
std::vector<std::pair<int, int>> children_on_side(const TemplateChoice& c, int s) {
  const RefineTemplate& t = refine_template(c.kind);
  const int axis = kHexFaceAxis[s], value = 6 * kHexCornerRef[kHexFaces[s][0]][axis];
  std::vector<std::pair<int, int>> out;
  for (std::size_t i = 0; i < t.hexes.size(); ++i) {
    std::array<int, 8> h = t.hexes[i];
    if (c.mirrored) { std::swap(h[1], h[3]); std::swap(h[5], h[7]); }
    for (int cs = 0; cs < 6; ++cs) {
      bool on = true;
      for (int k : kHexFaces[cs])
        on = on && map_reference_point(c.symmetry, t.nodes[h[k]])[axis] == value;
      if (on) out.emplace_back(static_cast<int>(i), cs);
    }
  }
  return out;
}

// The children (output hex, side) of input hex h on its side s.
void side_children(const std::vector<std::uint8_t>& masks, const std::vector<Index>& child_off,
                   Index h, int s, std::vector<std::pair<Index, int>>& into) {
  into.clear();
  const TemplateChoice& c = template_choice(masks[h]);
  if (c.kind == RefineTemplateKind::kNone) { into.emplace_back(child_off[h], s); return; }
  for (const auto& [i, cs] : children_on_side(c, s)) into.emplace_back(child_off[h] + i, cs);
}

// Side sets and the quads on hex faces follow their parents' children on that side; quads that
// are no hex face are kept.
void carry_sides(const Mesh& mesh, const std::vector<std::uint8_t>& masks,
                 const std::vector<Index>& child_off, Mesh& out) {
  carry_side_sets(mesh, [&](Index h, int s, std::vector<std::pair<Index, int>>& into) {
    side_children(masks, child_off, h, s, into);
  }, out);
  std::vector<std::pair<Index, int>> ch;
  out.quads.clear();
  out.quad_face.clear();
  if (mesh.quads.empty()) return;
  std::map<std::array<Index, 4>, std::pair<Index, int>> side_of;
  const BoundaryFaces bf = boundary_faces(build_faces(mesh.hexes));
  for (std::size_t i = 0; i < bf.quads.size(); ++i) side_of[sorted_ids(bf.quads[i])] = {bf.hex[i], bf.side[i]};
  for (Index q = 0; q < mesh.num_quads(); ++q) {
    const Index face = q < static_cast<Index>(mesh.quad_face.size()) ? mesh.quad_face[q] : kNone;
    const auto it = side_of.find(sorted_ids(mesh.quads[q]));
    if (it == side_of.end()) { out.quads.push_back(mesh.quads[q]); out.quad_face.push_back(face); continue; }
    side_children(masks, child_off, it->second.first, it->second.second, ch);
    for (const auto& [c, cs] : ch) {
      const Hex& hx = out.hexes[c];
      const auto& f = kHexFaces[cs];
      out.quads.push_back({hx[f[0]], hx[f[1]], hx[f[2]], hx[f[3]]});
      out.quad_face.push_back(face);
    }
  }
}

Status check_input(const Mesh& mesh) {
  for (Index h = 0; h < mesh.num_hexes(); ++h) {
    const Hex& c = mesh.hexes[h];
    for (int a = 0; a < 8; ++a)
      for (int b = a + 1; b < 8; ++b)
        if (c[a] == c[b]) return Status::BadInput("refine: hex " + std::to_string(h) + " repeats a node");
  }
  return Status::Ok();
}

// improve_hex_mesh when a child of a refined hex is invalid (or below the target): first with the
// input's nodes held (if asked), then, if one is still invalid or below the target, with the input
// nodes of the refined hexes free too.
// The other input nodes stay held in both passes, so invalid hexes of the input away from the
// refinement are left as they are.
void untangle(const Mesh& mesh, const std::vector<std::uint8_t>& masks,
              const std::vector<Index>& child_off, const TemplateRefineOptions& options,
              const CadQuery* cad, Mesh& o, TemplateRefineReport& r, const Context& ctx) {
  auto invalid_children = [&] {
    Index n = 0;
    for (Index h = 0; h < mesh.num_hexes(); ++h)
      if (masks[h]) n += child_off[h + 1] - child_off[h] - all_valid_count(o, child_off[h], child_off[h + 1]);
    return n;
  };
  auto children_min = [&] {
    double q = 1.0;
    for (Index h = 0; h < mesh.num_hexes(); ++h)
      if (masks[h]) q = std::min(q, min_scaled_jacobian(o, child_off[h], child_off[h + 1]));
    return q;
  };
  r.invalid_before_untangle = invalid_children();
  r.invalid_after_untangle = r.invalid_before_untangle;
  r.parent_min_sj = 1.0;
  for (Index h = 0; h < mesh.num_hexes(); ++h)
    if (masks[h]) r.parent_min_sj = std::min(r.parent_min_sj, hex_scaled_jacobian(mesh.hex_points(h)));
  r.untangle_target = options.untangle_to_parent_min
                          ? std::clamp(std::min(r.parent_min_sj, options.untangle_min_sj_cap), 0.0, 1.0)
                          : options.untangle_min_sj;
  if (r.invalid_before_untangle == 0 && r.untangle_target <= 0) return;
  ImproveOptions io;
  io.target_min_sj = r.untangle_target;
  io.rings = options.untangle_rings;
  io.patience = options.untangle_patience;
  r.untangled = true;
  for (int pass = options.hold_input_nodes ? 0 : 1; pass < 2; ++pass) {
    std::vector<char> held(mesh.nodes.size(), 1);
    if (pass == 1)
      for (Index h = 0; h < mesh.num_hexes(); ++h)
        if (masks[h]) for (Index v : mesh.hexes[h]) held[v] = 0;
    ImproveReport ir;
    improve_holding(o, held, cad, io, ir, ctx);
    r.invalid_after_untangle = invalid_children();
    r.untangle_passes = pass + 1;
    if (r.invalid_after_untangle == 0 && children_min() >= r.untangle_target) break;
  }
  for (Index v = 0; v < mesh.nodes.size(); ++v)
    r.input_nodes_moved += o.nodes.point(v) != mesh.nodes.point(v);
}

}  // namespace

int close_refinement_marks(const Mesh& mesh, std::vector<char>& marked) {
  for (int pass = 1;; ++pass) {
    bool changed = false;
    for (const Hex& h : mesh.hexes) {
      const TemplateChoice& c = template_choice(hex_mask(h, marked));
      if (c.admissible) continue;
      for (int k = 0; k < 8; ++k)
        if ((c.closed >> k & 1) && !marked[h[k]]) { marked[h[k]] = 1; changed = true; }
    }
    if (!changed) return pass;
  }
}

Status refine_region_templates(const Mesh& mesh, const std::vector<Index>& region,
                               const CadQuery* cad, const TemplateRefineOptions& options,
                               Mesh& out, TemplateRefineReport* report, const Context& ctx) {
  if (region.empty()) return Status::BadInput("refine: the region holds no hex");
  for (Index h : region)
    if (h < 0 || h >= mesh.num_hexes())
      return Status::BadInput("refine: hex " + std::to_string(h) + " does not exist");
  std::vector<char> marked(mesh.nodes.size(), 0), in(mesh.num_hexes(), 0);
  for (Index h : region) {
    in[h] = 1;
    for (Index v : mesh.hexes[h]) marked[v] = 1;
  }
  TemplateRefineReport r;
  const Status s = refine_marked_templates(mesh, marked, cad, options, out, &r, ctx);
  for (char c : in) r.region_hexes += c;
  if (report) *report = r;
  return s;
}

Status refine_marked_templates(const Mesh& mesh, std::vector<char> marked, const CadQuery* cad,
                               const TemplateRefineOptions& options, Mesh& out,
                               TemplateRefineReport* report, const Context& ctx) {
  if (marked.size() != static_cast<std::size_t>(mesh.nodes.size()))
    return Status::BadInput("refine: one mark per node expected");
  if (Status s = check_input(mesh); !s.ok()) return s;
  TemplateRefineReport r;
  for (char c : marked) r.region_nodes += c != 0;
  r.closure_passes = close_refinement_marks(mesh, marked);
  for (char c : marked) r.closure_nodes += c != 0;
  r.closure_nodes -= r.region_nodes;
  if (ctx.stop()) return Status::Failed("refine: cancelled");

  Mesh o;
  o.nodes = mesh.nodes;
  o.blocks = mesh.blocks;
  o.node_sets = mesh.node_sets;
  Refiner refiner(mesh, cad, o, r);
  std::vector<std::uint8_t> masks(mesh.num_hexes());
  std::vector<Index> child_off(mesh.num_hexes() + 1, 0);
  const bool blocks = mesh.hex_block.size() == mesh.hexes.size();
  std::vector<Index> ids;
  for (Index h = 0; h < mesh.num_hexes(); ++h) {
    refiner.inside().clear();
    masks[h] = hex_mask(mesh.hexes[h], marked);
    const TemplateChoice& c = template_choice(masks[h]);
    const RefineTemplate& t = refine_template(c.kind);
    ++r.hexes_by_template[static_cast<int>(c.kind)];
    ids.resize(t.nodes.size());
    for (std::size_t i = 0; i < t.nodes.size(); ++i)
      ids[i] = refiner.node(h, map_reference_point(c.symmetry, t.nodes[i]));
    for (std::array<int, 8> th : t.hexes) {
      if (c.mirrored) { std::swap(th[1], th[3]); std::swap(th[5], th[7]); }
      Hex child;
      for (int k = 0; k < 8; ++k) child[k] = ids[th[k]];
      o.hexes.push_back(child);
      if (blocks) o.hex_block.push_back(mesh.hex_block[h]);
    }
    child_off[h + 1] = o.num_hexes();
    if (c.kind == RefineTemplateKind::kNone) continue;
    const auto p = mesh.hex_points(h);
    double length = 0;
    for (const auto& e : kHexEdges) length += (p[e[1]] - p[e[0]]).norm() / 12.0;
    if (options.repair && !all_valid(o, child_off[h], child_off[h + 1])) {
      ++r.repaired_hexes;
      if (!repair_children(o, child_off[h], child_off[h + 1], refiner.inside(), length))
        ++r.unrepaired_hexes;
    }
  }
  carry_sides(mesh, masks, child_off, o);
  if (options.untangle) untangle(mesh, masks, child_off, options, cad, o, r, ctx);
  out = std::move(o);
  if (report) *report = r;
  return Status::Ok();
}

}  // namespace geode
