// Boundary clean-up by pillowing (Mitchell and Tautges, "Pillowing doublets", 4th IMR 1995; seed
// sheet-insertion.txt, "Pillowing"): Geode and sweeping leave hexes with two or more faces on one
// CAD face (a doublet-like fold of the boundary) and hexes whose two boundary faces meet at a
// bad dihedral angle. A sheet pillowed under the boundary (insert_layers with one layer) gives each
// boundary quad a hex of its own, so afterwards every boundary hex has exactly one boundary face.
#pragma once
#include <vector>

#include "mesher/core/cad_query.h"
#include "mesher/core/context.h"
#include "mesher/core/mesh.h"
#include "mesher/core/status.h"
#include "mesher/sheet/layers.h"

namespace geode {

struct BoundaryDefectOptions {
  // Two boundary faces of one hex sharing an edge make a bad dihedral angle when the hex's
  // interior angle between them (180 degrees minus the angle of their outward normals) is below
  // min_dihedral or above max_dihedral (degrees).
  double min_dihedral = 30.0;
  double max_dihedral = 150.0;
};

struct BoundaryDefects {
  Index same_face_hexes = 0;     // hexes with two or more boundary faces on one CAD face
  Index bad_dihedral_hexes = 0;  // hexes with a bad dihedral angle between two boundary faces
  Index bad_dihedral_edges = 0;  // (hex, edge) pairs with that angle
  Index unknown_face_quads = 0;  // boundary quads with no CAD face (not judged by the first test)
  std::vector<Index> hexes;      // the hexes with either defect, ascending
  std::vector<Index> faces;      // the CAD faces of their boundary sides, ascending (kNone dropped)
};
// CAD faces of the boundary quads from mesh.quads / quad_face or node owners (associate.h).
BoundaryDefects find_boundary_defects(const Mesh& mesh, const BoundaryDefectOptions& options = {});

struct FixBoundaryOptions {
  BoundaryDefectOptions defects;
  LayerOptions layer;             // count 1 and the relative height by default
  bool only_defect_faces = false; // pillow only the CAD faces that carry a defect (else all)
};

struct FixBoundaryReport {
  BoundaryDefects before, after;
  LayerReport layers;
  bool changed = false;           // false: no defect, out is a copy of mesh
};

// Pillows the boundary of `mesh` into `out` when it has a defect (all of it, or the faces with a
// defect), and measures the defects before and after. Validity is the caller's check (quality.h).
Status fix_boundary(const Mesh& mesh, const CadQuery* cad, const FixBoundaryOptions& options,
                    Mesh& out, FixBoundaryReport* report = nullptr, const Context& ctx = {});

}  // namespace geode
