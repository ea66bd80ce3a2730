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
//    neighbours, and keeps the one that most raises the patch's minimum guarded_quad_sj()
//    (local_mesh.h: the oriented scaled Jacobian, lowered for a quad with a needle edge; the
//    objective of smooth.h's untangling, Knupp 2001). The segments follow the sliver.
// 2. Hexagon re-splits judged after node moves. The hexagon of a quad at or below
//    UntangleOptions::flat and a neighbour across one of its edges is split anew: by either other
//    diagonal (the swaps of Canann, Muthukrishnan and Phillips 1998, which include the split
//    through a flat boundary node that cleanup.h's repair makes), into three quads around a new
//    node, or into four quads on two new nodes (each hexagon edge in its own quad: what a run of
//    three straight boundary edges needs, gmsh_part.step face 23 next to an acute corner). The
//    hexagon's free nodes and the new ones are moved as in 1, and the split is kept when the face
//    then has fewer quads at or below flat, or as many and a better worst quad, or the same worst
//    and fewer quads at or below UntangleOptions::poor (all by guarded_quad_sj()). cleanup.h judges
//    its swaps before any move, where a good repair often still looks inverted. The face is
//    smoothed (smooth.h) once at the end, kept if that does not make it worse.
#pragma once
#include "mesher/core/cad_query.h"
#include "mesher/core/context.h"
#include "mesher/surface/local_mesh.h"
#include "mesher/surface/smooth.h"

namespace geode::surface {

struct UntangleOptions {
  double below = 0.1;    // oriented scaled Jacobian: a face whose worst quad is above this is
                         // left alone; quads at or below it are the bad quads repaired
  int move_sweeps = 10;  // sweeps of node moves over the free nodes of bad quads
  int samples = 8;       // points tried on each segment (at k / (samples + 1), k = 1..samples)
  int swap_rounds = 3;   // rounds of hexagon re-splits over the quads at or below flat
  // Oriented scaled Jacobian at or below which a quad counts as inverted or flat: the quads
  // re-split and counted as bad. Not 0: a quad with three nodes on one straight curve has a
  // 180-degree corner and a scaled Jacobian of 1e-14 by rounding (pump_housing.stp faces 10, 37, 45).
  double flat = 1e-9;
  // Quality repair (off below -1): quads at or below this oriented scaled Jacobian are poor. The
  // hexagon re-splits of step 2 are then tried on poor quads too, and a repair is judged by the
  // quads at or below flat, then the poor quads, then the worst: the valence-forced poor quads a
  // paved face keeps after smoothing (a quad with two boundary edges at a boundary node of 150 to
  // 170 degrees scores the sine of that angle, 0.26 on pump_housing.stp face 2 at 2H = 23.9) are
  // re-split where that gives the node the interior edge its angle asks for (Canann et al. 1998).
  double poor = -2.0;
};

struct UntangleReport {
  int moves = 0;          // node moves kept
  int swaps = 0;          // edge swaps kept
  double min_sj = 0.0;    // worst oriented scaled Jacobian after
  std::size_t inverted = 0;  // quads at or below UntangleOptions::flat after
};

// ctx.stop() is polled between re-splits (a stopped repair keeps what it has kept so far).
UntangleReport untangle_local_mesh(const CadQuery& cad, LocalMesh& lm, const SmoothOptions& smooth,
                                   const UntangleOptions& opt = {}, const Context& ctx = {});

}  // namespace geode::surface
