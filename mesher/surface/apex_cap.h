// A quad fan at a cone apex (a degenerate edge of a face, face_boundaries.h): four quads around
// the apex node, whose outer corners form a ring of eight nodes on the face; the rest of the face
// is meshed from a boundary in which the ring replaces the apex.
//
// Why: paving reaches the apex as a front node whose two front edges are the same seam edge, and
// closed it with two quads sharing both apex edges (cone.brep, cone_ideas.igs: a valence-2 apex
// whose two quads fold onto each other, so no hex offset direction exists there and Geode's
// necklace stays invalid). With k quads around an apex of semi-angle a, a hex corner whose two
// boundary edges run along generators and whose third edge runs along the axis has scaled
// Jacobian sin^2(a) sin(2 pi / k) at best (k = 4 is the largest), so the fan has 4 quads.
//
// The fan quads are kites (A, R0, R1, R2): A the apex, R0 and R2 on the ring at the distance rho
// of the seam's node next to the apex, R1 between them on the face's parameter line half-way, at
// the distance d that makes the kite's three outer angles equal (in the development of a cone of
// total angle T, each kite spans T / 4 at A: alpha = T / 8, beta = (pi - alpha) / 3,
// d = rho (cos alpha + sin alpha / tan beta)).
#pragma once
#include <vector>

#include "mesher/core/cad_query.h"
#include "mesher/core/mesh.h"
#include "mesher/surface/face_boundary.h"

namespace geode::surface {

struct ApexCapOptions {
  // Only a true apex gets a fan: the total angle around the vertex on the face (radians, the
  // development's angle; 2 pi on a smooth point) must be below this fraction of 2 pi.
  double max_total_angle_frac = 0.9;
  // Ring nodes must lie on the face within this distance (relative to rho) after evaluation.
  double on_face_rel = 1e-6;
};

struct ApexCap {
  FaceBoundary rest;          // the face's boundary with the ring in place of the apex
  std::vector<Quad> quads;    // the 4 fan quads (counter-clockwise about the outward normal)
  Index apex = kNone;         // the apex node (in the mesh given)
  double total_angle = 0.0;   // radians, around the apex on the face
};

// Finds, in the loops of `b`, an apex: the entries X, A, A, X (a seam node, the vertex-owned
// apex twice at both ends of the degenerate side, the seam node again on the other side). If
// there is one and the fan fits, appends the ring's 7 new nodes (owned by the face, with their
// (u, v)) to mesh.nodes, fills `out` and returns true; otherwise leaves everything untouched and
// returns false. One apex per face.
bool apex_cap(const CadQuery& cad, const FaceBoundary& b, Mesh& mesh, const ApexCapOptions& opt,
              ApexCap& out);

}  // namespace geode::surface
