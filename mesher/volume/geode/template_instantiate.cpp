// See template_instantiate.h.
#include "mesher/volume/geode/template_instantiate.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "mesher/core/hex_table.h"
#include "mesher/volume/geode/trilinear.h"

namespace geode {
namespace {

bool at(double v, double w) { return std::abs(v - w) < 1e-12; }

}  // namespace

Vec3 project_to_bilinear(const std::array<Vec3, 4>& q, const Vec3& p, double u, double v) {
  for (int it = 0; it < 20; ++it) {
    const Vec3 x = (1 - u) * (1 - v) * q[0] + u * (1 - v) * q[1] + u * v * q[2] + (1 - u) * v * q[3];
    const Vec3 xu = (1 - v) * (q[1] - q[0]) + v * (q[2] - q[3]);
    const Vec3 xv = (1 - u) * (q[3] - q[0]) + u * (q[2] - q[1]);
    Eigen::Matrix<double, 3, 2> J;
    J << xu, xv;
    const Eigen::Vector2d d = (J.transpose() * J).ldlt().solve(J.transpose() * (p - x));
    u = std::clamp(u + d[0], 0.0, 1.0);
    v = std::clamp(v + d[1], 0.0, 1.0);
    if (d.norm() < 1e-14) break;
  }
  return (1 - u) * (1 - v) * q[0] + u * (1 - v) * q[1] + u * v * q[2] + (1 - u) * v * q[3];
}

InstantiateResult instantiate_template(const std::array<Vec3, 8>& host,
                                       const CanonicalTemplate& templ,
                                       const InstantiateOptions& opt) {
  InstantiateResult r;
  const int n = static_cast<int>(templ.points.size());
  r.points.resize(n);
  std::vector<NodeMove> moves(n);
  for (int i = 0; i < n; ++i) {
    const Vec3& s = templ.points[i];
    r.points[i] = trilinear_point(host, s);
    std::vector<int> sides;  // host sides the canonical point lies on
    for (int f = 0; f < 6; ++f) {
      const int axis = kHexFaceAxis[f];
      if (at(s[axis], kHexCornerRef[kHexFaces[f][0]][axis])) sides.push_back(f);
    }
    if (sides.empty()) {
      moves[i] = NodeMove::free();
    } else if (sides.size() == 1) {
      const int f = sides[0];
      std::array<Vec3, 4> q;
      for (int k = 0; k < 4; ++k) q[k] = host[kHexFaces[f][k]];
      NodeMove m;
      m.kind = NodeMove::Kind::kProjected;
      m.a = (q[1] - q[0] + q[2] - q[3]).normalized();
      m.b = (q[3] - q[0] + q[2] - q[1]).normalized();
      if (opt.side_projector[f]) {
        m.project = opt.side_projector[f];
        r.points[i] = m.project(r.points[i]);
      } else {
        m.project = [q](const Vec3& p) { return project_to_bilinear(q, p); };
      }
      moves[i] = m;
    } else if (sides.size() == 2) {
      // The host edge shared by the two sides: the corners on both.
      std::vector<int> ends;
      for (int c : kHexFaces[sides[0]])
        if (std::count(kHexFaces[sides[1]].begin(), kHexFaces[sides[1]].end(), c)) ends.push_back(c);
      moves[i] = NodeMove::line(host[ends[1]] - host[ends[0]]);
    } else {
      moves[i] = NodeMove::fixed();
    }
  }
  r.mapped_min_sj = min_scaled_jacobian(r.points, templ.hexes);
  r.min_sj = r.mapped_min_sj;
  if (opt.optimize) {
    r.min_sj = maximize_min_scaled_jacobian(r.points, templ.hexes, moves, opt.optimizer).after;
  }
  return r;
}

}  // namespace geode
