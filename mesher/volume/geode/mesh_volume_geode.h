// Geode for one solid (Leland, Melander, Meyers, Mitchell and Tautges, "The Geode algorithm:
// combining hex/tet plastering, dicing and transition elements for automatic, all-hex mesh
// generation", IMR 1998, section 3), from its closed boundary quads (already at twice the target
// size, since dicing halves every edge):
//   necklace   one hex layer offset inward (necklace_layer.h)
//   tets       the void-facing quads split on their better diagonal, the void tet-meshed by
//              TetGen in a child process, boundary kept (void_surface.h, tet_mesher.h)
//   diced      every necklace hex filled with the transition template, every tet diced into 4
//              hexes, one conformal mesh, new boundary nodes projected onto the CAD (assemble.h)
// Smoothing and untangling are a separate step on the whole model (improve.h).
// Plastering (section 2.1) is not implemented: the necklace sits on the boundary quads.
#pragma once
#include <functional>
#include <string>

#include "mesher/core/cad_query.h"
#include "mesher/core/context.h"
#include "mesher/core/mesh.h"
#include "mesher/core/status.h"
#include "mesher/volume/geode/assemble.h"
#include "mesher/volume/geode/necklace_layer.h"
#include "mesher/volume/geode/tet_mesher.h"

namespace geode {

struct GeodeVolumeOptions {
  NecklaceLayerOptions necklace;
  TetMeshOptions tets;              // TetGen quality bound (radius-edge 1.4 by default), timeout
  // Target tet edge (model units) for TetGen's volume bound; 0: the void surface's mean edge.
  double tet_edge = 0.0;
  // TetGen -a bound = factor * volume of the regular tet of edge tet_edge; 0: no volume bound.
  double tet_volume_factor = 1.0;
};

struct GeodeVolumeReport {
  Index boundary_quads = 0;
  NecklaceLayerReport necklace;
  Index void_points = 0, void_triangles = 0, tet_points = 0, tets = 0;
  double void_min_angle_deg = 0.0, void_mean_edge = 0.0;
  AssembleReport assemble;
};

// Called around each stage: begin(name) before, done(name, hexes, tets) after it succeeded, with
// the stage's hex mesh ("necklace", "diced") or tets ("tets"; hexes null). Either may be empty.
struct GeodeStageHook {
  std::function<void(const std::string&)> begin;
  std::function<void(const std::string&, const Mesh*, const TetMeshOutput*)> done;
};

// boundary: the solid's closed boundary quads (volume_boundary.h), nodes owned by the CAD.
// templ: the transition template in fill_necklace's frame (template.h transition_template(0)).
// out: the all-hex mesh of the solid (one block, a side set per CAD face). A TetGen failure or a
// necklace that stays invalid is kFailed with the reason.
Status mesh_volume_geode(const Mesh& boundary, const CanonicalTemplate& templ, const CadQuery* cad,
                         Index volume, const GeodeVolumeOptions& opt, Mesh& out,
                         GeodeVolumeReport& report, const GeodeStageHook& hook = {},
                         const Context& ctx = {});

}  // namespace geode
