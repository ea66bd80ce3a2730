// Pillowing (Mitchell and Tautges, "Pillowing doublets: refining a mesh to ensure that faces share
// at most one edge", 4th IMR, 1995; seed sheet-insertion.txt, "Pillowing"): a new sheet is
// inserted around a shrink set of hexes. The nodes of the shrink set's boundary quads are
// duplicated, the shrink set's hexes take the copies, the copies move into the shrink set, and one
// new hex joins each boundary quad to its copy. The original nodes (and their CAD owners) stay
// where they were: with at_boundary, the new sheet lies between the mesh boundary and the shrink
// set, so the boundary keeps its nodes and owners (the standard boundary pillow).
#pragma once
#include <utility>
#include <vector>

#include "mesher/core/context.h"
#include "mesher/core/mesh.h"
#include "mesher/core/status.h"

namespace geode {

struct PillowOptions {
  // The copies move inward along the mean outward normal of their pillow quads by this fraction
  // of the mean length of the pillow-quad edges at the node (dimensionless).
  double offset = 0.3;
  // Gauss-Seidel passes of Laplacian smoothing of the copies, each move kept only when it does not
  // lower the minimum scaled Jacobian of the hexes at the node (0: no smoothing).
  int smoothing_passes = 3;
  // Include the shrink set's faces on the mesh boundary in the pillow surface.
  bool at_boundary = true;
  // With at_boundary false: these boundary sides (hex, side 0..5) of shrink-set hexes are in the
  // pillow surface all the same (the sheet then ends on the boundary elsewhere).
  std::vector<std::pair<Index, int>> boundary_sides;
  // > 0: place the copies along the shrink set's hex edges instead (offset and smoothing are then
  // not used): for each distinct outward normal of the node's pillow quads (clusters within 40
  // degrees), the hex edge at the node, in a shrink-set hex, that points most against it; the copy
  // is the node moved by edge_fraction of each of those edges. With 1/3 on a layer of hexes, the
  // copies lie where a 3-subdivision of the hexes puts its nodes.
  double edge_fraction = 0.0;
  // With edge_fraction > 0: the move along each chosen edge is scaled so that it goes
  // edge_fraction of the shallowest cell at the node into the shrink set (the smallest extent
  // along the inward normal of the node's shrink-set hex edges within 60 degrees of it) rather
  // than edge_fraction of the chosen edge. Nested pillows then stay inside the thin folds an
  // earlier pillow left instead of landing on its copies (refine_local.h). The copy is then not
  // exactly the node plus edge_fraction of its `parents` edges.
  bool follow_folds = false;
};

struct PillowReport {
  Index pillow_quads = 0;      // = new hexes
  Index new_nodes = 0;         // the copies
  Index smoothing_moves = 0;   // accepted smoothing moves
  std::vector<Index> source_hex;  // per new hex: the shrink-set hex it lies on
  std::vector<Index> copied;      // per copy (ids #nodes, #nodes + 1, ...): the node it copies
  // With edge_fraction > 0, CSR per copy (in copy order): the far ends of the edges it was moved
  // along (the copy is the node plus edge_fraction of each edge).
  std::vector<Index> parent_offsets, parents;
};

// Pillows `shrink_set` (hex indices, any order, no repeats needed) of `mesh` into `out`. New hexes
// come after the old ones, in face order, in the block of the shrink-set hex they touch; new nodes
// after the old ones in node order, owned by the volume. Side sets keep their (hex, side) entries:
// with at_boundary, a shrink-set hex's boundary side becomes the outer side (5, z = 1) of its
// pillow hex. Node sets and quads are kept. kBadInput for an empty or out-of-range shrink set.
Status pillow(const Mesh& mesh, const std::vector<Index>& shrink_set, const PillowOptions& options,
              Mesh& out, const Context& ctx = {}, PillowReport* report = nullptr);

}  // namespace geode
