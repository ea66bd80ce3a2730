// Region refinement by dicing the sheets through it; see refine_region.h.
#include "mesher/sheet/refine_region.h"

#include <algorithm>

#include "mesher/core/topology.h"
#include "mesher/sheet/associate.h"

namespace geode {

std::vector<Index> hexes_in_box(const Mesh& mesh, const Vec3& lo, const Vec3& hi) {
  std::vector<Index> out;
  for (Index h = 0; h < mesh.num_hexes(); ++h) {
    Vec3 c = Vec3::Zero();
    for (const Vec3& p : mesh.hex_points(h)) c += p / 8.0;
    if ((c.array() >= lo.array()).all() && (c.array() <= hi.array()).all()) out.push_back(h);
  }
  return out;
}

std::vector<Index> hexes_on_faces(const Mesh& mesh, const std::vector<Index>& faces) {
  const BoundaryFaces bf = boundary_faces(build_faces(mesh.hexes));
  const std::vector<Index> qf = boundary_cad_faces(mesh, bf.quads);
  std::vector<Index> out;
  for (std::size_t i = 0; i < bf.quads.size(); ++i)
    if (std::find(faces.begin(), faces.end(), qf[i]) != faces.end()) out.push_back(bf.hex[i]);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

Status refine_region(const Mesh& mesh, const DiceTopology& topo, const std::vector<Index>& region,
                     int copies, const CadQuery* cad, Mesh& out, RegionRefineReport* report,
                     const Context& ctx) {
  if (region.empty()) return Status::BadInput("refine: the region holds no hex");
  std::vector<char> in(mesh.num_hexes(), 0), sheet(topo.sheets.num_sheets(), 0);
  for (Index h : region) {
    if (h < 0 || h >= mesh.num_hexes()) return Status::BadInput("refine: hex " + std::to_string(h) + " does not exist");
    in[h] = 1;
    for (Index s : topo.sheets.sheets_of_hex(h)) sheet[s] = 1;
  }
  DiceOptions o;
  o.copies = copies;
  for (Index s = 0; s < topo.sheets.num_sheets(); ++s)
    if (sheet[s]) o.sheets.push_back(s);
  RegionRefineReport r;
  r.region_hexes = static_cast<Index>(region.size());
  r.sheets = static_cast<Index>(o.sheets.size());
  for (Index h = 0; h < mesh.num_hexes(); ++h) {
    const auto s = topo.sheets.sheets_of_hex(h);
    if (sheet[s[0]] || sheet[s[1]] || sheet[s[2]]) {
      ++r.touched_hexes;
      if (!in[h]) ++r.outside_touched;
    }
  }
  Status st = dice(mesh, topo, o, cad, out, ctx, &r.dice);
  if (report) *report = r;
  return st;
}

}  // namespace geode
