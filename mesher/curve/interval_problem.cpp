#include "mesher/curve/interval_problem.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>

namespace geode {

Status build_interval_problem(const CadQuery& cad, const SizeFn& size,
                              const IntervalBuildOptions& opt, IntervalProblem& out,
                              const Context& ctx) {
  out = {};
  const Index nc = cad.num_curves();
  std::vector<CurveDensity> dens(nc);
  tbb::task_arena arena(std::max(1, ctx.threads));
  arena.execute([&] {
    tbb::parallel_for(Index(0), nc, [&](Index c) { dens[c] = curve_density(cad, c, size, opt.density); });
  });
  double longest = 0.0;
  for (const CurveDensity& d : dens) longest = std::max(longest, d.length);
  const double angle = opt.max_angle_deg * 3.14159265358979323846 / 180.0;
  out.curves.resize(nc);
  for (Index c = 0; c < nc; ++c) {
    IntervalProblem::Curve& cv = out.curves[c];
    cv.goal = dens[c].goal;
    cv.degenerate = !(dens[c].length > opt.degenerate_rel * longest);
    if (cv.degenerate) { cv.fixed = 0; cv.min_count = 0; continue; }
    const auto v = cad.vertices_of_curve(c);
    if (v[0] == kNone && v[1] == kNone) cv.min_count = std::max(cv.min_count, opt.min_closed);
    if (angle > 0.0) {
      // 1e-6 slack so that a turning of exactly k angles asks for k, not k + 1.
      const double k = std::ceil(dens[c].turning / angle - 1e-6);
      cv.min_count = std::max<Index>(cv.min_count, static_cast<Index>(k));
    }
  }
  Status st = Status::Ok();
  out.faces.resize(cad.num_faces());
  for (Index f = 0; f < cad.num_faces(); ++f) {
    IntervalProblem::Face& fc = out.faces[f];
    for (const FaceLoop& loop : cad.face_loops(f))
      for (const FaceLoop::Use& u : loop.uses) fc.uses.push_back(u.curve);
    if (fc.uses.empty()) {
      fc.uses = cad.curves_of_face(f);
      if (st.code == StatusCode::kOk)
        st = Status::Warning("interval assignment: no loops known for face " + std::to_string(f) +
                             " (and maybe others); its curves are counted once each");
    }
  }
  if (!opt.even_loops) return st;
  for (Index f = 0; f < cad.num_faces(); ++f) {
    const std::vector<FaceLoop> loops = cad.face_loops(f);
    for (std::size_t l = 1; l < loops.size(); ++l) {
      IntervalProblem::Face row;
      for (const FaceLoop::Use& u : loops[l].uses) row.uses.push_back(u.curve);
      out.faces.push_back(std::move(row));
    }
  }
  return st;
}

}  // namespace geode
