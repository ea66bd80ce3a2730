// The end every mesh-making command of issue 8 shares (`geode grid`, `geode graft`): write the mesh
// when it is valid (or with --allow-invalid), print and emit the JSON summary, and map validity
// and the checks to the exit code (0 ok; 3 invalid hexes or a failed check; 4 the JSON could not
// be written; a write failure's own code).
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "cli/summary.h"
#include "mesher/core/mesh.h"
#include "mesher/core/quality.h"

namespace geode::cli {

struct FinishArgs {
  std::string input, output, json;  // json: the --json destination ("" none, "-" stdout)
  bool allow_invalid = false;
  bool checks_ok = true;
  std::string checks_message;       // the error line when a check failed
};

int finish_mesh(const FinishArgs& a, const Mesh& mesh, const HexQuality& hq, nlohmann::json& j,
                StageClock& clock);

}  // namespace geode::cli
