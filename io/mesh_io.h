// Mesh files by extension: Exodus II (.exo, .e), VTU (.vtu), Gmsh MSH 4.1 (.msh), Abaqus (.inp).
// Writes are atomic (a temporary file in the target folder, renamed at the end): on any failure
// nothing is left at the output path. Bad input gives kBadInput naming the file and the problem.
#pragma once
#include <string>

#include "mesher/core/mesh.h"
#include "mesher/core/status.h"

namespace geode {

enum class MeshFormat { kExodus, kVtu, kMsh, kInp, kUnknown };

MeshFormat mesh_format_of(const std::string& path);
const char* to_string(MeshFormat f);

struct WriteOptions {
  std::vector<double> cell_quality;   // optional per-hex (or per-quad) scaled Jacobian for VTU
  std::string title = "geode";        // Exodus title / QA record name
};

Status read_mesh(const std::string& path, Mesh& out);
Status write_mesh(const std::string& path, const Mesh& mesh, const WriteOptions& opt = {});

}  // namespace geode
