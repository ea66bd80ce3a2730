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
  // The weight falls to 0 at reach * |displacement| from the source (> 1). Five layers (ratio 1.2,
  // first height 0.1, 0.744 deep) on the 8 cylindrical faces of a Geode mesh of the shared
  // l_bracket.stp (31,242 hexes, min scaled Jacobian 0.0992; its necklace hexes at the holes' rims
  // are about 0.8 thick): reach 3 left 922 hexes invalid for improve, min 0.046 after it; 5 left 121,
  // min 0.0993 (every hex but the input's own worst at least 0.1); 6: 85, 0.098; 8: 63, 0.094;
  // 10 and 15 moved nodes over the far side of the thin walls (improve ended with 104 and 154
  // invalid). Hexq agrees on the 5 case.
  double reach = 5.0;
  // A reach longer than the part is thick pushes nodes through the far wall (a 3-hex-high grid
  // under 1.49 of layers at reach 5): the morph is also made at fallback_reach, and the one that
  // leaves fewer touched hexes invalid by the exact test is kept (ties: `reach`). 0: no fallback.
  double fallback_reach = 3.0;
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
  double reach = 0;              // the reach of the morph kept (options.reach or fallback_reach)
};

// `sources` are nodes of `mesh` that the old hexes [0, first_new_hex) see, already moved by
// `displacement` (same size) from where those hexes used to see them (the deep copies of a
// boundary pillow). Moves the other nodes of the old hexes in place. kBadInput when the sizes
// differ or an index is out of range.
Status make_room(Mesh& mesh, const std::vector<Index>& sources, const std::vector<Vec3>& displacement,
                 Index first_new_hex, const CadQuery* cad, const MakeRoomOptions& options,
                 MakeRoomReport* report = nullptr, const Context& ctx = {});

}  // namespace geode
