#include "mesher/surface/map.h"

#include <string>

namespace geode::surface {
namespace {

// Normalised 3D arc length at each node of a side (first 0, last 1).
std::vector<double> arc_fractions(const LocalMesh& lm, const std::vector<Index>& side) {
  std::vector<double> s(side.size(), 0.0);
  for (std::size_t k = 1; k < side.size(); ++k)
    s[k] = s[k - 1] + (lm.p[side[k]] - lm.p[side[k - 1]]).norm();
  const double total = s.back();
  for (double& x : s) x = total > 0 ? x / total : 0.0;
  if (total <= 0)
    for (std::size_t k = 0; k < s.size(); ++k) s[k] = double(k) / double(s.size() - 1);
  return s;
}

}  // namespace

Status map_face(const CadQuery& cad, const FaceBoundary& b, const Mesh& mesh, const MapSides& sides,
                LocalMesh& lm) {
  if (!sides.counts_match())
    return Status::Failed("map: face " + std::to_string(b.face) + " has unequal opposite sides");
  const Index I = sides.counts[0], J = sides.counts[1];
  const Index n = b.loop_offsets[1];
  auto loops = add_boundary_loops(cad, b, mesh, false, lm);
  const std::vector<Index>& loop = loops[0];
  const auto at = [&](Index c, Index k) { return loop[(sides.corners[c] + k) % n]; };
  // Sides as grid lines: bottom (j=0) and top (j=J) by i, left (i=0) and right (i=I) by j.
  std::vector<Index> bottom(I + 1), top(I + 1), left(J + 1), right(J + 1);
  for (Index i = 0; i <= I; ++i) { bottom[i] = at(0, i); top[i] = at(2, I - i); }
  for (Index j = 0; j <= J; ++j) { right[j] = at(1, j); left[j] = at(3, J - j); }
  const auto sb = arc_fractions(lm, bottom), st = arc_fractions(lm, top);
  const auto tl = arc_fractions(lm, left), tr = arc_fractions(lm, right);
  std::vector<Index> grid((I + 1) * (J + 1), kNone);
  const auto id = [&](Index i, Index j) -> Index& { return grid[j * (I + 1) + i]; };
  for (Index i = 0; i <= I; ++i) { id(i, 0) = bottom[i]; id(i, J) = top[i]; }
  for (Index j = 0; j <= J; ++j) { id(0, j) = left[j]; id(I, j) = right[j]; }
  const auto uv = [&](Index node) { return Eigen::Vector2d(lm.uv[node][0], lm.uv[node][1]); };
  const Eigen::Vector2d c00 = uv(bottom[0]), c10 = uv(bottom[I]), c11 = uv(top[I]), c01 = uv(top[0]);
  for (Index j = 1; j < J; ++j) {
    for (Index i = 1; i < I; ++i) {
      // (s, t): where the line joining bottom[i] to top[i] meets the one joining left[j] to
      // right[j] in the unit square of arc-length fractions (a fixed point, contracting).
      double s = sb[i], t = tl[j];
      for (int it = 0; it < 20; ++it) {
        s = (1 - t) * sb[i] + t * st[i];
        t = (1 - s) * tl[j] + s * tr[j];
      }
      const Eigen::Vector2d w = (1 - t) * uv(bottom[i]) + t * uv(top[i]) + (1 - s) * uv(left[j]) +
                                s * uv(right[j]) -
                                ((1 - s) * (1 - t) * c00 + s * (1 - t) * c10 + s * t * c11 +
                                 (1 - s) * t * c01);
      const FaceEval e = cad.eval_face(b.face, w[0], w[1]);
      id(i, j) = lm.add(e.p, face_normal(cad, b.face, w[0], w[1]), w[0], w[1], kNone);
    }
  }
  for (Index j = 0; j < J; ++j)
    for (Index i = 0; i < I; ++i)
      lm.quads.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  return Status::Ok();
}

}  // namespace geode::surface
