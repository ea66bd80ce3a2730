#include "mesher/volume/sweep/lsq_projection.h"

#include <Eigen/Geometry>
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace geode::volume {

Vec3 loop_area_vector(const std::vector<Vec3>& p, const std::vector<std::array<Index, 2>>& edges) {
  Vec3 c = Vec3::Zero();
  for (const Vec3& q : p) c += q;
  c /= std::max<std::size_t>(p.size(), 1);
  Vec3 a = Vec3::Zero();
  for (const auto& e : edges) a += (p[e[0]] - c).cross(p[e[1]] - c);
  return 0.5 * a;
}

AffineFit fit_affine(const std::vector<Vec3>& x, const std::vector<Vec3>& y,
                     const std::vector<std::array<Index, 2>>& edges) {
  AffineFit f;
  const std::size_t n = x.size();
  for (std::size_t i = 0; i < n; ++i) { f.cx += x[i]; f.cy += y[i]; }
  f.cx /= double(n);
  f.cy /= double(n);
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero(), R = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 a = x[i] - f.cx, b = y[i] - f.cy;
    M += a * a.transpose();
    R += b * a.transpose();
  }
  // The area vectors as one correspondence of weight n, scaled to the sections' size so it has
  // the weight of a typical boundary node: nx * sx -> ny * sy.
  const Vec3 ax = loop_area_vector(x, edges), ay = loop_area_vector(y, edges);
  const double sx = std::sqrt(ax.norm()), sy = std::sqrt(ay.norm());
  if (sx > 0 && sy > 0) {
    const Vec3 nx = ax.normalized() * std::sqrt(M.trace() / double(n)),
               ny = ay.normalized() * std::sqrt(M.trace() / double(n)) * (sy / sx);
    M += double(n) * nx * nx.transpose();
    R += double(n) * ny * nx.transpose();
  }
  // A M = R; M is symmetric positive definite once the area term is in.
  f.A = M.ldlt().solve(R.transpose()).transpose();
  f.residual.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    f.residual[i] = y[i] - f(x[i]);
    f.max_residual = std::max(f.max_residual, f.residual[i].norm());
  }
  return f;
}

Vec3 project_point(const AffineFit& f, const std::vector<Vec3>& x, const Vec3& p) {
  Vec3 q = f(p);
  if (f.max_residual <= 0) return q;
  Vec3 num = Vec3::Zero();
  double den = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double d2 = (p - x[i]).squaredNorm();
    if (d2 <= 0) return q + f.residual[i];
    const double w = 1.0 / d2;
    num += w * f.residual[i];
    den += w;
  }
  return q + num / den;
}

}  // namespace geode::volume
