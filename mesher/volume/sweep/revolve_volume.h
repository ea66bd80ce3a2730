// Rotational sweeping of a solid of revolution that does not reach its axis (a hollow shaft, a
// ring): the meridian section at one cut angle is meshed with quads and swept once around the
// axis, closing on itself (the periodic case of one-to-one sweeping, where source and target are
// the same virtual face). The side faces (surfaces of revolution split at the cut, four-sided:
// two circle arcs about the axis, two meridian curves) keep their mapped surface quads; the planar
// annular caps normal to the axis are re-meshed as polar grids (rings x the arcs' nodes), which
// gives the structure every angular layer needs. The section's interior nodes are placed on each
// layer by the least-squares affine projection of Roca and Sarrate (IMR 2006, lsq_projection.h)
// from the cut layer: a rotation of the boundary loop is reproduced exactly.
#pragma once
#include <vector>

#include "mesher/core/cad_query.h"
#include "mesher/core/context.h"
#include "mesher/core/mesh.h"
#include "mesher/core/status.h"
#include "mesher/volume/sweep/sweep_volume.h"

namespace geode {

struct RevolveSpec {
  Vec3 origin = Vec3::Zero();      // a point of the axis
  Vec3 axis = Vec3::UnitZ();       // unit axis direction
  Vec3 radial0 = Vec3::UnitX();    // unit, normal to the axis: the half-plane of the cut
  std::vector<Index> caps;         // planar annular faces normal to the axis (re-meshed), ascending
};

// `surface` as for mesh_volume_sweep; every non-cap face of the volume must carry a mapped mesh
// whose nodes on the cut half-plane, with the caps' radial lines there, form one closed loop from
// which every boundary quad lies in exactly one angular column of the same length. `out` gets the
// nodes of `surface` (same ids, the caps' old interior nodes unused), the caps' new nodes, the
// section's nodes layer by layer; the hexes; one Block {1, volume, "sweep"}; the boundary quads
// outward (caps replaced by their polar grids). kFailed when the structure does not allow it or
// naming the first hex that is not valid (exact test). report: layers = angular steps,
// source_quads = section quads.
Status mesh_volume_revolve(const CadQuery& cad, Index volume, const RevolveSpec& spec,
                           const Mesh& surface, const SweepOptions& opt, Mesh& out,
                           SweepReport* report = nullptr, const Context& ctx = {});

}  // namespace geode
