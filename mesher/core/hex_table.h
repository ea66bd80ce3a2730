// The one table of the hexahedron's local topology, used by every algorithm (tested against itself
// in tests/core/hex_table_test.cpp). Corner order is VTK's, which is also Exodus II HEX8's.
//
//        7-----------6          z
//       /|          /|          |  y
//      / |         / |          | /
//     4-----------5  |          |/
//     |  3--------|--2          +------ x
//     | /         | /
//     |/          |/
//     0-----------1
//
// Faces are listed in Exodus side order (side s+1 in a side set is kHexFaces[s]); each is
// counter-clockwise seen from outside, so its right-hand normal points out of the hex.
#pragma once
#include <array>

namespace geode {

// Reference position of each corner in the unit cube.
inline constexpr std::array<std::array<int, 3>, 8> kHexCornerRef = {{
    {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};

// Edges: 0-3 bottom, 4-7 top, 8-11 vertical. Parallel classes (the three dual sheets through a
// hex): edges along x {0,2,4,6}, along y {1,3,5,7}, along z {8,9,10,11}.
inline constexpr std::array<std::array<int, 2>, 12> kHexEdges = {{
    {0, 1}, {1, 2}, {3, 2}, {0, 3}, {4, 5}, {5, 6}, {7, 6}, {4, 7},
    {0, 4}, {1, 5}, {2, 6}, {3, 7}}};
inline constexpr std::array<int, 12> kHexEdgeDirection = {0, 1, 0, 1, 0, 1, 0, 1, 2, 2, 2, 2};

// Faces, outward, Exodus side order: y=0, x=1, y=1, x=0, z=0, z=1.
inline constexpr std::array<std::array<int, 4>, 6> kHexFaces = {{
    {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {0, 4, 7, 3}, {0, 3, 2, 1}, {4, 5, 6, 7}}};
// The hex edge of quad edge e of side s (joining corners e and (e+1)%4 of kHexFaces[s]).
inline constexpr std::array<std::array<int, 4>, 6> kHexFaceEdges = {{
    {0, 9, 4, 8}, {1, 10, 5, 9}, {2, 11, 6, 10}, {8, 7, 11, 3}, {3, 2, 1, 0}, {4, 5, 6, 7}}};
inline constexpr std::array<int, 6> kHexOppositeFace = {2, 3, 0, 1, 5, 4};
// The reference axis normal to each face (0 x, 1 y, 2 z).
inline constexpr std::array<int, 6> kHexFaceAxis = {1, 0, 1, 0, 2, 2};

// The three edge neighbours of each corner, ordered so that det(p[a]-p[c], p[b]-p[c], p[d]-p[c])
// is positive on the reference cube: the corner Jacobian of Verdict (SAND2007-1751).
inline constexpr std::array<std::array<int, 3>, 8> kHexCornerNeighbours = {{
    {1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7}, {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}}};

// Quads: corners 0..3 counter-clockwise about the outward normal; edge e joins e and (e+1)%4.

}  // namespace geode
