// Validity and quality of a range of hexes, shared by the map and sweep schemes: every hex by the
// exact test (quality.h hex_valid_exact, Johnen, Weill and Remacle, IMR 2017) and Verdict's scaled
// Jacobian (SAND2007-1751) with hexq.py's degenerate-edge tolerance (1e-14 of the bbox diagonal).
#pragma once
#include <string>

#include "mesher/core/context.h"
#include "mesher/core/status.h"
#include "mesher/core/mesh.h"
#include "mesher/volume/improve.h"

namespace geode::volume {

struct HexCheck {
  Index hexes = 0;
  Index invalid = 0;
  Index first_invalid = kNone;   // index in mesh.hexes
  double min_sj = 0.0, mean_sj = 0.0;
};

// Hexes [first, mesh.num_hexes()), on ctx.threads workers; the result does not depend on them.
HexCheck check_hexes(const Mesh& mesh, Index first, const Context& ctx = {});

// When `check` has an invalid hex, or its min_sj < below_sj, runs improve_hex_mesh (improve.h)
// with no CadQuery (nodes owned by curves and faces stay fixed, so the surface shared with other
// volumes does not move) and checks again. Returns whether it ran; `moved` gets the nodes moved.
bool improve_if_needed(Mesh& mesh, bool enabled, double below_sj, const ImproveOptions& opt,
                       HexCheck& check, Index& moved, const Context& ctx = {});

// The invalid hexes (exact test) of `mesh` with a face on a folded quad (quad scaled Jacobian
// <= 0) among mesh.quads[0, surface_quads): the quads the scheme took from the input surface
// mesh, which come first in mesh.quads. The quads the scheme makes itself (a sweep's re-meshed
// targets, a revolve's cap grids), appended after them, do not count: a fold there is the
// scheme's own. A fold in the surface comes with it (the 2 x 2 refinement of a thin 2H quad
// beside a Geode volume, refine_surface.h, which the Geode neighbour dices the same way), and no
// placement of the scheme's inner nodes undoes it while the surface nodes stay fixed.
Index invalid_on_folded_quads(const Mesh& mesh, Index surface_quads, const Context& ctx = {});

// check_hexes() and improve_if_needed() over the whole of `mesh`, the figures copied into `rep`
// (a MapReport or SweepReport: hexes, invalid, first_invalid, invalid_from_surface, min_sj,
// mean_sj, improved, nodes_moved); kFailed "<where>N hexes not valid, first hex H" when some hex
// stays invalid, unless every one stands on a folded quad of the input surface
// (invalid_on_folded_quads with `surface_quads`): then Ok with rep.invalid =
// rep.invalid_from_surface > 0, and the fold is left to the improvement of the whole mesh with
// the CAD (geode mesh), whose exact check decides. Rerouting such a volume to Geode keeps the fold
// (Geode dices the same quad) at many more hexes: as1_assembly.stp --size 80, the nut volume 1
// swept from its face 8 (shared with a Geode bracket), 216 hexes with 2 invalid on one folded
// quad, went to Geode as 2,466 hexes (c0072f9).
template <class Report>
Status check_volume_hexes(Mesh& mesh, Index surface_quads, bool improve, double below_sj,
                          const ImproveOptions& opt, const std::string& where, Report& rep,
                          const Context& ctx = {}) {
  HexCheck hc = check_hexes(mesh, 0, ctx);
  rep.improved = improve_if_needed(mesh, improve, below_sj, opt, hc, rep.nodes_moved, ctx);
  rep.hexes = hc.hexes;
  rep.invalid = hc.invalid;
  rep.first_invalid = hc.first_invalid;
  rep.min_sj = hc.min_sj;
  rep.mean_sj = hc.mean_sj;
  rep.invalid_from_surface = 0;
  if (hc.invalid == 0) return Status::Ok();
  rep.invalid_from_surface = invalid_on_folded_quads(mesh, surface_quads, ctx);
  if (rep.invalid_from_surface == hc.invalid) return Status::Ok();
  return Status::Failed(where + std::to_string(hc.invalid) + " hexes not valid, first hex " +
                        std::to_string(hc.first_invalid));
}

}  // namespace geode::volume
