// See volume_boundary.h.
#include "mesher/volume/geode/volume_boundary.h"

#include <algorithm>
#include <map>

namespace geode {

VolumeBoundary volume_boundary(const Mesh& surface, const std::vector<Index>& faces,
                               const std::vector<bool>& flip) {
  VolumeBoundary vb;
  std::map<Index, bool> want;
  for (std::size_t i = 0; i < faces.size(); ++i) want[faces[i]] = i < flip.size() && flip[i];
  std::vector<Index> local(surface.nodes.size(), kNone);
  for (Index q = 0; q < surface.num_quads(); ++q) {
    const auto it = want.find(surface.quad_face[q]);
    if (it == want.end()) continue;
    Quad k = surface.quads[q];
    if (it->second) std::swap(k[1], k[3]);
    for (Index& n : k) {
      if (local[n] == kNone) {
        local[n] = vb.mesh.nodes.add(surface.nodes.point(n), surface.nodes.owner(n));
        vb.surface_node.push_back(n);
      }
      n = local[n];
    }
    vb.mesh.quads.push_back(k);
    vb.mesh.quad_face.push_back(surface.quad_face[q]);
  }
  return vb;
}

}  // namespace geode
