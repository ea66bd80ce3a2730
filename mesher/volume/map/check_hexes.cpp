#include "mesher/volume/map/check_hexes.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <limits>
#include <set>
#include <vector>

#include "mesher/core/hex_table.h"
#include "mesher/core/quality.h"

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

Index invalid_on_folded_quads(const Mesh& mesh, const Context& ctx) {
  auto key = [](std::array<Index, 4> k) {
    std::sort(k.begin(), k.end());
    return k;
  };
  std::set<std::array<Index, 4>> folded;
  for (const Quad& q : mesh.quads) {
    std::array<Vec3, 4> p;
    for (int c = 0; c < 4; ++c) p[c] = mesh.nodes.point(q[c]);
    if (!(quad_scaled_jacobian(p) > 0.0)) folded.insert(key(q));
  }
  if (folded.empty()) return 0;
  const Index n = mesh.num_hexes();
  std::vector<char> on(n, 0);
  tbb::task_arena arena(std::max(1, ctx.threads));
  arena.execute([&] {
    tbb::parallel_for(Index(0), n, [&](Index h) {
      const Hex& x = mesh.hexes[h];
      bool touches = false;
      for (const auto& f : kHexFaces)
        touches = touches || folded.count(key({x[f[0]], x[f[1]], x[f[2]], x[f[3]]})) > 0;
      on[h] = touches && !hex_valid_exact(mesh.hex_points(h)) ? 1 : 0;
    });
  });
  return static_cast<Index>(std::count(on.begin(), on.end(), 1));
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
