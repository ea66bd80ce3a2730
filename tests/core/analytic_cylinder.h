// An analytic CadQuery for the core tests: the lateral face of the unit cylinder x^2 + y^2 = 1,
// 0 <= z <= 1. Face 0: (cos u, sin u, v), u periodic in [0, 2 pi), v in [0, 1], normal outward.
// Curves: 0 the bottom circle (cos t, sin t, 0), 1 the top circle at z = 1 (both periodic, closed:
// vertices_of_curve gives kNone), 2 the seam line (1, 0, t), t in [0, 1], from vertex 0 = (1, 0, 0)
// to vertex 1 = (1, 0, 1). The vertices also sit on the circles at t = 0 (curves_of_vertex says so).
#pragma once
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "mesher/core/cad_query.h"

namespace geode::test {

class UnitCylinder : public CadQuery {
 public:
  static constexpr double kTwoPi = 6.283185307179586476925;

  Index num_vertices() const override { return 2; }
  Index num_curves() const override { return 3; }
  Index num_faces() const override { return 1; }
  Index num_volumes() const override { return 1; }
  Vec3 vertex_point(Index v) const override { return Vec3(1, 0, v == 0 ? 0 : 1); }

  ParamRange curve_range(Index c) const override {
    if (c == 2) return {0.0, 1.0, false, 0.0};
    return {0.0, kTwoPi, true, kTwoPi};
  }
  CurveEval eval_curve(Index c, double t) const override {
    if (c == 2) return {Vec3(1, 0, t), Vec3(0, 0, 1), Vec3::Zero()};
    return {Vec3(std::cos(t), std::sin(t), c == 0 ? 0.0 : 1.0), Vec3(-std::sin(t), std::cos(t), 0),
            Vec3(-std::cos(t), -std::sin(t), 0)};
  }
  Projection project_to_curve(Index c, const Vec3& p, std::optional<double> = std::nullopt) const override {
    Projection r;
    r.ok = true;
    r.u = c == 2 ? std::clamp(p.z(), 0.0, 1.0) : angle(p);
    r.p = eval_curve(c, r.u).p;
    r.distance = (r.p - p).norm();
    r.entity = c;
    return r;
  }
  std::array<ParamRange, 2> face_range(Index) const override {
    return {ParamRange{0.0, kTwoPi, true, kTwoPi}, ParamRange{0.0, 1.0, false, 0.0}};
  }
  FaceEval eval_face(Index, double u, double v) const override {
    FaceEval e;
    e.p = Vec3(std::cos(u), std::sin(u), v);
    e.du = Vec3(-std::sin(u), std::cos(u), 0);
    e.dv = Vec3(0, 0, 1);
    e.duu = Vec3(-std::cos(u), -std::sin(u), 0);
    e.duv = e.dvv = Vec3::Zero();
    e.normal = Vec3(std::cos(u), std::sin(u), 0);
    return e;
  }
  Projection project_to_face(Index f, const Vec3& p,
                             std::optional<std::array<double, 2>> = std::nullopt) const override {
    Projection r;
    r.ok = true;
    r.u = angle(p);
    r.v = std::clamp(p.z(), 0.0, 1.0);
    r.p = eval_face(f, r.u, r.v).p;
    r.distance = (r.p - p).norm();
    r.entity = f;
    return r;
  }
  std::array<double, 2> face_curvatures(Index, double, double) const override { return {-1.0, 0.0}; }
  std::vector<Index> curves_of_face(Index) const override { return {0, 1, 2}; }
  std::vector<Index> faces_of_volume(Index) const override { return {0}; }
  std::vector<Index> faces_of_curve(Index) const override { return {0}; }
  std::array<Index, 2> vertices_of_curve(Index c) const override {
    if (c == 2) return {0, 1};
    return {kNone, kNone};
  }
  std::vector<Index> curves_of_vertex(Index v) const override { return {v == 0 ? 0 : 1, 2}; }
  std::array<double, 2> curve_uv_on_face(Index c, double t, Index, int seam_side = 0) const override {
    if (c == 2) return {seam_side ? kTwoPi : 0.0, t};
    return {t, c == 0 ? 0.0 : 1.0};
  }

  static double angle(const Vec3& p) {
    const double a = std::atan2(p.y(), p.x());
    return a < 0 ? a + kTwoPi : a;
  }
};

}  // namespace geode::test
