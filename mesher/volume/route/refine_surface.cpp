// See refine_surface.h.
#include "mesher/volume/route/refine_surface.h"

#include <algorithm>
#include <string>
#include <unordered_map>
#include <vector>

#include "mesher/core/owner_rule.h"

namespace geode {
namespace {

std::uint64_t edge_key(Index a, Index b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint32_t>(b);
}

// A node made from `parents` of `coarse` with equal weights: at their mean, then, with a CAD, on
// the derived owner (as Geode's template bottom, assemble.cpp place_necklace_nodes).
Index add_child(const Mesh& coarse, const std::vector<Index>& parents, const CadQuery* cad,
                Nodes& nodes, RefineSurfaceReport& rep) {
  const double w = 1.0 / static_cast<double>(parents.size());
  std::vector<OwnerParent> par;
  Vec3 x = Vec3::Zero();
  for (Index p : parents) {
    par.push_back(owner_parent(coarse.nodes, p, w));
    x += w * coarse.nodes.point(p);
  }
  if (!cad) return nodes.add(x, parents.size() == 1 ? par[0].owner : Owner{});
  const Owner ow = derive_owner(par, *cad, kNone);
  const ProjectedNode pn = project_new_node(ow, x, *cad);
  if (!pn.ok) ++rep.projection_failures;
  rep.max_projection_move = std::max(rep.max_projection_move, pn.distance);
  return nodes.add(pn.point, pn.owner);
}

}  // namespace

Status refine_surface(const Mesh& coarse, const CadQuery* cad, Mesh& fine,
                      RefineSurfaceReport* report) {
  RefineSurfaceReport rep;
  fine = Mesh{};
  fine.nodes = coarse.nodes;
  const Index nn = coarse.nodes.size();
  for (const Quad& q : coarse.quads)
    for (Index n : q)
      if (n < 0 || n >= nn)
        return Status::BadInput("refine_surface: quad node " + std::to_string(n) + " out of range");
  std::unordered_map<std::uint64_t, Index> mid;
  std::vector<std::array<Index, 4>> mids(coarse.quads.size());
  for (std::size_t q = 0; q < coarse.quads.size(); ++q)
    for (int c = 0; c < 4; ++c) {
      const Index a = coarse.quads[q][c], b = coarse.quads[q][(c + 1) % 4];
      auto [it, fresh] = mid.emplace(edge_key(a, b), kNone);
      if (fresh) {
        it->second = add_child(coarse, {a, b}, cad, fine.nodes, rep);
        ++rep.edge_nodes;
      }
      mids[q][c] = it->second;
    }
  for (std::size_t q = 0; q < coarse.quads.size(); ++q) {
    const Quad& k = coarse.quads[q];
    const Index centre = add_child(coarse, {k[0], k[1], k[2], k[3]}, cad, fine.nodes, rep);
    ++rep.centre_nodes;
    const Index face = q < coarse.quad_face.size() ? coarse.quad_face[q] : kNone;
    for (int c = 0; c < 4; ++c) {
      fine.quads.push_back({k[c], mids[q][c], centre, mids[q][(c + 3) % 4]});
      fine.quad_face.push_back(face);
    }
  }
  if (report) *report = rep;
  return Status::Ok();
}

}  // namespace geode
