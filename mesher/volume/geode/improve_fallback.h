// FALLBACK, TO BE REPLACED by improve_hex_mesh (mesher/volume/improve.h, being written in parallel
// by another engineer; interface in the session notes). Until it lands, Geode improves its meshes
// with this: local maximization of the minimum scaled Jacobian (template_optimize.h's pattern
// search) on patches around the hexes that are invalid (exact test, quality.h) or below a target,
// with vertex nodes fixed, curve nodes sliding on their CAD curve, face nodes on their CAD face
// (owner parameters updated), volume nodes free, and the patch's outer nodes fixed.
#pragma once
#include "mesher/core/cad_query.h"
#include "mesher/core/context.h"
#include "mesher/core/mesh.h"
#include "mesher/core/status.h"
#include "mesher/volume/geode/template_optimize.h"

namespace geode {

struct LocalImproveOptions {
  double target_min_sj = 0.3;   // hexes below this (or invalid) seed a patch
  int rings = 2;                // node rings added around the seed hexes
  int max_rounds = 6;           // patch rounds (each re-measures the whole mesh)
  MinSjOptions optimizer;
};

struct LocalImproveReport {
  Index invalid_before = 0, invalid_after = 0;
  double min_sj_before = 0, min_sj_after = 0;
  Index worst_hex = kNone;
  Vec3 worst_point = Vec3::Zero();  // centroid of the worst hex
  Index nodes_moved = 0;
  int rounds = 0;
};

// kFailed naming the worst hex and where it is if some hex is still invalid at the end.
Status improve_hex_mesh_fallback(Mesh& mesh, const CadQuery* cad, const LocalImproveOptions& opt,
                                 LocalImproveReport& report, const Context& ctx = {});

}  // namespace geode
