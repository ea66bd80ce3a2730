#include "mesher/volume/map/check_hexes.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <limits>
#include <vector>

#include "mesher/core/quality.h"
#include "mesher/core/topology.h"

namespace geode::volume {

HexCheck check_hexes(const Mesh& mesh, Index first, const Context& ctx) {
  HexCheck r;
  const Index n = mesh.num_hexes() - first;
  if (n <= 0) return r;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max()), hi = -lo;
  for (Index h = first; h < mesh.num_hexes(); ++h)
    for (Index v : mesh.hexes[h]) { lo = lo.cwiseMin(mesh.nodes.point(v)); hi = hi.cwiseMax(mesh.nodes.point(v)); }
  const double eps = 1e-14 * (hi - lo).norm();
  std::vector<double> sj(n);
  std::vector<char> ok(n);
  tbb::task_arena arena(std::max(1, ctx.threads));
  arena.execute([&] {
    tbb::parallel_for(Index(0), n, [&](Index i) {
      const auto p = mesh.hex_points(first + i);
      sj[i] = hex_scaled_jacobian(p, eps);
      ok[i] = hex_valid_exact(p) ? 1 : 0;
    });
  });
  r.hexes = n;
  r.min_sj = sj[0];
  double sum = 0.0;
  for (Index i = 0; i < n; ++i) {
    r.min_sj = std::min(r.min_sj, sj[i]);
    sum += sj[i];
    if (!ok[i]) {
      if (r.first_invalid == kNone) r.first_invalid = first + i;
      ++r.invalid;
    }
  }
  r.mean_sj = sum / n;
  return r;
}

Index invalid_on_folded_quads(const Mesh& mesh, Index surface_quads, const Context& ctx) {
  std::vector<Index> folded;  // of mesh.quads[0, surface_quads)
  for (Index q = 0; q < std::min(surface_quads, mesh.num_quads()); ++q)
    if (!(quad_scaled_jacobian(mesh.quad_points(q)) > 0.0)) folded.push_back(q);
  if (folded.empty()) return 0;
  // The hex faces, ascending by their sorted node ids (topology.h): a folded quad's face is found
  // by binary search, and its incidences are the hexes standing on it.
  const FaceTopology faces = build_faces(mesh.hexes, ctx);
  auto sorted = [](Quad q) {
    std::sort(q.begin(), q.end());
    return q;
  };
  std::vector<char> on(mesh.num_hexes(), 0);
  for (Index q : folded) {
    const Quad key = sorted(mesh.quads[q]);
    const auto it = std::lower_bound(faces.quads.begin(), faces.quads.end(), key,
                                     [&](const Quad& f, const Quad& k) { return sorted(f) < k; });
    if (it == faces.quads.end() || sorted(*it) != key) continue;  // not a hex face
    const Index f = static_cast<Index>(it - faces.quads.begin());
    for (Index i = faces.offsets[f]; i < faces.offsets[f + 1]; ++i) on[faces.inc_hex[i]] = 1;
  }
  Index n = 0;
  for (Index h = 0; h < mesh.num_hexes(); ++h)
    if (on[h] && !hex_valid_exact(mesh.hex_points(h))) ++n;
  return n;
}

bool improve_if_needed(Mesh& mesh, bool enabled, double below_sj, const ImproveOptions& opt,
                       HexCheck& check, Index& moved, const Context& ctx) {
  moved = 0;
  if (!enabled || (check.invalid == 0 && check.min_sj >= below_sj)) return false;
  ImproveOptions o = opt;
  o.target_min_sj = std::max(o.target_min_sj, below_sj);
  ImproveReport rep;
  improve_hex_mesh(mesh, nullptr, o, rep, ctx);  // the check below is the verdict
  moved = rep.nodes_moved;
  check = check_hexes(mesh, 0, ctx);
  return true;
}

}  // namespace geode::volume
