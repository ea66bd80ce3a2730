// The hexagon of two quads that share an edge, and its split into four quads on two new nodes:
// the local re-meshing shared by split_flat_boundary.h (a flat boundary corner given an interior
// edge) and untangle.h (one of its hexagon re-splits).
#pragma once
#include <array>

#include "mesher/surface/half_edges.h"
#include "mesher/surface/local_mesh.h"

namespace geode::surface {

// The hexagon of quad q1 = (a, b, c, d) (corners from ka: a = q1[ka]) and the quad q2 across its
// edge a-b, q2 = (b, a, f, g): hx = (a, f, g, b, c, d), counter-clockwise like the quads. False
// when a-b is a boundary edge or q2 is q1, or the hexagon repeats a mesh node (LocalMesh::same).
bool hexagon_across(const LocalMesh& lm, const HalfEdges& half, Index q1, int ka, Index& q2,
                    std::array<Index, 6>& hx);

// The hexagon h (counter-clockwise) split on new nodes p and q into four quads, each hexagon edge
// in its own quad: (h5, h0, p, h4), (h0, h1, q, p), (h1, h2, h3, q), (p, q, h3, h4). h0 gets two
// quads, p and q valence 3 (p next to h0 and h4, q next to h1 and h3). Node ids are copied as
// given, so callers may pass placeholders for p and q.
std::array<LocalQuad, 4> four_quad_split(const std::array<Index, 6>& h, Index p, Index q);

}  // namespace geode::surface
