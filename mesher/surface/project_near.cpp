#include "mesher/surface/project_near.h"

#include <algorithm>
#include <cmath>

namespace geode::surface {
namespace {

// Newton on the gradient of |S(u,v) - p|^2 / 2 (Gauss-Newton where the Hessian is not positive
// definite, e.g. near an apex where du vanishes). True at an orthogonal foot that is a minimum of
// the distance. The foot test is made at the current iterate, before a step, with a tangential
// tolerance that has an absolute part (1e-13 of the coordinates' magnitude): the regularised
// solve leaves a residual of ~1e-12 of the step, and a test relative to the distance alone failed
// every time the target lay on the surface (a plane: distance 0), sending 93% of the projections
// of paving on l_bracket.stp face 1 to the global search (measured).
enum class Newton { kFoot, kOutside, kFailed };

// One undamped Newton step from an accepted foot, kept when it is no farther from p: the foot test
// accepts a tangential residual of ~1e-13 of the coordinates, and the step takes it to rounding,
// so that the same point in two parameterizations (a stretched u) projects the same way.
void polish(const CadQuery& cad, Index face, const std::array<ParamRange, 2>& r, const Vec3& p,
            const FaceEval& e, double rn, double& u, double& v) {
  const Vec3 res = e.p - p;
  const double gu = e.du.dot(res), gv = e.dv.dot(res);
  const double huu = e.du.squaredNorm() + e.duu.dot(res), huv = e.du.dot(e.dv) + e.duv.dot(res),
               hvv = e.dv.squaredNorm() + e.dvv.dot(res);
  const double det = huu * hvv - huv * huv;
  if (!(det > 0) || !(huu > 0)) return;
  double un = u - (hvv * gu - huv * gv) / det, vn = v - (huu * gv - huv * gu) / det;
  if (!r[0].periodic) un = std::clamp(un, r[0].lo, r[0].hi);
  if (!r[1].periodic) vn = std::clamp(vn, r[1].lo, r[1].hi);
  if (!std::isfinite(un) || !std::isfinite(vn)) return;
  if ((cad.eval_face(face, un, vn).p - p).norm() <= rn) { u = un; v = vn; }
}

Newton newton(const CadQuery& cad, Index face, const std::array<ParamRange, 2>& r, const Vec3& p,
              const ProjectNearOptions& opt, double& u, double& v, double& start) {
  const double lu = opt.max_step * (r[0].hi - r[0].lo) + 1e-300;
  const double lv = opt.max_step * (r[1].hi - r[1].lo) + 1e-300;
  const double abs_tol = 1e-13 * (1.0 + p.norm());
  for (int it = 0; it <= opt.max_iterations; ++it) {
    const FaceEval e = cad.eval_face(face, u, v);
    const Vec3 res = e.p - p;
    const double rn = res.norm();
    if (it == 0) start = rn;
    const double gu = e.du.dot(res), gv = e.dv.dot(res);
    double huu = e.du.squaredNorm() + e.duu.dot(res), huv = e.du.dot(e.dv) + e.duv.dot(res),
           hvv = e.dv.squaredNorm() + e.dvv.dot(res);
    const bool minimum = huu > 0 && hvv > 0 && huu * hvv - huv * huv > 0;
    const bool foot = std::abs(gu) <= (1e-7 * rn + abs_tol) * e.du.norm() + 1e-300 &&
                      std::abs(gv) <= (1e-7 * rn + abs_tol) * e.dv.norm() + 1e-300;
    if (foot && (minimum || rn <= abs_tol)) {
      polish(cad, face, r, p, e, rn, u, v);
      return Newton::kFoot;
    }
    if (it == opt.max_iterations) break;
    if (!minimum) {
      huu = e.du.squaredNorm(); huv = e.du.dot(e.dv); hvv = e.dv.squaredNorm();
    }
    const double damp = 1e-12 * (huu + hvv) + 1e-300;
    huu += damp; hvv += damp;
    const double det = huu * hvv - huv * huv;
    if (!(det > 0)) return Newton::kFailed;
    double du = -(hvv * gu - huv * gv) / det, dv = -(huu * gv - huv * gu) / det;
    const double shrink = std::min({1.0, lu / std::max(std::abs(du), 1e-300),
                                    lv / std::max(std::abs(dv), 1e-300)});
    du *= shrink; dv *= shrink;
    double un = u + du, vn = v + dv;
    if (!r[0].periodic) un = std::clamp(un, r[0].lo, r[0].hi);
    if (!r[1].periodic) vn = std::clamp(vn, r[1].lo, r[1].hi);
    if (!std::isfinite(un) || !std::isfinite(vn)) return Newton::kFailed;
    const double moved = std::abs(un - u) * e.du.norm() + std::abs(vn - v) * e.dv.norm();
    const bool on_box = (!r[0].periodic && (un == r[0].lo || un == r[0].hi)) ||
                        (!r[1].periodic && (vn == r[1].lo || vn == r[1].hi));
    u = un; v = vn;
    // Stalled on the face's (u,v) box, pushed outwards: the target's foot is outside the box, so
    // no point of the face is near it (the global search would only find the boundary).
    if (moved < 1e-14 * (1.0 + p.norm())) return on_box ? Newton::kOutside : Newton::kFailed;
  }
  return Newton::kFailed;
}

// The representative of a periodic parameter nearest `near`.
double unwrap(double x, double near, const ParamRange& r) {
  return r.periodic ? near + std::remainder(x - near, r.period) : x;
}

}  // namespace

Projection project_near(const CadQuery& cad, Index face, const std::array<ParamRange, 2>& range,
                        const Vec3& target, const std::array<double, 2>& uv_hint,
                        const ProjectNearOptions& opt) {
  double u = uv_hint[0], v = uv_hint[1], start = 0;
  const Newton res = std::isfinite(u) && std::isfinite(v)
                        ? newton(cad, face, range, target, opt, u, v, start)
                        : Newton::kFailed;
  if (res == Newton::kOutside && opt.outside_fails) return Projection{};
  if (res == Newton::kFoot) {
    Projection pr;
    pr.ok = true;
    pr.p = cad.eval_face(face, u, v).p;
    pr.u = u;
    pr.v = v;
    pr.distance = (pr.p - target).norm();
    pr.entity = face;
    // Gmsh's rule: the warm result is kept only when it is no worse than the start.
    if (pr.distance <= start * (1 + 1e-12) + 1e-15) return pr;
  }
  Projection pr = cad.project_to_face(face, target, uv_hint);
  if (pr.ok) {
    pr.u = unwrap(pr.u, uv_hint[0], range[0]);
    pr.v = unwrap(pr.v, uv_hint[1], range[1]);
  }
  return pr;
}

}  // namespace geode::surface
