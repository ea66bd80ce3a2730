// See template_optimize.h for the method and its sources.
#include "mesher/volume/geode/template_optimize.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "mesher/core/hex_table.h"
#include "mesher/core/owner_rule.h"
#include "mesher/core/quality.h"

namespace geode {

NodeMove NodeMove::plane(const Vec3& u, const Vec3& v) {
  NodeMove m;
  m.kind = Kind::kPlane;
  m.a = u.normalized();
  m.b = (v - v.dot(m.a) * m.a).normalized();
  return m;
}

NodeMove NodeMove::line(const Vec3& d) {
  NodeMove m;
  m.kind = Kind::kLine;
  m.a = d.normalized();
  return m;
}

namespace {

// An orthonormal basis of the plane normal to n.
std::array<Vec3, 2> tangent_basis(const Vec3& n) {
  const Vec3 t = std::abs(n.x()) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  const Vec3 a = (t - t.dot(n) * n).normalized();
  return {a, n.cross(a)};
}

// The slide point of a CAD curve or face at parameters uv, p being the projected point.
SlidePoint slide_point(const CadQuery& cad, const Owner& o, const Vec3& p) {
  SlidePoint s;
  s.p = p;
  s.uv = {o.u, o.v};
  if (o.dim == OwnerDim::kCurve) {
    const Vec3 d = cad.eval_curve(o.id, o.u).d1;
    s.a = d.norm() > 0.0 ? Vec3(d.normalized()) : Vec3::Zero();
    return s;
  }
  const FaceEval ev = cad.eval_face(o.id, o.u, o.v);
  Vec3 n = ev.du.cross(ev.dv);
  if (!(n.norm() > 1e-300)) n = ev.normal;  // at a pole the derivatives degenerate
  const std::array<Vec3, 2> t = tangent_basis(n.normalized());
  s.a = t[0];
  s.b = t[1];
  return s;
}

}  // namespace

NodeMove cad_face_move(const CadQuery& cad, Index face, const Vec3& start) {
  NodeMove m;
  m.kind = NodeMove::Kind::kProjected;
  const Projection pr = cad.project_to_face(face, start);
  const FaceEval ev = cad.eval_face(face, pr.u, pr.v);
  const std::array<Vec3, 2> t = tangent_basis(ev.normal.normalized());
  m.a = t[0];
  m.b = t[1];
  m.project = [&cad, face](const Vec3& p) { return cad.project_to_face(face, p).p; };
  return m;
}

NodeMove cad_slide(const CadQuery& cad, const Owner& owner) {
  NodeMove m;
  if (owner.dim != OwnerDim::kCurve && owner.dim != OwnerDim::kSurface) return NodeMove::fixed();
  m.kind = NodeMove::Kind::kSlide;
  m.uv = {owner.u, owner.v};
  // A trial is projected locally (CadQuery::project_to_*_local: Newton from the current
  // parameters, no global search): where that fails (the trial leaves the trimmed face or the
  // bounded curve, or Newton does not converge) the trial gets a non-finite point, which every visit
  // rejects. Where it succeeds it is the warm-start result project_new_node (owner_rule.h) keeps;
  // its global search costs far more and, for a small move, could only take the node to another
  // part of its entity.
  m.slide = [&cad, owner](const Vec3& q, const std::array<double, 2>& uv) {
    Owner o = owner;
    o.u = uv[0];
    o.v = uv[1];
    const Projection r = o.dim == OwnerDim::kCurve ? cad.project_to_curve_local(o.id, q, uv[0])
                                                   : cad.project_to_face_local(o.id, q, uv);
    if (!r.ok) {
      SlidePoint bad;
      bad.p = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
      bad.uv = uv;
      return bad;
    }
    o.u = r.u;
    o.v = o.dim == OwnerDim::kCurve ? o.v : r.v;
    return slide_point(cad, o, r.p);
  };
  return m;
}

namespace {

using Hex8 = std::array<Vec3, 8>;

Hex8 corners(const std::vector<Vec3>& pts, const Hex& h) {
  Hex8 p;
  for (int k = 0; k < 8; ++k) p[k] = pts[h[k]];
  return p;
}

// Knupp's untangling measure of one hex on its Bernstein coefficients: sum max(0, delta - b /
// scale3). Continuous, and 0 only when every coefficient is >= delta * scale3 > 0 (then the hex is
// valid). *unproven is raised when some coefficient is <= 0 (the hex is not proven valid by them).
double hex_tangle(const Hex8& p, double scale3, double delta, int* unproven = nullptr) {
  const std::array<double, 27> c = hex_jacobian_bernstein(p);
  double t = 0.0, lo = c[0];
  for (double b : c) { t += std::max(0.0, delta - b / scale3); lo = std::min(lo, b); }
  if (unproven && !(lo > 0.0)) ++*unproven;
  return t;
}

bool hex_valid_fast(const Hex8& p) {
  const std::array<double, 27> c = hex_jacobian_bernstein(p);
  if (*std::min_element(c.begin(), c.end()) > 0.0) return true;
  return hex_valid_exact(p);
}

struct LocalScore {
  double tangle = 0.0;  // Knupp's measure over the star (only while some hex of it is invalid)
  int unproven = 0;     // hexes of the star with a Bernstein coefficient <= 0 (tangled phase)
  double min = 0.0, soft = 0.0;
};

// The star valid: raise the minimum, or keep it and raise the soft-min, by more than gain.
bool better_quality(const LocalScore& n, const LocalScore& o, double gain) {
  if (n.min > o.min + gain) return true;
  return n.min >= o.min && n.soft > o.soft + gain;
}

// The floor steps by which an untangling move wakes the neighbours (MinSjOptions::wake_steps is for
// the quality moves).
constexpr double kUntangleWakeSteps = 4.0;

struct NodeState {
  double step = 0.0, floor = 0.0, max_step = 0.0, scale3 = 1.0;
  Index slide = kNone;  // kSlide: its SlideState; kept apart, most nodes are free (40 bytes here
                        // instead of 96 for each of the 1 M nodes of a 1 M-hex improvement)
};

// A kSlide node at its current point: the parameters and the tangent basis there.
struct SlideState {
  std::array<double, 2> uv{{0.0, 0.0}};
  Vec3 a = Vec3::Zero(), b = Vec3::Zero();
};

// Everything a visit reads; one per optimize_nodes call, shared read-only by the workers.
struct Problem {
  std::vector<Vec3>& pts;
  const std::vector<Hex>& hexes;
  const NodeHexes& star;
  const std::vector<Index>& nodes;
  const std::vector<NodeMove>& moves;   // the move of nodes[k] is moves[move_of[k]]
  const std::vector<Index>& move_of;
  const MinSjOptions& opt;
  // Per hex of the mesh, valid while its nodes keep their positions: the scaled Jacobian (flag 1)
  // and "proven valid" (flag 2). Only the visit of a node touches the entries of its star, and
  // nodes of one colour have disjoint stars, so the parallel visits do not race.
  std::vector<double>& cache_sj;
  std::vector<char>& cache_flags;
};

class Visitor {
 public:
  Visitor(const Problem& pb, Index k, NodeState& st, SlideState* sl)
      : pb_(pb),
        node_(pb.nodes[k]),
        move_(pb.moves[pb.move_of[k]]),
        st_(st),
        sl_(sl),
        begin_(pb.star.hexes.data() + pb.star.offsets[node_]),
        end_(pb.star.hexes.data() + pb.star.offsets[node_ + 1]),
        sj_(scratch().sj),
        fixed_(scratch().fixed),
        order_(scratch().order),
        hex_(scratch().hex) {
    sj_.resize(end_ - begin_);
  }

  // True when the last run() was in the untangling phase (some hex of the star not valid).
  bool untangling() const { return tangled_; }

  // One pattern-search visit; returns the distance the node moved, or -1 when its star was
  // already good enough (no trial made).
  double run() {
    Vec3& x = pb_.pts[node_];
    const Vec3 start = x;
    // Untangle first (Knupp 2001): while a hex of the star is invalid, only the tangle counts.
    tangled_ = !star_valid_cached();
    cur_ = tangled_ ? score(true) : score_cached();
    if (!tangled_ && cur_.min >= pb_.opt.good_enough) { st_.step = 0.0; return -1.0; }
    if (!tangled_) prepare_quality_trials();
    bool improved = try_point(laplacian());
    for (const Vec3& d : directions()) {
      if (d.squaredNorm() == 0.0) continue;
      for (double sgn : {1.0, -1.0})
        if (try_point(x + sgn * st_.step * d)) { improved = true; break; }
    }
    st_.step = improved ? std::min(1.5 * st_.step, st_.max_step) : 0.5 * st_.step;
    return (x - start).norm();
  }

 private:
  // The visits' scratch (per star hex: scaled Jacobians, fixed parts, evaluation order): one per
  // thread, so a visit allocates nothing once the thread has seen its largest star.
  struct Scratch {
    std::vector<double> sj;
    std::vector<HexSjFixedPart> fixed;
    std::vector<std::ptrdiff_t> order;
    std::vector<Hex8> hex;
  };
  static Scratch& scratch() {
    thread_local Scratch buf;
    return buf;
  }

  // Before the quality trials of a visit (sj_ holds the star's scaled Jacobians at the start):
  // each star hex's corners and its terms that do not move with the node (a trial moves only
  // node_: hex_scaled_jacobian_fixed_part), and the order in which a trial scores the hexes,
  // lowest first.
  void prepare_quality_trials() {
    const std::ptrdiff_t n = end_ - begin_;
    fixed_.resize(n);
    order_.resize(n);
    hex_.resize(n);
    for (std::ptrdiff_t k = 0; k < n; ++k) {
      const Hex& hx = pb_.hexes[begin_[k]];
      const int c = static_cast<int>(std::find(hx.begin(), hx.end(), node_) - hx.begin());
      hex_[k] = corners(pb_.pts, hx);
      fixed_[k] = hex_scaled_jacobian_fixed_part(hex_[k], c);
    }
    order_by_quality();
  }

  // order_: the star positions by ascending sj_ (ties by position).
  void order_by_quality() {
    for (std::ptrdiff_t k = 0; k < static_cast<std::ptrdiff_t>(order_.size()); ++k) order_[k] = k;
    std::stable_sort(order_.begin(), order_.end(),
                     [&](std::ptrdiff_t a, std::ptrdiff_t b) { return sj_[a] < sj_[b]; });
    soft_bound_ = soft_reject_bound();
  }

  // A trial whose partial sum of exp(-beta sj) over the hexes scored so far exceeds this cannot
  // raise the soft-min by more than min_gain (the full sum, and so -log(sum) / beta, is bounded by
  // the partial one). The margin (1e-9 in scaled Jacobian, against rounding of order 1e-15) keeps
  // every decision that of the full evaluation.
  double soft_reject_bound() const {
    return std::exp(-pb_.opt.softmin_beta * (cur_.soft + pb_.opt.min_gain - 1e-9));
  }

  // The tangle measure of the star (tangled), else its quality. With `cutoff` (a trial against
  // cur_), the evaluation stops as soon as the trial is sure to be rejected: a hex below cur_.min
  // (better_quality needs min >= cur_.min; the hexes are scored lowest first), a partial soft-min
  // sum that already rules out a gain (soft_reject_bound), or a partial tangle sum (its terms are
  // >= 0) already at the acceptance bound. The decision, and every accepted score, are bit for bit
  // those of the full evaluation.
  LocalScore score(bool tangled, bool cutoff = false) {
    LocalScore s;
    if (tangled) {
      const double bound = cur_.tangle * (1.0 - 1e-9);
      for (const Index* h = begin_; h != end_; ++h) {
        s.tangle += hex_tangle(corners(pb_.pts, pb_.hexes[*h]), st_.scale3, pb_.opt.tangle_delta,
                               &s.unproven);
        if (cutoff && !(s.tangle < bound)) return s;
      }
      return s;
    }
    const std::ptrdiff_t n = end_ - begin_;
    if (cutoff) {
      // Lowest hexes first (order_): a hex below cur_.min rejects the trial, and so does a partial
      // soft-min sum past soft_bound_ while the minimum so far gains no more than min_gain.
      double partial = 0.0, lo = std::numeric_limits<double>::infinity();
      const Vec3& x = pb_.pts[node_];
      for (std::ptrdiff_t i = 0; i < n; ++i) {
        const std::ptrdiff_t k = order_[i];
        hex_[k][fixed_[k].corner] = x;  // the trial point; the other corners are fixed
        const double v = hex_scaled_jacobian_moved(hex_[k], fixed_[k]);
        sj_[k] = v;
        if (v < cur_.min) {
          s.min = v;
          return s;
        }
        if (i + 1 == n) break;
        lo = std::min(lo, v);
        partial += std::exp(-pb_.opt.softmin_beta * v);
        if (partial > soft_bound_ && !(lo > cur_.min + pb_.opt.min_gain)) {
          s.min = -std::numeric_limits<double>::infinity();
          return s;
        }
      }
    } else {
      for (std::ptrdiff_t k = 0; k < n; ++k)
        sj_[k] = hex_scaled_jacobian(corners(pb_.pts, pb_.hexes[begin_[k]]));
    }
    double mn = std::numeric_limits<double>::infinity();
    for (std::ptrdiff_t k = 0; k < n; ++k) mn = std::min(mn, sj_[k]);
    return soft_min(s, mn);
  }

  // s with its minimum mn and the log-sum-exp soft-min of sj_, shifted by mn for stability.
  LocalScore& soft_min(LocalScore& s, double mn) const {
    double sum = 0.0;
    for (double v : sj_) sum += std::exp(-pb_.opt.softmin_beta * (v - mn));
    s.min = mn;
    s.soft = mn - std::log(sum) / pb_.opt.softmin_beta;
    return s;
  }

  // score(false) at the current position, through the cache; without the soft-min when the minimum
  // is good enough (the visit then makes no trial, and most visits are such).
  LocalScore score_cached() {
    LocalScore s;
    double mn = std::numeric_limits<double>::infinity();
    for (const Index* h = begin_; h != end_; ++h) {
      if (!(pb_.cache_flags[*h] & 1)) {
        pb_.cache_sj[*h] = hex_scaled_jacobian(corners(pb_.pts, pb_.hexes[*h]));
        pb_.cache_flags[*h] |= 1;
      }
      sj_[h - begin_] = pb_.cache_sj[*h];
      mn = std::min(mn, sj_[h - begin_]);
    }
    if (mn >= pb_.opt.good_enough) { s.min = mn; return s; }
    return soft_min(s, mn);
  }

  bool star_valid_cached() {
    for (const Index* h = begin_; h != end_; ++h) {
      if (pb_.cache_flags[*h] & 2) continue;
      if (!hex_valid_fast(corners(pb_.pts, pb_.hexes[*h]))) return false;
      pb_.cache_flags[*h] |= 2;
    }
    return true;
  }

  bool star_valid() const {
    for (const Index* h = begin_; h != end_; ++h)
      if (!hex_valid_fast(corners(pb_.pts, pb_.hexes[*h]))) return false;
    return true;
  }

  // The mean of the node's edge neighbours over its hexes.
  Vec3 laplacian() const {
    Vec3 sum = Vec3::Zero();
    int n = 0;
    for (const Index* h = begin_; h != end_; ++h) {
      const Hex& hx = pb_.hexes[*h];
      const int c = static_cast<int>(std::find(hx.begin(), hx.end(), node_) - hx.begin());
      for (int nb : kHexCornerNeighbours[c]) { sum += pb_.pts[hx[nb]]; ++n; }
    }
    return n ? Vec3(sum / n) : pb_.pts[node_];
  }

  std::array<Vec3, 3> directions() const {
    switch (move_.kind) {
      case NodeMove::Kind::kFree: return {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
      case NodeMove::Kind::kLine: return {move_.a, Vec3::Zero(), Vec3::Zero()};
      case NodeMove::Kind::kPlane:
      case NodeMove::Kind::kProjected: return {move_.a, move_.b, Vec3::Zero()};
      case NodeMove::Kind::kSlide: return {sl_->a, sl_->b, Vec3::Zero()};
      case NodeMove::Kind::kFixed: break;
    }
    return {Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  }

  // The trial point q put on the node's entity.
  Vec3 place(const Vec3& q, SlidePoint& sp) const {
    const Vec3& x = pb_.pts[node_];
    switch (move_.kind) {
      case NodeMove::Kind::kLine: return x + move_.a.dot(q - x) * move_.a;
      case NodeMove::Kind::kPlane: return x + move_.a.dot(q - x) * move_.a + move_.b.dot(q - x) * move_.b;
      case NodeMove::Kind::kProjected: return move_.project(q);
      case NodeMove::Kind::kSlide: sp = move_.slide(q, sl_->uv); return sp.p;
      case NodeMove::Kind::kFixed: return x;
      case NodeMove::Kind::kFree: break;
    }
    return q;
  }

  bool try_point(const Vec3& q) {
    Vec3& x = pb_.pts[node_];
    SlidePoint sp;
    const Vec3 t = place(q, sp);
    const Vec3 old = x;
    if (t == old || !t.allFinite()) return false;
    x = t;
    const LocalScore s = score(tangled_, true);
    // Tangled: the measure must fall. Valid: the cheap quality check first, then the exact test.
    const bool ok = tangled_ ? s.tangle < cur_.tangle * (1.0 - 1e-9) &&
                                   (!pb_.opt.untangle_keeps_valid || s.unproven <= cur_.unproven)
                             : better_quality(s, cur_, pb_.opt.min_gain) && star_valid();
    if (!ok) { x = old; return false; }
    cur_ = s;
    for (const Index* h = begin_; h != end_; ++h) {  // the star's cache at the new position
      pb_.cache_flags[*h] = tangled_ ? 0 : 3;
      if (!tangled_) pb_.cache_sj[*h] = sj_[h - begin_];
    }
    if (!tangled_) order_by_quality();
    if (move_.kind == NodeMove::Kind::kSlide) { sl_->uv = sp.uv; sl_->a = sp.a; sl_->b = sp.b; }
    return true;
  }

  const Problem& pb_;
  const Index node_;
  const NodeMove& move_;
  NodeState& st_;
  SlideState* sl_;  // kSlide only
  const Index* begin_;
  const Index* end_;
  std::vector<double>& sj_;
  std::vector<HexSjFixedPart>& fixed_;  // per star hex (valid phase): its terms fixed in a visit
  std::vector<std::ptrdiff_t>& order_;  // star positions by ascending scaled Jacobian
  std::vector<Hex8>& hex_;              // per star hex (valid phase): its corners
  double soft_bound_ = 0.0;             // soft_reject_bound() for cur_
  LocalScore cur_;
  bool tangled_ = false;
};

// The movable neighbours (sharing a hex) of movable node k, as local indices, each given to f once
// per hex they share with it: repeats are harmless to the callers (a set of used colours, a max),
// and walking the star instead of keeping a neighbour table saves ~26 indices per node (100 MB
// for the 1 M nodes of a 1 M-hex improvement). local: mesh node -> local index or kNone.
template <class F>
void for_each_neighbour(const Problem& pb, const std::vector<Index>& local, Index k, const F& f) {
  const Index node = pb.nodes[k];
  for (Index j = pb.star.offsets[node]; j < pb.star.offsets[node + 1]; ++j)
    for (Index m : pb.hexes[pb.star.hexes[j]])
      if (m != node && local[m] != kNone) f(local[m]);
}

// Greedy colouring in index order: colour[k] is the smallest colour not used by a neighbour
// before k.
std::vector<int> greedy_colours(const Problem& pb, const std::vector<Index>& local) {
  const Index n = static_cast<Index>(pb.nodes.size());
  std::vector<int> colour(n, -1);
  std::vector<char> used;
  for (Index k = 0; k < n; ++k) {
    used.assign(used.size(), 0);
    for_each_neighbour(pb, local, k, [&](Index j) {
      const int c = colour[j];
      if (c < 0) return;
      if (c >= static_cast<int>(used.size())) used.resize(c + 1, 0);
      used[c] = 1;
    });
    int c = 0;
    while (c < static_cast<int>(used.size()) && used[c]) ++c;
    colour[k] = c;
  }
  return colour;
}

// Initial step sizes, from the mean edge length about each node.
std::vector<NodeState> initial_states(const Problem& pb, const std::vector<char>& active,
                                      std::vector<SlideState>& slides) {
  std::vector<NodeState> st(pb.nodes.size());
  for (std::size_t k = 0; k < pb.nodes.size(); ++k) {
    const Index node = pb.nodes[k];
    double len = 0.0;
    int cnt = 0;
    for (Index j = pb.star.offsets[node]; j < pb.star.offsets[node + 1]; ++j) {
      const Hex& h = pb.hexes[pb.star.hexes[j]];
      for (const auto& e : kHexEdges) {
        if (h[e[0]] != node && h[e[1]] != node) continue;
        len += (pb.pts[h[e[0]]] - pb.pts[h[e[1]]]).norm();
        ++cnt;
      }
    }
    NodeState& s = st[k];
    const double mean = cnt ? len / cnt : 0.0;
    s.max_step = pb.opt.start_step * mean;
    s.floor = pb.opt.min_step * mean;
    s.step = active[k] ? s.max_step : 0.0;
    s.scale3 = mean > 0.0 ? mean * mean * mean : 1.0;
    const NodeMove& m = pb.moves[pb.move_of[k]];
    if (m.kind == NodeMove::Kind::kSlide) {
      // The tangent basis at the start; the point and its parameters stay as given until a move
      // is accepted (a node that never moves is left bit for bit as it was).
      const SlidePoint sp = m.slide(pb.pts[node], m.uv);
      s.slide = static_cast<Index>(slides.size());
      slides.push_back({m.uv, sp.a, sp.b});
      if (!sp.p.allFinite()) s.step = s.max_step = 0.0;  // no projection there: the node stays
    }
  }
  return st;
}

}  // namespace

double min_scaled_jacobian(const std::vector<Vec3>& points,
                           const std::vector<std::array<int, 8>>& hexes) {
  double mn = std::numeric_limits<double>::infinity();
  for (const auto& h : hexes) mn = std::min(mn, hex_scaled_jacobian(corners(points, h)));
  return mn;
}

OptimizeNodesResult optimize_nodes(std::vector<Vec3>& points, const std::vector<Hex>& hexes,
                                   const NodeHexes& star, const std::vector<Index>& nodes,
                                   const std::vector<NodeMove>& moves,
                                   const std::vector<char>& active, const MinSjOptions& opt,
                                   int threads) {
  std::vector<Index> move_of(nodes.size());
  for (std::size_t k = 0; k < nodes.size(); ++k) move_of[k] = static_cast<Index>(k);
  return optimize_nodes(points, hexes, star, nodes, moves, move_of, active, opt, threads);
}

OptimizeNodesResult optimize_nodes(std::vector<Vec3>& points, const std::vector<Hex>& hexes,
                                   const NodeHexes& star, const std::vector<Index>& nodes,
                                   const std::vector<NodeMove>& move_table,
                                   const std::vector<Index>& move_of,
                                   const std::vector<char>& active, const MinSjOptions& opt,
                                   int threads) {
  std::vector<double> cache_sj(hexes.size(), 0.0);
  std::vector<char> cache_flags(hexes.size(), 0);
  const Problem pb{points, hexes, star, nodes, move_table, move_of, opt, cache_sj, cache_flags};
  OptimizeNodesResult res;
  const Index n = static_cast<Index>(nodes.size());
  std::vector<Index> local(points.size(), kNone);
  for (Index k = 0; k < n; ++k) local[nodes[k]] = k;
  const std::vector<int> colour = greedy_colours(pb, local);
  const int ncol = n ? *std::max_element(colour.begin(), colour.end()) + 1 : 0;
  std::vector<SlideState> slides;
  std::vector<NodeState> st = initial_states(pb, active, slides);
  std::vector<double> moved(n, 0.0);
  std::vector<char> untangling(n, 0);  // the last visit was in the untangling phase
  tbb::task_arena arena(std::max(1, threads));
  std::vector<std::vector<Index>> lists(ncol);
  for (res.sweeps = 0; res.sweeps < opt.max_sweeps; ++res.sweeps) {
    for (auto& l : lists) l.clear();
    bool any = false;
    for (Index k = 0; k < n; ++k)
      if (st[k].step >= st[k].floor && st[k].step > 0.0) { lists[colour[k]].push_back(k); any = true; }
    if (!any) break;
    for (const std::vector<Index>& list : lists) {
      auto body = [&](Index i) {
        NodeState& s = st[list[i]];
        SlideState* sl = s.slide == kNone ? nullptr : &slides[s.slide];
        Visitor v(pb, list[i], s, sl);
        moved[list[i]] = v.run();
        untangling[list[i]] = v.untangling();
      };
      const Index m = static_cast<Index>(list.size());
      if (threads <= 1 || m < 64) {
        for (Index i = 0; i < m; ++i) body(i);
      } else {
        arena.execute([&] {
          tbb::parallel_for(tbb::blocked_range<Index>(0, m, 16), [&](const tbb::blocked_range<Index>& r) {
            for (Index i = r.begin(); i != r.end(); ++i) body(i);
          });
        });
      }
      res.visits += m;
      for (Index k : list) res.idle_visits += moved[k] < 0.0;
      res.sweep_visits.resize(res.sweeps + 1, 0);
      res.sweep_visits.back() += m;
      // Wake the neighbours of the nodes that moved by more than a few of their floor steps
      // (smaller moves would keep a whole patch busy for nothing); max is order-independent.
      // An untangling move wakes them at 4 floor steps whatever wake_steps says: the tangle is
      // undone by chains of small moves (refine_region_templates' 77 invalid hexes on the
      // cylinder's Geode mesh stayed 48 when only moves of 64 floor steps woke the neighbours).
      for (Index k : list) {
        if (moved[k] <= 0.0) continue;
        const double wake = untangling[k] ? kUntangleWakeSteps : opt.wake_steps;
        for_each_neighbour(pb, local, k, [&](Index j) {
          NodeState& s = st[j];
          if (moved[k] >= wake * s.floor)
            s.step = std::max(s.step, std::min(moved[k], s.max_step));
        });
      }
    }
  }
  res.uv.resize(n);
  for (Index k = 0; k < n; ++k)
    res.uv[k] = st[k].slide == kNone ? move_table[move_of[k]].uv : slides[st[k].slide].uv;
  return res;
}

MinSjResult maximize_min_scaled_jacobian(std::vector<Vec3>& points,
                                         const std::vector<std::array<int, 8>>& hexes,
                                         const std::vector<NodeMove>& moves,
                                         const MinSjOptions& opt) {
  MinSjResult res;
  res.before = min_scaled_jacobian(points, hexes);
  const NodeHexes star = node_to_hex(hexes, static_cast<Index>(points.size()));
  std::vector<Index> nodes;
  std::vector<NodeMove> mv;
  for (Index i = 0; i < static_cast<Index>(points.size()); ++i) {
    if (moves[i].kind == NodeMove::Kind::kFixed || star.offsets[i] == star.offsets[i + 1]) continue;
    nodes.push_back(i);
    mv.push_back(moves[i]);
  }
  const std::vector<char> active(nodes.size(), 1);
  const OptimizeNodesResult r = optimize_nodes(points, hexes, star, nodes, mv, active, opt, 1);
  res.sweeps = r.sweeps;
  res.uv.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) res.uv[i] = moves[i].uv;
  for (std::size_t k = 0; k < nodes.size(); ++k) res.uv[nodes[k]] = r.uv[k];
  res.after = min_scaled_jacobian(points, hexes);
  return res;
}

}  // namespace geode
