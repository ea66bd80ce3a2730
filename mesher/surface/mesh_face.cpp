#include "mesher/surface/mesh_face.h"

#include <limits>

#include "mesher/surface/local_mesh.h"
#include "mesher/surface/map.h"
#include "mesher/surface/merge_touching_loops.h"
#include "mesher/surface/split_flat_boundary.h"

namespace geode {

std::optional<surface::MapSides> map_sides(const CadQuery& cad, const FaceBoundary& b,
                                           const Mesh& mesh, const surface::MapSidesOptions& opt) {
  return surface::map_sides(cad, b, mesh, opt);
}

namespace {

Status check_boundary(const FaceBoundary& b, const Mesh& mesh) {
  const std::string face = "face " + std::to_string(b.face);
  if (b.num_loops() < 1 || b.loop_offsets.front() != 0 ||
      b.loop_offsets.back() != static_cast<Index>(b.loop_nodes.size()) ||
      b.u.size() != b.loop_nodes.size() || b.v.size() != b.loop_nodes.size())
    return Status::BadInput(face + ": malformed FaceBoundary");
  for (Index g : b.loop_nodes)
    if (g < 0 || g >= mesh.nodes.size()) return Status::BadInput(face + ": loop node out of range");
  return Status::Ok();
}

// The worst quad of a face mesh, by the score untangle.h uses (guarded_quad_sj(), local_mesh.h):
// the plain scaled Jacobian of a quad with a near-zero edge looks good, so a variant with two nodes
// run together could be chosen over a sound one.
double worst_sj(const surface::LocalMesh& lm) { return surface::guarded_min_sj(lm); }

// Paving, smoothing, cleanup and smoothing again.
Status pave_once(const CadQuery& cad, const FaceBoundary& b, const Mesh& mesh, const SizeFn& size,
                 const FaceMeshOptions& opt, const surface::PaveOptions& popt,
                 surface::LocalMesh& lm, surface::CleanupReport& cleanup, const Context& ctx,
                 surface::PaveReport& report) {
  if (Status s = surface::pave_face(cad, b, mesh, size, popt, lm, ctx, &report); !s.ok()) return s;
  // pave_face() put the boundary loops first in lm, in this order: the same local ids.
  surface::LocalMesh probe;
  const auto loops = surface::add_boundary_loops(cad, b, mesh, true, probe);
  surface::smooth_local_mesh(cad, lm, opt.smooth);
  // Cleanup trades quality for valence, and a doublet it creates and then removes next to a flat
  // boundary node leaves a quad with a 180-degree angle that smoothing cannot open (only boundary
  // nodes around it: box_sphere_imprint.brep face 7, 8 boundary nodes, the centre fan's node
  // swapped into a doublet). The cleaned mesh is kept unless its worst quad is near flat
  // (below kFlatSJ) and worse than before cleanup. (A bar as high as the cleanup's own 0.4
  // lowered the worst quad of tests/surface/sweep_test.cpp from 0.383 to 0.102.)
  const surface::LocalMesh before = lm;
  const double was = worst_sj(lm);
  const std::vector<int> ideal = surface::boundary_ideal_valence(lm, loops);
  cleanup = surface::cleanup_local_mesh(lm, ideal, opt.cleanup);
  surface::split_flat_boundary(cad, lm, ideal);  // a flat corner the swaps cannot repair
  surface::smooth_local_mesh(cad, lm, opt.smooth);
  const double now = worst_sj(lm);
  constexpr double kFlatSJ = 0.05;
  if (now < was && now < kFlatSJ) {
    lm = before;
    cleanup = surface::CleanupReport{};
  }
  return Status::Ok();
}

// Paving is greedy; where it fails or leaves an inverted quad, variants of the options (no seams;
// earlier bridging and joining; a stricter bar for new quads; fewer row ends; row height from the
// front alone) often succeed. The first result reaching FaceMeshOptions::pave_good_sj is kept.
// When none does, the results whose worst quad is at or below untangle.below are untangled
// (untangle.h) and the one with the best worst quad is kept. (Untangling each variant as it came
// let a repaired 0.23 stop the search before a variant that paves at 0.58: gmsh_part.step face 8.)
// Until one variant has paved, a variant that gets stuck goes on with the relaxed chord split
// (pave.h relaxed_split, after everything else); such results are kept only when no variant paved
// without it. (Rerunning all six variants with it after all six failed paved piattello.stp face
// 12 twelve times, 427 s under load.)
Status pave_with_retries(const CadQuery& cad, const FaceBoundary& b, const Mesh& mesh,
                         const SizeFn& size, const FaceMeshOptions& opt, surface::LocalMesh& lm,
                         surface::CleanupReport& cleanup, const Context& ctx) {
  std::vector<surface::PaveOptions> variants(6, opt.pave);
  variants[1].seam_angle = 0.0;
  variants[2].bridge_gap = 1.9;
  variants[2].join_radius = 0.7;
  variants[3].min_new_sj = 0.35;
  variants[4].end_angle = 120.0;
  variants[5].size_blend = 0.0;
  Status first_error;
  struct Trial {
    surface::LocalMesh lm;
    surface::CleanupReport cleanup;
    double worst;
  };
  std::vector<Trial> done, relaxed;
  for (surface::PaveOptions popt : variants) {
    popt.relaxed_split = done.empty();
    Trial t;
    surface::PaveReport pr;
    const Status s = pave_once(cad, b, mesh, size, opt, popt, t.lm, t.cleanup, ctx, pr);
    if (!s.ok()) {
      if (first_error.ok()) first_error = s;
      continue;
    }
    t.worst = worst_sj(t.lm);
    (pr.used_relaxed_split ? relaxed : done).push_back(std::move(t));
    if (!done.empty() && done.back().worst >= opt.pave_good_sj) break;
    if (ctx.stop()) break;
  }
  if (done.empty()) done = std::move(relaxed);
  if (done.empty()) return first_error;
  bool good = false;
  for (const Trial& t : done) good = good || t.worst >= opt.pave_good_sj;
  if (!good)
    for (Trial& t : done)
      if (t.worst <= opt.untangle.below && !ctx.stop()) {
        surface::untangle_local_mesh(cad, t.lm, opt.smooth, opt.untangle, ctx);
        t.worst = worst_sj(t.lm);
      }
  std::size_t best = 0;
  for (std::size_t i = 1; i < done.size(); ++i)
    if (done[i].worst > done[best].worst) best = i;
  lm = std::move(done[best].lm);
  cleanup = done[best].cleanup;
  return Status::Ok();
}

}  // namespace

Status mesh_face(const CadQuery& cad, const FaceBoundary& b, const SizeFn& size,
                 const FaceMeshOptions& opt, Mesh& mesh, const Context& ctx,
                 FaceMeshReport* report) {
  if (Status s = check_boundary(b, mesh); !s.ok()) return s;
  surface::LocalMesh lm;
  FaceMeshReport rep;
  std::optional<surface::MapSides> sides;
  if (opt.map_corners && opt.scheme != FaceScheme::kPave) {
    sides = surface::sides_at(cad, b, mesh, *opt.map_corners);
  } else if (opt.scheme != FaceScheme::kPave) {
    sides = surface::map_sides(cad, b, mesh, opt.sides);
  }
  const bool map = sides && sides->counts_match();
  if (opt.scheme == FaceScheme::kMap && !map)
    return Status::Failed("face " + std::to_string(b.face) + ": not mappable (4 sides, equal "
                          "opposite counts)");
  bool paved = !map;
  // A valid map below map_min_sj, kept in case submapping and paving do worse or fail.
  surface::LocalMesh poor_map;
  if (map) {
    rep.scheme = "map";
    if (Status s = surface::map_face(cad, b, mesh, *sides, lm); !s.ok()) return s;
    if (opt.smooth_mapped) {
      const surface::SmoothReport sr = surface::smooth_local_mesh(cad, lm, opt.smooth);
      // A badly shaped four-sided face (strongly concave sides) maps poorly: pave it instead,
      // unless mapping was asked for.
      if (opt.scheme == FaceScheme::kAuto && !opt.map_corners && sr.min_sj < opt.map_min_sj) {
        if (worst_sj(lm) > 0) poor_map = std::move(lm);
        lm = surface::LocalMesh{};
        paved = true;
      }
    }
    // A caller's corners keep the map below map_min_sj (mesh_face.h map_corners), but not folded:
    // a folded map is no sweep column either, so it goes to the submap or paving as before.
    if (opt.scheme == FaceScheme::kAuto && opt.map_corners && worst_sj(lm) <= 0) {
      lm = surface::LocalMesh{};
      paved = true;
    }
  }
  if (paved && opt.scheme == FaceScheme::kAuto && opt.submap) {
    if (const auto dir = surface::submap_directions(cad, b, mesh, opt.submap_options)) {
      surface::LocalMesh sm;
      if (surface::submap_face(cad, b, mesh, *dir, sm).ok() &&
          surface::smooth_local_mesh(cad, sm, opt.smooth).min_sj >= opt.map_min_sj) {
        lm = std::move(sm);
        paved = false;
        rep.scheme = "submap";
      }
    }
  }
  if (paved) {
    rep.scheme = "pave";
    // Loops that touch at a node are paved as the one loop they are (merge_touching_loops.h).
    const FaceBoundary pb = surface::merge_touching_loops(b);
    const Status s = pave_with_retries(cad, pb, mesh, size, opt, lm, rep.cleanup, ctx);
    // The quality repair before the comparison with the poor map, so a paved face that the repair
    // lifts above the map is kept (review B6 of the ninth session).
    if (s.ok() && opt.repair.below >= -1 && worst_sj(lm) <= opt.repair.below && !ctx.stop())
      surface::untangle_local_mesh(cad, lm, opt.smooth, opt.repair, ctx);
    // The poor map, when paving fails or does worse (piattello.stp face 46: a 0.3 x 47 fillet
    // strip whose long sides are 17 + 2 and 19 intervals, where every paving variant is stuck).
    if (!poor_map.quads.empty() && (!s.ok() || worst_sj(lm) < worst_sj(poor_map))) {
      lm = std::move(poor_map);
      rep.scheme = "map";
      rep.cleanup = surface::CleanupReport{};
    } else if (!s.ok()) {
      return s;
    }
  }
  rep.min_sj = std::numeric_limits<double>::infinity();
  double sum = 0;
  for (const surface::LocalQuad& q : lm.quads) {
    if (q[0] == kNone) continue;
    const double sj = surface::local_quad_sj(lm, q);
    rep.min_sj = std::min(rep.min_sj, sj);
    sum += sj;
    ++rep.quads;
    if (sj <= 0) ++rep.inverted;
  }
  rep.mean_sj = rep.quads ? sum / rep.quads : 0.0;
  const Index before = mesh.nodes.size();
  surface::commit_local_mesh(lm, mesh);
  rep.new_nodes = mesh.nodes.size() - before;
  if (report) *report = rep;
  if (rep.inverted > 0)
    return Status::Warning("face " + std::to_string(b.face) + ": " +
                           std::to_string(rep.inverted) + " quads inverted after untangling");
  return Status::Ok();
}

}  // namespace geode
