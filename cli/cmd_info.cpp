// `geode info INPUT [--json FILE|-]`: loads a CAD file, imprints and merges its solids, and reports
// ids, counts, shared faces and overlaps. Overlaps are REPORTED here whatever the policy (exit 0);
// only meshing enforces --overlap error.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "cli/command.h"
#include "cli/load.h"
#include "cli/summary.h"
#include "geometry/cad_model.h"

namespace geode::cli {
namespace {

struct InfoArgs {
  std::string input, json, overlap = "error";
  bool no_imprint = false;
};


nlohmann::json box_json(const BoundingBox& b) {
  return {{"min", {b.lo.x(), b.lo.y(), b.lo.z()}},
          {"max", {b.hi.x(), b.hi.y(), b.hi.z()}},
          {"diagonal", b.diagonal()}};
}

nlohmann::json model_json(const CadModel& cad) {
  nlohmann::json j;
  nlohmann::json vols = nlohmann::json::array();
  for (Index i = 0; i < cad.num_volumes(); ++i) {
    const CadVolume& v = cad.volumes()[i];
    vols.push_back({{"id", i}, {"name", v.name}, {"faces", v.faces.size()},
                    {"volume", v.volume}, {"bbox", box_json(v.bbox)}});
  }
  j["volumes"] = vols;
  j["faces"] = cad.num_faces();
  j["curves"] = cad.num_curves();
  j["vertices"] = cad.num_vertices();
  std::map<std::string, int> st, ct;
  for (const CadFace& f : cad.faces()) ++st[to_string(f.type)];
  int degenerate = 0;
  for (const CadCurve& c : cad.curves()) {
    ++ct[to_string(c.type)];
    degenerate += c.degenerate;
  }
  j["surface_types"] = st;
  j["curve_types"] = ct;
  j["degenerate_curves"] = degenerate;
  j["bbox"] = box_json(cad.bbox());
  return j;
}

nlohmann::json overlaps_json(const std::vector<Overlap>& ov) {
  nlohmann::json a = nlohmann::json::array();
  for (const Overlap& o : ov)
    a.push_back({{"a", o.a}, {"b", o.b}, {"name_a", o.name_a}, {"name_b", o.name_b},
                 {"common_volume", o.common_volume}});
  return a;
}

std::string info_text(const nlohmann::json& j) {
  std::ostringstream o;
  o << j["input"].get<std::string>() << ": " << j["volumes"].size() << " volumes, " << j["faces"]
    << " faces, " << j["curves"] << " curves, " << j["vertices"] << " vertices, "
    << j["shared_faces"] << " shared faces";
  if (!j["imprint"].get<bool>()) o << " (not imprinted)";
  o << "\n";
  for (const auto& ov : j["overlaps"]) {
    char buf[512];
    std::snprintf(buf, sizeof buf, "  overlap: volumes %d (%s) and %d (%s), %.4g mm^3 in common\n",
                  ov["a"].get<int>(), ov["name_a"].get<std::string>().c_str(), ov["b"].get<int>(),
                  ov["name_b"].get<std::string>().c_str(), ov["common_volume"].get<double>());
    o << buf;
  }
  return o.str();
}

int run_info(const InfoArgs& a) {
  StageClock clock;
  clock.start("read");
  CadModel cad;
  Status s = CadModel::load(a.input, cad);
  if (!s.ok()) {
    error_line(s.message);
    return exit_code(s);
  }
  const std::size_t before = static_cast<std::size_t>(cad.num_volumes());
  ImprintReport report;
  report.volumes_before = before;
  if (!a.no_imprint) {
    clock.start("imprint");
    ImprintOptions io;
    io.overlap = overlap_policy(a.overlap);
    s = cad.imprint_merge(io, report);
    // Under the error policy an overlap gives kBadInput with the model merged: info reports it.
    const bool overlap_only = s.code == StatusCode::kBadInput && !report.overlaps.empty();
    if (!s.ok() && !overlap_only) {
      error_line(s.message);
      return exit_code(s);
    }
  } else {
    for (const CadFace& f : cad.faces()) report.shared_faces += f.volumes.size() == 2;
  }
  clock.stop();
  nlohmann::json j;
  j["command"] = "info";
  j["input"] = a.input;
  j.update(model_json(cad));
  j["volumes_before_imprint"] = before;
  j["imprint"] = !a.no_imprint;
  j["overlap_policy"] = a.overlap;
  j["shared_faces"] = report.shared_faces;
  j["overlaps"] = overlaps_json(report.overlaps);
  add_resources(j, clock);
  if (a.json != "-") std::cerr << info_text(j);
  return emit_json(j, a.json) ? 0 : 4;
}

}  // namespace

void add_info(CLI::App& app, Runner& run) {
  auto a = std::make_shared<InfoArgs>();
  CLI::App* c = app.add_subcommand("info", "Load a CAD file (STEP, IGES, BREP), imprint and merge "
                                   "its solids, and report ids, counts, shared faces and overlaps");
  c->add_option("input", a->input, "CAD file (.step/.stp, .iges/.igs, .brep/.brp)")->required();
  c->add_option("--json", a->json, "Write the JSON summary to FILE, or - for stdout");
  c->add_option("--overlap", a->overlap,
                "Overlap policy for the merge (info always reports overlaps and exits 0)")
      ->check(CLI::IsMember({"error", "subtract", "keep"}));
  c->add_flag("--no-imprint", a->no_imprint, "Report the solids as loaded, without imprint and merge");
  c->callback([a, &run] { run = [a] { return run_info(*a); }; });
}

}  // namespace geode::cli
