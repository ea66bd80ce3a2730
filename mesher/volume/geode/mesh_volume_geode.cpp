// See mesh_volume_geode.h.
#include "mesher/volume/geode/mesh_volume_geode.h"

#include <cmath>

#include "mesher/volume/geode/necklace.h"
#include "mesher/volume/geode/void_surface.h"

namespace geode {

Status mesh_volume_geode(const Mesh& boundary, const CanonicalTemplate& templ, const CadQuery* cad,
                         Index volume, const GeodeVolumeOptions& opt, Mesh& out,
                         GeodeVolumeReport& rep, const GeodeStageHook& hook, const Context& ctx) {
  out = {};
  rep = {};
  auto begin = [&](const char* s) { if (hook.begin) hook.begin(s); };
  auto done = [&](const char* s, const Mesh* m, const TetMeshOutput* t) {
    if (hook.done) hook.done(s, m, t);
  };
  rep.boundary_quads = boundary.num_quads();
  begin("necklace");
  NecklaceLayerOptions nopt = opt.necklace;
  nopt.volume = volume;
  nopt.templ = &templ;
  NecklaceLayer layer;
  Status s = build_necklace_layer(boundary, nopt, layer, rep.necklace, ctx);
  // Dumped also when it failed: the invalid layer is what there is to look at.
  if (!layer.host.hexes.empty()) done("necklace", &layer.host, nullptr);
  if (!s.ok()) return s;
  if (ctx.stop()) return Status::Failed("geode: cancelled");

  begin("tets");
  const std::vector<NecklaceHex> necklace = choose_void_split(layer.host);
  const VoidSurface vs = void_surface(layer.host, necklace);
  rep.void_points = static_cast<Index>(vs.host_node.size());
  rep.void_triangles = static_cast<Index>(vs.input.triangles.size() / 3);
  rep.void_min_angle_deg = vs.min_angle_deg;
  rep.void_mean_edge = vs.mean_edge;
  TetMeshOptions topt = opt.tets;
  const double edge = opt.tet_edge > 0 ? opt.tet_edge : vs.mean_edge;
  if (opt.tet_volume_factor > 0 && edge > 0)
    topt.max_volume = opt.tet_volume_factor * edge * edge * edge / (6.0 * std::sqrt(2.0));
  TetMeshOutput tets;
  s = tetrahedralize_void(vs.input, topt, tets, ctx);
  if (!s.ok()) return Status::Failed("tet meshing of the void of volume " + std::to_string(volume) +
                                     ": " + s.message);
  rep.tet_points = static_cast<Index>(tets.points.size() / 3);
  rep.tets = static_cast<Index>(tets.tets.size() / 4);
  done("tets", nullptr, &tets);
  if (ctx.stop()) return Status::Failed("geode: cancelled");

  begin("diced");
  NecklaceResult filled;
  s = fill_necklace(layer.host, necklace, templ, filled, nopt.best_fit_map);
  if (!s.ok()) return s;
  std::vector<Index> host_face(boundary.quad_face.begin(), boundary.quad_face.end());
  AssembleInput in;
  in.host = &layer.host;
  in.host_quad_face = &host_face;
  in.necklace = &necklace;
  in.templ = &templ;
  in.filled = &filled;
  in.void_surface = &vs;
  in.tets = &tets;
  in.volume = volume;
  s = assemble_geode_mesh(in, cad, out, rep.assemble);
  if (!s.ok()) return s;
  done("diced", &out, nullptr);
  return Status::Ok();
}

}  // namespace geode
