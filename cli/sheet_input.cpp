#include "cli/sheet_input.h"

#include "cli/command.h"
#include "cli/load.h"

namespace geode::cli {

Status load_sheet_input(const std::string& mesh_path, const std::string& cad_path,
                        StageClock& clock, const Context& ctx, SheetInput& in) {
  Status s = load_mesh(mesh_path, true, in.mesh, clock);
  if (!s.ok() || cad_path.empty()) return s;
  ImprintReport ir;
  s = load_cad(cad_path, "keep", in.cad, ir, clock);
  if (!s.ok()) return s;
  in.has_cad = true;
  clock.start("associate");
  AssociateOptions ao;
  ao.reference_length = in.cad.bbox().diagonal();
  AssociateReport r;
  // One thread: a run on pump_housing.stp crashed (SIGSEGV) with two threads inside the
  // association's projections and not with one; not investigated yet.
  Context one = ctx;
  one.threads = 1;
  s = associate_cad(in.mesh, in.cad, ao, &r, one);
  clock.stop();
  if (!s.ok()) return s;
  in.association = {{"cad", cad_path}, {"boundary_nodes", r.boundary_nodes},
                    {"on_face", r.on_face}, {"on_curve", r.on_curve},
                    {"on_vertex", r.on_vertex}, {"without_face", r.without_face},
                    {"boundary_quads", r.boundary_quads},
                    {"quads_by_nearest", r.quads_by_nearest},
                    {"max_snap_rel", r.max_snap}, {"worst_node", r.worst_node}};
  return Status::Ok();
}

bool report_invalid(const std::string& output, const HexQuality& hq) {
  if (hq.inverted == 0 && hq.invalid == 0) return false;
  error_line(output + ": the result has " + std::to_string(hq.inverted) + " inverted and " +
             std::to_string(hq.invalid) + " invalid hexes");
  return true;
}

}  // namespace geode::cli
