#include "mesher/surface/apex_cap.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>

namespace geode::surface {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kRing = 8;  // ring edges: 2 per fan quad, 4 quads

using UV = std::array<double, 2>;

UV lerp(const UV& a, const UV& b, double s) {
  return {a[0] + (b[0] - a[0]) * s, a[1] + (b[1] - a[1]) * s};
}

struct ApexAt {
  Index loop = kNone, k = 0;  // entries k .. k + 3 (cyclically) of the loop are X, A, A, X
};

// The entries X, A, A, X with A owned by a vertex and X not (the seam's node next to the apex).
ApexAt find_apex(const FaceBoundary& b, const Mesh& mesh) {
  for (Index l = 0; l < b.num_loops(); ++l) {
    const Index lo = b.loop_offsets[l], n = b.loop_offsets[l + 1] - lo;
    if (n < 6) continue;
    for (Index k = 0; k < n; ++k) {
      const Index x = b.loop_nodes[lo + k], a = b.loop_nodes[lo + (k + 1) % n];
      if (b.loop_nodes[lo + (k + 2) % n] != a || b.loop_nodes[lo + (k + 3) % n] != x || x == a)
        continue;
      if (mesh.nodes.owner_dim[a] != OwnerDim::kVertex) continue;
      return {l, k};
    }
  }
  return {};
}

// `b` with loop l's entries rotated to start at its entry k (a loop is cyclic).
FaceBoundary rotate_loop(const FaceBoundary& b, Index l, Index k) {
  FaceBoundary r = b;
  const Index lo = b.loop_offsets[l], n = b.loop_offsets[l + 1] - lo;
  for (Index j = 0; j < n; ++j) {
    const Index from = lo + (j + k) % n;
    r.loop_nodes[lo + j] = b.loop_nodes[from];
    r.u[lo + j] = b.u[from];
    r.v[lo + j] = b.v[from];
  }
  r.vertex_positions.clear();
  for (Index vp : b.vertex_positions)
    r.vertex_positions.push_back(vp >= lo && vp < lo + n ? lo + (vp - lo - k + n) % n : vp);
  std::sort(r.vertex_positions.begin(), r.vertex_positions.end());
  return r;
}

// Total angle around the apex on the face: the turning of the direction from A to the point at
// parameter s between the seam node's two sides (s in [0, 1]), at the seam node's distance.
double total_angle(const CadQuery& cad, Index face, const Vec3& A, const UV& x0, const UV& x1) {
  constexpr int kSamples = 64;
  double sum = 0.0;
  Vec3 prev = Vec3::Zero();
  for (int k = 0; k <= kSamples; ++k) {
    const double s = static_cast<double>(k) / kSamples;
    const UV x = lerp(x0, x1, s);
    const Vec3 d = cad.eval_face(face, x[0], x[1]).p - A;
    if (!(d.norm() > 0.0)) return 2 * kPi;
    const Vec3 u = d.normalized();
    if (k > 0) sum += std::acos(std::clamp(prev.dot(u), -1.0, 1.0));
    prev = u;
  }
  return sum;
}

}  // namespace

bool apex_cap(const CadQuery& cad, const FaceBoundary& b, Mesh& mesh, const ApexCapOptions& opt,
              ApexCap& out) {
  const ApexAt at = find_apex(b, mesh);
  if (at.loop == kNone) return false;
  const FaceBoundary rb = rotate_loop(b, at.loop, at.k);
  const Index i = rb.loop_offsets[at.loop];
  const Index x = rb.loop_nodes[i], apex = rb.loop_nodes[i + 1];
  const Vec3 A = mesh.nodes.point(apex), X = mesh.nodes.point(x);
  const double rho = (X - A).norm();
  if (!(rho > 0.0)) return false;
  const UV x0{rb.u[i], rb.v[i]}, a0{rb.u[i + 1], rb.v[i + 1]}, a1{rb.u[i + 2], rb.v[i + 2]},
      x1{rb.u[i + 3], rb.v[i + 3]};
  const double T = total_angle(cad, b.face, A, x0, x1);
  if (!(T > 0.0) || T >= opt.max_total_angle_frac * 2 * kPi) return false;
  const double alpha = T / kRing, beta = (kPi - alpha) / 3.0;
  const double far = std::cos(alpha) + std::sin(alpha) / std::tan(beta);  // d / rho
  // Ring nodes 1..7 between the seam node's two sides; odd ones at d, even ones at rho.
  std::array<Vec3, kRing + 1> p;
  std::array<UV, kRing + 1> uv;
  p[0] = p[kRing] = X;
  uv[0] = x0;
  uv[kRing] = x1;
  const auto range = cad.face_range(b.face);
  for (int j = 1; j < kRing; ++j) {
    const double s = static_cast<double>(j) / kRing, f = (j % 2) ? far : 1.0;
    const UV a = lerp(a0, a1, s), xs = lerp(x0, x1, s);
    uv[j] = {a[0] + (xs[0] - a[0]) * f, a[1] + (xs[1] - a[1]) * f};
    for (int c = 0; c < 2; ++c)
      if (uv[j][c] < range[c].lo || uv[j][c] > range[c].hi) return false;
    p[j] = cad.eval_face(b.face, uv[j][0], uv[j][1]).p;
    const Projection pr = cad.project_to_face(b.face, p[j], uv[j]);
    if (!pr.ok || pr.distance > opt.on_face_rel * rho) return false;
  }
  // Every kite must turn the same way about the face's normal at its outer corner (none folded).
  double side = 0.0;
  for (int q = 0; q < kRing / 2; ++q) {
    const int j = 2 * q;
    const Vec3 n = cad.eval_face(b.face, uv[j + 1][0], uv[j + 1][1]).normal;
    // (A, R(j+2), R(j+1), R(j)) walks the ring against the loop: the cap is on the left.
    const Vec3 c = (p[j + 1] - A).cross(p[j] - p[j + 2]);
    const double w = c.dot(n);
    if (!(std::abs(w) > 0.1 * c.norm()) || w * side < 0.0) return false;
    side = w;
  }
  out = {};
  out.apex = apex;
  out.total_angle = T;
  std::array<Index, kRing + 1> node;
  node[0] = node[kRing] = x;
  for (int j = 1; j < kRing; ++j)
    node[j] = mesh.nodes.add(p[j], {OwnerDim::kSurface, b.face, uv[j][0], uv[j][1]});
  for (int q = 0; q < kRing / 2; ++q)
    out.quads.push_back({apex, node[2 * q + 2], node[2 * q + 1], node[2 * q]});
  // The boundary with A, A replaced by R1 .. R7.
  FaceBoundary& r = out.rest;
  r.face = b.face;
  r.loop_offsets = rb.loop_offsets;
  r.loop_nodes.assign(rb.loop_nodes.begin(), rb.loop_nodes.begin() + i + 1);
  r.u.assign(rb.u.begin(), rb.u.begin() + i + 1);
  r.v.assign(rb.v.begin(), rb.v.begin() + i + 1);
  for (int j = 1; j < kRing; ++j) {
    r.loop_nodes.push_back(node[j]);
    r.u.push_back(uv[j][0]);
    r.v.push_back(uv[j][1]);
  }
  r.loop_nodes.insert(r.loop_nodes.end(), rb.loop_nodes.begin() + i + 3, rb.loop_nodes.end());
  r.u.insert(r.u.end(), rb.u.begin() + i + 3, rb.u.end());
  r.v.insert(r.v.end(), rb.v.begin() + i + 3, rb.v.end());
  const Index grow = kRing - 1 - 2;
  for (Index l = 1; l < static_cast<Index>(r.loop_offsets.size()); ++l)
    if (r.loop_offsets[l] > i) r.loop_offsets[l] += grow;
  for (Index vp : rb.vertex_positions) {
    if (vp == i + 1 || vp == i + 2) continue;  // the apex is no longer on the boundary
    r.vertex_positions.push_back(vp > i + 2 ? vp + grow : vp);
  }
  return true;
}

}  // namespace geode::surface
