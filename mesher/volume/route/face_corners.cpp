#include "mesher/volume/route/face_corners.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace geode::route {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Tangent of the use at its start (at_end false) or end, in the walking direction.
bool use_tangent(const CadQuery& cad, const FaceLoop::Use& u, bool at_end, Vec3& t, double& param) {
  const ParamRange r = cad.curve_range(u.curve);
  const bool hi = at_end != u.reversed;
  param = hi ? r.hi : r.lo;
  // A little inside the range: some curves have a zero derivative at a degenerate end.
  const double eps = 1e-6 * (r.hi - r.lo);
  const CurveEval e = cad.eval_curve(u.curve, hi ? param - eps : param + eps);
  t = u.reversed ? Vec3(-e.d1) : e.d1;
  const double l = t.norm();
  if (!(l > 1e-300)) return false;
  t /= l;
  return true;
}

JunctionType classify(double deg, const CornerOptions& opt) {
  if (deg < opt.end_max_deg) return JunctionType::kEnd;
  if (deg <= opt.corner_min_deg) return JunctionType::kSide;
  if (deg < 315.0) return JunctionType::kCorner;
  return JunctionType::kReversal;
}

// map_sides()'s rule on the CAD angles: the four sharpest junctions, if below the strict bound
// with the fifth not, or below the relaxed bound with the fifth not.
void pick_map_ends(FaceCorners& fc, const CornerOptions& opt) {
  const std::vector<Junction>& js = fc.junctions[0];
  const std::size_t n = js.size();
  if (n < 4) return;
  std::vector<Index> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<Index>(i);
  std::stable_sort(order.begin(), order.end(),
                   [&](Index a, Index b) { return js[a].angle_deg < js[b].angle_deg; });
  auto four_below = [&](double bound) {
    return js[order[3]].angle_deg < bound && (n == 4 || js[order[4]].angle_deg >= bound);
  };
  if (!four_below(opt.end_max_deg) && !four_below(opt.relaxed_end_max_deg)) return;
  fc.map_ends.assign(order.begin(), order.begin() + 4);
  std::sort(fc.map_ends.begin(), fc.map_ends.end());
}

}  // namespace

std::vector<Index> FaceCorners::side_uses(int s) const {
  std::vector<Index> out;
  if (junctions.empty()) return out;
  const Index n = static_cast<Index>(junctions[0].size());
  const std::vector<Index>& ends_at = map_ends;
  if (ends_at.size() != 4) return out;
  Index i = (ends_at[s] + 1) % n;
  while (true) {
    out.push_back(i);
    if (i == ends_at[(s + 1) % 4]) break;
    i = (i + 1) % n;
  }
  return out;
}

FaceCorners face_corners(const CadQuery& cad, Index face, const CornerOptions& opt) {
  FaceCorners fc;
  fc.face = face;
  fc.loops = cad.face_loops(face);
  for (std::size_t l = 0; l < fc.loops.size(); ++l) {
    const auto& uses = fc.loops[l].uses;
    std::vector<Junction> js(uses.size());
    for (std::size_t i = 0; i < uses.size(); ++i) {
      const FaceLoop::Use& a = uses[i];
      const FaceLoop::Use& b = uses[(i + 1) % uses.size()];
      Junction& j = js[i];
      j.use = static_cast<Index>(i);
      const auto cv = cad.vertices_of_curve(a.curve);
      j.vertex = a.reversed ? cv[0] : cv[1];
      Vec3 tin, tout;
      double ta = 0, tb = 0;
      if (!use_tangent(cad, a, true, tin, ta) || !use_tangent(cad, b, false, tout, tb)) {
        fc.degenerate = true;
        continue;
      }
      const auto uv = cad.curve_uv_on_face(a.curve, ta, face, a.seam_side);
      const Vec3 n = cad.eval_face(face, uv[0], uv[1]).normal;
      double ang = std::atan2(n.dot(tout.cross(-tin)), tout.dot(-tin));
      if (ang <= 1e-9) ang += 2 * kPi;
      j.angle_deg = ang * 180.0 / kPi;
      j.type = classify(j.angle_deg, opt);
      const double off = std::fmod(j.angle_deg + 45.0, 90.0) - 45.0;
      if (std::abs(off) > opt.right_tol_deg) fc.right_angles = false;
      if (l == 0) {
        if (j.type == JunctionType::kEnd) ++fc.ends;
        else if (j.type == JunctionType::kCorner) ++fc.corners;
        else if (j.type == JunctionType::kReversal) ++fc.reversals;
      }
    }
    fc.junctions.push_back(std::move(js));
  }
  if (fc.loops.size() == 1 && !fc.degenerate) pick_map_ends(fc, opt);
  return fc;
}

}  // namespace geode::route
