// One entry point for the toolbox schemes of a routed volume (classify_volume.h): map or sweep
// by the route, for the CLI's per-volume loop. Geode volumes are meshed by mesh_volume_geode
// (volume/geode/mesh_volume_geode.h) from the volume's boundary quads, not here.
#pragma once
#include "mesher/core/cad_query.h"
#include "mesher/core/context.h"
#include "mesher/core/mesh.h"
#include "mesher/core/status.h"
#include "mesher/volume/map/map_volume.h"
#include "mesher/volume/route/classify_volume.h"
#include "mesher/volume/sweep/sweep_volume.h"

namespace geode {

struct ToolboxOptions {
  MapOptions map;
  SweepOptions sweep;
};

struct ToolboxReport {
  VolumeScheme scheme = VolumeScheme::kGeode;
  MapReport map;        // when scheme is kMap
  SweepReport sweep;    // when scheme is kSweep
  Index hexes = 0;
  double min_sj = 0.0, mean_sj = 0.0;
  Index invalid_from_surface = 0;  // hexes left invalid on a folded surface quad (check_hexes.h)
};

// `out` as mesh_volume_map / mesh_volume_sweep give it (surface nodes first, same ids). A Geode
// route is kBadInput (nothing to do here); the schemes' failures are returned as they are, so the
// caller can fall back to Geode.
Status mesh_volume_routed(const CadQuery& cad, Index volume, const VolumeRoute& route,
                          const Mesh& surface, const ToolboxOptions& opt, Mesh& out,
                          ToolboxReport* report = nullptr, const Context& ctx = {});

}  // namespace geode
