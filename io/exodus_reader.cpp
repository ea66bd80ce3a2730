// Exodus II reader (SEACAS exodusII 6.02 C API, 64-bit integer API so any file's integers fit):
// coordinates (2D files get z = 0), HEX8 blocks (type HEX/HEX8/HEXAHEDRON, 8 nodes) as Blocks,
// SHELL4/QUAD4 blocks (4 nodes) as quads with quad_face N for a block named "face<N>", side sets on
// hexes, node sets, names, and what exodus_writer.cpp adds (element map order, CAD_VOLUME and
// CAD_FACE properties, owner_* nodal variables). Other element types are refused.
#include <exodusII.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "io/exodus_common.h"
#include "io/formats.h"
#include "io/io_util.h"
#include "io/netcdf_header.h"

namespace geode::io {

namespace {

struct Reader {
  const std::string& path;
  Mesh& m;
  int exoid;
  int name_len = 32;  // the database's name length; buffers are always 257 bytes (NC_MAX_NAME + 1)
  // File element (0-based) -> hex index or ~quad index.
  std::vector<std::int64_t> elem_ref;

  Reader(const std::string& p, Mesh& mesh, int id) : path(p), m(mesh), exoid(id) {}
  Status bad(const std::string& what) { return Status::BadInput(path + ": " + what); }
  Status exo(const char* what) {
    return bad(std::string("cannot read ") + what + " (" + exodus_error() + ")");
  }

  std::vector<std::string> names(ex_entity_type type, std::size_t n) {
    std::vector<std::vector<char>> buf(n, std::vector<char>(257, '\0'));
    std::vector<char*> ptr;
    for (auto& b : buf) ptr.push_back(b.data());
    std::vector<std::string> out(n);
    if (n && ex_get_names(exoid, type, ptr.data()) >= 0)
      for (std::size_t i = 0; i < n; ++i) out[i] = std::string(buf[i].data());
    return out;
  }

  bool has_prop(ex_entity_type type, const char* name) {
    int n = ex_get_num_props(exoid, type);
    if (n <= 0 || n > 1000) return false;
    std::vector<std::vector<char>> buf(n, std::vector<char>(257, '\0'));
    std::vector<char*> ptr;
    for (auto& b : buf) ptr.push_back(b.data());
    if (ex_get_prop_names(exoid, type, ptr.data()) < 0) return false;
    for (auto& b : buf)
      if (std::strcmp(b.data(), name) == 0) return true;
    return false;
  }

  Status blocks(std::int64_t num_blocks, std::int64_t num_elem) {
    std::vector<std::int64_t> ids(num_blocks);
    if (num_blocks && ex_get_ids(exoid, EX_ELEM_BLOCK, ids.data()) < 0)
      return exo("element block ids");
    std::vector<std::string> bnames = names(EX_ELEM_BLOCK, ids.size());
    const bool vol_prop = has_prop(EX_ELEM_BLOCK, "CAD_VOLUME");
    std::int64_t total = 0;
    for (std::size_t b = 0; b < ids.size(); ++b) {
      char type[MAX_STR_LENGTH + 1] = {0};
      std::int64_t n = 0, npe = 0, ned = 0, nfa = 0, nat = 0;
      if (ex_get_block(exoid, EX_ELEM_BLOCK, ids[b], type, &n, &npe, &ned, &nfa, &nat) < 0)
        return exo("an element block");
      const std::string t = to_upper(type);
      const bool hex = (t == "HEX" || t == "HEX8" || t == "HEXAHEDRON") && npe == 8;
      const bool quad = (t.rfind("SHELL", 0) == 0 || t.rfind("QUAD", 0) == 0) && npe == 4;
      if (!hex && !quad)
        return bad("element block " + std::to_string(ids[b]) + " has type " + t + " with " +
                   std::to_string(npe) + " nodes; only HEX8 and SHELL4/QUAD4 are read");
      if (n < 0 || total + n > num_elem)
        return bad("element block " + std::to_string(ids[b]) + " has a bad element count");
      total += n;
      std::vector<std::int64_t> conn(static_cast<std::size_t>(n * npe));
      if (n && ex_get_conn(exoid, EX_ELEM_BLOCK, ids[b], conn.data(), nullptr, nullptr) < 0)
        return exo("connectivity");
      Index bi = kNone, face = kNone;
      if (hex) {
        Block blk;
        blk.id = static_cast<Index>(ids[b]);
        blk.name = bnames[b].empty() ? "block" + std::to_string(ids[b]) : bnames[b];
        blk.scheme = "read";
        std::int64_t vol;
        if (vol_prop && ex_get_prop(exoid, EX_ELEM_BLOCK, ids[b], "CAD_VOLUME", &vol) >= 0)
          blk.volume = static_cast<Index>(vol);
        bi = static_cast<Index>(m.blocks.size());
        m.blocks.push_back(blk);
      } else {
        face = cad_face_of_name(bnames[b]);
      }
      for (std::int64_t e = 0; e < n; ++e) {
        std::array<Index, 8> c{};
        for (int k = 0; k < npe; ++k) {
          const std::int64_t v = conn[e * npe + k];
          if (v < 1 || v > m.nodes.size())
            return bad("element " + std::to_string(elem_ref.size() + 1) + " refers to node " +
                       std::to_string(v) + ", outside 1.." + std::to_string(m.nodes.size()));
          c[k] = static_cast<Index>(v - 1);
        }
        if (hex) {
          elem_ref.push_back(m.num_hexes());
          m.hexes.push_back({c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]});
          m.hex_block.push_back(bi);
        } else {
          elem_ref.push_back(~static_cast<std::int64_t>(m.num_quads()));
          m.quads.push_back({c[0], c[1], c[2], c[3]});
          m.quad_face.push_back(face);
        }
      }
    }
    if (total != num_elem)
      return bad("the element blocks hold " + std::to_string(total) +
                 " elements, the header says " + std::to_string(num_elem));
    return Status::Ok();
  }

  // Restores the order kept in the element map when it is our numbering (see exodus_writer.cpp).
  void reorder() {
    const std::size_t ne = elem_ref.size(), nh = m.hexes.size();
    std::vector<std::int64_t> map(ne);
    if (ne == 0 || ex_get_id_map(exoid, EX_ELEM_MAP, map.data()) < 0) return;
    std::vector<char> seen(ne, 0);
    for (std::size_t e = 0; e < ne; ++e) {
      const std::int64_t v = map[e] - 1;
      const bool is_hex = elem_ref[e] >= 0;
      if (v < 0 || v >= static_cast<std::int64_t>(ne) || seen[v] ||
          (is_hex != (v < static_cast<std::int64_t>(nh))))
        return;
      seen[v] = 1;
    }
    std::vector<Hex> hexes(nh);
    std::vector<Index> hb(nh), qf(m.quads.size());
    std::vector<Quad> quads(m.quads.size());
    for (std::size_t e = 0; e < ne; ++e) {
      const std::int64_t v = map[e] - 1, r = elem_ref[e];
      if (r >= 0) {
        hexes[v] = m.hexes[r];
        hb[v] = m.hex_block[r];
        elem_ref[e] = v;
      } else {
        const std::int64_t q = ~r, t = v - static_cast<std::int64_t>(nh);
        quads[t] = m.quads[q];
        qf[t] = m.quad_face[q];
        elem_ref[e] = ~t;
      }
    }
    m.hexes.swap(hexes);
    m.hex_block.swap(hb);
    m.quads.swap(quads);
    m.quad_face.swap(qf);
  }

  Status side_sets(std::int64_t n) {
    std::vector<std::int64_t> ids(n);
    if (n && ex_get_ids(exoid, EX_SIDE_SET, ids.data()) < 0) return exo("side set ids");
    std::vector<std::string> snames = names(EX_SIDE_SET, ids.size());
    const bool face_prop = has_prop(EX_SIDE_SET, "CAD_FACE");
    for (std::size_t k = 0; k < ids.size(); ++k) {
      std::int64_t count = 0, ndf = 0;
      if (ex_get_set_param(exoid, EX_SIDE_SET, ids[k], &count, &ndf) < 0) return exo("a side set");
      if (count < 0 || count > 6 * static_cast<std::int64_t>(elem_ref.size()))
        return bad("side set " + std::to_string(ids[k]) + " has a bad size");
      std::vector<std::int64_t> el(count), sd(count);
      if (count && ex_get_set(exoid, EX_SIDE_SET, ids[k], el.data(), sd.data()) < 0)
        return exo("a side set");
      SideSet ss;
      ss.id = static_cast<Index>(ids[k]);
      ss.name = snames[k];
      ss.cad_face = cad_face_of_name(ss.name);
      std::int64_t f;
      if (face_prop && ex_get_prop(exoid, EX_SIDE_SET, ids[k], "CAD_FACE", &f) >= 0)
        ss.cad_face = static_cast<Index>(f);
      for (std::int64_t i = 0; i < count; ++i) {
        if (el[i] < 1 || el[i] > static_cast<std::int64_t>(elem_ref.size()) ||
            elem_ref[el[i] - 1] < 0 || sd[i] < 1 || sd[i] > 6)
          return bad("side set " + std::to_string(ids[k]) + " entry " + std::to_string(i + 1) +
                     " (element " + std::to_string(el[i]) + ", side " + std::to_string(sd[i]) +
                     ") is not a hex side");
        ss.hex.push_back(static_cast<Index>(elem_ref[el[i] - 1]));
        ss.side.push_back(static_cast<std::int8_t>(sd[i] - 1));
      }
      m.side_sets.push_back(std::move(ss));
    }
    return Status::Ok();
  }

  Status node_sets(std::int64_t n) {
    std::vector<std::int64_t> ids(n);
    if (n && ex_get_ids(exoid, EX_NODE_SET, ids.data()) < 0) return exo("node set ids");
    std::vector<std::string> nnames = names(EX_NODE_SET, ids.size());
    for (std::size_t k = 0; k < ids.size(); ++k) {
      std::int64_t count = 0, ndf = 0;
      if (ex_get_set_param(exoid, EX_NODE_SET, ids[k], &count, &ndf) < 0) return exo("a node set");
      if (count < 0 || count > m.nodes.size())
        return bad("node set " + std::to_string(ids[k]) + " has a bad size");
      std::vector<std::int64_t> nd(count);
      if (count && ex_get_set(exoid, EX_NODE_SET, ids[k], nd.data(), nullptr) < 0)
        return exo("a node set");
      NodeSet ns;
      ns.id = static_cast<Index>(ids[k]);
      ns.name = nnames[k];
      for (std::int64_t v : nd) {
        if (v < 1 || v > m.nodes.size())
          return bad("node set " + std::to_string(ids[k]) + " refers to node " + std::to_string(v) +
                     ", outside 1.." + std::to_string(m.nodes.size()));
        ns.nodes.push_back(static_cast<Index>(v - 1));
      }
      m.node_sets.push_back(std::move(ns));
    }
    return Status::Ok();
  }

  void owners() {
    int nvar = 0;
    if (ex_inquire_int(exoid, EX_INQ_TIME) < 1 ||
        ex_get_variable_param(exoid, EX_NODAL, &nvar) < 0 || nvar <= 0 || nvar > 10000)
      return;
    std::vector<std::vector<char>> buf(nvar, std::vector<char>(257, '\0'));
    std::vector<char*> ptr;
    for (auto& b : buf) ptr.push_back(b.data());
    if (ex_get_variable_names(exoid, EX_NODAL, nvar, ptr.data()) < 0) return;
    std::vector<double> val(m.nodes.size());
    const char* want[4] = {"owner_dim", "owner_id", "owner_u", "owner_v"};
    for (int k = 0; k < 4; ++k)
      for (int i = 0; i < nvar; ++i) {
        if (std::strcmp(buf[i].data(), want[k]) != 0) continue;
        if (ex_get_var(exoid, 1, EX_NODAL, i + 1, 1, m.nodes.size(), val.data()) < 0) break;
        for (Index n = 0; n < m.nodes.size(); ++n) {
          const double v = val[n];
          if (k == 0 && v >= -1 && v <= 3)
            m.nodes.owner_dim[n] = static_cast<OwnerDim>(static_cast<int>(v));
          if (k == 1 && v > -2.2e9 && v < 2.2e9) m.nodes.owner_id[n] = static_cast<Index>(v);
          if (k == 2) m.nodes.u[n] = v;
          if (k == 3) m.nodes.v[n] = v;
        }
      }
  }

  Status all(std::uint64_t file_size, bool classic) {
    ex_init_params p{};
    if (ex_get_init_ext(exoid, &p) < 0) return exo("the header");
    if (p.num_dim < 1 || p.num_dim > 3)
      return bad("bad number of dimensions " + std::to_string(p.num_dim));
    if (p.num_nodes < 0 || p.num_elem < 0 || p.num_elem_blk < 0 || p.num_node_sets < 0 ||
        p.num_side_sets < 0)
      return bad("negative counts in the header");
    // Classic netCDF stores arrays uncompressed: counts the file cannot hold are corrupt.
    const std::uint64_t limit = classic ? file_size : file_size * 1000;
    if (static_cast<std::uint64_t>(p.num_nodes) * p.num_dim * 4 > limit ||
        static_cast<std::uint64_t>(p.num_elem) * 16 > limit ||
        static_cast<std::uint64_t>(p.num_elem_blk) > limit ||
        static_cast<std::uint64_t>(p.num_side_sets + p.num_node_sets) > limit)
      return bad("header counts larger than the file can hold (truncated or corrupt)");
    const int allowed = static_cast<int>(ex_inquire_int(exoid, EX_INQ_DB_MAX_ALLOWED_NAME_LENGTH));
    name_len = std::min(256, std::max(32, allowed));
    ex_set_max_name_length(exoid, name_len);
    m.nodes.resize(static_cast<std::size_t>(p.num_nodes));
    if (p.num_nodes &&
        ex_get_coord(exoid, m.nodes.x.data(), p.num_dim > 1 ? m.nodes.y.data() : nullptr,
                     p.num_dim > 2 ? m.nodes.z.data() : nullptr) < 0)
      return exo("coordinates");
    Status s = blocks(p.num_elem_blk, p.num_elem);
    if (!s.ok()) return s;
    reorder();
    if (!(s = side_sets(p.num_side_sets)).ok()) return s;
    if (!(s = node_sets(p.num_node_sets)).ok()) return s;
    owners();
    return Status::Ok();
  }
};

}  // namespace

Status read_exodus(const std::string& path, Mesh& out) {
  char magic[4] = {0, 0, 0, 0};
  {
    std::ifstream in(path, std::ios::binary);
    in.read(magic, 4);
    if (in.gcount() < 4) return Status::BadInput(path + ": too short to be an Exodus II file");
  }
  const bool classic = magic[0] == 'C' && magic[1] == 'D' && magic[2] == 'F';
  std::string err;
  if (!check_netcdf_classic(path, err)) {
    if (err == "no netCDF signature")
      return Status::BadInput(path + ": not an Exodus II file (no netCDF signature)");
    return Status::BadInput(path + ": not a valid Exodus II file: " + err);
  }
  std::error_code ec;
  const std::uint64_t size = std::filesystem::file_size(path, ec);
  quiet_exodus();
  int cpu_ws = 8, io_ws = 0;
  float version = 0;
  int exoid = ex_open(path.c_str(), EX_READ, &cpu_ws, &io_ws, &version);
  if (exoid < 0)
    return Status::BadInput(path + ": cannot open as Exodus II (" + exodus_error() + ")");
  ex_set_int64_status(exoid, EX_ALL_INT64_API);
  Status s = Reader(path, out, exoid).all(size, classic);
  ex_close(exoid);
  return s;
}

}  // namespace geode::io
