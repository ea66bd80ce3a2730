// What a face mesher starts from: the face's boundary as closed loops of curve-mesh nodes that
// already exist in the mesh (so neighbouring faces share them), with their (u,v) on this face.
#pragma once
#include <functional>
#include <vector>

#include "mesher/core/mesh.h"

namespace geode {

struct FaceBoundary {
  Index face = kNone;
  // CSR loops: loop l is loop_nodes[loop_offsets[l] .. loop_offsets[l+1]), the face on the left
  // walking the loop (outer loop counter-clockwise about the outward normal, holes clockwise);
  // the first node is not repeated at the end. Loop 0 is the outer loop.
  std::vector<Index> loop_offsets{0};
  std::vector<Index> loop_nodes;
  // (u, v) on this face of each loop_nodes entry. A node on a seam of a periodic face appears in a
  // loop on both sides, with the u (or v) of the side it is used on.
  std::vector<double> u, v;
  // Index into loop_nodes where a CAD vertex sits (candidates for map corners), ascending.
  std::vector<Index> vertex_positions;

  Index num_loops() const { return static_cast<Index>(loop_offsets.size()) - 1; }
};

// Target edge length at a point (model units).
using SizeFn = std::function<double(const Vec3& p)>;

}  // namespace geode
