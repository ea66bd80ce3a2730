// R-adaptivity on the command line: the mesh is cut by a plane or CAD faces (two sheets capture
// the surface) and the sheets at the cut are diced so N more lie on each side.
#include "cli/refine_around.h"

#include <iostream>
#include <memory>

#include "cli/command.h"
#include "cli/sheet_input.h"
#include "cli/summary.h"
#include "io/mesh_io.h"
#include "mesher/core/quality.h"
#include "mesher/core/validate.h"
#include "mesher/grid/adapt.h"

namespace geode::cli {
namespace {

nlohmann::json around_json(const RefineAroundArgs& a, const AdaptReport& r, const Mesh& in) {
  const CutReport& c = r.cut;
  return {{"input", a.mesh}, {"input_hexes", in.num_hexes()}, {"around", a.around},
          {"sheets_each_side", a.sheets}, {"shrink_hexes", c.shrink_hexes},
          {"cut_quads", c.cut_quads}, {"cut_nodes", c.cut_nodes},
          {"boundary_cut_nodes", c.boundary_cut_nodes}, {"raised_nodes", c.raised_nodes},
          {"projection_failures", c.projection_failures},
          {"max_surface_distance", c.max_surface_distance}, {"sheets_diced", r.sheets_diced},
          {"improve", {{"invalid_before", c.improve.invalid_before},
                       {"invalid_after", c.improve.invalid_after},
                       {"min_sj_before", c.improve.min_sj_before},
                       {"min_sj_after", c.improve.min_sj_after},
                       {"nodes_moved", c.improve.nodes_moved}, {"rounds", c.improve.rounds}}}};
}

}  // namespace

int run_refine_around(const RefineAroundArgs& a) {
  StageClock clock;
  Context ctx;
  ctx.threads = a.threads;
  std::string kind;
  std::vector<double> v;
  if (a.around.find(':') == std::string::npos) {
    error_line("--around " + a.around + ": expected KIND:...");
    return 1;
  }
  Status s = parse_spec("--around", a.around, kind, v);
  if (!s.ok()) { error_line(s.message); return 1; }
  if (!((kind == "plane" && v.size() == 6) || (kind == "face" && !v.empty()))) {
    error_line("--around " + a.around + ": expected plane:px,py,pz,nx,ny,nz or face:ID,...");
    return 1;
  }
  if (kind == "plane" && Vec3(v[3], v[4], v[5]).norm() <= 0) {
    error_line("--around " + a.around + ": the plane normal is zero");
    return 1;
  }
  if (kind == "face" && a.cad.empty()) { error_line("--around face:... needs --cad"); return 1; }
  SheetInput in;
  s = load_sheet_input(a.mesh, a.cad, clock, ctx, in);
  if (!s.ok()) { error_line(s.message); return exit_code(s); }
  const CadQuery* base = in.has_cad ? &in.cad : nullptr;
  std::unique_ptr<CadQuery> plane_cad;
  std::unique_ptr<CutSurface> surface;
  const CadQuery* cad = base;
  if (kind == "plane") {
    const Vec3 o(v[0], v[1], v[2]), n(v[3], v[4], v[5]);
    plane_cad = plane_cad_query(base, o, n);
    cad = plane_cad.get();
    surface = std::make_unique<PlaneSurface>(o, n, plane_cad->num_faces() - 1);
  } else {
    std::vector<Index> faces;
    for (double f : v) {
      if (f < 0 || f >= in.cad.num_faces() || f != static_cast<Index>(f)) {
        error_line("--around " + a.around + ": no CAD face " + std::to_string(f));
        return 2;
      }
      faces.push_back(static_cast<Index>(f));
    }
    surface = std::make_unique<CadFacesSurface>(in.cad, faces);
  }
  clock.start("refine_around");
  AdaptOptions opt;
  opt.sheets = a.sheets;
  Mesh out;
  AdaptReport rep;
  s = refine_around(in.mesh, *surface, cad, opt, out, &rep, ctx);
  if (s.code == StatusCode::kBadInput || s.code == StatusCode::kInternal || out.num_hexes() == 0) {
    error_line(a.mesh + ": " + s.message);
    return exit_code(s);
  }
  clock.start("quality");
  const HexQuality hq = hex_quality(out, ctx);
  const ConformityReport conf = check_conformity(out, {}, ctx);
  clock.start("write");
  const Status ws = write_mesh(a.output, out);
  if (!ws.ok()) { error_line(ws.message); return exit_code(ws); }
  clock.stop();
  nlohmann::json j = mesh_summary(a.output, out, &hq, nullptr);
  j["refine_around"] = around_json(a, rep, in.mesh);
  j["conformity"] = {{"ok", conf.ok()}, {"interior_faces", conf.interior_faces},
                     {"boundary_faces", conf.boundary_faces},
                     {"nonmanifold_faces", conf.nonmanifold_faces}};
  if (in.has_cad) j["association"] = in.association;
  add_resources(j, clock);
  if (a.json != "-") std::cerr << summary_text(j);
  if (!emit_json(j, a.json)) return 4;
  if (report_invalid(a.output, hq) || !conf.ok()) {
    if (!conf.ok()) error_line(a.output + ": the refined mesh is not conformal");
    return 3;
  }
  return 0;
}

}  // namespace geode::cli
