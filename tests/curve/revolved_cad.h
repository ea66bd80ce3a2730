// A revolved shaft for sizing tests, on the analytic CadQuery of analytic_cad.h (no OCCT): a
// cylinder of radius r, z in [-l, 0], under a frustum (a cone face cut at v = cut) from radius r
// at z = 0 up to radius (1 - cut) r at z = cut * h, closed by two disks; the frame (o, ex, ey, ez)
// is tilted off the coordinate axes so that a point on the shared circle is off the neighbouring
// face by round-off (as with OCCT's projections) rather than exactly on it. The cylinder and the
// cone meet nearly tangentially (the cone's semi-angle atan(r / h)), as on sg1_revolved.stp at
// z = -50 (r 40, 16 degrees).
//   vertices 0 (bottom seam), 1 (junction seam), 2 (top seam);
//   curves 0 bottom circle, 1 junction circle, 2 top circle, 3 cylinder seam 0 -> 1, 4 cone
//   seam 1 -> 2; faces 0 bottom disk, 1 top disk, 2 cylinder (v = height along ez in [-l, 0]),
//   3 frustum (v in [0, cut]).
#pragma once
#include "tests/curve/analytic_cad.h"

namespace geode::test {

inline AnalyticCad make_revolved_shaft(double r, double l, double h, double cut) {
  AnalyticCad cad;
  using UV = AnalyticCad::UV;
  constexpr double k2Pi = AnalyticCad::kTwoPi;
  const Vec3 o(0.3, -0.2, 0.1);
  const Vec3 ez = Vec3(0.2, 0.3, 1.0).normalized();
  const Vec3 ex = ez.unitOrthogonal();
  const Vec3 ey = ez.cross(ex);
  const double rt = (1.0 - cut) * r, zt = cut * h;
  const Index v0 = cad.add_vertex(o + r * ex - l * ez);
  const Index v1 = cad.add_vertex(o + r * ex);
  const Index v2 = cad.add_vertex(o + rt * ex + zt * ez);
  const Index c0 = cad.add_circle(o - l * ez, ex, ey, r);
  const Index c1 = cad.add_circle(o, ex, ey, r);
  const Index c2 = cad.add_circle(o + zt * ez, ex, ey, rt);
  const Index c3 = cad.add_line(v0, v1);
  const Index c4 = cad.add_line(v1, v2);
  const Index f0 = cad.add_plane_disk(o - l * ez, ex, -ez, r, c0);
  const Index f1 = cad.add_plane_disk(o + zt * ez, ex, ez, rt, c2);
  AnalyticCad::Face cyl;
  cyl.kind = AnalyticCad::FaceKind::kCylinder;
  cyl.o = o; cyl.ex = ex; cyl.ey = ey; cyl.ez = ez; cyl.r = r; cyl.h = l;
  cyl.range = {ParamRange{0.0, k2Pi, true, k2Pi}, ParamRange{-l, 0.0}};
  cyl.loops.push_back(FaceLoop{{{c0, false, 0}, {c3, false, 0}, {c1, true, 0}, {c3, true, 1}}, true});
  cad.faces.push_back(cyl);
  const Index f2 = 2;
  cad.pcurves[{c0, f2, 0}] = [l](double t) { return UV{t, -l}; };
  cad.pcurves[{c1, f2, 0}] = [](double t) { return UV{t, 0.0}; };
  cad.pcurves[{c3, f2, 0}] = [l](double t) { return UV{k2Pi, t - l}; };
  cad.pcurves[{c3, f2, 1}] = [l](double t) { return UV{0.0, t - l}; };
  AnalyticCad::Face cone;
  cone.kind = AnalyticCad::FaceKind::kCone;
  cone.o = o; cone.ex = ex; cone.ey = ey; cone.ez = ez; cone.r = r; cone.h = h;
  cone.range = {ParamRange{0.0, k2Pi, true, k2Pi}, ParamRange{0.0, cut}};
  cone.loops.push_back(FaceLoop{{{c1, false, 0}, {c4, false, 0}, {c2, true, 0}, {c4, true, 1}}, true});
  cad.faces.push_back(cone);
  const Index f3 = 3;
  const double len = std::hypot(r, h);  // the whole generator: v = t / len on the cone
  cad.pcurves[{c1, f3, 0}] = [](double t) { return UV{t, 0.0}; };
  cad.pcurves[{c2, f3, 0}] = [cut](double t) { return UV{t, cut}; };
  cad.pcurves[{c4, f3, 0}] = [len](double t) { return UV{k2Pi, t / len}; };
  cad.pcurves[{c4, f3, 1}] = [len](double t) { return UV{0.0, t / len}; };
  cad.add_volume({f0, f1, f2, f3});
  return cad;
}

}  // namespace geode::test
