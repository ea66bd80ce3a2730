// Integer (i, j, k) coordinates for the nodes of a volume's boundary quad mesh, so that the
// boundary becomes the surface of a union of unit cubes: the index space of mapping (a box) and
// submapping (a union of boxes; White, "Automatic, quadrilateral and hexahedral meshing of
// pseudo-cartesian geometries using virtual subdivision", MSc thesis, BYU 1996). The lattice is
// grown quad by quad across edges: between nearly coplanar quads the lattice direction carries
// on, at a convex edge it turns down into the volume, at a reflex edge it turns up, by the quads'
// dihedral angle. The mapping then fills the lattice cells inside the surface.
#pragma once
#include <array>
#include <vector>

#include "mesher/core/mesh.h"
#include "mesher/core/status.h"

namespace geode::volume {

struct LatticeOptions {
  // Degrees: quads whose normals differ by less than this continue the lattice plane; by more
  // than 180 - this they are a fold (failure); in between the edge is a lattice edge (a turn).
  double flat_angle_deg = 40.0;
};

using LatticePoint = std::array<int, 3>;

struct Lattice {
  std::array<int, 3> dims{{0, 0, 0}};  // I, J, K: lattice points 0..I, 0..J, 0..K
  std::vector<LatticePoint> point;     // per node of the boundary (#nodes of the surface mesh;
                                       // {-1,-1,-1} for nodes not on the boundary)
  std::vector<char> inside;            // I*J*K cells, index i + I (j + J k): 1 inside the surface
  Index num_inside = 0;
  bool full_box() const { return num_inside == dims[0] * dims[1] * dims[2]; }
  Index cell(int i, int j, int k) const { return i + dims[0] * (j + dims[1] * k); }
};

// `quads` (oriented outward, over nodes of `nodes`) is a closed surface. Fails, naming the node or
// quad, when the quads do not fit a lattice: a node reached at two lattice points, two nodes at
// one point, a dihedral angle that is neither flat nor a turn, or the inside cells' boundary not
// being exactly the quads.
Status build_lattice(const Nodes& nodes, const std::vector<Quad>& quads, const LatticeOptions& opt,
                     Lattice& out);

}  // namespace geode::volume
