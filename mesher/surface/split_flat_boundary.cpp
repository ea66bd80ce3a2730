// See split_flat_boundary.h.
#include "mesher/surface/split_flat_boundary.h"

#include <algorithm>

#include "mesher/surface/half_edges.h"
#include "mesher/surface/smooth.h"

namespace geode::surface {
namespace {

// Only a quad this flat at the boundary node is re-meshed (a corner of about 168 degrees or more).
constexpr double kFlatSJ = 0.2;

int corner_of(const LocalQuad& q, Index i) {
  for (int k = 0; k < 4; ++k)
    if (q[k] == i) return k;
  return -1;
}

bool distinct(const LocalMesh& lm, const std::array<Index, 6>& h) {
  for (int i = 0; i < 6; ++i)
    for (int j = i + 1; j < 6; ++j)
      if (lm.same(h[i], h[j])) return false;
  return true;
}

// The hexagon h (counter-clockwise from the flat node h[0]; the neighbour's own nodes are h[2],
// h[3]) split with free nodes p, q into four quads; `reversed`: h runs clockwise (the mirror case),
// so each quad is reversed to stay counter-clockwise.
std::array<LocalQuad, 4> split_quads(const std::array<Index, 6>& h, Index p, Index q, bool reversed) {
  std::array<LocalQuad, 4> out{LocalQuad{h[5], h[0], p, h[4]}, LocalQuad{h[0], h[1], q, p},
                               LocalQuad{h[1], h[2], h[3], q}, LocalQuad{p, q, h[3], h[4]}};
  if (reversed)
    for (LocalQuad& x : out) std::swap(x[1], x[3]);
  return out;
}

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
    const int k = corner_of(Q, b);
    const Index c = Q[(k + 1) % 4], d = Q[(k + 2) % 4], a = Q[(k + 3) % 4];
    Index best_r = kNone;
    double best_sj = -2;
    std::array<Index, 6> best_h{};
    bool best_rev = false;
    for (int side : {1, 2}) {  // R across c-d: hexagon (b, c, e, f, d, a); across d-a: mirrored
      const auto it = side == 1 ? half.find({d, c}) : half.find({a, d});
      if (it == half.end() || dirty[it->second.first]) continue;
      const LocalQuad& R = lm.quads[it->second.first];
      const int r = corner_of(R, side == 1 ? d : a);
      const Index y = R[(r + 2) % 4], z = R[(r + 3) % 4];
      const std::array<Index, 6> h = side == 1 ? std::array<Index, 6>{b, c, y, z, d, a}
                                               : std::array<Index, 6>{b, a, z, y, d, c};
      const double sj = local_quad_sj(lm, R);
      if (!distinct(lm, h) || sj <= best_sj) continue;
      best_sj = sj;
      best_r = it->second.first;
      best_h = h;
      best_rev = side == 2;
    }
    if (best_r == kNone) continue;
    const std::array<Index, 6>& h = best_h;
    const Index p = blended_node(cad, lm, h[0], h[4], h[1]);
    const Index q = blended_node(cad, lm, h[1], h[3], h[2]);
    const std::array<LocalQuad, 4> nw = split_quads(h, p, q, best_rev);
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
