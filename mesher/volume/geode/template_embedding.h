// The canonical embedding of the transition template (issue 4): the positions of its free nodes
// in the unit cube that maximize the minimum Verdict scaled Jacobian of its 26 hexes, under the
// symmetries a necklace needs. Fixed: the bottom (the 2x2 grid, it meets the diced hex mesh) and
// the top (corners, edge midpoints, centre, triangle centroids, which the diced tets meet).
// Shared: the three inner nodes of a side face, (s, t), (0.5, t_c), (1 - s, t) in the face's
// (along, up) frame, the same on all four sides (so every side is its own mirror image and any two
// templates placed side by side match). Free: the 16 inside nodes.
//
// Method: sequential linear programming on the max-min problem (maximize z subject to
// q_j(x) >= z for the 9 Verdict terms j of every hex: 8 corners and the centre), each step the LP
// of the terms linearized by central differences inside a box trust region, solved by GLPK's
// simplex; a step is kept only if the true minimum rises, otherwise the region halves (after the
// "minimax by linear programming" approach of Osborne and Watson 1969 with a trust region). The
// start is the barycentric (Tutte) placement: each inside node at the mean of its edge neighbours.
#pragma once
#include <array>
#include <vector>

#include "mesher/core/mesh.h"

namespace geode {

struct EmbeddingOptions {
  int max_iterations = 1200;     // LP steps (the minimum moves by < 1e-4 after ~600)
  double start_radius = 0.01;    // first trust-region half width (unit-cube units)
  double max_radius = 0.02;      // largest half width
  double min_radius = 1e-9;      // stop when the region is smaller
  double active_band = 0.2;      // terms within this of the minimum enter the LP
  // Shortest edge allowed (unit-cube units; the shortest prescribed boundary edge is 0.236). Without
  // it the optimum pushes inside nodes against the top (edges of 0.001): scaled Jacobians do not
  // see edge ratios, an analyst's solver does.
  double min_edge = 0.12;
};

struct EmbeddingResult {
  std::vector<Vec3> points;      // all nodes, boundary included
  double min_sj_start = 0.0;     // at the barycentric start
  double min_sj = 0.0;           // at the end
  int iterations = 0;
  std::array<double, 3> side = {0, 0, 0};  // s, t, t_c of the side inner nodes
  double shortest_edge = 0.0;
};

// `boundary`: the 32 boundary nodes (transition_template_boundary numbering, bottom-fan sides);
// `hexes`: the filling over those and `num_inner` inside nodes numbered after them.
EmbeddingResult optimize_template_embedding(const std::vector<Vec3>& boundary,
                                            const std::vector<std::array<int, 8>>& hexes,
                                            int num_inner, const EmbeddingOptions& opt = {});


// The boundary nodes with every side inner node moved to (s, t), (0.5, t_c), (1 - s, t) of its
// face (side = {s, t, t_c}); other nodes unchanged.
std::vector<Vec3> place_side_nodes(const std::vector<Vec3>& boundary,
                                   const std::array<double, 3>& side);

}  // namespace geode
