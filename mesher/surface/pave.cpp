#include "mesher/surface/pave.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <tuple>
#include <unordered_map>

#include "mesher/surface/front_index.h"
#include "mesher/surface/pave_front.h"
#include "mesher/surface/pave_split.h"

namespace geode::surface {
namespace {

constexpr double kDeg = M_PI / 180.0;

constexpr Index kCentre = -2;  // placeholder for a closure's centre node

// The best closure found for a small loop: its quads (kCentre for the centre node) and the
// minimum scaled Jacobian over them.
struct Closure {
  double score = -std::numeric_limits<double>::infinity();
  std::vector<LocalQuad> quads;
  bool centre = false;
  Vec3 p, n;
  std::array<double, 2> uv{};
};

double quad_area(const LocalMesh& lm, const LocalQuad& q);

// A small loop's exact state (best_closure): per node its id and the bits of its point, normal
// and (u, v).
using ClosureKey = std::vector<std::uint64_t>;
struct ClosureKeyHash {
  std::size_t operator()(const ClosureKey& k) const {
    std::uint64_t h = 1469598103934665603ULL;  // FNV-1a over the words
    for (std::uint64_t w : k) h = (h ^ w) * 1099511628211ULL;
    return static_cast<std::size_t>(h);
  }
};

struct Paver {
  const CadQuery& cad;
  const SizeFn& size;
  const PaveOptions& opt;
  LocalMesh& lm;
  std::vector<FrontLoop> loops;
  // The fronts' spatial index (front_index.h), rebuilt by reindex() at the start of every step
  // and row: an operation changes the fronts only when it succeeds, and then returns at once, so
  // every query of a step sees the fronts the index was built on.
  FrontIndex index{};
  void reindex() {
    double len = 0;
    Index n = 0;
    for (const FrontLoop& L : loops)
      for (std::size_t k = 0; k < L.size(); ++k, ++n)
        len += (lm.p[L[(k + 1) % L.size()]] - lm.p[L[k]]).norm();
    index.build(lm, loops, n > 0 ? 6 * len / n : mean_edge);  // 6 mean front edges
  }
  bool clear(const std::vector<std::pair<Index, Index>>& new_edges, const LocalQuad& q,
             Index centre, double radius, const FrontLoop* extra = nullptr) const {
    return quad_in_wedges(lm, loops, index, q) && front_clear(lm, loops, index, new_edges, q, centre, radius, extra);
  }
  FrontHit nearest(const Vec3& x, const Vec3& normal, const std::vector<Index>& skip,
                   double radius) const {
    return nearest_front_node(lm, index, x, normal, skip, radius);
  }

  Index at(const FrontLoop& L, Index k) const {
    const Index n = static_cast<Index>(L.size());
    return L[((k % n) + n) % n];
  }
  mutable FrontAngleMemo angle_memo{};
  double angle(Index l, Index k) const {
    const FrontLoop& L = loops[l];
    return angle_memo(lm, at(L, k - 1), at(L, k), at(L, k + 1));
  }
  double height(Index a, Index b, Index c) const {
    const double avg = 0.5 * ((lm.p[a] - lm.p[b]).norm() + (lm.p[c] - lm.p[b]).norm());
    return opt.size_blend * target_size(b) + (1 - opt.size_blend) * avg;
  }
  double sj(const LocalQuad& q) const { return local_quad_sj(lm, q); }
  double mean_edge = 1.0;  // mean boundary edge length: the size when no SizeFn is given
  // size(p) remembered per node with the point it was taken at (size fields are pure functions
  // of the point; nodes move and ids are reused, so the point is the key).
  mutable std::vector<std::pair<Vec3, double>> size_memo{};
  double target_size(Index b) const {
    if (!size) return mean_edge;
    if (b >= static_cast<Index>(size_memo.size()))
      size_memo.resize(b + 1, {Vec3::Constant(std::numeric_limits<double>::quiet_NaN()), 0.0});
    auto& [at_p, s] = size_memo[b];
    if (at_p != lm.p[b]) { at_p = lm.p[b]; s = size(at_p); }
    return s;
  }
  double size_at(const Vec3& x) const { return size ? size(x) : mean_edge; }
  // The wedge's raised node w (wedge()): halfway from the midpoint of (top, m) to the
  // parallelogram point on the front node `base`.
  Vec3 wedge_point(Index base, Index top, Index m) const {
    return 0.75 * (lm.p[top] + lm.p[m]) - 0.5 * lm.p[base];
  }
  // A tentative node (projected onto the face); drop_node() removes the last one.
  Index node(const Vec3& x, Index from) { return add_free_node(cad, lm, x, lm.uv[from]); }
  void drop_node() {
    lm.p.pop_back(); lm.n.pop_back(); lm.uv.pop_back(); lm.global.pop_back();
  }
  double min_sj = opt.min_new_sj;  // lowered when the front is stuck
  double paved_area = 0.0;  // sum of the emitted quads' areas (pave_face's overrun guard)
  // Local node -> ids of the emitted quads that use it (kept by emit() and seam()).
  std::vector<std::vector<Index>> node_quads;
  const std::vector<Index>& quads_at(Index i) const {
    static const std::vector<Index> none;
    return i < static_cast<Index>(node_quads.size()) ? node_quads[i] : none;
  }
  void emit(const LocalQuad& q) {
    const Index id = static_cast<Index>(lm.quads.size());
    lm.quads.push_back(q);
    paved_area += quad_area(lm, q);
    for (Index i : q) {
      if (i >= static_cast<Index>(node_quads.size())) node_quads.resize(i + 1);
      if (node_quads[i].empty() || node_quads[i].back() != id) node_quads[i].push_back(id);
    }
  }
  // Sum of the interior angles at node v of the live quads `ids` that use v (front_angle() of
  // each quad corner, in the tangent plane of v).
  double corner_angles(const std::vector<Index>& ids, Index v) const {
    double sum = 0;
    for (Index qi : ids) {
      const LocalQuad& q = lm.quads[qi];
      if (q[0] == kNone) continue;
      for (int i = 0; i < 4; ++i)
        if (q[i] == v) sum += front_angle(lm, q[(i + 3) % 4], v, q[(i + 1) % 4]);
    }
    return sum;
  }
  // Sum of the front's interior angles at the entries of W that are v, each entry i read as
  // map(i) = (i == from ? to : i).
  double wedge_angles(const FrontLoop& W, Index v, Index from, Index to) const {
    double sum = 0;
    const Index n = static_cast<Index>(W.size());
    const auto map = [&](Index i) { return i == from ? to : i; };
    for (Index j = 0; j < n; ++j)
      if (map(W[j]) == v) sum += front_angle(lm, map(at(W, j - 1)), v, map(at(W, j + 1)));
    return sum;
  }
  // The angles around node v of its quads `ids` and of its front wedges (loop `l` taken as `Wl`
  // when l != kNone, the other loops read with from -> to). Where neither overlaps, the quads and
  // wedges tile v's neighbourhood: 2 pi at a free node, the face's angle at a boundary node.
  double angle_sum(Index v, const std::vector<Index>& ids, Index l, const FrontLoop& Wl, Index from,
                   Index to) const {
    double sum = corner_angles(ids, v);
    for (Index o = 0; o < static_cast<Index>(loops.size()); ++o)
      sum += o == l ? wedge_angles(Wl, v, kNone, kNone) : wedge_angles(loops[o], v, from, to);
    return sum;
  }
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

  Closure split_closure(const FrontLoop& r) const;
  Closure compute_closure(const FrontLoop& L);
  Closure best_closure(const FrontLoop& L);
  std::unordered_map<ClosureKey, Closure, ClosureKeyHash> closure_memo{};
  void emit_closure(Index l, const Closure& c);
  bool closable(const FrontLoop& part);
  bool fan(Index l);
  bool seam(Index l, Index k);
  bool close_ends(Index l, Index k);
  bool row_end(Index l, Index k);
  bool join(Index l, Index k, Index m, Index j);
  bool insert(Index l, Index k);
  bool wedge(Index l, Index k);
  bool bridge(Index l, Index k);
  bool try_node(Index l, Index k, double theta);
  bool row(Index l);
  bool split_loop(Index l);
  bool step();
};

// ------------------------------------------------------------------------------------ closure

// Quadrangulations of an even loop by splitting off one quad (r[i] .. r[i+3]) at a time, for
// loops of up to 10 nodes (a 6-loop thereby gets its three two-quad splits).
Closure Paver::split_closure(const FrontLoop& r) const {
  Closure best;
  const Index n = static_cast<Index>(r.size());
  if (n == 4) {
    best.quads = {{r[0], r[1], r[2], r[3]}};
    best.score = sj(best.quads[0]);
    return best;
  }
  if (n > 10 || n % 2 != 0) return best;
  for (Index i = 0; i < (n == 6 ? 3 : n); ++i) {
    const LocalQuad q{at(r, i), at(r, i + 1), at(r, i + 2), at(r, i + 3)};
    const double s = sj(q);
    if (s <= best.score) continue;
    FrontLoop rest;
    for (Index k = 3; k <= n; ++k) rest.push_back(at(r, i + k));  // r[i+3] .. r[i+n]
    Closure c = split_closure(rest);
    const double m = std::min(s, c.score);
    if (m > best.score) {
      best.score = m;
      best.quads = std::move(c.quads);
      best.quads.push_back(q);
    }
  }
  return best;
}

// Split closures, and the centre fan (n/2 quads around one new node, both parities) for loops of
// 6 to 12 nodes.
Closure Paver::compute_closure(const FrontLoop& L) {
  const Index n = static_cast<Index>(L.size());
  Closure best = split_closure(L);
  if (n < 6 || n > 12) return best;
  Vec3 c = Vec3::Zero();
  for (Index i : L) c += lm.p[i];
  const Index centre = node(c / double(n), L[0]);
  for (int s = 0; s < 2; ++s) {
    Closure f;
    f.score = std::numeric_limits<double>::infinity();
    for (Index i = 0; i < n / 2; ++i) {
      const LocalQuad q{at(L, 2 * i + s), at(L, 2 * i + s + 1), at(L, 2 * i + s + 2), centre};
      f.score = std::min(f.score, sj(q));
      f.quads.push_back({q[0], q[1], q[2], kCentre});
    }
    if (f.score > best.score) {
      best = std::move(f);
      best.centre = true;
      best.p = lm.p[centre]; best.n = lm.n[centre]; best.uv = lm.uv[centre];
    }
  }
  drop_node();
  return best;
}

// compute_closure() remembered by the loop's exact state: its node ids and their points, normals
// and (u, v), which are all the closure depends on. step() asks for the closure of every small
// loop at every step, join() and bridge() for the parts they would leave; most did not change
// (a quarter of paving's time went to recomputing them, pump_housing.stp face 2, perf).
Closure Paver::best_closure(const FrontLoop& L) {
  if (L.size() > 12) return compute_closure(L);
  ClosureKey key;
  key.reserve(L.size() * 9);
  for (Index i : L) {
    key.push_back(static_cast<std::uint64_t>(i));
    const double g[8] = {lm.p[i].x(), lm.p[i].y(), lm.p[i].z(), lm.n[i].x(),
                         lm.n[i].y(), lm.n[i].z(), lm.uv[i][0], lm.uv[i][1]};
    for (double d : g) {
      std::uint64_t bits;
      std::memcpy(&bits, &d, sizeof bits);
      key.push_back(bits);
    }
  }
  if (auto it = closure_memo.find(key); it != closure_memo.end()) return it->second;
  if (closure_memo.size() > 100000) closure_memo.clear();  // a bound on memory only
  Closure c = compute_closure(L);
  closure_memo.emplace(std::move(key), c);
  return c;
}

void Paver::emit_closure(Index l, const Closure& c) {
  const Index centre = c.centre ? lm.add(c.p, c.n, c.uv[0], c.uv[1], kNone) : kNone;
  for (LocalQuad q : c.quads) {
    for (Index& i : q) if (i == kCentre) i = centre;
    emit(q);
  }
  replace_loop(l, {});
}

// Closure quality a loop split may leave behind: parts of more than 10 nodes are left to paving.
bool Paver::closable(const FrontLoop& part) {
  return part.size() > 10 ||
         best_closure(part).score >= std::min(opt.min_closure_sj, min_sj + opt.min_closure_sj - opt.min_new_sj);
}

// Last resort for a loop no operation advances: its best small-loop closure, else a centre node
// and a fan of quads when that is valid.
bool Paver::fan(Index l) {
  const FrontLoop L = loops[l];
  const Index n = static_cast<Index>(L.size());
  if (n % 2 != 0 || n < 4) return false;
  if (n <= 12) {
    const Closure c = best_closure(L);
    if (c.score > 0 || n == 4) { emit_closure(l, c); return true; }
  }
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

// A stuck loop is cut in two by a chord (pave_split.h).
bool Paver::split_loop(Index l) {
  auto parts = split_loop_by_chord(cad, lm, loops, l, [this](Index i) { return target_size(i); });
  if (!parts) return false;
  replace_loop(l, {std::move((*parts)[0]), std::move((*parts)[1])});
  return true;
}

bool Paver::step() {
  reindex();
  for (Index l = 0; l < static_cast<Index>(loops.size()); ++l) {
    const std::size_t n = loops[l].size();
    if (n <= 2) { replace_loop(l, {}); return true; }
    if (n > 12) continue;
    const Closure c = best_closure(loops[l]);
    const double need = n == 4 ? -2.0 : n == 6 ? 0.2 : n == 8 ? 0.3 : 0.45;
    if (c.score >= need) { emit_closure(l, c); return true; }
  }
  std::vector<std::tuple<double, Index, Index>> cand;
  for (Index l = 0; l < static_cast<Index>(loops.size()); ++l)
    for (Index k = 0; k < static_cast<Index>(loops[l].size()); ++k)
      cand.emplace_back(angle(l, k), l, k);
  // The first bar tries the 64 smallest angles only: those are sorted first, the rest when a lower
  // bar needs them (the keys are distinct, so the order is that of a full sort).
  const std::size_t head = std::min<std::size_t>(cand.size(), 64);
  std::partial_sort(cand.begin(), cand.begin() + head, cand.end());
  bool sorted = head == cand.size();
  // Stuck: all candidates, then small loops closed less well, then a lower bar for new quads, then
  // closures and fans.
  for (const double bar : {opt.min_new_sj, 0.5 * opt.min_new_sj, 0.02}) {
    if (bar < opt.min_new_sj)
      for (Index l = 0; l < static_cast<Index>(loops.size()); ++l) {
        if (loops[l].size() > 12) continue;
        const Closure c = best_closure(loops[l]);
        if (c.score >= bar) { emit_closure(l, c); return true; }
      }
    min_sj = bar;
    const std::size_t tries = bar == opt.min_new_sj ? head : cand.size();
    if (tries > head && !sorted) { std::sort(cand.begin() + head, cand.end()); sorted = true; }
    for (std::size_t i = 0; i < tries; ++i)
      if (try_node(std::get<1>(cand[i]), std::get<2>(cand[i]), std::get<0>(cand[i]))) {
        min_sj = opt.min_new_sj;
        return true;
      }
  }
  min_sj = opt.min_new_sj;
  for (Index l = 0; l < static_cast<Index>(loops.size()); ++l)
    if (fan(l)) return true;
  for (Index l = 0; l < static_cast<Index>(loops.size()); ++l)
    if (split_loop(l)) return true;
  // Last resort: the best closure of a small loop even if a quad is inverted; the untangling in
  // smooth.h then gets its chance, and mesh_face() warns if it fails.
  for (Index l = 0; l < static_cast<Index>(loops.size()); ++l) {
    if (loops[l].size() > 12 || loops[l].size() % 2 != 0) continue;
    const Closure c = best_closure(loops[l]);
    if (!c.quads.empty()) { emit_closure(l, c); return true; }
  }
  return false;
}

// Area of the face over the (u, v) box of its boundary (an upper bound of the trimmed face's
// area, for the runaway guard), by the midpoint rule on 24 x 24 cells.
double box_area(const CadQuery& cad, const FaceBoundary& b) {
  if (b.u.empty()) return 0.0;
  const auto [ulo, uhi] = std::minmax_element(b.u.begin(), b.u.end());
  const auto [vlo, vhi] = std::minmax_element(b.v.begin(), b.v.end());
  const int n = 24;
  const double du = (*uhi - *ulo) / n, dv = (*vhi - *vlo) / n;
  double area = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const FaceEval e = cad.eval_face(b.face, *ulo + (i + 0.5) * du, *vlo + (j + 0.5) * dv);
      area += e.du.cross(e.dv).norm() * du * dv;
    }
  return area;
}

// Area of the trimmed face: the (u, v) area inside the boundary loops (shoelace over all loops,
// exact for the polygon; holes run the other way round) times the mean area element |Su x Sv| at
// the centres of the 24 x 24 cells of the boundary's (u, v) box that lie inside the loops (even-odd
// rule), or at the boundary nodes when no centre does (a thin face).
double face_area(const CadQuery& cad, const FaceBoundary& b) {
  if (b.u.empty()) return 0.0;
  double uv_area = 0;
  const auto segments = [&](auto&& f) {
    for (Index l = 0; l < b.num_loops(); ++l)
      for (Index i = b.loop_offsets[l]; i < b.loop_offsets[l + 1]; ++i) {
        const Index j = i + 1 < b.loop_offsets[l + 1] ? i + 1 : b.loop_offsets[l];
        f(b.u[i], b.v[i], b.u[j], b.v[j]);
      }
  };
  segments([&](double u0, double v0, double u1, double v1) { uv_area += 0.5 * (u0 * v1 - u1 * v0); });
  const auto [ulo, uhi] = std::minmax_element(b.u.begin(), b.u.end());
  const auto [vlo, vhi] = std::minmax_element(b.v.begin(), b.v.end());
  const int n = 24;
  const double du = (*uhi - *ulo) / n, dv = (*vhi - *vlo) / n;
  double jac = 0;
  Index samples = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double u = *ulo + (i + 0.5) * du, v = *vlo + (j + 0.5) * dv;
      bool inside = false;
      segments([&](double u0, double v0, double u1, double v1) {
        if ((v0 > v) != (v1 > v) && u < u0 + (v - v0) / (v1 - v0) * (u1 - u0)) inside = !inside;
      });
      if (!inside) continue;
      const FaceEval e = cad.eval_face(b.face, u, v);
      jac += e.du.cross(e.dv).norm();
      ++samples;
    }
  if (samples == 0)
    for (std::size_t i = 0; i < b.u.size(); ++i, ++samples) {
      const FaceEval e = cad.eval_face(b.face, b.u[i], b.v[i]);
      jac += e.du.cross(e.dv).norm();
    }
  return std::abs(uv_area) * jac / static_cast<double>(std::max<Index>(samples, 1));
}

// Area of a quad: its two triangles on the diagonal (0, 2), unsigned.
double quad_area(const LocalMesh& lm, const LocalQuad& q) {
  const Vec3 d = lm.p[q[2]] - lm.p[q[0]];
  return 0.5 * (d.cross(lm.p[q[1]] - lm.p[q[0]]).norm() + d.cross(lm.p[q[3]] - lm.p[q[0]]).norm());
}

}  // namespace

Status pave_face(const CadQuery& cad, const FaceBoundary& b, const Mesh& mesh, const SizeFn& size,
                 const PaveOptions& opt, LocalMesh& lm, const Context& ctx) {
  Paver P{cad, size, opt, lm, add_boundary_loops(cad, b, mesh, true, lm)};
  Index total = 0;
  double length = 0;
  for (const FrontLoop& L : P.loops) {
    total += static_cast<Index>(L.size());
    for (std::size_t k = 0; k < L.size(); ++k) length += (lm.p[L[(k + 1) % L.size()]] - lm.p[L[k]]).norm();
  }
  P.mean_edge = total > 0 ? length / total : 1.0;
  const double guard = std::min<double>(
      opt.max_quads, opt.max_quads_per_node2 * total * total +
                         4.0 * box_area(cad, b) / (P.mean_edge * P.mean_edge) + 200);
  // Fronts that overrun each other lay quads over paved ground: their area sum passes the face's
  // area, and the front keeps growing (pump_housing.stp face 11: 10,541 quads and 39 s before the
  // front was stuck, where the variants that close it lay 2,069 to 2,372). Stopped at once, the
  // next variant (mesh_face.cpp) gets the time.
  const double area = face_area(cad, b);
  const double max_area = opt.max_area_ratio * area + 8 * P.mean_edge * P.mean_edge;
  if (total % 2 != 0)
    return Status::Failed("pave: face " + std::to_string(b.face) + " has an odd boundary (" +
                          std::to_string(total) + " intervals)");
  for (Index l = 0; l < static_cast<Index>(P.loops.size()); ++l)
    while ((opt.max_area_ratio <= 0 || P.paved_area <= max_area) && P.row(l)) {}
  while (!P.loops.empty()) {
    if (ctx.stop()) return Status::Failed("pave: cancelled");
    if (opt.max_area_ratio > 0 && P.paved_area > max_area)
      return Status::Failed("pave: face " + std::to_string(b.face) +
                            ": fronts overran each other (the quads cover " +
                            std::to_string(P.paved_area / area) + " x the face's area)");
    if (static_cast<Index>(lm.quads.size()) > guard)
      return Status::Failed("pave: face " + std::to_string(b.face) + " exceeded max_quads");
    if (!P.step())
      return Status::Failed("pave: face " + std::to_string(b.face) + ": no operation advances a " +
                            std::to_string(P.loops.front().size()) + "-node front");
  }
  return Status::Ok();
}

}  // namespace geode::surface
