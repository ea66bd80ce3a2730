// Target-boundary imprinting for the multisweep (Blacker, "The Cooper tool", IMR 1996, section 4;
// Shepherd, Mitchell, Knupp and White, "Methods for multisweep automation", IMR 2000): a target's
// rim that lies inside the swept section, where no side column arrives (a nut's footprint circle on
// a plate's underside, a bore's rim over a cavity ceiling one layer down, the foot of a boss on a
// block's top), must be met by tracks of the section: one track per rim node, one section edge per
// rim edge. Each such closed rim loop is projected back along the sweep onto the source face the
// section there comes from: each rim node casts one straight ray along the side columns' mean
// displacement from the target's layer to the lower cap's layer, weighted by inverse squared
// distance from the node, its foot found by Newton on the cap (not lsq_projection.h's affine map,
// so on a sweep that curves over several layers the ray can miss the tracks' feet; review B6 of
// session 13). That source is re-meshed (mesh_face.h) in two kinds of region, the face outside
// the projected loops and the inside of each, so the projected loop is a hard curve of the
// source's mesh. Its nodes are the tracks that the multisweep pins to the rim nodes they came from
// (multisweep.h).
#pragma once
#include <utility>
#include <vector>

#include "mesher/core/cad_query.h"
#include "mesher/core/context.h"
#include "mesher/core/mesh.h"
#include "mesher/core/status.h"
#include "mesher/volume/map/volume_boundary.h"
#include "mesher/volume/sweep/sweep_levels.h"

namespace geode::volume {

struct TargetImprint {
  // (target rim node, the source node projected from it), ascending by rim node.
  std::vector<std::pair<Index, Index>> pins;
  std::vector<Index> remeshed;  // the source faces re-meshed, ascending
  Index loops = 0;              // rim loops imprinted
};

// `vb`, `lv`: the volume's boundary and levels on `surface`. Closed loops of target rim edges whose
// nodes no side column reaches are imprinted; rim chains that end on a column are left as they are
// (the multisweep pins them by proximity, as before). With loops, `out` is `surface` with each
// re-meshed source's quads replaced (its new nodes appended, owned by the face with their (u, v));
// without, `out` is left empty and `imp` has no pins. kFailed naming the loop when it does not
// land inside one source face of this volume alone (a face another volume shares keeps its mesh),
// lands on a face periodic in (u, v) (its seam is not handled), crosses that face's boundary,
// nests in another loop, or a region does not mesh all-quad.
Status imprint_target_rims(const CadQuery& cad, Index volume, const VolumeBoundary& vb,
                           const SweepLevels& lv, const Mesh& surface, Mesh& out,
                           TargetImprint& imp, const Context& ctx = {});

}  // namespace geode::volume
