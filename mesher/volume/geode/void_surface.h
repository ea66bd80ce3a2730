// Steps 3 and 4 of Geode (Leland et al., IMR 1998, section 3): every void-facing quad of the
// necklace becomes two triangles, on the diagonal whose two triangles have the larger minimum
// angle (better tets meet them), and those triangles, unchanged, are the boundary TetGen meshes.
#pragma once
#include <vector>

#include "mesher/core/mesh.h"
#include "mesher/volume/geode/necklace.h"
#include "mesher/volume/geode/tet_mesher.h"

namespace geode {

// One NecklaceHex per hex of `host` (a NecklaceLayer host: top side 5), with diagonal_from the
// top corner (4 or 5) starting the better diagonal; ties go to corner 4.
std::vector<NecklaceHex> choose_void_split(const Mesh& host);

// The smallest angle (radians) of the triangle a b c; 0 for a degenerate one.
double triangle_min_angle(const Vec3& a, const Vec3& b, const Vec3& c);

struct VoidSurface {
  TetMeshInput input;              // points: the top nodes of the necklace; triangles: the split
  std::vector<Index> host_node;    // per input point, its node in host
  double mean_edge = 0.0;          // mean triangle edge length (model units)
  double min_angle_deg = 0.0;      // smallest triangle angle
};
// The triangles of the split, counter-clockwise seen from the void, over the top nodes of host.
VoidSurface void_surface(const Mesh& host, const std::vector<NecklaceHex>& necklace);

}  // namespace geode
