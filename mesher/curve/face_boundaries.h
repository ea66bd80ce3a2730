// The boundary of every face as the face mesher wants it (mesher/surface/face_boundary.h), built
// from the curve mesh and the face's loops (CadQuery::face_loops):
//   - each loop walks its curve uses; a reversed use walks the curve's entries backwards; each
//     use contributes all its entries but the last (the next use starts there), so shared vertex
//     nodes are not repeated and a loop's length is the sum of its uses' interval counts;
//   - (u, v) of every entry from curve_uv_on_face(curve, t, face, seam_side) of the use it comes
//     from, so a seam's nodes appear twice with the u (or v) of each side, and a vertex takes the
//     parameters of the curve that starts at it;
//   - a degenerate use (n = 0: cone apex, sphere pole) contributes its vertex node once, with the
//     (u, v) of the degenerate edge's start. The pole therefore appears twice in a row, at both
//     ends of the degenerate side in parameter space (same node id, different (u, v)): a face
//     mesher working in (u, v) sees a side of zero 3D length; one working in 3D drops the repeat.
//     Such sides are not counted by the parity constraint (they have no intervals);
//   - vertex_positions lists the entries whose node is owned by a CAD vertex.
#pragma once
#include <vector>

#include "mesher/core/cad_query.h"
#include "mesher/core/mesh.h"
#include "mesher/core/status.h"
#include "mesher/curve/curve_mesh.h"
#include "mesher/surface/face_boundary.h"

namespace geode {

// One face. kFailed when the CadQuery gives no loops for the face.
Status face_boundary(const CadQuery& cad, const CurveMesh& curves, const Nodes& nodes, Index face,
                     FaceBoundary& out);

// Every face, indexed by face id; the first failing face's status is returned (the others are
// still built).
Status face_boundaries(const CadQuery& cad, const CurveMesh& curves, const Nodes& nodes,
                       std::vector<FaceBoundary>& out);

}  // namespace geode
