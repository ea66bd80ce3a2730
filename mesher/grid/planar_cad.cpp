#include "mesher/grid/planar_cad.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "mesher/core/topology.h"

namespace geode {
namespace {
constexpr double kBig = std::numeric_limits<double>::max() / 4;
}

PlanarCad::PlanarCad(const CadQuery* base) : base_(base) {
  if (base) { bv_ = base->num_vertices(); bc_ = base->num_curves(); bf_ = base->num_faces(); }
}

Index PlanarCad::add_plane(const Vec3& point, const Vec3& normal) {
  Plane p;
  p.o = point;
  p.n = normal.normalized();
  const Vec3 a = std::abs(p.n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  p.ex = (a - a.dot(p.n) * p.n).normalized();
  p.ey = p.n.cross(p.ex);
  planes_.push_back(p);
  return bf_ + static_cast<Index>(planes_.size()) - 1;
}

Index PlanarCad::add_line(const Vec3& point, const Vec3& dir, Index f0, Index f1) {
  lines_.push_back({point, dir.normalized(), f0, f1});
  return bc_ + static_cast<Index>(lines_.size()) - 1;
}

Index PlanarCad::num_vertices() const { return bv_; }
Index PlanarCad::num_curves() const { return bc_ + static_cast<Index>(lines_.size()); }
Index PlanarCad::num_faces() const { return bf_ + static_cast<Index>(planes_.size()); }
Index PlanarCad::num_volumes() const { return base_ ? base_->num_volumes() : 1; }
Vec3 PlanarCad::vertex_point(Index v) const { return base_->vertex_point(v); }

ParamRange PlanarCad::curve_range(Index c) const {
  return c < bc_ ? base_->curve_range(c) : ParamRange{-kBig, kBig};
}
CurveEval PlanarCad::eval_curve(Index c, double t) const {
  if (c < bc_) return base_->eval_curve(c, t);
  const Line& l = lines_[c - bc_];
  return {l.o + t * l.d, l.d, Vec3::Zero()};
}
Projection PlanarCad::project_to_curve(Index c, const Vec3& p, std::optional<double> t) const {
  if (c < bc_) return base_->project_to_curve(c, p, t);
  const Line& l = lines_[c - bc_];
  Projection r;
  r.ok = true;
  r.u = (p - l.o).dot(l.d);
  r.p = l.o + r.u * l.d;
  r.distance = (r.p - p).norm();
  r.entity = c;
  return r;
}
std::array<ParamRange, 2> PlanarCad::face_range(Index f) const {
  if (f < bf_) return base_->face_range(f);
  return {ParamRange{-kBig, kBig}, ParamRange{-kBig, kBig}};
}
FaceEval PlanarCad::eval_face(Index f, double u, double v) const {
  if (f < bf_) return base_->eval_face(f, u, v);
  const Plane& p = planes_[f - bf_];
  FaceEval e;
  e.p = p.o + u * p.ex + v * p.ey;
  e.du = p.ex;
  e.dv = p.ey;
  e.duu = e.duv = e.dvv = Vec3::Zero();
  e.normal = p.n;
  return e;
}
Projection PlanarCad::project_to_face(Index f, const Vec3& x,
                                      std::optional<std::array<double, 2>> hint) const {
  if (f < bf_) return base_->project_to_face(f, x, hint);
  const Plane& p = planes_[f - bf_];
  Projection r;
  r.ok = true;
  r.u = (x - p.o).dot(p.ex);
  r.v = (x - p.o).dot(p.ey);
  r.p = p.o + r.u * p.ex + r.v * p.ey;
  r.distance = (r.p - x).norm();
  r.entity = f;
  return r;
}
std::array<double, 2> PlanarCad::face_curvatures(Index f, double u, double v) const {
  return f < bf_ ? base_->face_curvatures(f, u, v) : std::array<double, 2>{0.0, 0.0};
}
std::vector<Index> PlanarCad::curves_of_face(Index f) const {
  if (f < bf_) return base_->curves_of_face(f);
  std::vector<Index> c;
  for (std::size_t i = 0; i < lines_.size(); ++i)
    if (lines_[i].f0 == f || lines_[i].f1 == f) c.push_back(bc_ + static_cast<Index>(i));
  return c;
}
std::vector<Index> PlanarCad::faces_of_volume(Index v) const {
  return base_ ? base_->faces_of_volume(v) : std::vector<Index>{};
}
std::vector<Index> PlanarCad::faces_of_curve(Index c) const {
  if (c < bc_) return base_->faces_of_curve(c);
  return {lines_[c - bc_].f0, lines_[c - bc_].f1};
}
std::array<Index, 2> PlanarCad::vertices_of_curve(Index c) const {
  return c < bc_ ? base_->vertices_of_curve(c) : std::array<Index, 2>{kNone, kNone};
}
std::vector<FaceLoop> PlanarCad::face_loops(Index f) const {
  return f < bf_ ? base_->face_loops(f) : std::vector<FaceLoop>{};
}
std::vector<Index> PlanarCad::curves_of_vertex(Index v) const { return base_->curves_of_vertex(v); }

std::unique_ptr<CadQuery> plane_cad_query(const CadQuery* base, const Vec3& point, const Vec3& normal) {
  auto c = std::make_unique<PlanarCad>(base);
  c->add_plane(point, normal);
  return c;
}

Index own_flat_boundary(Mesh& mesh, PlanarCad& cad, double angle_deg) {
  const Index nn = mesh.nodes.size();
  if (nn == 0) return 0;
  Vec3 lo = mesh.nodes.point(0), hi = lo;
  for (Index i = 0; i < nn; ++i) { lo = lo.cwiseMin(mesh.nodes.point(i)); hi = hi.cwiseMax(mesh.nodes.point(i)); }
  const double tol = 1e-9 * std::max((hi - lo).norm(), 1e-300);
  const double cos_tol = std::cos(angle_deg * std::acos(-1.0) / 180.0);
  const BoundaryFaces bf = boundary_faces(build_faces(mesh.hexes));
  // Group the boundary quads into planes: same unit normal (1e-9) and offset (tol).
  std::vector<std::pair<Vec3, double>> planes;
  std::vector<Index> quad_plane(bf.quads.size(), kNone);
  for (std::size_t q = 0; q < bf.quads.size(); ++q) {
    const auto& Q = bf.quads[q];
    const Vec3 n = (mesh.nodes.point(Q[2]) - mesh.nodes.point(Q[0]))
                       .cross(mesh.nodes.point(Q[3]) - mesh.nodes.point(Q[1])).normalized();
    bool flat = true;
    for (Index v : Q) flat = flat && std::abs(n.dot(mesh.nodes.point(v) - mesh.nodes.point(Q[0]))) <= tol;
    if (!flat) continue;
    const double d = n.dot(mesh.nodes.point(Q[0]));
    Index k = 0;
    for (; k < static_cast<Index>(planes.size()); ++k)
      if (planes[k].first.dot(n) > 1 - 1e-9 && std::abs(planes[k].second - d) <= tol) break;
    if (k == static_cast<Index>(planes.size())) planes.push_back({n, d});
    quad_plane[q] = k;
  }
  std::vector<Index> face_id(planes.size(), kNone);
  std::vector<std::vector<Index>> node_planes(nn);
  std::vector<char> unflat(nn, 0);
  for (std::size_t q = 0; q < bf.quads.size(); ++q)
    for (Index v : bf.quads[q]) {
      if (quad_plane[q] == kNone) { unflat[v] = 1; continue; }
      node_planes[v].push_back(quad_plane[q]);
    }
  std::map<std::pair<Index, Index>, Index> line_id;
  Index given = 0;
  for (Index v = 0; v < nn; ++v) {
    auto& ps = node_planes[v];
    const OwnerDim d = mesh.nodes.owner_dim[v];
    if (ps.empty() || unflat[v] || !(d == OwnerDim::kNone || d == OwnerDim::kVolume)) continue;
    std::sort(ps.begin(), ps.end());
    ps.erase(std::unique(ps.begin(), ps.end()), ps.end());
    // Planes within the angle of each other at this node are one face (a kink below angle_deg
    // is not a curve): keep such a node fixed rather than slide it on either plane.
    if (ps.size() == 2 && planes[ps[0]].first.dot(planes[ps[1]].first) >= cos_tol) continue;
    if (ps.size() > 2) continue;
    for (Index p : ps)
      if (face_id[p] == kNone) face_id[p] = cad.add_plane(planes[p].second * planes[p].first, planes[p].first);
    const Vec3 x = mesh.nodes.point(v);
    if (ps.size() == 1) {
      const Projection pr = cad.project_to_face(face_id[ps[0]], x, std::nullopt);
      mesh.nodes.set_owner(v, {OwnerDim::kSurface, face_id[ps[0]], pr.u, pr.v});
    } else {
      auto it = line_id.find({ps[0], ps[1]});
      if (it == line_id.end()) {
        const Vec3 dir = planes[ps[0]].first.cross(planes[ps[1]].first);
        it = line_id.emplace(std::make_pair(ps[0], ps[1]), cad.add_line(x, dir, face_id[ps[0]], face_id[ps[1]])).first;
      }
      const Projection pr = cad.project_to_curve(it->second, x, std::nullopt);
      mesh.nodes.set_owner(v, {OwnerDim::kCurve, it->second, pr.u, 0});
    }
    ++given;
  }
  return given;
}

void drop_planar_owners(Mesh& mesh, const PlanarCad& cad, Index keep_faces) {
  for (Index v = 0; v < mesh.nodes.size(); ++v) {
    const OwnerDim d = mesh.nodes.owner_dim[v];
    const Index id = mesh.nodes.owner_id[v];
    if ((d == OwnerDim::kSurface && id >= keep_faces) || (d == OwnerDim::kCurve && id >= cad.base_curves()))
      mesh.nodes.set_owner(v, {});
  }
}

}  // namespace geode
