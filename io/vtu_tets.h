// A VTU file of a tet mesh (VTK cell type 10), for Geode's `--dump-stage tets`: the void's tets
// as TetGen made them, with a per-tet "boundary" flag (1 when one of its faces is on the void
// surface, i.e. uses only the first `surface_points` points) and its shortest-edge ratio.
#pragma once
#include <string>
#include <vector>

#include "mesher/core/index.h"
#include "mesher/core/status.h"

namespace geode {

// points: #points by 3; tets: #tets by 4. Written atomically.
Status write_tets_vtu(const std::string& path, const std::vector<double>& points,
                      const std::vector<Index>& tets, Index surface_points);

}  // namespace geode
