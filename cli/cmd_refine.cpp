// `geode refine MESH -o OUT --dice N [--sheets ID,...]`: dices the chosen dual sheets (all by
// default) of any all-hex mesh into N copies (mesher/sheet/dice.h) and writes the result with the
// quality summary. Exits 3 (after writing) when a hex of the result is invalid by the exact test.
#include <CLI/CLI.hpp>
#include <iostream>

#include "cli/command.h"
#include "cli/load.h"
#include "cli/summary.h"
#include "io/mesh_io.h"
#include "mesher/core/quality.h"
#include "mesher/sheet/dice.h"

namespace geode::cli {
namespace {

struct RefineArgs {
  std::string mesh, output, json;
  int dice = 0;
  std::vector<Index> sheets;
  int threads = 1;
};

int run_refine(const RefineArgs& a) {
  StageClock clock;
  Context ctx;
  ctx.threads = a.threads;
  Mesh mesh;
  Status s = load_mesh(a.mesh, true, mesh, clock);
  if (!s.ok()) { error_line(s.message); return exit_code(s); }
  clock.start("topology");
  const DiceTopology topo = build_dice_topology(mesh, ctx);
  clock.start("dice");
  DiceOptions o;
  o.copies = a.dice;
  o.sheets = a.sheets;
  Mesh out;
  DiceReport report;
  s = dice(mesh, topo, o, nullptr, out, ctx, &report);
  if (!s.ok()) { error_line(a.mesh + ": " + s.message); return exit_code(s); }
  clock.start("quality");
  const HexQuality hq = hex_quality(out, ctx);
  clock.start("write");
  s = write_mesh(a.output, out);
  if (!s.ok()) { error_line(s.message); return exit_code(s); }
  clock.stop();
  nlohmann::json j = mesh_summary(a.output, out, &hq, nullptr);
  j["refine"] = {{"input", a.mesh}, {"input_hexes", mesh.num_hexes()},
                 {"input_nodes", mesh.nodes.size()}, {"dice", a.dice},
                 {"sheets_total", topo.sheets.num_sheets()},
                 {"sheets_diced", a.sheets.empty() ? topo.sheets.num_sheets()
                                                   : static_cast<Index>(a.sheets.size())},
                 {"new_edge_nodes", report.new_edge_nodes},
                 {"new_face_nodes", report.new_face_nodes},
                 {"new_hex_nodes", report.new_hex_nodes}};
  add_resources(j, clock);
  if (a.json != "-") std::cerr << summary_text(j);
  if (!emit_json(j, a.json)) return 4;
  if (hq.inverted > 0 || hq.invalid > 0) {
    error_line(a.output + ": the refined mesh has " + std::to_string(hq.inverted) +
               " inverted and " + std::to_string(hq.invalid) + " invalid hexes");
    return 3;
  }
  return 0;
}

}  // namespace

void add_refine(CLI::App& app, Runner& run) {
  auto a = std::make_shared<RefineArgs>();
  CLI::App* c = app.add_subcommand("refine", "Refine a hex mesh by dicing its dual sheets");
  c->add_option("mesh", a->mesh, "Mesh file (.exo/.e, .vtu, .msh, .inp)")->required();
  c->add_option("-o,--output", a->output, "Output mesh file (format from the extension)")->required();
  c->add_option("--dice", a->dice, "Split each chosen sheet into N copies (all sheets by N: N^3 "
                "times the hexes)")->required()->check(CLI::Range(1, 64));
  c->add_option("--sheets", a->sheets, "Sheet ids to dice, comma separated (as `geode sheets` "
                "lists them); default all")->delimiter(',');
  c->add_option("--threads", a->threads, "Worker threads")->check(CLI::PositiveNumber);
  c->add_option("--json", a->json, "Write the JSON summary to FILE, or - for stdout");
  c->callback([a, &run] { run = [a] { return run_refine(*a); }; });
}

}  // namespace geode::cli
