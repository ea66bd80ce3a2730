// The surface a mesh is cut by (seed sheet-insertion.txt, "Mesh cutting"; Borden, Shepherd and
// Benzley, "Mesh cutting: fitting simple all-hexahedral meshes to complex geometries", 8th ISGG,
// 2002): what the cut needs of it is a signed distance (which side a point is on) and the nearest
// point with the unit normal there. Three kinds: a plane (point and normal), CAD faces reached
// through CadQuery, and a closed triangle surface.
#pragma once
#include <array>
#include <memory>
#include <vector>

#include "mesher/core/cad_query.h"
#include "mesher/core/mesh.h"

namespace geode {

struct SurfacePoint {
  bool ok = false;
  Vec3 p = Vec3::Zero();        // the nearest point of the surface
  Vec3 normal = Vec3::UnitZ();  // unit normal there, towards the positive side
  Owner owner;                  // what owns a node placed there (a CAD face, or kNone)
  Index triangle = kNone;       // TriangleSurface: the nearest triangle
};

class CutSurface {
 public:
  virtual ~CutSurface() = default;
  // > 0 on the positive side (kept outside the shrink set), < 0 on the negative side.
  virtual double signed_distance(const Vec3& p) const = 0;
  virtual SurfacePoint closest(const Vec3& p) const = 0;
};

// The plane through `point` with normal `normal` (any length > 0; the positive side is where it
// points). A node placed on it is owned by face `face_id` of a plane_cad_query() of the same plane.
class PlaneSurface : public CutSurface {
 public:
  PlaneSurface(const Vec3& point, const Vec3& normal, Index face_id = kNone);
  double signed_distance(const Vec3& p) const override;
  SurfacePoint closest(const Vec3& p) const override;
  const Vec3& point() const { return o_; }
  const Vec3& normal() const { return n_; }
  // An orthonormal frame (ex, ey, normal) of the plane; (u, v) of p are its ex, ey coordinates.
  std::array<Vec3, 2> frame() const { return {ex_, ey_}; }

 private:
  Vec3 o_, n_, ex_, ey_;
  Index face_ = kNone;
};

// The CAD faces `faces` of `cad`, the positive side being where their outward normals point (for
// the faces of a closed volume: outside it). Nodes placed on the faces are owned by them.
class CadFacesSurface : public CutSurface {
 public:
  CadFacesSurface(const CadQuery& cad, std::vector<Index> faces);
  double signed_distance(const Vec3& p) const override;
  SurfacePoint closest(const Vec3& p) const override;

 private:
  const CadQuery& cad_;
  std::vector<Index> faces_;
};

// Triangles bucketed on a uniform grid of `dims` cells of size `cell` from `lo`: CSR over the
// cells (cell i + dims[0] (j + dims[1] k)), each triangle in every cell its bounding box meets.
struct TriangleBuckets {
  std::vector<Index> offsets, tris;
};
TriangleBuckets bucket_triangles(const std::vector<Vec3>& points,
                                 const std::vector<std::array<Index, 3>>& triangles, const Vec3& lo,
                                 const Vec3& cell, const std::array<int, 3>& dims);

// A closed, consistently oriented triangle surface (outward normals). The sign is the generalized
// winding number (Jacobson, Kavan and Sorkine-Hornung, "Robust inside-outside segmentation using
// generalized winding numbers", SIGGRAPH 2013): inside where it is above 1/2. Queries scan a
// uniform bucket grid of the triangles. Nodes placed on it have no CAD owner.
class TriangleSurface : public CutSurface {
 public:
  TriangleSurface(std::vector<Vec3> points, std::vector<std::array<Index, 3>> triangles);
  double signed_distance(const Vec3& p) const override;
  SurfacePoint closest(const Vec3& p) const override;
  double winding_number(const Vec3& p) const;
  Index num_triangles() const { return static_cast<Index>(tris_.size()); }
  const std::vector<Vec3>& points() const { return pts_; }
  const std::vector<std::array<Index, 3>>& triangles() const { return tris_; }

 private:
  std::vector<Vec3> pts_;
  std::vector<std::array<Index, 3>> tris_;
  Vec3 lo_, cell_;
  std::array<int, 3> dims_{{1, 1, 1}};
  std::vector<Index> bucket_offsets_, bucket_tris_;  // CSR over grid cells
};

}  // namespace geode
