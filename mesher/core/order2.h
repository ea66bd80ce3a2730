// Second-order elements: one mid-edge node per unique mesh edge, turning hexes into 20-node and
// quads into 8-node serendipity elements (hex20, quad8). The writers (io/mesh_io.h,
// WriteOptions::order2) put the mid-edge nodes in each format's own node order.
//
// Owner of a mid-edge node (DESIGN.md's owner rule, mesher/core/owner_rule.h): only an edge on the
// boundary of the mesh (an edge of a quad, or of a hex face with one incident hex) may be given a
// curve or face owner; an interior edge whose two ends both lie on one face (an edge cutting
// across a concave corner) stays in the volume, because the rule looks at the end nodes only.
// A boundary edge gets derive_owner() of its two ends and is then projected onto that owner with
// project_new_node() (warm start from the owner's parameters, global search if worse).
#pragma once
#include <array>
#include <vector>

#include "mesher/core/cad_query.h"
#include "mesher/core/context.h"
#include "mesher/core/mesh.h"
#include "mesher/core/status.h"

namespace geode {

// The mid-edge nodes of every element. Indices into Mesh::nodes (the nodes make_order2 appended).
struct MidEdgeNodes {
  std::vector<std::array<Index, 12>> hex;  // #hexes: the node on edge kHexEdges[e] at [h][e]
  std::vector<std::array<Index, 4>> quad;  // #quads: the node on edge (k, (k+1) % 4) at [q][k]
  bool empty() const { return hex.empty() && quad.empty(); }
};

struct Order2Options {
  // A projection that moves the node farther than this fraction of the edge length from the
  // straight midpoint is refused (the straight midpoint is kept, owned by the volume, and counted
  // in Order2Report::refused): such a move means a wrong owner, not a curved edge. Default 0.5.
  double max_move = 0.5;
};

struct Order2Report {
  Index edges = 0;                 // unique edges = mid-edge nodes appended
  Index boundary_edges = 0;        // edges of quads or of boundary hex faces
  Index on_curve = 0;              // mid-edge nodes owned by a curve after projection
  Index on_face = 0;               // ... by a face
  Index in_volume = 0;             // ... by the volume (interior edges, and boundary edges the
                                   //     owner rule could not place on one curve or face)
  Index projection_failures = 0;   // CAD projection failed: straight midpoint kept
  Index refused = 0;               // moves beyond Order2Options::max_move
  double max_move_rel = 0.0;       // largest accepted move / edge length (the curvature seen)
};

// Appends one node per unique edge of mesh.hexes and mesh.quads to mesh.nodes and fills `out`.
// Without `cad` the mid-edge nodes are straight midpoints owned by the volume of the edge's hex
// (kNone for quads). The result does not depend on ctx.threads. Fails (mesh unchanged) if a hex
// or quad names a node that does not exist.
Status make_order2(Mesh& mesh, const CadQuery* cad, const Order2Options& options,
                   MidEdgeNodes& out, Order2Report& report, const Context& ctx = {});

}  // namespace geode
