// What the sheet commands (refine, layers, fix-boundary) share: the mesh read from a file and,
// with --cad, the CAD it was made from, its boundary nodes associated by projection
// (mesher/sheet/associate.h).
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/summary.h"
#include "geometry/cad_model.h"
#include "mesher/core/context.h"
#include "mesher/core/mesh.h"
#include "mesher/sheet/associate.h"

namespace geode::cli {

struct SheetInput {
  Mesh mesh;
  CadModel cad;
  bool has_cad = false;
  nlohmann::json association;  // the AssociateReport, empty without --cad
};

// Reads `mesh_path` (stage "read"); with a non-empty `cad_path` loads the CAD (stages "read_cad",
// "imprint" under the "keep" overlap policy) and associates the mesh with it (stage "associate").
Status load_sheet_input(const std::string& mesh_path, const std::string& cad_path,
                        StageClock& clock, const Context& ctx, SheetInput& in);

// Runs improve_hex_mesh (mesher/volume/improve.h) on `mesh` when some hex is invalid by the exact
// test, with the nodes from `first_held` on held fixed (given a vertex owner for the run and their
// owners restored after; kNone: none held), and returns its figures for the summary.
nlohmann::json improve_invalid(Mesh& mesh, const CadQuery* cad, Index first_held, const Context& ctx);

// A region or surface spec "KIND:v,v,..." of `option` (--region, --around) split into its kind and
// numbers; without a colon, kind is the whole spec and there are no numbers.
Status parse_spec(const std::string& option, const std::string& spec, std::string& kind,
                  std::vector<double>& values);

// The invalid and inverted counts of the summary and a message when any hex is invalid.
bool report_invalid(const std::string& output, const HexQuality& hq);

}  // namespace geode::cli
