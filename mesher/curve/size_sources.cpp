#include "mesher/curve/size_sources.h"

#include <Eigen/Geometry>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>

namespace geode {

namespace {

constexpr double kPi = 3.14159265358979323846;
// Facing test of proximity (cosine): the direction to the other side must be within about 37
// degrees of the normal (faces) or at least 37 degrees away from the tangent (curves), so that
// corners where two entities meet do not count as thin.
constexpr double kFacingCos = 0.8;

struct FaceSample {
  Vec3 p, n;
  double h;
};

struct FaceSamples {
  std::vector<FaceSample> s;
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  Vec3 mean_normal = Vec3::Zero();
  double cone = kPi;  // half-angle of the normal cone (radians)
};

double dist_point_segment(const Vec3& p, const Vec3& a, const Vec3& b, Vec3* foot) {
  const Vec3 ab = b - a;
  const double l2 = ab.squaredNorm();
  const double s = l2 > 0.0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  *foot = a + s * ab;
  return (p - *foot).norm();
}

double box_gap(const Vec3& alo, const Vec3& ahi, const Vec3& blo, const Vec3& bhi) {
  return (alo - bhi).cwiseMax(blo - ahi).cwiseMax(Vec3::Zero()).norm();
}

template <class F>
void parallel(const Context& ctx, Index n, F&& f) {
  tbb::task_arena arena(std::max(1, ctx.threads));
  arena.execute([&] { tbb::parallel_for(Index(0), n, [&](Index i) { f(i); }); });
}

// Adaptive polyline: split until each segment is below H/2 and turns by less than half the
// curvature angle (so the curvature samples are dense where the size is small).
CurvePolyline initial_polyline(const CadQuery& cad, Index c, double H, double angle, int cap) {
  CurvePolyline pl;
  const ParamRange r = cad.curve_range(c);
  struct S { double t; CurveEval e; };
  auto ev = [&](double t) { return S{t, cad.eval_curve(c, t)}; };
  std::vector<S> pts;
  const int n0 = 8;
  for (int k = 0; k <= n0; ++k) pts.push_back(ev(r.lo + (r.hi - r.lo) * k / n0));
  double len = 0.0;
  for (int k = 0; k < n0; ++k) len += (pts[k + 1].e.p - pts[k].e.p).norm();
  double dmax = 0.0;
  for (auto& s : pts) dmax = std::max(dmax, s.e.d1.norm());
  if (len <= 1e-12 * (1.0 + pts[0].e.p.norm()) && dmax * (r.hi - r.lo) <= 1e-12 * (1.0 + len)) {
    pl.degenerate = true;
  }
  const double max_turn = angle > 0.0 ? 0.5 * angle : kPi / 8;
  for (int pass = 0; pass < 16 && !pl.degenerate && static_cast<int>(pts.size()) < cap; ++pass) {
    std::vector<S> next{pts[0]};
    bool split = false;
    for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
      const S& a = pts[k];
      const S& b = pts[k + 1];
      const double chord = (b.e.p - a.e.p).norm();
      const double na = a.e.d1.norm(), nb = b.e.d1.norm();
      const double cosang = na > 0 && nb > 0 ? a.e.d1.dot(b.e.d1) / (na * nb) : 1.0;
      const bool turn = std::acos(std::clamp(cosang, -1.0, 1.0)) > max_turn;
      if ((chord > 0.5 * H || turn) && static_cast<int>(pts.size() + next.size()) < cap) {
        next.push_back(ev(0.5 * (a.t + b.t)));
        split = true;
      }
      next.push_back(b);
    }
    pts.swap(next);
    if (!split) break;
  }
  for (const S& s : pts) {
    pl.t.push_back(s.t);
    pl.p.push_back(s.e.p);
    const double n = s.e.d1.norm();
    pl.tangent.push_back(n > 0 ? Vec3(s.e.d1 / n) : Vec3::Zero());
    pl.h.push_back(pl.degenerate ? H : curve_curvature_size(s.e, angle, H));
  }
  pl.lo = pl.hi = pl.p[0];
  for (const Vec3& p : pl.p) { pl.lo = pl.lo.cwiseMin(p); pl.hi = pl.hi.cwiseMax(p); }
  return pl;
}

// End points of a curve (its start point only when closed): curves touching there are adjacent.
std::vector<Vec3> end_points(const CadQuery& cad, Index c, const CurvePolyline& pl) {
  const auto v = cad.vertices_of_curve(c);
  if (v[0] == kNone && v[1] == kNone) return {pl.p.front()};
  return {pl.p.front(), pl.p.back()};
}

// Per face, its curve ids sorted and unique (a seam curve appears once).
std::vector<std::vector<Index>> face_curve_sets(const CadQuery& cad) {
  std::vector<std::vector<Index>> out(cad.num_faces());
  for (Index f = 0; f < cad.num_faces(); ++f) {
    out[f] = cad.curves_of_face(f);
    std::sort(out[f].begin(), out[f].end());
    out[f].erase(std::unique(out[f].begin(), out[f].end()), out[f].end());
  }
  return out;
}

struct CurveTopo {
  const std::vector<std::vector<Index>>* face_curves = nullptr;  // face_curve_sets
  std::vector<std::vector<Vec3>> ends;          // per curve
  double tol = 0.0;
};

bool adjacent(const CadQuery& cad, const CurveTopo& topo, Index a, Index b) {
  const auto va = cad.vertices_of_curve(a), vb = cad.vertices_of_curve(b);
  for (Index x : va)
    for (Index y : vb)
      if (x != kNone && x == y) return true;
  for (const Vec3& p : topo.ends[a])
    for (const Vec3& q : topo.ends[b])
      if ((p - q).norm() <= topo.tol) return true;
  return false;
}

// Narrow faces: distance from a sample of curve `a` to the non-adjacent curves of its faces.
double narrow_size(const CadQuery& cad, const std::vector<CurvePolyline>& pls,
                   const CurveTopo& topo, Index a, std::size_t i, double r_max, int across) {
  const Vec3& p = pls[a].p[i];
  const Vec3& tan = pls[a].tangent[i];
  double best = r_max;
  for (Index f : cad.faces_of_curve(a)) {
    for (Index b : (*topo.face_curves)[f]) {
      const CurvePolyline& pb = pls[b];
      if (b == a || pb.degenerate || pb.p.size() < 2) continue;
      if (box_gap(p, p, pb.lo, pb.hi) >= best || adjacent(cad, topo, a, b)) continue;
      for (std::size_t k = 0; k + 1 < pb.p.size(); ++k) {
        Vec3 foot;
        const double d = dist_point_segment(p, pb.p[k], pb.p[k + 1], &foot);
        if (d >= best || d <= 0.0) continue;
        if (std::abs((foot - p).dot(tan)) > kFacingCos * d) continue;
        best = d;
      }
    }
  }
  return best / across;
}

void curve_sources(const CadQuery& cad, const SizeOptions& opt, double H, double tol,
                   const std::vector<std::vector<Index>>& face_curves, const Context& ctx,
                   std::vector<CurvePolyline>& pls) {
  const Index nc = cad.num_curves();
  const double angle = opt.max_angle_deg * kPi / 180.0;
  pls.assign(nc, {});
  parallel(ctx, nc, [&](Index c) {
    pls[c] = initial_polyline(cad, c, H, angle, opt.max_curve_samples);
  });
  if (opt.min_across <= 0) return;
  CurveTopo topo;
  topo.tol = tol;
  topo.face_curves = &face_curves;
  topo.ends.resize(nc);
  for (Index c = 0; c < nc; ++c) topo.ends[c] = end_points(cad, c, pls[c]);
  const double r_max = opt.min_across * H;
  // Two passes: proximity at the samples, then split segments longer than the size found at
  // their ends (so that the sources are dense where the size is small) and evaluate again.
  for (int pass = 0; pass < 3; ++pass) {
    parallel(ctx, nc, [&](Index a) {
      CurvePolyline& pl = pls[a];
      if (pl.degenerate) return;
      for (std::size_t i = 0; i < pl.p.size(); ++i)
        pl.h[i] = std::min(pl.h[i], narrow_size(cad, pls, topo, a, i, r_max, opt.min_across));
    });
    if (pass == 2) break;
    bool any = false;
    for (Index a = 0; a < nc; ++a) {
      CurvePolyline& pl = pls[a];
      if (pl.degenerate) continue;
      CurvePolyline next;
      next.lo = pl.lo; next.hi = pl.hi;
      for (std::size_t k = 0; k < pl.p.size(); ++k) {
        next.t.push_back(pl.t[k]); next.p.push_back(pl.p[k]);
        next.tangent.push_back(pl.tangent[k]); next.h.push_back(pl.h[k]);
        if (k + 1 == pl.p.size()) break;
        const double seg = (pl.p[k + 1] - pl.p[k]).norm();
        // Never denser than the floor: the field is clamped there anyway.
        const double hs = std::max(std::min(pl.h[k], pl.h[k + 1]), H * opt.min_size_ratio);
        int m = hs < H ? static_cast<int>(std::ceil(seg / hs)) : 1;
        m = std::min(m, std::max(1, opt.max_curve_samples / static_cast<int>(pl.p.size())));
        for (int j = 1; j < m; ++j) {
          const double t = pl.t[k] + (pl.t[k + 1] - pl.t[k]) * j / m;
          const CurveEval e = cad.eval_curve(a, t);
          const double n = e.d1.norm();
          next.t.push_back(t); next.p.push_back(e.p);
          next.tangent.push_back(n > 0 ? Vec3(e.d1 / n) : Vec3::Zero());
          next.h.push_back(curve_curvature_size(e, angle, H));
          any = true;
        }
      }
      pl = std::move(next);
    }
    if (!any) break;
  }
}

FaceSamples sample_face(const CadQuery& cad, Index f, const SizeOptions& opt, double H,
                        double tol) {
  FaceSamples out;
  const auto rg = cad.face_range(f);
  const int n = std::max(2, opt.face_samples);
  const double angle = opt.max_angle_deg * kPi / 180.0;
  Vec3 nsum = Vec3::Zero();
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double u = rg[0].lo + (rg[0].hi - rg[0].lo) * i / (n - 1);
      const double v = rg[1].lo + (rg[1].hi - rg[1].lo) * j / (n - 1);
      const FaceEval e = cad.eval_face(f, u, v);
      // Keep only samples inside the trimmed face: the trimmed projection must not move them.
      const Projection pr = cad.project_to_face(f, e.p, std::array<double, 2>{u, v});
      if (!pr.ok || pr.distance > tol) continue;
      FaceSample s{e.p, e.normal, H};
      // No curvature at a singular point of the parameterization (cone apex, sphere pole): the
      // normal curvature of a cone grows without bound towards its apex, which would pull the size
      // down to the floor there (cone.brep got a 0.3 mm first seam interval at H = 5.4), while the
      // apex is a point that paving fans around (pave_apex.h), not a curve to resolve.
      const double scale = std::max(e.du.squaredNorm(), e.dv.squaredNorm());
      const bool singular = !(e.du.cross(e.dv).norm() > 1e-6 * scale);
      if (angle > 0.0 && !singular) {
        const auto k = cad.face_curvatures(f, u, v);
        const double kmax = std::max(std::abs(k[0]), std::abs(k[1]));
        if (kmax > 0.0 && std::isfinite(kmax)) s.h = std::min(H, angle / kmax);
      }
      out.s.push_back(s);
      out.lo = out.lo.cwiseMin(s.p);
      out.hi = out.hi.cwiseMax(s.p);
      nsum += s.n;
    }
  }
  if (out.s.empty()) return out;
  out.mean_normal = nsum.norm() > 1e-12 ? Vec3(nsum.normalized()) : Vec3::Zero();
  double cone = 0.0;
  for (const FaceSample& s : out.s)
    cone = std::max(cone, out.mean_normal.isZero() ? kPi
                                                   : std::acos(std::clamp(s.n.dot(out.mean_normal), -1.0, 1.0)));
  out.cone = cone;
  return out;
}

// Could face g hold a point whose normal is (anti)parallel to n within the facing angle?
bool cone_facing(const FaceSamples& g, const Vec3& n) {
  if (g.mean_normal.isZero()) return true;
  const double a = std::acos(std::clamp(std::abs(g.mean_normal.dot(n)), 0.0, 1.0));
  return a - g.cone <= std::acos(kFacingCos);
}

// Wall thickness at a face sample: the distance to a facing face of the same volume.
// A sample on a curve that f shares with g (the face samples include the boundary of the
// parameter box) lies on g: its distance to g is zero up to round-off (7.6e-12 on
// sg1_revolved.stp's cone at the r = 40 cylinder, 6.4e-13 at the r = 20 one), and the direction
// to that foot is noise, so it is no wall. Where f and g meet nearly tangentially (that cone and
// cylinder, 16 degrees; a fillet) the noise passed the facing tests and the size fell to the floor
// along the shared circle: ~10 rings of quads 11.4 around by 0.34 along. Distances at or below
// `contact` (model units) are such contacts and are skipped.
//
// Nor is a face g within r_max (= min_across x H) of a curve it shares with f: there f and g form
// a wedge whose thinness is its opening angle, not a thickness (narrow_size skips adjacent curves
// for the same reason). Refining towards the edge cannot open the angle, and at a tangent (cusp)
// edge it makes it worse: gmsh_part.step's faces 12 and 22 meet along curve 43 at 0.15 degrees,
// and a quad with its corner at the tip of face 18, sides d long, has SJ <= sin(chord angle) =
// 0.073 at d = 6 but 0.026 at d = 2. Sized as a wall, curve 58 got nodes 0.15 apart at the tip
// against 2.9 on curve 40 across the sliver: needle quads of SJ 0.02. Beyond r_max from the edge a
// thin part is a wall again (a lens's middle, a blade's body).
bool near_shared_curve(const CadQuery& cad, const std::vector<Index>& a,
                       const std::vector<Index>& b, const Vec3& p, double r) {
  for (std::size_t i = 0, j = 0; i < a.size() && j < b.size();) {
    if (a[i] == b[j]) {
      const Projection pr = cad.project_to_curve(a[i], p);
      if (pr.ok && pr.distance < r) return true;
      ++i;
      ++j;
    } else if (a[i] < b[j]) {
      ++i;
    } else {
      ++j;
    }
  }
  return false;
}

double thickness_size(const CadQuery& cad, const std::vector<FaceSamples>& fs,
                      const std::vector<std::vector<Index>>& face_curves,
                      const std::vector<Index>& faces, Index f, const FaceSample& s, double r_max,
                      int across, double contact) {
  double best = r_max;
  for (Index g : faces) {
    if (g == f || fs[g].s.empty()) continue;
    if (box_gap(s.p, s.p, fs[g].lo, fs[g].hi) >= best || !cone_facing(fs[g], s.n)) continue;
    const Projection pr = cad.project_to_face(g, s.p);
    if (!pr.ok || pr.distance >= best || pr.distance <= contact) continue;
    const Vec3 w = (pr.p - s.p) / pr.distance;
    if (std::abs(w.dot(s.n)) < kFacingCos) continue;
    const Vec3 ng = cad.eval_face(g, pr.u, pr.v).normal;
    if (std::abs(ng.dot(s.n)) < kFacingCos) continue;
    if (near_shared_curve(cad, face_curves[f], face_curves[g], s.p, r_max)) continue;
    best = pr.distance;
  }
  return best / across;
}

}  // namespace

double curve_curvature_size(const CurveEval& e, double angle, double H) {
  const double n = e.d1.norm();
  if (angle <= 0.0 || n <= 0.0) return H;
  const double k = e.d1.cross(e.d2).norm() / (n * n * n);
  if (!(k > 0.0) || !std::isfinite(k)) return H;
  return std::min(H, angle / k);
}

Status size_sources(const CadQuery& cad, const SizeOptions& opt, double H, SizeSources& out,
                    const Context& ctx) {
  out = {};
  // Model extent from vertices and a few curve points, for the tolerances.
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (Index v = 0; v < cad.num_vertices(); ++v) {
    lo = lo.cwiseMin(cad.vertex_point(v));
    hi = hi.cwiseMax(cad.vertex_point(v));
  }
  for (Index c = 0; c < cad.num_curves(); ++c) {
    const ParamRange r = cad.curve_range(c);
    for (int k = 0; k <= 4; ++k) {
      const Vec3 p = cad.eval_curve(c, r.lo + (r.hi - r.lo) * k / 4).p;
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  const double diag = lo.x() <= hi.x() ? (hi - lo).norm() : 1.0;
  const double tol = 1e-7 * std::max(diag, 1e-300);

  const double h_min = H * std::clamp(opt.min_size_ratio, 0.0, 1.0);
  out.floor = std::min(h_min, opt.curve_curvature_floor * diag);
  const double angle = opt.max_angle_deg * kPi / 180.0;
  std::vector<CurvePolyline> pls;
  // Per face its curves, for the narrow-face and the wedge tests (min_across > 0 only).
  const std::vector<std::vector<Index>> face_curves =
      opt.min_across > 0 ? face_curve_sets(cad) : std::vector<std::vector<Index>>{};
  curve_sources(cad, opt, H, tol, face_curves, ctx, pls);
  for (Index c = 0; c < static_cast<Index>(pls.size()); ++c) {
    const CurvePolyline& pl = pls[c];
    for (std::size_t i = 0; i < pl.p.size(); ++i) {
      if (!(pl.h[i] < H)) continue;
      double h = std::max(pl.h[i], h_min);
      // Below the floor only the curvature (SizeOptions::curve_curvature_floor).
      if (pl.h[i] < h_min)
        h = std::min(h, std::max(curve_curvature_size(cad.eval_curve(c, pl.t[i]), angle, H),
                                 out.floor));
      out.points.push_back(pl.p[i]);
      out.sizes.push_back(h);
    }
  }
  if (ctx.stop()) return Status::Failed("size field: cancelled");

  const Index nf = cad.num_faces();
  std::vector<FaceSamples> fs(nf);
  parallel(ctx, nf, [&](Index f) { fs[f] = sample_face(cad, f, opt, H, 10 * tol); });
  if (opt.min_across > 0) {
    const double r_max = opt.min_across * H;
    for (Index vol = 0; vol < cad.num_volumes(); ++vol) {
      const std::vector<Index> faces = cad.faces_of_volume(vol);
      for (Index f : faces) {
        parallel(ctx, static_cast<Index>(fs[f].s.size()), [&](Index i) {
          FaceSample& s = fs[f].s[i];
          s.h = std::min(s.h, thickness_size(cad, fs, face_curves, faces, f, s, r_max,
                                             opt.min_across, 10 * tol));
        });
      }
    }
  }
  for (const FaceSamples& f : fs)
    for (const FaceSample& s : f.s)
      if (s.h < H) { out.points.push_back(s.p); out.sizes.push_back(std::max(s.h, h_min)); }
  return Status::Ok();
}

}  // namespace geode
