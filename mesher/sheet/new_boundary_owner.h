// The owner of a new node that lies on the mesh boundary (inside a boundary edge or quad of the
// mesh it is made in): the owner rule (owner_rule.h), except where that rule finds no curve or
// face common to all parents and gives the volume. That happens on meshes whose boundary quads
// straddle a CAD curve without a node on it (a grid mesh's skin quad across the seam between the
// two half-cylinders of a bolt hole, a subdivided tet mesh): the parents are on two faces and
// share none, so the node stayed at the bilinear point of the quad, off the surface by the quad's
// sagitta, and was left free for smoothing as a volume node although it is on the boundary
// (DESIGN.md: a boundary node lies on its CAD entity). There the node goes onto the nearest of the
// faces its parents lie on (a curve's faces, a vertex's curves' faces), with that face's (u, v).
#pragma once
#include <vector>

#include "mesher/core/cad_query.h"
#include "mesher/core/owner_rule.h"

namespace geode {

// `point`: the node's position before projection (the parents' weighted mean, or the
// interpolated point); `volume`: the volume id for a volume owner. Returns derive_owner's owner
// when it is a vertex, curve or face; the nearest parent face otherwise; the volume only when a
// parent is itself owned by the volume (or nobody), or no parent face can be projected onto.
// The caller snaps the node with project_new_node (owner_rule.h), warm-started from the (u, v).
Owner new_boundary_owner(const std::vector<OwnerParent>& parents, const Vec3& point,
                     const CadQuery& cad, Index volume = kNone);

}  // namespace geode
