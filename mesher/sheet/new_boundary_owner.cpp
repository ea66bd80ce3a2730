// The owner of a new boundary node; see new_boundary_owner.h.
#include "mesher/sheet/new_boundary_owner.h"

#include <algorithm>

namespace geode {
namespace {

// The CAD faces a parent lies on (a curve: the faces it bounds; a vertex: those of its curves);
// false when the parent is owned by the volume or by nobody.
bool add_parent_faces(const Owner& o, const CadQuery& cad, std::vector<Index>& faces) {
  if (o.dim == OwnerDim::kSurface) {
    faces.push_back(o.id);
  } else if (o.dim == OwnerDim::kCurve || o.dim == OwnerDim::kVertex) {
    const std::vector<Index> curves =
        o.dim == OwnerDim::kCurve ? std::vector<Index>{o.id} : cad.curves_of_vertex(o.id);
    for (Index c : curves) {
      const std::vector<Index> f = cad.faces_of_curve(c);
      faces.insert(faces.end(), f.begin(), f.end());
    }
  } else {
    return false;
  }
  return true;
}

}  // namespace

Owner new_boundary_owner(const std::vector<OwnerParent>& parents, const Vec3& point,
                     const CadQuery& cad, Index volume) {
  const Owner o = derive_owner(parents, cad, volume);
  if (o.dim != OwnerDim::kVolume && o.dim != OwnerDim::kNone) return o;
  std::vector<Index> faces;
  for (const OwnerParent& p : parents)
    if (!add_parent_faces(p.owner, cad, faces)) return o;
  std::sort(faces.begin(), faces.end());  // ties in distance go to the lowest face id
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  if (faces.empty()) return o;
  const Projection pr = cad.project_to_faces(faces, point);
  if (!pr.ok || pr.entity == kNone) return o;
  return {OwnerDim::kSurface, pr.entity, pr.u, pr.v};
}

}  // namespace geode
