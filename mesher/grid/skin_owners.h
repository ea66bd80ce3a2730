// Capturing the CAD on the skin of an overlay-grid mesh: the quads of the pillowed part boundaries
// (outer boundary and the interfaces between parts) are labelled with the CAD face nearest their
// centre (through the parts' triangulations), and each skin node takes its owner from the labels of
// its quads, as mesher/sheet/associate.h does for nodes already on the CAD: one face -> that face;
// two or more -> the sharp curve two of them share nearest the node (of the curves that bound a
// face of every part whose skin the node is on); three or more with a sharp
// vertex they share within a cell of the node -> the vertex (of several such nodes, the one where
// the vertex's curve chains meet). A CAD vertex no node captured then takes the nearest node
// owned by one of its curves. A curve node whose quad has two edges on the curve (the
// quad would be flat there) is moved onto the curve's other face and held. A curve node whose two
// curve neighbours are only diagonal to it gives the curve to the row of nodes beside it (a
// staircase corner; skin_owners.cpp chain_along_row), and so does a vertex node's curve that
// leaves it only across a quad's diagonal (chain_from_vertex); a quad bent over a curve along its
// diagonal keeps its face corners a quarter of its edge from the curve (widen_hinges). Sharp curves
// and corners are thereby held by nodes (every node on the chain between two labelled regions owns
// the curve), not rounded off.
#pragma once
#include <vector>

#include "mesher/core/cad_query.h"
#include "mesher/core/mesh.h"
#include "mesher/grid/grid_labels.h"

namespace geode {

struct SkinQuad {
  Quad q;              // outward of part `part`
  int part = -1;
  int other = -1;      // the part across an interface quad, -1 on the outer boundary
  Index face = kNone;  // the CAD face label
};

struct SkinOwnerReport {
  Index nodes = 0, on_face = 0, on_curve = 0, on_vertex = 0, unowned = 0;
  Index projection_failures = 0;
  Index demoted = 0;  // curve nodes moved onto a face: a quad had two edges on their curve
  std::vector<Index> held;  // those nodes, to be held where they are by the improvement
  // curve nodes moved onto a face where the curve was given to the row of nodes beside it (a
  // staircase corner: the curve ran along two quads' diagonals)
  Index rerouted = 0;
  // nodes round a CAD vertex's node moved onto a face (chain_from_vertex): (a) a curve node
  // diagonal to it whose curve went to the node between them; (b) nodes of the fan between two
  // curves moved onto the face these share, from a curve or from another of the vertex's faces
  Index rerouted_at_vertices = 0;
  // face nodes of quads bent over a curve along their diagonal moved away from it (widen_hinges)
  Index widened = 0;
  // The corners of the sharp curves of the labelled faces (CAD vertices, but not one where just
  // two sharp curves continue each other: own_skin_nodes), and those held by a node. The JSON
  // summary's keys keep the older names cad_vertices and vertices_captured.
  Index vertices = 0, vertices_captured = 0;
  Index curves = 0, curves_captured = 0;       // sharp CAD curves of the labelled faces, owned by a node
  Index smooth_curves = 0;                     // curves of the labelled faces left to the faces
};

// Labels every skin quad (its centre as the mesh nodes now are) with a CAD face: for an outer quad
// the face of the nearest triangle of its part's free surface (grid_labels.h free_faces; all its
// triangles when it has none), for an interface quad the nearest among the faces
// its two parts share (the part's nearest when they share none).
void label_skin_quads(const Mesh& mesh, const std::vector<TriangulatedPart>& parts,
                      const CadQuery& cad, const std::vector<Index>& part_volume,
                      std::vector<SkinQuad>& skin);

// Gives every node of the skin quads an owner by the rule above and moves it onto the owner
// (vertex point, curve or face projection from its current position). `h` is the cell size. Only
// sharp curves are captured: where the outward normals of a curve's two faces differ by more
// than sharp_angle_deg somewhere along it (a tangent edge, such as a fillet's, is left to the
// faces: a node there owns the nearer face), and the corners of sharp curves (not a vertex where
// exactly two sharp curves meet and continue each other within 5 degrees of straight).
// With `node_h` (#nodes, model units), the cell size at each node (a locally refined grid,
// grid_refine.h) stands for `h` wherever a node's neighbourhood is measured.
void own_skin_nodes(Mesh& mesh, const std::vector<SkinQuad>& skin, const CadQuery& cad, double h,
                    SkinOwnerReport& report, double sharp_angle_deg = 30.0,
                    const std::vector<double>* node_h = nullptr);

// Per CAD curve (#curves): 1 when it is sharp by the rule own_skin_nodes uses (only curves of
// `faces` can be).
std::vector<char> sharp_curves(const CadQuery& cad, const std::vector<Index>& faces, double sharp_angle_deg);

// The repair own_skin_nodes makes at each CAD vertex node of the skin, on nodes already owned and
// placed (skin_owners.cpp chain_from_vertex): where a sharp curve of the vertex leaves its node
// only across a quad's diagonal and doubles back, the curve is given to the node between; round
// the vertex node each curve keeps one place, and the quads between two curves go onto the face
// these share. Moved nodes are appended to `held`. Returns the nodes moved off a curve or face.
Index reroute_at_vertices(Mesh& mesh, const std::vector<SkinQuad>& skin, const CadQuery& cad,
                          double sharp_angle_deg, std::vector<Index>& held);

// The last step of own_skin_nodes (skin_owners.cpp widen_hinges): a face node of a skin quad bent
// over a sharp curve along its diagonal, nearer the curve than a quarter of the quad's mean edge,
// is moved on its face away from the curve to that distance. Returns the nodes moved.
Index widen_hinge_quads(Mesh& mesh, const std::vector<SkinQuad>& skin, const CadQuery& cad,
                        double sharp_angle_deg);

// A repair of skin nodes already owned and placed (overlay_grid.cpp runs it after an improvement
// that left hexes invalid, which can slide a face node up to a curve chain): a skin quad whose corner at
// a curve or vertex node b is over 170 degrees, with a neighbour of b on a face G and the opposite
// corner on another face F of b's entity, is flat at b whatever G's node does; that neighbour goes
// onto F, a tenth of its quad edges towards the opposite corner, and is appended to `held`.
// Returns the nodes moved.
Index demote_flat_corners(Mesh& mesh, const std::vector<SkinQuad>& skin, const CadQuery& cad,
                          std::vector<Index>& held);

// The curves of `faces` and the vertices of those curves, each sorted and without repeats.
void curves_and_vertices(const CadQuery& cad, const std::vector<Index>& faces,
                         std::vector<Index>& curves, std::vector<Index>& vertices);

}  // namespace geode
