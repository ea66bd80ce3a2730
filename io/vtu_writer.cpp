// VTK XML UnstructuredGrid writer (VTK file formats, "XML File Formats", version 1.0): appended
// data in base64 (each array: base64 of its UInt64 byte count followed by its little-endian bytes),
// no compression. Not raw binary: meshio 5.0 (hence hexq.py) mislocates small arrays of raw
// appended files when it re-bases their offsets, so raw files with empty sets failed to read.
// Hexes are VTK_HEXAHEDRON (12) and quads VTK_QUAD (9) in our own corner order, which is VTK's;
// with WriteOptions::order2, VTK_QUADRATIC_HEXAHEDRON (25) and VTK_QUADRATIC_QUAD (23).
//
// Arrays: point data owner_dim, owner_id (Int32), owner_u, owner_v (Float64); cell data block
// (the Block::id of a hex, 0 for quads), cad_face (quads; -1 for hexes), scaled_jacobian when
// WriteOptions::cell_quality is given (NaN for quads when only hex values are given). geode's own
// metadata travels in FieldData so a read-back is lossless: geode_block_{id,volume,names,schemes},
// geode_side_set_{ids,cad_face,names} and geode_side_set_<id> (hex, side) pairs,
// geode_node_set_ids, geode_node_set_names and geode_node_set_<id>. Names are UInt8 arrays of
// '\n'-joined strings.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "io/formats.h"
#include "io/io_util.h"
#include "io/order2_nodes.h"
#include "io/vtu_data.h"

namespace geode::io {

namespace {

static_assert(sizeof(double) == 8, "Float64 must be a double");

bool little_endian() {
  const std::uint16_t one = 1;
  unsigned char b;
  std::memcpy(&b, &one, 1);
  return b == 1;
}

// One DataArray of the appended block; `bytes` is its raw little-endian payload, or, when `make`
// is set, the payload of `size` bytes that make() returns when the array is written (the large
// geometry arrays are made one at a time, after the header: made up front they were 135 MB at
// 913,752 hexes, and they set the process's peak memory in the write).
struct Array {
  std::string type;  // VTK type name
  std::string name;
  int components = 1;
  std::string bytes;
  std::function<std::string()> make;
  std::size_t size = 0;
  std::size_t byte_count() const { return make ? size : bytes.size(); }
};

template <class T>
Array make_array(const char* type, std::string name, const std::vector<T>& v, int comps = 1) {
  Array a{type, std::move(name), comps, std::string(v.size() * sizeof(T), '\0'), {}, 0};
  if (!v.empty()) std::memcpy(a.bytes.data(), v.data(), a.bytes.size());
  return a;
}

Array names_array(std::string name, const std::vector<std::string>& names) {
  std::vector<std::uint8_t> b;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i) b.push_back('\n');
    for (char c : names[i]) b.push_back(c == '\n' ? ' ' : static_cast<std::uint8_t>(c));
  }
  return make_array("UInt8", std::move(name), b);
}

std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

// Appends the DataArray tags of `arrays` to `xml`, advancing `offset` through the appended block.
void declare(std::string& xml, const std::vector<Array>& arrays, std::uint64_t& offset,
             const char* indent, bool field_data) {
  for (const Array& a : arrays) {
    xml += indent;
    xml += "<DataArray type=\"" + a.type + "\" Name=\"" + xml_escape(a.name) + "\"";
    if (a.components != 1) xml += " NumberOfComponents=\"" + std::to_string(a.components) + "\"";
    if (field_data) {
      std::size_t item = a.type == "UInt8" ? 1 : a.type == "Int32" ? 4 : 8;
      xml += " NumberOfTuples=\"" + std::to_string(a.byte_count() / item / a.components) + "\"";
    }
    xml += " format=\"appended\" offset=\"" + std::to_string(offset) + "\"/>\n";
    offset += (8 + a.byte_count() + 2) / 3 * 4;  // base64 length of header + data
  }
}

std::vector<Array> field_arrays(const Mesh& mesh) {
  std::vector<Array> f;
  std::vector<std::int32_t> bid, bvol;
  std::vector<std::string> bnames, bschemes;
  for (const Block& b : mesh.blocks) {
    bid.push_back(b.id);
    bvol.push_back(b.volume);
    bnames.push_back(b.name);
    bschemes.push_back(b.scheme);
  }
  f.push_back(make_array("Int32", "geode_block_id", bid));
  f.push_back(make_array("Int32", "geode_block_volume", bvol));
  f.push_back(names_array("geode_block_names", bnames));
  f.push_back(names_array("geode_block_schemes", bschemes));
  std::vector<std::int32_t> sid, sface;
  std::vector<std::string> snames;
  for (const SideSet& s : mesh.side_sets) {
    sid.push_back(s.id);
    sface.push_back(s.cad_face);
    snames.push_back(s.name);
  }
  f.push_back(make_array("Int32", "geode_side_set_ids", sid));
  f.push_back(make_array("Int32", "geode_side_set_cad_face", sface));
  f.push_back(names_array("geode_side_set_names", snames));
  for (std::size_t k = 0; k < mesh.side_sets.size(); ++k) {
    const SideSet& s = mesh.side_sets[k];
    std::vector<std::int32_t> pairs;
    for (std::size_t i = 0; i < s.hex.size(); ++i) {
      pairs.push_back(s.hex[i]);
      pairs.push_back(s.side[i]);
    }
    f.push_back(make_array("Int32", "geode_side_set_" + std::to_string(k), pairs, 2));
  }
  std::vector<std::int32_t> nid;
  std::vector<std::string> nnames;
  for (const NodeSet& n : mesh.node_sets) {
    nid.push_back(n.id);
    nnames.push_back(n.name);
  }
  f.push_back(make_array("Int32", "geode_node_set_ids", nid));
  f.push_back(names_array("geode_node_set_names", nnames));
  for (std::size_t k = 0; k < mesh.node_sets.size(); ++k)
    f.push_back(
        make_array("Int32", "geode_node_set_" + std::to_string(k), mesh.node_sets[k].nodes));
  return f;
}

std::vector<Array> point_arrays(const Nodes& nd) {
  std::vector<std::int32_t> dim(nd.owner_dim.size());
  for (std::size_t i = 0; i < dim.size(); ++i) dim[i] = static_cast<std::int32_t>(nd.owner_dim[i]);
  return {make_array("Int32", "owner_dim", dim), make_array("Int32", "owner_id", nd.owner_id),
          make_array("Float64", "owner_u", nd.u), make_array("Float64", "owner_v", nd.v)};
}

std::vector<Array> cell_arrays(const Mesh& mesh, const WriteOptions& opt) {
  const std::size_t nh = mesh.hexes.size(), nq = mesh.quads.size();
  std::vector<std::int32_t> block(nh + nq, 0), face(nh + nq, -1);
  for (std::size_t h = 0; h < nh; ++h) block[h] = mesh.blocks[mesh.hex_block[h]].id;
  for (std::size_t q = 0; q < nq; ++q)
    face[nh + q] = mesh.quad_face.empty() ? -1 : mesh.quad_face[q];
  std::vector<Array> c{make_array("Int32", "block", block)};
  if (nq) c.push_back(make_array("Int32", "cad_face", face));
  if (!opt.cell_quality.empty()) {
    std::vector<double> sj(nh + nq, std::nan(""));
    for (std::size_t i = 0; i < opt.cell_quality.size() && i < sj.size(); ++i)
      sj[i] = opt.cell_quality[i];
    c.push_back(make_array("Float64", "scaled_jacobian", sj));
  }
  return c;
}

// Little-endian bytes of a T, appended to s.
template <class T>
void append_bytes(std::string& s, T v) {
  s.append(reinterpret_cast<const char*>(&v), sizeof v);
}

// The points, connectivity, offsets and types, each made when it is written (Array::make).
std::vector<Array> geometry_arrays(const Mesh& mesh, const WriteOptions& opt, Array& points) {
  const Nodes& nd = mesh.nodes;
  points = {"Float64", "Points", 3, std::string(), [&nd] {
              std::string b;
              b.reserve(24 * static_cast<std::size_t>(nd.size()));
              for (Index i = 0; i < nd.size(); ++i) {
                append_bytes(b, nd.x[i]);
                append_bytes(b, nd.y[i]);
                append_bytes(b, nd.z[i]);
              }
              return b;
            }, 24 * static_cast<std::size_t>(nd.size())};
  const bool o2 = opt.order2 != nullptr;
  const std::size_t nh = mesh.hexes.size(), nq = mesh.quads.size();
  const std::size_t ch = o2 ? 20 : 8, cq = o2 ? 8 : 4;  // corners of a hex, of a quad
  Array conn{"Int64", "connectivity", 1, std::string(), [&mesh, &opt] {
               std::string b;
               std::vector<Index> el;
               for (Index h = 0; h < mesh.num_hexes(); ++h) {
                 hex_nodes(mesh, opt.order2, h, kVtkHex20, el);
                 for (Index v : el) append_bytes(b, static_cast<std::int64_t>(v));
               }
               for (Index q = 0; q < mesh.num_quads(); ++q) {
                 quad_nodes(mesh, opt.order2, q, el);
                 for (Index v : el) append_bytes(b, static_cast<std::int64_t>(v));
               }
               return b;
             }, 8 * (ch * nh + cq * nq)};
  Array offsets{"Int64", "offsets", 1, std::string(), [nh, nq, ch, cq] {
                  std::string b;
                  std::int64_t count = 0;
                  for (std::size_t e = 0; e < nh + nq; ++e)
                    append_bytes(b, count += static_cast<std::int64_t>(e < nh ? ch : cq));
                  return b;
                }, 8 * (nh + nq)};
  Array types{"UInt8", "types", 1, std::string(), [nh, nq, o2] {
                // VTK_QUADRATIC_HEXAHEDRON, VTK_HEXAHEDRON; VTK_QUADRATIC_QUAD, VTK_QUAD
                std::string b(nh, static_cast<char>(o2 ? 25 : 12));
                b.append(nq, static_cast<char>(o2 ? 23 : 9));
                return b;
              }, nh + nq};
  std::vector<Array> cells;
  cells.push_back(std::move(conn));
  cells.push_back(std::move(offsets));
  cells.push_back(std::move(types));
  return cells;
}

// Writes base64(UInt64 byte count, then a.bytes) to f in chunks of 3 * 2^16 bytes (so only the
// last chunk is padded), then frees a.bytes. False on a write error.
bool append_base64(Array& a, std::FILE* f) {
  if (a.make) {
    a.bytes = a.make();
    if (a.bytes.size() != a.size) return false;  // the header declared another length
  }
  const std::uint64_t n = a.bytes.size();
  std::string chunk(reinterpret_cast<const char*>(&n), 8), text;
  constexpr std::size_t kChunk = 3 * 65536;
  std::size_t at = 0;
  bool ok = true;
  for (;;) {
    const std::size_t take = std::min(kChunk - chunk.size(), a.bytes.size() - at);
    chunk.append(a.bytes, at, take);
    at += take;
    text.clear();
    vtu::base64_encode(chunk, text);
    ok = std::fwrite(text.data(), 1, text.size(), f) == text.size() && ok;
    chunk.clear();
    if (at == a.bytes.size()) break;
  }
  std::string().swap(a.bytes);
  return ok;
}

}  // namespace

Status write_vtu(const std::string& tmp_path, const std::string& path, const Mesh& mesh,
                 const WriteOptions& opt) {
  if (!little_endian())
    return Status::Internal(path + ": the VTU writer assumes a little-endian host");
  std::vector<Array> field = field_arrays(mesh), pdata = point_arrays(mesh.nodes),
                     cdata = cell_arrays(mesh, opt);
  Array points;
  std::vector<Array> cells = geometry_arrays(mesh, opt, points);
  std::uint64_t off = 0;
  std::string x =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\""
      " header_type=\"UInt64\">\n  <UnstructuredGrid>\n    <FieldData>\n";
  declare(x, field, off, "      ", true);
  x += "    </FieldData>\n    <Piece NumberOfPoints=\"" + std::to_string(mesh.nodes.size()) +
       "\" NumberOfCells=\"" + std::to_string(mesh.hexes.size() + mesh.quads.size()) + "\">\n";
  x += "      <PointData>\n";
  declare(x, pdata, off, "        ", false);
  x += "      </PointData>\n      <CellData>\n";
  declare(x, cdata, off, "        ", false);
  x += "      </CellData>\n      <Points>\n";
  declare(x, {points}, off, "        ", false);
  x += "      </Points>\n      <Cells>\n";
  declare(x, cells, off, "        ", false);
  x += "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n  <AppendedData "
       "encoding=\"base64\">\n   _";
  // The appended block goes to the file array by array, each array freed once written: holding
  // the whole base64 text and a copy of each array doubled the writer's memory (cylinder.brep at
  // 913,752 hexes: the process peak rose from 428 to 581 MB in the write).
  return write_file(tmp_path, path, [&](std::FILE* f) {
    bool ok = std::fwrite(x.data(), 1, x.size(), f) == x.size();
    for (std::vector<Array>* group : {&field, &pdata, &cdata})
      for (Array& a : *group) ok = append_base64(a, f) && ok;
    ok = append_base64(points, f) && ok;
    for (Array& a : cells) ok = append_base64(a, f) && ok;
    const char* tail = "\n  </AppendedData>\n</VTKFile>\n";
    return std::fputs(tail, f) >= 0 && ok;
  });
}

}  // namespace geode::io
