// `--order 2`; see order2_output.h.
#include "cli/order2_output.h"

#include <CLI/CLI.hpp>

namespace geode::cli {

void add_order_option(CLI::App* command, int& order) {
  command->add_option("--order", order, "Element order of the output: 1 (hex8, quad4; default) "
                      "or 2 (hex20, quad8, mid-edge nodes projected onto the CAD)")
      ->check(CLI::IsMember({1, 2}));
}

Status apply_order(int order, Mesh& mesh, const CadQuery* cad, Order2Output& out,
                   WriteOptions& wo, nlohmann::json& j, const Context& ctx) {
  if (order != 2) return Status::Ok();
  const Status s = make_order2(mesh, cad, {}, out.mid, out.report, ctx);
  if (!s.ok()) return s;
  wo.order2 = &out.mid;
  const Order2Report& r = out.report;
  j["order2"] = {{"elements", mesh.num_hexes() > 0 ? "hex20" : "quad8"},
                 {"edges", r.edges}, {"boundary_edges", r.boundary_edges},
                 {"on_curve", r.on_curve}, {"on_face", r.on_face}, {"in_volume", r.in_volume},
                 {"projection_failures", r.projection_failures}, {"refused", r.refused},
                 {"max_move_rel", r.max_move_rel}, {"projected", cad != nullptr},
                 {"nodes", mesh.nodes.size()}};
  return s;
}

}  // namespace geode::cli
