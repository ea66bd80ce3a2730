// `geode fix-boundary MESH -o OUT [--cad CAD]`: pillows the boundary of a hex mesh
// (mesher/sheet/fix_boundary.h) when some hex has two or more faces on one CAD face or two
// boundary faces at a bad dihedral angle, and reports the counts before and after. Exits 3 (after
// writing) when a hex of the result is invalid by the exact test.
#include <CLI/CLI.hpp>
#include <iostream>

#include "cli/command.h"
#include "cli/sheet_input.h"
#include "io/mesh_io.h"
#include "mesher/core/quality.h"
#include "mesher/sheet/fix_boundary.h"

namespace geode::cli {
namespace {

struct FixArgs {
  std::string mesh, output, cad, json;
  double relative_height = 0.3, min_dihedral = 30, max_dihedral = 150;
  bool only_defect_faces = false;
  int threads = 1;
  bool no_improve = false;
};

nlohmann::json defects_json(const BoundaryDefects& d) {
  return {{"same_face_hexes", d.same_face_hexes}, {"bad_dihedral_hexes", d.bad_dihedral_hexes},
          {"bad_dihedral_edges", d.bad_dihedral_edges}, {"hexes", d.hexes.size()},
          {"unknown_face_quads", d.unknown_face_quads}, {"faces", d.faces}};
}

int run_fix(const FixArgs& a) {
  StageClock clock;
  Context ctx;
  ctx.threads = a.threads;
  SheetInput in;
  Status s = load_sheet_input(a.mesh, a.cad, clock, ctx, in);
  if (!s.ok()) { error_line(s.message); return exit_code(s); }
  clock.start("quality_before");
  const HexQuality before = hex_quality(in.mesh, ctx);
  clock.start("fix_boundary");
  FixBoundaryOptions o;
  o.layer.relative_height = a.relative_height;
  o.defects.min_dihedral = a.min_dihedral;
  o.defects.max_dihedral = a.max_dihedral;
  o.only_defect_faces = a.only_defect_faces;
  Mesh out;
  FixBoundaryReport r;
  s = fix_boundary(in.mesh, in.has_cad ? &in.cad : nullptr, o, out, &r, ctx);
  if (!s.ok()) { error_line(a.mesh + ": " + s.message); return exit_code(s); }
  nlohmann::json improved;
  if (!a.no_improve) {
    clock.start("improve");
    improved = improve_invalid(out, in.has_cad ? &in.cad : nullptr, kNone, ctx);
  }
  clock.start("quality");
  const HexQuality hq = hex_quality(out, ctx);
  clock.start("write");
  s = write_mesh(a.output, out);
  if (!s.ok()) { error_line(s.message); return exit_code(s); }
  clock.stop();
  nlohmann::json j = mesh_summary(a.output, out, &hq, nullptr);
  j["fix_boundary"] = {{"input", a.mesh}, {"input_hexes", in.mesh.num_hexes()},
                       {"input_invalid", before.invalid}, {"input_min_sj", before.sj.min},
                       {"changed", r.changed}, {"before", defects_json(r.before)},
                       {"after", defects_json(r.after)},
                       {"pillow_quads", r.layers.pillow_quads},
                       {"new_hexes", r.layers.new_hexes}, {"new_nodes", r.layers.new_nodes}};
  if (in.has_cad) j["association"] = in.association;
  if (!improved.is_null()) j["improve"] = improved;
  add_resources(j, clock);
  if (a.json != "-") std::cerr << summary_text(j);
  if (!emit_json(j, a.json)) return 4;
  return report_invalid(a.output, hq) ? 3 : 0;
}

}  // namespace

void add_fix_boundary(CLI::App& app, Runner& run) {
  auto a = std::make_shared<FixArgs>();
  CLI::App* c = app.add_subcommand("fix-boundary", "Pillow the boundary of a hex mesh to remove "
                                   "hexes with two faces on one CAD face or bad boundary angles");
  c->add_option("mesh", a->mesh, "Mesh file (.exo/.e, .vtu, .msh, .inp)")->required();
  c->add_option("-o,--output", a->output, "Output mesh file")->required();
  c->add_option("--cad", a->cad, "CAD file the mesh was made from: boundary nodes are associated "
                "with its faces, curves and vertices, new nodes projected onto it");
  c->add_option("--height", a->relative_height, "Pillow depth as a fraction of the shortest "
                "inward edge at each node (default 0.3)")->check(CLI::Range(0.01, 0.9));
  c->add_option("--min-dihedral", a->min_dihedral, "Bad below this interior angle, degrees");
  c->add_option("--max-dihedral", a->max_dihedral, "Bad above this interior angle, degrees");
  c->add_flag("--only-defect-faces", a->only_defect_faces, "Pillow only the CAD faces that carry "
              "a defect (default: the whole boundary)");
  c->add_flag("--no-improve", a->no_improve, "Do not run improve_hex_mesh on invalid hexes");
  c->add_option("--threads", a->threads, "Worker threads")->check(CLI::PositiveNumber);
  c->add_option("--json", a->json, "Write the JSON summary to FILE, or - for stdout");
  c->callback([a, &run] { run = [a] { return run_fix(*a); }; });
}

}  // namespace geode::cli
