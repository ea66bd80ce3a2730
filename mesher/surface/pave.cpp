#include "mesher/surface/pave.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <tuple>

#include "mesher/surface/pave_front.h"

namespace geode::surface {
namespace {

constexpr double kDeg = M_PI / 180.0;

struct Paver {
  const CadQuery& cad;
  const SizeFn& size;
  const PaveOptions& opt;
  LocalMesh& lm;
  std::vector<FrontLoop> loops;

  Index at(const FrontLoop& L, Index k) const {
    const Index n = static_cast<Index>(L.size());
    return L[((k % n) + n) % n];
  }
  double angle(Index l, Index k) const {
    const FrontLoop& L = loops[l];
    return front_angle(lm, at(L, k - 1), at(L, k), at(L, k + 1));
  }
  double height(Index a, Index b, Index c) const {
    const double avg = 0.5 * ((lm.p[a] - lm.p[b]).norm() + (lm.p[c] - lm.p[b]).norm());
    if (!size) return avg;
    return opt.size_blend * size(lm.p[b]) + (1 - opt.size_blend) * avg;
  }
  double sj(const LocalQuad& q) const { return local_quad_sj(lm, q); }
  // A tentative node (projected onto the face); drop_node() removes the last one.
  Index node(const Vec3& x, Index from) { return add_free_node(cad, lm, x, lm.uv[from]); }
  void drop_node() {
    lm.p.pop_back(); lm.n.pop_back(); lm.uv.pop_back(); lm.global.pop_back();
  }
  void emit(const LocalQuad& q) { lm.quads.push_back(q); }
  // Loop l rotated so that position k comes first.
  FrontLoop rotated(Index l, Index k) const {
    const FrontLoop& L = loops[l];
    const Index n = static_cast<Index>(L.size());
    FrontLoop r(n);
    for (Index i = 0; i < n; ++i) r[i] = at(L, k + i);
    return r;
  }
  Index position(Index l, Index node_id) const {
    const FrontLoop& L = loops[l];
    for (Index i = 0; i < static_cast<Index>(L.size()); ++i) if (L[i] == node_id) return i;
    return kNone;
  }
  // Replaces loop l by the given loops (empty ones and 2-loops, which are folds, are dropped).
  void replace_loop(Index l, std::vector<FrontLoop> with) {
    loops.erase(loops.begin() + l);
    for (FrontLoop& w : with) if (w.size() > 2) loops.push_back(std::move(w));
  }

  bool close_small(Index l, double accept);
  bool fan(Index l);
  bool seam(Index l, Index k);
  bool close_ends(Index l, Index k);
  bool row_end(Index l, Index k);
  bool join(Index l, Index k, Index m, Index j);
  bool insert(Index l, Index k);
  bool bridge(Index l, Index k);
  bool try_node(Index l, Index k, double theta);
  bool step();
};

// ------------------------------------------------------------------------------------ closure

// Best split of a 6-loop into two quads: (r0..r3) and (r3, r4, r5, r0) for the 3 rotations.
double best_six(const Paver& P, const FrontLoop& r, std::array<LocalQuad, 2>& out) {
  double best = -std::numeric_limits<double>::infinity();
  for (int s = 0; s < 3; ++s) {
    const LocalQuad q1{r[s], r[s + 1], r[s + 2], r[s + 3]};
    const LocalQuad q2{r[s + 3], r[(s + 4) % 6], r[(s + 5) % 6], r[s]};
    const double m = std::min(P.sj(q1), P.sj(q2));
    if (m > best) { best = m; out = {q1, q2}; }
  }
  return best;
}

bool Paver::close_small(Index l, double accept) {
  const FrontLoop L = loops[l];
  const std::size_t n = L.size();
  if (n == 4) {
    emit({L[0], L[1], L[2], L[3]});
    replace_loop(l, {});
    return true;
  }
  if (n == 6) {
    std::array<LocalQuad, 2> q;
    if (best_six(*this, L, q) < accept) return false;
    emit(q[0]); emit(q[1]);
    replace_loop(l, {});
    return true;
  }
  if (n != 8) return false;
  // Centre template (2 parities) and the 4 + 6 splits (8 rotations).
  std::vector<LocalQuad> best_quads;
  double best = -std::numeric_limits<double>::infinity();
  Vec3 c = Vec3::Zero();
  for (Index i : L) c += lm.p[i];
  const Index centre = node(c / 8.0, L[0]);
  for (int s = 0; s < 2; ++s) {
    std::vector<LocalQuad> qs;
    double m = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 4; ++i) {
      qs.push_back({L[(2 * i + s) % 8], L[(2 * i + s + 1) % 8], L[(2 * i + s + 2) % 8], centre});
      m = std::min(m, sj(qs.back()));
    }
    if (m > best) { best = m; best_quads = qs; }
  }
  bool uses_centre = !best_quads.empty();
  for (int s = 0; s < 8; ++s) {
    const LocalQuad q1{L[s], L[(s + 1) % 8], L[(s + 2) % 8], L[(s + 3) % 8]};
    FrontLoop r{L[(s + 3) % 8], L[(s + 4) % 8], L[(s + 5) % 8], L[(s + 6) % 8], L[(s + 7) % 8], L[s]};
    std::array<LocalQuad, 2> q;
    const double m = std::min(sj(q1), best_six(*this, r, q));
    if (m > best) { best = m; best_quads = {q1, q[0], q[1]}; uses_centre = false; }
  }
  if (best < accept) { drop_node(); return false; }
  if (!uses_centre) drop_node();
  for (const LocalQuad& q : best_quads) emit(q);
  replace_loop(l, {});
  return true;
}

// Last resort for a loop no operation advances: a centre node and a fan of quads.
bool Paver::fan(Index l) {
  const FrontLoop L = loops[l];
  const Index n = static_cast<Index>(L.size());
  if (n % 2 != 0 || n < 4) return false;
  if (n <= 8 && close_small(l, -1.0)) return true;
  Vec3 c = Vec3::Zero();
  for (Index i : L) c += lm.p[i];
  const Index centre = node(c / n, L[0]);
  for (int s = 0; s < 2; ++s) {
    std::vector<LocalQuad> qs;
    double m = std::numeric_limits<double>::infinity();
    for (Index i = 0; i < n / 2; ++i) {
      qs.push_back({at(L, 2 * i + s), at(L, 2 * i + s + 1), at(L, 2 * i + s + 2), centre});
      m = std::min(m, sj(qs.back()));
    }
    if (m > 0) {
      for (const LocalQuad& q : qs) emit(q);
      replace_loop(l, {});
      return true;
    }
  }
  drop_node();
  return false;
}

// -------------------------------------------------------------------------------- operations

// Seam (Blacker and Stephenson 1991, section 3.3): a small angle at b closes by merging its
// neighbours a and c (the fixed one stays; two free ones meet half-way). Front -2, no quad.
bool Paver::seam(Index l, Index k) {
  const FrontLoop& L = loops[l];
  const Index a = at(L, k - 1), c = at(L, k + 1);
  if (lm.fixed(a) && lm.fixed(c)) return false;
  for (const LocalQuad& q : lm.quads) {  // a and c must not already share a quad
    if (q[0] == kNone) continue;
    const bool ha = std::find(q.begin(), q.end(), a) != q.end();
    const bool hc = std::find(q.begin(), q.end(), c) != q.end();
    if (ha && hc) return false;
  }
  const Index keep = lm.fixed(a) ? a : c, gone = keep == a ? c : a;
  const auto saved_quads = lm.quads;
  const Vec3 p0 = lm.p[keep], n0 = lm.n[keep];
  const auto uv0 = lm.uv[keep];
  if (!lm.fixed(keep)) place_node(cad, lm, keep, 0.5 * (lm.p[a] + lm.p[c]));
  double m = std::numeric_limits<double>::infinity();
  for (LocalQuad& q : lm.quads) {
    if (q[0] == kNone) continue;
    bool touched = false;
    for (Index& i : q) if (i == gone) { i = keep; touched = true; }
    if (touched || std::find(q.begin(), q.end(), keep) != q.end()) m = std::min(m, sj(q));
  }
  if (!(m > 0)) {
    lm.quads = saved_quads;
    lm.p[keep] = p0; lm.n[keep] = n0; lm.uv[keep] = uv0;
    return false;
  }
  FrontLoop r = rotated(l, k);  // [b, c, ..., a]
  r.pop_back();
  r.erase(r.begin());
  r[0] = keep;
  replace_loop(l, {std::move(r)});
  return true;
}

// Two adjacent row ends b and c: the quad (a, b, c, d) closes them. Front -2.
bool Paver::close_ends(Index l, Index k) {
  const FrontLoop& L = loops[l];
  if (L.size() <= 4) return false;
  const LocalQuad q{at(L, k - 1), at(L, k), at(L, k + 1), at(L, k + 2)};
  if (sj(q) < opt.min_new_sj) return false;
  const double r = 3 * (lm.p[q[3]] - lm.p[q[0]]).norm() + (lm.p[q[1]] - lm.p[q[0]]).norm();
  if (!front_clear(lm, loops, {{q[3], q[0]}}, q, q[1], r)) return false;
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
  if (sj(q) < opt.min_new_sj) return false;
  const double r = 3 * ((lm.p[f] - lm.p[b]).norm() + (lm.p[c] - lm.p[b]).norm());
  if (!front_clear(lm, loops, {{c, f}, {f, a}}, q, b, r)) return false;
  FrontLoop rb = rotated(l, k);  // [b, c, X..., f, Y..., a]
  if (m == l) {
    const Index jf = (j - k + static_cast<Index>(L.size())) % static_cast<Index>(L.size());
    const Index n = static_cast<Index>(rb.size());
    if (jf < 3 || jf > n - 3 || jf % 2 != 0) return false;  // parts [c..f] and [f..a] even, > 2
    emit(q);
    FrontLoop one(rb.begin() + 1, rb.begin() + jf + 1), two(rb.begin() + jf, rb.end());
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
  const double h = height(a, b, c);
  const Vec3 target = lm.p[a] + lm.p[c] - lm.p[b];
  const FrontHit hit = nearest_front_node(lm, loops, target, lm.n[b], {a, b, c}, opt.join_radius * h);
  if (hit.loop != kNone && join(l, k, hit.loop, hit.pos)) return true;
  const Index p = node(target, b);
  const LocalQuad q{a, b, c, p};
  const double r = 4 * h + (lm.p[p] - lm.p[b]).norm();
  const FrontHit close = nearest_front_node(lm, loops, lm.p[p], lm.n[b], {a, b, c}, 0.4 * h);
  if (close.loop != kNone || sj(q) < opt.min_new_sj ||
      !front_clear(lm, loops, {{c, p}, {p, a}}, q, b, r)) {
    drop_node();
    return false;
  }
  emit(q);
  loops[l][((k % L.size()) + L.size()) % L.size()] = p;
  return true;
}

// A direction in the tangent plane at node i: the unit vector toward x rotated by `turn` radians
// about the normal (counter-clockwise seen from outside).
Vec3 turned(const LocalMesh& lm, Index i, const Vec3& x, double turn) {
  const Vec3& n = lm.n[i];
  Vec3 e = x - lm.p[i];
  e -= e.dot(n) * n;
  e.normalize();
  return std::cos(turn) * e + std::sin(turn) * n.cross(e);
}

// Side, corner or reversal at b: a quad on the edge (b, c) with new nodes above b and c at the row
// height. Front +2. Above a corner or reversal the new edge is square to (b, c), so that b later
// gets the two or three more quads its angle calls for.
bool Paver::insert(Index l, Index k) {
  const FrontLoop& L = loops[l];
  const Index a = at(L, k - 1), b = at(L, k), c = at(L, k + 1), d = at(L, k + 2);
  const double tb = front_angle(lm, a, b, c), tc = front_angle(lm, b, c, d);
  const double h = height(a, b, c);
  const double ab = std::min(0.5 * tb, M_PI / 2), ac = std::min(0.5 * tc, M_PI / 2);
  const Vec3 xb = lm.p[b] + h / std::sin(ab) * turned(lm, b, lm.p[c], ab);
  const Vec3 xc = lm.p[c] + h / std::sin(ac) * turned(lm, c, lm.p[b], -ac);
  const std::vector<Index> skip{a, b, c, d};
  if (nearest_front_node(lm, loops, xb, lm.n[b], skip, 0.6 * h).loop != kNone ||
      nearest_front_node(lm, loops, xc, lm.n[c], skip, 0.6 * h).loop != kNone)
    return false;
  const Index nb = node(xb, b), nc = node(xc, c);
  const LocalQuad q{b, c, nc, nb};
  if (sj(q) < opt.min_new_sj ||
      !front_clear(lm, loops, {{c, nc}, {nc, nb}, {nb, b}}, q, b, 5 * h)) {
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
  double best = opt.min_new_sj;
  Index bm = kNone, bj = kNone;
  for (Index m = 0; m < static_cast<Index>(loops.size()); ++m) {
    const Index nm = static_cast<Index>(loops[m].size());
    for (Index j = 0; j < nm; ++j) {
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
      if (s > best && front_clear(lm, loops, {{c, x}, {y, b}}, q, b, 2 * gap + h)) {
        best = s; bm = m; bj = j;
      }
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

bool Paver::try_node(Index l, Index k, double theta) {
  const Index n = static_cast<Index>(loops[l].size());
  if (theta < opt.seam_angle * kDeg && n > 6 && seam(l, k)) return true;
  if (theta < opt.end_angle * kDeg) {
    // Prefer closing two adjacent row ends; take the better of the two neighbours.
    const bool next_end = angle(l, k + 1) < opt.end_angle * kDeg;
    const bool prev_end = angle(l, k - 1) < opt.end_angle * kDeg;
    const FrontLoop& L = loops[l];
    const double sn = next_end ? sj({at(L, k - 1), at(L, k), at(L, k + 1), at(L, k + 2)}) : -2;
    const double sp = prev_end ? sj({at(L, k - 2), at(L, k - 1), at(L, k), at(L, k + 1)}) : -2;
    if (sn >= sp && next_end && close_ends(l, k)) return true;
    if (prev_end && close_ends(l, k - 1)) return true;
    if (next_end && close_ends(l, k)) return true;
    return row_end(l, k);
  }
  if (bridge(l, k)) return true;
  return insert(l, k) || bridge(l, k - 1);
}

bool Paver::step() {
  for (Index l = 0; l < static_cast<Index>(loops.size()); ++l) {
    if (loops[l].size() <= 2) { replace_loop(l, {}); return true; }
    if (loops[l].size() <= 8 && close_small(l, loops[l].size() == 8 ? 0.3 : 0.0)) return true;
  }
  std::vector<std::tuple<double, Index, Index>> cand;
  for (Index l = 0; l < static_cast<Index>(loops.size()); ++l)
    for (Index k = 0; k < static_cast<Index>(loops[l].size()); ++k) cand.emplace_back(angle(l, k), l, k);
  std::sort(cand.begin(), cand.end());
  const std::size_t tries = std::min<std::size_t>(cand.size(), 64);
  for (std::size_t i = 0; i < tries; ++i)
    if (try_node(std::get<1>(cand[i]), std::get<2>(cand[i]), std::get<0>(cand[i]))) return true;
  for (Index l = 0; l < static_cast<Index>(loops.size()); ++l)
    if (fan(l)) return true;
  return false;
}

}  // namespace

Status pave_face(const CadQuery& cad, const FaceBoundary& b, const Mesh& mesh, const SizeFn& size,
                 const PaveOptions& opt, LocalMesh& lm, const Context& ctx) {
  Paver P{cad, size, opt, lm, add_boundary_loops(cad, b, mesh, true, lm)};
  Index total = 0;
  for (const FrontLoop& L : P.loops) total += static_cast<Index>(L.size());
  if (total % 2 != 0)
    return Status::Failed("pave: face " + std::to_string(b.face) + " has an odd boundary (" +
                          std::to_string(total) + " intervals)");
  while (!P.loops.empty()) {
    if (ctx.stop()) return Status::Failed("pave: cancelled");
    if (static_cast<Index>(lm.quads.size()) > opt.max_quads)
      return Status::Failed("pave: face " + std::to_string(b.face) + " exceeded max_quads");
    if (!P.step())
      return Status::Failed("pave: face " + std::to_string(b.face) + ": no operation advances a " +
                            std::to_string(P.loops.front().size()) + "-node front");
  }
  return Status::Ok();
}

}  // namespace geode::surface
