// Point and derivatives on curves and faces, outward normals and principal curvatures. Every call
// builds its own evaluators, so these const methods are thread-safe.
#include <Eigen/Geometry>
#include <GeomLProp_SLProps.hxx>
#include <gp_Pnt.hxx>
#include <gp_Vec.hxx>

#include <algorithm>
#include <cmath>

#include "geometry/cad_model_impl.h"

namespace geode {

namespace {

Vec3 v3(const gp_Pnt& p) { return {p.X(), p.Y(), p.Z()}; }
Vec3 v3(const gp_Vec& p) { return {p.X(), p.Y(), p.Z()}; }

// A parameter pair nudged a little towards the centre of the face's uv box: used where the surface
// is singular (cone apex, sphere pole) and the normal or curvature is not defined at (u, v) itself.
void nudge(const FaceGeom& g, double& u, double& v) {
  const double cu = 0.5 * (g.umin + g.umax), cv = 0.5 * (g.vmin + g.vmax);
  u += 1e-6 * (cu - u) + 1e-9 * (g.umax - g.umin);
  v += 1e-6 * (cv - v) + 1e-9 * (g.vmax - g.vmin);
}

}  // namespace

CurveEval CadModel::eval_curve(Index curve, double t) const {
  const EdgeGeom& g = impl_->egeom.at(curve);
  CurveEval r{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  if (g.curve.IsNull()) {  // degenerate edge: a point
    const Index v = impl_->curves[curve].vertices[0];
    if (v != kNone) r.p = impl_->vertices[v].point;
    return r;
  }
  gp_Pnt p;
  gp_Vec d1, d2;
  g.curve->D2(t, p, d1, d2);
  r.p = v3(p);
  r.d1 = v3(d1);
  r.d2 = v3(d2);
  return r;
}

FaceEval CadModel::eval_face(Index face, double u, double v) const {
  const FaceGeom& g = impl_->fgeom.at(face);
  gp_Pnt p;
  gp_Vec du, dv, duu, dvv, duv;
  g.surface->D2(u, v, p, du, dv, duu, dvv, duv);
  FaceEval r;
  r.p = v3(p);
  r.du = v3(du);
  r.dv = v3(dv);
  r.duu = v3(duu);
  r.duv = v3(duv);
  r.dvv = v3(dvv);
  Vec3 n = r.du.cross(r.dv);
  const double scale = r.du.squaredNorm() + r.dv.squaredNorm();
  if (n.norm() <= 1e-12 * std::max(scale, 1e-300)) {
    // Singular point (apex, pole): OCCT's local properties use higher derivatives
    // (CSLib::Normal), but their sign is not that of du x dv; take the sign from a point nudged
    // into the face, where du x dv is defined.
    double un = u, vn = v;
    nudge(g, un, vn);
    g.surface->D1(un, vn, p, du, dv);
    n = v3(du).cross(v3(dv));
    GeomLProp_SLProps props(g.surface, u, v, 2, 1e-9);
    if (props.IsNormalDefined()) {
      const gp_Dir d = props.Normal();
      const Vec3 nd(d.X(), d.Y(), d.Z());
      n = nd.dot(n) < 0 ? Vec3(-nd) : nd;
    }
  }
  if (n.norm() > 0) n.normalize();
  r.normal = g.reversed ? Vec3(-n) : n;
  return r;
}

std::array<double, 2> CadModel::face_curvatures(Index face, double u, double v) const {
  const FaceGeom& g = impl_->fgeom.at(face);
  GeomLProp_SLProps props(g.surface, u, v, 2, 1e-9);
  if (!props.IsCurvatureDefined()) {
    nudge(g, u, v);
    props.SetParameters(u, v);
    if (!props.IsCurvatureDefined()) return {0.0, 0.0};
  }
  // OCCT's sign follows the surface's natural normal; the face's orientation flips it.
  const double s = g.reversed ? -1.0 : 1.0;
  double k1 = s * props.MaxCurvature(), k2 = s * props.MinCurvature();
  if (std::abs(k2) > std::abs(k1)) std::swap(k1, k2);
  return {k1, k2};
}

}  // namespace geode
