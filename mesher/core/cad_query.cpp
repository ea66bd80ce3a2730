#include "mesher/core/cad_query.h"

#include <algorithm>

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

Projection CadQuery::project_to_curve_local(Index curve, const Vec3& p, double t) const {
  return project_to_curve(curve, p, t);
}

Projection CadQuery::project_to_face_local(Index face, const Vec3& p,
                                           const std::array<double, 2>& uv) const {
  return project_to_face(face, p, uv);
}

std::vector<FaceLoop> CadQuery::face_loops(Index) const { return {}; }

std::array<double, 2> CadQuery::curve_uv_on_face(Index curve, double t, Index face, int) const {
  Projection pr = project_to_face(face, eval_curve(curve, t).p);
  return {pr.u, pr.v};
}

std::vector<Index> CadQuery::curves_of_vertex(Index vertex) const {
  std::vector<Index> out;
  for (Index c = 0; c < num_curves(); ++c) {
    const std::array<Index, 2> v = vertices_of_curve(c);
    if (v[0] == vertex || v[1] == vertex) out.push_back(c);
  }
  return out;
}

double CadQuery::vertex_parameter_on_curve(Index vertex, Index curve) const {
  const std::array<Index, 2> v = vertices_of_curve(curve);
  const ParamRange r = curve_range(curve);
  if (v[0] == vertex && v[1] != vertex) return r.lo;
  if (v[1] == vertex && v[0] != vertex) return r.hi;
  if (v[0] == vertex) return r.lo;  // both ends: a closed curve with its vertex, start by convention
  return project_to_curve(curve, vertex_point(vertex)).u;
}

std::array<double, 2> CadQuery::vertex_uv_on_face(Index vertex, Index face) const {
  const std::vector<Index> on_face = curves_of_face(face);
  for (Index c : curves_of_vertex(vertex))
    if (std::find(on_face.begin(), on_face.end(), c) != on_face.end())
      return curve_uv_on_face(c, vertex_parameter_on_curve(vertex, c), face);
  const Projection pr = project_to_face(face, vertex_point(vertex));
  return {pr.u, pr.v};
}

}  // namespace geode
