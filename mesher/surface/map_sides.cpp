#include "mesher/surface/map_sides.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "mesher/surface/local_mesh.h"

namespace geode::surface {

double boundary_angle(const CadQuery& cad, const FaceBoundary& b, const Mesh& mesh, Index l,
                      Index k) {
  const Index lo = b.loop_offsets[l], n = b.loop_offsets[l + 1] - lo;
  const Index g = b.loop_nodes[lo + k];
  // Neighbours along the loop, skipping copies of the node itself (a degenerate edge).
  Index prev = kNone, next = kNone;
  for (Index s = 1; s < n && prev == kNone; ++s)
    if (b.loop_nodes[lo + (k - s + n) % n] != g) prev = b.loop_nodes[lo + (k - s + n) % n];
  for (Index s = 1; s < n && next == kNone; ++s)
    if (b.loop_nodes[lo + (k + s) % n] != g) next = b.loop_nodes[lo + (k + s) % n];
  if (prev == kNone || next == kNone) return 2 * M_PI;
  if (prev == next) return 2 * M_PI;
  const Vec3 nrm = face_normal(cad, b.face, b.u[lo + k], b.v[lo + k]);
  const Vec3 p = mesh.nodes.point(g);
  Vec3 e_next = mesh.nodes.point(next) - p, e_prev = mesh.nodes.point(prev) - p;
  e_next -= e_next.dot(nrm) * nrm;
  e_prev -= e_prev.dot(nrm) * nrm;
  double a = std::atan2(nrm.dot(e_next.cross(e_prev)), e_next.dot(e_prev));
  if (a < 0) a += 2 * M_PI;
  return a;
}

std::optional<MapSides> map_sides(const CadQuery& cad, const FaceBoundary& b, const Mesh& mesh,
                                  const MapSidesOptions& opt) {
  if (b.num_loops() != 1 || b.vertex_positions.size() < 4) return std::nullopt;
  const std::size_t nv = b.vertex_positions.size();
  std::vector<double> angle(nv);
  for (std::size_t i = 0; i < nv; ++i) angle[i] = boundary_angle(cad, b, mesh, 0, b.vertex_positions[i]);
  std::vector<std::size_t> order(nv);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](auto x, auto y) { return angle[x] < angle[y]; });
  const double strict = opt.corner_max_angle * M_PI / 180, relaxed = opt.relaxed_max_angle * M_PI / 180;
  const bool four_strict = angle[order[3]] < strict && (nv == 4 || angle[order[4]] >= strict);
  const bool four_relaxed = angle[order[3]] < relaxed && (nv == 4 || angle[order[4]] >= relaxed);
  if (!four_strict && !four_relaxed) return std::nullopt;
  std::array<std::size_t, 4> pick{order[0], order[1], order[2], order[3]};
  std::sort(pick.begin(), pick.end());  // loop order
  std::array<Index, 4> corners;
  for (int c = 0; c < 4; ++c) corners[c] = b.vertex_positions[pick[c]];
  return sides_at(cad, b, mesh, corners);
}

std::optional<MapSides> sides_at(const CadQuery& cad, const FaceBoundary& b, const Mesh& mesh,
                                 const std::array<Index, 4>& corners) {
  if (b.num_loops() != 1) return std::nullopt;
  const Index n = b.loop_offsets[1];
  for (int c = 0; c < 4; ++c)
    if (corners[c] < 0 || corners[c] >= n || (c > 0 && corners[c] <= corners[c - 1]))
      return std::nullopt;
  // A degenerate side (two consecutive entries of one node, a pole or apex) cannot be a mapped
  // side: its quads would collapse. Checked here, so map_sides() and a caller's corners share it.
  for (Index k = 0; k < n; ++k)
    if (b.loop_nodes[k] == b.loop_nodes[(k + 1) % n]) return std::nullopt;
  MapSides s;
  s.corners = corners;
  for (int c = 0; c < 4; ++c) {
    s.angles[c] = boundary_angle(cad, b, mesh, 0, corners[c]);
    s.counts[c] = (s.corners[(c + 1) % 4] - s.corners[c] + n) % n;
  }
  return s;
}

}  // namespace geode::surface
