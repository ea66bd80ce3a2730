// Abaqus/CalculiX input writer: *NODE; *ELEMENT, TYPE=C3D8 with ELSET = block name per Block;
// quads as *ELEMENT, TYPE=S4 with ELSET "face<N>" per CAD face; one element-based *SURFACE per
// side set (lines "element, S<k>", faces per abaqus_faces.h); *NSET per node set. Labels are made
// valid Abaqus names (letters, digits, '_', starting with a letter, at most 80 characters, unique);
// exact ids and names go in "**geode" comment lines, which Abaqus ignores and read_inp() uses.
// With WriteOptions::order2: C3D20 and S8R (io/order2_nodes.h).
// Hex element id = hex index + 1; quad element id = #hexes + quad index + 1; node id = index + 1.
#include <algorithm>
#include <cctype>
#include <set>
#include <string>
#include <vector>

#include "io/abaqus_faces.h"
#include "io/formats.h"
#include "io/io_util.h"
#include "io/order2_nodes.h"

namespace geode::io {

namespace {

class Labels {
 public:
  std::string make(const std::string& want, const std::string& fallback) {
    std::string s;
    for (char c : want) s += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0])))
      s = fallback + (s.empty() ? "" : "_" + s);
    if (s.size() > 72) s.resize(72);
    std::string u = s;
    for (int k = 2; used_.count(to_upper(u)); ++k) u = s + "_" + std::to_string(k);
    used_.insert(to_upper(u));
    return u;
  }

 private:
  std::set<std::string> used_;
};

std::string one_line(const std::string& s) {
  std::string o = s;
  std::replace(o.begin(), o.end(), '\n', ' ');
  std::replace(o.begin(), o.end(), '\r', ' ');
  return o;
}

void write_ids(std::string& o, const std::vector<std::int64_t>& ids) {
  for (std::size_t i = 0; i < ids.size(); ++i) {
    append_int(o, ids[i]);
    o += (i + 1 == ids.size() || i % 16 == 15) ? "\n" : ", ";
  }
}

// One element line: id, then the 1-based node ids. Abaqus allows at most 16 entries on a data
// line, so a 20-node element continues on a second line (a line ending in a comma continues).
void write_element(std::string& o, std::int64_t id, const std::vector<Index>& nodes) {
  append_int(o, id);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    o += i == 15 ? ",\n" : ", ";
    append_int(o, std::int64_t(nodes[i]) + 1);
  }
  o += '\n';
}

void write_elements(std::string& o, const Mesh& mesh, const MidEdgeNodes* o2, Labels& labels) {
  std::vector<std::vector<Index>> of_block(mesh.blocks.size());
  for (std::size_t h = 0; h < mesh.hexes.size(); ++h)
    of_block[mesh.hex_block[h]].push_back(static_cast<Index>(h));
  for (std::size_t b = 0; b < mesh.blocks.size(); ++b) {
    const Block& blk = mesh.blocks[b];
    o += "**geode block id=" + std::to_string(blk.id) + " volume=" + std::to_string(blk.volume) +
         " scheme=" + (blk.scheme.empty() ? "-" : one_line(blk.scheme)) +
         " name=" + one_line(blk.name) + "\n";
    o += std::string("*ELEMENT, TYPE=") + (o2 ? "C3D20" : "C3D8") +
         ", ELSET=" + labels.make(blk.name, "BLOCK" + std::to_string(blk.id)) + "\n";
    std::vector<Index> el;
    for (Index h : of_block[b]) {
      hex_nodes(mesh, o2, h, kAbaqusHex20, el);
      write_element(o, static_cast<std::int64_t>(h) + 1, el);
    }
  }
  std::vector<Index> faces(mesh.quads.size(), kNone);
  if (!mesh.quad_face.empty()) faces = mesh.quad_face;
  std::vector<Index> distinct = faces;
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  std::vector<std::vector<Index>> of_face(distinct.size());
  for (std::size_t q = 0; q < faces.size(); ++q)
    of_face[std::lower_bound(distinct.begin(), distinct.end(), faces[q]) - distinct.begin()]
        .push_back(static_cast<Index>(q));
  for (std::size_t k = 0; k < distinct.size(); ++k) {
    const Index f = distinct[k];
    o += "**geode quads face=" + std::to_string(f) + "\n";
    o += std::string("*ELEMENT, TYPE=") + (o2 ? "S8R" : "S4") + ", ELSET=" +
         labels.make(f >= 0 ? "face" + std::to_string(f) : "unassigned", "QUADS") + "\n";
    std::vector<Index> el;
    for (Index q : of_face[k]) {
      quad_nodes(mesh, o2, q, el);
      write_element(o, static_cast<std::int64_t>(mesh.hexes.size() + q) + 1, el);
    }
  }
}

}  // namespace

Status write_inp(const std::string& tmp_path, const std::string& path, const Mesh& mesh,
                 const WriteOptions& opt) {
  Labels labels;
  std::string o =
      "** Abaqus input file written by geode\n*HEADING\n" + one_line(opt.title) + "\n*NODE\n";
  for (Index i = 0; i < mesh.nodes.size(); ++i) {
    append_int(o, std::int64_t(i) + 1);
    o += ", ";
    append_double(o, mesh.nodes.x[i]);
    o += ", ";
    append_double(o, mesh.nodes.y[i]);
    o += ", ";
    append_double(o, mesh.nodes.z[i]);
    o += '\n';
  }
  write_elements(o, mesh, opt.order2, labels);
  for (const SideSet& ss : mesh.side_sets) {
    o += "**geode sideset id=" + std::to_string(ss.id) +
         " cad_face=" + std::to_string(ss.cad_face) + " name=" + one_line(ss.name) + "\n";
    o += "*SURFACE, TYPE=ELEMENT, NAME=" + labels.make(ss.name, "SURF" + std::to_string(ss.id)) +
         "\n";
    for (std::size_t k = 0; k < ss.hex.size(); ++k) {
      append_int(o, std::int64_t(ss.hex[k]) + 1);
      o += ", S" + std::to_string(kAbaqusFaceOfSide[ss.side[k]]) + "\n";
    }
  }
  for (const NodeSet& ns : mesh.node_sets) {
    o += "**geode nodeset id=" + std::to_string(ns.id) + " name=" + one_line(ns.name) + "\n";
    o += "*NSET, NSET=" + labels.make(ns.name, "NSET" + std::to_string(ns.id)) + "\n";
    std::vector<std::int64_t> ids(ns.nodes.begin(), ns.nodes.end());
    for (auto& v : ids) ++v;
    write_ids(o, ids);
  }
  return write_text_file(tmp_path, path, o);
}

}  // namespace geode::io
