// Many-to-many sweeping of a CAD volume (multisweep: Blacker, "The Cooper tool", IMR 1996;
// Shepherd, Mitchell, Knupp and White, "Methods for multisweep automation", IMR 2000) for volumes
// with several source and target faces at different heights along one sweep, such as a stepped
// shaft with a collar (sources: the bottom and the collar's underside; targets: the collar's top
// and the shaft's top). The layer structure comes from the side columns (sweep_levels.h). The
// section (a quad mesh over "tracks", one per swept node) is swept layer by layer:
//  - at a source's level its quads join the section (their rim nodes are the tops of the columns
//    that arrive there, which then run on inside the volume);
//  - between two caps' levels the section's rim follows the side columns and its inner nodes are
//    placed by the least-squares projection of Roca and Sarrate (IMR 2006, lsq_projection.h),
//    forward from the stretch's first layer and back from its last, blended by arc length, as in
//    the one-to-one sweep (sweep_volume.h);
//  - at a target's level the inner tracks that meet the target's rim are pinned to its rim nodes
//    (nearest to their projection, one to one), the section quads the target's rim encloses end
//    there and become the target's quads (so the target face is re-meshed, as in the one-to-one
//    sweep), and their inner nodes are projected onto the target face.
// The sections' rims must lie on the side columns; an inner track must be pinned wherever a cap's
// rim crosses the section: a target's closed rim loop there is first imprinted on the source it
// lies over (target_imprint.h, SweepOptions::imprint_targets), whose new quads `out` then has.
#pragma once
#include <vector>

#include "mesher/core/cad_query.h"
#include "mesher/core/context.h"
#include "mesher/core/mesh.h"
#include "mesher/core/status.h"
#include "mesher/volume/sweep/sweep_volume.h"

namespace geode {

// `caps`: the volume's faces that are not sides (sources and targets; which is which is found on
// the mesh). `surface`: the model's quad mesh, quad_face set; every side face mapped in columns.
// `out` as mesh_volume_sweep gives it (surface nodes first, same ids; the targets' quads replaced
// by the swept ones). SweepReport: layers = the top level, source_quads = all sources' quads,
// segments and pinned set. `keep`: caps that must be sources (faces another volume shares, whose
// quads must stay; sweep_levels.h). kFailed naming what does not fit, or the first invalid hex.
Status mesh_volume_multisweep(const CadQuery& cad, Index volume, const std::vector<Index>& caps,
                              const Mesh& surface, const SweepOptions& opt, Mesh& out,
                              SweepReport* report = nullptr, const Context& ctx = {},
                              const std::vector<Index>& keep = {});

}  // namespace geode
