// The dual of a hex mesh: sheets and chords (Murdoch et al., "The spatial twist continuum", 1997;
// seed sheet-insertion.txt, "The dual"). A sheet is the set of hexes crossed by one class of
// parallel edges: in each hex the 4 edges of one direction (kHexEdgeDirection) belong to one sheet,
// and a sheet continues through every hex that shares one of those edges. A chord is the same on a
// quad surface (here: the boundary quads of the hexes), 2 edge classes per quad.
//
// Extraction is linear in the mesh size given the edge topology (topology.h build_edges): one
// union-find pass over the (hex, direction) edge incidences, with path halving and union by the
// lower element, then one numbering pass. Ids are deterministic: sheets are numbered in the order
// of their lowest (hex, direction) element, 3 hex + direction.
#pragma once
#include <cstdint>
#include <vector>

#include "mesher/core/context.h"
#include "mesher/core/mesh.h"
#include "mesher/core/topology.h"

namespace geode {

struct SheetSet {
  // #hexes * 3: the sheet crossing hex h along reference direction d (0 x, 1 y, 2 z of
  // kHexCornerRef) is hex_sheet[3 h + d].
  std::vector<Index> hex_sheet;
  // #edges (EdgeTopology order): the sheet of each unique edge.
  std::vector<Index> edge_sheet;
  // CSR, #sheets + 1 offsets: the (hex, direction) elements of sheet s are
  // elements[offsets[s] .. offsets[s+1]), ascending, each 3 hex + direction. A hex crossed twice
  // by one sheet (a self-intersection) appears twice, with two directions.
  std::vector<Index> offsets;
  std::vector<Index> elements;

  Index num_sheets() const { return static_cast<Index>(offsets.size()) - 1; }
  // Number of (hex, direction) crossings of sheet s (= its hex count unless it self-intersects).
  Index size(Index s) const { return offsets[s + 1] - offsets[s]; }
  // The distinct hexes of sheet s, ascending.
  std::vector<Index> hexes(Index s) const;
  // The three sheets through hex h (one per direction; equal ids where a sheet self-intersects).
  std::array<Index, 3> sheets_of_hex(Index h) const {
    return {hex_sheet[3 * h], hex_sheet[3 * h + 1], hex_sheet[3 * h + 2]};
  }
};

// The sheets of an all-hex mesh. `edges` must be build_edges(mesh.hexes).
SheetSet extract_sheets(const Mesh& mesh, const EdgeTopology& edges);
SheetSet extract_sheets(const Mesh& mesh, const Context& ctx = {});

// The sheet of the edge (a, b) of the mesh, kNone if no hex has that edge.
Index sheet_of_edge(const SheetSet& sheets, const EdgeTopology& edges, Index a, Index b);

// Sheets crossing some hex twice (two directions of one hex in the same sheet), ascending.
std::vector<Index> self_intersecting_sheets(const SheetSet& sheets);

// Sheets that touch themselves: an interior face whose two hexes are both crossed by the sheet in
// the direction normal to the face (the sheet's two layers lie against each other across it).
// Counted on faces only: a sheet touching itself only along an edge or at a node is not reported.
// Ascending. `faces` must be build_faces(mesh.hexes).
std::vector<Index> self_touching_sheets(const SheetSet& sheets, const FaceTopology& faces);

// Chords of the boundary quads of a hex mesh (the dual curves of its boundary surface).
struct ChordSet {
  BoundaryFaces boundary;          // the boundary quads (topology.h), outward
  // #boundary quads * 2: the chord of class c of boundary quad q is quad_chord[2 q + c]. Class c
  // is the chord dual to the quad's edges c and c + 2 (quad edge e joins corners e and (e+1) % 4),
  // the same convention as the sheets: a chord continues into the quad across each of those edges.
  std::vector<Index> quad_chord;
  std::vector<Index> offsets;      // CSR, #chords + 1
  std::vector<Index> elements;     // 2 q + c per chord, ascending
  Index num_chords() const { return static_cast<Index>(offsets.size()) - 1; }
  Index size(Index c) const { return offsets[c + 1] - offsets[c]; }
};
// `faces` and `edges` must be build_faces / build_edges of mesh.hexes.
ChordSet extract_boundary_chords(const Mesh& mesh, const FaceTopology& faces,
                                 const EdgeTopology& edges);

}  // namespace geode
