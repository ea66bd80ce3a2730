// The Geode transition template (Leland et al., "The Geode algorithm", IMR 1998, section 2.3 and
// figure 2; issue 4): one hex whose bottom face is diced 2x2 (to meet the diced hex mesh) and whose
// top face is split on a diagonal into two triangles, each diced into three quads (to meet the
// diced tet mesh), filled with 26 hexes. Published counts: 48 nodes (32 boundary, 16 inside),
// 114 edges, 93 faces of which 30 on the boundary.
//
// The 26-hex filling was derived by a complete-by-shelling search (bench/template_search, after
// Verhetsel, Pellerin and Remacle 2019) over the bottom-fan side pattern; its embedding by
// optimize_template_embedding (template_embedding.h). It has every published count, and its
// symmetry is the half turn about the vertical axis (which maps the top diagonal onto itself and
// swaps the two top triangles), not the reflection through the diagonal's vertical plane that the
// published template has: it is a different filling with the same counts (see template.cpp).
//
// Canonical frame: the unit cube, VTK corners (hex_table.h); bottom z = 0 (side 4), top z = 1
// (side 5). Diagonal 0 splits the top along corners 4-6, diagonal 1 along corners 5-7. The four
// side faces (sides 0..3) carry the same 5-quad, 9-node pattern, symmetric under reflection across
// the face's vertical mid-line; their vertical edges are not split.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "mesher/core/mesh.h"

namespace geode {

// The two mirror-symmetric 5-quad side patterns that meet the definition (the only two: see
// symmetric_side_patterns). With bottom corners A0, A1, bottom midpoint Am, top corners B0, B1,
// top midpoint Bm and inner nodes L, C, R (L nearer A0):
// - kTopFan:    (A0,Am,C,L) (Am,A1,R,C) (L,C,R,Bm) (A0,L,Bm,B0) (A1,B1,Bm,R); Bm has 4 edges.
// - kBottomFan: (A0,Am,L,B0) (Am,R,C,L) (A1,B1,R,Am) (R,B1,Bm,C) (L,C,Bm,B0); Am has 4 edges.
enum class SidePattern { kTopFan, kBottomFan };
const char* to_string(SidePattern p);

// The prescribed boundary: 32 nodes and 30 quads, each counter-clockwise seen from outside.
struct TemplateBoundary {
  std::vector<Vec3> nodes;
  std::vector<Quad> quads;
  std::vector<std::int8_t> side;  // hex_table side (0..5) of each quad
};
TemplateBoundary transition_template_boundary(int diagonal, SidePattern pattern);

// Side patterns meeting the definition (9 nodes, 5 quads, bottom and top edges split at their
// midpoints, vertical edges not split, every inner node of degree >= 3, no quad with a straight
// angle at an edge midpoint, mirror-symmetric), each as 5 quads over the local labels
// 0 A0, 1 Am, 2 A1, 3 B1, 4 Bm, 5 B0, 6..8 inner nodes; found by exhaustive enumeration.
std::vector<std::array<std::array<int, 4>, 5>> symmetric_side_patterns();

// A template in its canonical frame (the unit cube, top = side 5 at z = 1).
struct CanonicalTemplate {
  std::vector<Vec3> points;                   // in the unit cube
  std::vector<std::array<int, 8>> hexes;      // VTK order, indices into points
};

// The transition template with the recorded optimized embedding, top split on `diagonal`
// (0: corners 4-6, 1: corners 5-7; diagonal 1 is diagonal 0 turned a quarter about the vertical
// axis). Points 0..31 are transition_template_boundary(diagonal, kBottomFan)'s nodes (same order,
// side inner nodes moved to the optimized positions), 32..47 the inside nodes.
CanonicalTemplate transition_template(int diagonal);

// Points of the diagonal-0 frame moved to `diagonal`'s: unchanged for 0, turned a quarter about
// the vertical axis, (x, y) -> (1 - y, x), for 1 (a rotation, so hexes keep their orientation).
std::vector<Vec3> turn_to_diagonal(std::vector<Vec3> points, int diagonal);

// The 26 hexes over that numbering for diagonal 0, as the search found them.
const std::vector<std::array<int, 8>>& transition_template_hexes();

// What check_transition_template measured.
struct TemplateReport {
  int hexes = 0, nodes = 0, boundary_nodes = 0, interior_nodes = 0;
  int edges = 0, faces = 0, boundary_faces = 0;
  bool faces_shared_by_at_most_two = false;  // no face in three or more hexes
  bool boundary_on_cube = false;             // every boundary face lies on a face of the cube
  bool bottom_is_2x2 = false, top_is_diced_triangles = false, sides_mirror_symmetric = false;
  double volume = 0.0;                       // sum of hex volumes (1 for a tiling)
  double min_scaled_jacobian = 0.0;
  bool all_valid_exact = false;              // det J > 0 everywhere in every hex
  std::string problem;                       // first failed property, empty when all hold

  bool ok() const { return problem.empty(); }
};
TemplateReport check_transition_template(const std::vector<Vec3>& points,
                                         const std::vector<std::array<int, 8>>& hexes,
                                         int diagonal);

}  // namespace geode
