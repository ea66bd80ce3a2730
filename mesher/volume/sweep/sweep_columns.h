// The layer structure of a one-to-one sweep read off the surface mesh: from every boundary edge of
// the source face's mesh, the column of side quads (the mapped side faces) up to the target, so
// each source boundary node gets its column of nodes, layer 0 (the node itself) to layer L (on
// the target's boundary). The sweep is possible only if every side quad lies in exactly one column
// and all columns have L quads (Blacker, "The Cooper tool", IMR 1996: the linking sides must be
// mapped with the same number of layers).
#pragma once
#include <vector>

#include "mesher/core/mesh.h"
#include "mesher/core/status.h"
#include "mesher/volume/map/volume_boundary.h"

namespace geode::volume {

struct SweepColumns {
  Index layers = 0;                   // L
  std::vector<Quad> source;           // source quads, oriented outward of the volume
  std::vector<Index> boundary;        // source boundary nodes, ascending ids
  std::vector<Index> column;          // boundary.size() x (L + 1): node of boundary[b] at layer k
                                      // is column[b * (L + 1) + k]
  std::vector<Index> interior;        // source nodes not on its boundary, ascending ids
  // Source boundary edges (a, b) as the outward source quads run through them, as positions in
  // `boundary`: the loops' orientation, used for the loops' area vector.
  std::vector<std::array<Index, 2>> edges;
  Index at(Index b, Index k) const { return column[b * (layers + 1) + k]; }
};

// Walks the column of side quads `side` (edge map `em`) up from the edge a->b of the face below
// (the side quad above holds b->a); up_a, up_b get the nodes above a and b, layer 0 (a, b) to the
// column's top. Marks the quads in `used`; kFailed if one is met twice or is oriented otherwise.
Status walk_column(const std::vector<Quad>& side, const QuadEdgeMap& em, std::vector<char>& used,
                   Index a, Index b, std::vector<Index>& up_a, std::vector<Index>& up_b);

// `quads`, `face`: the volume boundary oriented outward (volume_boundary.h). Quads of `source`
// are the source, quads of `target` are ignored, all others are sides.
Status sweep_columns(const std::vector<Quad>& quads, const std::vector<Index>& face, Index source,
                     Index target, SweepColumns& out);

}  // namespace geode::volume
