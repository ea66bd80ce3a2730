// The logical shape of a CAD face from its vertex angles (the corner classification used by
// mapping and submapping, White 1996; Blacker and Stephenson 1991 for the 135 degree "end"
// threshold): every junction of two curve uses in a loop gets its interior angle measured in the
// face's tangent plane from the curves' tangents, and is an end (~90), a side (~180), a corner
// (~270) or a reversal (~360). A face maps when its one loop has four ends and no corners; it
// submaps when the counts satisfy ends - corners - 2 reversals = 4 with every angle near a
// multiple of 90 degrees.
#pragma once
#include <vector>

#include "mesher/core/cad_query.h"

namespace geode::route {

struct CornerOptions {
  double end_max_deg = 135.0;     // angle below this: an end (a corner of a mapped face)
  double corner_min_deg = 225.0;  // above this: a reflex corner (315: a reversal)
  double right_tol_deg = 35.0;    // "near a multiple of 90" for the submap test
  // As surface::map_sides() (the face mesher's choice, so the routing agrees with the mapping):
  // fewer than four ends, but the four sharpest junctions below this and the others not.
  double relaxed_end_max_deg = 165.0;
};

enum class JunctionType : signed char { kEnd = 1, kSide = 0, kCorner = -1, kReversal = -2 };

struct Junction {
  Index use = 0;              // the junction is at the end of loop use `use` (start of use+1)
  Index vertex = kNone;       // kNone where the CAD does not give it (closed curve)
  double angle_deg = 180.0;   // interior angle
  JunctionType type = JunctionType::kSide;
};

struct FaceCorners {
  Index face = kNone;
  std::vector<FaceLoop> loops;
  std::vector<std::vector<Junction>> junctions;  // per loop, one per use
  bool degenerate = false;      // a use has no tangent (a pole or an apex)
  int ends = 0, corners = 0, reversals = 0;      // over the outer loop
  bool right_angles = true;     // every junction within right_tol of a multiple of 90 degrees
  // The four junctions of loop 0 that are the corners of a mapped face (map_sides()'s rule:
  // exactly four strict ends, or relaxed), ascending; empty when the face is not four-sided.
  std::vector<Index> map_ends;
  bool four_sided() const { return loops.size() == 1 && !degenerate && map_ends.size() == 4; }
  bool submappable() const {
    return loops.size() == 1 && !degenerate && right_angles && ends - corners - 2 * reversals == 4;
  }
  // The uses of loop 0 in the logical side s (0..3) of a four-sided face: from the use after the
  // s-th of map_ends up to and including the use ending at the next.
  std::vector<Index> side_uses(int s) const;
};

FaceCorners face_corners(const CadQuery& cad, Index face, const CornerOptions& opt = {});

}  // namespace geode::route
