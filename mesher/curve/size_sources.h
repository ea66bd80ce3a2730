// The CAD-derived sources of the size field (size_field.h): sample points with the size the CAD
// asks for there, before the gradation closure.
#pragma once
#include <vector>

#include "mesher/core/cad_query.h"
#include "mesher/core/context.h"
#include "mesher/core/status.h"
#include "mesher/curve/size_field.h"

namespace geode {

struct SizeSources {
  std::vector<Vec3> points;
  std::vector<double> sizes;  // model units, one per point, < H, >= floor
  // The smallest size of a source: curve curvature sources go down to min(min_size_ratio x H,
  // curve_curvature_floor x the model's diagonal), all others to min_size_ratio x H.
  double floor = 0.0;
};

// A curve's sample polyline: parameters ascending over the curve range, points and unit tangents.
struct CurvePolyline {
  std::vector<double> t;
  std::vector<Vec3> p, tangent;
  std::vector<double> h;   // the size the CAD asks for at each sample (H where nothing does)
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();  // bounding box
  bool degenerate = false; // zero length (cone apex, sphere pole)
};

// Curvature size at a curve point: angle / curvature, curvature = |d1 x d2| / |d1|^3; H if straight.
double curve_curvature_size(const CurveEval& e, double angle, double H);

// Sources from curves (curvature and narrow faces) and faces (curvature and wall thickness).
// `H` is the base size; options as in SizeOptions.
Status size_sources(const CadQuery& cad, const SizeOptions& opt, double H, SizeSources& out,
                    const Context& ctx);

}  // namespace geode
