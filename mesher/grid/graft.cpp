#include "mesher/grid/graft.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>

#include "mesher/core/hex_table.h"
#include "mesher/core/quality.h"
#include "mesher/core/topology.h"
#include "mesher/grid/planar_cad.h"
#include "mesher/grid/skin_owners.h"
#include "mesher/sheet/associate.h"
#include "mesher/sheet/pillow.h"

namespace geode {
namespace {

double diagonal_of(const Mesh& m) {
  Vec3 lo = Vec3::Constant(1e300), hi = -lo;
  for (Index i = 0; i < m.nodes.size(); ++i) {
    lo = lo.cwiseMin(m.nodes.point(i));
    hi = hi.cwiseMax(m.nodes.point(i));
  }
  return m.nodes.size() ? (hi - lo).norm() : 1.0;
}

// Points of the trimmed face f: a 7 x 7 grid of its parameter box projected onto it.
std::vector<Vec3> face_samples(const CadQuery& cad, Index f) {
  const auto r = cad.face_range(f);
  std::vector<Vec3> pts;
  for (int i = 0; i <= 6; ++i)
    for (int j = 0; j <= 6; ++j) {
      const double u = r[0].lo + (r[0].hi - r[0].lo) * i / 6.0, v = r[1].lo + (r[1].hi - r[1].lo) * j / 6.0;
      const Projection p = cad.project_to_face(f, cad.eval_face(f, u, v).p);
      if (p.ok) pts.push_back(p.p);
    }
  return pts;
}

// True when face f is planar: its samples within tol of the plane (o, n) and its normal n there.
bool face_on_plane(const CadQuery& cad, Index f, const Vec3& o, const Vec3& n, double tol) {
  const std::vector<Vec3> pts = face_samples(cad, f);
  if (pts.empty()) return false;
  for (const Vec3& p : pts) {
    if (std::abs(n.dot(p - o)) > tol) return false;
    const Projection pr = cad.project_to_face(f, p);
    if (!pr.ok || cad.eval_face(f, pr.u, pr.v).normal.dot(n) < 1 - 1e-9) return false;
  }
  return true;
}

struct Footprint {
  Index face = kNone, plane = kNone;
  Vec3 o = Vec3::Zero(), n = Vec3::Zero();   // the trunk plane, n outward of the trunk
  std::vector<Index> quads;                  // boundary faces (index into BoundaryFaces) inside F
};

// The branch face lying on a flat trunk-boundary plane (branch outward normal = -n) with the most
// trunk boundary quads whose centre lies on it.
Footprint find_footprint(const Mesh& m, const BoundaryFaces& bf, const PlanarCad& planar,
                         const CadQuery& branch, Index volume, double tol) {
  Footprint best;
  for (Index f : branch.faces_of_volume(volume))
    for (Index p = planar.base_faces(); p < planar.num_faces(); ++p) {
      const FaceEval e = planar.eval_face(p, 0, 0);
      if (!face_on_plane(branch, f, e.p, -e.normal, tol)) continue;
      Footprint fp{f, p, e.p, e.normal, {}};
      for (std::size_t q = 0; q < bf.quads.size(); ++q) {
        Vec3 c = Vec3::Zero();
        bool on = true;
        for (Index v : bf.quads[q]) {
          on = on && std::abs(e.normal.dot(m.nodes.point(v) - e.p)) <= tol;
          c += 0.25 * m.nodes.point(v);
        }
        if (!on) continue;
        const Projection pr = branch.project_to_face(f, c);
        if (pr.ok && pr.distance <= tol) fp.quads.push_back(static_cast<Index>(q));
      }
      if (fp.quads.size() > best.quads.size()) best = std::move(fp);
    }
  return best;
}

// The shrink set: the hexes of the footprint quads and `layers - 1` hexes below each.
std::vector<Index> shrink_set(const Mesh& m, const BoundaryFaces& bf, const Footprint& fp, int layers) {
  const std::vector<Index> nb = hex_neighbours(build_faces(m.hexes));
  std::vector<Index> s;
  for (Index q : fp.quads) {
    Index h = bf.hex[q];
    int top = bf.side[q];
    s.push_back(h);
    for (int l = 1; l < layers; ++l) {
      const Index next = nb[6 * h + kHexOppositeFace[top]];
      if (next == kNone) break;
      int back = 0;
      while (back < 6 && nb[6 * next + back] != h) ++back;
      if (back == 6) break;
      s.push_back(next);
      h = next;
      top = back;
    }
  }
  std::sort(s.begin(), s.end());
  s.erase(std::unique(s.begin(), s.end()), s.end());
  return s;
}

// The loop of the footprint quads (outward of the trunk): their edges used once, walked in order.
Status footprint_loop(const std::vector<Quad>& quads, std::vector<Index>& loop) {
  std::map<std::pair<Index, Index>, int> count;
  for (const Quad& q : quads)
    for (int e = 0; e < 4; ++e) {
      const Index a = q[e], b = q[(e + 1) % 4];
      ++count[{std::min(a, b), std::max(a, b)}];
    }
  std::map<Index, Index> next;
  for (const Quad& q : quads)
    for (int e = 0; e < 4; ++e) {
      const Index a = q[e], b = q[(e + 1) % 4];
      if (count[{std::min(a, b), std::max(a, b)}] != 1) continue;
      if (next.count(a)) return Status::Failed("graft: the footprint's boundary touches itself at a node");
      next[a] = b;
    }
  if (next.empty()) return Status::Failed("graft: the footprint has no boundary");
  loop.clear();
  Index v = next.begin()->first;
  do {
    loop.push_back(v);
    v = next[v];
  } while (v != loop.front() && loop.size() <= next.size());
  if (loop.size() != next.size())
    return Status::Failed("graft: the footprint is not bounded by one loop (holes are not handled)");
  return Status::Ok();
}


// Moves the loop nodes onto the boundary curves of face f: each CAD vertex of f to its nearest loop
// node, the nodes between two consecutive vertex nodes spread evenly in the parameter of the curve
// joining them. The nodes get vertex and curve owners.
Status snap_loop(Mesh& m, const CadQuery& cad, Index f, const std::vector<Index>& loop) {
  std::vector<Index> curves, verts;
  curves_and_vertices(cad, {f}, curves, verts);
  const std::size_t n = loop.size();
  // A closed curve without vertices (an analytic circle): its start point anchors the loop.
  const bool bare = verts.empty() && curves.size() == 1;
  if ((verts.empty() && !bare) || verts.size() > n / 2)
    return Status::Failed("graft: footprint curves not resolvable by the loop");
  std::vector<Index> at(n, kNone);  // loop position -> CAD vertex (kBare: the bare curve's start)
  constexpr Index kBare = -2;
  const std::vector<Index> anchors = bare ? std::vector<Index>{kBare} : verts;
  for (Index vx : anchors) {
    const Vec3 q = vx == kBare ? cad.eval_curve(curves[0], cad.curve_range(curves[0]).lo).p : cad.vertex_point(vx);
    std::size_t best = 0;
    double bd = 1e300;
    for (std::size_t i = 0; i < n; ++i) {
      const double d = (m.nodes.point(loop[i]) - q).norm();
      if (d < bd) { bd = d; best = i; }
    }
    if (at[best] != kNone) return Status::Failed("graft: two footprint vertices nearest one loop node");
    at[best] = vx;
  }
  std::size_t start = 0;
  while (at[start] == kNone) ++start;
  for (std::size_t k = 0; k < n;) {
    const std::size_t i = (start + k) % n;
    std::size_t len = 1;
    while (at[(i + len) % n] == kNone) ++len;
    const Index va = at[i], vb = at[(i + len) % n];
    if (va == kBare) {
      const double lo = cad.curve_range(curves[0]).lo;
      m.nodes.set_point(loop[i], cad.eval_curve(curves[0], lo).p);
      m.nodes.set_owner(loop[i], {OwnerDim::kCurve, curves[0], lo, 0});
    } else {
      m.nodes.set_point(loop[i], cad.vertex_point(va));
      m.nodes.set_owner(loop[i], {OwnerDim::kVertex, va, 0, 0});
    }
    // The curve from va to vb nearest the middle node of the stretch.
    const Vec3 mid = m.nodes.point(loop[(i + len / 2) % n]);
    Index best = va == kBare ? curves[0] : kNone;
    double bd = 1e300;
    for (Index c : va == kBare ? std::vector<Index>{} : curves) {
      const auto e = cad.vertices_of_curve(c);
      if (!((e[0] == va && e[1] == vb) || (e[0] == vb && e[1] == va))) continue;
      const Projection pr = cad.project_to_curve(c, mid);
      if (pr.ok && pr.distance < bd) { bd = pr.distance; best = c; }
    }
    if (best == kNone) return Status::Failed("graft: no footprint curve joins two consecutive vertices");
    const ParamRange r = cad.curve_range(best);
    const auto e = cad.vertices_of_curve(best);
    double t0 = e[0] == va ? r.lo : r.hi, t1 = e[0] == va ? r.hi : r.lo;
    if (va == vb) {  // a closed curve: the direction from the node a quarter along the stretch
      const Projection q = cad.project_to_curve(best, m.nodes.point(loop[(i + std::max<std::size_t>(1, len / 4)) % n]));
      const bool up = q.ok && q.u - r.lo < r.hi - q.u;
      t0 = up ? r.lo : r.hi;
      t1 = up ? r.hi : r.lo;
    }
    for (std::size_t s = 1; s < len; ++s) {
      const double t = t0 + (t1 - t0) * static_cast<double>(s) / static_cast<double>(len);
      const Index v = loop[(i + s) % n];
      m.nodes.set_point(v, cad.eval_curve(best, t).p);
      m.nodes.set_owner(v, {OwnerDim::kCurve, best, t, 0});
    }
    k += len;
  }
  return Status::Ok();
}


// Laplacian smoothing of the footprint's inner nodes (loop fixed), then each projected onto f.
void smooth_footprint(Mesh& m, const CadQuery& cad, Index f, const std::vector<Quad>& quads,
                      const std::vector<char>& on_loop, int passes) {
  std::map<Index, std::vector<Index>> nbr;
  for (const Quad& q : quads)
    for (int e = 0; e < 4; ++e) {
      nbr[q[e]].push_back(q[(e + 1) % 4]);
      nbr[q[(e + 1) % 4]].push_back(q[e]);
    }
  for (auto& [v, list] : nbr) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  for (int p = 0; p < passes; ++p)
    for (const auto& [v, list] : nbr) {
      if (on_loop[v]) continue;
      Vec3 c = Vec3::Zero();
      for (Index w : list) c += m.nodes.point(w);
      m.nodes.set_point(v, c / static_cast<double>(list.size()));
    }
  for (const auto& [v, list] : nbr) {
    if (on_loop[v]) continue;
    const Projection pr = cad.project_to_face(f, m.nodes.point(v));
    if (!pr.ok) continue;
    m.nodes.set_point(v, pr.p);
    m.nodes.set_owner(v, {OwnerDim::kSurface, f, pr.u, pr.v});
  }
}

struct Target { Index face = kNone; double height = 0.0; };

// The branch face opposite F: planar, normal +n, at the largest height above F's plane.
Target find_target(const CadQuery& cad, Index volume, const Footprint& fp, double tol) {
  Target t;
  for (Index f : cad.faces_of_volume(volume)) {
    if (f == fp.face) continue;
    const std::vector<Vec3> pts = face_samples(cad, f);
    if (pts.empty()) continue;
    const double h = fp.n.dot(pts[0] - fp.o);
    if (h > t.height && face_on_plane(cad, f, fp.o + h * fp.n, fp.n, tol)) t = {f, h};
  }
  return t;
}

// The owner of a swept node at p: on the target face (k = layers) or on the side faces, a vertex
// or curve owner when the column starts on one and such an entity of the branch passes through p.
Owner branch_owner(const CadQuery& cad, Index volume, const std::vector<Index>& side_faces,
                   Index target, bool top, OwnerDim base_dim, const Vec3& p, double tol,
                   Vec3& at, double& dist) {
  at = p;
  dist = 0;
  if (base_dim == OwnerDim::kVertex || base_dim == OwnerDim::kCurve) {
    if (top && base_dim == OwnerDim::kVertex)
      for (Index c : cad.curves_of_face(target))
        for (Index v : cad.vertices_of_curve(c))
          if (v != kNone && (cad.vertex_point(v) - p).norm() <= tol) { at = cad.vertex_point(v); return {OwnerDim::kVertex, v, 0, 0}; }
    std::vector<Index> curves;
    for (Index f : top ? std::vector<Index>{target} : side_faces)
      for (Index c : cad.curves_of_face(f)) curves.push_back(c);
    Projection best;
    best.distance = 1e300;
    for (Index c : curves) {
      const Projection pr = cad.project_to_curve(c, p);
      if (pr.ok && pr.distance < best.distance) { best = pr; best.entity = c; }
    }
    if (best.ok && best.distance <= tol) { at = best.p; dist = best.distance; return {OwnerDim::kCurve, best.entity, best.u, 0}; }
  }
  const Projection pr = top ? cad.project_to_face(target, p) : cad.project_to_faces(side_faces, p);
  if (!pr.ok) { dist = 1e300; return {OwnerDim::kVolume, volume, 0, 0}; }
  at = pr.p;
  dist = pr.distance;
  return {OwnerDim::kSurface, top ? target : pr.entity, pr.u, pr.v};
}

// Sweeps the footprint quads (outward of the trunk) `layers` times along n to the target: new
// nodes and hexes appended to m in block `block`.
void sweep_branch(Mesh& m, const CadQuery& cad, Index volume, const Footprint& fp, const Target& t,
                  const std::vector<Quad>& quads, const std::vector<char>& on_loop, int layers,
                  Index block, double tol, GraftReport& rep) {
  std::vector<Index> side;
  for (Index f : cad.faces_of_volume(volume))
    if (f != fp.face && f != t.face) side.push_back(f);
  std::map<Index, std::vector<Index>> column;
  for (const Quad& q : quads)
    for (Index v : q) column.emplace(v, std::vector<Index>{v});
  for (auto& [v, col] : column) {
    const Vec3 base = m.nodes.point(v);
    for (int k = 1; k <= layers; ++k) {
      const Vec3 p = base + (t.height * k / layers) * fp.n;
      Owner o{OwnerDim::kVolume, volume, 0, 0};
      Vec3 at = p;
      if (k == layers || on_loop[v]) {
        double d = 0;
        o = branch_owner(cad, volume, side, t.face, k == layers, m.nodes.owner_dim[v], p, tol, at, d);
        rep.branch_side_distance = std::max(rep.branch_side_distance, d);
      }
      col.push_back(m.nodes.add(at, o));
    }
  }
  for (const Quad& q : quads)
    for (int k = 0; k < layers; ++k) {
      Hex h;
      for (int c = 0; c < 4; ++c) {
        h[c] = column[q[c]][k];
        h[c + 4] = column[q[c]][k + 1];
      }
      m.hexes.push_back(h);
      m.hex_block.push_back(block);
      ++rep.branch_hexes;
    }
}

// The second sheet of the graft (seed sheet-insertion.txt, "Grafting", step 2): the shrink set is
// pillowed again, so a ring of quads lines the loop from inside and no footprint quad has two
// edges on the footprint's curves (such a quad's angle there is near 180 degrees). `quads` becomes
// the footprint's quads in the new mesh: boundary quads on the plane of shrink-set or new hexes.
Status pillow_inside_loop(Mesh& out, const std::vector<Index>& shrink, const PillowOptions& po,
                          const Footprint& fp, double tol, std::vector<Quad>& quads,
                          GraftReport& rep, const Context& ctx) {
  Mesh two;
  PillowReport pr;
  const Index old_hexes = out.num_hexes();
  const Status s = pillow(out, shrink, po, two, ctx, &pr);
  if (!s.ok()) return s;
  rep.pillow_hexes += pr.pillow_quads;
  // The copies of nodes on the plane (the loop's copies) moved along normals of their walls, so
  // up to rounding off the plane: put them back on it.
  for (std::size_t i = 0; i < pr.copied.size(); ++i) {
    const Vec3 o = out.nodes.point(pr.copied[i]);
    if (std::abs(fp.n.dot(o - fp.o)) > tol) continue;
    const Index c = out.nodes.size() + static_cast<Index>(i);
    const Vec3 p = two.nodes.point(c);
    two.nodes.set_point(c, p - fp.n.dot(p - fp.o) * fp.n);
  }
  std::vector<char> mine(two.num_hexes(), 0);
  for (Index h : shrink) mine[h] = 1;
  for (Index h = old_hexes; h < two.num_hexes(); ++h) mine[h] = 1;
  const BoundaryFaces bf = boundary_faces(build_faces(two.hexes, ctx));
  quads.clear();
  for (std::size_t q = 0; q < bf.quads.size(); ++q) {
    if (!mine[bf.hex[q]]) continue;
    bool on = true;
    for (Index v : bf.quads[q]) on = on && std::abs(fp.n.dot(two.nodes.point(v) - fp.o)) <= tol;
    if (on) quads.push_back(bf.quads[q]);
  }
  out = std::move(two);
  rep.footprint_quads = static_cast<Index>(quads.size());
  return Status::Ok();
}

// Trunk hexes in the shrink set or with a node moved from where the trunk had it.
Index changed_hexes(const Mesh& trunk, const Mesh& out, const std::vector<Index>& shrink) {
  Index n = 0;
  for (Index h = 0; h < trunk.num_hexes(); ++h) {
    bool changed = std::binary_search(shrink.begin(), shrink.end(), h);
    for (int c = 0; c < 8 && !changed; ++c) {
      const Index v = trunk.hexes[h][c];
      changed = out.hexes[h][c] != v || (out.nodes.point(v) - trunk.nodes.point(v)).norm() > 0;
    }
    n += changed;
  }
  return n;
}

}  // namespace

Status graft_branch(const Mesh& trunk, const CadQuery& branch, Index branch_volume,
                    const GraftOptions& opt, Mesh& out, GraftReport* report, const Context& ctx) {
  GraftReport local;
  GraftReport& rep = report ? *report : local;
  rep = {};
  rep.trunk_hexes = trunk.num_hexes();
  if (trunk.num_hexes() == 0 || branch_volume < 0 || branch_volume >= branch.num_volumes())
    return Status::BadInput("graft: empty trunk or no such branch volume");
  const double tol = opt.tolerance * diagonal_of(trunk);
  Mesh m = trunk;
  for (Index v = 0; v < m.nodes.size(); ++v) m.nodes.set_owner(v, {});
  PlanarCad planar(&branch);
  own_flat_boundary(m, planar);
  const BoundaryFaces bf = boundary_faces(build_faces(m.hexes, ctx));
  const Footprint fp = find_footprint(m, bf, planar, branch, branch_volume, tol);
  if (fp.quads.empty())
    return Status::BadInput("graft: no face of the branch lies on a flat part of the trunk boundary over trunk quads");
  rep.footprint_face = fp.face;
  rep.seed_quads = static_cast<Index>(fp.quads.size());
  const Target tg = find_target(branch, branch_volume, fp, tol);
  if (tg.face == kNone) return Status::Failed("graft: the branch has no planar face opposite its footprint");
  rep.target_face = tg.face;
  const std::vector<Index> shrink = shrink_set(m, bf, fp, std::max(1, opt.shrink_layers));
  rep.shrink_hexes = static_cast<Index>(shrink.size());
  PillowOptions po;
  po.at_boundary = false;
  po.smoothing_passes = 0;
  po.offset = opt.pillow_offset;
  PillowReport pr;
  Status s = pillow(m, shrink, po, out, ctx, &pr);
  if (!s.ok()) return s;
  rep.pillow_hexes = pr.pillow_quads;
  std::vector<Quad> quads;  // the shrink set's top quads with the copies, outward of the trunk
  for (Index q : fp.quads) {
    const Index h = bf.hex[q];
    Quad t = bf.quads[q];
    const auto& f = kHexFaces[bf.side[q]];
    for (int c = 0; c < 4; ++c)
      for (int k = 0; k < 4; ++k)
        if (m.hexes[h][f[k]] == t[c]) t[c] = out.hexes[h][f[k]];
    quads.push_back(t);
  }
  rep.footprint_quads = static_cast<Index>(quads.size());
  std::vector<Index> loop;
  if (s = footprint_loop(quads, loop); !s.ok()) return s;
  rep.loop_nodes = static_cast<Index>(loop.size());
  if (s = snap_loop(out, branch, fp.face, loop); !s.ok()) return s;
  if (opt.second_pillow) {
    if (s = pillow_inside_loop(out, shrink, po, fp, tol, quads, rep, ctx); !s.ok()) return s;
  }
  std::vector<char> on_loop(out.nodes.size(), 0);
  for (Index v : loop) on_loop[v] = 1;
  smooth_footprint(out, branch, fp.face, quads, on_loop, opt.smoothing_passes);
  double edge = 0;
  for (const Quad& q : quads)
    for (int e = 0; e < 4; ++e) edge += (out.nodes.point(q[e]) - out.nodes.point(q[(e + 1) % 4])).norm();
  edge /= 4.0 * quads.size();
  const int layers = opt.branch_layers > 0 ? opt.branch_layers : std::max(1, static_cast<int>(std::lround(tg.height / edge)));
  rep.branch_layers = layers;
  Block b;
  for (const Block& o : out.blocks) b.id = std::max(b.id, o.id);
  ++b.id;
  b.name = opt.branch_name;
  b.volume = branch_volume;
  b.scheme = "graft";
  out.blocks.push_back(b);
  sweep_branch(out, branch, branch_volume, fp, tg, quads, on_loop, layers,
               static_cast<Index>(out.blocks.size() - 1), tol, rep);
  if (rep.branch_side_distance > 1e3 * tol)
    return Status::Failed("graft: the branch is not a prism over its footprint (a swept node " +
                          std::to_string(rep.branch_side_distance) + " from its faces)");
  s = improve_hex_mesh(out, &planar, opt.improve, rep.improve, ctx);
  if (s.code == StatusCode::kBadInput || s.code == StatusCode::kInternal) return s;
  drop_planar_owners(out, planar, branch.num_faces());
  const BoundaryFaces ob = boundary_faces(build_faces(out.hexes, ctx));
  out.quads = ob.quads;
  out.quad_face = boundary_cad_faces(out, ob.quads);
  rep.changed_hexes = changed_hexes(trunk, out, shrink);
  const HexQuality hq = hex_quality(out, ctx);
  rep.invalid = static_cast<Index>(hq.invalid);
  if (hq.invalid > 0) return Status::Failed("graft: " + std::to_string(hq.invalid) + " hexes invalid after improvement");
  if (hq.sj.min < opt.improve.target_min_sj)
    return Status::Warning("graft: min scaled Jacobian " + std::to_string(hq.sj.min));
  return Status::Ok();
}

}  // namespace geode
