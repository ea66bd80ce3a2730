// Derived topology of a hex mesh in flat arrays (CSR), rebuilt on demand and never patched
// (DESIGN.md "Mesh data"). Everything is built by sorting 64-bit keys, O(n log n), with ties
// broken by element index so the result does not depend on the sort algorithm or thread count.
// Sized for tens of millions of hexes: no per-face heap allocation; the face build needs about
// 16 bytes per hex side (6 per hex) and 8 per node of scratch, the edge build 16 bytes per hex edge
// (12 per hex).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "mesher/core/context.h"
#include "mesher/core/mesh.h"

namespace geode {

// The unique quad faces of a hex mesh: hex sides with the same set of 4 nodes are one face.
struct FaceTopology {
  // #faces, ordered by their sorted node ids. Corners are those of the face's first incidence
  // (kHexFaces[side] of that hex), so the right-hand normal points out of that hex.
  std::vector<Quad> quads;
  // CSR: the incidences of face f are [offsets[f], offsets[f+1]), sorted by (hex, side). A face has
  // one incidence on the boundary, two inside; more only in a non-manifold (broken) mesh.
  std::vector<Index> offsets;      // #faces + 1
  std::vector<Index> inc_hex;      // #incidences (= 6 #hexes)
  std::vector<std::int8_t> inc_side;  // side 0..5 of inc_hex (hex_table.h, Exodus side - 1)
  std::vector<Index> hex_face;     // #hexes * 6: the face of side s of hex h is hex_face[6 h + s]

  Index num_faces() const { return static_cast<Index>(quads.size()); }
  Index num_incidences(Index f) const { return offsets[f + 1] - offsets[f]; }
  bool boundary(Index f) const { return num_incidences(f) == 1; }
};
FaceTopology build_faces(const std::vector<Hex>& hexes, const Context& ctx = {});

// For each hex side (6 h + s), the hex across it: kNone on the boundary and on faces shared by
// more than two hexes (see FaceTopology for those).
std::vector<Index> hex_neighbours(const FaceTopology& faces);

// The boundary faces (one incident hex) as quads oriented outward, in face order.
struct BoundaryFaces {
  std::vector<Quad> quads;          // #boundary faces, counter-clockwise seen from outside
  std::vector<Index> hex;           // the incident hex
  std::vector<std::int8_t> side;    // its side 0..5
  std::vector<Index> face;          // the FaceTopology face id
};
BoundaryFaces boundary_faces(const FaceTopology& faces);

// The unique edges of a hex mesh.
struct EdgeTopology {
  std::vector<std::array<Index, 2>> edges;  // #edges, (lower node, higher node), sorted
  std::vector<Index> hex_edge;              // #hexes * 12: the edge kHexEdges[e] of hex h at 12 h + e
  Index num_edges() const { return static_cast<Index>(edges.size()); }
};
EdgeTopology build_edges(const std::vector<Hex>& hexes, const Context& ctx = {});

// Node -> hex incidence in CSR: the hexes using node n are hexes[offsets[n] .. offsets[n+1]),
// ascending (a hex with a repeated node is listed once per occurrence).
struct NodeHexes {
  std::vector<Index> offsets;  // #nodes + 1
  std::vector<Index> hexes;    // 8 #hexes
};
NodeHexes node_to_hex(const std::vector<Hex>& hexes, Index num_nodes);

// The unique undirected edges of a quad surface, and for each the number of quads using it in
// each direction (for watertightness: a closed, consistently oriented surface has 1 and 1).
struct QuadEdges {
  std::vector<std::array<Index, 2>> edges;  // #edges, (lower node, higher node), sorted
  std::vector<Index> forward;               // uses as lower -> higher
  std::vector<Index> backward;              // uses as higher -> lower
};
QuadEdges quad_edges(const std::vector<Quad>& quads);

}  // namespace geode
