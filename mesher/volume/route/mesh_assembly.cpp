// See mesh_assembly.h.
#include "mesher/volume/route/mesh_assembly.h"

#include <algorithm>
#include <chrono>

#include "mesher/volume/geode/merge_volumes.h"
#include "mesher/volume/geode/volume_boundary.h"
#include "mesher/volume/route/assemble_volumes.h"

namespace geode {
namespace {

std::string volume_label(const AssemblyInput& in, Index v) {
  const std::string& n = v < static_cast<Index>(in.volumes.size()) ? in.volumes[v].name : "";
  return "volume " + std::to_string(v) + (n.empty() ? "" : " (" + n + ")");
}

// One Geode volume from the surface quads as they are, joined by position.
Status mesh_geode_volume(const CadQuery& cad, Index v, const AssemblyInput& in,
                         const AssemblyOptions& opt, Mesh& out, AssemblyVolumeReport& rep,
                         const Context& ctx) {
  if (!in.templ) return Status::BadInput("mesh_assembly: a Geode route needs the template");
  const AssemblyVolume& av = in.volumes[v];
  const VolumeBoundary vb = volume_boundary(*in.surface, av.faces, av.flip);
  Mesh part;
  const Status s = mesh_volume_geode(vb.mesh, *in.templ, &cad, v, opt.geode, part, rep.geode,
                                     in.geode_hook, ctx);
  if (!s.ok()) return s;
  rep.hexes = part.num_hexes();
  append_volume_mesh(out, part, opt.merge_tol);
  return Status::Ok();
}

// One map or sweep volume from `surface` (the model's, or its refinement), joined by id.
Status mesh_toolbox_volume(const CadQuery& cad, Index v, const VolumeRoute& route,
                           const Mesh& surface, const AssemblyOptions& opt, Mesh& out,
                           AssemblyVolumeReport& rep, const Context& ctx) {
  Mesh part;
  Status s = mesh_volume_routed(cad, v, route, surface, opt.toolbox, part, &rep.toolbox, ctx);
  if (!s.ok()) return s;
  rep.hexes = part.num_hexes();
  return append_volume_mesh(part, surface.nodes.size(), out);
}

}  // namespace

Status route_volumes(const CadQuery& cad, SchemeRequest request, const RouteOptions& opt,
                     std::vector<VolumeRoute>& routes) {
  routes.assign(cad.num_volumes(), VolumeRoute{});
  RouteOptions o = opt;
  o.allow_map = request == SchemeRequest::kAuto || request == SchemeRequest::kMap;
  o.allow_sweep = request == SchemeRequest::kAuto || request == SchemeRequest::kSweep;
  for (Index v = 0; v < cad.num_volumes(); ++v) {
    VolumeRoute& r = routes[v];
    if (request == SchemeRequest::kGeode) {
      r.reason = "--scheme geode";
      continue;
    }
    r = classify_volume(cad, v, o);
    if (r.scheme == VolumeScheme::kSweep && r.target_shared) {
      const std::string why = "sweep " + std::to_string(r.source) + "->" +
                              std::to_string(r.target) +
                              " would re-mesh its target face, which another volume shares";
      if (request == SchemeRequest::kSweep)
        return Status::Failed("volume " + std::to_string(v) + " cannot be swept: " + why);
      r = VolumeRoute{};
      r.reason = "not sweep: " + why;
    }
    if (request == SchemeRequest::kMap && r.scheme != VolumeScheme::kMap)
      return Status::Failed("volume " + std::to_string(v) + " cannot be mapped: " + r.reason);
    if (request == SchemeRequest::kSweep && r.scheme != VolumeScheme::kSweep)
      return Status::Failed("volume " + std::to_string(v) + " cannot be swept: " + r.reason);
  }
  return Status::Ok();
}

double surface_size_factor(const std::vector<VolumeRoute>& routes) {
  for (const VolumeRoute& r : routes)
    if (r.scheme == VolumeScheme::kGeode) return 2.0;
  return 1.0;
}

Status mesh_assembly(const CadQuery& cad, const std::vector<VolumeRoute>& routes,
                     const AssemblyInput& in, const AssemblyOptions& opt, Mesh& out,
                     AssemblyReport& report, const Context& ctx) {
  report = {};
  out = {};
  const Index nv = static_cast<Index>(routes.size());
  if (!in.surface || nv != static_cast<Index>(in.volumes.size()))
    return Status::BadInput("mesh_assembly: need the surface and one AssemblyVolume per route");
  const bool geode = surface_size_factor(routes) > 1.0;
  const bool toolbox = std::any_of(routes.begin(), routes.end(), [](const VolumeRoute& r) {
    return r.scheme != VolumeScheme::kGeode;
  });
  // Toolbox volumes beside Geode ones read the 2 x 2 refinement (Geode's boundary resolution).
  Mesh refined;
  const Mesh* fine = in.surface;
  if (geode && toolbox) {
    const Status s = refine_surface(*in.surface, &cad, refined, &report.refine);
    if (!s.ok()) return s;
    fine = &refined;
    report.refined_surface = true;
  }
  start_assembly(*fine, out);
  report.volumes.resize(nv);
  for (Index v = 0; v < nv; ++v) {
    if (ctx.stop()) return Status::Failed("mesh_assembly: cancelled");
    AssemblyVolumeReport& rep = report.volumes[v];
    rep.volume = v;
    rep.route = routes[v];
    rep.toolbox.scheme = routes[v].scheme;
    if (in.volume_begin) in.volume_begin(v);
    const auto t0 = std::chrono::steady_clock::now();
    const Index first_block = static_cast<Index>(out.blocks.size());
    const Status s = routes[v].scheme == VolumeScheme::kGeode
                         ? mesh_geode_volume(cad, v, in, opt, out, rep, ctx)
                         : mesh_toolbox_volume(cad, v, routes[v], *fine, opt, out, rep, ctx);
    rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!s.ok()) {
      report.failed_volume = v;
      return {s.code, volume_label(in, v) + ", " + to_string(routes[v].scheme) + ": " + s.message};
    }
    for (Index b = first_block; b < static_cast<Index>(out.blocks.size()); ++b) {
      out.blocks[b].volume = v;
      out.blocks[b].scheme = to_string(routes[v].scheme);
      if (!in.volumes[v].name.empty()) out.blocks[b].name = in.volumes[v].name;
    }
    if (in.volume_done) in.volume_done(rep);
  }
  const Index before = out.nodes.size();
  compact_unused_nodes(out);
  report.dropped_nodes = before - out.nodes.size();
  return Status::Ok();
}

}  // namespace geode
