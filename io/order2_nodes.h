// Node order of second-order elements in each format (WriteOptions::order2). Internal to io/.
// Every format lists the 8 corners first in our (VTK) corner order, then one node per edge; only
// the order of the edges differs. Each table gives, for element node 8 + i, our hex edge
// (mesher/core/hex_table.h kHexEdges index):
//  - VTK_QUADRATIC_HEXAHEDRON (25) and Abaqus C3D20: bottom ring (0-1, 1-2, 2-3, 3-0), top ring
//    (4-5, 5-6, 6-7, 7-4), then the verticals (0-4, 1-5, 2-6, 3-7) (VTK file formats; Abaqus
//    Analysis User's Guide, "Three-dimensional solid element library");
//  - Exodus HEX20: bottom ring, verticals, top ring (SEACAS Ioss_Hex20.C edge_node_order);
//  - Gmsh 17: 0-1, 0-3, 0-4, 1-2, 1-5, 2-3, 2-6, 3-7, 4-5, 4-7, 5-6, 6-7 (Gmsh manual, "Node
//    ordering"; meshio's gmsh/common.py permutation agrees).
// Quad8 (VTK 23, Exodus SHELL8, Abaqus S8R, Gmsh 16): corners, then edges 0-1, 1-2, 2-3, 3-0 in
// every format: MidEdgeNodes::quad order.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "mesher/core/hex_table.h"
#include "mesher/core/mesh.h"
#include "mesher/core/order2.h"
#include "mesher/core/status.h"

namespace geode::io {

using Hex20Order = std::array<int, 12>;
inline constexpr Hex20Order kVtkHex20 = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
inline constexpr Hex20Order kAbaqusHex20 = kVtkHex20;
inline constexpr Hex20Order kExodusHex20 = {0, 1, 2, 3, 8, 9, 10, 11, 4, 5, 6, 7};
inline constexpr Hex20Order kGmshHex20 = {0, 3, 8, 1, 9, 2, 10, 11, 4, 7, 5, 6};

// The nodes of hex h: its 8 corners, then (order2 given) its 12 mid-edge nodes in `order`.
inline void hex_nodes(const Mesh& mesh, const MidEdgeNodes* order2, Index h,
                      const Hex20Order& order, std::vector<Index>& out) {
  out.assign(mesh.hexes[h].begin(), mesh.hexes[h].end());
  if (order2)
    for (int e : order) out.push_back(order2->hex[h][e]);
}

// The nodes of quad q: its 4 corners, then (order2 given) its 4 mid-edge nodes.
inline void quad_nodes(const Mesh& mesh, const MidEdgeNodes* order2, Index q,
                       std::vector<Index>& out) {
  out.assign(mesh.quads[q].begin(), mesh.quads[q].end());
  if (order2) out.insert(out.end(), order2->quad[q].begin(), order2->quad[q].end());
}

// Side s of hex h as a quad: corners kHexFaces[s], then (order2 given) the mid-edge nodes of its
// edges kHexFaceEdges[s], so edge k joins corners k and k + 1 as in quad_nodes().
inline void hex_side_nodes(const Mesh& mesh, const MidEdgeNodes* order2, Index h, int s,
                           std::vector<Index>& out) {
  out.clear();
  for (int k = 0; k < 4; ++k) out.push_back(mesh.hexes[h][kHexFaces[s][k]]);
  if (order2)
    for (int k = 0; k < 4; ++k) out.push_back(order2->hex[h][kHexFaceEdges[s][k]]);
}

// The mid-edge nodes fit the mesh: one entry per hex and quad, every index a node.
inline Status check_order2(const std::string& path, const Mesh& mesh, const MidEdgeNodes& m) {
  if (m.hex.size() != mesh.hexes.size() || m.quad.size() != mesh.quads.size())
    return Status::Internal(path + ": the mid-edge nodes were made for another mesh");
  const Index nn = mesh.nodes.size();
  auto bad = [nn](Index v) { return v < 0 || v >= nn; };
  for (const auto& e : m.hex)
    for (Index v : e)
      if (bad(v)) return Status::Internal(path + ": a mid-edge node is outside the mesh");
  for (const auto& e : m.quad)
    for (Index v : e)
      if (bad(v)) return Status::Internal(path + ": a mid-edge node is outside the mesh");
  return Status::Ok();
}

}  // namespace geode::io
