// Exodus II writer through the SEACAS C API (exodusII 6.02; Schoof and Yarberry, "EXODUS II: A
// Finite Element Data Model", SAND92-2137). netCDF 64-bit-offset file, double coordinates.
// - One HEX8 element block per Block (id, name), hexes grouped by block; quads in SHELL4 blocks,
//   one per CAD face (quad_block_id(), named "face<N>", or "unassigned").
// - The element id map holds our element number (hex index + 1, then #hexes + quad index + 1), so
//   read_exodus() restores the original order.
// - With WriteOptions::order2: HEX20 and SHELL8 blocks in Exodus node order (io/order2_nodes.h).
// - Side sets (Exodus side = side + 1, hex_table.h) and node sets with their names. Names are
//   cut at 80 characters (the database's name length is raised from the default 32).
// - Block CAD volumes and side-set CAD faces as the integer properties CAD_VOLUME and CAD_FACE.
// - Node owners as nodal variables owner_dim, owner_id, owner_u, owner_v at time step 1 (t = 0).
// - One QA record (title, version, date, time). The date is SOURCE_DATE_EPOCH when set, else the
//   fixed 1970/01/01 00:00:00, so the same mesh always gives the same bytes.
#include <exodusII.h>

#include <algorithm>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "io/exodus_common.h"
#include "io/formats.h"
#include "io/io_util.h"
#include "io/order2_nodes.h"

namespace geode::io {

namespace {

struct ExoBlock {
  int id = 0;
  std::string name;
  bool hex = true;
  Index volume = kNone;
  std::vector<Index> elems;  // hex or quad indices
};

std::vector<ExoBlock> exo_blocks(const Mesh& mesh) {
  std::vector<ExoBlock> out(mesh.blocks.size());
  int base = 0;
  for (std::size_t b = 0; b < mesh.blocks.size(); ++b) {
    out[b].id = mesh.blocks[b].id;
    out[b].name = mesh.blocks[b].name;
    out[b].volume = mesh.blocks[b].volume;
    base = std::max(base, out[b].id);
  }
  for (std::size_t h = 0; h < mesh.hexes.size(); ++h)
    out[mesh.hex_block[h]].elems.push_back(static_cast<Index>(h));
  std::vector<Index> faces(mesh.quads.size(), kNone);
  if (!mesh.quad_face.empty()) faces = mesh.quad_face;
  std::vector<Index> distinct = faces;
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  const int max_face = distinct.empty() ? -1 : std::max(-1, static_cast<int>(distinct.back()));
  const std::size_t first = out.size();
  for (Index f : distinct) {
    ExoBlock b;
    b.hex = false;
    b.id = quad_block_id(base, max_face, f);
    b.name = f >= 0 ? "face" + std::to_string(f) : "unassigned";
    out.push_back(b);
  }
  for (std::size_t q = 0; q < faces.size(); ++q)
    out[first + (std::lower_bound(distinct.begin(), distinct.end(), faces[q]) - distinct.begin())]
        .elems.push_back(static_cast<Index>(q));
  return out;
}

std::string truncated(const std::string& s, std::size_t n) {
  return s.size() > n ? s.substr(0, n) : s;
}

// Longest entity name stored (set on the database right after ex_create; the default is 32).
constexpr int kMaxName = 80;

// Writes names of `n` entities of `type`, cut at kMaxName characters.
int put_names(int exoid, ex_entity_type type, const std::vector<std::string>& names) {
  if (names.empty()) return 0;
  std::vector<std::string> cut;
  for (const std::string& s : names) cut.push_back(truncated(s, kMaxName));
  std::vector<char*> ptr;
  for (std::string& s : cut) ptr.push_back(s.data());
  return ex_put_names(exoid, type, ptr.data());
}

struct Writer {
  const std::string& path;
  const Mesh& mesh;
  int exoid;

  Status fail(const char* what) {
    return Status::Failed(path + ": cannot write Exodus " + what + ": " + exodus_error());
  }

  Status blocks(const std::vector<ExoBlock>& blks, const MidEdgeNodes* o2,
                std::vector<int>& hex_pos) {
    std::vector<int> elem_map;
    hex_pos.assign(mesh.hexes.size(), 0);
    std::vector<std::string> names;
    for (const ExoBlock& b : blks) {
      const int npe = b.hex ? (o2 ? 20 : 8) : (o2 ? 8 : 4);
      const char* type = b.hex ? (o2 ? "HEX20" : "HEX8") : (o2 ? "SHELL8" : "SHELL4");
      if (ex_put_block(exoid, EX_ELEM_BLOCK, b.id, type, b.elems.size(), npe, 0, 0, 0) < 0)
        return fail("element block");
      std::vector<int> conn;
      conn.reserve(b.elems.size() * npe);
      std::vector<Index> el;
      for (Index e : b.elems) {
        if (b.hex) {
          hex_pos[e] = static_cast<int>(elem_map.size()) + 1;
          hex_nodes(mesh, o2, e, kExodusHex20, el);
          elem_map.push_back(e + 1);
        } else {
          quad_nodes(mesh, o2, e, el);
          elem_map.push_back(static_cast<int>(mesh.hexes.size()) + e + 1);
        }
        for (Index v : el) conn.push_back(v + 1);
      }
      if (!b.elems.empty() &&
          ex_put_conn(exoid, EX_ELEM_BLOCK, b.id, conn.data(), nullptr, nullptr) < 0)
        return fail("connectivity");
      names.push_back(b.name);
    }
    if (put_names(exoid, EX_ELEM_BLOCK, names) < 0) return fail("block names");
    if (!elem_map.empty() && ex_put_id_map(exoid, EX_ELEM_MAP, elem_map.data()) < 0)
      return fail("element map");
    for (const ExoBlock& b : blks)
      if (b.hex && ex_put_prop(exoid, EX_ELEM_BLOCK, b.id, "CAD_VOLUME", b.volume) < 0)
        return fail("block property");
    return Status::Ok();
  }

  Status sets(const std::vector<int>& hex_pos) {
    std::vector<std::string> names;
    for (const SideSet& ss : mesh.side_sets) {
      if (ex_put_set_param(exoid, EX_SIDE_SET, ss.id, ss.hex.size(), 0) < 0)
        return fail("side set");
      std::vector<int> el, sd;
      for (std::size_t k = 0; k < ss.hex.size(); ++k) {
        el.push_back(hex_pos[ss.hex[k]]);
        sd.push_back(ss.side[k] + 1);
      }
      if (!el.empty() && ex_put_set(exoid, EX_SIDE_SET, ss.id, el.data(), sd.data()) < 0)
        return fail("side set");
      if (ex_put_prop(exoid, EX_SIDE_SET, ss.id, "CAD_FACE", ss.cad_face) < 0)
        return fail("side set property");
      names.push_back(ss.name);
    }
    if (put_names(exoid, EX_SIDE_SET, names) < 0) return fail("side set names");
    names.clear();
    for (const NodeSet& ns : mesh.node_sets) {
      if (ex_put_set_param(exoid, EX_NODE_SET, ns.id, ns.nodes.size(), 0) < 0)
        return fail("node set");
      std::vector<int> nd;
      for (Index v : ns.nodes) nd.push_back(v + 1);
      if (!nd.empty() && ex_put_set(exoid, EX_NODE_SET, ns.id, nd.data(), nullptr) < 0)
        return fail("node set");
      names.push_back(ns.name);
    }
    if (put_names(exoid, EX_NODE_SET, names) < 0) return fail("node set names");
    return Status::Ok();
  }

  Status qa(const std::string& title) {
    std::time_t t = 0;
    if (const char* e = std::getenv("SOURCE_DATE_EPOCH")) {
      std::int64_t v;
      if (parse_int(e, v) && v >= 0) t = static_cast<std::time_t>(v);
    }
    std::tm tm{};
    gmtime_r(&t, &tm);
    char date[32], clock[32];
    std::strftime(date, sizeof date, "%Y/%m/%d", &tm);
    std::strftime(clock, sizeof clock, "%H:%M:%S", &tm);
    std::string name = truncated(title.empty() ? "geode" : title, 32), version = "0.1.0";
    char* rec[1][4] = {{name.data(), version.data(), date, clock}};
    if (ex_put_qa(exoid, 1, rec) < 0) return fail("QA record");
    return Status::Ok();
  }

  Status owners() {
    const Nodes& nd = mesh.nodes;
    std::string n0 = "owner_dim", n1 = "owner_id", n2 = "owner_u", n3 = "owner_v";
    char* names[4] = {n0.data(), n1.data(), n2.data(), n3.data()};
    double t0 = 0.0;
    if (ex_put_variable_param(exoid, EX_NODAL, 4) < 0 ||
        ex_put_variable_names(exoid, EX_NODAL, 4, names) < 0 || ex_put_time(exoid, 1, &t0) < 0)
      return fail("nodal variables");
    std::vector<double> val(nd.size());
    for (int k = 0; k < 4; ++k) {
      for (Index i = 0; i < nd.size(); ++i)
        val[i] = k == 0   ? static_cast<double>(nd.owner_dim[i])
                 : k == 1 ? nd.owner_id[i]
                 : k == 2 ? nd.u[i]
                          : nd.v[i];
      if (ex_put_var(exoid, 1, EX_NODAL, k + 1, 1, nd.size(), val.data()) < 0)
        return fail("nodal variables");
    }
    return Status::Ok();
  }

  Status all(const WriteOptions& opt) {
    std::vector<ExoBlock> blks = exo_blocks(mesh);
    std::string title = truncated(opt.title, 80);
    if (ex_put_init(exoid, title.c_str(), 3, mesh.nodes.size(),
                    mesh.hexes.size() + mesh.quads.size(), blks.size(), mesh.node_sets.size(),
                    mesh.side_sets.size()) < 0)
      return fail("header");
    if (ex_put_coord(exoid, mesh.nodes.x.data(), mesh.nodes.y.data(), mesh.nodes.z.data()) < 0)
      return fail("coordinates");
    std::string cx = "x", cy = "y", cz = "z";
    char* cn[3] = {cx.data(), cy.data(), cz.data()};
    if (ex_put_coord_names(exoid, cn) < 0) return fail("coordinate names");
    std::vector<int> hex_pos;
    Status s = blocks(blks, opt.order2, hex_pos);
    if (s.ok()) s = sets(hex_pos);
    if (s.ok()) s = qa(opt.title);
    if (s.ok()) s = owners();
    return s;
  }
};

}  // namespace

Status write_exodus(const std::string& tmp_path, const std::string& path, const Mesh& mesh,
                    const WriteOptions& opt) {
  quiet_exodus();
  int cpu_ws = 8, io_ws = 8;
  // The file is created at tmp_path itself (netCDF writes in place): write_atomically renames it.
  int exoid = ex_create(tmp_path.c_str(), EX_CLOBBER | EX_LARGE_MODEL, &cpu_ws, &io_ws);
  if (exoid < 0) return Status::Failed(path + ": cannot create the Exodus file: " + exodus_error());
  ex_set_max_name_length(exoid, kMaxName);  // before ex_put_init: sizes the len_name dimension
  Status s = Writer{path, mesh, exoid}.all(opt);
  if (ex_close(exoid) < 0 && s.ok())
    s = Status::Failed(path + ": cannot close the Exodus file: " + exodus_error());
  return s;
}

}  // namespace geode::io
