// Association of a hex mesh read from a file with the CAD it was made from (issue 7: "`--cad
// INPUT` associates its boundary nodes with CAD curves and faces by projection"), so that sheet
// operations on any all-hex mesh keep every node's CAD owner and project new boundary nodes onto
// the true CAD.
//
// Method. Every boundary node is projected onto the faces whose sampled bounding box (inflated)
// contains it; the faces within tolerance are its candidate faces. A boundary quad lies on the
// candidate face shared by its four nodes (the one nearest its centroid when several are shared;
// the one nearest its nodes when none is). A node then takes its owner from the CAD faces of its
// boundary quads (DESIGN.md "a node's owner is (dim, id, params)"): one face -> that face; two ->
// the curve they share that is nearest; three or more, or a curve end within tolerance -> the
// vertex; volume nodes -> the volume. Owned nodes are snapped onto their entity at the projected
// parameters (the owner invariant of validate.h then holds exactly), except that association
// never spoils the mesh it reads:
// - a node within keep_tol of its entity is not moved (only its owner parameters are set);
// - a vertex is owned by one node, the nearest; other nodes near it take their nearest curve
//   within tolerance, else their nearest face;
// - a snap that would make a hex around the node invalid (exact test, quality.h) that was valid
//   is refused; the node then tries the same fallbacks (curve for a vertex, then face), and is
//   left unowned where it is when none fits (counted in left_unowned).
// Measured (issue 7): main's `geode grid` mesh of pump_housing (31,588 hexes, 52 inverted) had 18
// valid hexes made invalid by the snaps before these rules (nodes moved up to 1e-4 x diagonal
// onto curves, several onto one vertex).
#pragma once
#include <vector>

#include "mesher/core/cad_query.h"
#include "mesher/core/context.h"
#include "mesher/core/mesh.h"
#include "mesher/core/status.h"

namespace geode {

struct AssociateOptions {
  // A node lies on a CAD entity when its distance is <= tol * reference length (dimensionless).
  double tol = 1e-4;
  // Reference length (model units); 0: the bounding-box diagonal of the mesh nodes.
  double reference_length = 0.0;
  // Samples per parameter direction of each face for its bounding box (the box is inflated by
  // 5% of its diagonal plus the tolerance, so that the sampled surface covers the trimmed face).
  int bbox_samples = 24;
  bool snap = true;  // move owned nodes onto their entity (else the owner parameters only)
  // A node within keep_tol * reference length of its entity is not moved (dimensionless; below
  // the owner invariant tolerance of validate.h, 1e-6, so that check_cad holds).
  double keep_tol = 1e-7;
};

struct AssociateReport {
  Index boundary_nodes = 0;
  Index on_face = 0, on_curve = 0, on_vertex = 0;  // owners given
  Index without_face = 0;          // boundary nodes with no face within tolerance (left unowned)
  Index boundary_quads = 0;
  Index quads_by_nearest = 0;      // quads whose 4 nodes share no candidate face
  double max_snap = 0.0;           // largest node move / reference length
  Index worst_node = kNone;        // the node of max_snap
  Index kept = 0;                  // owned nodes left in place (within keep_tol)
  Index snaps_refused = 0;         // snaps refused: they would have made a valid hex invalid
  Index vertex_taken = 0;          // nodes near a vertex another node owns (given a curve/face)
  Index left_unowned = 0;          // boundary nodes no owner fitted without an invalid hex
  Index first_unowned = kNone;     // the first of those
};

// Sets the owners of every node of `mesh` (boundary nodes on the CAD faces, curves and vertices,
// others the volume: the block's volume, or volume 0 of a one-volume CAD), replaces mesh.quads and
// mesh.quad_face with the boundary faces of the hexes (outward, topology.h order) and the CAD face
// of each (kNone where no face was found). Threaded over nodes; the result does not depend on
// ctx.threads. kBadInput for a mesh without hexes.
Status associate_cad(Mesh& mesh, const CadQuery& cad, const AssociateOptions& options,
                     AssociateReport* report = nullptr, const Context& ctx = {});

// The CAD face of each boundary face of the hexes (boundary_faces(build_faces(mesh.hexes))
// order): from mesh.quads / quad_face where a quad has the same nodes, else from the owners of
// its nodes (a face owner common to them; kNone if none).
std::vector<Index> boundary_cad_faces(const Mesh& mesh, const std::vector<Quad>& boundary_quads);

}  // namespace geode
