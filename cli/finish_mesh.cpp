#include "cli/finish_mesh.h"

#include <iostream>

#include "cli/command.h"
#include "io/mesh_io.h"

namespace geode::cli {

int finish_mesh(const FinishArgs& a, const Mesh& mesh, const HexQuality& hq, nlohmann::json& j,
                StageClock& clock) {
  const bool valid = hq.invalid == 0 && hq.inverted == 0;
  if (valid || a.allow_invalid) {
    clock.start("write");
    WriteOptions wo;
    wo.cell_quality = hq.scaled_jacobian;
    const Status ws = write_mesh(a.output, mesh, wo);
    if (!ws.ok()) { error_line(ws.message); return exit_code(ws); }
  }
  clock.stop();
  add_resources(j, clock);
  if (a.json != "-") std::cerr << summary_text(j);
  if (!emit_json(j, a.json)) return 4;
  if (!valid) {
    error_line(a.input + ": " + std::to_string(hq.invalid) + " invalid hexes (exact test)" +
               (a.allow_invalid ? "; written anyway (--allow-invalid)" : "; no mesh written"));
    return 3;
  }
  if (!a.checks_ok) {
    error_line(a.input + ": " + a.checks_message);
    return 3;
  }
  return 0;
}

}  // namespace geode::cli
