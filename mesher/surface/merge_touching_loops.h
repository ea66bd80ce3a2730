// A face whose hole touches another of its loops at one mesh node (a CAD vertex on both wires: a
// circular hole tangent to the face's straight edge, as1_assembly.stp faces 107 and 190) is, as
// an open set, simply connected: its boundary is one walk that visits the shared node twice, with
// an angle of 0 at each visit when the touch is tangent. Paving the loops as an annulus (pave.h)
// treats the two entries of the shared node as two nodes a zero gap apart and joins the fronts
// across it: the quads it lays there have a zero-length edge (a triangle: 6 quads at SJ 0 on
// as1_assembly). Merging the loops at the shared node gives paving the true topology: each visit
// is a corner of its own (a cusp closed by one quad), and no quad bridges the gap.
#pragma once
#include "mesher/surface/face_boundary.h"

namespace geode::surface {

// `b` with every pair of loops that share a mesh node (loop_nodes entry) merged into one loop at
// the first such node found: loop l1's entries up to and including the shared node, then loop
// l2's entries from the one after its copy of the node round to that copy, then the rest of l1
// (l1 < l2; the face stays on the left, since a hole runs clockwise). Loop 0 stays the outer
// loop; (u, v) of each entry are kept; vertex_positions follow their entries. Loops that share
// no node are unchanged, so a face without touching loops gives `b` itself.
FaceBoundary merge_touching_loops(const FaceBoundary& b);

}  // namespace geode::surface
