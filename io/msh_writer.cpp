// Gmsh MSH 4.1 ASCII writer (Gmsh reference manual, section "MSH file format", version 4.1).
// One volume entity per Block (entity tag and physical tag = Block::id, physical name = its name);
// in a mesh with hexes, one surface entity per SideSet holding its hex faces as quads (type 3, in
// kHexFaces order, so outward), physical tag = SideSet::id, name = SideSet::name. A mesh with no
// hexes writes its quads instead, one surface entity per CAD face (tag and physical tag face+1,
// name "face<N>"; quads of unknown face in one more entity named "unassigned"). Not written: the
// quads of a mesh that also has hexes, node sets, node owners, block schemes and volumes.
// Nodes are classified on the first entity whose elements use them; node tag = index + 1,
// hex tag = index + 1.
#include <algorithm>
#include <array>
#include <limits>
#include <string>
#include <vector>

#include "io/formats.h"
#include "io/io_util.h"
#include "mesher/core/hex_table.h"

namespace geode::io {

namespace {

struct Entity {
  int dim = 3;
  Index tag = 0;       // entity tag
  Index physical = 0;  // physical group tag
  std::string name;
  int type = 5;  // Gmsh element type: 5 hex, 3 quad
  std::vector<std::int64_t> elem_tags;
  std::vector<std::array<Index, 8>> elems;  // first 4 used for quads
};

std::string quoted(const std::string& s) {
  std::string o = "\"";
  for (char c : s) o += (c == '"' || c == '\n') ? '\'' : c;
  return o + "\"";
}

std::vector<Entity> make_entities(const Mesh& mesh) {
  std::vector<Entity> ents;
  std::vector<int> of_block(mesh.blocks.size(), -1);
  for (std::size_t b = 0; b < mesh.blocks.size(); ++b) {
    Entity e;
    e.tag = e.physical = mesh.blocks[b].id;
    e.name = mesh.blocks[b].name.empty() ? "block" + std::to_string(e.tag) : mesh.blocks[b].name;
    of_block[b] = static_cast<int>(ents.size());
    ents.push_back(std::move(e));
  }
  for (std::size_t h = 0; h < mesh.hexes.size(); ++h) {
    Entity& e = ents[of_block[mesh.hex_block[h]]];
    e.elem_tags.push_back(static_cast<std::int64_t>(h) + 1);
    std::array<Index, 8> c;
    std::copy(mesh.hexes[h].begin(), mesh.hexes[h].end(), c.begin());
    e.elems.push_back(c);
  }
  std::int64_t next_tag = static_cast<std::int64_t>(mesh.hexes.size()) + 1;
  if (!mesh.hexes.empty()) {
    for (std::size_t k = 0; k < mesh.side_sets.size(); ++k) {
      const SideSet& ss = mesh.side_sets[k];
      Entity e;
      e.dim = 2;
      e.type = 3;
      e.tag = static_cast<Index>(k) + 1;
      e.physical = ss.id;
      e.name = ss.name.empty() ? "sideset" + std::to_string(ss.id) : ss.name;
      for (std::size_t i = 0; i < ss.hex.size(); ++i) {
        std::array<Index, 8> c{};
        for (int j = 0; j < 4; ++j) c[j] = mesh.hexes[ss.hex[i]][kHexFaces[ss.side[i]][j]];
        e.elems.push_back(c);
        e.elem_tags.push_back(next_tag++);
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
    e.type = 3;
    e.tag = e.physical = f >= 0 ? f + 1 : max_face + 2;
    e.name = f >= 0 ? "face" + std::to_string(f) : "unassigned";
    ents.push_back(std::move(e));
  }
  for (std::size_t q = 0; q < faces.size(); ++q) {
    std::size_t k = std::lower_bound(distinct.begin(), distinct.end(), faces[q]) - distinct.begin();
    std::array<Index, 8> c{};
    std::copy(mesh.quads[q].begin(), mesh.quads[q].end(), c.begin());
    ents[first + k].elems.push_back(c);
    ents[first + k].elem_tags.push_back(static_cast<std::int64_t>(q) + 1);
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
      const int nc = e.type == 5 ? 8 : 4;
      for (const auto& c : e.elems)
        for (int j = 0; j < nc; ++j) {
          const Vec3 p = mesh.nodes.point(c[j]);
          for (int a = 0; a < 3; ++a) {
            box[a] = std::min(box[a], p[a]);
            box[3 + a] = std::max(box[3 + a], p[a]);
          }
        }
      if (e.elems.empty()) box.fill(0.0);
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
    const int nc = ents[k].type == 5 ? 8 : 4;
    for (const auto& c : ents[k].elems)
      for (int j = 0; j < nc; ++j)
        if (owner[c[j]] < 0) owner[c[j]] = static_cast<int>(k);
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
    nblocks += !e.elems.empty();
    ne += e.elems.size();
  }
  o += "$Elements\n" + std::to_string(nblocks) + " " + std::to_string(ne) + " 1 " +
       std::to_string(ne) + "\n";
  for (const Entity& e : ents) {
    if (e.elems.empty()) continue;
    o += std::to_string(e.dim) + " " + std::to_string(e.tag) + " " + std::to_string(e.type) + " " +
         std::to_string(e.elems.size()) + "\n";
    const int nc = e.type == 5 ? 8 : 4;
    for (std::size_t i = 0; i < e.elems.size(); ++i) {
      append_int(o, e.elem_tags[i]);
      for (int j = 0; j < nc; ++j) {
        o += ' ';
        append_int(o, std::int64_t(e.elems[i][j]) + 1);
      }
      o += '\n';
    }
  }
  o += "$EndElements\n";
}

}  // namespace

Status write_msh(const std::string& tmp_path, const std::string& path, const Mesh& mesh,
                 const WriteOptions&) {
  std::vector<Entity> ents = make_entities(mesh);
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
