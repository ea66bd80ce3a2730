// The layer structure of a many-to-many sweep ("multisweep", Blacker, "The Cooper tool", IMR 1996;
// Shepherd, Mitchell, Knupp and White, "Methods for multisweep automation", IMR 2000) read off the
// surface mesh: the volume has several caps (source and target faces) at different heights along
// the sweep, joined by side faces whose quads form columns. Starting from one cap taken as a source
// at level 0, every column of side quads that leaves a cap in the sweep direction is walked up to
// the cap where it ends; that cap's level is the start's plus the column's quads, and its kind
// comes from geometry: a cap whose outward normal points against the arriving column is a source
// (the section grows there, e.g. the underside of a collar), otherwise a target. Columns may pass
// several caps' levels (a bore along the whole length). Every side quad must lie in exactly one
// column and every cap get one level; the first cap (in the given order) from which that works is
// the start.
#pragma once
#include <unordered_map>
#include <vector>

#include "mesher/core/mesh.h"
#include "mesher/core/status.h"

namespace geode::volume {

struct SweepLevels {
  Index layers = 0;                      // N: the top level
  std::vector<Index> caps;               // the cap faces, as given
  std::vector<char> source;              // per cap: 1 source (the section grows), 0 target
  std::vector<Index> level;              // per cap: its layer, 0..N
  std::unordered_map<Index, Index> up;   // side-column node -> the node one layer up
  Index start = kNone;                   // the cap at level 0 the walk started from
};

// `quads`, `face`: the volume boundary oriented outward (volume_boundary.h); `caps`: the faces that
// are not sides. Caps that meet along an edge (no side quad between them) get the same level and
// kind: together they are one source or one target, e.g. a plate's top split by the footprints of
// the parts on it. `keep`: caps that must come out as sources (faces shared with another volume,
// whose quads a target's re-meshing would break). kFailed (with the reason) when no start gives a
// consistent structure.
Status sweep_levels(const std::vector<Quad>& quads, const std::vector<Index>& face,
                    const Nodes& nodes, const std::vector<Index>& caps, SweepLevels& out,
                    const std::vector<Index>& keep = {});

// The quads of `quads` whose `face` entry is f, in order.
std::vector<Quad> quads_of_face(const std::vector<Quad>& quads, const std::vector<Index>& face,
                                Index f);

// The boundary edges p->q of one face's quads, as the quads run through them (edges used once).
std::vector<std::array<Index, 2>> rim_edges(const std::vector<Quad>& quads);

// Outward unit normal of quad q (its diagonals' cross product).
Vec3 quad_normal(const Nodes& nodes, const Quad& q);

}  // namespace geode::volume
