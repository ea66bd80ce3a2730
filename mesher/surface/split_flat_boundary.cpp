// See split_flat_boundary.h.
#include "mesher/surface/split_flat_boundary.h"

#include <algorithm>

#include "mesher/surface/half_edges.h"
#include "mesher/surface/hexagon_split.h"
#include "mesher/surface/smooth.h"

namespace geode::surface {
namespace {

// Only a quad this flat at the boundary node is re-meshed (a corner of about 168 degrees or more).
constexpr double kFlatSJ = 0.2;

// 0.5 a + 0.25 b + 0.25 c, in 3D and in (u, v).
Index blended_node(const CadQuery& cad, LocalMesh& lm, Index a, Index b, Index c) {
  const Vec3 x = 0.5 * lm.p[a] + 0.25 * lm.p[b] + 0.25 * lm.p[c];
  const std::array<double, 2> uv{0.5 * lm.uv[a][0] + 0.25 * lm.uv[b][0] + 0.25 * lm.uv[c][0],
                                 0.5 * lm.uv[a][1] + 0.25 * lm.uv[b][1] + 0.25 * lm.uv[c][1]};
  return add_free_node(cad, lm, x, uv);
}

}  // namespace

int split_flat_boundary(const CadQuery& cad, LocalMesh& lm, const std::vector<int>& ideal_of) {
  const Index n0 = std::min(lm.size(), static_cast<Index>(ideal_of.size()));
  const NodeQuads nq = node_quads(lm);
  const HalfEdges half = half_edges(lm);
  std::vector<char> dirty(lm.quads.size(), 0);
  int repaired = 0;
  for (Index b = 0; b < n0; ++b) {
    if (!lm.fixed(b) || ideal_of[b] < 3 || nq.off[b + 1] - nq.off[b] != 1) continue;
    const Index qi = nq.idx[nq.off[b]];
    const LocalQuad Q = lm.quads[qi];
    if (dirty[qi] || local_quad_sj(lm, Q) >= kFlatSJ) continue;
    int k = 0;
    while (Q[k] != b) ++k;
    Index best_r = kNone;
    double best_sj = -2;
    std::array<Index, 6> best_h{};
    bool best_rev = false;
    for (int side : {1, 2}) {  // R across c-d: hexagon (b, c, e, f, d, a); across d-a: mirrored
      // hexagon_across() from Q's corner c (side 1) or d (side 2): (c, e, f, d, a, b) or
      // (d, e, f, a, b, c) for R = (d, c, e, f) or (a, d, e, f); h starts at b, reversed on side 2.
      Index r = kNone;
      std::array<Index, 6> hx;
      if (!hexagon_across(lm, half, qi, (k + side) % 4, r, hx) || dirty[r]) continue;
      const std::array<Index, 6> h =
          side == 1 ? std::array<Index, 6>{hx[5], hx[0], hx[1], hx[2], hx[3], hx[4]}
                    : std::array<Index, 6>{hx[4], hx[3], hx[2], hx[1], hx[0], hx[5]};
      const double sj = local_quad_sj(lm, lm.quads[r]);
      if (sj <= best_sj) continue;
      best_sj = sj;
      best_r = r;
      best_h = h;
      best_rev = side == 2;
    }
    if (best_r == kNone) continue;
    const std::array<Index, 6>& h = best_h;
    const Index p = blended_node(cad, lm, h[0], h[4], h[1]);
    const Index q = blended_node(cad, lm, h[1], h[3], h[2]);
    // The hexagon's split into four quads (hexagon_split.h); the mirrored hexagon runs clockwise,
    // so each quad is reversed to stay counter-clockwise.
    std::array<LocalQuad, 4> nw = four_quad_split(h, p, q);
    if (best_rev)
      for (LocalQuad& x : nw) std::swap(x[1], x[3]);
    lm.quads[qi] = nw[0];
    lm.quads[best_r] = nw[1];
    lm.quads.push_back(nw[2]);
    lm.quads.push_back(nw[3]);
    dirty[qi] = dirty[best_r] = 1;
    dirty.push_back(1);
    dirty.push_back(1);
    ++repaired;
  }
  return repaired;
}

}  // namespace geode::surface
