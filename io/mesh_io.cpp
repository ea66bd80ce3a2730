#include "io/mesh_io.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <new>

#include "io/atomic_file.h"
#include "io/formats.h"
#include "io/order2_nodes.h"
#include "io/io_util.h"

namespace geode {

namespace fs = std::filesystem;

MeshFormat mesh_format_of(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".exo" || ext == ".e") return MeshFormat::kExodus;
  if (ext == ".vtu") return MeshFormat::kVtu;
  if (ext == ".msh") return MeshFormat::kMsh;
  if (ext == ".inp") return MeshFormat::kInp;
  return MeshFormat::kUnknown;
}

const char* to_string(MeshFormat f) {
  switch (f) {
    case MeshFormat::kExodus:
      return "exodus";
    case MeshFormat::kVtu:
      return "vtu";
    case MeshFormat::kMsh:
      return "msh";
    case MeshFormat::kInp:
      return "inp";
    case MeshFormat::kUnknown:
      break;
  }
  return "unknown";
}

namespace {

Status read_dispatch(const std::string& path, MeshFormat f, Mesh& out) {
  switch (f) {
    case MeshFormat::kExodus:
      return io::read_exodus(path, out);
    case MeshFormat::kVtu:
      return io::read_vtu(path, out);
    case MeshFormat::kMsh:
      return io::read_msh(path, out);
    case MeshFormat::kInp:
      return io::read_inp(path, out);
    case MeshFormat::kUnknown:
      break;
  }
  return Status::BadInput(path +
                          ": unknown mesh file extension (use .exo, .e, .vtu, .msh or .inp)");
}

}  // namespace

Status read_mesh(const std::string& path, Mesh& out) {
  out = Mesh();
  MeshFormat f = mesh_format_of(path);
  if (f == MeshFormat::kUnknown) return read_dispatch(path, f, out);
  std::error_code ec;
  fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) return Status::BadInput(path + ": no such file");
  if (fs::is_directory(st)) return Status::BadInput(path + ": is a directory, not a mesh file");
  if (!fs::is_regular_file(st)) return Status::BadInput(path + ": not a regular file");
  if (fs::file_size(path, ec) == 0 || ec) return Status::BadInput(path + ": the file is empty");
  Status s;
  try {
    s = read_dispatch(path, f, out);
    if (s.ok()) {
      io::complete_read_mesh(out);
      Status c = io::check_read_mesh(path, out);
      if (!c.ok()) s = c;
    }
  } catch (const std::bad_alloc&) {
    s = Status::BadInput(path + ": out of memory while reading (corrupt counts?)");
  } catch (const std::exception& e) {
    s = Status::BadInput(path + ": cannot read: " + e.what());
  }
  if (!s.ok()) out = Mesh();
  return s;
}

namespace {

Status check_for_write(const std::string& path, const Mesh& mesh, const WriteOptions& opt) {
  const Index nn = mesh.nodes.size();
  if (mesh.hexes.empty() && mesh.quads.empty())
    return Status::BadInput(path + ": the mesh has no elements to write");
  for (std::size_t h = 0; h < mesh.hexes.size(); ++h)
    for (Index v : mesh.hexes[h])
      if (v < 0 || v >= nn)
        return Status::Internal(path + ": hex " + std::to_string(h) + " has node index " +
                                std::to_string(v) + " outside the mesh");
  for (std::size_t q = 0; q < mesh.quads.size(); ++q)
    for (Index v : mesh.quads[q])
      if (v < 0 || v >= nn)
        return Status::Internal(path + ": quad " + std::to_string(q) + " has node index " +
                                std::to_string(v) + " outside the mesh");
  if (!mesh.hexes.empty() && mesh.hex_block.size() != mesh.hexes.size())
    return Status::Internal(path + ": hex_block has " + std::to_string(mesh.hex_block.size()) +
                            " entries for " + std::to_string(mesh.hexes.size()) + " hexes");
  for (Index b : mesh.hex_block)
    if (b < 0 || b >= static_cast<Index>(mesh.blocks.size()))
      return Status::Internal(path + ": hex_block holds " + std::to_string(b) + ", outside blocks");
  for (std::size_t i = 0; i < mesh.blocks.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (mesh.blocks[i].id == mesh.blocks[j].id || mesh.blocks[i].id <= 0)
        return Status::Internal(path + ": block ids must be positive and distinct");
  if (opt.order2) {
    Status s = io::check_order2(path, mesh, *opt.order2);
    if (!s.ok()) return s;
  }
  if (!mesh.quad_face.empty() && mesh.quad_face.size() != mesh.quads.size())
    return Status::Internal(path + ": quad_face size differs from the number of quads");
  for (const SideSet& ss : mesh.side_sets) {
    if (ss.hex.size() != ss.side.size())
      return Status::Internal(path + ": side set " + std::to_string(ss.id) + " arrays differ");
    for (std::size_t k = 0; k < ss.hex.size(); ++k)
      if (ss.hex[k] < 0 || ss.hex[k] >= mesh.num_hexes() || ss.side[k] < 0 || ss.side[k] > 5)
        return Status::Internal(path + ": side set " + std::to_string(ss.id) + " entry " +
                                std::to_string(k) + " is not a hex side");
  }
  for (const NodeSet& ns : mesh.node_sets)
    for (Index v : ns.nodes)
      if (v < 0 || v >= nn)
        return Status::Internal(path + ": node set " + std::to_string(ns.id) + " has node " +
                                std::to_string(v) + " outside the mesh");
  const std::size_t ne = mesh.hexes.size() + mesh.quads.size();
  if (!opt.cell_quality.empty() && opt.cell_quality.size() != ne &&
      !(opt.cell_quality.size() == mesh.hexes.size() && !mesh.hexes.empty()))
    return Status::Internal(path + ": cell_quality has " + std::to_string(opt.cell_quality.size()) +
                            " values for " + std::to_string(ne) + " cells");
  return Status::Ok();
}

}  // namespace

Status write_mesh(const std::string& path, const Mesh& mesh, const WriteOptions& opt) {
  MeshFormat f = mesh_format_of(path);
  if (f == MeshFormat::kUnknown)
    return Status::BadInput(path +
                            ": unknown mesh file extension (use .exo, .e, .vtu, .msh or .inp)");
  Status s = check_for_write(path, mesh, opt);
  if (!s.ok()) return s;
  return write_atomically(path, [&](const std::string& tmp) -> Status {
    switch (f) {
      case MeshFormat::kExodus:
        return io::write_exodus(tmp, path, mesh, opt);
      case MeshFormat::kVtu:
        return io::write_vtu(tmp, path, mesh, opt);
      case MeshFormat::kMsh:
        return io::write_msh(tmp, path, mesh, opt);
      case MeshFormat::kInp:
        return io::write_inp(tmp, path, mesh, opt);
      case MeshFormat::kUnknown:
        break;
    }
    return Status::Internal(path + ": unknown format");
  });
}

namespace io {

Status write_file(const std::string& tmp_path, const std::string& path,
                  const std::function<bool(std::FILE*)>& body) {
  std::FILE* f = std::fopen(tmp_path.c_str(), "wb");
  if (!f) return Status::Failed(path + ": cannot create the output file");
  bool ok = body(f);
  ok = (std::fflush(f) == 0) && ok;
  ok = (std::fclose(f) == 0) && ok;
  if (!ok) return Status::Failed(path + ": write error (disk full?)");
  return Status::Ok();
}

Status write_text_file(const std::string& tmp_path, const std::string& path,
                       const std::string& text) {
  return write_file(tmp_path, path, [&](std::FILE* f) {
    return std::fwrite(text.data(), 1, text.size(), f) == text.size();
  });
}

}  // namespace io

}  // namespace geode
