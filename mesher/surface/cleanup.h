// Topological cleanup of a face's quads by node valence, after Canann, Muthukrishnan and Phillips,
// "Topological improvement procedures for quadrilateral finite element meshes", Engineering with
// Computers 14 (1998):
// - fold removal: a quad two of whose opposite corners are one node (no area, each edge used twice)
//   is deleted, which glues its neighbours to each other (often leaving a doublet);
// - doublet removal: a free node in exactly two quads that share two edges is deleted and the two
//   quads become one;
// - diagonal swap (edge flip): the edge shared by two quads is replaced by one of the two other
//   diagonals of their hexagon when that lowers the sum of squared valence deviations (interior
//   ideal 4; a boundary node's ideal follows its angle: round(angle / 90) + 1) and the two new
//   quads stay good (scaled Jacobian above min_sj, or no worse than before); a swap that costs
//   at most 2 in valence deviation is also made when it raises the two quads' minimum scaled
//   Jacobian by more than 0.1 (this repairs a quad with two boundary edges at a
//   flat boundary node, which smoothing cannot).
// Not done: the 3-5 pair collapse and the other composite operations of the paper.
#pragma once
#include "mesher/core/cad_query.h"
#include "mesher/surface/local_mesh.h"

namespace geode::surface {

struct CleanupOptions {
  int passes = 4;        // rounds of doublet removal then swaps
  double min_sj = 0.4;   // a swap must leave both quads above this oriented scaled Jacobian, or
                         // at least no worse than the two it replaces
};

struct CleanupReport {
  int doublets = 0;  // folded quads and doublets removed
  int swaps = 0;     // diagonals swapped
};

// `boundary_ideal[i]` is the ideal valence of local node i when fixed (ignored for free nodes).
CleanupReport cleanup_local_mesh(LocalMesh& lm, const std::vector<int>& boundary_ideal,
                                 const CleanupOptions& opt = {});

// Ideal valences of the boundary nodes from their interior angles on the face: loops as in
// add_boundary_loops (local ids).
std::vector<int> boundary_ideal_valence(const LocalMesh& lm,
                                        const std::vector<std::vector<Index>>& loops);

}  // namespace geode::surface
