// Geometry of paving fronts on a surface (pave.h): interior angles in the tangent plane of a
// front node, and the checks that keep a new quad clear of every front.
#pragma once
#include <utility>
#include <vector>

#include "mesher/surface/front_index.h"
#include "mesher/surface/local_mesh.h"

namespace geode::surface {

// Interior angle (radians in [0, 2 pi]) at node b between its front neighbours a (previous) and
// c (next), measured about b's normal; 2 pi when a and c are one point (a slit's end).
double front_angle(const LocalMesh& lm, Index a, Index b, Index c);

// front_angle() remembered per middle node b, recomputed only when a, c, or the points of a, b, c
// or b's normal differ from the last call for b (nodes move and ids are reused while paving, so
// the key is the exact geometry). Paving asks for the angle of every front node at every step;
// the front changes near one node per step.
class FrontAngleMemo {
 public:
  double operator()(const LocalMesh& lm, Index a, Index b, Index c);

 private:
  struct Entry {
    Index a = kNone, c = kNone;
    Vec3 pa, pb, pc, nb;
    double angle = 0.0;
  };
  std::vector<Entry> memo_;
};

// True when the new edges (pairs of local ids) cross no front edge and no front node lies inside
// the quad q, all projected on the tangent plane at node `centre`. Only front items within
// `radius` of the centre, on the same side of the surface (normals less than ~80 degrees apart),
// are considered: nodes within the radius, and edges with an end within it or whose segment
// passes within it (a long edge with both ends far away); edges sharing an end with a new edge
// are skipped.
bool front_clear(const LocalMesh& lm, const std::vector<FrontLoop>& loops,
                 const std::vector<std::pair<Index, Index>>& new_edges, const LocalQuad& q,
                 Index centre, double radius);
// The same test with the front items near the centre taken from `index` (built on `loops`, whose
// nodes have not moved since), plus the items of `extra` (a loop not in the index; may be null).
// Gives the same answer as front_clear() over loops and extra.
bool front_clear(const LocalMesh& lm, const std::vector<FrontLoop>& loops, const FrontIndex& index,
                 const std::vector<std::pair<Index, Index>>& new_edges, const LocalQuad& q,
                 Index centre, double radius, const FrontLoop* extra = nullptr);

// True when, at each corner v of q that is a front node (an entry of `index`, built on `loops`),
// the quad's angle at v lies inside one of v's front wedges: the unpaved angle counter-clockwise
// (about v's normal) from v's next front neighbour to its previous one. front_clear() skips the
// front edges that share an end with a new edge, so a quad turning about a front node into the
// paved ground beyond its front edges passes it; this test catches that (pump_housing.stp face 23).
bool quad_in_wedges(const LocalMesh& lm, const std::vector<FrontLoop>& loops,
                    const FrontIndex& index, const LocalQuad& q);

// True when every quad of `quads` (each using node v) passes front_clear() over `loops` with its
// two edges at v as the new edges and v as the centre: after node v moved or took over another
// node's quads (a seam, pave.h), those edges are the ones that changed.
bool quads_clear_at(const LocalMesh& lm, const std::vector<FrontLoop>& loops,
                    const std::vector<LocalQuad>& quads, Index v);

// The front node nearest to point x (excluding nodes `same` as any of `skip`), its loop and
// position, within `radius`; loop = kNone if none.
struct FrontHit {
  Index loop = kNone, pos = kNone;
  double distance = 0.0;
};
FrontHit nearest_front_node(const LocalMesh& lm, const std::vector<FrontLoop>& loops, const Vec3& x,
                            const Vec3& normal, const std::vector<Index>& skip, double radius);
// The same with the candidates taken from `index` (built on the loops): the same hit, ties going
// to the first entry in (loop, position) order.
FrontHit nearest_front_node(const LocalMesh& lm, const FrontIndex& index, const Vec3& x,
                            const Vec3& normal, const std::vector<Index>& skip, double radius);

}  // namespace geode::surface
