// Meshing of one CAD face into quads from its boundary (face_boundary.h): mapping when the face
// has four logical sides with equal opposite interval counts (map.h), submapping when its outline
// is a balanced lattice polygon (map_lattice.h), else paving (pave.h); then
// topological cleanup (cleanup.h, paved faces only) and smoothing with untangling on the surface
// (smooth.h), and for a paved face left with a near-flat or inverted quad, untangle.h. New nodes are owned by the face with their (u,v); boundary nodes are not modified.
#pragma once
#include <array>
#include <optional>
#include <string>

#include "mesher/core/cad_query.h"
#include "mesher/core/context.h"
#include "mesher/core/status.h"
#include "mesher/surface/cleanup.h"
#include "mesher/surface/face_boundary.h"
#include "mesher/surface/map_lattice.h"
#include "mesher/surface/map_sides.h"
#include "mesher/surface/pave.h"
#include "mesher/surface/smooth.h"
#include "mesher/surface/untangle.h"

namespace geode {

enum class FaceScheme { kAuto, kMap, kPave };

struct FaceMeshOptions {
  FaceScheme scheme = FaceScheme::kAuto;  // kAuto: map when map_sides() finds 4 matching sides
  surface::MapSidesOptions sides;
  surface::PaveOptions pave;
  surface::CleanupOptions cleanup;
  surface::SmoothOptions smooth;
  bool smooth_mapped = true;  // smooth mapped faces too (moves are kept only where they help)
  double map_min_sj = 0.2;    // kAuto: a mapped face whose worst quad stays below this is paved
  // The four corners (positions in the boundary's loop_nodes, loop 0, loop order) that a caller's
  // interval constraint fixed for this face (mesh_surfaces.h extra_constraints: a sweep's side
  // face, whose quads must be the sweep's columns). Used instead of map_sides()' corners, which
  // are measured on the mesh's chords and can differ (exhaust_manifold.brep's transition: four
  // cylinder side faces with a 158-degree corner were paved and its multisweep failed), and the
  // map is kept below map_min_sj (a paved side face breaks the sweep for certain, a poor map is
  // the volume's to judge) but not when folded (worst quad <= 0: submap or pave as without).
  // Empty: none (map_sides() decides).
  std::optional<std::array<Index, 4>> map_corners;
  // Paving variants (mesh_face.cpp) are tried until one's worst quad reaches this; the best is
  // kept (the first valid one was kept before, and the cleanup guard of pave_once() then made a
  // 0.10 closure on a cone face win over the next variant's 0.38).
  double pave_good_sj = 0.2;
  // kAuto: a face that does not map but whose outline is a lattice polygon (map_lattice.h) with
  // balanced counts is submapped, unless its worst quad after smoothing stays below map_min_sj.
  bool submap = true;
  surface::SubmapOptions submap_options;
  // A paved face whose worst quad after cleanup and smoothing is at or below untangle.below gets
  // untangle.h's line-search moves and swaps judged after smoothing (a below under -1 turns it off).
  surface::UntangleOptions untangle;
  // The quality repair of a paved face whose worst quad is still at or below repair.below: the
  // same moves and re-splits with the poor quads as their targets (untangle.h poor), kept only
  // where the face gets better. Mapped and submapped faces keep their structure (sweep and map
  // volumes need it). (below under -1 turns it off.)
  surface::UntangleOptions repair = [] {
    surface::UntangleOptions o;
    o.below = 0.3;
    o.poor = 0.3;
    return o;
  }();
};

struct FaceMeshReport {
  std::string scheme;          // "map", "submap" or "pave"
  Index quads = 0;
  Index new_nodes = 0;
  double min_sj = 0.0;         // oriented scaled Jacobian (negative: inverted about the normal)
  double mean_sj = 0.0;
  std::size_t inverted = 0;
  surface::CleanupReport cleanup;
};

// The four corners for interval assignment: see surface::map_sides().
std::optional<surface::MapSides> map_sides(const CadQuery& cad, const FaceBoundary& b,
                                           const Mesh& mesh,
                                           const surface::MapSidesOptions& opt = {});

// Appends the face's new nodes and quads (quad_face = b.face, counter-clockwise about the outward
// normal) to `mesh`. Fails (mesh untouched) when the face cannot be meshed; warns when a quad is
// left inverted.
Status mesh_face(const CadQuery& cad, const FaceBoundary& b, const SizeFn& size,
                 const FaceMeshOptions& opt, Mesh& mesh, const Context& ctx,
                 FaceMeshReport* report = nullptr);

}  // namespace geode
