// Making room for an inserted sheet: after a boundary pillow (layers.h), the hexes behind the new
// sheet see its deep nodes where the boundary used to be, so the first hexes of the old mesh lose
// the whole sheet thickness and invert once it exceeds their height. The displacement of the deep
// nodes is spread into the old mesh with a weight falling linearly from 1 at the sheet to 0 at
// `reach` times the local sheet thickness (graph distance along the old hex edges, Dijkstra from
// every deep node, so it never jumps across a thin wall), the mesh-morphing step of boundary-layer
// insertion (Merkley, Ernst, Shepherd and Borden, seed sheet-insertion.txt, "Boundary Layers":
// the inserted sheets take their room from the mesh behind them). The layer of old hexes within
// reach is compressed by about 1 - 1/reach in the sheet's normal direction instead of one hex
// losing it all. Boundary nodes slide: curve- and face-owned nodes are projected back onto their
// owner (owner_rule.h project_new_node, warm-started), vertex-owned nodes and boundary nodes
// without a CAD owner stay.
#pragma once
#include <vector>

#include "mesher/core/cad_query.h"
#include "mesher/core/context.h"
#include "mesher/core/mesh.h"
#include "mesher/core/status.h"

namespace geode {

struct MakeRoomOptions {
  double reach = 3.0;  // the weight falls to 0 at reach * |displacement| from the source (> 1)
  // Keep the morph only if it leaves no more hexes invalid by the exact test (quality.h) among
  // the hexes it touched than there were before it.
  bool guard = true;
};

struct MakeRoomReport {
  Index moved = 0;               // nodes moved
  Index projection_failures = 0; // boundary nodes left in place because their projection failed
  Index invalid_before = 0;      // touched hexes invalid before / after
  Index invalid_after = 0;
  bool kept = true;              // false: the guard undid the morph
};

// `sources` are nodes of `mesh` that the old hexes [0, first_new_hex) see, already moved by
// `displacement` (same size) from where those hexes used to see them (the deep copies of a
// boundary pillow). Moves the other nodes of the old hexes in place. kBadInput when the sizes
// differ or an index is out of range.
Status make_room(Mesh& mesh, const std::vector<Index>& sources, const std::vector<Vec3>& displacement,
                 Index first_new_hex, const CadQuery* cad, const MakeRoomOptions& options,
                 MakeRoomReport* report = nullptr, const Context& ctx = {});

}  // namespace geode
