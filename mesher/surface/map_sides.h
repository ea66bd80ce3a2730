// Which boundary positions of a face are the four corners of a mapped (structured) mesh.
// Interval assignment uses it to make opposite sides equal; mesh_face() to choose mapping.
#pragma once
#include <array>
#include <optional>

#include "mesher/core/cad_query.h"
#include "mesher/core/mesh.h"
#include "mesher/surface/face_boundary.h"

namespace geode::surface {

struct MapSides {
  // Positions in FaceBoundary::loop_nodes (all in loop 0) of the four corners, in loop order.
  std::array<Index, 4> corners{{kNone, kNone, kNone, kNone}};
  // Intervals on side k, from corners[k] to corners[(k+1)%4]; mapping needs counts[0] == counts[2]
  // and counts[1] == counts[3].
  std::array<Index, 4> counts{{0, 0, 0, 0}};
  // Interior angle (radians, measured on the surface) at each corner.
  std::array<double, 4> angles{{0, 0, 0, 0}};

  bool counts_match() const { return counts[0] == counts[2] && counts[1] == counts[3]; }
};

struct MapSidesOptions {
  double corner_max_angle = 135.0;  // degrees: a CAD vertex below this is a corner (a paving "row
                                    // end", Blacker and Stephenson 1991)
  double relaxed_max_angle = 165.0; // degrees: with fewer than 4 such vertices, the 4 sharpest
                                    // are corners if all are below this and the others are not
};

// Interior angle (radians in [0, 2 pi]) at position k of loop l of the boundary, measured in the
// tangent plane of the face: the turn from the next entry to the previous one about the normal.
// A slit (previous and next entry are one mesh node) measures 2 pi.
double boundary_angle(const CadQuery& cad, const FaceBoundary& b, const Mesh& mesh, Index l,
                      Index k);

// The MapSides of a single-loop face with the given corners (positions in loop_nodes, loop
// order): side counts and corner angles. nullopt when the face has several loops, a corner is
// out of range or out of order, or the loop has a degenerate side (a pole or apex).
std::optional<MapSides> sides_at(const CadQuery& cad, const FaceBoundary& b, const Mesh& mesh,
                                 const std::array<Index, 4>& corners);

// The four corners of a single-loop face whose CAD vertices show four logical sides, or nullopt
// (several loops, a degenerate side of zero length such as a pole or apex, or not four sides).
std::optional<MapSides> map_sides(const CadQuery& cad, const FaceBoundary& b, const Mesh& mesh,
                                  const MapSidesOptions& opt = {});

}  // namespace geode::surface
