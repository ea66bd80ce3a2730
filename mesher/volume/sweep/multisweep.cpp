// See multisweep.h.
#include "mesher/volume/sweep/multisweep.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <unordered_map>

#include "mesher/volume/map/check_hexes.h"
#include "mesher/volume/map/volume_boundary.h"
#include "mesher/volume/sweep/lsq_projection.h"
#include "mesher/volume/sweep/section_residual.h"
#include "mesher/volume/sweep/sweep_levels.h"
#include "mesher/volume/sweep/target_imprint.h"

namespace geode {
namespace {

using volume::AffineFit;
using volume::SweepLevels;
using QuadT = std::array<Index, 4>;

// The swept section: quads over tracks (one per swept node), counter-clockwise about the
// sources' outward normal, i.e. against the sweep; cur: each track's node at the current layer.
struct Section {
  std::vector<QuadT> quads;
  std::vector<Index> cur;
  std::vector<Index> origin;  // each track's node where it joined (on its source)
};

// One stretch of layers [a, b] between two caps' levels, over a fixed section.
struct Stretch {
  Index a = 0, b = 0;
  std::vector<Index> col, inner;              // live tracks on side columns, the others
  std::vector<std::array<Index, 2>> rim;      // the section's rim edges, as positions in col
  std::vector<Vec3> xa, xb, pa, qb;           // col at a and b; inner at a and b
  std::vector<Index> pin;                     // per inner: the cap rim node it meets at b, or kNone
  std::vector<Index> snap;                    // per inner: the target face it ends on, or kNone
  std::vector<Index> covered;                 // per section quad: the target cap it ends on, or kNone
  std::vector<std::vector<Index>> at;         // per track: node at layers a..b (live tracks)
  // The section graph over local ids (col positions, then inner positions after them) and the
  // residual spreading with the columns fixed, and with the columns and the pinned tracks fixed.
  std::vector<std::array<Index, 2>> graph;
  volume::SectionResidual lap_col, lap_pin;
};

Index climb(const SweepLevels& lv, Index n, Index steps) {
  for (Index i = 0; i < steps && n != kNone; ++i) {
    const auto it = lv.up.find(n);
    n = it == lv.up.end() ? kNone : it->second;
  }
  return n;
}


// The quads of the sources at `level` join the section; their nodes that are some live track's
// current node are that track.
void add_sources(const volume::VolumeBoundary& vb, const SweepLevels& lv, Index level,
                 Section& s, SweepReport& rep) {
  std::unordered_map<Index, Index> track;
  for (const QuadT& q : s.quads)
    for (Index t : q) track[s.cur[t]] = t;
  for (std::size_t c = 0; c < lv.caps.size(); ++c) {
    if (lv.level[c] != level || !lv.source[c]) continue;
    rep.sources.push_back(lv.caps[c]);
    for (const Quad& q : volume::quads_of_face(vb.quads, vb.face, lv.caps[c])) {
      QuadT t;
      for (int i = 0; i < 4; ++i) {
        auto [it, added] = track.emplace(q[i], static_cast<Index>(s.cur.size()));
        if (added) {
          s.cur.push_back(q[i]);
          s.origin.push_back(q[i]);
        }
        t[i] = it->second;
      }
      s.quads.push_back(t);
      ++rep.source_quads;
    }
  }
}

// Live tracks split into column and inner ones; the rim must lie on the columns.
Status split_tracks(const Section& s, const SweepLevels& lv, const Nodes& nodes, Stretch& st) {
  std::vector<char> live(s.cur.size(), 0);
  for (const QuadT& q : s.quads)
    for (Index t : q) live[t] = 1;
  std::vector<Index> pos(s.cur.size(), kNone);
  for (Index t = 0; t < static_cast<Index>(s.cur.size()); ++t) {
    if (!live[t]) continue;
    const bool on_col = climb(lv, s.cur[t], st.b - st.a) != kNone;
    std::vector<Index>& v = on_col ? st.col : st.inner;
    pos[t] = static_cast<Index>(v.size());
    v.push_back(t);
  }
  std::map<std::pair<Index, Index>, int> uses;
  for (const QuadT& q : s.quads)
    for (int e = 0; e < 4; ++e) ++uses[{std::min(q[e], q[(e + 1) % 4]), std::max(q[e], q[(e + 1) % 4])}];
  for (const QuadT& q : s.quads)
    for (int e = 0; e < 4; ++e) {
      const Index t0 = q[e], t1 = q[(e + 1) % 4];
      if (uses[{std::min(t0, t1), std::max(t0, t1)}] != 1) continue;
      if (climb(lv, s.cur[t0], st.b - st.a) == kNone || climb(lv, s.cur[t1], st.b - st.a) == kNone)
        return Status::Failed("the section's rim leaves the side columns at layer " +
                              std::to_string(st.a));
      st.rim.push_back({pos[t0], pos[t1]});
    }
  const Index nc = static_cast<Index>(st.col.size());
  std::vector<char> fixed(nc + st.inner.size(), 0);
  std::fill(fixed.begin(), fixed.begin() + nc, 1);
  for (const auto& [e, n] : uses) {
    const Index a = pos[e.first], b = pos[e.second];
    const bool ca = climb(lv, s.cur[e.first], st.b - st.a) != kNone;
    const bool cb = climb(lv, s.cur[e.second], st.b - st.a) != kNone;
    st.graph.push_back({ca ? a : nc + a, cb ? b : nc + b});
  }
  st.lap_col.build(nc + static_cast<Index>(st.inner.size()), st.graph, fixed);
  for (Index t : st.col) {
    st.xa.push_back(nodes.point(s.cur[t]));
    st.xb.push_back(nodes.point(climb(lv, s.cur[t], st.b - st.a)));
  }
  for (Index t : st.inner) st.pa.push_back(nodes.point(s.cur[t]));
  return Status::Ok();
}

// f applied to the inner points p plus its residual on the fixed points (f's data: x[j] at local
// id fixed_local[j]; p[i] at local id nc + i) spread by `lap` (section_residual.h).
std::vector<Vec3> project_inner(const AffineFit& f, const std::vector<Vec3>& x,
                                const std::vector<Index>& fixed_local,
                                const volume::SectionResidual& lap, Index nc,
                                const std::vector<Vec3>& p, bool residual) {
  std::vector<Vec3> q(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) q[i] = f(p[i]);
  if (!residual) return q;
  std::vector<Vec3> pos(nc + p.size(), Vec3::Zero()), val(nc + p.size(), Vec3::Zero());
  for (std::size_t i = 0; i < p.size(); ++i) pos[nc + i] = p[i];
  for (std::size_t j = 0; j < fixed_local.size(); ++j) {
    pos[fixed_local[j]] = x[j];
    val[fixed_local[j]] = f.residual[j];
  }
  val = lap.spread(pos, val);
  for (std::size_t i = 0; i < p.size(); ++i) q[i] += val[nc + i];
  return q;
}

std::vector<Index> iota(Index n) {
  std::vector<Index> v(n);
  for (Index i = 0; i < n; ++i) v[i] = i;
  return v;
}

// Inner tracks that meet a target's rim at level b: pinned to its rim nodes (the track from the
// node imprinted for it on its source, target_imprint.h, else the nearest to their projection, one
// to one); then every inner track's position at b.
Status pin_tracks(const volume::VolumeBoundary& vb, const SweepLevels& lv, const Nodes& nodes,
                  const Section& s, const SweepOptions& opt,
                  const std::vector<std::pair<Index, Index>>& imprinted, Stretch& st) {
  const Index nc = static_cast<Index>(st.col.size());
  const AffineFit f = volume::fit_affine(st.xa, st.xb, st.rim);
  const std::vector<Vec3> pred =
      project_inner(f, st.xa, iota(nc), st.lap_col, nc, st.pa, opt.residual_correction);
  std::vector<char> top(nodes.size(), 0);
  for (Index t : st.col) top[climb(lv, s.cur[t], st.b - st.a)] = 1;
  st.pin.assign(st.inner.size(), kNone);
  std::unordered_map<Index, std::size_t> inner_from;  // origin node -> position in inner
  for (std::size_t i = 0; i < st.inner.size(); ++i) inner_from[s.origin[st.inner[i]]] = i;
  for (std::size_t c = 0; c < lv.caps.size(); ++c) {
    // A source's rim nodes are tops of columns arriving or starts of new ones, never inner.
    if (lv.level[c] != st.b || lv.source[c]) continue;
    std::vector<Index> rim_nodes;
    for (const auto& e : volume::rim_edges(volume::quads_of_face(vb.quads, vb.face, lv.caps[c])))
      rim_nodes.push_back(e[0]);
    std::sort(rim_nodes.begin(), rim_nodes.end());
    rim_nodes.erase(std::unique(rim_nodes.begin(), rim_nodes.end()), rim_nodes.end());
    for (Index m : rim_nodes) {
      if (top[m]) continue;
      std::size_t best = pred.size();
      const auto im =
          std::lower_bound(imprinted.begin(), imprinted.end(), std::make_pair(m, Index(-1)));
      if (im != imprinted.end() && im->first == m) {
        const auto it = inner_from.find(im->second);
        if (it != inner_from.end()) best = it->second;
      } else {
        double bd = 0.0;
        for (std::size_t i = 0; i < pred.size(); ++i) {
          const double d = (pred[i] - nodes.point(m)).squaredNorm();
          if (best == pred.size() || d < bd) {
            best = i;
            bd = d;
          }
        }
      }
      if (best == pred.size() || (st.pin[best] != kNone && st.pin[best] != m))
        return Status::Failed("face " + std::to_string(lv.caps[c]) + "'s rim node " +
                              std::to_string(m) + " meets no swept node of its own at layer " +
                              std::to_string(st.b));
      st.pin[best] = m;
    }
  }
  // Refit with the pinned tracks as boundary points too.
  std::vector<Vec3> x = st.xa, y = st.xb;
  std::vector<Index> fixed_local = iota(nc);
  std::vector<char> fixed(nc + st.inner.size(), 0);
  std::fill(fixed.begin(), fixed.begin() + nc, 1);
  for (std::size_t i = 0; i < st.inner.size(); ++i)
    if (st.pin[i] != kNone) {
      x.push_back(st.pa[i]);
      y.push_back(nodes.point(st.pin[i]));
      fixed_local.push_back(nc + static_cast<Index>(i));
      fixed[nc + i] = 1;
    }
  st.lap_pin.build(static_cast<Index>(fixed.size()), st.graph, fixed);
  const AffineFit g = volume::fit_affine(x, y, st.rim);
  st.qb = project_inner(g, x, fixed_local, st.lap_pin, nc, st.pa, opt.residual_correction);
  for (std::size_t i = 0; i < st.inner.size(); ++i)
    if (st.pin[i] != kNone) st.qb[i] = nodes.point(st.pin[i]);
  return Status::Ok();
}

// The section quads each target at level b encloses (flood from its rim, not across it).
Status cover_targets(const volume::VolumeBoundary& vb, const SweepLevels& lv, const Section& s,
                     Stretch& st) {
  std::unordered_map<Index, Index> img;  // track -> its node at b, where known
  for (Index t : st.col) img[t] = climb(lv, s.cur[t], st.b - st.a);
  for (std::size_t i = 0; i < st.inner.size(); ++i)
    if (st.pin[i] != kNone) img[st.inner[i]] = st.pin[i];
  auto image = [&](Index t) { const auto it = img.find(t); return it == img.end() ? kNone : it->second; };
  std::map<std::pair<Index, Index>, Index> directed;       // image edge -> section quad
  std::map<std::pair<Index, Index>, std::vector<Index>> adj;  // track edge -> section quads
  for (std::size_t j = 0; j < s.quads.size(); ++j)
    for (int e = 0; e < 4; ++e) {
      const Index t0 = s.quads[j][e], t1 = s.quads[j][(e + 1) % 4];
      adj[{std::min(t0, t1), std::max(t0, t1)}].push_back(static_cast<Index>(j));
      if (image(t0) != kNone && image(t1) != kNone) directed[{image(t0), image(t1)}] = static_cast<Index>(j);
    }
  st.covered.assign(s.quads.size(), kNone);
  for (std::size_t c = 0; c < lv.caps.size(); ++c) {
    if (lv.level[c] != st.b || lv.source[c]) continue;
    std::vector<Index> stack;
    std::map<std::pair<Index, Index>, char> wall;
    for (const auto& [p, q] :
         volume::rim_edges(volume::quads_of_face(vb.quads, vb.face, lv.caps[c]))) {
      wall[{std::min(p, q), std::max(p, q)}] = 1;
      const auto it = directed.find({q, p});  // the section runs against the target's outward normal
      if (it == directed.end())
        return Status::Failed("target face " + std::to_string(lv.caps[c]) +
                              "'s rim does not lie on the swept section at layer " + std::to_string(st.b));
      stack.push_back(it->second);
    }
    while (!stack.empty()) {
      const Index j = stack.back();
      stack.pop_back();
      if (st.covered[j] == static_cast<Index>(c)) continue;
      if (st.covered[j] != kNone) return Status::Failed("two targets enclose one section quad");
      st.covered[j] = static_cast<Index>(c);
      for (int e = 0; e < 4; ++e) {
        const Index t0 = s.quads[j][e], t1 = s.quads[j][(e + 1) % 4];
        const Index i0 = image(t0), i1 = image(t1);
        if (i0 != kNone && i1 != kNone && wall.count({std::min(i0, i1), std::max(i0, i1)})) continue;
        for (Index k : adj[{std::min(t0, t1), std::max(t0, t1)}])
          if (k != j) stack.push_back(k);
      }
    }
  }
  // Inner tracks all of whose quads end on a target end on its face.
  std::unordered_map<Index, Index> ends;  // track -> target cap, or kNone when some quad goes on
  for (std::size_t j = 0; j < s.quads.size(); ++j)
    for (Index t : s.quads[j]) {
      const auto [it, added] = ends.emplace(t, st.covered[j]);
      if (!added && it->second != st.covered[j]) it->second = kNone;
    }
  st.snap.assign(st.inner.size(), kNone);
  for (std::size_t i = 0; i < st.inner.size(); ++i)
    if (st.pin[i] == kNone && ends[st.inner[i]] != kNone) st.snap[i] = lv.caps[ends[st.inner[i]]];
  return Status::Ok();
}

// Mean normalized arc length of layers a..b along the stretch's columns.
std::vector<double> stretch_weights(const SweepLevels& lv, const Nodes& nodes, const Section& s,
                                    const Stretch& st) {
  const Index L = st.b - st.a;
  std::vector<double> w(L + 1, 0.0);
  for (Index t : st.col) {
    std::vector<double> len(L + 1, 0.0);
    Index n = s.cur[t];
    for (Index k = 1; k <= L; ++k) {
      const Index m = climb(lv, n, 1);
      len[k] = len[k - 1] + (nodes.point(m) - nodes.point(n)).norm();
      n = m;
    }
    for (Index k = 0; k <= L; ++k) w[k] += len[L] > 0 ? len[k] / len[L] : double(k) / L;
  }
  for (double& x : w) x /= std::max<double>(1.0, double(st.col.size()));
  return w;
}

double rms_radius(const std::vector<Vec3>& p) {
  Vec3 c = Vec3::Zero();
  for (const Vec3& q : p) c += q / double(p.size());
  double s = 0.0;
  for (const Vec3& q : p) s += (q - c).squaredNorm();
  return p.empty() || s <= 0 ? 1.0 : std::sqrt(s / double(p.size()));
}

// The stretch's nodes (layers a+1..b), hexes, and the quads that end on targets.
void place_stretch(const CadQuery& cad, Index volume, const SweepLevels& lv, const Section& s,
                   const SweepOptions& opt, Stretch& st, Mesh& out, SweepReport& rep) {
  const Index L = st.b - st.a;
  st.at.assign(s.cur.size(), {});
  for (Index t : st.col)
    for (Index k = 0; k <= L; ++k) st.at[t].push_back(climb(lv, s.cur[t], k));
  for (Index t : st.inner) st.at[t].push_back(s.cur[t]);
  const std::vector<double> w = stretch_weights(lv, out.nodes, s, st);
  for (Index k = 1; k < L; ++k) {
    std::vector<Vec3> xk;
    for (Index t : st.col) xk.push_back(out.nodes.point(st.at[t][k]));
    const AffineFit fwd = volume::fit_affine(st.xa, xk, st.rim);
    const AffineFit bwd = volume::fit_affine(st.xb, xk, st.rim);
    rep.max_residual_rel = std::max(rep.max_residual_rel, fwd.max_residual / rms_radius(st.xa));
    const double u = opt.blend_from_target ? w[k] : 0.0;
    const Index nc = static_cast<Index>(st.col.size());
    const std::vector<Vec3> f =
        project_inner(fwd, st.xa, iota(nc), st.lap_col, nc, st.pa, opt.residual_correction);
    const std::vector<Vec3> g =
        project_inner(bwd, st.xb, iota(nc), st.lap_col, nc, st.qb, opt.residual_correction);
    for (std::size_t i = 0; i < st.inner.size(); ++i)
      st.at[st.inner[i]].push_back(out.nodes.add((1 - u) * f[i] + u * g[i], {OwnerDim::kVolume, volume, 0.0, 0.0}));
  }
  for (std::size_t i = 0; i < st.inner.size(); ++i) {
    Index n = st.pin[i];
    if (n != kNone) {
      ++rep.pinned;
    } else if (st.snap[i] != kNone) {
      const Projection pr = cad.project_to_face(st.snap[i], st.qb[i]);
      if (!pr.ok) ++rep.target_projection_failures;
      n = out.nodes.add(pr.ok ? pr.p : st.qb[i], pr.ok ? Owner{OwnerDim::kSurface, st.snap[i], pr.u, pr.v}
                                                      : Owner{OwnerDim::kVolume, volume, 0.0, 0.0});
    } else {
      n = out.nodes.add(st.qb[i], {OwnerDim::kVolume, volume, 0.0, 0.0});
    }
    st.at[st.inner[i]].push_back(n);
  }
  for (const QuadT& q : s.quads)
    for (Index k = 0; k < L; ++k) {
      // Reversed, a section quad is the VTK bottom (counter-clockwise about the sweep).
      auto n = [&](int c, Index kk) { return st.at[q[c]][kk]; };
      out.hexes.push_back({n(0, k), n(3, k), n(2, k), n(1, k), n(0, k + 1), n(3, k + 1), n(2, k + 1), n(1, k + 1)});
      out.hex_block.push_back(0);
    }
}

// Moves every live track to layer b and hands the quads that end on targets to `out`.
void finish_stretch(const SweepLevels& lv, const Stretch& st, Section& s, Mesh& out,
                    SweepReport& rep) {
  const Index L = st.b - st.a;
  std::vector<QuadT> keep;
  for (std::size_t j = 0; j < s.quads.size(); ++j) {
    const QuadT& q = s.quads[j];
    if (st.covered[j] == kNone) { keep.push_back(q); continue; }
    out.quads.push_back({st.at[q[0]][L], st.at[q[3]][L], st.at[q[2]][L], st.at[q[1]][L]});
    out.quad_face.push_back(lv.caps[st.covered[j]]);
  }
  for (Index t : st.col) s.cur[t] = st.at[t][L];
  for (Index t : st.inner) s.cur[t] = st.at[t][L];
  s.quads = std::move(keep);
  for (std::size_t c = 0; c < lv.caps.size(); ++c)
    if (lv.level[c] == st.b && !lv.source[c]) rep.targets.push_back(lv.caps[c]);
}

}  // namespace

Status mesh_volume_multisweep(const CadQuery& cad, Index volume, const std::vector<Index>& caps,
                              const Mesh& surface, const SweepOptions& opt, Mesh& out,
                              SweepReport* report, const Context& ctx,
                              const std::vector<Index>& keep) {
  out = Mesh{};
  out.nodes = surface.nodes;
  SweepReport rep;
  const std::string where = "volume " + std::to_string(volume) + ": multisweep: ";
  volume::VolumeBoundary vb;
  Status s = volume::volume_boundary(cad, volume, surface, vb);
  if (!s.ok()) return s;
  SweepLevels lv;
  s = volume::sweep_levels(vb.quads, vb.face, out.nodes, caps, lv, keep);
  if (!s.ok()) return Status::Failed(where + s.message);
  // Target rims inside the section imprinted on the sources (Cooper): the sources' new quads and
  // nodes then come with the part (its own nodes after the surface's); the side columns stay.
  // A loop that cannot be imprinted leaves every loop to the pinning by proximity (which meets a
  // rim whose nodes the source's mesh happens to match); its reason is reported (review B7 of
  // session 13: SweepReport::not_imprinted, also when the sweep then succeeds) and goes with every
  // later failure, the report then filled as far as the sweep got.
  volume::TargetImprint imp;
  std::string not_imprinted;
  auto fail = [&](const Status& f) {
    if (report) *report = rep;
    return Status{f.code, f.message + not_imprinted};
  };
  if (opt.imprint_targets) {
    Mesh imprinted;
    s = volume::imprint_target_rims(cad, volume, vb, lv, surface, imprinted, imp, ctx);
    if (!s.ok()) {
      rep.not_imprinted = s.message;
      not_imprinted = " (not imprinted: " + s.message + ")";
      imp = {};
    } else if (imp.loops > 0) {
      out.nodes = imprinted.nodes;
      s = volume::volume_boundary(cad, volume, imprinted, vb);
      if (!s.ok()) return Status::Failed(where + "after imprinting: " + s.message);
      rep.imprinted_loops = imp.loops;
      rep.imprinted_sources = imp.remeshed;
    }
  }
  rep.layers = lv.layers;
  std::vector<Index> levels = lv.level;
  std::sort(levels.begin(), levels.end());
  levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
  rep.segments = static_cast<Index>(levels.size()) - 1;
  for (std::size_t q = 0; q < vb.quads.size(); ++q) {
    const auto c = std::find(caps.begin(), caps.end(), vb.face[q]);
    if (c != caps.end() && !lv.source[c - caps.begin()]) continue;  // targets are re-meshed
    out.quads.push_back(vb.quads[q]);
    out.quad_face.push_back(vb.face[q]);
  }
  const Index surface_quads = out.num_quads();  // the targets, after them, are the sweep's own
  const Index first_new = out.nodes.size();
  Section sec;
  for (std::size_t i = 0; i + 1 < levels.size(); ++i) {
    if (ctx.stop()) return Status::Failed(where + "cancelled");
    add_sources(vb, lv, levels[i], sec, rep);
    Stretch st;
    st.a = levels[i];
    st.b = levels[i + 1];
    s = split_tracks(sec, lv, out.nodes, st);
    if (s.ok()) s = pin_tracks(vb, lv, out.nodes, sec, opt, imp.pins, st);
    if (s.ok()) s = cover_targets(vb, lv, sec, st);
    if (!s.ok()) return fail(Status::Failed(where + s.message));
    place_stretch(cad, volume, lv, sec, opt, st, out, rep);
    finish_stretch(lv, st, sec, out, rep);
  }
  if (!sec.quads.empty())
    return fail(Status::Failed(where + std::to_string(sec.quads.size()) +
                               " section quads reach no target at the top layer"));
  rep.new_nodes = out.nodes.size() - first_new;
  out.blocks.push_back({1, "volume" + std::to_string(volume), volume, "sweep"});
  s = volume::check_volume_hexes(out, surface_quads, opt.improve, opt.improve_below_sj,
                                 opt.improve_options, where, rep, ctx);
  if (!s.ok()) return fail(s);
  if (report) *report = rep;
  return s;
}

}  // namespace geode
