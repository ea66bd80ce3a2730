// `geode grid INPUT -o OUT [--size H | --hexes N] [--layers K]`: overlay-grid all-hex meshing
// (mesher/grid/overlay_grid.h): one background grid for all parts, cut by every part's boundary,
// one block per part, boundary nodes on the true CAD (faces, curves, vertices). Exits 3 when a hex
// is invalid (no mesh written unless --allow-invalid) or a check fails.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <iostream>

#include "cli/command.h"
#include "cli/finish_mesh.h"
#include "cli/load.h"
#include "cli/summary.h"
#include "geometry/cad_model.h"
#include "io/mesh_io.h"
#include "io/stl_reader.h"
#include "mesher/core/quality.h"
#include "mesher/core/topology.h"
#include "mesher/core/validate.h"
#include "mesher/grid/cut_surface.h"
#include "mesher/grid/grid_labels.h"
#include "mesher/grid/overlay_grid.h"
#include "mesher/grid/triangle_cad.h"

namespace geode::cli {
namespace {

struct GridArgs {
  std::string input, output, json, overlap = "error";
  double size = 0.0;
  double inset = GridOptions{}.inset, depth = GridOptions{}.depth;
  double wall_fraction = GridOptions{}.wall_fraction;
  Index hexes = 20000;
  int layers = 1;
  int threads = 1;
  bool allow_invalid = false;
  bool hold_demoted = false;
  bool hold_vertex_neighbours = false;
  double sharp_angle = 30.0;  // curves sharper than this are captured; STL: also its creases
  bool no_features = false;   // STL input: skin nodes held on the nearest triangle instead
  int improve_rounds = ImproveOptions{}.max_rounds;
  bool refine = false;        // grid refinement at features under a cell
  GridAlignOptions align = GridOptions{}.align;  // --align, --no-align, --align-ratio, --align-merge
  bool no_align = false;
  bool no_fill_notches = false;  // leave the notches of a staircase at a junction of three parts
  bool fill_notches = false;     // --fill-notches (hidden): the default since 65eeda3; ignored
  GridFeatureOptions features;
};

nlohmann::json grid_json(const GridReport& r) {
  const SkinOwnerReport& s = r.skin;
  return {{"h", r.h},
          {"cells", r.cells},
          {"min_width", r.min_width},
          {"worst_ratio", r.worst_ratio},
          {"align_ratio_met", r.align_ratio_met},
          {"part_cells", r.part_cells},
          {"inset_dropped", r.inset_dropped},
          {"junction_notches", {{"faces", r.notches.faces}, {"cells", r.notches.cells}}},
          {"manifold_repair", {{"changed", r.repair.changed}, {"passes", r.repair.passes}}},
          {"pillow_hexes", r.pillow_hexes},
          {"interface_quads", r.interface_quads},
          {"vertex_neighbours_held", r.vertex_neighbours_held},
          {"empty_parts", r.empty_parts},
          {"skin",
           {{"nodes", s.nodes},
            {"on_face", s.on_face},
            {"on_curve", s.on_curve},
            {"on_vertex", s.on_vertex},
            {"unowned", s.unowned},
            {"projection_failures", s.projection_failures},
            {"cad_vertices", s.vertices},
            {"vertices_captured", s.vertices_captured},
            {"cad_curves", s.curves},
            {"curves_captured", s.curves_captured},
            {"smooth_curves", s.smooth_curves},
            {"demoted", s.demoted},
            {"rerouted", s.rerouted},
            {"rerouted_at_vertices", s.rerouted_at_vertices},
            {"widened", s.widened}}},
          {"improve",
           {{"invalid_before", r.improve.invalid_before},
            {"invalid_after", r.improve.invalid_after},
            {"min_sj_before", r.improve.min_sj_before},
            {"min_sj_after", r.improve.min_sj_after},
            {"bad_before", r.improve.bad_before},
            {"bad_after", r.improve.bad_after},
            {"nodes_moved", r.improve.nodes_moved},
            {"rounds", r.improve.rounds}}},
          {"features",
           {{"sharp_curves", r.features.sharp_curves},
            {"short_curves", r.features.short_curves},
            {"close_samples", r.features.close_samples},
            {"cells", r.features.cells}}},
          {"refine",
           {{"marked_cells", r.refine.marked_cells},
            {"refined_cells", r.refine.refined_cells},
            {"children", r.refine.children},
            {"children_in_parts", r.refine.children_in_parts},
            {"manifold_changed", r.refine.repair.changed},
            {"manifold_passes", r.refine.repair.passes}}}};
}

// Conformity, watertightness, distance of the boundary nodes to the CAD and the volume error.
bool add_checks(const CadModel& cad, const Mesh& mesh, const HexQuality& hq, const Context& ctx,
                nlohmann::json& j) {
  const ConformityReport c = check_conformity(mesh, {}, ctx);
  const WatertightReport w = check_watertight(mesh, ctx);
  CadCheckOptions co;
  co.bbox_diagonal = cad.bbox().diagonal();
  const CadCheckReport d = check_cad(mesh, cad, co, ctx);
  j["conformity"] = conformity_json(c);
  j["boundary"] = boundary_json(w);
  j["cad_distance"] = cad_distance_json(d);
  j["volume"] = volume_json(hq.volume, cad);
  return c.ok() && w.ok() && d.ok() && d.max_distance <= 1e-6;
}

bool is_stl(const std::string& path) {
  if (path.size() < 4) return false;
  std::string e = path.substr(path.size() - 4);
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e == ".stl";
}

// The checks of a mesh of a triangle surface: every boundary node on the triangles.
bool add_checks_stl(const TriangulatedPart& part, const Mesh& mesh, const HexQuality& hq,
                    const Context& ctx, nlohmann::json& j) {
  const ConformityReport c = check_conformity(mesh, {}, ctx);
  const WatertightReport w = check_watertight(mesh, ctx);
  const TriangleSurface ts(part.points, part.triangles);
  Vec3 lo = Vec3::Constant(1e300), hi = -lo;
  for (const Vec3& p : part.points) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
  const double diag = (hi - lo).norm();
  std::vector<char> seen(mesh.nodes.size(), 0);
  double max_d = 0.0, sum = 0.0;
  Index n = 0;
  for (const Quad& q : boundary_faces(build_faces(mesh.hexes, ctx)).quads)
    for (Index v : q) {
      if (seen[v]) continue;
      seen[v] = 1;
      const SurfacePoint sp = ts.closest(mesh.nodes.point(v));
      const double d = (sp.p - mesh.nodes.point(v)).norm() / diag;
      max_d = std::max(max_d, d);
      sum += d;
      ++n;
    }
  j["conformity"] = conformity_json(c);
  j["boundary"] = boundary_json(w);
  j["triangle_distance"] = {{"max_rel", max_d}, {"mean_rel", n ? sum / n : 0.0},
                            {"max_abs", max_d * diag}, {"nodes", n}};
  j["volume"] = volume_json(hq.volume, enclosed_volume(part));
  j["volume"]["reference"] = "triangles";
  return c.ok() && w.ok() && max_d <= 1e-6;
}

// The parts: a CAD file's volumes tessellated, or one STL surface.
Status load_parts(const GridArgs& a, CadModel& cad, bool& has_cad, std::vector<TriangulatedPart>& parts,
                  std::vector<Block>& blocks, StageClock& clock) {
  has_cad = !is_stl(a.input);
  if (!has_cad) {
    clock.start("read");
    parts.resize(1);
    Status s = read_stl(a.input, parts[0].points, parts[0].triangles);
    parts[0].triangle_face.assign(parts[0].triangles.size(), kNone);
    Block b;
    b.id = 1;
    b.name = "surface";
    b.scheme = "grid";
    blocks = {b};
    return s;
  }
  ImprintReport ir;
  Status s = load_cad(a.input, a.overlap, cad, ir, clock);
  if (!s.ok()) return s;
  if (cad.num_volumes() == 0) return Status::BadInput(a.input + ": no solid to mesh");
  clock.start("tessellate");
  parts.resize(cad.num_volumes());
  for (Index v = 0; v < cad.num_volumes(); ++v) {
    TriangulatedPart& p = parts[v];
    s = cad.tessellate_volume(v, 1e-3 * cad.bbox().diagonal(), p.points, p.triangles, p.triangle_face);
    if (!s.ok()) return Status{s.code, a.input + ": " + s.message};
    Block b;
    b.id = v + 1;
    b.name = cad.volumes()[v].name;
    b.volume = v;
    b.scheme = "grid";
    blocks.push_back(b);
  }
  return Status::Ok();
}

int run_grid(const GridArgs& a) {
  StageClock clock;
  if (mesh_format_of(a.output) == MeshFormat::kUnknown) {
    error_line(a.output + ": unknown output format (use .exo, .e, .vtu, .msh or .inp)");
    return 1;
  }
  Context ctx;
  ctx.threads = a.threads;
  CadModel cad;
  bool has_cad = false;
  std::vector<TriangulatedPart> parts;
  std::vector<Block> blocks;
  Status s = load_parts(a, cad, has_cad, parts, blocks, clock);
  if (!s.ok()) { error_line(s.message); return exit_code(s); }
  clock.start("grid");
  GridOptions go;
  go.size = a.size;
  go.target_hexes = a.hexes;
  go.layers = a.layers;
  go.hold_demoted = a.hold_demoted;
  go.hold_vertex_neighbours = a.hold_vertex_neighbours;
  go.inset = a.inset;
  go.depth = a.depth;
  go.wall_fraction = a.wall_fraction;
  go.sharp_angle_deg = a.sharp_angle;
  go.improve.max_rounds = a.improve_rounds;
  go.refine_features = a.refine;
  go.align = a.align;
  if (a.no_align) go.align.enabled = false;
  go.fill_junction_notches = !a.no_fill_notches;
  go.features = a.features;
  // A triangle surface gets its sharp edges and corners as curves and vertices (triangle_cad.h),
  // so they are captured like a CAD model's; --no-features holds every skin node on the nearest
  // triangle instead.
  std::unique_ptr<TriangleCad> tcad;
  const CadQuery* query = has_cad ? &cad : nullptr;
  if (!has_cad && !a.no_features) {
    tcad = std::make_unique<TriangleCad>(parts[0].points, parts[0].triangles, a.sharp_angle);
    parts[0].triangle_face = tcad->triangle_face();
    blocks[0].volume = 0;
    query = tcad.get();
  }
  Mesh mesh;
  GridReport gr;
  s = overlay_grid_mesh(parts, blocks, query, go, mesh, &gr, ctx);
  if (s.code == StatusCode::kBadInput || s.code == StatusCode::kInternal || mesh.num_hexes() == 0) {
    error_line(a.input + ": " + s.message);
    return exit_code(s);
  }
  if (!gr.align_ratio_met)
    error_line(a.input + ": warning: --align-ratio " + std::to_string(go.align.ratio) +
               " not met (aligned_planes stopped after " + std::to_string(kAlignPasses) +
               " passes): neighbouring cells differ by up to " + std::to_string(gr.worst_ratio));
  clock.start("quality");
  const HexQuality hq = hex_quality(mesh, ctx);
  nlohmann::json j = mesh_summary(a.input, mesh, &hq, nullptr);
  j["scheme"] = "grid";
  j["grid"] = grid_json(gr);
  j["grid"]["status"] = s.message;
  if (tcad)
    j["grid"]["stl_features"] = {{"sharp_angle_deg", a.sharp_angle}, {"faces", tcad->num_faces()},
                                 {"curves", tcad->num_curves()}, {"vertices", tcad->num_vertices()}};
  clock.start("checks");
  const bool checks_ok = has_cad ? add_checks(cad, mesh, hq, ctx, j)
                                 : add_checks_stl(parts[0], mesh, hq, ctx, j);
  FinishArgs fa{a.input, a.output, a.json, a.allow_invalid, checks_ok,
                "valid, but a conformity, watertightness or CAD-distance check failed (see the JSON summary)"};
  return finish_mesh(fa, mesh, hq, j, clock);
}

}  // namespace

void add_grid(CLI::App& app, Runner& run) {
  auto a = std::make_shared<GridArgs>();
  CLI::App* c = app.add_subcommand("grid", "All-hex mesh by overlay grid and sheet insertion");
  c->add_option("input", a->input, "CAD file (.step/.stp, .iges/.igs, .brep) or closed triangle surface (.stl)")->required();
  c->add_option("-o,--output", a->output, "Output mesh (.exo, .e, .vtu, .msh, .inp)")->required();
  auto* size = c->add_option("--size", a->size, "Grid cell size H (model units)")
                   ->check(CLI::PositiveNumber);
  c->add_option("--hexes", a->hexes, "Target number of grid cells inside the parts (default "
                "20000), sets H when --size is not given")->check(CLI::PositiveNumber)->excludes(size);
  c->add_option("--layers", a->layers, "Boundary layers K (the boundary sheet diced in K)")
      ->check(CLI::Range(1, 16));
  c->add_option("--inset", a->inset, "Drop the cells with a corner nearer than INSET x H to the "
                "free surface, to leave the boundary sheet room (default 0: cells by their centre; not with "
                "--align)")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--depth", a->depth, "Inner nodes of the boundary sheet DEPTH x H below the skin "
                "(default 0.5; 0: they stay on the staircase)")->check(CLI::NonNegativeNumber);
  c->add_option("--wall-fraction", a->wall_fraction, "Inner nodes of the boundary sheet at most "
                "this fraction of the wall thickness below the skin (default 0: DEPTH alone)")
      ->check(CLI::Range(0.0, 0.5));
  c->add_option("--overlap", a->overlap, "Overlapping solids: error (default), subtract or keep");
  c->add_option("--threads", a->threads, "Worker threads")->check(CLI::PositiveNumber);
  c->add_option("--sharp-angle", a->sharp_angle, "Capture the CAD curves whose faces' normals "
                "differ by more than this many degrees (default 30); STL input: the triangle edges "
                "as sharp are its curves")
      ->check(CLI::Range(0.0, 180.0));
  c->add_flag("--no-features", a->no_features, "STL input: no sharp curves; skin nodes held on the "
              "nearest triangle");
  c->add_option("--improve-rounds", a->improve_rounds, "Rounds of improve_hex_mesh at most (default "
                "30; 0: the skin as placed, for inspection)")->check(CLI::NonNegativeNumber);
  c->add_flag("--allow-invalid", a->allow_invalid, "Write the mesh even with invalid hexes (exit 3)");
  c->add_flag("--hold-vertex-neighbours", a->hold_vertex_neighbours, "Hold the curve nodes next to a "
              "CAD vertex node where they were placed through the improvement");
  c->add_flag("--hold-demoted", a->hold_demoted, "Hold the skin nodes moved off a curve where they "
              "were put (default: they slide on their face)");
  c->add_flag("--no-fill-notches", a->no_fill_notches, "Leave the notches of a part's staircase where "
              "two other parts (or a part and the outside) meet beside it (default: they are filled, "
              "junction_notches.h)");
  // The opt-in before 65eeda3 made filling the default, accepted (hidden) so that old command
  // lines still run; it changes nothing (--no-fill-notches beside it still leaves the notches).
  c->add_flag("--fill-notches", a->fill_notches, "Fill the notches (the default)")->group("");
  c->add_flag("--align", a->align.enabled, "Put grid planes on the model's axis-aligned planar faces, "
              "cells graded between them");
  c->add_flag("--no-align", a->no_align, "A uniform grid");
  c->add_option("--align-ratio", a->align.ratio, "With --align, neighbouring cells grow by at most "
                "this factor (default 1.5)")->check(CLI::Range(1.05, 100.0));
  c->add_option("--align-merge", a->align.merge, "With --align, face planes nearer than this many H "
                "are one (default 0.25)")->check(CLI::Range(0.01, 1.0));
  c->add_flag("--refine", a->refine, "3-refine the grid where a sharp CAD feature is smaller than "
              "a cell (short curves, curves closer than a cell) before the cut");
  c->add_option("--refine-rings", a->features.rings, "Cells grown round each feature cell before "
                "the refinement (default 1)")->check(CLI::Range(0, 8));
  c->add_option("--refine-short", a->features.short_curve, "Sharp curves shorter than this many H "
                "are features (default 1)")->check(CLI::NonNegativeNumber);
  c->add_option("--refine-proximity", a->features.proximity, "Sharp curves nearer than this many H "
                "are features (default 1; 0: off)")->check(CLI::NonNegativeNumber);
  c->add_option("--json", a->json, "Write the JSON summary to FILE, or - for stdout");
  c->callback([a, &run] { run = [a] { return run_grid(*a); }; });
}

}  // namespace geode::cli
