// `geode mesh --config mesh.toml` (issue 6): per-volume overrides of the routing and sizing, read
// with toml++ (Debian libtomlplusplus-dev). The file holds an array of [[volume]] tables:
//
//   [[volume]]
//   name = "Block"        # the STEP product name (CadVolume::name), or
//   id = 2                #   the volume id; exactly one of the two
//   scheme = "sweep"      # auto (default) | map | sweep | geode
//   source = 4            # sweep: CAD face ids of the source and the target (both or neither)
//   target = 5
//   size = 2.5            # element size H of this volume (model units)
//   intervals = { 12 = 8, 13 = 8 }   # CAD curve id = number of mesh edges
//
// Unknown keys, wrong types, unknown volumes, faces or curves and impossible values are errors
// naming the file, line and column.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "geometry/cad_model.h"
#include "mesher/core/status.h"
#include "mesher/curve/intervals.h"
#include "mesher/volume/route/classify_volume.h"

namespace geode::cli {

struct VolumeConfig {
  Index volume = kNone;
  std::string scheme = "auto";                    // auto, map, sweep, geode
  Index source = kNone, target = kNone;           // sweep faces, or kNone
  double size = 0.0;                              // model units; 0 = the run's H
  std::vector<std::pair<Index, Index>> intervals; // (curve, count)
  std::string where;                              // "file:line" of the table, for messages
};

struct MeshConfig {
  std::vector<VolumeConfig> volumes;              // in file order, at most one per volume
};

// kBadInput with "path:line:column: message" on any error.
Status read_mesh_config(const std::string& path, const CadModel& cad, MeshConfig& out);

// The configured schemes replace the routes (auto leaves a route alone); forced[v] is set for
// every volume whose scheme the file fixes. kFailed naming the volume and the table when it cannot
// be meshed so (a sweep target shared with another volume included, as route_volumes does).
Status apply_config_routes(const CadModel& cad, const MeshConfig& cfg, std::vector<VolumeRoute>& routes,
                           std::vector<bool>& forced);

// The configured interval counts fixed, and the goals of the curves of a volume with a size
// scaled by H / size (the largest factor where volumes share a curve). H: the run's size.
void apply_config_intervals(const CadModel& cad, const MeshConfig& cfg, double H, IntervalProblem& pb);

}  // namespace geode::cli
