#include "cli/load.h"

#include "io/mesh_io.h"

namespace geode::cli {

OverlapPolicy overlap_policy(const std::string& name) {
  if (name == "subtract") return OverlapPolicy::kSubtract;
  if (name == "keep") return OverlapPolicy::kKeep;
  return OverlapPolicy::kError;
}

Status load_cad(const std::string& path, const std::string& overlap, CadModel& cad,
                ImprintReport& report, StageClock& clock) {
  clock.start("read_cad");
  Status s = CadModel::load(path, cad);
  if (!s.ok()) return s;
  clock.start("imprint");
  ImprintOptions io;
  io.overlap = overlap_policy(overlap);
  s = cad.imprint_merge(io, report);
  clock.stop();
  return s;
}

Status load_mesh(const std::string& path, bool require_hexes, Mesh& mesh, StageClock& clock) {
  clock.start("read");
  Status s = read_mesh(path, mesh);
  clock.stop();
  if (s.ok() && require_hexes && mesh.num_hexes() == 0)
    return Status::BadInput(path + ": the mesh has no hexes");
  return s;
}

}  // namespace geode::cli
