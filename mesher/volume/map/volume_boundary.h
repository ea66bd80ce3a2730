// The boundary of one CAD volume as a quad surface oriented outward of that volume, taken from the
// model's surface mesh (mesh_surfaces.h), where a face's quads run counter-clockwise about the face
// normal, which is outward of the face's first volume only. Shared by map (map_volume.h) and sweep
// (sweep_volume.h); the orientation is recovered from the mesh itself (neighbouring quads of a
// closed oriented surface run through their shared edge in opposite directions, and the enclosed
// signed volume is positive), so only CadQuery::faces_of_volume() is needed.
#pragma once
#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "mesher/core/cad_query.h"
#include "mesher/core/mesh.h"
#include "mesher/core/status.h"

namespace geode::volume {

struct VolumeBoundary {
  std::vector<Quad> quads;      // #quads, counter-clockwise about the normal outward of the volume
  std::vector<Index> face;      // CAD face per quad
  std::vector<Index> source;    // the quad's index in the surface mesh
  double signed_volume = 0.0;   // enclosed volume (model units^3), > 0 after orientation
  bool closed = true;           // false: open_face had no quads (orientation sign undecided)
};

// Collects the quads of the faces of `volume` and flips whole faces so that the surface is
// consistently oriented and encloses a positive volume. kFailed when a face of the volume has no
// quads, or the quads do not form a closed 2-manifold (an open or non-manifold edge is named).
// With open_face set (a sweep target whose face meshing failed), that face may have no quads and
// open edges are allowed; the orientation is then consistent but its sign is not decided
// (signed_volume of an open surface means nothing), and `closed` says so.
Status volume_boundary(const CadQuery& cad, Index volume, const Mesh& surface, VolumeBoundary& out,
                       Index open_face = kNone);

// Undirected edge key (lower node id in the high half).
inline std::uint64_t edge_key(Index a, Index b) {
  const std::uint64_t lo = static_cast<std::uint32_t>(a < b ? a : b);
  const std::uint64_t hi = static_cast<std::uint32_t>(a < b ? b : a);
  return (lo << 32) | hi;
}

// Edge -> the (at most two) quads using it, and the position e of the edge in each quad (the
// edge from corner e to corner (e+1)%4).
struct QuadEdgeMap {
  struct Uses { std::array<Index, 2> quad{{kNone, kNone}}; std::array<int, 2> pos{{0, 0}}; int n = 0; };
  std::unordered_map<std::uint64_t, Uses> map;
  // False when an edge gets a third quad.
  bool build(const std::vector<Quad>& quads);
  const Uses* find(Index a, Index b) const {
    auto it = map.find(edge_key(a, b));
    return it == map.end() ? nullptr : &it->second;
  }
  // The quad other than q across edge (a, b), or kNone.
  Index other(Index a, Index b, Index q) const;
};

}  // namespace geode::volume
