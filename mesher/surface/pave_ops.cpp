// The local paving operations (pave_paver.h; Blacker and Stephenson 1991, section 3): seams, row
// ends and tucks, front joining, inserts on sides, corners and reversals, and bridges between
// fronts that meet.
#include <algorithm>

#include "mesher/surface/pave_paver.h"

namespace geode::surface::pave_detail {

// A direction in the tangent plane at node i: the unit vector toward x rotated by `turn` radians
// about the normal (counter-clockwise seen from outside).
Vec3 turned(const LocalMesh& lm, Index i, const Vec3& x, double turn) {
  const Vec3& n = lm.n[i];
  Vec3 e = x - lm.p[i];
  e -= e.dot(n) * n;
  e.normalize();
  return std::cos(turn) * e + std::sin(turn) * n.cross(e);
}


// Seam (Blacker and Stephenson 1991, section 3.3): a small angle at b closes by merging its
// neighbours a and c (the fixed one stays; two free ones meet half-way). Front -2, no quad.
bool Paver::seam(Index l, Index k) {
  const FrontLoop& L = loops[l];
  const Index a = at(L, k - 1), c = at(L, k + 1);
  if (lm.fixed(a) && lm.fixed(c)) return false;
  // a and c must not already share a quad. Only the quads at a, c and the merged node are looked
  // at (quads_at): a scan of all quads here was a quarter of paving's time (pocket_block.stp).
  for (Index qi : quads_at(a)) {
    const LocalQuad& q = lm.quads[qi];
    if (q[0] != kNone && std::find(q.begin(), q.end(), c) != q.end()) return false;
  }
  const Index keep = lm.fixed(a) ? a : c, gone = keep == a ? c : a;
  std::vector<LocalQuad> saved;
  for (Index qi : quads_at(gone)) saved.push_back(lm.quads[qi]);
  const Vec3 p0 = lm.p[keep], n0 = lm.n[keep];
  const auto uv0 = lm.uv[keep];
  // The nodes whose angles the merge changes: b, keep, the nodes of the quads at a and c, and the
  // front neighbours of the merged node. A boundary node's angle sum before is its bound after.
  std::vector<std::pair<Index, double>> watch;
  const auto add_watch = [&](Index v) {
    for (const auto& w : watch) if (w.first == v) return;
    watch.push_back({v, lm.fixed(v) ? angle_sum(v, quads_at(v), kNone, {}, kNone, kNone) : 2 * M_PI});
  };
  add_watch(at(L, k)); add_watch(keep); add_watch(at(L, k - 2)); add_watch(at(L, k + 2));
  for (Index g : {a, c})
    for (Index qi : quads_at(g))
      if (lm.quads[qi][0] != kNone) for (Index i : lm.quads[qi]) if (i != gone) add_watch(i);
  if (!lm.fixed(keep)) place_node(cad, lm, keep, 0.5 * (lm.p[a] + lm.p[c]));
  double m = std::numeric_limits<double>::infinity();
  for (Index g : {gone, keep})
    for (Index qi : quads_at(g)) {
      LocalQuad& q = lm.quads[qi];
      if (q[0] == kNone) continue;
      for (Index& i : q) if (i == gone) i = keep;
      m = std::min(m, sj(q));
    }
  FrontLoop r = rotated(l, k);  // [b, c, ..., a]
  r.pop_back();
  r.erase(r.begin());
  r[0] = keep;
  for (Index& i : r) if (i == gone) i = keep;
  // The quads and the front wedges at the merged node must not overlap: their angles sum to at
  // most a full turn (2 pi for a free node; at a fixed node, at most what they summed to before).
  // Every quad being valid is not enough: a seam whose quads wrap more than the full turn around
  // the merged node laid them over each other (pump_housing.stp face 23), and the fronts then
  // grew over that paved ground.
  if (m >= min_sj) {
    std::vector<Index> at_keep = quads_at(keep);
    at_keep.insert(at_keep.end(), quads_at(gone).begin(), quads_at(gone).end());
    for (const auto& [v, bound] : watch)
      if (angle_sum(v, v == keep ? at_keep : quads_at(v), l, r, gone, keep) > bound + 1e-6) {
        m = -2;
        break;
      }
    // Nor may the quads now at the merged node reach over the front beyond it: its moved edges
    // must cross no front edge and hold no front node (as1_assembly.stp face 110: a seam's quad
    // stretched over a front and onto paved quads). Tested on the fronts as the seam leaves them.
    if (m >= min_sj) {
      std::vector<FrontLoop> after = loops;
      for (FrontLoop& other : after) for (Index& i : other) if (i == gone) i = keep;
      after[l] = r;
      std::vector<LocalQuad> moved;
      for (Index qi : at_keep) if (lm.quads[qi][0] != kNone) moved.push_back(lm.quads[qi]);
      if (!quads_clear_at(lm, after, moved, keep)) m = -2;
    }
  }
  if (!(m >= min_sj)) {
    const std::vector<Index>& at_gone = quads_at(gone);
    for (std::size_t i = 0; i < at_gone.size(); ++i) lm.quads[at_gone[i]] = saved[i];
    lm.p[keep] = p0; lm.n[keep] = n0; lm.uv[keep] = uv0;
    return false;
  }
  if (!quads_at(gone).empty()) {
    if (keep >= static_cast<Index>(node_quads.size())) node_quads.resize(keep + 1);
    node_quads[keep].insert(node_quads[keep].end(), node_quads[gone].begin(), node_quads[gone].end());
    node_quads[gone].clear();
  }
  // `gone` may also be a pinch node of this or another loop (loops split by join() share one):
  // those entries become `keep` too, or the front would reference a node no quad uses any more.
  for (Index& i : r) if (i == gone) i = keep;
  for (FrontLoop& other : loops) for (Index& i : other) if (i == gone) i = keep;
  replace_loop(l, {std::move(r)});
  return true;
}

// Two adjacent row ends b and c: the quad (a, b, c, d) closes them. Front -2.
bool Paver::close_ends(Index l, Index k) {
  const FrontLoop& L = loops[l];
  if (L.size() <= 4) return false;
  const LocalQuad q{at(L, k - 1), at(L, k), at(L, k + 1), at(L, k + 2)};
  if (sj(q) < min_sj) return false;
  const double r = 3 * (lm.p[q[3]] - lm.p[q[0]]).norm() + (lm.p[q[1]] - lm.p[q[0]]).norm();
  if (!clear({{q[3], q[0]}}, q, q[1], r)) return false;
  emit(q);
  FrontLoop rr = rotated(l, k);  // [b, c, d, ..., a]
  rr.erase(rr.begin(), rr.begin() + 2);
  replace_loop(l, {std::move(rr)});
  return true;
}

// Front joining at a row end: the quad (a, b, c, f) with f an existing front node, at position j
// of loop m. In the same loop this splits it into [c .. f] and [f .. a] (both must be even); with
// another loop (a hole) it merges the two.
bool Paver::join(Index l, Index k, Index m, Index j) {
  const FrontLoop& L = loops[l];
  const Index a = at(L, k - 1), b = at(L, k), c = at(L, k + 1), f = loops[m][j];
  const LocalQuad q{a, b, c, f};
  if (sj(q) < min_sj) return false;
  const double r = 3 * ((lm.p[f] - lm.p[b]).norm() + (lm.p[c] - lm.p[b]).norm());
  if (!clear({{c, f}, {f, a}}, q, b, r)) return false;
  FrontLoop rb = rotated(l, k);  // [b, c, X..., f, Y..., a]
  if (m == l) {
    const Index jf = (j - k + static_cast<Index>(L.size())) % static_cast<Index>(L.size());
    const Index n = static_cast<Index>(rb.size());
    if (jf < 3 || jf > n - 3 || jf % 2 != 0) return false;  // parts [c..f] and [f..a] even, > 2
    FrontLoop one(rb.begin() + 1, rb.begin() + jf + 1), two(rb.begin() + jf, rb.end());
    if (!closable(one) || !closable(two)) return false;
    emit(q);
    replace_loop(l, {std::move(one), std::move(two)});
    return true;
  }
  emit(q);
  FrontLoop merged(rb.begin() + 1, rb.end());  // [c, X..., a]
  const FrontLoop rm = rotated(m, j);          // [f, W...]
  merged.insert(merged.end(), rm.begin(), rm.end());
  merged.push_back(f);
  const Index hi = std::max(l, m), lo = std::min(l, m);
  loops.erase(loops.begin() + hi);
  loops.erase(loops.begin() + lo);
  loops.push_back(std::move(merged));
  return true;
}

// Row end at b: the quad (a, b, c, P), P completing the parallelogram, or an existing front node
// near P (join). The front keeps its size.
bool Paver::row_end(Index l, Index k) {
  const FrontLoop& L = loops[l];
  const Index a = at(L, k - 1), b = at(L, k), c = at(L, k + 1);
  const double h = height(a, b, c), hs = target_size(b);
  // Between the parallelogram point and the point at the row height along the bisector.
  const double theta = front_angle(lm, a, b, c);
  const Vec3 bis = turned(lm, b, lm.p[c], 0.5 * theta);
  const Vec3 target = 0.5 * (lm.p[a] + lm.p[c] - lm.p[b]) +
                      0.5 * (lm.p[b] + 2 * h * std::max(0.5, std::cos(0.5 * theta)) * bis);
  // Tuck: where the front is crowded (the new edges would be short), the quad on the next or
  // previous node removes two front nodes instead.
  if (loops[l].size() > 6 && std::min((target - lm.p[a]).norm(), (target - lm.p[c]).norm()) < 0.6 * hs) {
    const double sn = sj({a, b, c, at(L, k + 2)}), sp = sj({at(L, k - 2), a, b, c});
    if (sn >= sp ? (close_ends(l, k) || close_ends(l, k - 1)) : (close_ends(l, k - 1) || close_ends(l, k)))
      return true;
  }
  const FrontHit hit = nearest(target, lm.n[b], {a, b, c}, opt.join_radius * h);
  // Joins within a loop only: across loops the shared node would pinch the merged front, so
  // loops merge by bridge() instead.
  if (hit.loop == l && join(l, k, hit.loop, hit.pos)) return true;
  const Index p = node(target, b);
  const LocalQuad q{a, b, c, p};
  const double r = 4 * h + (lm.p[p] - lm.p[b]).norm();
  const FrontHit close = nearest(lm.p[p], lm.n[b], {a, b, c}, 0.4 * h);
  if (close.loop != kNone || sj(q) < min_sj || !clear({{c, p}, {p, a}}, q, b, r)) {
    drop_node();
    return false;
  }
  emit(q);
  loops[l][((k % L.size()) + L.size()) % L.size()] = p;
  return true;
}

// Side, corner or reversal at b: a quad on the edge (b, c) with new nodes above b and c at the row
// height. Front +2. Above a corner or reversal the new edge is square to (b, c), so that b later
// gets the two or three more quads its angle calls for.
bool Paver::insert(Index l, Index k) {
  if (wedge(l, k)) return true;
  const FrontLoop& L = loops[l];
  const Index a = at(L, k - 1), b = at(L, k), c = at(L, k + 1), d = at(L, k + 2);
  const double tb = front_angle(lm, a, b, c), tc = front_angle(lm, b, c, d);
  const double h = height(a, b, c);
  const double ab = std::min(0.5 * tb, M_PI / 2), ac = std::min(0.5 * tc, M_PI / 2);
  const Vec3 xb = lm.p[b] + h / std::sin(ab) * turned(lm, b, lm.p[c], ab);
  const Vec3 xc = lm.p[c] + h / std::sin(ac) * turned(lm, c, lm.p[b], -ac);
  const std::vector<Index> skip{a, b, c, d};
  if (nearest(xb, lm.n[b], skip, 0.6 * h).loop != kNone ||
      nearest(xc, lm.n[c], skip, 0.6 * h).loop != kNone)
    return false;
  const Index nb = node(xb, b), nc = node(xc, c);
  const LocalQuad q{b, c, nc, nb};
  if (sj(q) < min_sj || !clear({{c, nc}, {nc, nb}, {nb, b}}, q, b, 5 * h)) {
    drop_node(); drop_node();
    return false;
  }
  emit(q);
  FrontLoop& W = loops[l];
  const Index kb = ((k % static_cast<Index>(W.size())) + static_cast<Index>(W.size())) %
                   static_cast<Index>(W.size());
  W.insert(W.begin() + kb + 1, {nb, nc});
  return true;
}

// Fronts that meet: the quad (b, c, x, y) on the front edge (b, c) and an opposite front edge
// (x, y) less than bridge_gap row heights away. Splits the loop (even parts) or merges two loops.
bool Paver::bridge(Index l, Index k) {
  const FrontLoop& L = loops[l];
  const Index n = static_cast<Index>(L.size());
  const Index a = at(L, k - 1), b = at(L, k), c = at(L, k + 1), d = at(L, k + 2);
  const double h = height(a, b, c), gap = opt.bridge_gap * h;
  double best = min_sj;
  Index bm = kNone, bj = kNone;
  // The opposite edges (x, y) with x near c, from the index in (loop, position) order: the order
  // of a scan of all loops, so the first best candidate is the same.
  thread_local std::vector<FrontEntry> near;
  index.query(lm, lm.p[c], gap, near);
  for (const FrontEntry& e : near) {
    const Index m = e.loop, j = e.pos;
    const Index nm = static_cast<Index>(loops[m].size());
    const Index x = loops[m][j], y = loops[m][(j + 1) % nm];
    bool bad = false;
    for (Index s : {a, b, c, d}) bad = bad || lm.same(x, s) || lm.same(y, s);
    if (bad || (lm.p[x] - lm.p[c]).norm() > gap || (lm.p[y] - lm.p[b]).norm() > gap) continue;
    if (m == l) {  // parts [c .. x] and [b, y .. a]: sizes jx and n - jx, even and > 2
      const Index jx = (j - k + n) % n;
      if (jx < 3 || n - jx < 4 || jx % 2 != 0) continue;
    }
    const LocalQuad q{b, c, x, y};
    const double s = sj(q);
    // The cheap tests first: closable() searches the quadrangulations of the parts, and calling
    // it for every candidate edge made paving crawl (profiled on the cone test face).
    if (s <= best) continue;
    if (m == l) {
      const Index jx = (j - k + n) % n;
      if (jx <= 10 || n - jx <= 10) {
        FrontLoop rb = rotated(l, k);
        FrontLoop one(rb.begin() + 1, rb.begin() + jx + 1), two{b};
        two.insert(two.end(), rb.begin() + jx + 1, rb.end());
        if (!closable(one) || !closable(two)) continue;
      }
    }
    if (clear({{c, x}, {y, b}}, q, b, 2 * gap + h)) {
      best = s; bm = m; bj = j;
    }
  }
  if (bm == kNone) return false;
  const Index x = loops[bm][bj];
  emit({b, c, x, loops[bm][(bj + 1) % loops[bm].size()]});
  FrontLoop rb = rotated(l, k);  // [b, c, X..., x, y, Y..., a]
  if (bm == l) {
    const Index jx = (bj - k + n) % n;
    FrontLoop one(rb.begin() + 1, rb.begin() + jx + 1);  // [c, X..., x]
    FrontLoop two{b};
    two.insert(two.end(), rb.begin() + jx + 1, rb.end());  // [b, y, Y..., a]
    replace_loop(l, {std::move(one), std::move(two)});
    return true;
  }
  const FrontLoop rm = rotated(bm, bj);  // [x, y, Y...]
  FrontLoop merged{b};
  merged.insert(merged.end(), rm.begin() + 1, rm.end());
  merged.push_back(x);
  merged.insert(merged.end(), rb.begin() + 1, rb.end());
  const Index hi = std::max(l, bm), lo = std::min(l, bm);
  loops.erase(loops.begin() + hi);
  loops.erase(loops.begin() + lo);
  loops.push_back(std::move(merged));
  return true;
}

}  // namespace geode::surface::pave_detail
