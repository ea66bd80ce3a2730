// See merge_touching_loops.h.
#include "mesher/surface/merge_touching_loops.h"

#include <algorithm>
#include <map>

namespace geode::surface {
namespace {

// Loop l1's entry i1 and loop l2's entry i2 (l1 < l2, positions into loop_nodes) are one mesh node.
struct Touch {
  Index l1 = kNone, i1 = kNone, l2 = kNone, i2 = kNone;
};

Touch find_touch(const FaceBoundary& b) {
  std::map<Index, std::pair<Index, Index>> seen;  // mesh node -> (loop, position) first seen
  for (Index l = 0; l < b.num_loops(); ++l)
    for (Index i = b.loop_offsets[l]; i < b.loop_offsets[l + 1]; ++i) {
      const auto [it, fresh] = seen.emplace(b.loop_nodes[i], std::make_pair(l, i));
      if (!fresh && it->second.first != l) return {it->second.first, it->second.second, l, i};
    }
  return {};
}

// `b` with the loops of `t` merged into loop t.l1 (header).
FaceBoundary merge(const FaceBoundary& b, const Touch& t) {
  std::vector<Index> order;  // new entry -> old entry
  for (Index l = 0; l < b.num_loops(); ++l) {
    if (l == t.l2) continue;
    for (Index i = b.loop_offsets[l]; i < b.loop_offsets[l + 1]; ++i) {
      order.push_back(i);
      if (i != t.i1) continue;
      const Index lo = b.loop_offsets[t.l2], n = b.loop_offsets[t.l2 + 1] - lo;
      for (Index j = 1; j <= n; ++j) order.push_back(lo + (t.i2 - lo + j) % n);
    }
  }
  FaceBoundary r;
  r.face = b.face;
  r.loop_offsets = {0};
  std::vector<Index> new_of(b.loop_nodes.size(), kNone);
  for (Index k = 0; k < static_cast<Index>(order.size()); ++k) {
    new_of[order[k]] = k;
    r.loop_nodes.push_back(b.loop_nodes[order[k]]);
    r.u.push_back(b.u[order[k]]);
    r.v.push_back(b.v[order[k]]);
  }
  for (Index l = 0; l < b.num_loops(); ++l) {
    if (l == t.l2) continue;
    const Index size = b.loop_offsets[l + 1] - b.loop_offsets[l] +
                       (l == t.l1 ? b.loop_offsets[t.l2 + 1] - b.loop_offsets[t.l2] : 0);
    r.loop_offsets.push_back(r.loop_offsets.back() + size);
  }
  for (Index vp : b.vertex_positions) r.vertex_positions.push_back(new_of[vp]);
  std::sort(r.vertex_positions.begin(), r.vertex_positions.end());
  return r;
}

}  // namespace

FaceBoundary merge_touching_loops(const FaceBoundary& b) {
  FaceBoundary r = b;
  for (Touch t = find_touch(r); t.l1 != kNone; t = find_touch(r)) r = merge(r, t);
  return r;
}

}  // namespace geode::surface
