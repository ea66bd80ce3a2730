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
// parameters (the owner invariant of validate.h then holds exactly).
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
};

struct AssociateReport {
  Index boundary_nodes = 0;
  Index on_face = 0, on_curve = 0, on_vertex = 0;  // owners given
  Index without_face = 0;          // boundary nodes with no face within tolerance (left unowned)
  Index boundary_quads = 0;
  Index quads_by_nearest = 0;      // quads whose 4 nodes share no candidate face
  double max_snap = 0.0;           // largest node move / reference length
  Index worst_node = kNone;        // the node of max_snap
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
