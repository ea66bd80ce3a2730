#include "mesher/surface/cleanup.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "mesher/surface/half_edges.h"
#include "mesher/surface/pave_front.h"
#include "mesher/surface/smooth.h"

namespace geode::surface {
namespace {

// Valence = number of distinct edge neighbours (seam copies count once by mesh node).
std::vector<int> valences(const LocalMesh& lm) {
  std::vector<std::vector<Index>> nb(lm.size());
  for (const LocalQuad& q : lm.quads) {
    if (q[0] == kNone) continue;
    for (int k = 0; k < 4; ++k) {
      nb[q[k]].push_back(q[(k + 1) % 4]);
      nb[q[(k + 1) % 4]].push_back(q[k]);
    }
  }
  std::vector<int> val(lm.size(), 0);
  for (Index i = 0; i < lm.size(); ++i) {
    std::sort(nb[i].begin(), nb[i].end());
    val[i] = static_cast<int>(std::unique(nb[i].begin(), nb[i].end()) - nb[i].begin());
  }
  return val;
}

int corner(const LocalQuad& q, Index i) {
  for (int k = 0; k < 4; ++k) if (q[k] == i) return k;
  return -1;
}

// A folded quad (a, b, c, b) or (a, b, a, d): two of its opposite corners are one node, so it has
// no area and each of its edges is used twice by it (a closure whose centre fell back onto a
// loop node makes one: gmsh_part.step face 24, edge 836-8268 used by it and by two quads). Deleting
// it glues the quads across its edges to each other; it is deleted only when each of its two edges
// then has at most two quads, or one at a boundary edge (both nodes fixed).
//
// Edges are counted by mesh node: the two copies of a node where a hole's loop touches the outer
// loop (as1_assembly.stp face 107: circular holes tangent to the face's straight edge at vertex
// 69) are one node, so a fold (x, c1, y, c2) on the copies c1, c2, which paving makes to bridge
// the zero gap between the loops, is found and deleted like (x, m, y, m).
int remove_folds(LocalMesh& lm) {
  std::vector<Index> canon(lm.size());  // local id -> first local id of the same mesh node
  std::map<Index, Index> first;
  for (Index i = 0; i < lm.size(); ++i)
    canon[i] = lm.fixed(i) ? first.emplace(lm.global[i], i).first->second : i;
  std::map<std::pair<Index, Index>, int> uses;  // undirected edge -> live quads using it
  const auto key = [&canon](Index a, Index b) {
    a = canon[a];
    b = canon[b];
    return std::make_pair(std::min(a, b), std::max(a, b));
  };
  for (const LocalQuad& q : lm.quads)
    if (q[0] != kNone)
      for (int k = 0; k < 4; ++k) ++uses[key(q[k], q[(k + 1) % 4])];
  int removed = 0;
  for (LocalQuad& q : lm.quads) {
    if (q[0] == kNone) continue;
    int k = lm.same(q[1], q[3]) ? 0 : lm.same(q[0], q[2]) ? 1 : -1;
    if (k < 0 || lm.same(q[k], q[(k + 2) % 4])) continue;  // no fold, or a quad of two nodes
    // q = (x, m, y, m) read from k: edges {x, m} and {m, y}, each twice in q.
    const Index x = q[k], m = q[(k + 1) % 4], y = q[(k + 2) % 4];
    bool ok = true;
    for (Index e : {x, y}) {
      const int others = uses[key(e, m)] - 2;
      ok = ok && (others == 0 || others == 2 || (others == 1 && lm.fixed(e) && lm.fixed(m)));
    }
    if (!ok) continue;
    for (Index e : {x, y}) uses[key(e, m)] -= 2;
    q[0] = kNone;
    ++removed;
  }
  return removed;
}

int remove_doublets(LocalMesh& lm) {
  int removed = 0;
  const NodeQuads nq = node_quads(lm);
  std::vector<char> dirty(lm.quads.size(), 0);
  for (Index i = 0; i < lm.size(); ++i) {
    if (lm.fixed(i) || nq.off[i + 1] - nq.off[i] != 2) continue;
    const Index q1 = nq.idx[nq.off[i]], q2 = nq.idx[nq.off[i] + 1];
    if (dirty[q1] || dirty[q2]) continue;
    LocalQuad& A = lm.quads[q1];
    const LocalQuad& B = lm.quads[q2];
    const int ka = corner(A, i), kb = corner(B, i);
    // A = (i, x, ya, w), B = (i, w, yb, x): the doublet's two quads share edges i-x and i-w.
    const Index x = A[(ka + 1) % 4], ya = A[(ka + 2) % 4], w = A[(ka + 3) % 4];
    if (B[(kb + 1) % 4] != w || B[(kb + 3) % 4] != x) continue;
    const Index yb = B[(kb + 2) % 4];
    A = {x, ya, w, yb};
    lm.quads[q2][0] = kNone;
    dirty[q1] = dirty[q2] = 1;
    ++removed;
  }
  return removed;
}

int deviation(int val, int ideal) { return (val - ideal) * (val - ideal); }

// One round of diagonal swaps over all interior edges.
int swap_round(LocalMesh& lm, const std::vector<int>& ideal_of, double min_sj) {
  std::vector<int> val = valences(lm);
  const auto ideal = [&](Index i) { return lm.fixed(i) ? ideal_of[i] : 4; };
  // Edge -> (quad, corner of the edge start) for edges walked in quad order.
  const HalfEdges half = half_edges(lm);
  std::vector<char> dirty(lm.quads.size(), 0);
  int swaps = 0;
  for (const auto& [e, qk] : half) {
    const auto it = half.find({e.second, e.first});
    if (e.first > e.second || it == half.end()) continue;
    const Index q1 = qk.first, q2 = it->second.first;
    if (q1 == q2 || dirty[q1] || dirty[q2]) continue;
    const LocalQuad A = lm.quads[q1], B = lm.quads[q2];
    const int ka = qk.second, kb = it->second.second;
    // A = (a, b, c, d) with edge a->b; B = (b, a, f, g). Hexagon (a, f, g, b, c, d).
    const std::array<Index, 6> hx{A[ka], B[(kb + 2) % 4], B[(kb + 3) % 4], A[(ka + 1) % 4],
                                  A[(ka + 2) % 4], A[(ka + 3) % 4]};
    std::array<Index, 6> sorted = hx;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) continue;
    const int before = deviation(val[hx[0]], ideal(hx[0])) + deviation(val[hx[3]], ideal(hx[3]));
    const double was = std::min(local_quad_sj(lm, A), local_quad_sj(lm, B));
    int best_gain = 0, best_s = -1;
    double best_now = was + 0.1;  // a swap that is not a valence gain must raise the quality
    for (int s : {1, 2}) {  // new diagonal hx[s] - hx[s+3]
      const int after_old = deviation(val[hx[0]] - 1, ideal(hx[0])) +
                            deviation(val[hx[3]] - 1, ideal(hx[3]));
      const Index p = hx[s], r = hx[s + 3];
      const int gain = before + deviation(val[p], ideal(p)) + deviation(val[r], ideal(r)) -
                       after_old - deviation(val[p] + 1, ideal(p)) - deviation(val[r] + 1, ideal(r));
      if (val[hx[0]] <= 2 || val[hx[3]] <= 2) continue;
      const LocalQuad n1{hx[s], hx[s + 1], hx[s + 2], hx[s + 3]};
      const LocalQuad n2{hx[s + 3], hx[(s + 4) % 6], hx[(s + 5) % 6], hx[s]};
      const double now = std::min(local_quad_sj(lm, n1), local_quad_sj(lm, n2));
      const bool valence_gain = gain > best_gain && (now >= min_sj || now >= was);
      const bool quality_gain = best_gain == 0 && gain >= -2 && now > best_now;
      if (!valence_gain && !quality_gain) continue;
      if (valence_gain) best_gain = gain;
      best_now = std::max(best_now, now);
      best_s = s;
    }
    if (best_s < 0) continue;
    const int s = best_s;
    lm.quads[q1] = {hx[s], hx[s + 1], hx[s + 2], hx[s + 3]};
    lm.quads[q2] = {hx[s + 3], hx[(s + 4) % 6], hx[(s + 5) % 6], hx[s]};
    --val[hx[0]]; --val[hx[3]]; ++val[hx[s]]; ++val[hx[s + 3]];
    dirty[q1] = dirty[q2] = 1;
    ++swaps;
  }
  return swaps;
}

// A boundary node in a single quad although its angle asks for two or more (a quad with two
// boundary edges meeting at a flat angle): the quad and a neighbour across one of its two far
// edges are re-split by the hexagon diagonal through the boundary node (Canann et al.'s boundary
// repair by swapping). Smoothing then fixes the free nodes.
int repair_flat_boundary(LocalMesh& lm, const std::vector<int>& ideal_of) {
  const NodeQuads nq = node_quads(lm);
  const HalfEdges half = half_edges(lm);
  std::vector<char> dirty(lm.quads.size(), 0);
  int repaired = 0;
  for (Index b1 = 0; b1 < lm.size(); ++b1) {
    if (!lm.fixed(b1) || ideal_of[b1] < 3 || nq.off[b1 + 1] - nq.off[b1] != 1) continue;
    const Index qi = nq.idx[nq.off[b1]];
    if (dirty[qi]) continue;
    const LocalQuad Q = lm.quads[qi];
    const int k = corner(Q, b1);
    double best = std::min(0.0, local_quad_sj(lm, Q));  // must beat the quad it replaces
    std::array<LocalQuad, 2> out;
    Index other = kNone;
    for (int side : {1, 2}) {  // far edges Q[k+1]->Q[k+2] and Q[k+2]->Q[k+3]
      const Index s0 = Q[(k + side) % 4], s1 = Q[(k + side + 1) % 4];
      const auto it = half.find({s1, s0});
      if (it == half.end() || dirty[it->second.first]) continue;
      const LocalQuad& R = lm.quads[it->second.first];
      const int r = corner(R, s1);  // R = (s1, s0, y, z)
      const Index y = R[(r + 2) % 4], z = R[(r + 3) % 4];
      // Hexagon from b1: Q's nodes up to s0, then y, z (R), then Q's nodes from s1 on.
      std::array<Index, 6> hx;
      int m = 0;
      for (int t = 0; t < 4; ++t) {
        hx[m++] = Q[(k + t) % 4];
        if (Q[(k + t) % 4] == s0) { hx[m++] = y; hx[m++] = z; }
      }
      const LocalQuad n1{hx[0], hx[1], hx[2], hx[3]}, n2{hx[3], hx[4], hx[5], hx[0]};
      std::array<Index, 6> sorted = hx;
      std::sort(sorted.begin(), sorted.end());
      if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) continue;
      const double now = std::min(local_quad_sj(lm, n1), local_quad_sj(lm, n2));
      if (now > best) { best = now; out = {n1, n2}; other = it->second.first; }
    }
    if (other == kNone) continue;
    lm.quads[qi] = out[0];
    lm.quads[other] = out[1];
    dirty[qi] = dirty[other] = 1;
    ++repaired;
  }
  return repaired;
}

}  // namespace

std::vector<int> boundary_ideal_valence(const LocalMesh& lm,
                                        const std::vector<std::vector<Index>>& loops) {
  std::vector<int> ideal(lm.size(), 4);
  for (const auto& L : loops) {
    const std::size_t n = L.size();
    for (std::size_t k = 0; k < n; ++k) {
      const double t = front_angle(lm, L[(k + n - 1) % n], L[k], L[(k + 1) % n]);
      ideal[L[k]] = std::max(2, static_cast<int>(std::lround(t / (M_PI / 2))) + 1);
    }
  }
  return ideal;
}

CleanupReport cleanup_local_mesh(LocalMesh& lm, const std::vector<int>& boundary_ideal,
                                 const CleanupOptions& opt) {
  CleanupReport r;
  for (int pass = 0; pass < opt.passes; ++pass) {
    const int d = remove_folds(lm) + remove_doublets(lm);
    const int s = swap_round(lm, boundary_ideal, opt.min_sj) + repair_flat_boundary(lm, boundary_ideal);
    r.doublets += d;
    r.swaps += s;
    if (d == 0 && s == 0) break;
  }
  return r;
}

}  // namespace geode::surface
