// Mapping and submapping of one CAD volume: a structured hex grid whose boundary nodes are the
// volume's surface-mesh nodes (already on the CAD, with their owners) and whose interior nodes are
// new and owned by the volume.
//  - The boundary quads get lattice coordinates (lattice.h); that fails unless the surface mesh is
//    a structured grid on the surface of a box (map) or a union of boxes (submap).
//  - Full box: interior nodes by transfinite interpolation of the six sides (Gordon and Hall,
//    "Construction of curvilinear co-ordinate systems and applications to mesh generation",
//    IJNME 7, 1973; the trilinearly blended Boolean sum), with blending parameters taken from the
//    arc length along the boundary grid lines so graded sides stay graded.
//  - Union of boxes: each interior node starts from the mean of the linear interpolations along
//    its three lattice lines between the boundary nodes where they leave the volume, then
//    Laplacian (Gauss-Seidel) smoothing of the interior nodes on the lattice.
// Every hex is checked with the exact validity test (quality.h hex_valid_exact).
#pragma once
#include "mesher/core/cad_query.h"
#include "mesher/core/context.h"
#include "mesher/core/mesh.h"
#include "mesher/core/status.h"
#include "mesher/volume/improve.h"
#include "mesher/volume/map/lattice.h"

namespace geode {

struct MapOptions {
  volume::LatticeOptions lattice;
  int smooth_iterations = 200;   // submap only: Gauss-Seidel sweeps over the interior nodes
  double smooth_tolerance = 1e-9;// stop when the largest move is below this fraction of the bbox
  // When a hex is invalid, or the worst scaled Jacobian is below improve_below_sj, run
  // improve_hex_mesh (improve.h) with no CadQuery: only the new volume nodes move, so the surface
  // nodes (shared with the neighbouring volumes) stay put and the blocks stay conformal.
  bool improve = true;
  double improve_below_sj = 0.0;
  ImproveOptions improve_options;
};

struct MapReport {
  std::array<int, 3> dims{{0, 0, 0}};  // lattice I, J, K
  bool submap = false;                 // the inside cells are not the whole box
  Index hexes = 0;
  Index new_nodes = 0;
  Index invalid = 0;                   // hexes failing hex_valid_exact
  Index first_invalid = kNone;
  Index invalid_from_surface = 0;      // of `invalid`, those on a folded quad of the input surface
                                       // (check_hexes.h invalid_on_folded_quads)
  double min_sj = 0.0, mean_sj = 0.0;  // Verdict scaled Jacobian over the volume's hexes
  bool improved = false;               // improve_hex_mesh ran (figures above are after it)
  Index nodes_moved = 0;
};

// `surface`: the model's conformal quad mesh (mesh_surfaces.h) with quad_face set; its faces of
// `volume` must be meshed. `out` gets the nodes of `surface` (same ids, so the blocks of several
// volumes share their interface nodes), then the new interior nodes; the hexes (VTK order,
// positive volume); hex_block 0 for one Block {id 1, volume, scheme "map"}; and the volume's
// boundary quads oriented outward with quad_face. kFailed (with `out` partly filled) when the
// surface mesh is not a (sub)map lattice, or kFailed naming the first hex that is not valid.
Status mesh_volume_map(const CadQuery& cad, Index volume, const Mesh& surface,
                       const MapOptions& opt, Mesh& out, MapReport* report = nullptr,
                       const Context& ctx = {});

}  // namespace geode
