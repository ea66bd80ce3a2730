// Placing a canonical template (necklace.h) in one host hex: the trilinear map of its canonical
// positions, then maximize_min_scaled_jacobian (template_optimize.h) on the new nodes. Nodes inside
// the unit cube move freely; nodes on one face of the cube stay on the host's bilinear face (or on
// the CAD face given for that side); nodes on an edge slide on the host's straight edge; corners
// stay. Issue 4: in a distorted hex the local optimization matters.
// In a necklace, nodes on a side shared by two hosts must not be moved by one host alone: optimize
// the merged necklace mesh (maximize_min_scaled_jacobian on it) or pass optimize = false here.
#pragma once
#include <array>
#include <functional>
#include <vector>

#include "mesher/volume/geode/necklace.h"
#include "mesher/volume/geode/template_optimize.h"

namespace geode {

struct InstantiateOptions {
  bool optimize = true;   // run the local optimization after the trilinear map
  MinSjOptions optimizer;
  // Optional projector per host side (hex_table order 0..5), e.g. a CAD face (see cad_face_move):
  // nodes on that side then stay on it instead of on the bilinear face.
  std::array<std::function<Vec3(const Vec3&)>, 6> side_projector;
};

struct InstantiateResult {
  std::vector<Vec3> points;                // one per template point
  double mapped_min_sj = 0.0;              // min scaled Jacobian after the trilinear map
  double min_sj = 0.0;                     // after the optimization (== mapped when not optimized)
};

InstantiateResult instantiate_template(const std::array<Vec3, 8>& host,
                                       const CanonicalTemplate& templ,
                                       const InstantiateOptions& opt = {});

// The nearest point of the bilinear patch q0 q1 q2 q3 (q(u,v) = bilinear, u along q0->q1), by
// Gauss-Newton from (u0, v0), clamped to the unit square.
Vec3 project_to_bilinear(const std::array<Vec3, 4>& q, const Vec3& p, double u0 = 0.5,
                         double v0 = 0.5);

}  // namespace geode
