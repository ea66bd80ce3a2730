// See hexagon_split.h.
#include "mesher/surface/hexagon_split.h"

namespace geode::surface {

bool hexagon_across(const LocalMesh& lm, const HalfEdges& half, Index q1, int ka, Index& q2,
                    std::array<Index, 6>& hx) {
  const LocalQuad& A = lm.quads[q1];
  const auto it = half.find({A[(ka + 1) % 4], A[ka]});
  if (it == half.end() || it->second.first == q1) return false;
  q2 = it->second.first;
  const LocalQuad& B = lm.quads[q2];
  const int kb = it->second.second;
  hx = {A[ka], B[(kb + 2) % 4], B[(kb + 3) % 4], A[(ka + 1) % 4], A[(ka + 2) % 4], A[(ka + 3) % 4]};
  for (int i = 0; i < 6; ++i)
    for (int j = i + 1; j < 6; ++j)
      if (lm.same(hx[i], hx[j])) return false;
  return true;
}

std::array<LocalQuad, 4> four_quad_split(const std::array<Index, 6>& h, Index p, Index q) {
  return {LocalQuad{h[5], h[0], p, h[4]}, LocalQuad{h[0], h[1], q, p},
          LocalQuad{h[1], h[2], h[3], q}, LocalQuad{p, q, h[3], h[4]}};
}

}  // namespace geode::surface
