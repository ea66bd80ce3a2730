// Step 5 of Geode (Leland et al., IMR 1998, sections 2.2 and 3): the necklace filled with the
// transition template and the void's tets diced into hexes, as ONE conformal hex mesh.
//
// Each tet (a, b, c, d) is split into four hexes through its edge midpoints, face centroids and
// centroid (figure 1 of the paper). On the void surface those nodes are the template's top nodes
// (the quad edge midpoints, the diagonal midpoint and the triangle centres), found through
// NecklaceResult::template_nodes, so the diced tets meet the templates node for node. The top
// nodes are placed where the tet dicing puts them (edge midpoints, triangle centroids), so that
// both sides see the same flat triangles.
//
// Nodes of the template's bottom (the 2x2 dicing of each boundary quad) get their owner from the
// owner rule (owner_rule.h: derive_owner from the host corners with their trilinear weights) and
// are projected onto it with project_new_node, warm-started; every other new node is owned by the
// volume.
#pragma once
#include <vector>

#include "mesher/core/cad_query.h"
#include "mesher/core/mesh.h"
#include "mesher/core/status.h"
#include "mesher/volume/geode/necklace.h"
#include "mesher/volume/geode/tet_mesher.h"
#include "mesher/volume/geode/void_surface.h"

namespace geode {

struct AssembleInput {
  const Mesh* host = nullptr;                     // NecklaceLayer::host (bottom side 4 on the CAD)
  const std::vector<Index>* host_quad_face = nullptr;  // CAD face per host hex (boundary quad)
  const std::vector<NecklaceHex>* necklace = nullptr;
  const CanonicalTemplate* templ = nullptr;       // in fill_necklace's frame (diagonal 0)
  const NecklaceResult* filled = nullptr;         // fill_necklace(host, necklace, templ)
  const VoidSurface* void_surface = nullptr;
  const TetMeshOutput* tets = nullptr;            // tetrahedralize_void(void_surface->input)
  Index volume = kNone;                           // CAD volume id (owner of volume nodes)
};

struct AssembleReport {
  Index template_hexes = 0, tet_hexes = 0, tets = 0;
  Index cad_nodes = 0;            // new nodes owned by a CAD curve or face (projected)
  Index projection_failures = 0;  // kept at the interpolated point
  double max_projection_move = 0; // largest |projected - interpolated| (model units)
};

// Builds `out`: nodes (the filled necklace's, then TetGen's interior points in Morton order, then
// the tet dicing's), hexes (the templates in necklace order, then 4 per tet, the tets in Morton
// order of their centroids: spatial_order.h), one block
// (id 1, the volume), and a side set per CAD face (the template bottoms). kBadInput when a void
// edge or triangle of a tet is missing from the templates' tops (inconsistent inputs).
Status assemble_geode_mesh(const AssembleInput& in, const CadQuery* cad, Mesh& out,
                           AssembleReport& report);

}  // namespace geode
