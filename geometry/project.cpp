// Projection onto bounded curves and trimmed faces. Gmsh's rule (DESIGN.md): start from the
// stored parameters with a local Newton; keep the result when it is a converged, no-worse point
// close to the warm start; otherwise run a global search (OCCT Extrema on the bounded curve /
// surface box, plus curve end points, plus the face's boundary edges) and take the nearest.
// Faces: GeomAPI_ProjectPointOnSurf works on the untrimmed surface (TOOLCHAIN.md), so every
// candidate (u, v) is tested against the trim (Impl::inside_face: a uv polygon, and
// BRepTopAdaptor_FClass2d near the trimming wires).
#include <BRepTopAdaptor_FClass2d.hxx>
#include <BRep_Tool.hxx>
#include <GeomAPI_ProjectPointOnCurve.hxx>
#include <GeomAPI_ProjectPointOnSurf.hxx>
#include <Geom2d_Curve.hxx>
#include <Standard_Failure.hxx>
#include <gp_Pnt2d.hxx>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "geometry/cad_model_impl.h"

namespace geode {

namespace {

Vec3 v3(const gp_Pnt& p) { return {p.X(), p.Y(), p.Z()}; }
Vec3 v3(const gp_Vec& p) { return {p.X(), p.Y(), p.Z()}; }

// Brings a periodic parameter to the representative nearest the centre of [lo, hi].
double wrap(double x, double lo, double hi, double period) {
  const double c = 0.5 * (lo + hi);
  return c + std::remainder(x - c, period);
}

struct CurveParams {
  double lo, hi;
  bool periodic;
  double period;
  double fix(double t) const {
    if (!std::isfinite(t)) t = 0.5 * (lo + hi);
    return periodic ? wrap(t, lo, hi, period) : std::clamp(t, lo, hi);
  }
};

// Rounding of the coordinates near p: the absolute part of the foot tests below. A test relative
// to the distance alone fails whenever p lies on the entity (distance 0: the tangential residual
// is ~1e-16 of the coordinates, never 1e-8 of zero), and the warm start then fell through to the
// global search (the same fault as in mesher/surface/project_near.cpp, found there on
// l_bracket.stp, where 93% of paving's projections went global).
double foot_abs_tol(const Vec3& p) { return 1e-13 * (1.0 + p.norm()); }

// Newton on f(t) = C'(t).(C(t) - p) from t; returns whether it converged.
bool newton_curve(const Geom_Curve& c, const CurveParams& r, const Vec3& p, double& t) {
  const double abs_tol = foot_abs_tol(p);
  for (int it = 0; it < 30; ++it) {
    gp_Pnt q;
    gp_Vec d1, d2;
    c.D2(t, q, d1, d2);
    const Vec3 res = v3(q) - p, c1 = v3(d1), c2 = v3(d2);
    const double f = c1.dot(res);
    double fp = c1.squaredNorm() + c2.dot(res);
    const bool minimum = fp > 0;  // a stationary point with fp <= 0 is a maximum: not accepted
    if (!minimum) fp = c1.squaredNorm();  // not convex here: Gauss-Newton step
    if (fp <= 1e-300) return false;
    const double tn = r.fix(t - f / fp);
    const double moved = std::abs(tn - t) * c1.norm();
    t = tn;
    // Converged only at an orthogonal foot: a point stuck at a clamped end is not one.
    const bool foot = std::abs(f) <= (1e-8 * res.norm() + abs_tol) * c1.norm() + 1e-300;
    if (moved < 1e-12 * (1.0 + res.norm()) || moved < abs_tol) return minimum && foot;
  }
  return false;
}

Projection make_proj(const Vec3& q, const Vec3& p, double u, double v) {
  Projection r;
  r.ok = true;
  r.p = q;
  r.u = u;
  r.v = v;
  r.distance = (q - p).norm();
  return r;
}

void keep_nearest(Projection& best, const Projection& cand) {
  if (cand.ok && (!best.ok || cand.distance < best.distance)) best = cand;
}

struct FaceParams {
  const FaceGeom& g;
  bool pu, pv;
  double per_u, per_v;
  void fix(double& u, double& v) const {
    if (!std::isfinite(u)) u = 0.5 * (g.umin + g.umax);
    if (!std::isfinite(v)) v = 0.5 * (g.vmin + g.vmax);
    u = pu ? wrap(u, g.umin, g.umax, per_u) : std::clamp(u, g.umin, g.umax);
    v = pv ? wrap(v, g.vmin, g.vmax, per_v) : std::clamp(v, g.vmin, g.vmax);
  }
};

// Newton on the gradient of |S(u,v) - p|^2 / 2, Gauss-Newton where the Hessian is not positive
// definite (near poles and apexes du or dv vanish: a small damping keeps the solve regular).
bool newton_face(const FaceParams& fp, const Vec3& p, double& u, double& v) {
  const Geom_Surface& s = *fp.g.surface;
  const double abs_tol = foot_abs_tol(p);
  for (int it = 0; it < 40; ++it) {
    gp_Pnt q;
    gp_Vec su, sv, suu, svv, suv;
    s.D2(u, v, q, su, sv, suu, svv, suv);
    const Vec3 r = v3(q) - p, a = v3(su), b = v3(sv);
    const double gu = a.dot(r), gv = b.dot(r);
    double huu = a.dot(a) + v3(suu).dot(r), huv = a.dot(b) + v3(suv).dot(r),
           hvv = b.dot(b) + v3(svv).dot(r);
    // Where the Hessian is not positive definite we are not near a minimum (a maximum or saddle
    // of the distance, e.g. the far side of a cylinder): step, but never report convergence.
    const bool minimum = huu > 0 && hvv > 0 && huu * hvv - huv * huv > 0;
    if (!minimum) {
      huu = a.dot(a); huv = a.dot(b); hvv = b.dot(b);
    }
    const double damp = 1e-12 * (huu + hvv) + 1e-300;
    huu += damp; hvv += damp;
    const double det = huu * hvv - huv * huv;
    if (!(det > 0)) return false;
    double du = -(hvv * gu - huv * gv) / det, dv = -(huu * gv - huv * gu) / det;
    // Limit a step to half the face's parameter box so a bad start cannot jump across it.
    const double lu = 0.5 * (fp.g.umax - fp.g.umin) + 1e-12, lv = 0.5 * (fp.g.vmax - fp.g.vmin) + 1e-12;
    const double shrink = std::min({1.0, lu / std::max(std::abs(du), 1e-300), lv / std::max(std::abs(dv), 1e-300)});
    du *= shrink; dv *= shrink;
    double un = u + du, vn = v + dv;
    fp.fix(un, vn);
    const double moved = std::abs(un - u) * a.norm() + std::abs(vn - v) * b.norm();
    u = un; v = vn;
    // Converged only at an orthogonal foot: a point stuck on the clamped uv box is not one.
    // At distance ~0 (p on the surface) the Hessian may be singular (an apex): on the surface is
    // a foot whatever the curvature.
    const bool foot = std::abs(gu) <= (1e-8 * r.norm() + abs_tol) * a.norm() + 1e-300 &&
                      std::abs(gv) <= (1e-8 * r.norm() + abs_tol) * b.norm() + 1e-300;
    if (moved < 1e-12 * (1.0 + r.norm()) || moved < abs_tol)
      return foot && (minimum || r.norm() <= abs_tol);
  }
  return false;
}

// Periodic parameters wrap (towards the face's centre), the others are clamped to the face's box.
FaceParams face_params(const FaceGeom& g) {
  const bool pu = g.surface->IsUPeriodic() && g.surface->UPeriod() > 0;
  const bool pv = g.surface->IsVPeriodic() && g.surface->VPeriod() > 0;
  return {g, pu, pv, pu ? g.surface->UPeriod() : 0.0, pv ? g.surface->VPeriod() : 0.0};
}

// OCCT's global searches, one per thread and entity, built once and reused: Extrema_GenExtPS
// evaluates the surface on its sample grid at the first Perform and keeps the grid (Extrema_ExtPC
// its curve samples), so a reused search answers bit for bit as a new one (checked on
// as1_assembly.stp's 192 faces, 40 points each) at half the cost or less. The size field's
// wall-thickness test runs 55,277 global face projections on as1_assembly.stp, 99% of its
// size_sources time (15.2 s CPU before, 8.5 s with the reuse, same sources). Per thread like the face classifiers (index_model.cpp): no search is shared by
// two threads; a cache is dropped when its thread meets another model (uid), and one search is
// dropped (drop) after OCCT threw in it.
template <class Search>
struct SearchCache {
  std::uint64_t model = 0;
  std::vector<std::unique_ptr<Search>> search;
  // The search of entity `id` (of n), built by `init` when absent.
  template <class Init>
  Search& get(const CadModel::Impl& m, Index id, std::size_t n, Init&& init) {
    if (model != m.uid) { search.clear(); model = m.uid; }
    if (search.size() != n) search.resize(n);
    if (!search[id]) {
      auto e = std::make_unique<Search>();
      init(*e);
      search[id] = std::move(e);
    }
    return *search[id];
  }
  void drop(Index id) {
    if (id >= 0 && static_cast<std::size_t>(id) < search.size()) search[id].reset();
  }
};
thread_local SearchCache<GeomAPI_ProjectPointOnSurf> surface_searches;
thread_local SearchCache<GeomAPI_ProjectPointOnCurve> curve_searches;

GeomAPI_ProjectPointOnSurf& surface_search(const CadModel::Impl& m, Index face) {
  const FaceGeom& g = m.fgeom[face];
  return surface_searches.get(m, face, m.fgeom.size(), [&](GeomAPI_ProjectPointOnSurf& e) {
    e.Init(g.surface, g.umin, g.umax, g.vmin, g.vmax);
  });
}

// The p-curves of a face's boundary curves (FaceGeom::face, CadFace::curves order), as
// BRep_Tool::CurveOnSurface gives them; on planes without a stored one it computes one per call.
struct PCurves {
  std::vector<Handle(Geom2d_Curve)> c2;
  std::vector<double> first, last;
};
thread_local SearchCache<PCurves> pcurve_sets;

const PCurves& face_pcurves(const CadModel::Impl& m, Index face) {
  return pcurve_sets.get(m, face, m.fgeom.size(), [&](PCurves& pc) {
    for (Index c : m.faces[face].curves) {
      double f = 0.0, l = 0.0;
      pc.c2.push_back(BRep_Tool::CurveOnSurface(m.egeom[c].edge, m.fgeom[face].face, f, l));
      pc.first.push_back(f);
      pc.last.push_back(l);
    }
  });
}

GeomAPI_ProjectPointOnCurve& curve_search(const CadModel::Impl& m, Index curve) {
  const EdgeGeom& g = m.egeom[curve];
  return curve_searches.get(m, curve, m.egeom.size(), [&](GeomAPI_ProjectPointOnCurve& e) {
    e.Init(g.curve, g.first, g.last);
  });
}

}  // namespace

// Newton from t; `accepted` when it converged to a point no farther than the start and within a
// quarter of the curve's length of it (the warm start of project_to_curve).
Projection CadModel::warm_curve(Index curve, const Vec3& p, double t0, bool& accepted) const {
  const EdgeGeom& g = impl_->egeom.at(curve);
  const ParamRange pr = curve_range(curve);
  const CurveParams r{g.first, g.last, pr.periodic, pr.period};
  auto at = [&](double t) { return make_proj(v3(g.curve->Value(t)), p, t, 0); };
  double t = r.fix(t0);
  const Projection start = at(t);
  const bool conv = newton_curve(*g.curve, r, p, t);
  const Projection warm = at(t);
  const double len = impl_->curves[curve].length;
  accepted = conv && warm.distance <= start.distance * (1 + 1e-12) + 1e-15 &&
             (warm.p - start.p).norm() <= 0.25 * len;
  return warm;
}

Projection CadModel::project_to_curve_local(Index curve, const Vec3& p, double t) const {
  if (impl_->egeom.at(curve).curve.IsNull()) return project_to_curve(curve, p, t);
  bool accepted = false;
  const Projection w = warm_curve(curve, p, t, accepted);
  return accepted ? w : Projection{};
}

std::uint64_t CadModel::global_projections() const {
  return impl_->global_projections.load(std::memory_order_relaxed);
}

Projection CadModel::project_to_curve(Index curve, const Vec3& p, std::optional<double> t_hint) const {
  const EdgeGeom& g = impl_->egeom.at(curve);
  const ParamRange pr = curve_range(curve);
  if (g.curve.IsNull()) {  // degenerate edge: its vertex
    const Index v = impl_->curves[curve].vertices[0];
    return make_proj(v == kNone ? Vec3::Zero() : impl_->vertices[v].point, p, 0.5 * (g.first + g.last), 0);
  }
  const CurveParams r{g.first, g.last, pr.periodic, pr.period};
  auto at = [&](double t) { return make_proj(v3(g.curve->Value(t)), p, t, 0); };
  Projection best;
  if (t_hint) {
    bool accepted = false;
    best = warm_curve(curve, p, *t_hint, accepted);
    if (accepted) return best;
  }
  impl_->global_projections.fetch_add(1, std::memory_order_relaxed);
  try {
    GeomAPI_ProjectPointOnCurve& ext = curve_search(*impl_, curve);
    ext.Perform(gp_Pnt(p.x(), p.y(), p.z()));
    for (int i = 1; i <= ext.NbPoints(); ++i) keep_nearest(best, at(ext.Parameter(i)));
  } catch (const Standard_Failure&) {
    // Extrema failed on this curve: the end points and the warm result still stand.
    curve_searches.drop(curve);
  }
  keep_nearest(best, at(g.first));
  keep_nearest(best, at(g.last));
  // Polish the global candidate with Newton (Extrema's default tolerance is loose on splines).
  double t = best.u;
  if (newton_curve(*g.curve, r, p, t)) keep_nearest(best, at(t));
  return best;
}

// Newton from uv; not ok when it ends outside the trim, `accepted` when it also converged to a
// point no farther than the start and within a quarter of the face's diagonal of it (the warm start
// of project_to_face).
Projection CadModel::warm_face(Index face, const Vec3& p, const std::array<double, 2>& uv,
                               bool& accepted) const {
  const FaceGeom& g = impl_->fgeom.at(face);
  const FaceParams fp = face_params(g);
  auto at = [&](double u, double v) { return make_proj(v3(g.surface->Value(u, v)), p, u, v); };
  double u = uv[0], v = uv[1];
  fp.fix(u, v);
  const Projection start = at(u, v);
  const bool conv = newton_face(fp, p, u, v);
  accepted = false;
  if (!impl_->inside_face(face, u, v)) return Projection{};
  const Projection warm = at(u, v);
  accepted = conv && warm.distance <= start.distance * (1 + 1e-12) + 1e-15 &&
             (warm.p - start.p).norm() <= 0.25 * g.diag;
  return warm;
}

Projection CadModel::project_to_face_local(Index face, const Vec3& p,
                                           const std::array<double, 2>& uv) const {
  bool accepted = false;
  const Projection w = warm_face(face, p, uv, accepted);
  return accepted ? w : Projection{};
}

Projection CadModel::project_to_face(Index face, const Vec3& p,
                                     std::optional<std::array<double, 2>> uv_hint) const {
  const FaceGeom& g = impl_->fgeom.at(face);
  const FaceParams fp = face_params(g);
  auto inside = [&](double u, double v) { return impl_->inside_face(face, u, v); };
  auto at = [&](double u, double v) { return make_proj(v3(g.surface->Value(u, v)), p, u, v); };
  Projection best;
  if (uv_hint) {
    bool accepted = false;
    best = warm_face(face, p, *uv_hint, accepted);
    if (accepted) return best;
  }
  // Global: every orthogonal foot on the surface's uv box that lies inside the trim...
  impl_->global_projections.fetch_add(1, std::memory_order_relaxed);
  try {
    GeomAPI_ProjectPointOnSurf& ext = surface_search(*impl_, face);
    ext.Perform(gp_Pnt(p.x(), p.y(), p.z()));
    for (int i = 1; i <= ext.NbPoints(); ++i) {
      double u, v;
      ext.Parameters(i, u, v);
      fp.fix(u, v);
      const Projection raw = at(u, v);
      // A candidate no nearer than the best so far is never kept: only its polished point could
      // be, and the trim tests (BRepTopAdaptor_FClass2d near the wires) are left out unless that
      // one is nearer. The same result as testing every candidate.
      if (best.ok && raw.distance >= best.distance) {
        double pu = u, pv = v;
        if (!newton_face(fp, p, pu, pv)) continue;
        const Projection polished = at(pu, pv);
        if (polished.distance >= best.distance || !inside(u, v)) continue;
        if (inside(pu, pv)) keep_nearest(best, polished);
        continue;
      }
      if (!inside(u, v)) continue;
      keep_nearest(best, raw);
      // Polish (Extrema's tolerance is loose on splines); keep only a converged, inside point.
      if (newton_face(fp, p, u, v) && inside(u, v)) keep_nearest(best, at(u, v));
    }
  } catch (const Standard_Failure&) {
    // Extrema failed: the boundary and the warm result still stand.
    surface_searches.drop(face);
  }
  // ... and the nearest point of the face's boundary edges, mapped to (u, v) by their p-curves.
  const std::vector<Index>& curves = impl_->faces[face].curves;
  const PCurves& pcs = face_pcurves(*impl_, face);
  for (std::size_t k = 0; k < curves.size(); ++k) {
    Projection pc = project_to_curve(curves[k], p);
    if (!pc.ok) continue;
    const Handle(Geom2d_Curve)& c2 = pcs.c2[k];
    const double f = pcs.first[k], l = pcs.last[k];
    if (c2.IsNull()) continue;
    const gp_Pnt2d uv = c2->Value(std::clamp(pc.u, std::min(f, l), std::max(f, l)));
    double u = uv.X(), v = uv.Y();
    fp.fix(u, v);
    // The surface point at the p-curve's (u, v), not the 3D curve's point: they differ by the
    // edge's tolerance, and a face-owned node must lie on the face at its parameters.
    keep_nearest(best, at(u, v));
  }
  return best;
}

}  // namespace geode
