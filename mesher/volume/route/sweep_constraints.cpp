#include "mesher/volume/route/sweep_constraints.h"

#include "mesher/volume/route/multisweep_constraints.h"
#include "mesher/volume/route/revolve_route.h"

namespace geode {

Index add_sweep_constraints(const CadQuery& cad, const std::vector<VolumeRoute>& routes,
                            IntervalProblem& pb, const RouteOptions& opt) {
  Index added = 0;
  const std::size_t rows = pb.faces.size();
  for (std::size_t v = 0; v < routes.size(); ++v) {
    const VolumeRoute& r = routes[v];
    // The faces of map and sweep volumes weigh a curve far above its mapped partners after
    // Mitchell (intervals.h mark_far_above), a face shared with a Geode volume too; faces that
    // only Geode volumes bound do not.
    if (r.scheme == VolumeScheme::kMap || r.scheme == VolumeScheme::kSweep)
      for (Index f : cad.faces_of_volume(static_cast<Index>(v)))
        if (f >= 0 && f < static_cast<Index>(rows)) pb.faces[f].weigh_far_above = true;
    if (r.scheme != VolumeScheme::kSweep) continue;
    for (Index f : r.side_faces) {
      if (f < 0 || f >= static_cast<Index>(pb.faces.size()) || pb.faces[f].mapped()) continue;
      const route::FaceCorners fc = route::face_corners(cad, f, opt.corners);
      if (!fc.four_sided()) continue;
      std::array<std::vector<Index>, 4> sides;
      for (int s = 0; s < 4; ++s)
        for (Index u : fc.side_uses(s)) sides[s].push_back(fc.loops[0].uses[u].curve);
      pb.faces[f].sides = sides;
      ++added;
    }
    // A multisweep's level and loop equations, as extra rows past the CAD faces.
    add_multisweep_constraints(cad, static_cast<Index>(v), r.caps, r.side_faces, pb, opt);
    // A one-to-one sweep from a source with holes (a tube): each loop of the source starts its own
    // ring of side faces, and the mapped sides tie the along curves only within a ring, so the
    // rings' layer counts are free of one another unless the level equations (both faces as
    // caps) join them. exhaust_manifold.brep's duct (2 rings of 6 faces) without them: "side
    // columns have different numbers of layers (62 and 60)", and the volume went to Geode.
    if (r.caps.empty() && !r.revolve && r.source != kNone && r.target != kNone &&
        cad.face_loops(r.source).size() > 1) {
      add_multisweep_constraints(cad, static_cast<Index>(v), {r.source, r.target}, r.side_faces, pb,
                                 opt);
    }
    // A rotational sweep's caps: inner and outer arcs of one sector equal.
    if (r.revolve) route::add_revolve_constraints(cad, r.revolve_spec, pb);
  }
  for (std::size_t f = rows; f < pb.faces.size(); ++f) pb.faces[f].weigh_far_above = true;
  return added;
}

}  // namespace geode
