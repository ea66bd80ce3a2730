// Gmsh MSH reader: ASCII MSH 4.1 (as written by Gmsh 4 and msh_writer.cpp) and ASCII MSH 2.2
// (Gmsh reference manual, "MSH file format" and "Legacy formats"). Hexahedra (type 5) become hexes,
// one Block per physical volume (or per volume entity when it has no physical group). Quads (type
// 3) of a file with hexes that are faces of its hexes become side sets, one per physical surface
// (or surface entity); other quads become mesh quads, with quad_face N for a physical name
// "face<N>". Points and lines (types 15, 1, 8) are skipped; other element types are refused.
// Binary files are refused. Counts in headers are never trusted for allocation.
#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "io/formats.h"
#include "io/io_util.h"
#include "mesher/core/hex_table.h"

namespace geode::io {

namespace {

struct RawElem {
  int type = 0;
  int dim = 0;
  std::int64_t entity = 0, tag = 0;
  std::int64_t physical = -1;  // MSH 2.2: first tag; MSH 4.1: from the entity
  std::array<std::int64_t, 8> nodes{};
};

struct MshData {
  bool v2 = false;
  std::map<std::pair<int, std::int64_t>, std::string> phys_names;
  std::map<std::pair<int, std::int64_t>, std::vector<std::int64_t>> entity_phys;
  std::vector<std::int64_t> node_tags;
  std::vector<double> xyz;
  std::vector<RawElem> elems;
};

// Nodes per element of the Gmsh element types up to 31; 0 for unknown.
int nodes_of_type(std::int64_t t) {
  static const int n[] = {0, 2,  3,  4,  4, 8,  6,  5,  3,  6,  9, 10, 27, 18, 14, 1,
                          8, 20, 15, 13, 9, 10, 12, 15, 15, 21, 4, 5,  6,  20, 35, 56};
  return t >= 0 && t < 32 ? n[t] : 0;
}

struct Parser {
  const std::string& path;
  TokenReader tr;
  MshData& d;

  Status bad(const std::string& what) {
    return Status::BadInput(path + ": line " + std::to_string(tr.line()) + ": " + what);
  }
  bool get_int(std::int64_t& v) { return tr.next_int(v); }
  bool get_count(std::int64_t& v) {
    return tr.next_int(v) && v >= 0 && static_cast<std::uint64_t>(v) <= tr.remaining();
  }

  Status end_of(const std::string& name) {
    std::string_view tok;
    if (!tr.next(tok) || tok != "$End" + name) return bad("expected $End" + name);
    return Status::Ok();
  }

  Status mesh_format() {
    std::string_view ver;
    std::int64_t ft = 0, ds = 0;
    if (!tr.next(ver) || !get_int(ft) || !get_int(ds)) return bad("malformed $MeshFormat");
    if (ft != 0) return bad("binary MSH files are not supported; save as ASCII");
    if (ver == "4.1")
      d.v2 = false;
    else if (ver.size() >= 2 && ver.substr(0, 2) == "2.")
      d.v2 = true;
    else
      return bad("MSH version " + std::string(ver) + " is not supported (4.1 or 2.2)");
    return end_of("MeshFormat");
  }

  Status physical_names() {
    std::int64_t n;
    if (!get_count(n)) return bad("bad count in $PhysicalNames");
    for (std::int64_t i = 0; i < n; ++i) {
      std::int64_t dim, tag;
      std::string_view rest;
      if (!get_int(dim) || !get_int(tag) || !tr.rest_of_line(rest))
        return bad("malformed physical name");
      std::string_view name = trim(rest);
      if (name.size() >= 2 && name.front() == '"' && name.back() == '"')
        name = name.substr(1, name.size() - 2);
      d.phys_names[{static_cast<int>(dim), tag}] = std::string(name);
    }
    return end_of("PhysicalNames");
  }

  Status entities() {
    std::int64_t count[4];
    for (auto& c : count)
      if (!get_count(c)) return bad("bad counts in $Entities");
    for (int dim = 0; dim < 4; ++dim)
      for (std::int64_t i = 0; i < count[dim]; ++i) {
        std::int64_t tag, np, nb;
        double x;
        if (!get_int(tag)) return bad("bad entity tag");
        for (int k = 0; k < (dim == 0 ? 3 : 6); ++k)
          if (!tr.next_double(x)) return bad("bad entity box");
        if (!get_count(np)) return bad("bad physical tag count");
        std::vector<std::int64_t>& phys = d.entity_phys[{dim, tag}];
        for (std::int64_t k = 0; k < np; ++k) {
          std::int64_t p;
          if (!get_int(p)) return bad("bad physical tag");
          phys.push_back(p);
        }
        if (dim == 0) continue;
        if (!get_count(nb)) return bad("bad bounding entity count");
        for (std::int64_t k = 0; k < nb; ++k)
          if (!get_int(np)) return bad("bad bounding entity");
      }
    return end_of("Entities");
  }

  Status nodes4() {
    std::int64_t nblocks, nn, lo, hi;
    if (!get_count(nblocks) || !get_count(nn) || !get_int(lo) || !get_int(hi))
      return bad("malformed $Nodes header");
    for (std::int64_t b = 0; b < nblocks; ++b) {
      std::int64_t dim, tag, param, n;
      if (!get_int(dim) || !get_int(tag) || !get_int(param) || !get_count(n) || dim < 0 || dim > 3)
        return bad("malformed node block header");
      const std::size_t first = d.node_tags.size();
      for (std::int64_t i = 0; i < n; ++i) {
        std::int64_t t;
        if (!get_int(t)) return bad("bad node tag");
        d.node_tags.push_back(t);
      }
      const int extra = param ? static_cast<int>(dim) : 0;
      for (std::int64_t i = 0; i < n; ++i) {
        double c[3], p;
        for (double& v : c)
          if (!tr.next_double(v))
            return bad("bad coordinate of node " + std::to_string(d.node_tags[first + i]));
        for (int k = 0; k < extra; ++k)
          if (!tr.next_double(p)) return bad("bad parametric coordinate");
        d.xyz.insert(d.xyz.end(), c, c + 3);
      }
    }
    if (static_cast<std::int64_t>(d.node_tags.size()) != nn)
      return bad("$Nodes declares " + std::to_string(nn) + " nodes but lists " +
                 std::to_string(d.node_tags.size()));
    return end_of("Nodes");
  }

  Status element_nodes(RawElem& e) {
    const int nn = nodes_of_type(e.type);
    if (nn == 0) return bad("unknown element type " + std::to_string(e.type));
    if (e.type != 5 && e.type != 3 && e.type != 15 && e.type != 1 && e.type != 8)
      return bad("element type " + std::to_string(e.type) +
                 " is not supported (only hexahedra, type 5, and quadrilaterals, type 3)");
    for (int k = 0; k < nn; ++k) {
      std::int64_t v;
      if (!get_int(v)) return bad("bad node of element " + std::to_string(e.tag));
      if (k < 8) e.nodes[k] = v;
    }
    return Status::Ok();
  }

  Status elements4() {
    std::int64_t nblocks, ne, lo, hi;
    if (!get_count(nblocks) || !get_count(ne) || !get_int(lo) || !get_int(hi))
      return bad("malformed $Elements header");
    std::int64_t seen = 0;
    for (std::int64_t b = 0; b < nblocks; ++b) {
      std::int64_t dim, tag, type, n;
      if (!get_int(dim) || !get_int(tag) || !get_int(type) || !get_count(n))
        return bad("malformed element block header");
      RawElem e;
      e.dim = static_cast<int>(dim);
      e.entity = tag;
      e.type = static_cast<int>(type);
      for (std::int64_t i = 0; i < n; ++i, ++seen) {
        if (!get_int(e.tag)) return bad("bad element tag");
        Status s = element_nodes(e);
        if (!s.ok()) return s;
        if (type == 5 || type == 3) d.elems.push_back(e);
      }
    }
    if (seen != ne)
      return bad("$Elements declares " + std::to_string(ne) + " elements but lists " +
                 std::to_string(seen));
    return end_of("Elements");
  }

  Status nodes2() {
    std::int64_t nn;
    if (!get_count(nn)) return bad("bad count in $Nodes");
    for (std::int64_t i = 0; i < nn; ++i) {
      std::int64_t t;
      double c[3];
      if (!get_int(t) || !tr.next_double(c[0]) || !tr.next_double(c[1]) || !tr.next_double(c[2]))
        return bad("malformed node line");
      d.node_tags.push_back(t);
      d.xyz.insert(d.xyz.end(), c, c + 3);
    }
    return end_of("Nodes");
  }

  Status elements2() {
    std::int64_t ne;
    if (!get_count(ne)) return bad("bad count in $Elements");
    for (std::int64_t i = 0; i < ne; ++i) {
      RawElem e;
      std::int64_t type, ntags;
      if (!get_int(e.tag) || !get_int(type) || !get_count(ntags))
        return bad("malformed element line");
      e.type = static_cast<int>(type);
      for (std::int64_t k = 0; k < ntags; ++k) {
        std::int64_t t;
        if (!get_int(t)) return bad("bad element tag list");
        if (k == 0) e.physical = t;
        if (k == 1) e.entity = t;
      }
      if (e.physical == 0) e.physical = -1;
      e.dim = type == 5 ? 3 : 2;
      Status s = element_nodes(e);
      if (!s.ok()) return s;
      if (type == 5 || type == 3) d.elems.push_back(e);
    }
    return end_of("Elements");
  }

  Status skip(const std::string& name) {
    std::string_view tok;
    while (tr.next(tok))
      if (tok == "$End" + name) return Status::Ok();
    return bad("section $" + name + " is not terminated");
  }

  Status run() {
    std::string_view tok;
    bool format_seen = false;
    while (tr.next(tok)) {
      if (!format_seen && tok != "$MeshFormat")
        return bad("not a Gmsh MSH file (no $MeshFormat first)");
      if (tok.size() < 2 || tok[0] != '$')
        return bad("expected a $Section, found '" + std::string(tok.substr(0, 40)) + "'");
      std::string name(tok.substr(1));
      Status s;
      if (name == "MeshFormat") {
        s = mesh_format();
        format_seen = true;
      } else if (name == "PhysicalNames")
        s = physical_names();
      else if (name == "Entities" && !d.v2)
        s = entities();
      else if (name == "Nodes")
        s = d.v2 ? nodes2() : nodes4();
      else if (name == "Elements")
        s = d.v2 ? elements2() : elements4();
      else
        s = skip(name);
      if (!s.ok()) return s;
    }
    if (!format_seen) return bad("not a Gmsh MSH file");
    return Status::Ok();
  }
};

// (hex, side) of every hex face keyed by its sorted corners, to turn quads back into side sets.
struct FaceIndex {
  std::vector<std::pair<std::array<Index, 4>, Index>> faces;  // key, hex * 6 + side
  explicit FaceIndex(const Mesh& m) {
    faces.reserve(6 * m.hexes.size());
    for (Index h = 0; h < m.num_hexes(); ++h)
      for (int s = 0; s < 6; ++s) {
        std::array<Index, 4> k;
        for (int j = 0; j < 4; ++j) k[j] = m.hexes[h][kHexFaces[s][j]];
        std::sort(k.begin(), k.end());
        faces.push_back({k, 6 * h + s});
      }
    std::sort(faces.begin(), faces.end());
  }
  // The hex side with these corners, preferring the one whose outward order matches the quad's.
  Index find(const Mesh& m, const Quad& q) const {
    std::array<Index, 4> k = q;
    std::sort(k.begin(), k.end());
    auto it = std::lower_bound(faces.begin(), faces.end(), std::make_pair(k, Index(-1)));
    Index first = kNone;
    for (; it != faces.end() && it->first == k; ++it) {
      if (first == kNone) first = it->second;
      const Index h = it->second / 6, s = it->second % 6;
      for (int r = 0; r < 4; ++r) {
        bool same = true;
        for (int j = 0; j < 4 && same; ++j) same = m.hexes[h][kHexFaces[s][(j + r) % 4]] == q[j];
        if (same) return it->second;
      }
    }
    return first;
  }
};

std::int64_t group_of(const MshData& d, const RawElem& e) {
  if (d.v2) return e.physical >= 0 ? e.physical : e.entity;
  auto it = d.entity_phys.find({e.dim, e.entity});
  return it != d.entity_phys.end() && !it->second.empty() ? it->second.front() : e.entity;
}

std::string group_name(const MshData& d, const RawElem& e, std::int64_t g, const char* prefix) {
  const bool physical =
      d.v2 ? e.physical >= 0
           : d.entity_phys.count({e.dim, e.entity}) && !d.entity_phys.at({e.dim, e.entity}).empty();
  auto it = d.phys_names.find({e.dim, g});
  if (physical && it != d.phys_names.end()) return it->second;
  return prefix + std::to_string(g);
}

Status add_hexes(const std::string& path, const MshData& d,
                 const std::vector<const RawElem*>& hexes,
                 const std::unordered_map<std::int64_t, Index>& node, Mesh& m) {
  std::map<std::int64_t, Index> block_of;
  for (const RawElem* e : hexes) {
    const std::int64_t g = group_of(d, *e);
    auto it = block_of.find(g);
    if (it == block_of.end()) {
      Block b;
      b.id = static_cast<Index>(g);
      b.name = group_name(d, *e, g, "volume");
      b.scheme = "read";
      it = block_of.emplace(g, static_cast<Index>(m.blocks.size())).first;
      m.blocks.push_back(b);
    }
    Hex h;
    for (int k = 0; k < 8; ++k) {
      auto n = node.find(e->nodes[k]);
      if (n == node.end())
        return Status::BadInput(path + ": element " + std::to_string(e->tag) +
                                " refers to undefined node " + std::to_string(e->nodes[k]));
      h[k] = n->second;
    }
    m.hexes.push_back(h);
    m.hex_block.push_back(it->second);
  }
  return Status::Ok();
}

Status add_quads(const std::string& path, const MshData& d,
                 const std::vector<const RawElem*>& quads,
                 const std::unordered_map<std::int64_t, Index>& node, Mesh& m) {
  FaceIndex faces(m);
  std::map<std::int64_t, std::size_t> set_of;
  for (const RawElem* e : quads) {
    Quad q;
    for (int k = 0; k < 4; ++k) {
      auto n = node.find(e->nodes[k]);
      if (n == node.end())
        return Status::BadInput(path + ": element " + std::to_string(e->tag) +
                                " refers to undefined node " + std::to_string(e->nodes[k]));
      q[k] = n->second;
    }
    const std::int64_t g = group_of(d, *e);
    const std::string name = group_name(d, *e, g, "surface");
    const Index hs = m.hexes.empty() ? kNone : faces.find(m, q);
    if (hs == kNone) {
      m.quads.push_back(q);
      m.quad_face.push_back(cad_face_of_name(name));
      continue;
    }
    auto it = set_of.find(g);
    if (it == set_of.end()) {
      SideSet ss;
      ss.id = static_cast<Index>(g);
      ss.name = name;
      ss.cad_face = cad_face_of_name(name);
      it = set_of.emplace(g, m.side_sets.size()).first;
      m.side_sets.push_back(ss);
    }
    m.side_sets[it->second].hex.push_back(hs / 6);
    m.side_sets[it->second].side.push_back(static_cast<std::int8_t>(hs % 6));
  }
  return Status::Ok();
}

Status build_msh_mesh(const std::string& path, const MshData& d, Mesh& m) {
  // Nodes in tag order (entity blocks list them grouped by entity).
  std::vector<std::size_t> order(d.node_tags.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return d.node_tags[a] < d.node_tags[b]; });
  std::unordered_map<std::int64_t, Index> node;
  m.nodes.resize(d.node_tags.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    const std::size_t k = order[i];
    if (!node.emplace(d.node_tags[k], static_cast<Index>(i)).second)
      return Status::BadInput(path + ": node tag " + std::to_string(d.node_tags[k]) +
                              " appears twice");
    m.nodes.x[i] = d.xyz[3 * k];
    m.nodes.y[i] = d.xyz[3 * k + 1];
    m.nodes.z[i] = d.xyz[3 * k + 2];
  }
  std::vector<const RawElem*> hexes, quads;
  for (const RawElem& e : d.elems) (e.type == 5 ? hexes : quads).push_back(&e);
  auto by_tag = [](const RawElem* a, const RawElem* b) { return a->tag < b->tag; };
  std::stable_sort(hexes.begin(), hexes.end(), by_tag);
  std::stable_sort(quads.begin(), quads.end(), by_tag);
  Status s = add_hexes(path, d, hexes, node, m);
  if (!s.ok()) return s;
  return add_quads(path, d, quads, node, m);
}

}  // namespace

Status read_msh(const std::string& path, Mesh& out) {
  std::string text;
  Status s = load_file(path, text);
  if (!s.ok()) return s;
  MshData d;
  Parser p{path, TokenReader(text), d};
  if (!(s = p.run()).ok()) return s;
  return build_msh_mesh(path, d, out);
}

}  // namespace geode::io
