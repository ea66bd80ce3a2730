#include "mesher/grid/adapt.h"

#include <algorithm>

#include "mesher/core/hex_table.h"

namespace geode {

std::vector<Index> sheets_at_side_set(const Mesh& mesh, const SideSet& ss,
                                      const DiceTopology& topo) {
  std::vector<Index> out;
  const std::vector<Index> across = hex_neighbours(topo.faces);
  for (std::size_t i = 0; i < ss.hex.size(); ++i) {
    const Index h = ss.hex[i];
    const int s = ss.side[i];
    out.push_back(topo.sheets.hex_sheet[3 * h + kHexFaceAxis[s]]);
    const Index g = across[6 * h + s];
    if (g == kNone) continue;
    // The side of g on the same face gives g's direction normal to it.
    const Index f = topo.faces.hex_face[6 * h + s];
    for (int t = 0; t < 6; ++t)
      if (topo.faces.hex_face[6 * g + t] == f) out.push_back(topo.sheets.hex_sheet[3 * g + kHexFaceAxis[t]]);
  }
  (void)mesh;
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

Status refine_around(const Mesh& mesh, const CutSurface& surface, const CadQuery* cad,
                     const AdaptOptions& options, Mesh& out, AdaptReport* report,
                     const Context& ctx) {
  AdaptReport local;
  AdaptReport& rep = report ? *report : local;
  rep = {};
  if (options.sheets < 0) return Status::BadInput("refine around: negative sheet count");
  Mesh cut;
  Status s = cut_mesh(mesh, surface, cad, options.cut, cut, &rep.cut, ctx);
  if (!s.ok() || options.sheets == 0) {
    out = std::move(cut);
    return s;
  }
  const SideSet* layer = nullptr;
  for (const SideSet& ss : cut.side_sets)
    if (ss.name == "cut") layer = &ss;
  if (!layer) return Status::Internal("refine around: the cut mesh has no side set \"cut\"");
  const DiceTopology topo = build_dice_topology(cut, ctx);
  DiceOptions d;
  d.copies = options.sheets + 1;
  d.sheets = sheets_at_side_set(cut, *layer, topo);
  d.project = true;
  rep.sheets_diced = static_cast<Index>(d.sheets.size());
  const Status ds = dice(cut, topo, d, cad, out, ctx, &rep.dice);
  if (!ds.ok()) return ds;
  // Dicing keeps the node set's original nodes; the cut nodes keep their ids.
  return s;
}

}  // namespace geode
