// The boundary residual of a sweep layer's affine fit (lsq_projection.h) carried to the section's
// inner nodes loop by loop. The affine map of Roca and Sarrate (IMR 2006) cannot follow a section
// whose rims scale differently (a shaft whose outside narrows along the sweep while its bore stays
// the same): the residual then runs from outward on one rim to inward on the other. Inverse-
// distance weighting over all rim nodes at once (lsq_projection.h) is dominated by the nearest
// rim and turns over between the rims, which folds the nodes there; so the fixed nodes are split
// into groups (connected through the section's edges: each rim loop, each pinned ring) and
//   u(p) = sum_G u_G(p) / d_G(p) / sum_G 1 / d_G(p),
// d_G the distance from p to the nearest point of G's edges and u_G the residual there, linear
// along the edge (not an average over G's nodes, which shortens a residual that turns with the
// rim, such as a radial one). Between two loops this is the linear blend by distance, r' = r_in +
// (r - r_in) (R'_out - r'_in) / (R_out - r_in) for concentric circles.
#pragma once
#include <array>
#include <vector>

#include "mesher/core/mesh.h"

namespace geode::volume {

class SectionResidual {
 public:
  // `n` nodes; `edges` of the section graph; `fixed[i]`: node i carries a residual.
  void build(Index n, const std::vector<std::array<Index, 2>>& edges, const std::vector<char>& fixed);
  // pos: every node's position in the layer the fit maps from; val: the fixed nodes' residuals.
  // Returns the residual of every node (the fixed ones unchanged).
  std::vector<Vec3> spread(const std::vector<Vec3>& pos, const std::vector<Vec3>& val) const;

 private:
  std::vector<std::vector<Index>> groups_;                  // fixed nodes, by connected group
  std::vector<std::vector<std::array<Index, 2>>> group_edges_;  // edges between them, per group
  std::vector<char> fixed_;
};

}  // namespace geode::volume
