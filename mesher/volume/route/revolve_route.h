// The routing test and interval constraints of the rotational sweep (revolve_volume.h), from the
// CAD geometry alone (CadQuery gives no surface types): curves are sampled, circle arcs found
// (three points give the circle, the others must lie on it), and their common axis taken. A
// volume revolves when
//  - every face is either a side: four-sided (face_corners.h) with one pair of opposite sides
//    made of arcs about the axis and the other of curves lying each in one meridian half-plane,
//    the face itself being the surface of revolution of such a meridian curve (sample points
//    turned into its half-plane project onto it), one of the two meridian sides on the common cut
//    half-plane; or a cap: planar, normal to the axis, two loops of arcs whose vertices sit at
//    the same angles (an annulus), not shared with another volume (the revolve re-meshes it);
//  - no face reaches the axis (a disc cap or a pole would need degenerate hexes).
// Constraints: each cap's inner arcs and outer arcs between two consecutive vertex angles have
// equal interval counts (one extra IntervalProblem::Face past the CAD faces, as in
// multisweep_constraints.h), so every circle of the boundary gets the same node count; the side
// faces get their mapped sides from add_sweep_constraints().
#pragma once
#include <string>
#include <vector>

#include "mesher/core/cad_query.h"
#include "mesher/curve/intervals.h"
#include "mesher/volume/route/face_corners.h"
#include "mesher/volume/sweep/revolve_volume.h"

namespace geode::route {

// True with `spec` and the side faces (ascending) when the volume revolves; else false with `why`.
bool revolvable(const CadQuery& cad, Index volume, const std::vector<FaceCorners>& corners,
                RevolveSpec& spec, std::vector<Index>& sides, std::string& why);

// Appends the caps' equations to pb.faces; returns how many.
Index add_revolve_constraints(const CadQuery& cad, const RevolveSpec& spec, IntervalProblem& pb);

}  // namespace geode::route
