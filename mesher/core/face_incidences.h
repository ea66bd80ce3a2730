// The face incidences of a hex mesh alone: build_faces (topology.h) without its quads and
// hex_face arrays, for checks that read each face once (validate.h check_mesh: at 913,752 hexes
// the two arrays are 78 of the build's 218 MB). Implemented in topology.cpp, beside build_faces.
#pragma once
#include "mesher/core/topology.h"

namespace geode {

// offsets, inc_hex and inc_side as build_faces makes them (the same faces in the same order);
// quads and hex_face empty, so num_faces() is 0: the face count is offsets.size() - 1.
FaceTopology build_face_incidences(const std::vector<Hex>& hexes, const Context& ctx = {});

}  // namespace geode
