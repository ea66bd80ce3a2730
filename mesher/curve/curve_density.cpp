#include "mesher/curve/curve_density.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace geode {

namespace {

struct Integrand {
  double f = 0.0;    // |C'| / h
  double ds = 0.0;   // |C'|
  double dk = 0.0;   // curvature |C'| = |C' x C''| / |C'|^2
};

Integrand integrand(const CadQuery& cad, Index c, const SizeFn& size, double t) {
  const CurveEval e = cad.eval_curve(c, t);
  Integrand r;
  r.ds = e.d1.norm();
  const double h = size(e.p);
  r.f = h > 0.0 ? r.ds / h : 0.0;
  r.dk = r.ds > 0.0 ? e.d1.cross(e.d2).norm() / (r.ds * r.ds) : 0.0;
  return r;
}

struct Seg {
  double a, b;
  Integrand fa, fm, fb;
};

double simpson(double a, double b, double fa, double fm, double fb) {
  return (b - a) / 6.0 * (fa + 4.0 * fm + fb);
}

// Adaptive Simpson on [a, b], emitting leaves in order.
void refine(const CadQuery& cad, Index c, const SizeFn& size, const DensityOptions& opt,
            const Seg& s, int depth, CurveDensity& out) {
  const double m = 0.5 * (s.a + s.b);
  const Integrand fl = integrand(cad, c, size, 0.5 * (s.a + m));
  const Integrand fr = integrand(cad, c, size, 0.5 * (m + s.b));
  const double whole = simpson(s.a, s.b, s.fa.f, s.fm.f, s.fb.f);
  const double left = simpson(s.a, m, s.fa.f, fl.f, s.fm.f);
  const double right = simpson(m, s.b, s.fm.f, fr.f, s.fb.f);
  const double lw = simpson(s.a, s.b, s.fa.ds, s.fm.ds, s.fb.ds);
  const double ll = simpson(s.a, m, s.fa.ds, fl.ds, s.fm.ds) + simpson(m, s.b, s.fm.ds, fr.ds, s.fb.ds);
  const bool converged = std::abs(left + right - whole) <= opt.rel_tol * (1.0 + std::abs(whole)) &&
                         std::abs(ll - lw) <= opt.rel_tol * (1.0 + std::abs(lw));
  if (depth >= opt.max_depth || (converged && left + right <= opt.max_leaf)) {
    const double sum = left + right + (left + right - whole) / 15.0;  // Richardson
    out.t.push_back(s.b);
    out.cum.push_back(out.cum.back() + std::max(0.0, sum));
    out.length += ll + (ll - lw) / 15.0;
    out.turning += simpson(s.a, m, s.fa.dk, fl.dk, s.fm.dk) + simpson(m, s.b, s.fm.dk, fr.dk, s.fb.dk);
    return;
  }
  refine(cad, c, size, opt, {s.a, m, s.fa, fl, s.fm}, depth + 1, out);
  refine(cad, c, size, opt, {m, s.b, s.fm, fr, s.fb}, depth + 1, out);
}

}  // namespace

CurveDensity curve_density(const CadQuery& cad, Index curve, const SizeFn& size,
                           const DensityOptions& opt) {
  CurveDensity d;
  d.curve = curve;
  const ParamRange r = cad.curve_range(curve);
  d.t.push_back(r.lo);
  d.cum.push_back(0.0);
  const int n = std::max(1, opt.initial_segments);
  Integrand prev = integrand(cad, curve, size, r.lo);
  for (int k = 0; k < n; ++k) {
    const double a = r.lo + (r.hi - r.lo) * k / n;
    const double b = k + 1 == n ? r.hi : r.lo + (r.hi - r.lo) * (k + 1) / n;
    const Integrand fb = integrand(cad, curve, size, b);
    refine(cad, curve, size, opt, {a, b, prev, integrand(cad, curve, size, 0.5 * (a + b)), fb}, 0, d);
    prev = fb;
  }
  d.goal = d.cum.back();
  return d;
}

double density_parameter(const CadQuery& cad, const CurveDensity& d, const SizeFn& size,
                         double target) {
  if (target <= 0.0) return d.t.front();
  if (target >= d.goal) return d.t.back();
  const auto it = std::upper_bound(d.cum.begin(), d.cum.end(), target);
  const std::size_t k = static_cast<std::size_t>(it - d.cum.begin()) - 1;  // cum[k] <= target
  if (k + 1 >= d.t.size()) return d.t.back();
  const double a = d.t[k], b = d.t[k + 1];
  const double ia = d.cum[k], ib = d.cum[k + 1];
  if (ib <= ia) return a;
  const double fa = integrand(cad, d.curve, size, a).f;
  // Newton on F(t) = cum[k] + Simpson(a, t) - target, bracketed in [a, b] (bisection fallback).
  double lo = a, hi = b;
  double t = a + (b - a) * (target - ia) / (ib - ia);
  for (int it2 = 0; it2 < 30; ++it2) {
    const double ft = integrand(cad, d.curve, size, t).f;
    const double fm = integrand(cad, d.curve, size, 0.5 * (a + t)).f;
    const double F = ia + simpson(a, t, fa, fm, ft) - target;
    if (F > 0) hi = t; else lo = t;
    if (std::abs(F) <= 1e-14 * (1.0 + d.goal)) break;
    double tn = ft > 0.0 ? t - F / ft : 0.5 * (lo + hi);
    if (!(tn > lo && tn < hi)) tn = 0.5 * (lo + hi);
    if (std::abs(tn - t) <= 1e-15 * (1.0 + std::abs(t))) { t = tn; break; }
    t = tn;
  }
  return t;
}

}  // namespace geode
