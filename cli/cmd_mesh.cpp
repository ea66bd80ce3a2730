// `geode mesh INPUT -o OUT`: the whole pipeline, CAD to all-hex mesh. The options below are the
// interface; the volume schemes are filled in by the Geode (issue 5) and toolbox (issue 6) work.
// Until a scheme exists the command reads and checks the input (exit 2 on bad input, the overlap
// policy applied) and then stops with exit 3 saying which stage is missing. It never writes a
// partial or placeholder mesh.
#include <CLI/CLI.hpp>

#include "cli/command.h"
#include "cli/load.h"
#include "cli/summary.h"
#include "geometry/cad_model.h"
#include "io/mesh_io.h"

namespace geode::cli {
namespace {

struct MeshArgs {
  std::string input, output, json, scheme = "auto", overlap = "error", config, dump_stage;
  double size = 0.0;
  long hexes = 0;
  int plaster = 0;
  int threads = 1;
  bool allow_invalid = false;
};

int run_mesh(const MeshArgs& a) {
  StageClock clock;
  if (mesh_format_of(a.output) == MeshFormat::kUnknown) {
    error_line(a.output + ": unknown output format (use .exo, .e, .vtu, .msh or .inp)");
    return 1;
  }
  CadModel cad;
  ImprintReport report;
  Status s = load_cad(a.input, a.overlap, cad, report, clock);
  if (!s.ok()) { error_line(s.message); return exit_code(s); }
  error_line(a.input + ": volume meshing (scheme '" + a.scheme +
             "') is not implemented yet; no mesh written");
  return 3;
}

}  // namespace

void add_mesh(CLI::App& app, Runner& run) {
  auto a = std::make_shared<MeshArgs>();
  CLI::App* c = app.add_subcommand("mesh", "Mesh a CAD model (STEP, IGES, BREP) with all hexes");
  c->add_option("input", a->input, "CAD file (.step/.stp, .iges/.igs, .brep)")->required();
  c->add_option("-o,--output", a->output, "Mesh file; format from the extension: .exo/.e, .vtu, "
                ".msh (Gmsh 4.1), .inp (Abaqus)")->required();
  auto* size = c->add_option("--size", a->size, "Target element size H (model units)")
                   ->check(CLI::PositiveNumber);
  c->add_option("--hexes", a->hexes, "Target number of hexes of the final mesh (within 25%)")
      ->check(CLI::PositiveNumber)->excludes(size);
  c->add_option("--scheme", a->scheme, "auto (route each volume to map, sweep or geode), map, "
                "sweep or geode")->check(CLI::IsMember({"auto", "map", "sweep", "geode"}));
  c->add_option("--plaster", a->plaster, "Geode: hex layers plastered inward before the "
                "necklace (default 0)")->check(CLI::NonNegativeNumber);
  c->add_option("--overlap", a->overlap, "Overlapping solids: error (default, exit 2 naming the "
                "pairs), subtract, keep")->check(CLI::IsMember({"error", "subtract", "keep"}));
  c->add_option("--config", a->config, "TOML file with per-volume scheme, size, source/target "
                "faces and interval counts")->check(CLI::ExistingFile);
  c->add_option("--threads", a->threads, "Worker threads (output is identical for any count)")
      ->check(CLI::PositiveNumber);
  c->add_option("--json", a->json, "Write the JSON summary to FILE, or - for stdout");
  c->add_option("--dump-stage", a->dump_stage, "Write the named stage's result as VTU "
                "(surface, necklace, tets, diced, smoothed)");
  c->add_flag("--allow-invalid", a->allow_invalid, "Write the mesh even if some hex is invalid "
              "(still exits 3)");
  c->callback([a, &run] { run = [a] { return run_mesh(*a); }; });
}

}  // namespace geode::cli
