// One 2 x 2 refinement of a model's quad surface mesh, for the assemblies that mix Geode with the
// toolbox schemes. Geode takes its boundary quads at twice the target size and dices every one of
// them 2 x 2 at the bottom of its transition template (Leland et al., IMR 1998, section 3;
// mesher/volume/geode/assemble.cpp), while map and sweep keep the surface quads they are given.
// So the model's surface is meshed once at 2H; Geode volumes read it as it is, map and sweep volumes
// read this refinement of it, whose new nodes are made by the same rule as Geode's template bottom
// (owner_rule.h: edge midpoints and quad centres from the parents' parameters with equal weights,
// then project_new_node), so a face shared by a Geode volume and a map or sweep volume gets the
// same nodes from both sides (joined by position, merge_volumes.h).
#pragma once
#include "mesher/core/cad_query.h"
#include "mesher/core/mesh.h"
#include "mesher/core/status.h"

namespace geode {

struct RefineSurfaceReport {
  Index edge_nodes = 0, centre_nodes = 0;
  Index projection_failures = 0;   // new nodes left at their interpolated position
  double max_projection_move = 0;  // model units
};

// `fine` gets the nodes of `coarse` (same ids, so vertex and curve nodes keep their numbers), then
// one node per unique quad edge (in order of first use by the quads), then one per quad; each quad
// q becomes quads 4q .. 4q+3 of `fine` (same orientation, quad_face copied): the one at corner c
// is (corner c, midpoint c, centre, midpoint c-1). Hexes, blocks and sets of `coarse` are ignored.
// `cad` null: new nodes keep the interpolated position and the derived owner (no projection).
Status refine_surface(const Mesh& coarse, const CadQuery* cad, Mesh& fine,
                      RefineSurfaceReport* report = nullptr);

}  // namespace geode
