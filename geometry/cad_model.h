// The CAD model as plain data: integer ids (0-based, deterministic across runs) for vertices,
// curves, faces and volumes, their adjacency and names, and evaluation/projection through the
// CadQuery interface. OpenCASCADE stays behind the pimpl; nothing here names an OCCT type.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mesher/core/cad_query.h"
#include "mesher/core/status.h"

namespace geode {

enum class SurfaceType { kPlane, kCylinder, kCone, kSphere, kTorus, kBSpline, kBezier,
                         kRevolution, kExtrusion, kOffset, kOther };
enum class CurveType { kLine, kCircle, kEllipse, kHyperbola, kParabola, kBSpline, kBezier,
                       kOffset, kOther };
const char* to_string(SurfaceType t);
const char* to_string(CurveType t);

struct BoundingBox {
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  double diagonal() const { return (hi - lo).norm(); }
};

struct CadVertex {
  Vec3 point;
  double tolerance = 0.0;
};

struct CadCurve {
  CurveType type = CurveType::kOther;
  std::array<Index, 2> vertices{kNone, kNone};  // start and end vertex ids
  std::vector<Index> faces;   // faces bounded by this curve, ascending ids
  double length = 0.0;
  bool closed = false;
  bool degenerate = false;    // zero-length edge (cone apex, sphere pole)
};

struct CadFace {
  SurfaceType type = SurfaceType::kOther;
  std::vector<Index> curves;   // boundary curves, ascending ids (seams appear once)
  std::vector<Index> volumes;  // one or two (two = shared after imprint and merge); the face's
                               // normal (eval_face) is outward of volumes[0], its lowest id
  double area = 0.0;
  bool periodic_u = false, periodic_v = false;
};

struct CadVolume {
  std::string name;            // STEP product name where present, else "volume<id>"
  std::vector<Index> faces;    // ascending ids
  double volume = 0.0;         // CAD mass property (BRepGProp)
  BoundingBox bbox;
};

// Overlapping volumes found by imprint and merge: the pair and the volume they share.
struct Overlap {
  Index a = kNone, b = kNone;
  std::string name_a, name_b;
  double common_volume = 0.0;
};

enum class OverlapPolicy { kError, kSubtract, kKeep };

struct LoadOptions {
  // Sewing tolerance (model units) for files without solids (IGES free faces); 0 = 1e-6 of the
  // bbox diagonal. If shells stay open it retries once at 1e-4 of the diagonal.
  double sew_tolerance = 0.0;
  bool heal = true;            // ShapeFix on import
};

struct ImprintOptions {
  OverlapPolicy overlap = OverlapPolicy::kError;
  double overlap_tolerance = 1e-6;  // common volume, relative to the smaller solid, that counts
  double fuzzy = 0.0;      // general-fuse fuzzy value (model units); 0 = OCCT's exact mode
  bool parallel = true;    // OCCT's parallel mode for the fuse (the result does not depend on it)
};

struct ImprintReport {
  std::size_t volumes_before = 0;
  std::size_t shared_faces = 0;     // faces bounding two volumes after merge
  std::vector<Overlap> overlaps;
};

class CadModel final : public CadQuery {
 public:
  CadModel();
  ~CadModel() override;
  CadModel(CadModel&&) noexcept;
  CadModel& operator=(CadModel&&) noexcept;

  // Reads STEP (.step/.stp), IGES (.iges/.igs) or BREP (.brep/.brp) by extension. Bad or
  // unsupported input gives kBadInput with one line naming the file and what is wrong.
  static Status load(const std::string& path, CadModel& out, const LoadOptions& opt = {});

  // General-fuse imprint and merge so that touching solids share faces; finds overlaps. With
  // kError and overlaps present the model is left merged as under kKeep and kBadInput names the
  // pairs; kSubtract removes each common part from the later volume (higher id) and fuses again;
  // kKeep keeps the fragments: each common part becomes a volume of its own, named "a&b".
  // Overlap ids (a, b) are volume ids before the merge; volume ids after it follow input order.
  // A failing fuse gives kFailed and leaves the model as it was.
  Status imprint_merge(const ImprintOptions& opt, ImprintReport& report);

  const std::string& path() const;
  const std::vector<CadVertex>& vertices() const;
  const std::vector<CadCurve>& curves() const;
  const std::vector<CadFace>& faces() const;
  const std::vector<CadVolume>& volumes() const;
  BoundingBox bbox() const;

  // CadQuery. Curve parameters are the edge's own (t from vertices[0] to vertices[1]); face
  // parameters are the surface's, and face_range marks u or v periodic only when the face closes
  // around the period (a full cylinder). Projections warm-start from the hint with Newton and keep
  // the result only if it is a converged minimum, inside the trim, no farther than the hint's
  // point and within a quarter of the entity's size from it; otherwise a global search runs.
  Index num_vertices() const override;
  Index num_curves() const override;
  Index num_faces() const override;
  Index num_volumes() const override;
  Vec3 vertex_point(Index vertex) const override;
  ParamRange curve_range(Index curve) const override;
  CurveEval eval_curve(Index curve, double t) const override;
  Projection project_to_curve(Index curve, const Vec3& p,
                              std::optional<double> t_hint = std::nullopt) const override;
  Projection project_to_curve_local(Index curve, const Vec3& p, double t) const override;
  Projection project_to_face_local(Index face, const Vec3& p,
                                   const std::array<double, 2>& uv) const override;
  std::array<ParamRange, 2> face_range(Index face) const override;
  FaceEval eval_face(Index face, double u, double v) const override;
  Projection project_to_face(Index face, const Vec3& p,
                             std::optional<std::array<double, 2>> uv_hint = std::nullopt) const override;
  std::array<double, 2> face_curvatures(Index face, double u, double v) const override;
  // How many project_to_curve / project_to_face calls so far ran the global search (the warm
  // start was absent or not kept; a face's global search counts its boundary curves' projections
  // too): a diagnosis of the warm starts, safe from any thread.
  std::uint64_t global_projections() const;
  std::vector<Index> curves_of_face(Index face) const override;
  std::vector<Index> faces_of_volume(Index volume) const override;
  std::vector<Index> faces_of_curve(Index curve) const override;
  std::array<Index, 2> vertices_of_curve(Index curve) const override;
  // geometry/face_loops.cpp: the face's wires (outer first) walked with the face on the left
  // about its outward normal, seams twice (seam_side 0 = FORWARD use, 1 = REVERSED use); (u, v)
  // from the edge's pcurve on the face; vertex parameters and incident curves from the B-rep.
  std::vector<FaceLoop> face_loops(Index face) const override;
  std::array<double, 2> curve_uv_on_face(Index curve, double t, Index face,
                                         int seam_side = 0) const override;
  double vertex_parameter_on_curve(Index vertex, Index curve) const override;
  std::vector<Index> curves_of_vertex(Index vertex) const override;

  // geometry/tessellate.cpp: a triangulation of the boundary of `volume` (BRepMesh, linear
  // deflection in model units, angular 0.35 rad), triangles counter-clockwise about the volume's
  // outward normal, `face` the CAD face of each triangle. Nodes are per face (not merged). The
  // display tessellation: for inside tests and nearest-face lookups, not for meshing.
  Status tessellate_volume(Index volume, double deflection, std::vector<Vec3>& points,
                           std::vector<std::array<Index, 3>>& triangles,
                           std::vector<Index>& face) const;

  struct Impl;  // OCCT side, defined in geometry/*.cpp only

 private:
  // The warm-start halves of project_to_curve / project_to_face (geometry/project.cpp).
  Projection warm_curve(Index curve, const Vec3& p, double t, bool& accepted) const;
  Projection warm_face(Index face, const Vec3& p, const std::array<double, 2>& uv,
                       bool& accepted) const;
  std::unique_ptr<Impl> impl_;
};

}  // namespace geode
