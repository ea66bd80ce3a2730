// `--order 2` for every command that writes a mesh: hex20 and quad8 output with the mid-edge nodes
// on the CAD (mesher/core/order2.h). Call it last, after the summary of the linear mesh is made and
// just before write_mesh:
//   add_order_option(c, a->order);                       // when registering the subcommand
//   Order2Output o2;
//   Status s = apply_order(a.order, mesh, &cad, o2, wo, j, ctx);   // wo: the WriteOptions
//   if (!s.ok()) ...; write_mesh(path, mesh, wo);        // o2 must outlive write_mesh
#pragma once
#include <nlohmann/json.hpp>

#include "io/mesh_io.h"
#include "mesher/core/order2.h"

namespace CLI { class App; }

namespace geode::cli {

struct Order2Output {
  MidEdgeNodes mid;
  Order2Report report;
};

// Registers `--order N` (1 or 2, default 1) on the subcommand.
void add_order_option(CLI::App* command, int& order);

// order 1: nothing. order 2: appends the mid-edge nodes to `mesh` (projected onto `cad` when
// given), points wo.order2 at out.mid, and adds "order2" to the summary `j` (edges, owners,
// projection failures, refused moves, max move, and the node count written). A warning status
// (some mid-edge nodes kept straight) is returned as is; the caller decides.
Status apply_order(int order, Mesh& mesh, const CadQuery* cad, Order2Output& out,
                   WriteOptions& wo, nlohmann::json& j, const Context& ctx);

}  // namespace geode::cli
