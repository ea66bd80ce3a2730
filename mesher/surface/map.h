// Mapping of a four-sided face: a structured grid by transfinite interpolation (Gordon and Hall,
// "Construction of curvilinear co-ordinate systems and applications to mesh generation", IJNME 7,
// 1973) of the boundary nodes' (u, v), blended by 3D arc length along the sides.
//
// Why on the parameters: TFI is affine-invariant, so a parameterization that is an affine map of
// the surface (any plane, u scaled by 100, the developable cylinder and cone) gives exactly the
// grid of physical-space TFI, and on doubly periodic faces (torus), where a physical-space TFI of
// the seam circles leaves the surface altogether, the parameter rectangle maps exactly. What is
// left of a non-affine parameterization (node crowding where |du| varies) is corrected by the
// blending weights taken from 3D arc length instead of node index, and by the constrained
// smoothing that mesh_face() runs afterwards in 3D with re-projection (smooth.h).
#pragma once
#include "mesher/core/cad_query.h"
#include "mesher/core/status.h"
#include "mesher/surface/face_boundary.h"
#include "mesher/surface/local_mesh.h"
#include "mesher/surface/map_sides.h"

namespace geode::surface {

// Fills `lm` (empty on entry) with the boundary nodes of loop 0 and an (I+1) x (J+1) grid, I =
// sides.counts[0], J = sides.counts[1]. Fails unless opposite counts match.
Status map_face(const CadQuery& cad, const FaceBoundary& b, const Mesh& mesh, const MapSides& sides,
                LocalMesh& lm);

}  // namespace geode::surface
