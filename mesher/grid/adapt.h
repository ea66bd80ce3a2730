// R-adaptivity by sheet insertion (seed sheet-insertion.txt, "R-Adaptivity", figure 8): the mesh
// is cut by a surface (cut_mesh.h: two sheets capture it), then each of the two sheets touching
// the surface is diced into N + 1 (mesher/sheet/dice.h), so N more sheets lie on each side, each
// parallel to the surface, for resolution near a feature such as a shock front. Dicing splits the
// hexes of a sheet along its direction at the parametric midpoints of their trilinear map, so a
// valid cut mesh stays valid and the cut layer (side set and node set "cut") stays on the surface.
#pragma once
#include "mesher/grid/cut_mesh.h"
#include "mesher/sheet/dice.h"

namespace geode {

struct AdaptOptions {
  int sheets = 3;     // N >= 0 new sheets on each side of the surface
  CutOptions cut;
};

struct AdaptReport {
  CutReport cut;
  Index sheets_diced = 0;    // sheets touching the cut layer (2 per connected cut layer)
  DiceReport dice;
};

// The sheets of `mesh` crossing the hexes of side set `side_set` in the direction normal to the
// listed sides, together with those of the hexes across those faces. Ascending.
std::vector<Index> sheets_at_side_set(const Mesh& mesh, const SideSet& side_set,
                                      const DiceTopology& topo);

// Cuts `mesh` by `surface` and dices the two sheets at the cut into options.sheets + 1 each.
// Statuses as cut_mesh(); the dicing itself fails only on bad input.
Status refine_around(const Mesh& mesh, const CutSurface& surface, const CadQuery* cad,
                     const AdaptOptions& options, Mesh& out, AdaptReport* report = nullptr,
                     const Context& ctx = {});

}  // namespace geode
