#include "mesher/grid/place_on_boundary.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "mesher/core/topology.h"

namespace geode {

BoundaryPlacer::BoundaryPlacer(const Mesh& mesh, const CadQuery* cad, double flat_angle_deg,
                               int max_steps)
    : mesh_(mesh), cad_(cad), max_steps_(max_steps) {
  const Index nn = mesh.nodes.size();
  Vec3 lo = Vec3::Constant(1e300), hi = -lo;
  for (Index i = 0; i < nn; ++i) { lo = lo.cwiseMin(mesh.nodes.point(i)); hi = hi.cwiseMax(mesh.nodes.point(i)); }
  diagonal_ = nn ? std::max((hi - lo).norm(), 1e-300) : 1.0;
  const BoundaryFaces bf = boundary_faces(build_faces(mesh.hexes));
  // Per node, the unit normals of its boundary quads, then clustered by angle in quad order.
  std::vector<std::vector<Vec3>> per(nn);
  for (const Quad& q : bf.quads) {
    const Vec3 a = mesh.nodes.point(q[2]) - mesh.nodes.point(q[0]);
    const Vec3 b = mesh.nodes.point(q[3]) - mesh.nodes.point(q[1]);
    const Vec3 n = a.cross(b);
    if (n.norm() <= 0) continue;
    for (Index v : q) per[v].push_back(n.normalized());
  }
  const double cos_flat = std::cos(flat_angle_deg * std::acos(-1.0) / 180.0);
  normal_offsets_.assign(nn + 1, 0);
  for (Index v = 0; v < nn; ++v) {
    std::vector<Vec3> cl;
    for (const Vec3& n : per[v]) {
      bool merged = false;
      for (Vec3& c : cl)
        if (c.normalized().dot(n) >= cos_flat) { c += n; merged = true; break; }
      if (!merged) cl.push_back(n);
    }
    for (const Vec3& c : cl) normals_.push_back(c.normalized());
    normal_offsets_[v + 1] = static_cast<Index>(normals_.size());
  }
}

void BoundaryPlacer::constraint_rows(Index v, const Vec3& x, std::vector<Row>& rows) const {
  const Owner o = mesh_.nodes.owner(v);
  const Vec3 p0 = mesh_.nodes.point(v);
  if (o.dim == OwnerDim::kVertex) {
    const Vec3 q = cad_ ? cad_->vertex_point(o.id) : p0;
    for (int a = 0; a < 3; ++a) rows.push_back({Vec3::Unit(a), q[a]});
    return;
  }
  if (cad_ && o.dim == OwnerDim::kSurface) {
    const Projection pr = cad_->project_to_face(o.id, x, std::array<double, 2>{o.u, o.v});
    if (pr.ok) {
      const Vec3 n = cad_->eval_face(o.id, pr.u, pr.v).normal;
      rows.push_back({n, n.dot(pr.p)});
      return;
    }
  }
  if (cad_ && o.dim == OwnerDim::kCurve) {
    const Projection pr = cad_->project_to_curve(o.id, x, o.u);
    if (pr.ok) {
      const Vec3 t = cad_->eval_curve(o.id, pr.u).d1.normalized();
      const Vec3 a = (std::abs(t.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(t).normalized();
      const Vec3 b = t.cross(a);
      rows.push_back({a, a.dot(pr.p)});
      rows.push_back({b, b.dot(pr.p)});
      return;
    }
  }
  for (Index k = normal_offsets_[v]; k < normal_offsets_[v + 1]; ++k)
    rows.push_back({normals_[k], normals_[k].dot(p0)});
}

std::optional<Vec3> BoundaryPlacer::place(Index v, const Vec3& target, const CutSurface* surface,
                                          SurfacePoint* at) const {
  Vec3 x = target;
  SurfacePoint sp;
  std::vector<Row> rows;
  double residual = 0.0;
  for (int it = 0; it <= max_steps_; ++it) {
    rows.clear();
    constraint_rows(v, x, rows);
    if (surface) {
      sp = surface->closest(x);
      if (!sp.ok) return std::nullopt;
      rows.push_back({sp.normal, sp.normal.dot(sp.p)});
    }
    Eigen::MatrixXd A(rows.size(), 3);
    Eigen::VectorXd r(rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
      A.row(i) = rows[i].n.transpose();
      r[i] = rows[i].n.dot(x) - rows[i].b;
    }
    residual = rows.empty() ? 0.0 : r.cwiseAbs().maxCoeff();
    if (residual <= 1e-15 * diagonal_ || it == max_steps_) break;
    // The least-norm step onto all tangent planes (least squares where they conflict).
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinU | Eigen::ComputeThinV);
    const Vec3 dx = svd.solve(r);
    x -= dx;
    if (dx.norm() <= 1e-16 * diagonal_) {
      rows.clear();
      break;
    }
  }
  if (residual > 1e-9 * diagonal_) return std::nullopt;
  if (surface && at) *at = surface->closest(x);
  return x;
}

Owner BoundaryPlacer::owner_at(Index v, const Vec3& p) const {
  Owner o = mesh_.nodes.owner(v);
  if (!cad_) return o;
  if (o.dim == OwnerDim::kSurface) {
    const Projection pr = cad_->project_to_face(o.id, p, std::array<double, 2>{o.u, o.v});
    if (pr.ok) { o.u = pr.u; o.v = pr.v; }
  } else if (o.dim == OwnerDim::kCurve) {
    const Projection pr = cad_->project_to_curve(o.id, p, o.u);
    if (pr.ok) o.u = pr.u;
  }
  return o;
}

}  // namespace geode
