// Repair of a boundary node left in a single quad at a flat boundary angle when both of that
// quad's neighbours along the boundary also have a boundary edge there: quad Q = (b, c, d, a) with
// a-b and b-c on the boundary and b's angle near 180 degrees (ideal valence 3), so Q has a corner
// of about 180 degrees at b and a scaled Jacobian of about 0; every Geode necklace hex on it is
// invalid (l_bracket.stp faces 1 and 14 at surface size 8.04: three such quads where 2.5-wide
// walls between holes and the plate edge are paved). The diagonal swap of cleanup.h
// (repair_flat_boundary) cannot repair it when the neighbour R across Q's far edge c-d also has
// the boundary edge c-e: both splits of the hexagon Q + R keep three boundary nodes in one quad
// and only move the flat corner along the curve.
//
// The repair re-meshes the hexagon (a, b, c, e, f, d) of Q and R = (d, c, e, f) with two new free
// nodes p (above b) and q (above c) into four quads (a, b, p, d), (b, c, q, p), (c, e, f, q),
// (p, q, f, d): b gets two quads (its ideal), c keeps two, p and q get valence 3, f one more. (The
// mirror case, R across d-a, is the same on the reversed hexagon.) It is the hexagon split with
// two interior nodes, the smallest local re-meshing that gives b an interior edge without creating
// a doublet (one new node gives a doublet; a quad alone cannot be split without one). The new
// nodes are placed by blending their neighbours and left to the smoothing that follows
// (smooth.h), which untangles.
#pragma once
#include <vector>

#include "mesher/core/cad_query.h"
#include "mesher/surface/local_mesh.h"

namespace geode::surface {

// `ideal_of[i]`: ideal valence of fixed node i (cleanup.h boundary_ideal_valence); nodes with an
// ideal of 3 or more that lie in exactly one live quad are repaired when a neighbour across one of
// that quad's far edges exists and the six hexagon nodes are distinct (of the two sides, the one
// whose neighbour has the larger scaled Jacobian). Returns the number of nodes repaired; the new
// quads overwrite Q and R, and two quads are appended. Run smoothing afterwards.
int split_flat_boundary(const CadQuery& cad, LocalMesh& lm, const std::vector<int>& ideal_of);

}  // namespace geode::surface
