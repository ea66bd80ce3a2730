// Repair of the quads that smoothing (smooth.h) leaves flat or inverted on a face: a last pass run
// only on faces whose worst quad is at or below UntangleOptions::below, so faces that mesh well
// are untouched.
//
// 1. Node moves by line search. The compass search of smooth.h steps a quarter of the mean edge
//    length in eight fixed directions; in a sliver (a cusp where two curves meet tangentially,
//    gmsh_part.step faces 18 and 19: 0.01 wide and 0.4 long) every such step leaves the face or
//    inverts a quad, and a node sitting on another node (a paving node whose projection fell back
//    onto its neighbour) stays there. Here a free node of a bad quad tries the points along the
//    segments to each node of its patch (the quads around it), and the mean of its edge
//    neighbours, and keeps the one that most raises the minimum oriented scaled Jacobian of the
//    patch (the objective of smooth.h's untangling, Knupp 2001). The segments follow the sliver.
// 2. Edge swaps judged after smoothing. Each edge a bad quad shares with a neighbour is swapped to
//    either other diagonal of their hexagon (Canann, Muthukrishnan and Phillips 1998; this
//    includes the split through a flat boundary node that cleanup.h's repair makes), the nodes
//    around are moved as in 1 and the face smoothed; the swap is kept when the face then has fewer
//    quads at or below 0, or as many and a better worst quad. cleanup.h judges its swaps before
//    smoothing, where a good repair often still looks inverted (gmsh_part.step face 23: a quad
//    with three nodes on one straight curve).
#pragma once
#include "mesher/core/cad_query.h"
#include "mesher/surface/local_mesh.h"
#include "mesher/surface/smooth.h"

namespace geode::surface {

struct UntangleOptions {
  double below = 0.1;    // oriented scaled Jacobian: a face whose worst quad is above this is
                         // left alone; quads at or below it are the bad quads repaired
  int move_sweeps = 10;  // sweeps of node moves over the free nodes of bad quads
  int samples = 8;       // points tried on each segment (at k / (samples + 1), k = 1..samples)
  int swap_rounds = 3;   // rounds of hexagon re-splits over the quads at or below swap_below
  double swap_below = 0.0;  // oriented scaled Jacobian: the quads re-split (inverted or flat)
};

struct UntangleReport {
  int moves = 0;          // node moves kept
  int swaps = 0;          // edge swaps kept
  double min_sj = 0.0;    // worst oriented scaled Jacobian after
  std::size_t inverted = 0;  // quads at or below 0 after
};

UntangleReport untangle_local_mesh(const CadQuery& cad, LocalMesh& lm, const SmoothOptions& smooth,
                                   const UntangleOptions& opt = {});

}  // namespace geode::surface
