#include "mesher/surface/mesh_face.h"

#include <limits>

#include "mesher/surface/local_mesh.h"
#include "mesher/surface/map.h"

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

}  // namespace

Status mesh_face(const CadQuery& cad, const FaceBoundary& b, const SizeFn& size,
                 const FaceMeshOptions& opt, Mesh& mesh, const Context& ctx,
                 FaceMeshReport* report) {
  if (Status s = check_boundary(b, mesh); !s.ok()) return s;
  surface::LocalMesh lm;
  FaceMeshReport rep;
  std::optional<surface::MapSides> sides;
  if (opt.scheme != FaceScheme::kPave) sides = surface::map_sides(cad, b, mesh, opt.sides);
  const bool map = sides && sides->counts_match();
  if (opt.scheme == FaceScheme::kMap && !map)
    return Status::Failed("face " + std::to_string(b.face) + ": not mappable (4 sides, equal "
                          "opposite counts)");
  bool paved = !map;
  if (map) {
    rep.scheme = "map";
    if (Status s = surface::map_face(cad, b, mesh, *sides, lm); !s.ok()) return s;
    if (opt.smooth_mapped) {
      const surface::SmoothReport sr = surface::smooth_local_mesh(cad, lm, opt.smooth);
      // A badly shaped four-sided face (strongly concave sides) maps poorly: pave it instead,
      // unless mapping was asked for.
      if (opt.scheme == FaceScheme::kAuto && sr.min_sj < opt.map_min_sj) {
        lm = surface::LocalMesh{};
        paved = true;
      }
    }
  }
  if (paved) {
    rep.scheme = "pave";
    if (Status s = surface::pave_face(cad, b, mesh, size, opt.pave, lm, ctx); !s.ok()) return s;
    // pave_face() put the boundary loops first in lm, in this order: the same local ids.
    surface::LocalMesh probe;
    const auto loops = surface::add_boundary_loops(cad, b, mesh, true, probe);
    surface::smooth_local_mesh(cad, lm, opt.smooth);
    rep.cleanup = surface::cleanup_local_mesh(lm, surface::boundary_ideal_valence(lm, loops),
                                              opt.cleanup);
    surface::smooth_local_mesh(cad, lm, opt.smooth);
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
