// Gmsh MSH 4.1 ASCII writer (Gmsh reference manual, section "MSH file format", version 4.1).
// One volume entity per Block (entity tag and physical tag = Block::id, physical name = its name);
// in a mesh with hexes, one surface entity per SideSet holding its hex faces as quads (type 3, in
// kHexFaces order, so outward), physical tag = SideSet::id, name = SideSet::name. A mesh with no
// hexes writes its quads instead, one surface entity per CAD face (tag and physical tag face+1,
// name "face<N>"; quads of unknown face in one more entity named "unassigned"). Not written: the
// quads of a mesh that also has hexes, node sets, node owners, block schemes and volumes.
// With WriteOptions::order2: hex20 (17) and quad8 (16) in Gmsh's node order (io/order2_nodes.h).
// Nodes are classified on the first entity whose elements use them; node tag = index + 1,
// hex tag = index + 1.
#include <algorithm>
#include <array>
#include <limits>
#include <string>
#include <vector>

#include "io/formats.h"
#include "io/io_util.h"
#include "io/order2_nodes.h"
#include "mesher/core/hex_table.h"

namespace geode::io {

namespace {

struct Entity {
  int dim = 3;
  Index tag = 0;       // entity tag
  Index physical = 0;  // physical group tag
  std::string name;
  int type = 5;  // Gmsh element type: 5 hex, 3 quad, 17 hex20, 16 quad8
  int npe = 8;   // nodes per element
  std::vector<std::int64_t> elem_tags;
  std::vector<Index> conn;  // npe node indices per element, in Gmsh's node order
  std::size_t size() const { return elem_tags.size(); }
  void add(std::int64_t tag, const std::vector<Index>& nodes) {
    elem_tags.push_back(tag);
    conn.insert(conn.end(), nodes.begin(), nodes.end());
  }
};

std::string quoted(const std::string& s) {
  std::string o = "\"";
  for (char c : s) o += (c == '"' || c == '\n') ? '\'' : c;
  return o + "\"";
}

std::vector<Entity> make_entities(const Mesh& mesh, const MidEdgeNodes* o2) {
  std::vector<Entity> ents;
  std::vector<int> of_block(mesh.blocks.size(), -1);
  for (std::size_t b = 0; b < mesh.blocks.size(); ++b) {
    Entity e;
    e.tag = e.physical = mesh.blocks[b].id;
    e.name = mesh.blocks[b].name.empty() ? "block" + std::to_string(e.tag) : mesh.blocks[b].name;
    e.type = o2 ? 17 : 5;
    e.npe = o2 ? 20 : 8;
    of_block[b] = static_cast<int>(ents.size());
    ents.push_back(std::move(e));
  }
  std::vector<Index> el;
  for (Index h = 0; h < mesh.num_hexes(); ++h) {
    hex_nodes(mesh, o2, h, kGmshHex20, el);
    ents[of_block[mesh.hex_block[h]]].add(static_cast<std::int64_t>(h) + 1, el);
  }
  std::int64_t next_tag = static_cast<std::int64_t>(mesh.hexes.size()) + 1;
  if (!mesh.hexes.empty()) {
    for (std::size_t k = 0; k < mesh.side_sets.size(); ++k) {
      const SideSet& ss = mesh.side_sets[k];
      Entity e;
      e.dim = 2;
      e.type = o2 ? 16 : 3;
      e.npe = o2 ? 8 : 4;
      e.tag = static_cast<Index>(k) + 1;
      e.physical = ss.id;
      e.name = ss.name.empty() ? "sideset" + std::to_string(ss.id) : ss.name;
      for (std::size_t i = 0; i < ss.hex.size(); ++i) {
        hex_side_nodes(mesh, o2, ss.hex[i], ss.side[i], el);
        e.add(next_tag++, el);
      }
      ents.push_back(std::move(e));
    }
    return ents;
  }
  Index max_face = -1;
  for (Index f : mesh.quad_face) max_face = std::max(max_face, f);
  std::vector<Index> faces(mesh.quads.size());
  for (std::size_t q = 0; q < faces.size(); ++q)
    faces[q] = mesh.quad_face.empty() ? kNone : mesh.quad_face[q];
  std::vector<Index> distinct = faces;
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  const std::size_t first = ents.size();
  for (Index f : distinct) {
    Entity e;
    e.dim = 2;
    e.type = o2 ? 16 : 3;
    e.npe = o2 ? 8 : 4;
    e.tag = e.physical = f >= 0 ? f + 1 : max_face + 2;
    e.name = f >= 0 ? "face" + std::to_string(f) : "unassigned";
    ents.push_back(std::move(e));
  }
  for (std::size_t q = 0; q < faces.size(); ++q) {
    std::size_t k = std::lower_bound(distinct.begin(), distinct.end(), faces[q]) - distinct.begin();
    quad_nodes(mesh, o2, static_cast<Index>(q), el);
    ents[first + k].add(static_cast<std::int64_t>(q) + 1, el);
  }
  return ents;
}

void write_entities(std::string& o, const Mesh& mesh, const std::vector<Entity>& ents) {
  std::size_t ns = 0, nv = 0;
  for (const Entity& e : ents) (e.dim == 3 ? nv : ns)++;
  o += "$Entities\n0 0 " + std::to_string(ns) + " " + std::to_string(nv) + "\n";
  for (int dim : {2, 3})
    for (const Entity& e : ents) {
      if (e.dim != dim) continue;
      const double inf = std::numeric_limits<double>::infinity();
      std::array<double, 6> box{inf, inf, inf, -inf, -inf, -inf};
      for (Index n : e.conn) {
        const Vec3 p = mesh.nodes.point(n);
        for (int a = 0; a < 3; ++a) {
          box[a] = std::min(box[a], p[a]);
          box[3 + a] = std::max(box[3 + a], p[a]);
        }
      }
      if (e.conn.empty()) box.fill(0.0);
      append_int(o, e.tag);
      for (double b : box) {
        o += ' ';
        append_double(o, b);
      }
      o += " 1 ";
      append_int(o, e.physical);
      o += " 0\n";
    }
  o += "$EndEntities\n";
}

void write_nodes(std::string& o, const Mesh& mesh, const std::vector<Entity>& ents) {
  const Index nn = mesh.nodes.size();
  std::vector<int> owner(nn, -1);
  for (std::size_t k = 0; k < ents.size(); ++k) {
    for (Index n : ents[k].conn)
      if (owner[n] < 0) owner[n] = static_cast<int>(k);
  }
  for (Index i = 0; i < nn; ++i)
    if (owner[i] < 0) owner[i] = 0;  // unused nodes: on the first entity
  std::vector<std::vector<Index>> by(ents.size());
  for (Index i = 0; i < nn; ++i) by[owner[i]].push_back(i);
  std::size_t nblocks = 0;
  for (const auto& b : by) nblocks += !b.empty();
  o += "$Nodes\n" + std::to_string(nblocks) + " " + std::to_string(nn) + " 1 " +
       std::to_string(nn) + "\n";
  for (std::size_t k = 0; k < ents.size(); ++k) {
    if (by[k].empty()) continue;
    o += std::to_string(ents[k].dim) + " " + std::to_string(ents[k].tag) + " 0 " +
         std::to_string(by[k].size()) + "\n";
    for (Index i : by[k]) {
      append_int(o, std::int64_t(i) + 1);
      o += '\n';
    }
    for (Index i : by[k]) {
      append_double(o, mesh.nodes.x[i]);
      o += ' ';
      append_double(o, mesh.nodes.y[i]);
      o += ' ';
      append_double(o, mesh.nodes.z[i]);
      o += '\n';
    }
  }
  o += "$EndNodes\n";
}

void write_elements(std::string& o, const std::vector<Entity>& ents) {
  std::size_t nblocks = 0, ne = 0;
  for (const Entity& e : ents) {
    nblocks += e.size() > 0;
    ne += e.size();
  }
  o += "$Elements\n" + std::to_string(nblocks) + " " + std::to_string(ne) + " 1 " +
       std::to_string(ne) + "\n";
  for (const Entity& e : ents) {
    if (e.size() == 0) continue;
    o += std::to_string(e.dim) + " " + std::to_string(e.tag) + " " + std::to_string(e.type) + " " +
         std::to_string(e.size()) + "\n";
    for (std::size_t i = 0; i < e.size(); ++i) {
      append_int(o, e.elem_tags[i]);
      for (int j = 0; j < e.npe; ++j) {
        o += ' ';
        append_int(o, std::int64_t(e.conn[i * e.npe + j]) + 1);
      }
      o += '\n';
    }
  }
  o += "$EndElements\n";
}

}  // namespace

Status write_msh(const std::string& tmp_path, const std::string& path, const Mesh& mesh,
                 const WriteOptions& opt) {
  std::vector<Entity> ents = make_entities(mesh, opt.order2);
  std::string o = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n";
  o += std::to_string(ents.size()) + "\n";
  for (const Entity& e : ents)
    o += std::to_string(e.dim) + " " + std::to_string(e.physical) + " " + quoted(e.name) + "\n";
  o += "$EndPhysicalNames\n";
  write_entities(o, mesh, ents);
  write_nodes(o, mesh, ents);
  write_elements(o, ents);
  return write_text_file(tmp_path, path, o);
}

}  // namespace geode::io
