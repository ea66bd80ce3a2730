// Abaqus/CalculiX input reader for meshes: *NODE, *ELEMENT (C3D8 family as hexes; S4, S4R, M3D4,
// R3D4, SFM3D4, CPS4, CPE4 families as quads), *ELSET and *NSET (ids, GENERATE, names of earlier
// sets), element-based *SURFACE (element or elset label, face S1..S6). One Block per ELSET named on
// *ELEMENT lines; "**geode" comments (inp_writer.cpp) restore exact ids and names. Assembly
// keywords (*PART, *INSTANCE, ...) are ignored, so multi-part files fail on duplicate ids. Other
// element types, *INCLUDE and node-based surfaces are refused.
#include <algorithm>
#include <cctype>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

#include "io/abaqus_faces.h"
#include "io/formats.h"
#include "io/io_util.h"

namespace geode::io {

namespace {

struct GeodeNote {  // a parsed "**geode <kind> key=value ... name=<rest>" comment
  std::string kind;
  std::map<std::string, std::string> kv;
  bool used = true;
};

struct InpReader {
  const std::string& path;
  Mesh& m;
  std::size_t line_no = 0;
  std::unordered_map<std::int64_t, Index> node_of;
  std::vector<std::int64_t> node_ids;
  struct Elem {
    std::int64_t id;
    bool hex;
    Index block_or_face;
    std::array<std::int64_t, 8> n;
  };
  std::vector<Elem> elems;
  std::unordered_map<std::int64_t, std::size_t> elem_of;
  std::map<std::string, std::vector<std::int64_t>> elsets, nsets;  // upper-case label -> ids
  std::map<std::string, Index> block_of_label;
  struct Surf {
    SideSet ss;
    std::vector<std::pair<std::string, int>> refs;
  };
  std::vector<Surf> surfaces;
  std::vector<std::pair<std::string, NodeSet>> node_set_labels;
  GeodeNote note;
  // Current keyword state.
  std::string kw;
  std::map<std::string, std::string> params;
  bool hex_type = false;
  Index cur = kNone;
  std::vector<std::int64_t> pending;
  std::int64_t pending_line = 0;

  InpReader(const std::string& p, Mesh& mesh) : path(p), m(mesh) {}

  Status bad(const std::string& what) {
    return Status::BadInput(path + ": line " + std::to_string(line_no) + ": " + what);
  }

  void parse_note(std::string_view line) {
    note = GeodeNote();
    note.used = false;
    std::size_t name_at = line.find(" name=");
    std::string_view head = line.substr(0, name_at);
    if (name_at != std::string_view::npos) note.kv["name"] = std::string(line.substr(name_at + 6));
    auto toks = split(head, " ", true);
    if (toks.size() < 2) return;
    note.kind = std::string(toks[1]);
    for (std::size_t i = 2; i < toks.size(); ++i) {
      std::size_t eq = toks[i].find('=');
      if (eq != std::string_view::npos)
        note.kv[std::string(toks[i].substr(0, eq))] = std::string(toks[i].substr(eq + 1));
    }
  }
  bool note_int(const char* kind, const char* key, Index& v) {
    std::int64_t x;
    if (note.used || note.kind != kind || !note.kv.count(key) || !parse_int(note.kv[key], x))
      return false;
    v = static_cast<Index>(x);
    return true;
  }
  bool note_str(const char* kind, const char* key, std::string& v) {
    if (note.used || note.kind != kind || !note.kv.count(key)) return false;
    v = note.kv[key];
    return true;
  }

  Status keyword(std::string_view line) {
    auto parts = split(line.substr(1), ",", false);
    kw = parts.empty() ? "" : to_upper(parts[0]);
    params.clear();
    for (std::size_t i = 1; i < parts.size(); ++i) {
      std::size_t eq = parts[i].find('=');
      std::string key = to_upper(trim(parts[i].substr(0, eq)));
      params[key] = eq == std::string_view::npos ? "" : std::string(trim(parts[i].substr(eq + 1)));
    }
    pending.clear();
    if (kw == "INCLUDE") return bad("*INCLUDE is not supported");
    if (kw == "ELEMENT") return begin_element();
    if (kw == "SURFACE") return begin_surface();
    if (kw == "NSET" || kw == "ELSET") {
      const std::string label = to_upper(params[kw]);
      if (label.empty()) return bad("*" + kw + " without a " + kw + "= label");
      const bool known = std::any_of(node_set_labels.begin(), node_set_labels.end(),
                                     [&](const auto& l) { return l.first == label; });
      if (kw == "NSET" && !known) {
        NodeSet ns;
        ns.id = static_cast<Index>(node_set_labels.size()) + 1;
        ns.name = params[kw];
        note_int("nodeset", "id", ns.id);
        note_str("nodeset", "name", ns.name);
        node_set_labels.push_back({label, ns});
      }
    }
    if (kw == "NODE" && params.count("NSET")) {
      NodeSet ns;
      ns.id = static_cast<Index>(node_set_labels.size()) + 1;
      ns.name = params["NSET"];
      node_set_labels.push_back({to_upper(ns.name), ns});
    }
    note.used = true;
    return Status::Ok();
  }

  Status begin_element() {
    const std::string type = to_upper(params["TYPE"]);
    const bool hex = type.rfind("C3D8", 0) == 0 &&
                     (type.size() == 4 || !std::isdigit(static_cast<unsigned char>(type[4])));
    static const char* quad_types[] = {"S4",   "S4R",    "S4R5",    "M3D4", "M3D4R",
                                       "R3D4", "SFM3D4", "SFM3D4R", "CPS4", "CPS4R",
                                       "CPE4", "CPE4R",  "S4RS"};
    const bool quad =
        std::find(std::begin(quad_types), std::end(quad_types), type) != std::end(quad_types);
    if (!hex && !quad)
      return bad("element type '" + params["TYPE"] +
                 "' is not supported (C3D8 hexahedra and 4-node quadrilaterals only)");
    hex_type = hex;
    const std::string label = params["ELSET"];
    if (hex) {
      const std::string key = label.empty() ? "" : to_upper(label);
      auto it = key.empty() ? block_of_label.end() : block_of_label.find(key);
      if (it == block_of_label.end()) {
        Block b;
        b.id = static_cast<Index>(m.blocks.size()) + 1;
        b.name = label.empty() ? "block" + std::to_string(b.id) : label;
        b.scheme = "read";
        note_int("block", "id", b.id);
        note_int("block", "volume", b.volume);
        note_str("block", "name", b.name);
        if (note_str("block", "scheme", b.scheme) && b.scheme == "-") b.scheme.clear();
        cur = static_cast<Index>(m.blocks.size());
        m.blocks.push_back(b);
        if (!key.empty()) block_of_label[key] = cur;
      } else {
        cur = it->second;
      }
    } else {
      cur = kNone;
      if (!note_int("quads", "face", cur)) cur = cad_face_of_name(label);
    }
    note.used = true;
    return Status::Ok();
  }

  Status begin_surface() {
    const std::string type = params.count("TYPE") ? to_upper(params["TYPE"]) : "ELEMENT";
    if (type != "ELEMENT")
      return bad("*SURFACE, TYPE=" + type + " is not supported (element-based only)");
    Surf s;
    s.ss.id = static_cast<Index>(surfaces.size()) + 1;
    s.ss.name = params["NAME"];
    if (s.ss.name.empty()) return bad("*SURFACE without NAME=");
    s.ss.cad_face = cad_face_of_name(s.ss.name);
    note_int("sideset", "id", s.ss.id);
    note_str("sideset", "name", s.ss.name);
    note_int("sideset", "cad_face", s.ss.cad_face);
    note.used = true;
    surfaces.push_back(std::move(s));
    return Status::Ok();
  }

  Status node_line(const std::vector<std::string_view>& f) {
    std::int64_t id;
    double c[3] = {0, 0, 0};
    if (f.size() < 3 || f.size() > 4 || !parse_int(f[0], id))
      return bad("a *NODE line needs 'id, x, y[, z]'");
    for (std::size_t k = 1; k < f.size(); ++k)
      if (!parse_double(f[k], c[k - 1]))
        return bad("non-numeric coordinate '" + std::string(f[k].substr(0, 40)) + "'");
    const Index i = m.nodes.add(Vec3(c[0], c[1], c[2]));
    if (!node_of.emplace(id, i).second) return bad("node " + std::to_string(id) + " defined twice");
    if (!node_set_labels.empty() && params.count("NSET"))
      node_set_labels.back().second.nodes.push_back(i);
    return Status::Ok();
  }

  Status element_line(const std::vector<std::string_view>& f) {
    if (pending.empty()) pending_line = static_cast<std::int64_t>(line_no);
    for (std::string_view t : f) {
      if (t.empty()) continue;
      std::int64_t v;
      if (!parse_int(t, v))
        return bad("non-integer field '" + std::string(t.substr(0, 40)) + "' in *ELEMENT data");
      pending.push_back(v);
    }
    const std::size_t want = hex_type ? 9 : 5;
    if (pending.size() < want) return Status::Ok();  // continued on the next line
    if (pending.size() > want)
      return bad("element " + std::to_string(pending[0]) + " has " +
                 std::to_string(pending.size() - 1) + " nodes, expected " +
                 std::to_string(want - 1));
    Elem e{pending[0], hex_type, cur, {}};
    for (std::size_t k = 1; k < want; ++k) e.n[k - 1] = pending[k];
    if (!elem_of.emplace(e.id, elems.size()).second)
      return bad("element " + std::to_string(e.id) + " defined twice");
    elems.push_back(e);
    pending.clear();
    return Status::Ok();
  }

  // Ids of a *ELSET/*NSET data line: integers, "a, b, step" with GENERATE, or earlier set labels.
  Status set_line(const std::vector<std::string_view>& f,
                  std::map<std::string, std::vector<std::int64_t>>& sets,
                  std::vector<std::int64_t>& ids) {
    if (params.count("GENERATE")) {
      std::int64_t a, b, st = 1;
      if (f.size() < 2 || !parse_int(f[0], a) || !parse_int(f[1], b) ||
          (f.size() > 2 && !parse_int(f[2], st)) || st <= 0 || b < a)
        return bad("bad GENERATE line");
      if ((b - a) / st > 100000000) return bad("GENERATE range too large");
      for (std::int64_t v = a; v <= b; v += st) ids.push_back(v);
      return Status::Ok();
    }
    for (std::string_view t : f) {
      if (t.empty()) continue;
      std::int64_t v;
      if (parse_int(t, v)) {
        ids.push_back(v);
        continue;
      }
      auto it = sets.find(to_upper(t));
      if (it == sets.end())
        return bad("unknown set or non-integer '" + std::string(t.substr(0, 40)) + "'");
      ids.insert(ids.end(), it->second.begin(), it->second.end());
    }
    return Status::Ok();
  }

  Status surface_line(const std::vector<std::string_view>& f) {
    if (f.size() < 2 || f[1].size() != 2 || (f[1][0] != 'S' && f[1][0] != 's') || f[1][1] < '1' ||
        f[1][1] > '6')
      return bad("a *SURFACE line needs 'element or elset, S1..S6'");
    surfaces.back().refs.push_back({std::string(f[0]), f[1][1] - '0'});
    return Status::Ok();
  }

  Status data_line(std::string_view line) {
    auto f = split(line, ",", false);
    if (!f.empty() && f.back().empty()) f.pop_back();  // trailing comma
    if (kw == "NODE") return node_line(f);
    if (kw == "ELEMENT") return element_line(f);
    if (kw == "ELSET") return set_line(f, elsets, elsets[to_upper(params["ELSET"])]);
    if (kw == "NSET") {
      std::vector<std::int64_t>& ids = nsets[to_upper(params["NSET"])];
      return set_line(f, nsets, ids);
    }
    if (kw == "SURFACE") return surface_line(f);
    return Status::Ok();  // data of keywords that do not describe the mesh
  }

  Status finish();
  Status run(const std::string& text);
};

Status InpReader::run(const std::string& text) {
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string_view line = trim(std::string_view(text).substr(pos, end - pos));
    pos = end + 1;
    ++line_no;
    if (line.empty()) continue;
    if (line.substr(0, 2) == "**") {
      if (line.substr(0, 8) == "**geode ") parse_note(line);
      continue;
    }
    if (line[0] == '*' && !pending.empty())
      return bad("incomplete element " + std::to_string(pending[0]));
    Status s = line[0] == '*' ? keyword(line) : data_line(line);
    if (!s.ok()) return s;
  }
  if (!pending.empty()) {
    line_no = static_cast<std::size_t>(pending_line);
    return bad("incomplete element at end of file");
  }
  return finish();
}

Status InpReader::finish() {
  // Hexes and quads in element-id order; node ids to indices.
  std::vector<std::size_t> order(elems.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return elems[a].id < elems[b].id; });
  std::unordered_map<std::int64_t, Index> hex_of;
  for (std::size_t i : order) {
    const Elem& e = elems[i];
    std::array<Index, 8> c{};
    for (int k = 0; k < (e.hex ? 8 : 4); ++k) {
      auto it = node_of.find(e.n[k]);
      if (it == node_of.end())
        return Status::BadInput(path + ": element " + std::to_string(e.id) +
                                " refers to undefined node " + std::to_string(e.n[k]));
      c[k] = it->second;
    }
    if (e.hex) {
      hex_of[e.id] = m.num_hexes();
      m.hexes.push_back({c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]});
      m.hex_block.push_back(e.block_or_face);
    } else {
      m.quads.push_back({c[0], c[1], c[2], c[3]});
      m.quad_face.push_back(e.block_or_face);
    }
  }
  for (Surf& s : surfaces) {
    for (const auto& [label, face] : s.refs) {
      std::vector<std::int64_t> ids;
      std::int64_t id;
      if (parse_int(label, id))
        ids.push_back(id);
      else if (elsets.count(to_upper(label)))
        ids = elsets[to_upper(label)];
      else
        return Status::BadInput(path + ": surface " + s.ss.name + " refers to unknown elset " +
                                label);
      for (std::int64_t e : ids) {
        auto it = hex_of.find(e);
        if (it == hex_of.end())
          return Status::BadInput(path + ": surface " + s.ss.name + " refers to element " +
                                  std::to_string(e) + ", which is not a C3D8 hex");
        s.ss.hex.push_back(it->second);
        s.ss.side.push_back(static_cast<std::int8_t>(kSideOfAbaqusFace[face - 1]));
      }
    }
    m.side_sets.push_back(std::move(s.ss));
  }
  for (auto& [label, ns] : node_set_labels) {
    for (std::int64_t id : nsets[label]) {
      auto it = node_of.find(id);
      if (it == node_of.end())
        return Status::BadInput(path + ": node set " + ns.name + " refers to undefined node " +
                                std::to_string(id));
      ns.nodes.push_back(it->second);
    }
    m.node_sets.push_back(std::move(ns));
  }
  return Status::Ok();
}

}  // namespace

Status read_inp(const std::string& path, Mesh& out) {
  std::string text;
  Status s = load_file(path, text);
  if (!s.ok()) return s;
  if (text.find('\0') != std::string::npos)
    return Status::BadInput(path + ": binary data in an Abaqus input file");
  InpReader r(path, out);
  return r.run(text);
}

}  // namespace geode::io
