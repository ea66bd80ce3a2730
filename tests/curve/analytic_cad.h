// An analytic CadQuery for tests (no CAD file, no OCCT): vertices, line / circle / point curves,
// planar (convex polygon or disk trim), cylindrical and conical faces with explicit pcurves, and
// the loops of each face as OCCT would give them (outer loop first, face on the left walking it
// about the outward normal, a seam used twice with seam_side 0 then 1). Conventions mimic
// geometry/CadModel: closed curves (circles, degenerate apex edges) have no vertices
// (vertices_of_curve gives kNone), lines are parameterised by arc length.
// Factories: make_box (6 planes, 12 lines), make_cylinder (2 disks + a periodic face with a seam),
// make_cone (a disk + a periodic face with a seam and a degenerate apex edge).
// Reusable by tests/surface: include "tests/curve/analytic_cad.h" (header only).
#pragma once
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <tuple>
#include <vector>

#include "mesher/core/cad_query.h"

namespace geode::test {

class AnalyticCad : public CadQuery {
 public:
  static constexpr double kTwoPi = 6.283185307179586476925;
  using UV = std::array<double, 2>;
  using PCurve = std::function<UV(double)>;

  enum class CurveKind { kLine, kCircle, kPoint };
  struct Curve {
    CurveKind kind = CurveKind::kLine;
    Vec3 a = Vec3::Zero(), dir = Vec3::UnitX();   // line: a + t dir, t in [0, length]
    Vec3 c = Vec3::Zero(), ex = Vec3::UnitX(), ey = Vec3::UnitY();  // circle c + r(cos ex + sin ey)
    double r = 0.0, lo = 0.0, hi = 1.0;
    std::array<Index, 2> v{kNone, kNone};        // kNone for closed curves
  };
  enum class FaceKind { kPlane, kCylinder, kCone };
  struct Face {
    FaceKind kind = FaceKind::kPlane;
    Vec3 o = Vec3::Zero(), ex = Vec3::UnitX(), ey = Vec3::UnitY(), ez = Vec3::UnitZ();
    double r = 0.0, h = 0.0;            // cylinder / cone radius and height
    std::vector<UV> poly;               // plane: convex trim polygon in (u, v), CCW
    double disk_r = 0.0;                // plane: disk trim about (0, 0) when > 0
    std::array<ParamRange, 2> range;
    std::vector<FaceLoop> loops;
    std::vector<Index> volumes;
  };

  std::vector<Vec3> verts;
  std::vector<Curve> curves;
  std::vector<Face> faces;
  std::vector<std::vector<Index>> volumes;  // faces of each volume
  std::map<std::tuple<Index, Index, int>, PCurve> pcurves;  // (curve, face, seam side)

  // ---- building ----
  Index add_vertex(const Vec3& p) { verts.push_back(p); return static_cast<Index>(verts.size()) - 1; }
  Index add_line(Index v0, Index v1) {
    Curve c;
    c.kind = CurveKind::kLine;
    c.a = verts[v0];
    const Vec3 d = verts[v1] - verts[v0];
    c.hi = d.norm();
    c.dir = d / c.hi;
    c.v = {v0, v1};
    curves.push_back(c);
    return static_cast<Index>(curves.size()) - 1;
  }
  Index add_circle(const Vec3& center, const Vec3& ex, const Vec3& ey, double r) {
    Curve c;
    c.kind = CurveKind::kCircle;
    c.c = center; c.ex = ex; c.ey = ey; c.r = r; c.lo = 0.0; c.hi = kTwoPi;
    curves.push_back(c);
    return static_cast<Index>(curves.size()) - 1;
  }
  Index add_point_curve(const Vec3& p, double lo, double hi) {
    Curve c;
    c.kind = CurveKind::kPoint;
    c.a = p; c.dir = Vec3::Zero(); c.lo = lo; c.hi = hi;
    curves.push_back(c);
    return static_cast<Index>(curves.size()) - 1;
  }
  // A planar face through the corner vertices (CCW about the outward normal), trimmed to their
  // convex polygon, with the loop of the lines joining them (which must exist).
  Index add_plane_polygon(const std::vector<Index>& corners) {
    Face f;
    f.kind = FaceKind::kPlane;
    f.o = verts[corners[0]];
    f.ex = (verts[corners[1]] - f.o).normalized();
    const Vec3 n = (verts[corners[1]] - f.o).cross(verts[corners.back()] - f.o).normalized();
    f.ey = n.cross(f.ex);
    f.ez = n;
    FaceLoop loop;
    double ulo = 1e300, uhi = -1e300, vlo = 1e300, vhi = -1e300;
    for (std::size_t k = 0; k < corners.size(); ++k) {
      const Index a = corners[k], b = corners[(k + 1) % corners.size()];
      const UV uv = plane_uv(f, verts[a]);
      f.poly.push_back(uv);
      ulo = std::min(ulo, uv[0]); uhi = std::max(uhi, uv[0]);
      vlo = std::min(vlo, uv[1]); vhi = std::max(vhi, uv[1]);
      for (Index c = 0; c < static_cast<Index>(curves.size()); ++c) {
        if (curves[c].v[0] == a && curves[c].v[1] == b) loop.uses.push_back({c, false, 0});
        if (curves[c].v[0] == b && curves[c].v[1] == a) loop.uses.push_back({c, true, 0});
      }
    }
    f.range = {ParamRange{ulo, uhi}, ParamRange{vlo, vhi}};
    f.loops.push_back(loop);
    faces.push_back(f);
    return static_cast<Index>(faces.size()) - 1;
  }
  // A planar disk of radius r about `center` with normal `n`, bounded by `circle` (same center).
  Index add_plane_disk(const Vec3& center, const Vec3& ex, const Vec3& n, double r, Index circle) {
    Face f;
    f.kind = FaceKind::kPlane;
    f.o = center; f.ex = ex; f.ez = n; f.ey = n.cross(ex); f.disk_r = r;
    f.range = {ParamRange{-r, r}, ParamRange{-r, r}};
    // Forward if the circle turns counter-clockwise about n.
    const Curve& c = curves[circle];
    const bool forward = c.ex.cross(c.ey).dot(n) > 0.0;
    f.loops.push_back(FaceLoop{{{circle, !forward, 0}}, true});
    faces.push_back(f);
    return static_cast<Index>(faces.size()) - 1;
  }
  void add_volume(std::vector<Index> fs) {
    for (Index f : fs) faces[f].volumes.push_back(static_cast<Index>(volumes.size()));
    volumes.push_back(std::move(fs));
  }

  static UV plane_uv(const Face& f, const Vec3& p) {
    return {(p - f.o).dot(f.ex), (p - f.o).dot(f.ey)};
  }

  // ---- CadQuery ----
  Index num_vertices() const override { return static_cast<Index>(verts.size()); }
  Index num_curves() const override { return static_cast<Index>(curves.size()); }
  Index num_faces() const override { return static_cast<Index>(faces.size()); }
  Index num_volumes() const override { return static_cast<Index>(volumes.size()); }
  Vec3 vertex_point(Index v) const override { return verts[v]; }

  ParamRange curve_range(Index c) const override {
    const Curve& k = curves[c];
    const bool per = k.kind != CurveKind::kLine;
    return {k.lo, k.hi, per, per ? k.hi - k.lo : 0.0};
  }
  CurveEval eval_curve(Index c, double t) const override {
    const Curve& k = curves[c];
    if (k.kind == CurveKind::kLine) return {k.a + t * k.dir, k.dir, Vec3::Zero()};
    if (k.kind == CurveKind::kPoint) return {k.a, Vec3::Zero(), Vec3::Zero()};
    const double cs = std::cos(t), sn = std::sin(t);
    return {k.c + k.r * (cs * k.ex + sn * k.ey), k.r * (-sn * k.ex + cs * k.ey),
            -k.r * (cs * k.ex + sn * k.ey)};
  }
  Projection project_to_curve(Index c, const Vec3& p, std::optional<double> hint) const override {
    const Curve& k = curves[c];
    double t = k.lo;
    if (k.kind == CurveKind::kLine) {
      t = std::clamp((p - k.a).dot(k.dir), k.lo, k.hi);
    } else if (k.kind == CurveKind::kCircle) {
      const Vec3 d = p - k.c;
      t = std::atan2(d.dot(k.ey), d.dot(k.ex));
      if (t < 0) t += kTwoPi;
      if (hint && std::abs(t + kTwoPi - *hint) < std::abs(t - *hint) && t + kTwoPi <= k.hi) t += kTwoPi;
      if (hint && std::abs(t - kTwoPi - *hint) < std::abs(t - *hint) && t - kTwoPi >= k.lo) t -= kTwoPi;
    } else if (hint) {
      t = *hint;
    }
    Projection pr;
    pr.ok = true;
    pr.p = eval_curve(c, t).p;
    pr.u = t;
    pr.distance = (pr.p - p).norm();
    pr.entity = c;
    return pr;
  }

  std::array<ParamRange, 2> face_range(Index f) const override { return faces[f].range; }
  FaceEval eval_face(Index fi, double u, double v) const override {
    const Face& f = faces[fi];
    FaceEval e;
    e.duu = e.duv = e.dvv = Vec3::Zero();
    if (f.kind == FaceKind::kPlane) {
      e.p = f.o + u * f.ex + v * f.ey;
      e.du = f.ex; e.dv = f.ey; e.normal = f.ez;
      return e;
    }
    const double cs = std::cos(u), sn = std::sin(u);
    const Vec3 radial = cs * f.ex + sn * f.ey, tang = -sn * f.ex + cs * f.ey;
    if (f.kind == FaceKind::kCylinder) {
      e.p = f.o + f.r * radial + v * f.ez;
      e.du = f.r * tang; e.dv = f.ez; e.duu = -f.r * radial; e.normal = radial;
      return e;
    }
    // Cone: base circle at v = 0, apex at v = 1.
    e.p = f.o + (1.0 - v) * f.r * radial + v * f.h * f.ez;
    e.du = (1.0 - v) * f.r * tang;
    e.dv = -f.r * radial + f.h * f.ez;
    e.duu = -(1.0 - v) * f.r * radial;
    e.duv = -f.r * tang;
    e.normal = (f.h * radial + f.r * f.ez).normalized();
    return e;
  }
  Projection project_to_face(Index fi, const Vec3& p, std::optional<UV> hint) const override {
    const Face& f = faces[fi];
    UV uv{0, 0};
    if (f.kind == FaceKind::kPlane) {
      uv = plane_uv(f, p);
      if (f.disk_r > 0.0) {
        const double rr = std::hypot(uv[0], uv[1]);
        if (rr > f.disk_r) { uv[0] *= f.disk_r / rr; uv[1] *= f.disk_r / rr; }
      } else if (!inside(f.poly, uv)) {
        uv = nearest_on_polygon(f.poly, uv);
      }
    } else {
      const Vec3 d = p - f.o;
      double u = std::atan2(d.dot(f.ey), d.dot(f.ex));
      if (u < 0) u += kTwoPi;
      if (hint && std::abs(u + kTwoPi - (*hint)[0]) < std::abs(u - (*hint)[0]) && u + kTwoPi <= f.range[0].hi) u += kTwoPi;
      if (hint && std::abs(u - kTwoPi - (*hint)[0]) < std::abs(u - (*hint)[0]) && u - kTwoPi >= f.range[0].lo) u -= kTwoPi;
      if (f.kind == FaceKind::kCylinder) {
        uv = {u, std::clamp(d.dot(f.ez), f.range[1].lo, f.range[1].hi)};
      } else {
        // Nearest point on the generator (base point -> apex) in p's meridian half-plane.
        const Vec3 b = f.o + f.r * (std::cos(u) * f.ex + std::sin(u) * f.ey);
        const Vec3 g = f.o + f.h * f.ez - b;
        uv = {u, std::clamp((p - b).dot(g) / g.squaredNorm(), f.range[1].lo, f.range[1].hi)};
      }
    }
    Projection pr;
    pr.ok = true;
    pr.p = eval_face(fi, uv[0], uv[1]).p;
    pr.u = uv[0]; pr.v = uv[1];
    pr.distance = (pr.p - p).norm();
    pr.entity = fi;
    return pr;
  }
  std::array<double, 2> face_curvatures(Index fi, double, double v) const override {
    const Face& f = faces[fi];
    if (f.kind == FaceKind::kPlane) return {0.0, 0.0};
    if (f.kind == FaceKind::kCylinder) return {1.0 / f.r, 0.0};
    const double rho = (1.0 - v) * f.r;          // distance to the axis
    const double cos_a = f.h / std::hypot(f.h, f.r);  // cos of the semi-angle
    return {rho > 0 ? cos_a / rho : 1e300, 0.0};
  }

  std::vector<Index> curves_of_face(Index f) const override {
    std::vector<Index> cs;
    for (const FaceLoop& l : faces[f].loops) for (const auto& u : l.uses) cs.push_back(u.curve);
    std::sort(cs.begin(), cs.end());
    cs.erase(std::unique(cs.begin(), cs.end()), cs.end());
    return cs;
  }
  std::vector<Index> faces_of_volume(Index v) const override { return volumes[v]; }
  std::vector<Index> faces_of_curve(Index c) const override {
    std::vector<Index> fs;
    for (Index f = 0; f < num_faces(); ++f) {
      const auto cs = curves_of_face(f);
      if (std::binary_search(cs.begin(), cs.end(), c)) fs.push_back(f);
    }
    return fs;
  }
  std::array<Index, 2> vertices_of_curve(Index c) const override { return curves[c].v; }
  std::vector<FaceLoop> face_loops(Index f) const override { return faces[f].loops; }
  UV curve_uv_on_face(Index c, double t, Index f, int side) const override {
    const auto it = pcurves.find({c, f, side});
    if (it != pcurves.end()) return it->second(t);
    return plane_uv(faces[f], eval_curve(c, t).p);  // planar faces: the projection is exact
  }

 private:
  static double cross2(const UV& a, const UV& b, const UV& p) {
    return (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
  }
  static bool inside(const std::vector<UV>& poly, const UV& p) {
    for (std::size_t k = 0; k < poly.size(); ++k)
      if (cross2(poly[k], poly[(k + 1) % poly.size()], p) < 0.0) return false;
    return true;
  }
  static UV nearest_on_polygon(const std::vector<UV>& poly, const UV& p) {
    UV best = poly[0];
    double bd = 1e300;
    for (std::size_t k = 0; k < poly.size(); ++k) {
      const UV a = poly[k], b = poly[(k + 1) % poly.size()];
      const double dx = b[0] - a[0], dy = b[1] - a[1];
      const double l2 = dx * dx + dy * dy;
      const double s = l2 > 0 ? std::clamp(((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2, 0.0, 1.0) : 0.0;
      const UV q{a[0] + s * dx, a[1] + s * dy};
      const double d = std::hypot(q[0] - p[0], q[1] - p[1]);
      if (d < bd) { bd = d; best = q; }
    }
    return best;
  }
};

// Axis-aligned box [0,lx] x [0,ly] x [0,lz]: vertex i at (i&1, i&2, i&4) corners, 12 lines from
// the lower to the higher vertex id, 6 planar faces, one volume.
inline AnalyticCad make_box(double lx, double ly, double lz) {
  AnalyticCad cad;
  for (int i = 0; i < 8; ++i) cad.add_vertex(Vec3((i & 1) ? lx : 0.0, (i & 2) ? ly : 0.0, (i & 4) ? lz : 0.0));
  for (int a = 0; a < 8; ++a)
    for (int bit = 1; bit < 8; bit <<= 1)
      if (!(a & bit)) cad.add_line(a, a | bit);
  const Vec3 center(lx / 2, ly / 2, lz / 2);
  std::vector<Index> fs;
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      const int b1 = 1 << ((axis + 1) % 3), b2 = 1 << ((axis + 2) % 3);
      const int base = side ? (1 << axis) : 0;
      std::vector<Index> c{base, base | b1, base | b1 | b2, base | b2};
      Vec3 n = Vec3::Zero();
      n[axis] = side ? 1.0 : -1.0;
      const Vec3 e1 = cad.verts[c[1]] - cad.verts[c[0]], e2 = cad.verts[c[3]] - cad.verts[c[0]];
      if (e1.cross(e2).dot(n) < 0) std::reverse(c.begin() + 1, c.end());
      fs.push_back(cad.add_plane_polygon(c));
    }
  }
  cad.add_volume(fs);
  return cad;
}

// Cylinder of radius r about the z axis, z in [0, h]. Vertices 0 (r,0,0) and 1 (r,0,h); curves
// 0 bottom circle, 1 top circle, 2 seam line 0 -> 1; faces 0 bottom disk, 1 top disk, 2 lateral
// (u in [0, 2pi] periodic, v = z), whose loop is: bottom circle, seam (side 0, u = 2pi), top
// circle reversed, seam reversed (side 1, u = 0).
inline AnalyticCad make_cylinder(double r, double h) {
  AnalyticCad cad;
  const Index v0 = cad.add_vertex(Vec3(r, 0, 0));
  const Index v1 = cad.add_vertex(Vec3(r, 0, h));
  const Index c0 = cad.add_circle(Vec3(0, 0, 0), Vec3::UnitX(), Vec3::UnitY(), r);
  const Index c1 = cad.add_circle(Vec3(0, 0, h), Vec3::UnitX(), Vec3::UnitY(), r);
  const Index c2 = cad.add_line(v0, v1);
  const Index f0 = cad.add_plane_disk(Vec3(0, 0, 0), Vec3::UnitX(), -Vec3::UnitZ(), r, c0);
  const Index f1 = cad.add_plane_disk(Vec3(0, 0, h), Vec3::UnitX(), Vec3::UnitZ(), r, c1);
  AnalyticCad::Face lat;
  lat.kind = AnalyticCad::FaceKind::kCylinder;
  lat.r = r; lat.h = h;
  lat.range = {ParamRange{0.0, AnalyticCad::kTwoPi, true, AnalyticCad::kTwoPi}, ParamRange{0.0, h}};
  lat.loops.push_back(FaceLoop{{{c0, false, 0}, {c2, false, 0}, {c1, true, 0}, {c2, true, 1}}, true});
  cad.faces.push_back(lat);
  const Index f2 = 2;
  using UV = AnalyticCad::UV;
  cad.pcurves[{c0, f2, 0}] = [](double t) { return UV{t, 0.0}; };
  cad.pcurves[{c1, f2, 0}] = [h](double t) { return UV{t, h}; };
  cad.pcurves[{c2, f2, 0}] = [](double t) { return UV{AnalyticCad::kTwoPi, t}; };
  cad.pcurves[{c2, f2, 1}] = [](double t) { return UV{0.0, t}; };
  cad.add_volume({f0, f1, f2});
  return cad;
}

// Cone: base circle of radius r at z = 0, apex at (0,0,h). Vertices 0 (r,0,0) and 1 apex;
// curves 0 base circle, 1 seam line 0 -> apex, 2 degenerate apex edge (t in [0, 2pi]); faces
// 0 base disk, 1 lateral (u in [0, 2pi], v in [0, 1] from base to apex) whose loop is: circle,
// seam (side 0, u = 2pi), apex edge reversed (v = 1), seam reversed (side 1, u = 0).
inline AnalyticCad make_cone(double r, double h) {
  AnalyticCad cad;
  const Index v0 = cad.add_vertex(Vec3(r, 0, 0));
  const Index v1 = cad.add_vertex(Vec3(0, 0, h));
  const Index c0 = cad.add_circle(Vec3(0, 0, 0), Vec3::UnitX(), Vec3::UnitY(), r);
  const Index c1 = cad.add_line(v0, v1);
  const Index c2 = cad.add_point_curve(Vec3(0, 0, h), 0.0, AnalyticCad::kTwoPi);
  const Index f0 = cad.add_plane_disk(Vec3(0, 0, 0), Vec3::UnitX(), -Vec3::UnitZ(), r, c0);
  AnalyticCad::Face lat;
  lat.kind = AnalyticCad::FaceKind::kCone;
  lat.r = r; lat.h = h;
  lat.range = {ParamRange{0.0, AnalyticCad::kTwoPi, true, AnalyticCad::kTwoPi}, ParamRange{0.0, 1.0}};
  lat.loops.push_back(FaceLoop{{{c0, false, 0}, {c1, false, 0}, {c2, true, 0}, {c1, true, 1}}, true});
  cad.faces.push_back(lat);
  const Index f1 = 1;
  const double len = cad.curves[c1].hi;
  using UV = AnalyticCad::UV;
  cad.pcurves[{c0, f1, 0}] = [](double t) { return UV{t, 0.0}; };
  cad.pcurves[{c1, f1, 0}] = [len](double t) { return UV{AnalyticCad::kTwoPi, t / len}; };
  cad.pcurves[{c1, f1, 1}] = [len](double t) { return UV{0.0, t / len}; };
  cad.pcurves[{c2, f1, 0}] = [](double t) { return UV{t, 1.0}; };
  cad.add_volume({f0, f1});
  return cad;
}

}  // namespace geode::test
