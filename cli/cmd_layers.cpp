// `geode layers MESH -o OUT --faces IDS --count N --first-height H --ratio R [--cad CAD]`:
// N graded boundary layers at the chosen CAD faces, inserted as a pillowed sheet diced into N
// (mesher/sheet/layers.h). The summary reports the measured first-layer thickness. Exits 3 (after
// writing) when a hex of the result is invalid by the exact test.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>

#include "cli/command.h"
#include "cli/sheet_input.h"
#include "io/mesh_io.h"
#include "mesher/core/quality.h"
#include "mesher/sheet/layers.h"

namespace geode::cli {
namespace {

struct LayersArgs {
  std::string mesh, output, cad, json, face_type;
  std::vector<Index> faces;
  int count = 1;
  double first_height = 0, ratio = 1.0, min_sj = 0.1, room_reach = MakeRoomOptions{}.reach;
  int threads = 1;
  bool no_improve = false;
};

// The chosen faces: --faces, plus with --cad every face of --face-type.
Status chosen_faces(const LayersArgs& a, const SheetInput& in, std::vector<Index>& faces) {
  faces = a.faces;
  if (!a.face_type.empty()) {
    if (!in.has_cad) return Status::BadInput("--face-type needs --cad");
    for (Index f = 0; f < in.cad.num_faces(); ++f)
      if (a.face_type == to_string(in.cad.faces()[f].type)) faces.push_back(f);
  }
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  if (faces.empty()) return Status::BadInput("no face chosen (--faces or --face-type)");
  return Status::Ok();
}

int run_layers(const LayersArgs& a) {
  StageClock clock;
  Context ctx;
  ctx.threads = a.threads;
  SheetInput in;
  Status s = load_sheet_input(a.mesh, a.cad, clock, ctx, in);
  if (!s.ok()) { error_line(s.message); return exit_code(s); }
  std::vector<Index> faces;
  s = chosen_faces(a, in, faces);
  if (!s.ok()) { error_line(s.message); return exit_code(s); }
  clock.start("layers");
  const std::vector<HexSide> sides = boundary_sides_on_faces(in.mesh, faces);
  if (sides.empty()) { error_line(a.mesh + ": no boundary quad lies on the chosen faces"); return 2; }
  LayerOptions o;
  o.count = a.count;
  o.first_height = a.first_height;
  o.ratio = a.ratio;
  o.improve = !a.no_improve;
  o.improve_min_sj = a.min_sj;
  o.room.reach = a.room_reach;
  Mesh out;
  LayerReport r;
  s = insert_layers(in.mesh, sides, o, in.has_cad ? &in.cad : nullptr, out, &r, ctx);
  if (!s.ok()) { error_line(a.mesh + ": " + s.message); return exit_code(s); }
  nlohmann::json improved;
  if (!a.no_improve) {
    clock.start("improve");
    improved = improve_invalid(out, in.has_cad ? &in.cad : nullptr, in.mesh.nodes.size(), ctx);
  }
  clock.start("quality");
  const HexQuality hq = hex_quality(out, ctx);
  clock.start("write");
  s = write_mesh(a.output, out);
  if (!s.ok()) { error_line(s.message); return exit_code(s); }
  clock.stop();
  nlohmann::json j = mesh_summary(a.output, out, &hq, nullptr);
  const double h = a.first_height;
  j["layers"] = {{"input", a.mesh}, {"input_hexes", in.mesh.num_hexes()}, {"faces", faces},
                 {"count", a.count}, {"first_height", h}, {"ratio", a.ratio},
                 {"pillow_quads", r.pillow_quads}, {"new_hexes", r.new_hexes},
                 {"new_nodes", r.new_nodes}, {"border_nodes", r.border_nodes},
                 {"interface_quads", r.interface_quads},
                 {"projection_failures", r.projection_failures},
                 {"first_layer", {{"min", r.first_min}, {"max", r.first_max}, {"mean", r.first_mean},
                                  {"max_rel_error", std::max(std::abs(r.first_min - h),
                                                             std::abs(r.first_max - h)) / h}}},
                 {"deepest", r.total_max},
                 {"room", {{"reach", r.room.reach}, {"moved", r.room.moved}, {"kept", r.room.kept},
                           {"invalid_before", r.room.invalid_before},
                           {"invalid_after", r.room.invalid_after}}},
                 {"improve_behind", {{"run", r.improved}, {"min_sj_target", a.min_sj},
                                     {"invalid_before", r.invalid_before_improve},
                                     {"invalid_after", r.invalid_after_improve}}}};
  if (in.has_cad) j["association"] = in.association;
  if (!improved.is_null()) j["improve"] = improved;
  add_resources(j, clock);
  if (a.json != "-") std::cerr << summary_text(j);
  if (!emit_json(j, a.json)) return 4;
  return report_invalid(a.output, hq) ? 3 : 0;
}

}  // namespace

void add_layers(CLI::App& app, Runner& run) {
  auto a = std::make_shared<LayersArgs>();
  CLI::App* c = app.add_subcommand("layers", "Insert N graded boundary layers at chosen CAD faces");
  c->add_option("mesh", a->mesh, "Mesh file (.exo/.e, .vtu, .msh, .inp)")->required();
  c->add_option("-o,--output", a->output, "Output mesh file")->required();
  c->add_option("--faces", a->faces, "CAD face ids, comma separated (with --cad: CadModel ids; "
                "without: the face ids the mesh file carries)")->delimiter(',');
  c->add_option("--face-type", a->face_type, "With --cad: also every face of this surface type "
                "(plane, cylinder, cone, ...)");
  c->add_option("--count", a->count, "Number of layers")->required()->check(CLI::Range(1, 100));
  c->add_option("--first-height", a->first_height, "Thickness of the layer at the boundary, model "
                "units")->required()->check(CLI::PositiveNumber);
  c->add_option("--ratio", a->ratio, "Growth ratio of successive layers (default 1)")
      ->check(CLI::PositiveNumber);
  c->add_option("--cad", a->cad, "CAD file the mesh was made from");
  c->add_flag("--no-improve", a->no_improve, "Do not run improve_hex_mesh on invalid hexes");
  c->add_option("--improve-min-sj", a->min_sj, "Behind the layers, improve hexes below this scaled "
                "Jacobian (layer nodes held; default 0.1; 0: untangle only)")->check(CLI::Range(0.0, 0.9));
  c->add_option("--room-reach", a->room_reach, "Behind the layers, the old mesh within this many "
                "times the layers' depth is compressed to make room (make_room.h; default 5, and 3 when that "
                "leaves fewer hexes invalid)")
      ->check(CLI::Range(1.01, 100.0));
  c->add_option("--threads", a->threads, "Worker threads")->check(CLI::PositiveNumber);
  c->add_option("--json", a->json, "Write the JSON summary to FILE, or - for stdout");
  c->callback([a, &run] { run = [a] { return run_layers(*a); }; });
}

}  // namespace geode::cli
