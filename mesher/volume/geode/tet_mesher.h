// The small tet-mesher interface that keeps TetGen (AGPL-3.0-or-later) behind one function.
// Geode tet-meshes the void left inside the necklace; the void's boundary triangulation must stay
// exactly as given (no Steiner points on it), because the diced tets have to meet the necklace
// templates node for node.
#pragma once
#include <vector>

#include "mesher/core/context.h"
#include "mesher/core/index.h"
#include "mesher/core/status.h"

namespace geode {

struct TetMeshInput {
  std::vector<double> points;    // #points by 3, x y z
  std::vector<Index> triangles;  // #triangles by 3, a closed, consistently oriented surface
};

struct TetMeshOptions {
  double radius_edge_ratio = 1.4;  // TetGen -q bound on circumradius / shortest edge (>= 1.0)
  double min_dihedral_deg = 0.0;   // TetGen -q second value, degrees; 0 = TetGen's default
  double max_volume = 0.0;         // TetGen -a, model units cubed; 0 = no bound
  double timeout_s = 600.0;        // wall time after which the TetGen child is killed
};

struct TetMeshOutput {
  std::vector<double> points;  // #points by 3; the first input-#points equal the input bit for bit
  std::vector<Index> tets;     // #tets by 4, positive orientation (TetGen's convention)
};

// Runs TetGen in a forked child process: TetGen aborts or crashes on bad input (a self-intersecting
// surface frees memory twice, TOOLCHAIN.md), and that must not take the mesher down. A crash, a
// timeout, a boundary changed by TetGen or no tets all give Status::Failed with the reason.
Status tetrahedralize_void(const TetMeshInput& in, const TetMeshOptions& opt, TetMeshOutput& out,
                           const Context& ctx = {});

}  // namespace geode
