// One-to-one sweeping of a CAD volume from a source face to a target face along side faces whose
// surface meshes are mapped (sweep_columns.h): the source quads are copied layer by layer, each
// boundary node following its column of side nodes, each interior node placed by the least-squares
// projection of Roca and Sarrate (IMR 2006, lsq_projection.h) blended between the projection from
// the source and the projection back from the target layer, weighted by the layer's mean
// normalized arc length along the columns (their "forward and backward" combination). The target
// face's interior nodes are the projected source nodes snapped onto the target face (owner = the
// target face with its (u, v)); the surface mesh's own quads of the target face are not used.
#pragma once
#include <string>
#include <vector>

#include "mesher/core/cad_query.h"
#include "mesher/core/context.h"
#include "mesher/core/mesh.h"
#include "mesher/core/status.h"
#include "mesher/volume/improve.h"

namespace geode {

struct SweepOptions {
  bool blend_from_target = true;     // false: every layer projected from the source only
  bool residual_correction = true;   // carry the boundary residual of the affine fit inside
  // As MapOptions: improve_hex_mesh without a CadQuery (only new volume nodes move) when a hex is
  // invalid or the worst scaled Jacobian is below improve_below_sj.
  bool improve = true;
  double improve_below_sj = 0.0;
  ImproveOptions improve_options;
  // Multisweep: target rims inside the section are imprinted on the sources (target_imprint.h).
  bool imprint_targets = true;
};

struct SweepReport {
  Index layers = 0;
  Index source_quads = 0;
  Index hexes = 0;
  Index new_nodes = 0;
  Index invalid = 0;                 // hexes failing hex_valid_exact
  Index first_invalid = kNone;
  Index invalid_from_surface = 0;    // of `invalid`, those on a folded quad of the input surface
                                     // (check_hexes.h invalid_on_folded_quads)
  double min_sj = 0.0, mean_sj = 0.0;
  double max_residual_rel = 0.0;     // largest affine-fit residual on a layer's boundary,
                                     // relative to the source section's RMS radius
  Index target_projection_failures = 0;  // target nodes left where the projection put them
  bool improved = false;             // improve_hex_mesh ran (figures above are after it)
  Index nodes_moved = 0;
  bool swapped = false;              // the source face had no quads: swept from the target
  // Multisweep only (multisweep.h): stretches of layers between caps, inner tracks pinned to a
  // cap's rim, and the source / target faces as found on the mesh.
  Index segments = 1;
  Index pinned = 0;
  std::vector<Index> sources, targets;
  Index imprinted_loops = 0;             // target rim loops imprinted on sources (target_imprint.h)
  std::vector<Index> imprinted_sources;  // the source faces re-meshed for them
  std::string not_imprinted;  // why imprinting was refused (proximity pinning ran), or ""
};

// `surface`: the model's conformal quad mesh (mesh_surfaces.h) with quad_face set; the side faces
// of the volume must be structured so that every source boundary edge starts one column of side
// quads ending on the target. `out` gets the nodes of `surface` (same ids), then the new nodes
// (layer by layer, target layer last); the hexes (VTK order: bottom on layer k, top on k + 1);
// hex_block 0 for one Block {id 1, volume, scheme "sweep"}; and the volume's boundary quads,
// outward, with the target face's quads replaced by the swept ones. The target face may be missing
// from `surface` (its face meshing failed); a missing source with a meshed target is swapped. kFailed when the side
// structure does not allow the sweep, or naming the first hex that is not valid (exact test).
Status mesh_volume_sweep(const CadQuery& cad, Index volume, Index source_face, Index target_face,
                         const Mesh& surface, const SweepOptions& opt, Mesh& out,
                         SweepReport* report = nullptr, const Context& ctx = {});

}  // namespace geode
