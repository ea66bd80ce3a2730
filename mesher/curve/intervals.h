// Interval assignment: the number of mesh edges on every curve, chosen by ONE integer program
// over the whole model (or assembly) after Mitchell, "High fidelity interval assignment", IMR
// 1997: stay close to the size field's goals (weighted relative deviation; under the goal relative
// to the count where a toolbox curve's goal is far above its mapped partners':
// interval_deviation()) subject to
//   - every face's boundary has an even total (needed for an all-quad mesh), a seam counted twice;
//   - mapped faces have equal opposite sides;
//   - per-curve fixed counts or min/max bounds;
//   - linear inequalities over the counts (IntervalProblem::at_least: a multisweep's caps in the
//     order of their heights along the sweep).
// Solved with GLPK (glp_intopt: presolve, branch and cut), one program per independent component
// (curves coupled through faces), which is the same optimum as the whole program.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "mesher/core/context.h"
#include "mesher/core/index.h"
#include "mesher/core/status.h"

namespace geode {

// Plain data: curve i and face j are CAD ids when built by build_interval_problem().
struct IntervalProblem {
  struct Curve {
    double goal = 1.0;       // intervals the size field asks for (integral of ds / h)
    Index min_count = 1;     // n >= min_count (closed curves: 2 by default, see interval_problem.h)
    Index max_count = kNone; // n <= max_count; kNone = unbounded
    Index fixed = kNone;     // n == fixed when >= 0 (overrides min/max)
    bool degenerate = false; // zero-length curve: n = 0, excluded from the program
    double weight = 0.0;     // deviation weight; 0 = 1 / max(goal, 1e-3) (Mitchell's relative)
    // Under the goal the deviation is relative to the count, (g - n) / n, not to the goal
    // (interval_deviation). assign_intervals sets it on the curves of a mapped side of a face
    // marked weigh_far_above whose goals sum to at least kFarAbove times the opposite side's
    // (mark_far_above); a caller may set it.
    bool under_by_count = false;
  };
  struct Face {
    // Curve uses over all loops of the face; a curve used twice (a seam) appears twice.
    std::vector<Index> uses;
    bool even = true;        // total intervals even (false: no parity constraint)
    // Mapped faces: sides[0] opposite sides[2], sides[1] opposite sides[3]; curve ids (a curve
    // listed twice counts twice). Empty sides = not mapped.
    std::array<std::vector<Index>, 4> sides;
    // The curves of a mapped side far above its opposite side are weighted after Mitchell
    // (mark_far_above). add_sweep_constraints sets it on every face of a map or sweep volume,
    // a face it shares with a Geode volume included (box_sphere_imprint, assembly3, as1), and on
    // every row it adds past the CAD faces (a multisweep's or a tube's level rows, a revolve's
    // sector rows). A face only Geode volumes bound is not marked: there the weighting moved
    // mapped faces for the worse (a1064c1, reverted in 42b234f), so a model without map or sweep
    // volumes (every --scheme geode run) keeps the relative deviation.
    bool weigh_far_above = false;
    bool mapped() const { return !sides[0].empty() || !sides[1].empty(); }
  };
  // sum(more) - sum(less) >= gap over the curves' counts (a curve listed k times has coefficient
  // k): a higher cap of a multisweep lies at least one layer above a lower one
  // (multisweep_constraints.h), which the level equations alone do not say.
  struct AtLeast {
    std::vector<Index> more, less;
    Index gap = 1;
  };
  std::vector<Curve> curves;
  std::vector<Face> faces;
  std::vector<AtLeast> at_least;
};

// A mapped side whose goals sum to at least this many times the opposite side's is "far above"
// its partner (mark_far_above).
constexpr double kFarAbove = 2.0;

// The deviation cost of n intervals on curve c, the objective term: w |n - g| (w = 1 / g by
// default: relative to the goal), except under the goal of a curve marked under_by_count, where it
// is w g (g - n) / n, i.e. (g - n) / n, so that n = g / 2 costs as much as n = 2 g (Mitchell, "High
// fidelity interval assignment", IMR 1997). Relative to the goal alone, coarsening a curve tied
// to partners of much smaller goals is cheap: box_sphere_imprint.brep's 100 mm sides of the r 20
// quarter cylinder (goal 11.5), tied by mapped faces to curves of goal ~3, got 3 intervals of 0.74
// h rather than the partners getting 11 of 2.7 h. Applied everywhere (a1064c1) it broke three
// Geode models (reverted in 42b234f); applied far above only, it still moved screw.step's Geode
// mesh from 23,436 hexes to 54,220 (--hexes 20000), hence only on faces marked weigh_far_above.
// Under the goal the cost is linear between breakpoints (exact there): every integer from
// max(g / 2, ceil(g) - 8) to ceil(g) - 1, then halving down to 1 (the program's rows,
// deviation_rows).
double interval_deviation(const IntervalProblem::Curve& c, double n);

// Marks under_by_count on every curve of a mapped side of a face marked weigh_far_above
// (IntervalProblem::Face::sides, the rows past the CAD faces included) whose goals sum to at least
// kFarAbove times its opposite side's.
// Returns the number of curves newly marked.
Index mark_far_above(IntervalProblem& pb);

struct IntervalOptions {
  // Deterministic limits, so that the counts (and the mesh) are the same on any machine, at any
  // load and thread count: branch and cut stops after `node_limit` subproblems of a component
  // (counted by glp_ios_tree_size in the glp_intopt callback, then glp_ios_terminate) and keeps
  // the best solution found (a warning); a simplex stops after `iteration_limit` iterations
  // (glp_smcp::it_lim). When even the LP relaxation stops there, the component gets the LP-free
  // rounding + repair. Branch and cut starts from a rounded, parity-repaired incumbent
  // (parity_repair.h).
  int node_limit = 4000;
  int iteration_limit = 200000;
  // Wall-clock safety net per solve (GLPK tm_lim, seconds), a last resort only: when it stops a
  // solve the counts depend on the machine's speed and load, and IntervalResult::deterministic
  // says so. Far above what the deterministic limits take on the shared models.
  double time_limit_s = 300.0;
  double mip_gap = 1e-6;         // relative MIP gap at which branch and cut stops
  bool decompose = true;         // one program per independent component
  // Name the constraints in conflict when a component is infeasible (Chinneck's elastic filter:
  // up to 25 more solves; branch and cut ones, each within the limits above, when the LP relaxation
  // itself is feasible). Off: the failure message says only that the program is infeasible,
  // which is what a caller that retries with fewer constraints wants (pocket_block.stp spent 80 s
  // of its 82 naming the conflict of a program it then dropped).
  bool diagnose = true;
  // Name the conflict also with `diagnose` off when the LP relaxation is infeasible: then the
  // filter solves relaxations only (0.03 s on pocket_block.stp), cheap enough for a caller that
  // drops just the conflicting mapped faces (IntervalResult::conflict_mapped_faces) and retries.
  bool diagnose_lp = false;
};

struct IntervalResult {
  std::vector<Index> count;      // intervals per curve (0 for degenerate curves)
  double objective = 0.0;        // sum of interval_deviation(c, n_c)
  double lower_bound = 0.0;      // LP relaxation bound on the objective (sum over components)
  double max_rel_deviation = 0.0;// max |n - g| / max(g, 1) over curves
  Index components = 0;          // programs solved
  Index largest_component = 0;   // curves in the largest program
  bool optimal = true;           // false when a limit stopped a component early
  bool node_limit_reached = false;  // branch and cut stopped by IntervalOptions::node_limit
  // False when the wall-clock safety net (time_limit_s) stopped a solve: then the counts may
  // differ between runs. True whenever only the deterministic limits acted.
  bool deterministic = true;
  Index nodes = 0;               // branch-and-cut subproblems over all components
  double seconds = 0.0;          // wall time in GLPK
  // Infeasible and diagnosed: the faces whose mapped-sides constraints are in the conflict found
  // (ascending; empty when none of them is, or when not diagnosed).
  std::vector<Index> conflict_mapped_faces;
};

// kOk with counts; kFailed naming the constraints (faces, sides, curves) in conflict when the
// program is infeasible; kBadInput for malformed input (curve ids out of range).
Status assign_intervals(const IntervalProblem& problem, const IntervalOptions& opt,
                        IntervalResult& out, const Context& ctx);

}  // namespace geode
