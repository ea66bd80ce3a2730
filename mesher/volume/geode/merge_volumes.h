// One conformal mesh from the per-volume Geode meshes of a model: the nodes on CAD faces shared by
// two volumes are made once from the same surface nodes on both sides, so they are merged by
// position (nodes owned by a vertex, curve or face only, within `tol`); blocks and side sets are
// appended in volume order.
#pragma once
#include <vector>

#include "mesher/core/mesh.h"

namespace geode {

// Appends `part` to `out`. tol: absolute merge distance (model units, L-infinity).
void append_volume_mesh(Mesh& out, const Mesh& part, double tol);

}  // namespace geode
