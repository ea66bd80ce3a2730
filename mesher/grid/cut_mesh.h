// Mesh cutting (Borden, Shepherd and Benzley, "Mesh cutting: fitting simple all-hexahedral meshes
// to complex geometries", 8th ISGG 2002; seed sheet-insertion.txt, "Mesh cutting"): a surface is
// captured inside an existing hex mesh by two new sheets.
//  1. the shrink set: the hexes whose centroid lies on the negative side of the surface;
//  2. its boundary inside the mesh is pillowed (mesher/sheet/pillow.h, the sheet ends on the mesh
//     boundary) and the pillow sheet diced in two (mesher/sheet/dice.h): the quads between the two
//     sheets are the cut layer;
//  3. each node of the cut layer moves to the nearest point of the surface (on the mesh boundary:
//     of the surface and the boundary together, by Newton steps on their linearizations); the
//     copy on the negative side goes to depth `offset` below it along the surface normal, the
//     original node on the positive side to the same height above it unless it is already farther;
//  4. improve_hex_mesh (mesher/volume/improve.h) untangles and smooths around the bad hexes, with
//     the cut-layer nodes sliding on their CAD face (or held where the surface has no CAD owner)
//     and boundary nodes kept on their entities; boundary nodes without a CAD owner slide on the
//     flat faces of the mesh boundary (planar_cad.h own_flat_boundary), their owners dropped after.
// The cut layer is returned as the side set "cut" (faces of the negative-side hexes) and the node
// set "cut".
#pragma once
#include <vector>

#include "mesher/core/cad_query.h"
#include "mesher/core/context.h"
#include "mesher/core/mesh.h"
#include "mesher/core/status.h"
#include "mesher/grid/cut_surface.h"
#include "mesher/grid/planar_cad.h"
#include "mesher/volume/improve.h"

namespace geode {

struct CutOptions {
  // Height of the two new sheets at a node, as a fraction of the mean length of the input edges at
  // the node (dimensionless).
  double offset = 0.3;
  // Newton steps for a point on the surface and the mesh boundary; stops earlier when a step is
  // below 1e-15 of the mesh's bounding-box diagonal.
  int projection_steps = 30;
  // Boundary quads at a node whose normals differ by less than this angle (degrees) lie on one
  // flat boundary face (used where the node has no CAD owner).
  double flat_angle_deg = 20.0;
  bool improve = true;          // run improve_hex_mesh after placing the nodes
  ImproveOptions improve_options;
};

struct CutReport {
  Index shrink_hexes = 0;       // hexes on the negative side
  Index cut_quads = 0;          // quads of the cut layer (= pillow quads)
  Index cut_nodes = 0;          // nodes on the surface
  Index boundary_cut_nodes = 0; // of which on the mesh boundary
  Index raised_nodes = 0;       // positive-side nodes moved up to the offset height
  Index projection_failures = 0;  // nodes left where they were (no surface point, or singular)
  double max_surface_distance = 0.0;  // of the cut nodes after improvement (model units)
  ImproveReport improve;
  Index invalid = 0;            // hexes not valid by the exact test at the end
};

// The hexes of `mesh` whose centroid is on the negative side of `surface`, ascending; a hex with a
// boundary face wholly on the other side of the surface (the surface passes close to a mesh corner
// or edge) is counted on that face's side instead.
std::vector<Index> negative_side_hexes(const Mesh& mesh, const CutSurface& surface,
                                       const Context& ctx = {});

// Cuts `mesh` by `surface` into `out` (steps 1-4). `cad` (may be null) is what the owners of the
// mesh's nodes and the surface's owners refer to (for a plane: plane_cad_query()). kBadInput when
// the shrink set is empty or the whole mesh; kFailed when a hex is invalid at the end (out is then
// still written, for inspection); kWarning when valid but below the improvement target.
Status cut_mesh(const Mesh& mesh, const CutSurface& surface, const CadQuery* cad,
                const CutOptions& options, Mesh& out, CutReport* report = nullptr,
                const Context& ctx = {});
// The same with a given shrink set (hex ids of `mesh`).
Status cut_mesh(const Mesh& mesh, const std::vector<Index>& shrink_set, const CutSurface& surface,
                const CadQuery* cad, const CutOptions& options, Mesh& out,
                CutReport* report = nullptr, const Context& ctx = {});

}  // namespace geode
