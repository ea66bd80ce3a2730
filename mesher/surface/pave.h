// Paving of a face (after Blacker and Stephenson, "Paving: a new approach to automated
// quadrilateral mesh generation", IJNME 32, 1991): quads are laid on the fronts, starting from the
// boundary loops, and the fronts advance inwards until they close.
//
// What is implemented, and how it differs from the paper:
// - The front geometry is measured on the surface itself: angles in the tangent plane of each
//   front node (its outward normal), lengths in 3D, and every new node is projected onto the face
//   (CadQuery::project_to_face, warm-started from the (u,v) of the node it grows from). The first
//   fundamental form is therefore honoured exactly, stretched parameterizations do not distort the
//   quads, and poles and apexes (one node with an averaged normal) and seams (the seam is twice on
//   the boundary, the face is the simply connected region between) need no special case.
// - Node classification by interior angle as in the paper: row end (< end_angle), side, corner,
//   reversal. The front advances one quad at a time at the node of smallest angle (a row is
//   thereby laid node by node from a row end along the sides):
//   * seam: a node below seam_angle has its two neighbours merged (front -2);
//   * row end: the quad (a, b, c, d) closes two adjacent row ends (front -2), else the quad
//     (a, b, c, P) with P completing the parallelogram, or an existing front node near P (front
//     joining: splits a loop, or merges a hole's loop with the outer one);
//   * side, corner, reversal: a quad on the edge (b, c) with two new nodes (front +2) at the
//     row height, directed along the bisector or square to the edge at corners and reversals, so
//     that a corner gets three quads and a reversal four, as the paper's 3 and 5 new nodes do;
//   * fronts that meet: a quad bridging the edge (b, c) to an opposite front edge (x, y).
//   Rows that expand or contract therefore gain (wedge-like, +2) or lose (tuck-like, -2) nodes by
//   the choice among these operations rather than by the paper's separate wedge and tuck passes
//   over a completed row. Every new quad is checked against all front edges and nodes (no
//   crossing, no node inside) in the tangent plane, and must have a positive scaled Jacobian.
// - Closure: a loop of 4 is one quad, of 6 the best of its three two-quad splits, of 8 the best of
//   the centre template (4 quads) and the 4 + 6 splits; loops split only into even parts, so an
//   even boundary (guaranteed by interval assignment) always closes. A loop that no operation can
//   advance is closed by a centre fan when that is valid; otherwise paving fails.
// Cleanup (cleanup.h) and smoothing (smooth.h) run afterwards, in mesh_face().
#pragma once
#include "mesher/core/cad_query.h"
#include "mesher/core/context.h"
#include "mesher/core/status.h"
#include "mesher/surface/face_boundary.h"
#include "mesher/surface/local_mesh.h"

namespace geode::surface {

struct PaveOptions {
  double end_angle = 135.0;   // degrees; below: a row end (Blacker and Stephenson 1991)
  double seam_angle = 40.0;   // degrees; below: a seam closes the angle where a neighbour is free
  double join_radius = 0.55;  // x row height: an existing front node this near a new node's place
                              // is used instead (front joining)
  double bridge_gap = 1.6;    // x row height: fronts nearer than this are bridged, not advanced
  double min_new_sj = 0.2;    // scaled Jacobian a new quad must reach (a stuck front lowers it)
  double min_closure_sj = 0.3;  // a loop split must leave parts of <= 10 nodes closable this well
  double size_blend = 0.5;    // row height = blend * size(p) + (1 - blend) * local front edge
  Index max_quads = 2000000;  // hard stop
};

// Fills `lm` (empty on entry) with the local boundary nodes of all loops of `b` and the paved
// quads. `size` may be empty (the row height then follows the front's edge lengths).
Status pave_face(const CadQuery& cad, const FaceBoundary& b, const Mesh& mesh, const SizeFn& size,
                 const PaveOptions& opt, LocalMesh& lm, const Context& ctx);

}  // namespace geode::surface
