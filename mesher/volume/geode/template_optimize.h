// Local optimization of the nodes of a small hex mesh (a transition template placed in a host hex,
// a necklace patch) to maximize the minimum Verdict scaled Jacobian of its hexes, with every node
// kept on its entity: fixed, free in space, on a plane (a face of the host hex), on a line (an
// edge of the host hex), or on a surface given by a projector (a CAD face, see cad_face_move).
//
// Method: coordinate-wise pattern search per node (Hooke and Jeeves 1961) on the pair
// (minimum scaled Jacobian of the node's hexes, soft-min of them): a move is kept when it raises
// the local minimum, or keeps it and raises the log-sum-exp soft-min (Kreisselmeier and
// Steinhauser 1979). The true minimum never decreases, so the result is never worse than the
// start. Nodes are visited in index order with deterministic steps: same input, same output.
#pragma once
#include <array>
#include <functional>
#include <vector>

#include "mesher/core/cad_query.h"
#include "mesher/core/mesh.h"

namespace geode {

struct NodeMove {
  enum class Kind : std::int8_t { kFixed, kFree, kPlane, kLine, kProjected };
  Kind kind = Kind::kFree;
  Vec3 a = Vec3::Zero(), b = Vec3::Zero();  // plane: spanning directions; line: a is the direction
  // kProjected: the nearest point of the surface (a CAD face); moves are tried in the plane
  // spanned by a and b (the tangent plane at the start) and then projected.
  std::function<Vec3(const Vec3&)> project;

  static NodeMove fixed() { NodeMove m; m.kind = Kind::kFixed; return m; }
  static NodeMove free() { return {}; }
  static NodeMove plane(const Vec3& u, const Vec3& v);
  static NodeMove line(const Vec3& d);
};

// A node that stays on CAD face `face`: the tangent plane at the node's start position gives the
// trial directions, CadQuery::project_to_face the point.
NodeMove cad_face_move(const CadQuery& cad, Index face, const Vec3& start);

struct MinSjOptions {
  int max_sweeps = 80;        // sweeps over all movable nodes
  double start_step = 0.08;   // first trial step, as a fraction of the node's mean edge length
  double min_step = 2e-4;     // a node stops moving when its step is below this fraction
  double softmin_beta = 40.0; // sharpness of the log-sum-exp soft-min (scaled Jacobians in [-1,1])
};

struct MinSjResult {
  double before = 0.0;  // minimum scaled Jacobian of the hexes at the start
  double after = 0.0;   // and at the end (>= before)
  int sweeps = 0;       // sweeps done
};

// points: the nodes, changed in place; hexes: VTK corner order, indices into points;
// moves: one per point.
MinSjResult maximize_min_scaled_jacobian(std::vector<Vec3>& points,
                                         const std::vector<std::array<int, 8>>& hexes,
                                         const std::vector<NodeMove>& moves,
                                         const MinSjOptions& opt = {});

// Minimum scaled Jacobian of the hexes (helper used by callers and tests).
double min_scaled_jacobian(const std::vector<Vec3>& points,
                           const std::vector<std::array<int, 8>>& hexes);

}  // namespace geode
