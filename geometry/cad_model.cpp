// CadModel's plain-data accessors and topology queries (load, imprint, evaluation and projection
// live in their own files).
#include "geometry/cad_model.h"

#include <BRepTopAdaptor_FClass2d.hxx>

#include "geometry/cad_model_impl.h"

namespace geode {

const char* to_string(SurfaceType t) {
  switch (t) {
    case SurfaceType::kPlane: return "plane";
    case SurfaceType::kCylinder: return "cylinder";
    case SurfaceType::kCone: return "cone";
    case SurfaceType::kSphere: return "sphere";
    case SurfaceType::kTorus: return "torus";
    case SurfaceType::kBSpline: return "bspline";
    case SurfaceType::kBezier: return "bezier";
    case SurfaceType::kRevolution: return "revolution";
    case SurfaceType::kExtrusion: return "extrusion";
    case SurfaceType::kOffset: return "offset";
    case SurfaceType::kOther: return "other";
  }
  return "other";
}

const char* to_string(CurveType t) {
  switch (t) {
    case CurveType::kLine: return "line";
    case CurveType::kCircle: return "circle";
    case CurveType::kEllipse: return "ellipse";
    case CurveType::kHyperbola: return "hyperbola";
    case CurveType::kParabola: return "parabola";
    case CurveType::kBSpline: return "bspline";
    case CurveType::kBezier: return "bezier";
    case CurveType::kOffset: return "offset";
    case CurveType::kOther: return "other";
  }
  return "other";
}

std::string file_label(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

CadModel::CadModel() : impl_(std::make_unique<Impl>()) {}
CadModel::~CadModel() = default;
CadModel::CadModel(CadModel&&) noexcept = default;
CadModel& CadModel::operator=(CadModel&&) noexcept = default;

const std::string& CadModel::path() const { return impl_->path; }
const std::vector<CadVertex>& CadModel::vertices() const { return impl_->vertices; }
const std::vector<CadCurve>& CadModel::curves() const { return impl_->curves; }
const std::vector<CadFace>& CadModel::faces() const { return impl_->faces; }
const std::vector<CadVolume>& CadModel::volumes() const { return impl_->volumes; }
BoundingBox CadModel::bbox() const { return impl_->box; }

Index CadModel::num_vertices() const { return static_cast<Index>(impl_->vertices.size()); }
Index CadModel::num_curves() const { return static_cast<Index>(impl_->curves.size()); }
Index CadModel::num_faces() const { return static_cast<Index>(impl_->faces.size()); }
Index CadModel::num_volumes() const { return static_cast<Index>(impl_->volumes.size()); }

Vec3 CadModel::vertex_point(Index vertex) const { return impl_->vertices.at(vertex).point; }

std::vector<Index> CadModel::curves_of_face(Index face) const { return impl_->faces.at(face).curves; }
std::vector<Index> CadModel::faces_of_volume(Index volume) const {
  return impl_->volumes.at(volume).faces;
}
std::vector<Index> CadModel::faces_of_curve(Index curve) const { return impl_->curves.at(curve).faces; }
std::array<Index, 2> CadModel::vertices_of_curve(Index curve) const {
  const CadCurve& c = impl_->curves.at(curve);
  if (c.closed) return {kNone, kNone};
  return c.vertices;
}

ParamRange CadModel::curve_range(Index curve) const {
  const EdgeGeom& g = impl_->egeom.at(curve);
  ParamRange r{g.first, g.last, false, 0.0};
  if (!g.curve.IsNull() && g.curve->IsPeriodic() && impl_->curves[curve].closed) {
    r.periodic = true;
    r.period = g.curve->Period();
  }
  return r;
}

std::array<ParamRange, 2> CadModel::face_range(Index face) const {
  const FaceGeom& g = impl_->fgeom.at(face);
  const CadFace& f = impl_->faces[face];
  std::array<ParamRange, 2> r{ParamRange{g.umin, g.umax, false, 0.0},
                              ParamRange{g.vmin, g.vmax, false, 0.0}};
  // Periodic only when the face closes around the period (a full cylinder, not a half one).
  if (f.periodic_u) {
    const double per = g.surface->UPeriod();
    if (g.umax - g.umin >= per * (1.0 - 1e-9)) r[0] = {g.umin, g.umax, true, per};
  }
  if (f.periodic_v) {
    const double per = g.surface->VPeriod();
    if (g.vmax - g.vmin >= per * (1.0 - 1e-9)) r[1] = {g.vmin, g.vmax, true, per};
  }
  return r;
}

}  // namespace geode
