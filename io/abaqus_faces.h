// Abaqus C3D8 face numbering (Abaqus Analysis User's Guide, "Solid (continuum) elements",
// face definitions of the 8-node brick): S1 (1,2,3,4), S2 (5,8,7,6), S3 (1,5,6,2), S4 (2,6,7,3),
// S5 (3,7,8,4), S6 (4,8,5,1), 1-based corners. Abaqus' C3D8 corner order is the same as VTK's
// and Exodus', so only the face numbers differ from hex_table.h. Checked in tests/io/inp_test.cpp.
#pragma once
#include <array>

namespace geode::io {

// Corners (0-based, our = Abaqus corner order) of faces S1..S6.
inline constexpr std::array<std::array<int, 4>, 6> kAbaqusC3D8Faces = {
    {{0, 1, 2, 3}, {4, 7, 6, 5}, {0, 4, 5, 1}, {1, 5, 6, 2}, {2, 6, 7, 3}, {3, 7, 4, 0}}};

// Abaqus face number (1..6) of our side s (kHexFaces[s], Exodus side s+1).
inline constexpr std::array<int, 6> kAbaqusFaceOfSide = {3, 4, 5, 6, 1, 2};
// Our side (0..5) of Abaqus face S<k>, index k-1.
inline constexpr std::array<int, 6> kSideOfAbaqusFace = {4, 5, 0, 1, 2, 3};

}  // namespace geode::io
