// Mesh files by extension: Exodus II (.exo, .e), VTU (.vtu), Gmsh MSH 4.1 (.msh), Abaqus (.inp).
// Writes are atomic (a temporary file in the target folder, renamed at the end): on any failure
// nothing is left at the output path. Bad input gives kBadInput naming the file and the problem.
#pragma once
#include <string>

#include "mesher/core/mesh.h"
#include "mesher/core/order2.h"
#include "mesher/core/status.h"

namespace geode {

enum class MeshFormat { kExodus, kVtu, kMsh, kInp, kUnknown };

MeshFormat mesh_format_of(const std::string& path);
const char* to_string(MeshFormat f);

struct WriteOptions {
  std::vector<double> cell_quality;   // optional per-hex (or per-quad) scaled Jacobian for VTU
  std::string title = "geode";        // Exodus title / QA record name
  // Second order: when set (mesher/core/order2.h, make_order2 on this mesh), hexes are written as
  // 20-node and quads as 8-node elements (Exodus HEX20/SHELL8, VTU 25/23, MSH 17/16, INP
  // C3D20/S8R), each in its format's node order (io/order2_nodes.h). Not owned; must outlive the
  // call. Hex side sets in MSH become 8-node quads too.
  const MidEdgeNodes* order2 = nullptr;
};

Status read_mesh(const std::string& path, Mesh& out);
Status write_mesh(const std::string& path, const Mesh& mesh, const WriteOptions& opt = {});

}  // namespace geode
