// The directed edges of a face's live quads: edge (a, b), walked in quad order (counter-clockwise
// about the face normal), -> (quad, corner k with quad[k] = a). The twin of an interior edge is
// (b, a); a boundary edge has none. Used by the local topology edits (cleanup.h diagonal swaps and
// flat-boundary repair, split_flat_boundary.h, untangle.h hexagon re-splits), which all find the
// quad across an edge this way.
#pragma once
#include <map>
#include <utility>

#include "mesher/surface/local_mesh.h"

namespace geode::surface {

using HalfEdges = std::map<std::pair<Index, Index>, std::pair<Index, int>>;

// Deleted quads (q[0] == kNone) are skipped; a directed edge used twice (a fold) keeps the later
// quad.
HalfEdges half_edges(const LocalMesh& lm);

}  // namespace geode::surface
