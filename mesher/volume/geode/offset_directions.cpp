// See offset_directions.h.
#include "mesher/volume/geode/offset_directions.h"

#include <Eigen/Geometry>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace geode {

void node_quads(const Mesh& mesh, std::vector<Index>& offsets, std::vector<Index>& quads) {
  offsets.assign(mesh.nodes.size() + 1, 0);
  for (const Quad& q : mesh.quads)
    for (Index n : q) ++offsets[n + 1];
  for (Index i = 0; i < mesh.nodes.size(); ++i) offsets[i + 1] += offsets[i];
  quads.assign(offsets.back(), kNone);
  std::vector<Index> fill(offsets.begin(), offsets.end() - 1);
  for (Index q = 0; q < mesh.num_quads(); ++q)
    for (Index n : mesh.quads[q]) quads[fill[n]++] = q;
}

namespace {

// Least-squares direction from face groups (inward unit normals n_f, weights w_f).
Vec3 solve_direction(const std::vector<Vec3>& normals, const std::vector<double>& weights,
                     const OffsetDirectionOptions& opt) {
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Vec3 b = Vec3::Zero();
  for (std::size_t f = 0; f < normals.size(); ++f) {
    a += weights[f] * normals[f] * normals[f].transpose();
    b += weights[f] * normals[f];
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(a);
  const double lmax = es.eigenvalues().maxCoeff();
  if (!(lmax > 0)) return Vec3::Zero();
  auto solve = [&](double tol) {
    Vec3 d = Vec3::Zero();
    for (int k = 0; k < 3; ++k) {
      const double l = es.eigenvalues()[k];
      if (l <= tol * lmax) continue;
      const Vec3 e = es.eigenvectors().col(k);
      d += (e.dot(b) / l) * e;
    }
    return d;
  };
  auto least_offset = [&](const Vec3& d) {
    double m = INFINITY;
    for (const Vec3& n : normals) m = std::min(m, n.dot(d));
    return m;
  };
  Vec3 d = solve(opt.rank_tolerance);
  // Dropping small eigenvalues is right for nearly parallel normals (a smooth face: the small one
  // is across their difference). At a sharp wedge the normals are nearly opposite and the small
  // eigenvalue is along their sum, the bisector: dropping it leaves a direction that leaves the
  // solid through one of the faces (measured on square_duct.brep's 31-degree edge). Keep the full
  // rank when some face would not be offset inward by at least half.
  if (least_offset(d) < 0.5) d = solve(1e-9);
  const double len = d.norm();
  if (len > opt.max_length) d *= opt.max_length / len;
  return d;
}

// The angle-weighted inward corner normal of quad q at its corner k, and the corner angle.
void corner_normal(const Mesh& mesh, const Quad& q, int k, Vec3& n, double& angle) {
  const Vec3 p = mesh.nodes.point(q[k]);
  const Vec3 a = mesh.nodes.point(q[(k + 1) % 4]) - p;
  const Vec3 b = mesh.nodes.point(q[(k + 3) % 4]) - p;
  const Vec3 c = a.cross(b);  // outward for a counter-clockwise quad
  const double cn = c.norm();
  angle = std::atan2(cn, a.dot(b));
  n = cn > 0 ? Vec3(-c / cn) : Vec3::Zero();
}

}  // namespace

std::vector<Vec3> offset_directions(const Mesh& mesh, const OffsetDirectionOptions& opt) {
  std::vector<Index> off, inc;
  node_quads(mesh, off, inc);
  const Index nn = mesh.nodes.size();
  std::vector<Vec3> dir(nn, Vec3::Zero());
  std::vector<Index> group_face;
  std::vector<Vec3> normals;
  std::vector<double> weights;
  for (Index i = 0; i < nn; ++i) {
    group_face.clear(); normals.clear(); weights.clear();
    for (Index j = off[i]; j < off[i + 1]; ++j) {
      const Index qi = inc[j];
      const Quad& q = mesh.quads[qi];
      const int k = static_cast<int>(std::find(q.begin(), q.end(), i) - q.begin());
      Vec3 n; double ang;
      corner_normal(mesh, q, k, n, ang);
      const Index face = qi < static_cast<Index>(mesh.quad_face.size()) ? mesh.quad_face[qi] : kNone;
      auto it = face == kNone ? group_face.end()
                              : std::find(group_face.begin(), group_face.end(), face);
      if (it == group_face.end()) {
        group_face.push_back(face); normals.push_back(ang * n); weights.push_back(ang);
      } else {
        const std::size_t g = it - group_face.begin();
        normals[g] += ang * n; weights[g] += ang;
      }
    }
    for (Vec3& n : normals) n = n.norm() > 0 ? Vec3(n.normalized()) : Vec3::Zero();
    if (!normals.empty()) dir[i] = solve_direction(normals, weights, opt);
  }
  // Smooth the directions of face-interior nodes (features keep the least-squares solution).
  for (int pass = 0; pass < opt.smoothing_passes; ++pass) {
    std::vector<Vec3> next = dir;
    for (Index i = 0; i < nn; ++i) {
      if (mesh.nodes.owner_dim[i] != OwnerDim::kSurface || off[i] == off[i + 1]) continue;
      Vec3 mean = Vec3::Zero();
      int cnt = 0;
      for (Index j = off[i]; j < off[i + 1]; ++j) {
        const Quad& q = mesh.quads[inc[j]];
        const int k = static_cast<int>(std::find(q.begin(), q.end(), i) - q.begin());
        mean += dir[q[(k + 1) % 4]] + dir[q[(k + 3) % 4]];
        cnt += 2;
      }
      mean /= cnt;
      // Keep the node's own length (the face plane offset), blend the direction only.
      const double len = dir[i].norm();
      Vec3 d = (1 - opt.smoothing_weight) * dir[i] + opt.smoothing_weight * mean;
      if (d.norm() > 0) next[i] = d.normalized() * len;
    }
    dir.swap(next);
  }
  return dir;
}

}  // namespace geode
