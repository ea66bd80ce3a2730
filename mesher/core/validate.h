// Validation of a hex mesh: conformity, watertightness of its boundary, and the CAD owner
// invariant (DESIGN.md). The counts follow /work/shared/tools/hexq.py's definitions so the two can
// be compared; each report also names the first offending element or node for messages.
#pragma once
#include <cstddef>
#include <vector>

#include "mesher/core/cad_query.h"
#include "mesher/core/context.h"
#include "mesher/core/mesh.h"

namespace geode {

struct ConformityOptions {
  // Nodes closer than duplicate_tol * (bounding-box diagonal of the nodes used by hexes) in every
  // coordinate (L-infinity) are duplicates (hexq.py --dup-tol, default 1e-12).
  double duplicate_tol = 1e-12;
};

struct ConformityReport {
  std::size_t faces = 0, interior_faces = 0, boundary_faces = 0;
  std::size_t nonmanifold_faces = 0;      // faces shared by more than two hexes
  Index first_nonmanifold_hex = kNone;
  std::size_t orientation_mismatch = 0;   // interior faces seen in the same direction by both hexes
  Index first_orientation_hex = kNone;
  std::size_t face_topology_mismatch = 0; // same 4 nodes, different cycle (a twisted face)
  Index first_topology_hex = kNone;
  std::size_t duplicate_hexes = 0;        // hexes with the node set of an earlier hex
  Index first_duplicate_hex = kNone;
  std::size_t hexes_with_repeated_nodes = 0;
  Index first_repeated_hex = kNone;
  std::size_t duplicate_nodes = 0;        // hex nodes coincident with another, lower-index one
  Index first_duplicate_node = kNone;     // (with hexq.py's count: nodes minus clusters)
  std::size_t unused_nodes = 0;           // nodes used by no hex
  Index first_unused_node = kNone;
  std::size_t bad_node_index = 0;         // hex corners outside [0, #nodes): nothing else is checked
  Index first_bad_index_hex = kNone;

  // Every interior face shared by exactly two hexes with opposite orientation, no duplicate hexes
  // or nodes, no degenerate hexes and no unused nodes.
  bool ok() const {
    return nonmanifold_faces == 0 && orientation_mismatch == 0 && face_topology_mismatch == 0 &&
           duplicate_hexes == 0 && hexes_with_repeated_nodes == 0 && duplicate_nodes == 0 &&
           unused_nodes == 0 && bad_node_index == 0;
  }
};
ConformityReport check_conformity(const Mesh& mesh, const ConformityOptions& options = {},
                                  const Context& ctx = {});

// Number of nodes (among `nodes`) having an L-infinity-coincident node within tol (absolute) of a
// lower index, counted as hexq.py does (cluster size - 1 per cluster); first is the lowest
// non-first member. A grid of cells of size tol, sorted; O(n log n).
std::size_t count_duplicate_nodes(const Nodes& nodes, const std::vector<Index>& which, double tol,
                                  Index* first = nullptr);

struct WatertightReport {
  std::size_t faces = 0, edges = 0, nodes = 0;
  std::size_t open_edges = 0;          // in one quad only
  std::size_t nonmanifold_edges = 0;   // in more than two quads
  std::size_t same_direction_edges = 0;  // two quads run through it in the same direction
  std::array<Index, 2> first_bad_edge{{kNone, kNone}};
  long euler_characteristic = 0;       // V - E + F (2 per sphere-like component)
  bool closed() const { return open_edges == 0 && nonmanifold_edges == 0; }
  bool oriented() const { return same_direction_edges == 0; }
  bool ok() const { return faces > 0 && closed() && oriented(); }
};
// The quads form a closed, consistently oriented 2-manifold: every edge in exactly two quads, in
// opposite directions.
WatertightReport check_watertight(const std::vector<Quad>& quads);
// The same for the boundary of the hexes (boundary faces oriented outward, topology.h).
WatertightReport check_watertight(const Mesh& mesh, const Context& ctx = {});

struct CadCheckOptions {
  double tol = 1e-6;            // owner invariant tolerance, relative to bbox_diagonal
  double bbox_diagonal = 0.0;   // reference length; 0: the bounding-box diagonal of the mesh nodes
  // Faces to project boundary nodes with no curve/face/vertex owner onto (empty: all faces).
  std::vector<Index> faces;
};

struct CadCheckReport {
  double bbox_diagonal = 0.0;
  std::size_t owned_nodes = 0;       // nodes owned by a vertex, curve or face
  std::size_t off_owner = 0;         // of those, |eval(owner params) - node| > tol * diagonal
  Index first_off_owner = kNone;
  double max_owner_error = 0.0;      // max |eval(params) - node| / diagonal
  std::size_t boundary_nodes = 0;    // nodes measured against the CAD
  std::size_t projection_failures = 0;
  double max_distance = 0.0;         // max and mean distance to the CAD / diagonal
  double mean_distance = 0.0;
  Index worst_node = kNone;
  bool ok() const { return off_owner == 0 && projection_failures == 0; }
};
// The owner invariant for every owned node, and the distance to the CAD of the boundary nodes
// (the nodes of the hexes' boundary faces, or of mesh.quads when there are no hexes) by projection
// onto their owner entity, or onto the nearest of options.faces when the owner is a volume or
// unknown. Threaded over nodes; the result does not depend on ctx.threads.
CadCheckReport check_cad(const Mesh& mesh, const CadQuery& cad, const CadCheckOptions& options = {},
                         const Context& ctx = {});

// check_conformity, check_watertight and check_cad of a hex mesh with one face topology, built
// once and freed before the CAD check (each of the three built its own: at 913,752 hexes a build
// took ~1.5 s and ~270 MB, and the third one set the peak memory of `geode mesh`).
struct MeshChecks {
  ConformityReport conformity;
  WatertightReport watertight;  // of the hexes' boundary; empty when a hex has a bad node index
  CadCheckReport cad;
};
MeshChecks check_mesh(const Mesh& mesh, const CadQuery& cad, const CadCheckOptions& cad_options,
                      const ConformityOptions& options = {}, const Context& ctx = {});

}  // namespace geode
