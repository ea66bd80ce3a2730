// The closed boundary quad mesh of one CAD volume, cut out of a model's surface mesh
// (mesh_surfaces.h): the quads of the volume's faces, turned so they run counter-clockwise about
// the volume's outward normal, over a compact numbering of their nodes (owners kept).
#pragma once
#include <vector>

#include "mesher/core/mesh.h"

namespace geode {

struct VolumeBoundary {
  Mesh mesh;                        // nodes (compact) and quads with quad_face
  std::vector<Index> surface_node;  // per node of `mesh`, its node in the model's surface mesh
};

// faces: the volume's CAD faces; flip[i]: reverse the quads of faces[i] (the face's stored
// orientation is outward of another volume).
VolumeBoundary volume_boundary(const Mesh& surface, const std::vector<Index>& faces,
                               const std::vector<bool>& flip);

}  // namespace geode
