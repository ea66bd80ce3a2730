// Whole-row generation and wedges (pave_paver.h; Blacker and Stephenson 1991, sections 3.2 and
// 3.4).
#include <algorithm>

#include "mesher/surface/pave_paver.h"

namespace geode::surface::pave_detail {

// Wedge (Blacker and Stephenson 1991, section 3.4) on a front edge (b, c) longer than wedge_ratio
// target sizes at its midpoint: nb, nc at the row height above b and c as in insert(), m at the
// middle of (nb, nc), and w raised between nb and m (halfway from the midpoint of (nb, m) to the
// parallelogram point on b), giving the quads (b, c, nc, m) and (b, m, w, nb), or the same
// mirrored with the wedge at c; the better of the two that is valid and clear. Front +4: the row
// over (b, c) has three edges, so the front refines toward a smaller target size.
bool Paver::wedge(Index l, Index k) {
  const FrontLoop& L = loops[l];
  const Index a = at(L, k - 1), b = at(L, k), c = at(L, k + 1), d = at(L, k + 2);
  const double len = (lm.p[c] - lm.p[b]).norm();
  const double s_mid = size_at(0.5 * (lm.p[b] + lm.p[c]));
  if (opt.wedge_ratio <= 0 || len <= opt.wedge_ratio * s_mid) return false;
  const double tb = front_angle(lm, a, b, c), tc = front_angle(lm, b, c, d);
  const double h = std::min(height(a, b, c), s_mid);
  const double ab = std::min(0.5 * tb, M_PI / 2), ac = std::min(0.5 * tc, M_PI / 2);
  const Vec3 xb = lm.p[b] + h / std::sin(ab) * turned(lm, b, lm.p[c], ab);
  const Vec3 xc = lm.p[c] + h / std::sin(ac) * turned(lm, c, lm.p[b], -ac);
  const Vec3 xm = 0.5 * (xb + xc);
  const std::vector<Index> skip{a, b, c, d};
  for (const Vec3& x : {xb, xc, xm})
    if (nearest(x, lm.n[b], skip, 0.6 * h).loop != kNone) return false;
  // Side 0: wedge at b; side 1: at c. Returns the worse quad's scaled Jacobian (-2 if not clear)
  // and leaves the nodes nb, nc, m, w in place.
  std::array<LocalQuad, 2> q;
  FrontLoop ins;
  const auto lay = [&](int side) {
    const Index nb = node(xb, b), nc = node(xc, c), m = node(xm, side == 0 ? b : c);
    const Index at_w = side == 0 ? b : c, top = side == 0 ? nb : nc;
    const Index w = node(wedge_point(at_w, top, m), at_w);
    if (side == 0) {
      q = {LocalQuad{b, c, nc, m}, LocalQuad{b, m, w, nb}};
      ins = {nb, w, m, nc};
    } else {
      q = {LocalQuad{b, c, m, nb}, LocalQuad{c, nc, w, m}};
      ins = {nb, m, w, nc};
    }
    const double s = std::min(sj(q[0]), sj(q[1]));
    if (s < min_sj) return -2.0;
    for (const LocalQuad& qq : q) {
      std::vector<std::pair<Index, Index>> edges;
      for (int e = 0; e < 4; ++e)
        if (!(qq[e] == b && qq[(e + 1) % 4] == c)) edges.push_back({qq[e], qq[(e + 1) % 4]});
      if (!clear(edges, qq, qq[0], 5 * h + len)) return -2.0;
    }
    return s;
  };
  const auto drop4 = [&] { for (int i = 0; i < 4; ++i) drop_node(); };
  const double s0 = lay(0);
  drop4();
  const double s1 = lay(1);
  if (std::max(s0, s1) < min_sj) { drop4(); return false; }
  if (s0 >= s1) { drop4(); lay(0); }
  emit(q[0]);
  emit(q[1]);
  FrontLoop& W = loops[l];
  const Index kb = ((k % static_cast<Index>(W.size())) + static_cast<Index>(W.size())) %
                   static_cast<Index>(W.size());
  W.insert(W.begin() + kb + 1, ins.begin(), ins.end());
  return true;
}

// Row generation (Blacker and Stephenson 1991, section 3.2) for a whole loop without row ends or
// reversals: one new node above each side node, three above each corner (two square to the
// edges, one on the bisector), a quad on every front edge and one more at each corner. Kept only
// when every quad is valid and clear of all fronts (the new row included) and the new row's edges
// stay between 0.8 and 1.3 target sizes (a shrinking or growing loop then continues one quad at a
// time, where tucks and wedges adjust its node count).
bool Paver::row(Index l) {
  const FrontLoop L = loops[l];
  const Index n = static_cast<Index>(L.size());
  if (n <= 12) return false;
  reindex();
  std::vector<double> th(n);
  for (Index k = 0; k < n; ++k) {
    th[k] = angle(l, k);
    if (th[k] < opt.end_angle * kDeg || th[k] >= 315 * kDeg) return false;
  }
  const Index first_new = lm.size();
  const auto undo = [&] { while (lm.size() > first_new) drop_node(); return false; };
  std::vector<std::vector<Index>> nw(n);
  for (Index k = 0; k < n; ++k) {
    const Index a = at(L, k - 1), b = L[k], c = at(L, k + 1);
    const double h = height(a, b, c);
    const auto put = [&](double turn, double dist) {
      return node(lm.p[b] + dist * turned(lm, b, lm.p[c], turn), b);
    };
    if (th[k] < 225 * kDeg) {
      nw[k] = {put(0.5 * th[k], h / std::sin(0.5 * th[k]))};
    } else {
      const Index n1 = put(th[k] - M_PI / 2, h), d = put(0.5 * th[k], h * std::sqrt(2.0));
      nw[k] = {n1, d, put(M_PI / 2, h)};
    }
  }
  // Wedges (as in wedge()) over the front edges longer than wedge_ratio sizes at their middle:
  // the row gets two more nodes over edge k, m midway between its ends and w raised before it.
  std::vector<std::array<Index, 2>> wg(n, {kNone, kNone});
  for (Index k = 0; k < n && opt.wedge_ratio > 0; ++k) {
    const Index b = L[k], c = at(L, k + 1);
    if ((lm.p[c] - lm.p[b]).norm() <= opt.wedge_ratio * size_at(0.5 * (lm.p[b] + lm.p[c])))
      continue;
    const Index top = nw[k].back(), m = node(0.5 * (lm.p[top] + lm.p[nw[(k + 1) % n].front()]), b);
    wg[k] = {node(wedge_point(b, top, m), b), m};
  }
  // A new node must not come near another front (fronts that meet are bridged, not overrun).
  for (Index k = 0; k < n; ++k)
    for (Index i : nw[k]) {
      const double h = height(at(L, k - 1), L[k], at(L, k + 1));
      if (nearest(lm.p[i], lm.n[L[k]], {at(L, k - 1), L[k], at(L, k + 1)}, 0.6 * h).loop != kNone)
        return undo();
    }
  for (Index k = 0; k < n; ++k)
    for (Index i : wg[k])
      if (i != kNone && nearest(lm.p[i], lm.n[L[k]], {L[k], at(L, k + 1)},
                                0.6 * height(at(L, k - 1), L[k], at(L, k + 1))).loop != kNone)
        return undo();
  FrontLoop next;
  double len = 0, target = 0;
  for (Index k = 0; k < n; ++k) {
    for (Index i : nw[k]) next.push_back(i);
    if (wg[k][0] != kNone) next.insert(next.end(), wg[k].begin(), wg[k].end());
  }
  for (std::size_t k = 0; k < next.size(); ++k) {
    len += (lm.p[next[(k + 1) % next.size()]] - lm.p[next[k]]).norm();
    target += target_size(next[k]);
  }
  if (len < 0.6 * target || len > 1.3 * target) return undo();
  std::vector<LocalQuad> quads;
  for (Index k = 0; k < n; ++k) {
    const Index b = L[k], c = at(L, k + 1);
    const Index kn = (k + 1) % n;
    if (wg[k][0] == kNone) {
      quads.push_back({b, c, nw[kn].front(), nw[k].back()});
    } else {
      quads.push_back({b, c, nw[kn].front(), wg[k][1]});
      quads.push_back({b, wg[k][1], wg[k][0], nw[k].back()});
    }
    if (nw[k].size() == 3) quads.push_back({b, nw[k][2], nw[k][1], nw[k][0]});
  }
  for (const LocalQuad& q : quads) {
    if (sj(q) < min_sj) return undo();
    std::vector<std::pair<Index, Index>> edges;
    for (int e = 0; e < 4; ++e)
      if (!lm.fixed(q[e]) || !lm.fixed(q[(e + 1) % 4])) edges.push_back({q[e], q[(e + 1) % 4]});
    const double r = 3 * (lm.p[q[2]] - lm.p[q[0]]).norm();
    if (!clear(edges, q, q[0], r, &next)) return undo();
  }
  for (const LocalQuad& q : quads) emit(q);
  loops[l] = std::move(next);
  return true;
}

}  // namespace geode::surface::pave_detail
