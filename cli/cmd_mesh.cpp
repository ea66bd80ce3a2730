// `geode mesh INPUT -o OUT`: the whole pipeline, CAD to all-hex mesh (issues 5 and 6): every
// solid routed to map, sweep or Geode (route_volumes; --scheme forces one) -> ONE surface mesh of
// the model, at twice the target size when a volume is Geode (its template dices the boundary)
// with the sweeps' side faces constrained mapped -> every solid meshed by its scheme and joined
// into one conformal mesh, a block per solid (mesh_assembly) -> local improvement -> exact
// validity, conformity, CAD distance -> write (atomic) and JSON summary.
// Exit 0 ok, 1 usage, 2 bad input, 3 meshing failed or the mesh is invalid (written only with
// --allow-invalid, and still exit 3), 4 internal error. Never a partial or placeholder mesh.
#include <sys/resource.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <thread>

#include "cli/command.h"
#include "cli/load.h"
#include "cli/output_options.h"
#include "cli/retry_policy.h"
#include "cli/summary.h"
#include "geometry/cad_model.h"
#include "io/mesh_io.h"
#include "io/vtu_tets.h"
#include "mesher/core/quality.h"
#include "mesher/core/validate.h"
#include "mesher/surface/mesh_surfaces.h"
#include "mesher/volume/geode/merge_volumes.h"
#include "mesher/volume/geode/mesh_volume_geode.h"
#include "mesher/volume/geode/template.h"
#include "mesher/volume/geode/volume_boundary.h"
#include "mesher/volume/improve.h"
#include "cli/mesh_config.h"
#include "mesher/volume/route/hex_count.h"
#include "mesher/volume/route/mesh_assembly.h"
#include "mesher/volume/route/sweep_constraints.h"

namespace geode::cli {
namespace {

constexpr long kDefaultHexes = 20000;  // when neither --size nor --hexes is given
// The worst mapped quad a surface for Geode keeps (mesh_run_surface); 0.2 elsewhere (mesh_face.h).
constexpr double kGeodeMapMinSj = 0.5;

struct MeshArgs {
  std::string input, output, json, scheme = "auto", overlap = "error", config, dump_stage;
  double size = 0.0;
  long hexes = 0;
  int plaster = 0;
  int threads = 1;
  double tet_timeout = 600.0;
  double necklace_thickness = 1.0;
  double geode_max_angle = 25.0;  // degrees per 2H element of a Geode surface (size_field.h)
  int improve_rounds = 4;
  bool allow_invalid = false;
  OutputOptions out;  // --report, --order, --quiet
};

std::string dump_path(const std::string& output, const std::string& stage) {
  const std::size_t dot = output.find_last_of('.');
  const std::size_t slash = output.find_last_of('/');
  const std::string stem = dot != std::string::npos && (slash == std::string::npos || dot > slash)
                               ? output.substr(0, dot) : output;
  return stem + "." + stage + ".vtu";
}

struct Run {
  MeshConfig config;  // --config
  Mesh surface, mesh;
  SurfaceMeshReport surface_report;
  std::vector<VolumeRoute> routes;
  AssemblyReport assembly;
  Index current = kNone;  // the volume being meshed (for the stage dumps)
  double H = 0.0;
  ImproveReport improve;
  Status improve_status;
  bool best_fit_map = true;  // Geode necklace map (necklace_layer.h NecklaceLayerOptions)
};

// Moves what a run made (surface, mesh, reports, size, routes) from `from` into `to`.
void keep_run(Run& from, Run& to) {
  to.surface = std::move(from.surface);
  to.mesh = std::move(from.mesh);
  to.surface_report = std::move(from.surface_report);
  to.assembly = std::move(from.assembly);
  to.routes = from.routes;
  to.H = from.H;
  to.improve = from.improve;
  to.improve_status = from.improve_status;
  to.best_fit_map = from.best_fit_map;
}

// The improvement options of `geode mesh` (improve.h), for improve_run and the polish retry.
ImproveOptions mesh_improve_options(const MeshArgs& a) {
  return mesh_improve_defaults(a.improve_rounds);
}

// Local improvement of the mesh (improve.h), once; the report is kept in the run.
void improve_run(const MeshArgs& a, const CadModel& cad, Run& r, const Context& ctx) {
  const ImproveOptions io = mesh_improve_options(a);
  r.improve = {};
  r.improve_status = improve_hex_mesh(r.mesh, &cad, io, r.improve, ctx);
}

// The --hexes search (hex_count.h): N, every run's size and count, whether the mesh kept is
// within 25% of N, whether the count floor was met, and the note when N was not reached.
nlohmann::json hex_count_json(const HexCountSearch& search) {
  nlohmann::json runs = nlohmann::json::array();
  for (const HexCountRun& r : search.runs()) runs.push_back({{"size", r.size}, {"hexes", r.hexes}});
  return {{"target", search.target()}, {"runs", runs}, {"kept_run", search.best()},
          {"within_25_percent", search.within(0.25)}, {"floor", search.at_floor()},
          {"note", search.note()}};
}

// One surface mesh of the model for r's routes (at 2H when a volume is Geode), stage "surface".
Status mesh_run_surface(const MeshArgs& a, const CadModel& cad, double H, StageClock& clock,
                        const Context& ctx, Run& r) {
  r.surface = {};
  r.surface_report = {};
  clock.start("surface");
  SurfaceMeshOptions so;
  const double factor = surface_size_factor(r.routes);
  so.size.size = factor * H;
  // A cone apex gets a 4-quad fan on a surface for Geode (apex_cap.h): paving's valence-2 apex
  // left the necklace invalid there (cone.brep, cone_ideas.igs).
  so.apex_fan = factor > 1.0;
  // Curvature on a surface for Geode: its 2H elements are diced in two, and the diced nodes are
  // projected onto the CAD, so the final boundary facets span half of this angle.
  if (factor > 1.0) so.size.max_angle_deg = so.interval_build.max_angle_deg = a.geode_max_angle;
  // A 2H quad is the bottom of a necklace hex, and the transition template in a sheared host is
  // poor: a face whose map stays below kGeodeMapMinSj is paved (mesh_face.h map_min_sj; the map is
  // kept if paving does worse). square_duct.brep's third-leg faces 8 and 10 (parallelograms with
  // a 31-degree corner) mapped at 0.34-0.39 gave 1,629 hexes below 0.2 away from its 31-degree
  // edge; paved, none (README Geode row). Per face: a face of a map or sweep volume keeps 0.2, as
  // on a toolbox-only model (a map volume's faces must map).
  if (factor > 1.0)
    so.face_map_min_sj = face_map_min_sj(cad, r.routes, kGeodeMapMinSj, so.face.map_min_sj);
  // Proximity (size_field.h: a wall gets min_across elements across) stays at its default (2) on a
  // surface made at 2H, although it is diced 2 x 2 into the final mesh (4 hexes across a wall).
  // Geode's necklace is offset about one quad inward from every boundary quad (necklace_layer.h),
  // so with one 2H quad across a wall the fronts from both sides overlap by a whole quad and the
  // validity rounds must flatten them. Halving it (61b1f95) measured: boxes8 --scheme geode
  // --hexes 15000 exit 3 (4 invalid hexes, 15,336; 2 across: valid, 15,092, min 0.215) and at 8000
  // min 0.136 (6,460; 2 across: min 0.231 at the 14,944-hex floor, reported). The cost is the count
  // floor of thin Geode walls: the sample assembly with its base plate by Geode (now forced only by a
  // config; auto multisweeps it) made ~39,500 hexes below --hexes ~32,000.
  so.extra_constraints = [&](IntervalProblem& pb) {
    add_sweep_constraints(cad, r.routes, pb);
    apply_config_intervals(cad, r.config, H, pb);
  };
  Status s = mesh_surfaces(cad, so, r.surface, r.surface_report, ctx);
  if (!s.ok()) return Status::Failed("surface meshing: " + s.message);
  if (a.dump_stage != "surface") return s;
  WriteOptions wo;
  wo.cell_quality = quad_quality(r.surface, cad, ctx).scaled_jacobian;
  return write_mesh(dump_path(a.output, "surface"), r.surface, wo);
}

// One surface mesh of the model (mesh_run_surface), then every volume by its route, joined
// (mesh_assembly.h). Stages on the clock; dumps as asked. With `reuse_surface` r's surface (made at
// this H for these routes: copied from the run a flat_top retry repeats) is kept, not made again
// (surface meshing is deterministic, so the mesh is the same).
Status run_volumes(const MeshArgs& a, const CadModel& cad, const CanonicalTemplate& templ, double H,
                   StageClock& clock, const Context& ctx, Run& r, bool reuse_surface = false) {
  r.mesh = {};
  r.assembly = {};
  r.H = H;
  Status s = reuse_surface ? Status::Ok() : mesh_run_surface(a, cad, H, clock, ctx, r);
  if (!s.ok()) return s;
  AssemblyInput in;
  in.surface = &r.surface;
  in.templ = &templ;
  Status dump_status;
  in.geode_hook.begin = [&](const std::string& st) { clock.start(st); };
  in.geode_hook.done = [&](const std::string& st, const Mesh* m, const TetMeshOutput* t) {
    if (st != a.dump_stage) return;
    const std::string path = dump_path(a.output, st);
    if (m) {
      WriteOptions wo;
      wo.cell_quality = hex_quality(*m, ctx).scaled_jacobian;
      dump_status = write_mesh(path, *m, wo);
    } else if (t && r.current != kNone) {
      dump_status = write_tets_vtu(path, t->points, t->tets,
                                   r.assembly.volumes[r.current].geode.void_points);
    }
  };
  in.volume_begin = [&](Index v) {
    r.current = v;
    clock.start(std::string(to_string(r.routes[v].scheme)));
  };
  in.volume_done = [](AssemblyVolumeReport& v) { v.peak_rss_mb = peak_rss_mb(); };
  for (Index v = 0; v < cad.num_volumes(); ++v) {
    AssemblyVolume av;
    av.name = cad.volumes()[v].name;
    av.faces = cad.volumes()[v].faces;
    for (Index f : av.faces) av.flip.push_back(cad.faces()[f].volumes[0] != v);
    in.volumes.push_back(std::move(av));
  }
  AssemblyOptions ao;
  ao.geode.tet_edge = 2 * H;
  ao.geode.tets.timeout_s = a.tet_timeout;
  ao.geode.necklace.thickness_factor = a.necklace_thickness;
  ao.geode.necklace.best_fit_map = r.best_fit_map;
  ao.merge_tol = 1e-9 * cad.bbox().diagonal();
  ao.parallel = a.dump_stage.empty();  // a stage dump names the volume being meshed
  s = mesh_assembly(cad, r.routes, in, ao, r.mesh, r.assembly, ctx);
  r.current = kNone;
  if (!s.ok()) return s;
  return dump_status;
}

nlohmann::json geode_volume_json(const GeodeVolumeReport& g) {
  const auto& n = g.necklace;
  const auto& as = g.assemble;
  return {{"boundary_quads", g.boundary_quads},
          {"necklace", {{"rounds", n.rounds}, {"shrunk_nodes", n.shrunk_nodes},
                        {"proximity_limited", n.proximity_limited},
                        {"min_thickness_rel", n.min_thickness}, {"max_thickness_rel", n.max_thickness},
                        {"min_scaled_jacobian", n.min_scaled_jacobian}}},
          {"void", {{"points", g.void_points}, {"triangles", g.void_triangles},
                    {"min_angle_deg", g.void_min_angle_deg}, {"mean_edge", g.void_mean_edge}}},
          {"tets", {{"points", g.tet_points}, {"tets", g.tets}}},
          {"hexes", {{"template", as.template_hexes}, {"tet", as.tet_hexes}}},
          {"cad_nodes", as.cad_nodes}, {"projection_failures", as.projection_failures},
          {"max_projection_move", as.max_projection_move}};
}

// Per volume: its route (scheme, why, sweep source and target), hexes, time and peak memory.
nlohmann::json routes_json(const Run& r) {
  nlohmann::json out = nlohmann::json::array();
  for (const AssemblyVolumeReport& v : r.assembly.volumes) {
    nlohmann::json e = {{"volume", v.volume}, {"scheme", to_string(v.route.scheme)},
                        {"reason", v.route.reason}, {"hexes", v.hexes},
                        {"time_s", v.seconds}, {"peak_rss_mb", v.peak_rss_mb}};
    if (v.route.scheme == VolumeScheme::kSweep) {
      e["source_face"] = v.route.source;
      e["target_face"] = v.route.target;
      e["layers"] = v.toolbox.sweep.layers;
      e["along_curves"] = v.route.along_curves;
      if (v.route.revolve) {
        const RevolveSpec& rs = v.route.revolve_spec;
        e["revolve"] = {{"caps", rs.caps}, {"side_faces", v.route.side_faces},
                        {"axis_point", {rs.origin.x(), rs.origin.y(), rs.origin.z()}},
                        {"axis", {rs.axis.x(), rs.axis.y(), rs.axis.z()}},
                        {"section_quads", v.toolbox.sweep.source_quads}};
      }
      if (!v.route.caps.empty())
        e["multisweep"] = {{"caps", v.route.caps},
                           {"sources", v.toolbox.sweep.sources},
                           {"targets", v.toolbox.sweep.targets},
                           {"segments", v.toolbox.sweep.segments},
                           {"pinned", v.toolbox.sweep.pinned},
                           {"imprinted_loops", v.toolbox.sweep.imprinted_loops},
                           {"imprinted_sources", v.toolbox.sweep.imprinted_sources},
                           {"not_imprinted", v.toolbox.sweep.not_imprinted}};
    }
    if (v.route.scheme == VolumeScheme::kMap) e["lattice"] = v.toolbox.map.dims;
    if (v.route.scheme != VolumeScheme::kGeode) {
      e["min_scaled_jacobian"] = v.toolbox.min_sj;
      e["mean_scaled_jacobian"] = v.toolbox.mean_sj;
      e["invalid_from_surface"] = v.toolbox.invalid_from_surface;
    }
    out.push_back(e);
  }
  return out;
}

nlohmann::json checks_json(const CadModel& cad, const Mesh& mesh, const Context& ctx, bool& ok) {
  CadCheckOptions co;
  co.bbox_diagonal = cad.bbox().diagonal();
  const MeshChecks m = check_mesh(mesh, cad, co, {}, ctx);
  const ConformityReport& c = m.conformity;
  const WatertightReport& w = m.watertight;
  const CadCheckReport& d = m.cad;
  ok = c.ok() && w.ok() && d.ok() && d.max_distance <= 1e-6;
  return {{"conformity", {{"ok", c.ok()}, {"nonmanifold_faces", c.nonmanifold_faces},
                          {"orientation_mismatch", c.orientation_mismatch},
                          {"duplicate_nodes", c.duplicate_nodes}, {"unused_nodes", c.unused_nodes},
                          {"duplicate_hexes", c.duplicate_hexes}}},
          {"watertight", {{"ok", w.ok()}, {"boundary_faces", w.faces}, {"open_edges", w.open_edges},
                          {"euler_characteristic", w.euler_characteristic}}},
          {"cad_distance", cad_distance_json(d)}};
}

double children_peak_rss_mb() {
  rusage ru{};
  getrusage(RUSAGE_CHILDREN, &ru);
  return static_cast<double>(ru.ru_maxrss) / 1024.0;
}

bool has_geode(const std::vector<VolumeRoute>& routes) {
  return std::any_of(routes.begin(), routes.end(),
                     [](const VolumeRoute& v) { return v.scheme == VolumeScheme::kGeode; });
}

// What the retry policy reads of an improved run (retry_policy.h); `geode`: some volume is Geode.
RunOutcome outcome_of(const Run& r, bool geode) {
  return {r.H, false, geode, r.improve.invalid_after, r.improve.min_sj_after, r.best_fit_map};
}

// The retry policy's polish (retry_policy.h): r's mesh improved again with the policy's bound as
// the bad-hex bound, so only the hexes below it seed the patches; kept if valid and its minimum
// scaled Jacobian is higher (r.improve then carries the polished minimum and worst hex).
void polish_run(const MeshArgs& a, const CadModel& cad, const RetryPolicyOptions& po,
                const Context& ctx, Run& r, RetryAttempt& at) {
  ImproveOptions io = mesh_improve_options(a);  // improve_run's, but for the bound and rounds
  io.target_min_sj = po.polish_below;
  io.max_rounds = po.polish_rounds;
  Mesh polished = r.mesh;
  ImproveReport rep;
  const Status s = improve_hex_mesh(polished, &cad, io, rep, ctx);
  at.hexes = polished.num_hexes();
  char buf[48];
  std::snprintf(buf, sizeof buf, "min %.4f", rep.min_sj_after);
  at.outcome = rep.invalid_after > 0 ? std::to_string(rep.invalid_after) + " invalid" : buf;
  at.kept = rep.invalid_after == 0 && rep.min_sj_after > r.improve.min_sj_after;
  if (!at.kept) return;
  r.mesh = std::move(polished);
  r.improve.min_sj_after = rep.min_sj_after;
  r.improve.worst_hex = rep.worst_hex;
  r.improve.worst_point = rep.worst_point;
  r.improve.nodes_moved += rep.nodes_moved;
  r.improve.rounds += rep.rounds;
  r.improve_status = s;
}

// improve_run, then while hexes stay invalid the retry policy's strategies (retry_policy.h, its
// loop run_retries), each listed in `attempts`: flat_top meshes the volumes again at the same H
// with the flat-top necklace map; finer meshes them at H / 1.25 (a finer retry that fails or is not
// better than the best so far ends the retries, RetryPolicy::retried). Each strategy
// follows from the last attempt (its H, its map), and the best attempt so far is kept in r: fewer
// invalid hexes, then the higher min SJ (better_attempt); neither map is the better one after
// improvement everywhere (best-fit measured cube_iges_faces.igs 100 k min 0.203 -> 0.300 and
// l_bracket.stp --hexes 30000 exit 3 -> 0, but l_bracket --hexes 20000 exit 0 -> 3), nor is a
// finer run (square_duct.brep --scheme geode --hexes 8000, 003c864, keeping every finer run: 10
// invalid at the first H, 30 after the third finer retry, exit 3). polish works on the kept run,
// which is then the last (valid) one.
// box_sphere_imprint --overlap subtract --hexes 8000 (main 27d4a4c): the search stops at its count
// floor, H 17.4 (9,912 hexes), whose 2H surface has ~3 quads along a cube edge and its Geode box's
// void a 0.25 degree triangle; 2 interior hexes of the box stay invalid after improvement (8 or 16
// rounds the same); H 13.9 is valid.
void improve_with_retries(const MeshArgs& a, const CadModel& cad, const CanonicalTemplate& templ,
                          StageClock& clock, const Context& ctx, RetryPolicy& policy,
                          std::vector<RetryAttempt>& attempts, Run& r) {
  clock.start("smoothed");
  improve_run(a, cad, r, ctx);
  const bool geode = has_geode(r.routes);
  Run spare;        // the last attempt when it was not kept
  Run* last = &r;   // the last attempt: r (kept) or spare
  Run next;         // the retry being made
  RetryRuns runs;
  runs.run = [&](RetryAttempt& at) -> std::optional<RunOutcome> {
    next = Run{};
    next.config = r.config;
    next.routes = r.routes;
    next.best_fit_map = at.strategy != RetryStrategy::kFlatTop;
    if (at.strategy == RetryStrategy::kFlatTop) {  // the same H and routes: the same surface
      next.surface = last->surface;
      next.surface_report = last->surface_report;
    }
    const Status s = run_volumes(a, cad, templ, at.size, clock, ctx, next,
                                 at.strategy == RetryStrategy::kFlatTop);
    if (!s.ok()) {
      at.outcome = "failed: " + s.message;
      return std::nullopt;
    }
    clock.start("smoothed");
    improve_run(a, cad, next, ctx);
    at.hexes = next.mesh.num_hexes();
    return outcome_of(next, geode);
  };
  runs.keep = [&](bool kept) {
    if (kept) {
      keep_run(next, r);
      last = &r;
    } else {
      spare = std::move(next);
      last = &spare;
    }
  };
  runs.polish = [&](RetryAttempt& at) {
    polish_run(a, cad, policy.options(), ctx, r, at);
    return outcome_of(r, geode);
  };
  run_retries(policy, outcome_of(r, geode), runs, attempts);
}

// Quality, checks, write and summary, once the mesh exists and is improved.
int finish(const MeshArgs& a, const CadModel& cad, Run& r, StageClock& clock, const Context& ctx,
           OutputRun& out, nlohmann::json& j) {
  const ImproveReport& ir = r.improve;
  const Status& is = r.improve_status;
  if (a.dump_stage == "smoothed") {
    WriteOptions wo;
    wo.cell_quality = hex_quality(r.mesh, ctx).scaled_jacobian;
    const Status s = write_mesh(dump_path(a.output, "smoothed"), r.mesh, wo);
    if (!s.ok()) { error_line(s.message); return exit_code(s); }
  }
  clock.start("quality");
  const HexQuality hq = hex_quality(r.mesh, ctx);
  const nlohmann::json before = std::move(j);  // keys the caller set (hex_count, retries)
  j = mesh_summary(a.input, r.mesh, &hq, nullptr);
  j.update(before);
  j["scheme"] = a.scheme;
  j["size"] = r.H;
  j["target_hexes"] = a.hexes;
  j["routes"] = routes_json(r);
  nlohmann::json vols = nlohmann::json::array();
  for (const auto& v : r.assembly.volumes)
    if (v.route.scheme == VolumeScheme::kGeode) vols.push_back(geode_volume_json(v.geode));
  j["geode"] = {{"volumes", vols}, {"plaster", 0},
                {"necklace_map", r.best_fit_map ? "best_fit" : "flat_top"},
                {"improve", { {"invalid_before", ir.invalid_before}, {"invalid_after", ir.invalid_after},
                             {"min_sj_before", ir.min_sj_before}, {"min_sj_after", ir.min_sj_after},
                             {"nodes_moved", ir.nodes_moved}, {"rounds", ir.rounds},
                             {"untangle_rounds", ir.untangle_rounds},
                             {"bad_before", ir.bad_before}, {"bad_after", ir.bad_after},
                             {"status", is.message}}}};
  j["volume"] = volume_json(hq.volume, cad);
  clock.start("checks");
  bool checks_ok = true;
  const nlohmann::json checks = checks_json(cad, r.mesh, ctx, checks_ok);
  for (const auto& [k, v] : checks.items()) j[k] = v;
  clock.stop();  // "checks" is the checks alone: the report and the write are stages of their own
  const bool valid = hq.invalid == 0 && hq.inverted == 0;
  // The report also of an invalid mesh (it locates the invalid hexes); it is not a mesh file.
  Status s = out.report(r.mesh, j, &hq.scaled_jacobian, ctx.threads);
  if (!s.ok()) { error_line(s.message); return exit_code(s); }
  if (valid || a.allow_invalid) {
    WriteOptions wo;
    wo.cell_quality = hq.scaled_jacobian;
    s = out.write(a.output, r.mesh, &cad, wo, j, ctx);
    if (!s.ok()) { error_line(s.message); return exit_code(s); }
  }
  clock.stop();
  add_resources(j, clock);
  j["tetgen_child_peak_rss_mb"] = children_peak_rss_mb();
  out.print_end(j);
  if (!emit_json(j, a.json)) return 4;
  if (!valid) {
    Vec3 c = Vec3::Zero();
    for (const Vec3& p : r.mesh.hex_points(hq.worst)) c += p / 8.0;
    error_line(a.input + ": " + std::to_string(hq.invalid) + " invalid hexes (exact test); worst hex " +
               std::to_string(hq.worst) + " (scaled Jacobian " +
               std::to_string(hq.scaled_jacobian[hq.worst]) + ") at (" + std::to_string(c.x()) +
               ", " + std::to_string(c.y()) + ", " + std::to_string(c.z()) + ")" +
               (a.allow_invalid ? "; written anyway (--allow-invalid)" : "; no mesh written"));
    return 3;
  }
  if (!checks_ok) {
    error_line(a.input + ": the mesh is valid but a conformity, watertightness or CAD-distance "
               "check failed (see the JSON summary)");
    return 3;
  }
  return 0;
}

int run_mesh(const MeshArgs& a) {
  StageClock clock;
  if (mesh_format_of(a.output) == MeshFormat::kUnknown) {
    error_line(a.output + ": unknown output format (use .exo, .e, .vtu, .msh or .inp)");
    return 1;
  }
  if (a.plaster > 0) {
    error_line("--plaster " + std::to_string(a.plaster) +
               ": plastering is not implemented yet; use --plaster 0 (the default)");
    return 3;
  }
  Context ctx;
  ctx.threads = a.threads;
  OutputRun out(a.out, clock, ctx);  // progress from here on; --report and --order in finish()
  CadModel cad;
  ImprintReport report;
  Status s = load_cad(a.input, a.overlap, cad, report, clock);
  if (!s.ok()) { error_line(s.message); return exit_code(s); }
  if (cad.num_volumes() == 0) { error_line(a.input + ": no solid to mesh"); return 2; }
  const SchemeRequest request = a.scheme == "map"     ? SchemeRequest::kMap
                               : a.scheme == "sweep" ? SchemeRequest::kSweep
                               : a.scheme == "geode" ? SchemeRequest::kGeode
                                                     : SchemeRequest::kAuto;
  Run r;
  if (!a.config.empty()) {
    s = read_mesh_config(a.config, cad, r.config);
    if (!s.ok()) { error_line(s.message); return 2; }
  }
  s = route_volumes(cad, request, {}, r.routes);
  if (!s.ok()) { error_line(a.input + ": --scheme " + a.scheme + ": " + s.message); return 3; }
  std::vector<bool> forced;
  s = apply_config_routes(cad, r.config, r.routes, forced);
  if (!s.ok()) { error_line(s.message); return 3; }
  const double target = static_cast<double>(a.size > 0 ? 0 : (a.hexes > 0 ? a.hexes : kDefaultHexes));
  auto count_model = [&] {  // hex_count.h: the Geode volumes' area and volume, the others' volume
    HexCountModel m;
    for (Index v = 0; v < cad.num_volumes(); ++v) {
      const CadVolume& cv = cad.volumes()[v];
      if (r.routes[v].scheme != VolumeScheme::kGeode) { m.toolbox_volume += cv.volume; continue; }
      m.geode_volume += cv.volume;
      for (Index f : cv.faces) m.geode_area += cad.faces()[f].area;
    }
    return m;
  };
  HexCountSearch search(count_model(), target > 0 ? target : 1.0);
  double H = a.size > 0 ? a.size : search.first_size();
  // The 26-hex transition template (template.h).
  const CanonicalTemplate templ = transition_template(0);
  Run best;  // with --hexes: the run closest to N so far (its surface, mesh and reports)
  // The retry policy (retry_policy.h): in the search, a Geode volume that fails at some H is
  // tried again finer (H / 1.25), and no later run of the search goes back above that size;
  // after it, a mesh left invalid by the improvement is retried (improve_with_retries).
  // box_sphere_imprint --overlap subtract at 8,000 hexes: the surface made at 2H (~287 quads) had
  // a near-flat and an inverted paved quad on face 8 (SJ 0.001, -0.002) that no necklace can
  // follow (4 necklace hexes stay invalid); a finer surface meshes. N is then missed, as said.
  RetryPolicyOptions rpo;
  rpo.size_free = a.size <= 0;
  RetryPolicy policy(rpo);
  std::vector<RetryAttempt> attempts;
  auto pending = [&] { return !attempts.empty() && attempts.back().outcome.empty(); };
  double h_cap = std::numeric_limits<double>::infinity();
  std::string search_failure;  // why the search stopped at a failed run, if it did
  for (;;) {
    s = run_volumes(a, cad, templ, H, clock, ctx, r);
    if (pending()) {  // the outcome of the search's last finer retry
      attempts.back().outcome = s.ok() ? "meshed" : "failed: " + s.message;
      attempts.back().hexes = s.ok() ? r.mesh.num_hexes() : 0;
      attempts.back().kept = s.ok();
    }
    const Index failed = r.assembly.failed_volume;
    const bool geode_failed = failed != kNone && r.routes[failed].scheme == VolumeScheme::kGeode;
    RunOutcome o;
    o.size = H;
    o.failed = true;
    o.geode = geode_failed;
    const RetryStrategy st = s.ok() ? RetryStrategy::kNone : policy.next(o);
    if (st != RetryStrategy::kNone) {
      RetryAttempt at;
      at.strategy = st;
      at.cause = s.message;
      at.from_size = H;
      at.size = h_cap = policy.size_for(st, H);
      attempts.push_back(at);
      H = h_cap;
      continue;
    }
    if (!s.ok() && request == SchemeRequest::kAuto && failed != kNone && !forced[failed] &&
        !geode_failed) {
      // A map or sweep that failed on this surface mesh: Geode for that volume (a failed revolve:
      // the multisweep when it applies), and again, with the count search started over (the
      // model's terms changed).
      RouteOptions no_revolve;
      no_revolve.allow_revolve = false;
      VolumeRoute next = r.routes[failed].revolve ? classify_volume(cad, failed, no_revolve)
                                                  : VolumeRoute{};
      if (next.scheme != VolumeScheme::kSweep || next.target_shared) next = VolumeRoute{};
      next.reason = "the routed scheme failed: " + s.message + "; " +
                    (next.scheme == VolumeScheme::kSweep ? next.reason : std::string("geode"));
      r.routes[failed] = std::move(next);
      search = HexCountSearch(count_model(), target > 0 ? target : 1.0);
      if (a.size <= 0) H = search.first_size();
      continue;
    }
    if (!s.ok() && a.size <= 0 && best.H > 0) {
      // A later run of the search failed: the closest run so far is kept (as1_assembly.stp
      // --hexes 8000: the secant stepped from H 80, 122,100 hexes at the count floor of its bolts
      // and nuts, to H 640, where 19 of 192 faces do not pave, and the run exited 3).
      search_failure = "the search's run at size " + std::to_string(H) + " failed (" + s.message +
                       "); the closest earlier run is kept";
      break;
    }
    if (!s.ok()) {
      error_line(a.input + ": " + s.message);
      // The JSON of a failed run: why, each volume's route as it stood (a rerouted volume's
      // reason names the failure that rerouted it), the retries and the search's runs.
      nlohmann::json j = {{"input", a.input}, {"error", s.message}, {"size", H},
                          {"retries", retries_json(attempts)}};
      if (a.size <= 0) j["hex_count"] = hex_count_json(search);
      const SurfaceMeshReport& sr = r.surface_report;
      j["surface"] = {{"mapped_constraints", sr.mapped_constraints},
                      {"map_constraints_dropped", sr.map_constraints_dropped},
                      {"mapped_faces_dropped", sr.mapped_faces_dropped},
                      {"loop_parity_dropped", sr.loop_parity_dropped},
                      {"intervals_optimal", sr.intervals.optimal},
                      {"conflict_mapped_faces", sr.intervals.conflict_mapped_faces}};
      for (Index v = 0; v < cad.num_volumes(); ++v)
        j["routes"].push_back({{"volume", v}, {"scheme", to_string(r.routes[v].scheme)},
                               {"reason", r.routes[v].reason}});
      clock.stop();
      add_resources(j, clock);
      if (!emit_json(j, a.json)) return 4;
      return exit_code(s);
    }
    if (a.size > 0) break;
    HexCountRun run;
    run.size = H;
    run.hexes = static_cast<double>(r.mesh.num_hexes());
    for (const auto& v : r.assembly.volumes) {
      if (v.route.scheme == VolumeScheme::kGeode) { run.quads += v.geode.boundary_quads; run.tets += v.geode.tets; }
      else run.cells += v.hexes;
    }
    const bool done = search.record(run);
    if (search.best() == static_cast<int>(search.runs().size()) - 1) keep_run(r, best);
    if (done) break;
    H = search.next_size();
    if (H > h_cap) {
      if (run.size >= h_cap) break;  // already at the largest size that meshed
      H = h_cap;
    }
  }
  if (a.size <= 0 && best.H > 0) keep_run(best, r);  // the closest run (often the last)
  improve_with_retries(a, cad, templ, clock, ctx, policy, attempts, r);
  nlohmann::json j;
  if (a.size <= 0) {
    j["hex_count"] = hex_count_json(search);
    if (!search_failure.empty()) {
      j["hex_count"]["stopped_by_failure"] = search_failure;
      if (!a.out.quiet) error_line("warning: " + a.input + ": " + search_failure);
    }
    // Also in the JSON; on stderr unless --quiet (a warning, not an error: the mesh is made).
    if (!search.note().empty() && !a.out.quiet)
      error_line("warning: " + a.input + ": " + search.note());
  }
  j["retries"] = retries_json(attempts);
  if (!attempts.empty() && !a.out.quiet) {
    const RetryAttempt& f = attempts.front();
    error_line("warning: " + a.input + ": " + std::to_string(attempts.size()) +
               " retr" + (attempts.size() == 1 ? "y" : "ies") + " (JSON retries); first: " +
               to_string(f.strategy) + " at size " + std::to_string(f.size) + " after size " +
               std::to_string(f.from_size) + ": " + f.cause + " -> " + f.outcome);
  }
  return finish(a, cad, r, clock, ctx, out, j);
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
  c->add_option("--hexes", a->hexes, "Target number of hexes of the final mesh (within 25%; "
                "default 20000 when --size is not given)")
      ->check(CLI::PositiveNumber)->excludes(size);
  c->add_option("--scheme", a->scheme, "auto (default: each volume routed to map, sweep or geode "
                "by its faces' corners and topology), or force one scheme for every volume: map, "
                "sweep (exit 3 naming a volume it cannot do), geode (necklace + tets + transition "
                "template)")
      ->check(CLI::IsMember({"auto", "map", "sweep", "geode"}));
  c->add_option("--plaster", a->plaster, "Geode: hex layers plastered inward before the "
                "necklace (default 0; > 0 is not implemented yet and exits 3)")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--overlap", a->overlap, "Overlapping solids: error (default, exit 2 naming the "
                "pairs), subtract, keep")->check(CLI::IsMember({"error", "subtract", "keep"}));
  c->add_option("--config", a->config, "TOML file of [[volume]] tables (by name or id): scheme, "
                "size, source/target faces, intervals = {curve = count}; an error in it exits 2")
      ->check(CLI::ExistingFile);
  c->add_option("--threads", a->threads, "Worker threads (default 1); the output is byte-identical at any count")
      ->check(CLI::PositiveNumber);
  c->add_option("--tet-timeout", a->tet_timeout, "Seconds TetGen may run on one void before it "
                "is stopped and the run fails with exit 3 (default 600)")->check(CLI::PositiveNumber);
  c->add_option("--necklace-thickness", a->necklace_thickness, "Geode: necklace thickness as a "
                "fraction of the local boundary quad size (default 1.0)")->check(CLI::PositiveNumber);
  c->add_option("--geode-max-angle", a->geode_max_angle, "Geode: curvature bound of the surface "
                "made at 2H, degrees per 2H element (the final facets span half; default 25); it "
                "applies to every face of a model with a Geode volume and to none otherwise")
      ->check(CLI::Range(1e-3, 180.0));
  c->add_option("--improve-rounds", a->improve_rounds, "Rounds of local untangling, then as many "
                "of local smoothing (improve.h; default 4)")->check(CLI::NonNegativeNumber);
  c->add_option("--json", a->json, "Write the JSON summary to FILE, or - for stdout");
  c->add_option("--dump-stage", a->dump_stage, "Write the named stage's result as OUT.<stage>.vtu "
                "with owner and quality arrays: surface, necklace, tets, diced, smoothed")
      ->check(CLI::IsMember({"surface", "necklace", "tets", "diced", "smoothed"}));
  c->add_flag("--allow-invalid", a->allow_invalid, "Write the mesh even if some hex is invalid "
              "(still exits 3)");
  add_output_options(c, a->out);
  c->callback([a, &run] { run = [a] { return run_mesh(*a); }; });
}

}  // namespace geode::cli
