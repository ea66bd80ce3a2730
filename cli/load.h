// The loading steps every command shares: a CAD file imprinted under the --overlap policy, or a
// mesh file. Each records its stages on the clock and returns the Status the command maps to its
// exit code.
#pragma once
#include <string>

#include "cli/summary.h"
#include "geometry/cad_model.h"
#include "mesher/core/mesh.h"

namespace geode::cli {

// "error" (default for anything else), "subtract" or "keep" (the --overlap values).
OverlapPolicy overlap_policy(const std::string& name);

// Loads the CAD file (stage "read_cad") and imprints and merges its solids (stage "imprint").
Status load_cad(const std::string& path, const std::string& overlap, CadModel& cad,
                ImprintReport& report, StageClock& clock);

// Reads a mesh file (stage "read"); with require_hexes a mesh without hexes is bad input.
Status load_mesh(const std::string& path, bool require_hexes, Mesh& mesh, StageClock& clock);

}  // namespace geode::cli
