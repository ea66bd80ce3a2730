// The interval program of a CAD model (intervals.h) from its topology and a size field: one
// variable per curve with goal = integral of ds / h, one parity constraint per face from its
// loops (a seam used twice counts twice) and, by default, one per hole loop, curvature minimums,
// degenerate curves fixed at 0.
// Mapped faces: the caller fills IntervalProblem::Face::sides before assign_intervals().
#pragma once
#include "mesher/core/cad_query.h"
#include "mesher/core/context.h"
#include "mesher/core/status.h"
#include "mesher/curve/curve_density.h"
#include "mesher/curve/intervals.h"

namespace geode {

struct IntervalBuildOptions {
  // Curvature as a hard minimum: n >= ceil(total turning / max_angle), so a circle always gets
  // at least 360 / max_angle_deg intervals whatever the parity does. 0 = off.
  double max_angle_deg = 25.0;
  // Closed curves get at least this many intervals (a loop of one node is no polygon).
  Index min_closed = 2;
  // A curve shorter than this fraction of the longest curve is degenerate (n = 0).
  double degenerate_rel = 1e-9;
  DensityOptions density;
  // Every loop of a face even, not only the face's total: one more parity row per hole loop,
  // appended after the faces (IntervalProblem::faces[num_faces() ..]; the outer loop is then even
  // too). A hole with an odd count can only be paved by merging its front with another odd one,
  // and when the two are far apart paving gets stuck or overruns its own quads (l_bracket.stp
  // face 1: holes of 19 intervals).
  bool even_loops = true;
};

// Fills `out` (curves indexed by CAD curve id, faces by CAD face id). Faces whose loops the
// CadQuery does not give (face_loops() empty) fall back to curves_of_face() used once each, and
// the returned status is a warning naming the first of them (seams would then count once).
Status build_interval_problem(const CadQuery& cad, const SizeFn& size,
                              const IntervalBuildOptions& opt, IntervalProblem& out,
                              const Context& ctx);

}  // namespace geode
