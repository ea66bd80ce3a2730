// The size density along one curve: the integral of ds / h(C(t)) (the curve's interval goal),
// its length and its total turning, sampled adaptively so that node parameters can be placed by
// inverting the cumulative integral (equidistribution, e.g. Thompson, Warsi and Mastin,
// "Numerical grid generation", 1985, ch. 8).
#pragma once
#include <vector>

#include "mesher/core/cad_query.h"
#include "mesher/surface/face_boundary.h"

namespace geode {

struct DensityOptions {
  double rel_tol = 1e-9;     // adaptive Simpson: stop when the halves agree to this (relative)
  double max_leaf = 0.25;    // no leaf holds more than this much of the integral (elements)
  int initial_segments = 16;
  int max_depth = 40;
};

struct CurveDensity {
  Index curve = kNone;
  // Leaves of the adaptive sampling: t[0] = range.lo < ... < t.back() = range.hi, and the
  // cumulative integral of |C'| / h at each (cum[0] = 0, cum.back() = goal).
  std::vector<double> t, cum;
  double goal = 0.0;     // integral of ds / h (intervals the size field asks for)
  double length = 0.0;   // arc length (model units)
  double turning = 0.0;  // integral of curvature ds (radians)
};

CurveDensity curve_density(const CadQuery& cad, Index curve, const SizeFn& size,
                           const DensityOptions& opt = {});

// The parameter where the cumulative integral reaches `target` (0 <= target <= goal), refined by
// Newton steps on the leaf that holds it.
double density_parameter(const CadQuery& cad, const CurveDensity& d, const SizeFn& size,
                         double target);

}  // namespace geode
