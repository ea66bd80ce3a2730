// VTK XML UnstructuredGrid reader: ascii, inline base64 and appended (raw or base64) DataArrays,
// UInt32 or UInt64 headers, either byte order, several Pieces; no compression. Cells must be
// VTK_HEXAHEDRON (12) or VTK_QUAD (9). Reads geode's own arrays (see vtu_writer.cpp) where present.
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "io/formats.h"
#include "io/io_util.h"
#include "io/vtu_data.h"

namespace geode::io {

namespace {

using vtu::Tag;

struct Piece {
  std::int64_t num_points = -1, num_cells = -1;
  std::vector<double> points, conn, offsets, types;
  std::map<std::string, std::vector<double>> point_data, cell_data;
};

struct VtuFile {
  std::vector<Piece> pieces;
  std::map<std::string, std::vector<double>> field;
};

std::string attr(const Tag& t, const char* k) {
  auto it = t.attr.find(k);
  return it == t.attr.end() ? std::string() : it->second;
}

// Splits the file into its XML part and the appended block and reads the encoding attributes.
Status split_file(const std::string& path, const std::string& text, std::string_view& xml,
                  vtu::Encoding& enc) {
  if (text.find("<VTKFile") == std::string::npos)
    return Status::BadInput(path + ": not a VTK XML file (no <VTKFile> element)");
  xml = text;
  std::size_t app = text.find("<AppendedData");
  if (app != std::string::npos) {
    std::size_t close = text.find('>', app);
    std::size_t us = close == std::string::npos ? close : text.find('_', close);
    if (us == std::string::npos) return Status::BadInput(path + ": malformed <AppendedData>");
    std::string head = text.substr(app, close - app);
    enc.appended_base64 = head.find("base64") != std::string::npos;
    enc.appended = std::string_view(text).substr(us + 1);
    xml = std::string_view(text).substr(0, app);
  }
  return Status::Ok();
}

Status parse_root(const std::string& path, const Tag& root, vtu::Encoding& enc) {
  if (attr(root, "type") != "UnstructuredGrid")
    return Status::BadInput(path + ": VTK file of type '" + attr(root, "type") +
                            "', expected UnstructuredGrid");
  if (!attr(root, "compressor").empty())
    return Status::BadInput(path + ": compressed VTU (" + attr(root, "compressor") +
                            ") is not supported; write it uncompressed");
  enc.big_endian = attr(root, "byte_order") == "BigEndian";
  std::string ht = attr(root, "header_type");
  if (ht == "UInt64")
    enc.header_bytes = 8;
  else if (ht.empty() || ht == "UInt32")
    enc.header_bytes = 4;
  else
    return Status::BadInput(path + ": unsupported header_type " + ht);
  return Status::Ok();
}

Status parse_tags(const std::string& path, const std::vector<Tag>& tags, vtu::Encoding& enc,
                  VtuFile& f) {
  std::vector<std::string> stack;
  bool root_seen = false;
  for (const Tag& t : tags) {
    if (t.closing) {
      if (stack.empty() || stack.back() != t.name)
        return Status::BadInput(path + ": mismatched </" + t.name + ">");
      stack.pop_back();
      continue;
    }
    if (t.name == "VTKFile") {
      Status s = parse_root(path, t, enc);
      if (!s.ok()) return s;
      root_seen = true;
    } else if (t.name == "Piece") {
      Piece p;
      if (!parse_int(attr(t, "NumberOfPoints"), p.num_points) || p.num_points < 0 ||
          !parse_int(attr(t, "NumberOfCells"), p.num_cells) || p.num_cells < 0)
        return Status::BadInput(path + ": <Piece> without valid NumberOfPoints/NumberOfCells");
      f.pieces.push_back(std::move(p));
    } else if (t.name == "DataArray") {
      if (!root_seen) return Status::BadInput(path + ": DataArray outside <VTKFile>");
      std::vector<double> data;
      std::string err;
      if (!vtu::decode(t, enc, data, err)) return Status::BadInput(path + ": " + err);
      const std::string parent = stack.empty() ? "" : stack.back(), name = attr(t, "Name");
      if (parent == "FieldData") {
        f.field[name] = std::move(data);
      } else if (f.pieces.empty())
        return Status::BadInput(path + ": DataArray outside a <Piece>");
      else {
        Piece& p = f.pieces.back();
        if (parent == "Points")
          p.points = std::move(data);
        else if (parent == "Cells" && name == "connectivity")
          p.conn = std::move(data);
        else if (parent == "Cells" && name == "offsets")
          p.offsets = std::move(data);
        else if (parent == "Cells" && name == "types")
          p.types = std::move(data);
        else if (parent == "PointData")
          p.point_data[name] = std::move(data);
        else if (parent == "CellData")
          p.cell_data[name] = std::move(data);
      }
    }
    if (!t.self_closing) stack.push_back(t.name);
  }
  if (!root_seen) return Status::BadInput(path + ": no <VTKFile> element");
  if (f.pieces.empty()) return Status::BadInput(path + ": no <Piece> in the file");
  return Status::Ok();
}

bool is_index(double v, double limit) { return v >= 0 && v < limit && v == std::floor(v); }

// Appends one piece's nodes, hexes and quads (cell data "block" and "cad_face" into raw ids).
Status add_piece(const std::string& path, const Piece& p, Mesh& m,
                 std::vector<double>& hex_block_id) {
  const std::size_t np = static_cast<std::size_t>(p.num_points),
                    nc = static_cast<std::size_t>(p.num_cells);
  if (p.points.size() != 3 * np)
    return Status::BadInput(path + ": Points has " + std::to_string(p.points.size()) +
                            " values for " + std::to_string(np) + " points (3 each)");
  if (p.offsets.size() != nc || p.types.size() != nc)
    return Status::BadInput(
        path + ": Cells offsets/types do not match NumberOfCells=" + std::to_string(nc));
  const Index base = m.nodes.size();
  m.nodes.resize(base + np);
  auto pd = [&](const char* n) {
    auto it = p.point_data.find(n);
    return it != p.point_data.end() && it->second.size() == np ? &it->second : nullptr;
  };
  const std::vector<double>*od = pd("owner_dim"), *oi = pd("owner_id"), *ou = pd("owner_u"),
        *ov = pd("owner_v");
  for (std::size_t i = 0; i < np; ++i) {
    m.nodes.x[base + i] = p.points[3 * i];
    m.nodes.y[base + i] = p.points[3 * i + 1];
    m.nodes.z[base + i] = p.points[3 * i + 2];
    if (od && (*od)[i] >= -1 && (*od)[i] <= 3)
      m.nodes.owner_dim[base + i] = static_cast<OwnerDim>(static_cast<int>((*od)[i]));
    if (oi && std::abs((*oi)[i]) < 2.2e9) m.nodes.owner_id[base + i] = static_cast<Index>((*oi)[i]);
    if (ou) m.nodes.u[base + i] = (*ou)[i];
    if (ov) m.nodes.v[base + i] = (*ov)[i];
  }
  auto cd = [&](const char* n) {
    auto it = p.cell_data.find(n);
    return it != p.cell_data.end() && it->second.size() == nc ? &it->second : nullptr;
  };
  const std::vector<double>*block = cd("block"), *face = cd("cad_face");
  double start = 0;
  for (std::size_t c = 0; c < nc; ++c) {
    const double end = p.offsets[c];
    if (!(end >= start && end <= static_cast<double>(p.conn.size()) && end == std::floor(end)))
      return Status::BadInput(path + ": cell " + std::to_string(c + 1) + " has a bad offset");
    const std::size_t s = static_cast<std::size_t>(start),
                      len = static_cast<std::size_t>(end - start);
    const int type = static_cast<int>(p.types[c]);
    if (!((type == 12 && len == 8) || (type == 9 && len == 4)))
      return Status::BadInput(
          path + ": cell " + std::to_string(c + 1) + " is VTK type " + std::to_string(type) +
          " with " + std::to_string(len) +
          " nodes; only hexahedra (12, 8 nodes) and quads (9, 4 nodes) are read");
    for (std::size_t k = 0; k < len; ++k)
      if (!is_index(p.conn[s + k], static_cast<double>(np)))
        return Status::BadInput(path + ": cell " + std::to_string(c + 1) + " refers to point " +
                                format_double(p.conn[s + k]) + ", outside 0.." +
                                std::to_string(np - 1 + (np == 0)));
    if (type == 12) {
      Hex h;
      for (int k = 0; k < 8; ++k) h[k] = base + static_cast<Index>(p.conn[s + k]);
      m.hexes.push_back(h);
      hex_block_id.push_back(block ? (*block)[c] : 1.0);
    } else {
      Quad q;
      for (int k = 0; k < 4; ++k) q[k] = base + static_cast<Index>(p.conn[s + k]);
      m.quads.push_back(q);
      m.quad_face.push_back(face && std::abs((*face)[c]) < 2.2e9 ? static_cast<Index>((*face)[c])
                                                                 : kNone);
    }
    start = end;
  }
  return Status::Ok();
}

std::vector<std::string> split_names(const std::vector<double>* bytes) {
  std::vector<std::string> out(1);
  if (!bytes || bytes->empty()) return {};
  for (double b : *bytes) {
    if (b == '\n')
      out.emplace_back();
    else
      out.back() += static_cast<char>(static_cast<int>(b));
  }
  return out;
}

// Blocks from geode's FieldData when it matches, else one block per distinct "block" value.
void make_blocks(const VtuFile& f, const std::vector<double>& ids, Mesh& m) {
  auto fd = [&](const char* n) {
    auto it = f.field.find(n);
    return it == f.field.end() ? nullptr : &it->second;
  };
  const std::vector<double>* bid = fd("geode_block_id");
  const std::vector<double>* bvol = fd("geode_block_volume");
  std::vector<std::string> names = split_names(fd("geode_block_names")),
                           schemes = split_names(fd("geode_block_schemes"));
  std::map<double, Index> index;
  if (bid) {
    for (std::size_t k = 0; k < bid->size(); ++k) {
      Block b;
      b.id = static_cast<Index>((*bid)[k]);
      if (bvol && k < bvol->size()) b.volume = static_cast<Index>((*bvol)[k]);
      if (k < names.size()) b.name = names[k];
      if (k < schemes.size()) b.scheme = schemes[k];
      index[(*bid)[k]] = static_cast<Index>(m.blocks.size());
      m.blocks.push_back(b);
    }
  }
  for (double id : std::set<double>(ids.begin(), ids.end()))
    if (!index.count(id)) {
      Block b;
      b.id = static_cast<Index>(id);
      b.name = "block" + std::to_string(b.id);
      b.scheme = "read";
      index[id] = static_cast<Index>(m.blocks.size());
      m.blocks.push_back(b);
    }
  m.hex_block.resize(ids.size());
  for (std::size_t h = 0; h < ids.size(); ++h) m.hex_block[h] = index[ids[h]];
}

Status make_sets(const std::string& path, const VtuFile& f, Mesh& m) {
  auto fd = [&](const std::string& n) {
    auto it = f.field.find(n);
    return it == f.field.end() ? nullptr : &it->second;
  };
  const std::vector<double>* sid = fd("geode_side_set_ids");
  const std::vector<double>* sface = fd("geode_side_set_cad_face");
  std::vector<std::string> snames = split_names(fd("geode_side_set_names"));
  for (std::size_t k = 0; sid && k < sid->size(); ++k) {
    const std::vector<double>* pairs = fd("geode_side_set_" + std::to_string(k));
    if (!pairs || pairs->size() % 2)
      return Status::BadInput(path + ": side set " + std::to_string(k) + " data missing or odd");
    SideSet s;
    s.id = static_cast<Index>((*sid)[k]);
    if (sface && k < sface->size()) s.cad_face = static_cast<Index>((*sface)[k]);
    if (k < snames.size()) s.name = snames[k];
    for (std::size_t i = 0; i < pairs->size(); i += 2) {
      if (!is_index((*pairs)[i], static_cast<double>(m.hexes.size())) ||
          !is_index((*pairs)[i + 1], 6))
        return Status::BadInput(path + ": side set " + std::to_string(s.id) +
                                " holds a bad (hex, side) pair");
      s.hex.push_back(static_cast<Index>((*pairs)[i]));
      s.side.push_back(static_cast<std::int8_t>((*pairs)[i + 1]));
    }
    m.side_sets.push_back(std::move(s));
  }
  const std::vector<double>* nid = fd("geode_node_set_ids");
  std::vector<std::string> nnames = split_names(fd("geode_node_set_names"));
  for (std::size_t k = 0; nid && k < nid->size(); ++k) {
    const std::vector<double>* nodes = fd("geode_node_set_" + std::to_string(k));
    if (!nodes) return Status::BadInput(path + ": node set " + std::to_string(k) + " data missing");
    NodeSet s;
    s.id = static_cast<Index>((*nid)[k]);
    if (k < nnames.size()) s.name = nnames[k];
    for (double v : *nodes) {
      if (!is_index(v, static_cast<double>(m.nodes.size())))
        return Status::BadInput(path + ": node set " + std::to_string(s.id) +
                                " refers to a node outside the mesh");
      s.nodes.push_back(static_cast<Index>(v));
    }
    m.node_sets.push_back(std::move(s));
  }
  return Status::Ok();
}

}  // namespace

Status read_vtu(const std::string& path, Mesh& out) {
  std::string text;
  Status s = load_file(path, text);
  if (!s.ok()) return s;
  std::string_view xml;
  vtu::Encoding enc;
  if (!(s = split_file(path, text, xml, enc)).ok()) return s;
  std::vector<Tag> tags;
  std::string err;
  if (!vtu::scan_tags(xml, tags, err)) return Status::BadInput(path + ": " + err);
  VtuFile f;
  if (!(s = parse_tags(path, tags, enc, f)).ok()) return s;
  std::vector<double> hex_block_id;
  for (const Piece& p : f.pieces)
    if (!(s = add_piece(path, p, out, hex_block_id)).ok()) return s;
  make_blocks(f, hex_block_id, out);
  return make_sets(path, f, out);
}

}  // namespace geode::io
