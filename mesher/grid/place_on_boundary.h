// Where a node of a hex mesh may go when a sheet operation moves it: interior nodes anywhere,
// boundary nodes on their CAD entity (face, curve; vertex-owned nodes stay) or, without a CAD
// owner, on the flat boundary faces through them (clusters of boundary-quad normals); optionally
// on a cut surface as well (the intersection of the surface with the boundary). Found by Newton
// steps on the linearized constraints (each step is the least-norm move onto the tangent planes).
#pragma once
#include <optional>
#include <vector>

#include "mesher/core/cad_query.h"
#include "mesher/core/mesh.h"
#include "mesher/grid/cut_surface.h"

namespace geode {

class BoundaryPlacer {
 public:
  // `mesh` and `cad` (may be null) must outlive the placer; the boundary of `mesh` is read once.
  BoundaryPlacer(const Mesh& mesh, const CadQuery* cad, double flat_angle_deg = 20.0,
                 int max_steps = 30);
  bool on_boundary(Index v) const { return normal_offsets_[v + 1] > normal_offsets_[v]; }
  // A point near `target` that satisfies node v's constraints and, with `surface`, lies on it;
  // `at` gets the surface point there. nullopt when the constraints cannot be met (residual above
  // 1e-9 of the mesh diagonal).
  std::optional<Vec3> place(Index v, const Vec3& target, const CutSurface* surface,
                            SurfacePoint* at = nullptr) const;
  // The owner of node v re-parameterised at p (a CAD face or curve owner projected), else v's.
  Owner owner_at(Index v, const Vec3& p) const;
  double diagonal() const { return diagonal_; }

 private:
  struct Row { Vec3 n; double b; };
  void constraint_rows(Index v, const Vec3& x, std::vector<Row>& rows) const;

  const Mesh& mesh_;
  const CadQuery* cad_;
  int max_steps_;
  double diagonal_ = 1.0;
  std::vector<Index> normal_offsets_;  // CSR per node: distinct boundary normals
  std::vector<Vec3> normals_;
};

}  // namespace geode
