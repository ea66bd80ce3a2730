#include "mesher/core/cad_query.h"

namespace geode {

Projection CadQuery::project_to_faces(const std::vector<Index>& faces, const Vec3& p) const {
  Projection best;
  for (Index f : faces) {
    Projection pr = project_to_face(f, p);
    if (pr.ok && (!best.ok || pr.distance < best.distance)) {
      best = pr;
      best.entity = f;
    }
  }
  return best;
}

}  // namespace geode
