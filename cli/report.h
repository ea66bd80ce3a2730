// `--report report.html`: one self-contained HTML file (nothing fetched when it is viewed) for the
// analyst: the JSON summary as tables, an SVG histogram of the scaled Jacobian per block, the worst
// elements with their location and CAD owner, and an interactive 3D view of the mesh boundary
// coloured by quality (three.js r111 from Debian's libjs-three, inlined when geode is built; a
// build without it writes the same report without the 3D view, and says so on the page).
//
// Commands that make a mesh call it after their summary is complete:
//   ReportOptions ro;
//   ro.quality = &hq.scaled_jacobian;          // optional: per hex (or per quad if no hexes)
//   Status s = write_html_report(a.report, mesh, j, ro);
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mesher/core/mesh.h"
#include "mesher/core/status.h"

namespace geode::cli {

struct ReportOptions {
  std::string title;                          // page title; default "geode: <summary input>"
  // Scaled Jacobian per hex, or per quad when the mesh has no hexes; null: computed here.
  const std::vector<double>* quality = nullptr;
  std::size_t worst = 25;                     // rows of the worst-element table
  // Boundary faces drawn in the 3D view; beyond it the lowest-quality ones are kept (a 3D view of
  // millions of faces would make the file too large to open). Default 600000 (about 25 MB).
  std::size_t max_view_faces = 600000;
  int threads = 1;                            // for computing quality and boundary faces
};

// Writes the report to `path` atomically. Fails (kFailed, nothing at `path`) when the file cannot
// be written; kBadInput when the mesh has no elements.
Status write_html_report(const std::string& path, const Mesh& mesh, const nlohmann::json& summary,
                         const ReportOptions& options = {});

// True when three.js was found at build time (the report then has its 3D view).
bool report_has_3d_view();

// The colour of a scaled Jacobian on the report's scale, as "#rrggbb" (also used by the page).
std::string quality_colour(double scaled_jacobian);

}  // namespace geode::cli
