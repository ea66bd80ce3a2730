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

std::vector<FaceLoop> CadQuery::face_loops(Index) const { return {}; }

std::array<double, 2> CadQuery::curve_uv_on_face(Index curve, double t, Index face, int) const {
  Projection pr = project_to_face(face, eval_curve(curve, t).p);
  return {pr.u, pr.v};
}

}  // namespace geode
