// `geode graft TRUNK_MESH BRANCH_CAD -o OUT`: grafts the branch (a prism over one planar face lying
// on the trunk's boundary, e.g. a cylinder boss on a swept plate) onto an existing hex mesh by
// pillowing a shrink set under its footprint and sweeping the branch from the new quads
// (mesher/grid/graft.h). Reports how many trunk hexes changed. Exits 3 when a hex is invalid (no
// mesh written unless --allow-invalid) or a check fails.
#include <CLI/CLI.hpp>
#include <iostream>

#include "cli/command.h"
#include "cli/finish_mesh.h"
#include "cli/load.h"
#include "cli/summary.h"
#include "geometry/cad_model.h"
#include "io/mesh_io.h"
#include "mesher/core/quality.h"
#include "mesher/core/validate.h"
#include "mesher/grid/graft.h"

namespace geode::cli {
namespace {

struct GraftArgs {
  std::string trunk, branch, output, json;
  int shrink_layers = 1, branch_layers = 0, volume = 0;
  bool allow_invalid = false;
};

nlohmann::json graft_json(const GraftReport& r) {
  return {{"trunk_hexes", r.trunk_hexes}, {"footprint_face", r.footprint_face},
          {"target_face", r.target_face}, {"seed_quads", r.seed_quads},
          {"shrink_hexes", r.shrink_hexes},
          {"pillow_hexes", r.pillow_hexes}, {"footprint_quads", r.footprint_quads},
          {"loop_nodes", r.loop_nodes}, {"branch_layers", r.branch_layers},
          {"branch_hexes", r.branch_hexes}, {"changed_hexes", r.changed_hexes},
          {"changed_fraction", r.trunk_hexes ? double(r.changed_hexes) / r.trunk_hexes : 0.0},
          {"branch_side_distance", r.branch_side_distance},
          {"improve", {{"invalid_before", r.improve.invalid_before},
                       {"invalid_after", r.improve.invalid_after},
                       {"min_sj_before", r.improve.min_sj_before},
                       {"min_sj_after", r.improve.min_sj_after},
                       {"nodes_moved", r.improve.nodes_moved}, {"rounds", r.improve.rounds}}}};
}

// The largest distance of a branch-owned node (vertex, curve or face of the branch CAD) from its
// entity, relative to the branch's bounding-box diagonal.
double owned_distance(const Mesh& m, const CadModel& cad) {
  double worst = 0.0;
  for (Index v = 0; v < m.nodes.size(); ++v) {
    const Owner o = m.nodes.owner(v);
    const Vec3 p = m.nodes.point(v);
    double d = 0.0;
    if (o.dim == OwnerDim::kVertex) d = (cad.vertex_point(o.id) - p).norm();
    else if (o.dim == OwnerDim::kCurve) d = cad.project_to_curve(o.id, p, o.u).distance;
    else if (o.dim == OwnerDim::kSurface) d = cad.project_to_face(o.id, p, std::array<double, 2>{o.u, o.v}).distance;
    worst = std::max(worst, d);
  }
  return worst / cad.bbox().diagonal();
}

int run_graft(const GraftArgs& a) {
  StageClock clock;
  if (mesh_format_of(a.output) == MeshFormat::kUnknown) {
    error_line(a.output + ": unknown output format (use .exo, .e, .vtu, .msh or .inp)");
    return 1;
  }
  Mesh trunk;
  Status s = load_mesh(a.trunk, true, trunk, clock);
  if (!s.ok()) { error_line(s.message); return exit_code(s); }
  CadModel cad;
  ImprintReport ir;
  s = load_cad(a.branch, "error", cad, ir, clock);
  if (!s.ok()) { error_line(s.message); return exit_code(s); }
  clock.start("graft");
  GraftOptions go;
  go.shrink_layers = a.shrink_layers;
  go.branch_layers = a.branch_layers;
  if (a.volume < cad.num_volumes()) go.branch_name = cad.volumes()[a.volume].name;
  Mesh mesh;
  GraftReport gr;
  s = graft_branch(trunk, cad, a.volume, go, mesh, &gr);
  if (s.code == StatusCode::kBadInput || s.code == StatusCode::kInternal || mesh.num_hexes() == 0) {
    error_line(a.trunk + ": " + s.message);
    return exit_code(s);
  }
  clock.start("quality");
  const HexQuality hq = hex_quality(mesh);
  nlohmann::json j = mesh_summary(a.trunk, mesh, &hq, nullptr);
  j["scheme"] = "graft";
  j["graft"] = graft_json(gr);
  j["graft"]["status"] = s.message;
  clock.start("checks");
  const ConformityReport c = check_conformity(mesh);
  const WatertightReport w = check_watertight(mesh);
  const double dist = owned_distance(mesh, cad);
  j["conformity"] = conformity_json(c);
  j["boundary"] = boundary_json(w);
  j["branch_cad_distance"] = {{"max_rel", dist}};
  const bool checks_ok = c.ok() && w.ok() && dist <= 1e-6 && s.code != StatusCode::kFailed;
  FinishArgs fa{a.trunk, a.output, a.json, a.allow_invalid, checks_ok,
                "valid, but a graft, conformity, watertightness or CAD-distance check failed (see the JSON summary): " + s.message};
  return finish_mesh(fa, mesh, hq, j, clock);
}

}  // namespace

void add_graft(CLI::App& app, Runner& run) {
  auto a = std::make_shared<GraftArgs>();
  CLI::App* c = app.add_subcommand("graft", "Graft a branch (a prism on a flat part of the mesh boundary) onto a hex mesh");
  c->add_option("trunk", a->trunk, "Hex mesh to graft onto (.exo, .e, .vtu, .msh, .inp)")->required();
  c->add_option("branch", a->branch, "CAD file of the branch (.step/.stp, .iges/.igs, .brep)")->required();
  c->add_option("-o,--output", a->output, "Output mesh (.exo, .e, .vtu, .msh, .inp)")->required();
  c->add_option("--volume", a->volume, "Volume of the branch CAD to graft (default 0)")->check(CLI::NonNegativeNumber);
  c->add_option("--shrink-layers", a->shrink_layers, "Trunk hex layers under the footprint in the shrink set (default 1)")
      ->check(CLI::Range(1, 16));
  c->add_option("--branch-layers", a->branch_layers, "Hex layers of the branch (default: height / footprint edge)")
      ->check(CLI::NonNegativeNumber);
  c->add_flag("--allow-invalid", a->allow_invalid, "Write the mesh even with invalid hexes (exit 3)");
  c->add_option("--json", a->json, "Write the JSON summary to FILE, or - for stdout");
  c->callback([a, &run] { run = [a] { return run_graft(*a); }; });
}

}  // namespace geode::cli
