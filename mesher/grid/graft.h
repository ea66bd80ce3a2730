// Grafting a branch onto a meshed trunk (Jankovich, Benzley, Shepherd and Mitchell, "The graft tool:
// an all-hexahedral transition algorithm for creating a multi-directional swept volume mesh", 8th
// IMR, 1999; seed sheet-insertion.txt, "Grafting"): the trunk's mesh is changed only locally.
//  1. the footprint: the planar face F of the branch volume that lies on a flat part of the trunk's
//     boundary (the trunk's flat boundary faces are found as planes, planar_cad.h);
//  2. the shrink set: the trunk hexes whose boundary quad on that plane has its centre inside F,
//     and `shrink_layers - 1` layers of hexes below them;
//  3. the shrink set is pillowed (mesher/sheet/pillow.h, the sheet ending on the trunk boundary):
//     on the plane the pillow leaves a ring of quads around the shrink set's top quads, whose outer
//     loop keeps the trunk's nodes and whose inner loop (the copies) is moved onto F's boundary
//     curves, F's CAD vertices each taking the nearest loop node and the others spread evenly in
//     curve parameter between them; the top nodes inside the loop are smoothed (Laplacian, in the
//     plane) and owned by F;
//  3b. (second_pillow) the shrink set is pillowed again (the seed's second graft sheet): the new
//     sheet meets the plane in a ring of quads just inside the loop, so every footprint quad has
//     at most one edge on F's curves;
//  4. the branch is meshed from the new quads (the shrink set's top quads, now the mesh of F) by
//     sweeping them along F's inward normal of the branch to its opposite planar face: a straight
//     sweep, so the branch must be a prism over F (a cylinder boss, a rectangular rib); its side
//     nodes are owned by the branch's side faces, its target nodes by the opposite face;
//  5. improve_hex_mesh untangles and smooths around the bad hexes, trunk boundary nodes sliding on
//     their flat faces and branch nodes on their CAD entities.
// The branch becomes a new block. The report counts the trunk hexes the graft changed (the shrink
// set, and hexes whose nodes moved).
#pragma once
#include <string>
#include <vector>

#include "mesher/core/cad_query.h"
#include "mesher/core/context.h"
#include "mesher/core/mesh.h"
#include "mesher/core/status.h"
#include "mesher/volume/improve.h"

namespace geode {

struct GraftOptions {
  int shrink_layers = 1;        // hex layers of the trunk under the footprint in the shrink set
  double pillow_offset = 0.3;   // pillow copies moved in by this fraction of their edges
  int branch_layers = 0;        // layers of the branch; 0: its height / mean footprint edge length
  int smoothing_passes = 20;    // Laplacian passes on the footprint's inner nodes
  // Pillow the shrink set a second time after the loop is on F's curves, lining the loop with a
  // ring of quads inside F (step 3b below).
  bool second_pillow = true;
  // Tolerance, relative to the trunk's bounding-box diagonal, for points lying on a plane or face.
  double tolerance = 1e-9;
  ImproveOptions improve;
  std::string branch_name = "branch";
};

struct GraftReport {
  Index trunk_hexes = 0;
  Index footprint_face = kNone;  // F, a face id of the branch's CadQuery
  Index target_face = kNone;     // the branch face opposite F
  Index seed_quads = 0;          // trunk boundary quads with their centre inside F
  Index shrink_hexes = 0;
  Index pillow_hexes = 0;        // new hexes of the pillow sheet
  Index footprint_quads = 0;     // quads meshing F (= branch hexes per layer)
  Index loop_nodes = 0;          // nodes on F's boundary curves
  Index branch_layers = 0;
  Index branch_hexes = 0;
  Index changed_hexes = 0;       // trunk hexes in the shrink set or with a node moved
  double branch_side_distance = 0.0;  // largest distance of a swept side node to the side faces
  ImproveReport improve;
  Index invalid = 0;             // hexes invalid by the exact test at the end
};

// Grafts volume `branch_volume` of `branch` onto `trunk` (any hex mesh; its node owners are not
// read: its boundary is taken as flat faces) into `out`: trunk hexes first (same ids), then the
// pillow hexes, then the branch hexes in a new block. kBadInput when no face of the branch lies on
// a flat part of the trunk boundary with trunk quads inside it; kFailed when the branch is not a
// prism over F or a hex is invalid at the end (out is still filled); kWarning when valid but below
// the improvement target.
Status graft_branch(const Mesh& trunk, const CadQuery& branch, Index branch_volume,
                    const GraftOptions& options, Mesh& out, GraftReport* report = nullptr,
                    const Context& ctx = {});

}  // namespace geode
