#include "mesher/volume/route/mesh_volume_routed.h"

#include <string>

#include "mesher/volume/sweep/multisweep.h"
#include "mesher/volume/sweep/revolve_volume.h"

namespace geode {

Status mesh_volume_routed(const CadQuery& cad, Index volume, const VolumeRoute& route,
                          const Mesh& surface, const ToolboxOptions& opt, Mesh& out,
                          ToolboxReport* report, const Context& ctx) {
  ToolboxReport rep;
  rep.scheme = route.scheme;
  Status s;
  if (route.scheme == VolumeScheme::kMap) {
    s = mesh_volume_map(cad, volume, surface, opt.map, out, &rep.map, ctx);
    rep.hexes = rep.map.hexes;
    rep.min_sj = rep.map.min_sj;
    rep.mean_sj = rep.map.mean_sj;
    rep.invalid_from_surface = rep.map.invalid_from_surface;
  } else if (route.scheme == VolumeScheme::kSweep) {
    s = route.revolve ? mesh_volume_revolve(cad, volume, route.revolve_spec, surface, opt.sweep,
                                            out, &rep.sweep, ctx)
        : route.caps.empty() ? mesh_volume_sweep(cad, volume, route.source, route.target, surface,
                                               opt.sweep, out, &rep.sweep, ctx)
                           : mesh_volume_multisweep(cad, volume, route.caps, surface, opt.sweep,
                                                    out, &rep.sweep, ctx, route.keep_caps);
    rep.hexes = rep.sweep.hexes;
    rep.min_sj = rep.sweep.min_sj;
    rep.mean_sj = rep.sweep.mean_sj;
    rep.invalid_from_surface = rep.sweep.invalid_from_surface;
  } else {
    s = Status::BadInput("volume " + std::to_string(volume) +
                         " is routed to geode: mesh it with mesh_volume_geode");
  }
  if (report) *report = rep;
  return s;
}

}  // namespace geode
