// Boundary clean-up by pillowing; see fix_boundary.h.
#include "mesher/sheet/fix_boundary.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "mesher/core/hex_table.h"
#include "mesher/core/topology.h"
#include "mesher/sheet/associate.h"

namespace geode {

BoundaryDefects find_boundary_defects(const Mesh& mesh, const BoundaryDefectOptions& o) {
  BoundaryDefects d;
  const BoundaryFaces bf = boundary_faces(build_faces(mesh.hexes));
  const std::vector<Index> qf = boundary_cad_faces(mesh, bf.quads);
  std::vector<Index> side_face(6 * static_cast<std::size_t>(mesh.num_hexes()), kNone - 1);  // -2: interior
  for (std::size_t i = 0; i < bf.quads.size(); ++i) {
    side_face[6 * bf.hex[i] + bf.side[i]] = qf[i];
    if (qf[i] == kNone) ++d.unknown_face_quads;
  }
  auto normal = [&](Index h, int s) {
    const Hex& c = mesh.hexes[h];
    const auto& f = kHexFaces[s];
    const Vec3 a = (mesh.nodes.point(c[f[2]]) - mesh.nodes.point(c[f[0]]))
                       .cross(mesh.nodes.point(c[f[3]]) - mesh.nodes.point(c[f[1]]));
    return a.norm() > 0 ? Vec3(a.normalized()) : Vec3::Zero();
  };
  const double deg = M_PI / 180.0;
  for (Index h = 0; h < mesh.num_hexes(); ++h) {
    bool same = false, dihedral = false;
    for (int s = 0; s < 6; ++s) {
      const Index fs = side_face[6 * h + s];
      if (fs == kNone - 1) continue;
      for (int t = s + 1; t < 6; ++t) {
        const Index ft = side_face[6 * h + t];
        if (ft == kNone - 1) continue;
        if (fs != kNone && fs == ft) same = true;
        if (t == kHexOppositeFace[s]) continue;  // adjacent sides share an edge
        const double c = std::clamp(normal(h, s).dot(normal(h, t)), -1.0, 1.0);
        const double interior = M_PI - std::acos(c);
        if (interior < o.min_dihedral * deg || interior > o.max_dihedral * deg) {
          dihedral = true;
          ++d.bad_dihedral_edges;
        }
      }
    }
    if (same) ++d.same_face_hexes;
    if (dihedral) ++d.bad_dihedral_hexes;
    if (same || dihedral) {
      d.hexes.push_back(h);
      for (int s = 0; s < 6; ++s)
        if (side_face[6 * h + s] >= 0) d.faces.push_back(side_face[6 * h + s]);
    }
  }
  std::sort(d.faces.begin(), d.faces.end());
  d.faces.erase(std::unique(d.faces.begin(), d.faces.end()), d.faces.end());
  return d;
}

Status fix_boundary(const Mesh& mesh, const CadQuery* cad, const FixBoundaryOptions& o, Mesh& out,
                    FixBoundaryReport* report, const Context& ctx) {
  if (mesh.num_hexes() == 0) return Status::BadInput("fix-boundary: the mesh has no hexes");
  FixBoundaryReport r;
  r.before = find_boundary_defects(mesh, o.defects);
  if (r.before.hexes.empty()) {
    out = mesh;
    r.after = r.before;
    if (report) *report = r;
    return Status::Ok();
  }
  // Faces to pillow: all, or those with a defect (all when a defect quad has no known face).
  std::vector<Index> faces;
  if (o.only_defect_faces && r.before.unknown_face_quads == 0) faces = r.before.faces;
  const std::vector<HexSide> sides = boundary_sides_on_faces(mesh, faces);
  Status s = insert_layers(mesh, sides, o.layer, cad, out, &r.layers, ctx);
  if (!s.ok()) return s;
  r.changed = true;
  r.after = find_boundary_defects(out, o.defects);
  if (report) *report = r;
  return Status::Ok();
}

}  // namespace geode
