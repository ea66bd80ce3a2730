// See mesh_config.h.
#include "cli/mesh_config.h"

#include <toml++/toml.h>

#include "mesher/volume/route/face_corners.h"

#include <algorithm>
#include <set>
#include <sstream>

namespace geode::cli {
namespace {

std::string at(const std::string& path, const toml::source_region& r) {
  return path + ":" + std::to_string(r.begin.line) + ":" + std::to_string(r.begin.column);
}

Status bad(const std::string& path, const toml::node& n, const std::string& what) {
  return Status::BadInput(at(path, n.source()) + ": " + what);
}

// An integer id in [0, count) at key `key` of table `t`, or kNone when absent.
Status read_id(const std::string& path, const toml::table& t, const char* key, Index count,
               const char* what, Index& out) {
  out = kNone;
  const toml::node* n = t.get(key);
  if (!n) return Status::Ok();
  const auto v = n->value<std::int64_t>();
  if (!n->is_integer() || !v || *v < 0 || *v >= count)
    return bad(path, *n, std::string(key) + " must be a " + what + " id in 0.." +
                             std::to_string(count - 1));
  out = static_cast<Index>(*v);
  return Status::Ok();
}

Status read_volume_id(const std::string& path, const toml::table& t, const CadModel& cad,
                      VolumeConfig& vc) {
  Status s = read_id(path, t, "id", cad.num_volumes(), "volume", vc.volume);
  if (!s.ok()) return s;
  const toml::node* name = t.get("name");
  if (name && vc.volume != kNone) return bad(path, *name, "give either name or id, not both");
  if (name) {
    if (!name->is_string()) return bad(path, *name, "name must be a string");
    const std::string n = *name->value<std::string>();
    const auto& vs = cad.volumes();
    const auto it = std::find_if(vs.begin(), vs.end(), [&](const CadVolume& v) { return v.name == n; });
    if (it == vs.end()) return bad(path, *name, "no volume is named \"" + n + "\"");
    vc.volume = static_cast<Index>(it - vs.begin());
  }
  if (vc.volume == kNone) return bad(path, t, "a [[volume]] needs name or id");
  return Status::Ok();
}

Status read_intervals(const std::string& path, const toml::table& t, const CadModel& cad,
                      VolumeConfig& vc) {
  const toml::node* n = t.get("intervals");
  if (!n) return Status::Ok();
  const toml::table* it = n->as_table();
  if (!it) return bad(path, *n, "intervals must be a table of curve id = count");
  for (const auto& [k, v] : *it) {
    Index c = kNone;
    std::istringstream ks(std::string(k.str()));
    long long id = -1;
    if (!(ks >> id) || !ks.eof() || id < 0 || id >= cad.num_curves())
      return bad(path, v, "intervals: \"" + std::string(k.str()) + "\" is not a curve id in 0.." +
                              std::to_string(cad.num_curves() - 1));
    c = static_cast<Index>(id);
    const auto count = v.value<std::int64_t>();
    if (!v.is_integer() || !count || *count < 1)
      return bad(path, v, "intervals: the count of curve " + std::to_string(c) + " must be an integer >= 1");
    vc.intervals.push_back({c, static_cast<Index>(*count)});
  }
  return Status::Ok();
}

Status read_volume(const std::string& path, const toml::table& t, const CadModel& cad,
                   VolumeConfig& vc) {
  static const std::set<std::string> keys = {"name", "id", "scheme", "source", "target", "size",
                                             "intervals"};
  for (const auto& [k, v] : t)
    if (!keys.count(std::string(k.str())))
      return bad(path, v, "unknown key \"" + std::string(k.str()) +
                              "\" (name, id, scheme, source, target, size, intervals)");
  vc.where = at(path, t.source());
  Status s = read_volume_id(path, t, cad, vc);
  if (!s.ok()) return s;
  if (const toml::node* n = t.get("scheme")) {
    const auto v = n->value<std::string>();
    if (!n->is_string() || !(*v == "auto" || *v == "map" || *v == "sweep" || *v == "geode"))
      return bad(path, *n, "scheme must be one of auto, map, sweep, geode");
    vc.scheme = *v;
  }
  if (!(s = read_id(path, t, "source", cad.num_faces(), "face", vc.source)).ok()) return s;
  if (!(s = read_id(path, t, "target", cad.num_faces(), "face", vc.target)).ok()) return s;
  if ((vc.source == kNone) != (vc.target == kNone))
    return bad(path, t, "give both source and target, or neither");
  if (vc.source != kNone) {
    const auto& fs = cad.volumes()[vc.volume].faces;
    for (Index f : {vc.source, vc.target})
      if (std::find(fs.begin(), fs.end(), f) == fs.end())
        return bad(path, t, "face " + std::to_string(f) + " does not bound volume " +
                                std::to_string(vc.volume));
    if (vc.scheme == "auto") vc.scheme = "sweep";
    if (vc.scheme != "sweep") return bad(path, t, "source and target need scheme \"sweep\"");
  }
  if (const toml::node* n = t.get("size")) {
    const auto v = n->value<double>();
    if (!(n->is_number()) || !v || !(*v > 0)) return bad(path, *n, "size must be a number > 0");
    vc.size = *v;
  }
  return read_intervals(path, t, cad, vc);
}

}  // namespace

Status read_mesh_config(const std::string& path, const CadModel& cad, MeshConfig& out) {
  out = MeshConfig{};
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    return Status::BadInput(at(path, e.source()) + ": " + std::string(e.description()));
  }
  for (const auto& [k, v] : root)
    if (k.str() != "volume") return bad(path, v, "unknown key \"" + std::string(k.str()) + "\" (use [[volume]] tables)");
  const toml::node* vols = root.get("volume");
  if (!vols) return Status::Ok();
  const toml::array* arr = vols->as_array();
  if (!arr) return bad(path, *vols, "volume must be an array of tables ([[volume]])");
  std::set<Index> seen;
  for (const toml::node& n : *arr) {
    const toml::table* t = n.as_table();
    if (!t) return bad(path, n, "volume must be an array of tables ([[volume]])");
    VolumeConfig vc;
    const Status s = read_volume(path, *t, cad, vc);
    if (!s.ok()) return s;
    if (!seen.insert(vc.volume).second)
      return bad(path, *t, "volume " + std::to_string(vc.volume) + " is configured twice");
    out.volumes.push_back(std::move(vc));
  }
  return Status::Ok();
}

namespace {

Status config_route(const CadModel& cad, const VolumeConfig& vc, VolumeRoute& r) {
  const Index v = vc.volume;
  const std::string who = vc.where + ": volume " + std::to_string(v) + " (" + cad.volumes()[v].name + ")";
  if (vc.scheme == "geode") {
    r = VolumeRoute{};
    r.reason = vc.where + ": scheme geode";
    return Status::Ok();
  }
  RouteOptions o;
  o.allow_map = vc.scheme == "map";
  o.allow_sweep = vc.scheme == "sweep";
  if (vc.source != kNone) {
    std::vector<Index> faces = cad.faces_of_volume(v);
    std::sort(faces.begin(), faces.end());
    std::vector<route::FaceCorners> corners;
    for (Index f : faces) corners.push_back(route::face_corners(cad, f, o.corners));
    r = VolumeRoute{};
    if (!sweepable(cad, v, vc.source, vc.target, corners, r))
      return Status::Failed(who + " cannot be swept from face " + std::to_string(vc.source) +
                            " to face " + std::to_string(vc.target) + ": " + r.reason);
    r.scheme = VolumeScheme::kSweep;
    r.reason = vc.where + ": sweep from face " + std::to_string(vc.source) + " to face " +
               std::to_string(vc.target);
  } else {
    r = classify_volume(cad, v, o);
    const VolumeScheme want = o.allow_map ? VolumeScheme::kMap : VolumeScheme::kSweep;
    if (r.scheme != want)
      return Status::Failed(who + " cannot be meshed by " + vc.scheme + ": " + r.reason);
    r.reason = vc.where + ": " + r.reason;
  }
  if (r.scheme == VolumeScheme::kSweep) {
    const std::vector<Index> shared = r.revolve       ? r.revolve_spec.caps
                                      : r.caps.empty() ? std::vector<Index>{r.target}
                                                       : r.caps;
    for (Index f : shared)
      if (cad.faces()[f].volumes.size() > 1)
        return Status::Failed(who + ": the sweep would re-mesh face " + std::to_string(f) +
                              ", which another volume shares");
  }
  return Status::Ok();
}

}  // namespace

Status apply_config_routes(const CadModel& cad, const MeshConfig& cfg, std::vector<VolumeRoute>& routes,
                           std::vector<bool>& forced) {
  forced.assign(routes.size(), false);
  for (const VolumeConfig& vc : cfg.volumes) {
    if (vc.scheme == "auto") continue;
    const Status s = config_route(cad, vc, routes[vc.volume]);
    if (!s.ok()) return s;
    forced[vc.volume] = true;
  }
  return Status::Ok();
}

void apply_config_intervals(const CadModel& cad, const MeshConfig& cfg, double H, IntervalProblem& pb) {
  std::vector<double> factor(pb.curves.size(), 0.0);
  for (const VolumeConfig& vc : cfg.volumes) {
    if (!(vc.size > 0) || !(H > 0)) continue;
    for (Index f : cad.volumes()[vc.volume].faces)
      for (Index c : cad.curves_of_face(f))
        if (c >= 0 && c < static_cast<Index>(factor.size())) factor[c] = std::max(factor[c], H / vc.size);
  }
  for (std::size_t c = 0; c < factor.size(); ++c)
    if (factor[c] > 0) pb.curves[c].goal *= factor[c];
  for (const VolumeConfig& vc : cfg.volumes)
    for (const auto& [c, n] : vc.intervals)
      if (c < static_cast<Index>(pb.curves.size())) pb.curves[c].fixed = n;
}

}  // namespace geode::cli
