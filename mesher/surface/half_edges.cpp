// See half_edges.h.
#include "mesher/surface/half_edges.h"

namespace geode::surface {

HalfEdges half_edges(const LocalMesh& lm) {
  HalfEdges half;
  for (Index q = 0; q < static_cast<Index>(lm.quads.size()); ++q)
    if (lm.quads[q][0] != kNone)
      for (int k = 0; k < 4; ++k) half[{lm.quads[q][k], lm.quads[q][(k + 1) % 4]}] = {q, k};
  return half;
}

}  // namespace geode::surface
