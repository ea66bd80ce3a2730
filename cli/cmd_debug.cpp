// `geode debug template [--diagonal 0|1] [-o FILE] [--json FILE|-] [--optimize]`: writes the Geode
// transition template (template.h) in the unit cube with each hex's scaled Jacobian, and its
// checks. --optimize re-derives the embedding from the barycentric start (template_embedding.h)
// instead of using the recorded one. Exit 0 when every check of issue 4 holds, 3 otherwise.
#include <CLI/CLI.hpp>
#include <memory>

#include "cli/command.h"
#include "io/mesh_io.h"
#include "mesher/core/quality.h"
#include "mesher/volume/geode/template.h"
#include "mesher/volume/geode/template_embedding.h"

namespace geode::cli {
namespace {

struct TemplateArgs {
  int diagonal = 0;
  bool optimize = false;
  std::string output, json;
};

int run_template(const TemplateArgs& a) {
  CanonicalTemplate t = transition_template(a.diagonal);
  nlohmann::json opt_json = nullptr;
  if (a.optimize) {
    const std::vector<Vec3> boundary =
        transition_template_boundary(0, SidePattern::kBottomFan).nodes;
    const int inner = static_cast<int>(t.points.size() - boundary.size());
    const EmbeddingResult r = optimize_template_embedding(boundary, t.hexes, inner);
    t.points = turn_to_diagonal(r.points, a.diagonal);
    opt_json = {{"min_sj_start", r.min_sj_start}, {"min_sj", r.min_sj},
                {"iterations", r.iterations}, {"shortest_edge", r.shortest_edge},
                {"side", {r.side[0], r.side[1], r.side[2]}}};
  }
  Mesh m;
  for (const Vec3& p : t.points) m.nodes.add(p);
  for (const auto& h : t.hexes) {
    m.hexes.push_back({h[0], h[1], h[2], h[3], h[4], h[5], h[6], h[7]});
    m.hex_block.push_back(0);
  }
  Block block;
  block.id = 1;
  block.name = "transition_template";
  block.scheme = "template";
  m.blocks.push_back(block);
  const HexQuality q = hex_quality(m);
  const TemplateReport rep = check_transition_template(t.points, t.hexes, a.diagonal);
  if (!a.output.empty()) {
    WriteOptions wo;
    wo.cell_quality = q.scaled_jacobian;
    const Status s = write_mesh(a.output, m, wo);
    if (!s.ok()) {
      error_line(s.message);
      return exit_code(s);
    }
  }
  nlohmann::json j = {{"command", "debug template"},
                      {"diagonal", a.diagonal},
                      {"hexes", rep.hexes},
                      {"nodes", rep.nodes},
                      {"boundary_nodes", rep.boundary_nodes},
                      {"interior_nodes", rep.interior_nodes},
                      {"edges", rep.edges},
                      {"faces", rep.faces},
                      {"boundary_faces", rep.boundary_faces},
                      {"volume", rep.volume},
                      {"all_valid_exact", rep.all_valid_exact},
                      {"scaled_jacobian", {{"min", q.sj.min}, {"mean", q.sj.mean}}},
                      {"checks_passed", rep.ok()},
                      {"problem", rep.problem},
                      {"optimization", opt_json}};
  if (!emit_json(j, a.json)) return 4;
  if (!rep.ok()) {
    error_line("transition template check failed: " + rep.problem);
    return 3;
  }
  return 0;
}

}  // namespace

void add_debug(CLI::App& app, Runner& run) {
  CLI::App* d = app.add_subcommand("debug", "Debugging aids for the meshing stages");
  d->require_subcommand(1);
  auto a = std::make_shared<TemplateArgs>();
  CLI::App* t = d->add_subcommand("template", "The Geode transition template (issue 4)");
  t->add_option("--diagonal", a->diagonal, "Top-face diagonal: 0 (corners 4-6) or 1 (5-7)")
      ->check(CLI::Range(0, 1));
  t->add_flag("--optimize", a->optimize, "Re-derive the embedding from the barycentric start "
              "instead of using the recorded one");
  t->add_option("-o,--output", a->output, "Mesh file to write (.vtu, .exo, .msh, .inp)");
  t->add_option("--json", a->json, "Write the JSON summary to FILE, or - for stdout");
  t->callback([a, &run] { run = [a] { return run_template(*a); }; });
}

}  // namespace geode::cli
