// `geode sheets MESH [--json FILE|-]`: the dual sheets of any all-hex mesh (mesher/sheet/dual.h):
// how many, their sizes, the self-intersecting and self-touching ones, and the boundary chords.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>

#include "cli/command.h"
#include "cli/load.h"
#include "cli/summary.h"
#include "io/mesh_io.h"
#include "mesher/core/topology.h"
#include "mesher/sheet/dual.h"

namespace geode::cli {
namespace {

struct SheetsArgs {
  std::string mesh, json;
  int threads = 1;
};

nlohmann::json sheets_json(const SheetSet& s, const std::vector<Index>& si,
                           const std::vector<Index>& st) {
  nlohmann::json list = nlohmann::json::array();
  std::vector<Index> hex_counts;
  for (Index i = 0; i < s.num_sheets(); ++i) {
    const Index h = static_cast<Index>(s.hexes(i).size());
    hex_counts.push_back(h);
    list.push_back({{"id", i}, {"hexes", h}, {"crossings", s.size(i)},
                    {"first_hex", s.elements[s.offsets[i]] / 3},
                    {"first_direction", s.elements[s.offsets[i]] % 3}});
  }
  nlohmann::json j = {{"count", s.num_sheets()}, {"self_intersecting", si},
                      {"self_touching", st}, {"list", list}};
  if (!hex_counts.empty()) {
    double mean = 0;
    for (Index h : hex_counts) mean += h;
    j["hexes_per_sheet"] = {{"min", *std::min_element(hex_counts.begin(), hex_counts.end())},
                            {"max", *std::max_element(hex_counts.begin(), hex_counts.end())},
                            {"mean", mean / hex_counts.size()}};
  }
  return j;
}

int run_sheets(const SheetsArgs& a) {
  StageClock clock;
  Context ctx;
  ctx.threads = a.threads;
  Mesh mesh;
  Status s = load_mesh(a.mesh, true, mesh, clock);
  if (!s.ok()) { error_line(s.message); return exit_code(s); }
  clock.start("topology");
  const EdgeTopology edges = build_edges(mesh.hexes, ctx);
  const FaceTopology faces = build_faces(mesh.hexes, ctx);
  clock.start("sheets");
  const SheetSet sheets = extract_sheets(mesh, edges);
  const std::vector<Index> si = self_intersecting_sheets(sheets);
  const std::vector<Index> st = self_touching_sheets(sheets, faces);
  const ChordSet chords = extract_boundary_chords(mesh, faces, edges);
  clock.stop();
  nlohmann::json j = mesh_summary(a.mesh, mesh, nullptr, nullptr);
  j["sheets"] = sheets_json(sheets, si, st);
  j["chords"] = {{"count", chords.num_chords()}, {"boundary_quads", chords.boundary.quads.size()}};
  add_resources(j, clock);
  if (a.json != "-")
    std::cerr << a.mesh << ": " << mesh.num_hexes() << " hexes, " << sheets.num_sheets()
              << " sheets (" << si.size() << " self-intersecting, " << st.size()
              << " self-touching), " << chords.num_chords() << " boundary chords\n";
  return emit_json(j, a.json) ? 0 : 4;
}

}  // namespace

void add_sheets(CLI::App& app, Runner& run) {
  auto a = std::make_shared<SheetsArgs>();
  CLI::App* c = app.add_subcommand("sheets", "List the dual sheets of a hex mesh: count, sizes, "
                                   "self-intersecting and self-touching sheets, boundary chords");
  c->add_option("mesh", a->mesh, "Mesh file (.exo/.e, .vtu, .msh, .inp)")->required();
  c->add_option("--threads", a->threads, "Worker threads")->check(CLI::PositiveNumber);
  c->add_option("--json", a->json, "Write the JSON summary to FILE, or - for stdout");
  c->callback([a, &run] { run = [a] { return run_sheets(*a); }; });
}

}  // namespace geode::cli
