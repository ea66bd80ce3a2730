// `geode debug template [--diagonal 0|1] [--side-pattern top-fan|bottom-fan] -o FILE [--json]`.
// The Geode transition template's 26-hex connectivity is not derived yet (issue 4), so the command
// writes what exists: the template's prescribed boundary (32 nodes, 30 quads on the unit cube) with
// the quads' scaled Jacobians, reports that the filling is missing, and exits 3.
#include <CLI/CLI.hpp>
#include <memory>

#include "cli/command.h"
#include "io/mesh_io.h"
#include "mesher/core/quality.h"
#include "mesher/volume/geode/template.h"

namespace geode::cli {
namespace {

struct TemplateArgs {
  int diagonal = 0;
  std::string pattern = "top-fan";
  std::string output, json;
};

int run_template(const TemplateArgs& a) {
  const SidePattern sp = a.pattern == "bottom-fan" ? SidePattern::kBottomFan : SidePattern::kTopFan;
  const TemplateBoundary b = transition_template_boundary(a.diagonal, sp);
  Mesh m;
  for (const Vec3& p : b.nodes) m.nodes.add(p);
  m.quads = b.quads;
  m.quad_face.assign(b.quads.size(), kNone);
  const QuadQuality qq = quad_quality(m);
  if (!a.output.empty()) {
    WriteOptions wo;
    wo.cell_quality = qq.scaled_jacobian;
    const Status s = write_mesh(a.output, m, wo);
    if (!s.ok()) {
      error_line(s.message);
      return exit_code(s);
    }
  }
  nlohmann::json j = {{"command", "debug template"},
                      {"diagonal", a.diagonal},
                      {"side_pattern", to_string(sp)},
                      {"connectivity_derived", false},
                      {"boundary", {{"nodes", b.nodes.size()}, {"quads", b.quads.size()},
                                    {"quad_min_scaled_jacobian", qq.sj.min}}}};
  if (!emit_json(j, a.json)) return 4;
  error_line("the 26-hex transition template connectivity is not derived yet (issue 4); "
             "wrote its prescribed boundary only");
  return 3;
}

}  // namespace

void add_debug(CLI::App& app, Runner& run) {
  CLI::App* d = app.add_subcommand("debug", "Debugging aids for the meshing stages");
  d->require_subcommand(1);
  auto a = std::make_shared<TemplateArgs>();
  CLI::App* t = d->add_subcommand("template", "The Geode transition template (issue 4)");
  t->add_option("--diagonal", a->diagonal, "Top-face diagonal: 0 (corners 4-6) or 1 (5-7)")
      ->check(CLI::Range(0, 1));
  t->add_option("--side-pattern", a->pattern, "Side pattern: top-fan or bottom-fan")
      ->check(CLI::IsMember({"top-fan", "bottom-fan"}));
  t->add_option("-o,--output", a->output, "Mesh file to write (.vtu, .exo, .msh, .inp)");
  t->add_option("--json", a->json, "Write the JSON summary to FILE, or - for stdout");
  t->callback([a, &run] { run = [a] { return run_template(*a); }; });
}

}  // namespace geode::cli
