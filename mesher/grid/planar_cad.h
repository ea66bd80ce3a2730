// A CadQuery made of unbounded planes, lines and points on top of an optional base CadQuery (whose
// ids come first): the cutting plane of cut_mesh / refine --around, and the flat boundary faces of
// a mesh read without its CAD, so improve_hex_mesh can slide boundary nodes on them (a node on one
// flat face slides in its plane, on two along their line; a corner stays).
#pragma once
#include <memory>
#include <vector>

#include "mesher/core/cad_query.h"
#include "mesher/core/mesh.h"

namespace geode {

class PlanarCad : public CadQuery {
 public:
  explicit PlanarCad(const CadQuery* base = nullptr);
  Index add_plane(const Vec3& point, const Vec3& normal);             // face id
  Index add_line(const Vec3& point, const Vec3& direction, Index f0, Index f1);  // curve id
  Index base_faces() const { return bf_; }
  Index base_curves() const { return bc_; }

  Index num_vertices() const override;
  Index num_curves() const override;
  Index num_faces() const override;
  Index num_volumes() const override;
  Vec3 vertex_point(Index v) const override;
  ParamRange curve_range(Index c) const override;
  CurveEval eval_curve(Index c, double t) const override;
  Projection project_to_curve(Index c, const Vec3& p, std::optional<double> t) const override;
  std::array<ParamRange, 2> face_range(Index f) const override;
  FaceEval eval_face(Index f, double u, double v) const override;
  Projection project_to_face(Index f, const Vec3& p,
                             std::optional<std::array<double, 2>> hint) const override;
  std::array<double, 2> face_curvatures(Index f, double u, double v) const override;
  std::vector<Index> curves_of_face(Index f) const override;
  std::vector<Index> faces_of_volume(Index v) const override;
  std::vector<Index> faces_of_curve(Index c) const override;
  std::array<Index, 2> vertices_of_curve(Index c) const override;
  std::vector<FaceLoop> face_loops(Index f) const override;
  std::vector<Index> curves_of_vertex(Index v) const override;

 private:
  struct Plane { Vec3 o, n, ex, ey; };
  struct Line { Vec3 o, d; Index f0, f1; };
  const CadQuery* base_;
  Index bv_ = 0, bc_ = 0, bf_ = 0;
  std::vector<Plane> planes_;
  std::vector<Line> lines_;
};

// A PlanarCad of `base` plus the plane through `point` with normal `normal`, its face id
// base->num_faces() (0 without a base).
std::unique_ptr<CadQuery> plane_cad_query(const CadQuery* base, const Vec3& point, const Vec3& normal);

// Gives the boundary nodes of `mesh` without a CAD owner (kNone or volume) a face or curve owner in
// `cad`: the boundary quads at the node are grouped by normal (within angle_deg); a group whose
// quads are coplanar (within 1e-9 of the mesh diagonal) is a plane of `cad` (added once); a node
// on one plane owns it, on two their line; others keep their owner. Returns the nodes given one.
Index own_flat_boundary(Mesh& mesh, PlanarCad& cad, double angle_deg = 20.0);

// Resets to kNone the owners that refer to entities `cad` added (ids past its base's).
void drop_planar_owners(Mesh& mesh, const PlanarCad& cad, Index keep_faces);

}  // namespace geode
