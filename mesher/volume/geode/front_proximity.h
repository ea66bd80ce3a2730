// How far a node can move into the solid before meeting the boundary elsewhere: the first hit of
// the ray from the node along its offset direction on the boundary quads not incident to the node
// (each quad split in two triangles; Möller and Trumbore, "Fast, minimum storage ray-triangle
// intersection", JGT 1997), found in a uniform grid of the triangles. The necklace layer limits
// its thickness by it so that opposite fronts do not cross.
#pragma once
#include <vector>

#include "mesher/core/mesh.h"

namespace geode {

// mesh.quads: the closed boundary. dirs: per node (zero = no query). max_dist: per node, the
// largest distance of interest (model units). Returns per node the distance along dirs[i]
// normalized to the first hit, or max_dist[i] when there is none closer (or no query).
std::vector<double> ray_clearance(const Mesh& mesh, const std::vector<Vec3>& dirs,
                                  const std::vector<double>& max_dist);

}  // namespace geode
