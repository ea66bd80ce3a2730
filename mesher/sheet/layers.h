// Boundary layers by sheet insertion (seed sheet-insertion.txt, "Boundary Layers" and the hand
// model of "Mesh Generation": a sheet pillowed at the surface, then diced into the layers).
//
// The whole mesh is the shrink set and the chosen boundary quads are the pillow surface (Mitchell
// and Tautges 1995, with the sheet ending on the mesh boundary where the chosen region ends):
//  1. one pillow sheet as thick as the N layers, d_N = H (r^N - 1) / (r - 1) (H the first height,
//     r the ratio; N H when r = 1): the nodes of the chosen quads get one copy each, at depth d_N
//     along the inward offset direction, every hex of the mesh takes the copies, and each chosen
//     quad gets one hex from its copy up to the original quad;
//  2. room behind the sheet (make_room.h): the old mesh within reach is compressed towards its
//     interior so that it takes the sheet's thickness gradually, then improve_hex_mesh
//     (volume/improve.h) untangles what is still invalid, with every node of the sheet held and
//     the boundary nodes sliding on their CAD owners;
//  3. the pillow sheet diced into the N graded layers (dice.h with cuts at d_k / d_N from the
//     surface), so layer k lies at depth d_k exactly.
// The original boundary nodes and their owners are never moved, and the sub-hexes of a valid
// pillow hex cut along its straight edges are valid (they are pieces of the same trilinear map).
//
// Offset direction at a node: the vector o with n_i . o = 1 for the unit inward normal n_i of
// each distinct face (CAD face, or normal cluster without a CAD) of its chosen quads (minimum-norm
// solution), so every copy lies at distance d_k from each of those faces (the offset-surface
// corner rule). CAD normals are used where the quad's CAD face is known and a CadQuery is given.
// Where the chosen region ends (a node also on unchosen boundary quads) the copies stay on the
// mesh boundary: projected onto the unchosen CAD face, or the curve shared by several, or without
// a CAD onto the plane (or line) of the unchosen quads; the boundary nodes and their owners are
// never moved.
#pragma once
#include <utility>
#include <vector>

#include "mesher/core/cad_query.h"
#include "mesher/core/context.h"
#include "mesher/core/mesh.h"
#include "mesher/core/status.h"
#include "mesher/sheet/make_room.h"

namespace geode {

struct LayerOptions {
  int count = 1;               // N >= 1 layers
  double first_height = 0.0;   // H, model units; 0: relative_height times the local edge length
  double ratio = 1.0;          // r > 0: layer k+1 is r times as thick as layer k
  // With first_height == 0: H at a node is this fraction of the shortest hex edge at the node
  // that leaves the pillow surface (dimensionless).
  double relative_height = 0.3;
  // Cap of |o| (the corner rule blows up where the normals nearly cancel), in units of H.
  double max_offset_factor = 3.0;
  bool make_room = true;       // step 2: compress the old mesh behind the sheet (make_room.h)
  MakeRoomOptions room;
  bool improve = true;         // step 2: improve_hex_mesh with the sheet held, when a hex is
                               // invalid or below improve_min_sj
  double improve_min_sj = 0.0; // its target (scaled Jacobian); 0: untangle only
};

struct LayerReport {
  Index pillow_quads = 0;      // chosen boundary quads
  Index new_hexes = 0;         // count * pillow_quads
  Index new_nodes = 0;         // count * copied nodes
  Index interface_quads = 0;   // block-interface faces pillowed too (layers.cpp pillow_interfaces)
  Index border_nodes = 0;      // copied nodes where the chosen region ends (copies kept on the boundary)
  Index projection_failures = 0;
  // First-layer thickness: distance of each first copy to the pillowed faces (CAD projection, or
  // the planes of its chosen quads), over the copied nodes.
  double first_min = 0, first_max = 0, first_mean = 0;
  double requested_first = 0;  // H (the mean of H over the nodes in relative mode)
  double total_max = 0;        // largest d_N * |o| (how deep the layers reach)
  MakeRoomReport room;         // step 2
  bool improved = false;       // improve_hex_mesh ran
  Index invalid_before_improve = 0, invalid_after_improve = 0;  // hexes, exact test
};

// A boundary side of a hex: (hex, side 0..5 of hex_table.h).
using HexSide = std::pair<Index, int>;

// Inserts the layers at `sides` (boundary sides of `mesh`, any order) into `out` (overwritten).
// New nodes follow the old ones (the deepest copies in node order, then the dice nodes inside the
// sheet's edges, dice.h order); new hexes follow the old ones (per chosen quad in boundary-face
// order, deepest first), in the block of the hex they touch. Old nodes behind the sheet may move
// (step 2). Side sets on chosen sides move to side 5 of the outermost new hex; out.quads are the
// boundary faces of the result with their CAD faces. kBadInput when a side is not on the boundary,
// no side is given, count < 1 or ratio <= 0.
Status insert_layers(const Mesh& mesh, const std::vector<HexSide>& sides, const LayerOptions& options,
                     const CadQuery* cad, Mesh& out, LayerReport* report = nullptr,
                     const Context& ctx = {});

// The boundary sides of `mesh` whose CAD face (associate.h boundary_cad_faces) is in `faces`;
// all boundary sides when `faces` is empty.
std::vector<HexSide> boundary_sides_on_faces(const Mesh& mesh, const std::vector<Index>& faces);

}  // namespace geode
