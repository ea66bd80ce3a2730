// The per-format readers and writers behind read_mesh / write_mesh (io/mesh_io.h). Internal to io/.
// Readers fill `out` from the file at `path` and may assume it exists and is a non-empty regular
// file; read_mesh() then runs check_read_mesh(). Writers write `mesh` to `tmp_path` (the temporary
// file of write_atomically) and name `path`, the final output path, in their messages.
#pragma once
#include <cstdio>
#include <functional>
#include <string>

#include "io/mesh_io.h"

namespace geode::io {

Status read_exodus(const std::string& path, Mesh& out);
Status write_exodus(const std::string& tmp_path, const std::string& path, const Mesh& mesh,
                    const WriteOptions& opt);

Status read_vtu(const std::string& path, Mesh& out);
Status write_vtu(const std::string& tmp_path, const std::string& path, const Mesh& mesh,
                 const WriteOptions& opt);

Status read_msh(const std::string& path, Mesh& out);
Status write_msh(const std::string& tmp_path, const std::string& path, const Mesh& mesh,
                 const WriteOptions& opt);

Status read_inp(const std::string& path, Mesh& out);
Status write_inp(const std::string& tmp_path, const std::string& path, const Mesh& mesh,
                 const WriteOptions& opt);

// Creates `tmp_path`, lets `body` write it (false: a write failed), and checks that every byte
// reached the disk: the one place the writers' create, flush and close errors are turned into
// messages naming `path`.
Status write_file(const std::string& tmp_path, const std::string& path,
                  const std::function<bool(std::FILE*)>& body);

// Writes `text` to `tmp_path` (write_file).
Status write_text_file(const std::string& tmp_path, const std::string& path,
                       const std::string& text);

}  // namespace geode::io
