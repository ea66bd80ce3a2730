// Analytic faces for the face-meshing tests: a CadQuery on closed-form surfaces (plane with
// optional u stretch, cylinder, cone with apex, sphere, torus), and FaceBoundary builders that put
// the boundary nodes into a Mesh as a curve mesher would.
#pragma once
#include <cmath>
#include <vector>

#include "mesher/core/cad_query.h"
#include "mesher/surface/face_boundary.h"

namespace geode::test {

enum class Surf { kPlane, kCylinder, kCone, kSphere, kTorus };

struct AnalyticFace {
  Surf kind = Surf::kPlane;
  double a = 1.0, b = 1.0;  // plane: u stretch (x = u / a), unused; cylinder: radius, height;
                            // cone: base radius, height; sphere: radius; torus: R, r
};

class AnalyticCad : public CadQuery {
 public:
  std::vector<AnalyticFace> faces;

  Index num_vertices() const override { return 0; }
  Index num_curves() const override { return 0; }
  Index num_faces() const override { return static_cast<Index>(faces.size()); }
  Index num_volumes() const override { return 0; }
  Vec3 vertex_point(Index) const override { return Vec3::Zero(); }
  ParamRange curve_range(Index) const override { return {}; }
  CurveEval eval_curve(Index, double) const override { return {}; }
  Projection project_to_curve(Index, const Vec3&, std::optional<double>) const override { return {}; }
  std::vector<Index> curves_of_face(Index) const override { return {}; }
  std::vector<Index> faces_of_volume(Index) const override { return {}; }
  std::vector<Index> faces_of_curve(Index) const override { return {}; }
  std::array<Index, 2> vertices_of_curve(Index) const override { return {kNone, kNone}; }

  std::array<ParamRange, 2> face_range(Index f) const override {
    const AnalyticFace& s = faces[f];
    const double tp = 2 * M_PI;
    switch (s.kind) {
      case Surf::kPlane: return {{{-1e3, 1e3, false, 0}, {-1e3, 1e3, false, 0}}};
      case Surf::kCylinder: return {{{0, tp, true, tp}, {0, s.b, false, 0}}};
      case Surf::kCone: return {{{0, tp, true, tp}, {0, 1, false, 0}}};
      case Surf::kSphere: return {{{0, tp, true, tp}, {-M_PI / 2, M_PI / 2, false, 0}}};
      case Surf::kTorus: return {{{0, tp, true, tp}, {0, tp, true, tp}}};
    }
    return {};
  }

  FaceEval eval_face(Index f, double u, double v) const override {
    const AnalyticFace& s = faces[f];
    FaceEval e;
    const double cu = std::cos(u), su = std::sin(u), cv = std::cos(v), sv = std::sin(v);
    switch (s.kind) {
      case Surf::kPlane:
        e.p = {u / s.a, v, 0}; e.du = {1 / s.a, 0, 0}; e.dv = {0, 1, 0};
        e.duu = e.duv = e.dvv = Vec3::Zero(); e.normal = {0, 0, 1};
        break;
      case Surf::kCylinder:
        e.p = {s.a * cu, s.a * su, v}; e.du = {-s.a * su, s.a * cu, 0}; e.dv = {0, 0, 1};
        e.duu = {-s.a * cu, -s.a * su, 0}; e.duv = e.dvv = Vec3::Zero(); e.normal = {cu, su, 0};
        break;
      case Surf::kCone:  // apex at the origin (v = 0), base circle of radius a at z = b (v = 1)
        e.p = {v * s.a * cu, v * s.a * su, v * s.b}; e.du = {-v * s.a * su, v * s.a * cu, 0};
        e.dv = {s.a * cu, s.a * su, s.b}; e.duu = {-v * s.a * cu, -v * s.a * su, 0};
        e.duv = {-s.a * su, s.a * cu, 0}; e.dvv = Vec3::Zero();
        e.normal = Vec3(s.b * cu, s.b * su, -s.a).normalized();
        break;
      case Surf::kSphere:
        e.p = s.a * Vec3(cv * cu, cv * su, sv); e.du = s.a * Vec3(-cv * su, cv * cu, 0);
        e.dv = s.a * Vec3(-sv * cu, -sv * su, cv); e.duu = s.a * Vec3(-cv * cu, -cv * su, 0);
        e.duv = s.a * Vec3(sv * su, -sv * cu, 0); e.dvv = -e.p; e.normal = e.p.normalized();
        break;
      case Surf::kTorus: {
        const double w = s.a + s.b * cv;
        e.p = {w * cu, w * su, s.b * sv}; e.du = {-w * su, w * cu, 0};
        e.dv = {-s.b * sv * cu, -s.b * sv * su, s.b * cv};
        e.duu = {-w * cu, -w * su, 0}; e.duv = {s.b * sv * su, -s.b * sv * cu, 0};
        e.dvv = {-s.b * cv * cu, -s.b * cv * su, -s.b * sv}; e.normal = {cv * cu, cv * su, sv};
        break;
      }
    }
    return e;
  }

  Projection project_to_face(Index f, const Vec3& p,
                             std::optional<std::array<double, 2>> hint = std::nullopt) const override {
    const AnalyticFace& s = faces[f];
    const auto near_u = [&](double u) {  // the copy of u nearest the hint's u (periodic u)
      if (!hint) return u < 0 ? u + 2 * M_PI : u;
      return u + 2 * M_PI * std::round(((*hint)[0] - u) / (2 * M_PI));
    };
    Projection pr;
    pr.ok = true;
    switch (s.kind) {
      case Surf::kPlane: pr.u = p.x() * s.a; pr.v = p.y(); break;
      case Surf::kCylinder:
        pr.u = near_u(std::atan2(p.y(), p.x()));
        pr.v = std::min(s.b, std::max(0.0, p.z()));
        break;
      case Surf::kCone: {
        const double rho = std::hypot(p.x(), p.y());
        pr.u = rho > 0 ? near_u(std::atan2(p.y(), p.x())) : (hint ? (*hint)[0] : 0.0);
        pr.v = std::min(1.0, std::max(0.0, (rho * s.a + p.z() * s.b) / (s.a * s.a + s.b * s.b)));
        break;
      }
      case Surf::kSphere: {
        const double rho = std::hypot(p.x(), p.y());
        pr.u = rho > 1e-14 * s.a ? near_u(std::atan2(p.y(), p.x())) : (hint ? (*hint)[0] : 0.0);
        pr.v = std::atan2(p.z(), rho);
        break;
      }
      case Surf::kTorus: {
        pr.u = near_u(std::atan2(p.y(), p.x()));
        const double rho = std::hypot(p.x(), p.y()) - s.a;
        double v = std::atan2(p.z(), rho);
        if (hint) v += 2 * M_PI * std::round(((*hint)[1] - v) / (2 * M_PI));
        pr.v = v;
        break;
      }
    }
    pr.p = eval_face(f, pr.u, pr.v).p;
    pr.distance = (pr.p - p).norm();
    return pr;
  }

  std::array<double, 2> face_curvatures(Index, double, double) const override { return {0, 0}; }
};

// Appends a boundary node to the mesh (owned by curve 0, as a curve mesher's node would be) and
// returns its id.
inline Index add_boundary_node(Mesh& mesh, const Vec3& p) {
  return mesh.nodes.add(p, {OwnerDim::kCurve, 0, 0.0, 0.0});
}

// Builds a FaceBoundary loop from (u, v) points on face f; `ids` (same length) gives existing mesh
// node ids (kNone: a new node is added at the point). `vertex` marks the CAD vertices.
struct LoopBuilder {
  const AnalyticCad& cad;
  Mesh& mesh;
  FaceBoundary b;
  LoopBuilder(const AnalyticCad& c, Mesh& m, Index face) : cad(c), mesh(m) { b.face = face; }
  Index node(double u, double v) { return add_boundary_node(mesh, cad.eval_face(b.face, u, v).p); }
  void entry(Index id, double u, double v, bool vertex = false) {
    if (vertex) b.vertex_positions.push_back(static_cast<Index>(b.loop_nodes.size()));
    b.loop_nodes.push_back(id);
    b.u.push_back(u);
    b.v.push_back(v);
  }
  void end_loop() { b.loop_offsets.push_back(static_cast<Index>(b.loop_nodes.size())); }
};

}  // namespace geode::test
