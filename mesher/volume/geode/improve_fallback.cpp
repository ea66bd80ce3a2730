// See improve_fallback.h (a stand-in until mesher/volume/improve.h lands).
#include "mesher/volume/geode/improve_fallback.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "mesher/core/quality.h"
#include "mesher/core/topology.h"

namespace geode {
namespace {

struct Measure {
  std::vector<Index> bad;  // invalid or below target
  Index invalid = 0;
  double min_sj = 1.0;
  Index worst = kNone;
};

Measure measure(const Mesh& m, double target, const Context& ctx) {
  const HexQuality q = hex_quality(m, ctx);
  Measure r;
  r.min_sj = q.sj.min;
  r.worst = q.worst;
  for (Index h = 0; h < m.num_hexes(); ++h) {
    const bool low = q.scaled_jacobian[h] < target;
    const bool invalid = !hex_valid_exact(m.hex_points(h));
    if (invalid) { ++r.invalid; if (r.worst == kNone || q.scaled_jacobian[r.worst] >= 0) r.worst = h; }
    if (low || invalid) r.bad.push_back(h);
  }
  return r;
}

NodeMove move_of(const Mesh& m, Index n, const CadQuery* cad) {
  const Owner o = m.nodes.owner(n);
  if (o.dim == OwnerDim::kVertex) return NodeMove::fixed();
  if (!cad || o.dim == OwnerDim::kVolume || o.dim == OwnerDim::kNone)
    return cad || o.dim == OwnerDim::kVolume ? NodeMove::free() : NodeMove::fixed();
  if (o.dim == OwnerDim::kSurface) return cad_face_move(*cad, o.id, m.nodes.point(n));
  NodeMove mv;  // curve: trial moves along the tangent, then back onto the curve
  mv.kind = NodeMove::Kind::kProjected;
  const CurveEval ev = cad->eval_curve(o.id, o.u);
  mv.a = ev.d1.norm() > 0 ? Vec3(ev.d1.normalized()) : Vec3(1, 0, 0);
  mv.b = mv.a;
  const Index id = o.id;
  const double t0 = o.u;
  mv.project = [cad, id, t0](const Vec3& p) { return cad->project_to_curve(id, p, t0).p; };
  return mv;
}

// Parameters of a moved CAD node, from a projection warm-started at its old ones.
void update_owner(Mesh& m, Index n, const CadQuery& cad) {
  const Owner o = m.nodes.owner(n);
  const Vec3 p = m.nodes.point(n);
  Projection pr;
  if (o.dim == OwnerDim::kCurve) pr = cad.project_to_curve(o.id, p, o.u);
  else if (o.dim == OwnerDim::kSurface) pr = cad.project_to_face(o.id, p, std::array<double, 2>{o.u, o.v});
  else return;
  if (!pr.ok) return;
  m.nodes.set_point(n, pr.p);
  m.nodes.u[n] = pr.u;
  m.nodes.v[n] = pr.v;
}

// One patch optimization around the seed hexes; returns the number of nodes moved.
Index improve_patch(Mesh& m, const NodeHexes& nh, const std::vector<Index>& seeds,
                    const CadQuery* cad, const LocalImproveOptions& opt) {
  std::vector<char> in_patch(m.nodes.size(), 0);
  std::vector<Index> nodes;
  for (Index h : seeds)
    for (Index n : m.hexes[h]) if (!in_patch[n]) { in_patch[n] = 1; nodes.push_back(n); }
  for (int r = 0; r < opt.rings; ++r) {
    const std::size_t end = nodes.size();
    for (std::size_t i = 0; i < end; ++i)
      for (Index j = nh.offsets[nodes[i]]; j < nh.offsets[nodes[i] + 1]; ++j)
        for (Index n : m.hexes[nh.hexes[j]]) if (!in_patch[n]) { in_patch[n] = 1; nodes.push_back(n); }
  }
  std::vector<Index> hexes;
  for (Index n : nodes)
    for (Index j = nh.offsets[n]; j < nh.offsets[n + 1]; ++j) hexes.push_back(nh.hexes[j]);
  std::sort(hexes.begin(), hexes.end());
  hexes.erase(std::unique(hexes.begin(), hexes.end()), hexes.end());
  std::vector<Index> local(m.nodes.size(), kNone), global;
  std::vector<std::array<int, 8>> lh;
  for (Index h : hexes) {
    std::array<int, 8> a;
    for (int k = 0; k < 8; ++k) {
      const Index n = m.hexes[h][k];
      if (local[n] == kNone) { local[n] = static_cast<Index>(global.size()); global.push_back(n); }
      a[k] = local[n];
    }
    lh.push_back(a);
  }
  std::vector<Vec3> pts;
  std::vector<NodeMove> moves;
  for (Index n : global) {
    pts.push_back(m.nodes.point(n));
    moves.push_back(in_patch[n] ? move_of(m, n, cad) : NodeMove::fixed());
  }
  const std::vector<Vec3> before = pts;
  maximize_min_scaled_jacobian(pts, lh, moves, opt.optimizer);
  Index moved = 0;
  for (std::size_t i = 0; i < global.size(); ++i) {
    if (pts[i] == before[i]) continue;
    ++moved;
    m.nodes.set_point(global[i], pts[i]);
    if (cad) update_owner(m, global[i], *cad);
  }
  return moved;
}

}  // namespace

Status improve_hex_mesh_fallback(Mesh& mesh, const CadQuery* cad, const LocalImproveOptions& opt,
                                 LocalImproveReport& rep, const Context& ctx) {
  rep = {};
  Measure m = measure(mesh, opt.target_min_sj, ctx);
  rep.invalid_before = m.invalid;
  rep.min_sj_before = m.min_sj;
  const NodeHexes nh = node_to_hex(mesh.hexes, mesh.nodes.size());
  for (int round = 0; round < opt.max_rounds && !m.bad.empty() && !ctx.stop(); ++round) {
    rep.rounds = round + 1;
    const Index moved = improve_patch(mesh, nh, m.bad, cad, opt);
    rep.nodes_moved += moved;
    const Measure next = measure(mesh, opt.target_min_sj, ctx);
    const bool progress = next.invalid < m.invalid || next.min_sj > m.min_sj + 1e-6;
    m = next;
    if (!progress || moved == 0) break;
  }
  rep.invalid_after = m.invalid;
  rep.min_sj_after = m.min_sj;
  rep.worst_hex = m.worst;
  if (m.worst != kNone) {
    Vec3 c = Vec3::Zero();
    for (const Vec3& p : mesh.hex_points(m.worst)) c += p / 8.0;
    rep.worst_point = c;
  }
  if (m.invalid > 0)
    return Status::Failed(std::to_string(m.invalid) + " hexes are invalid after improvement; worst hex " +
                          std::to_string(m.worst) + " at (" + std::to_string(rep.worst_point.x()) +
                          ", " + std::to_string(rep.worst_point.y()) + ", " +
                          std::to_string(rep.worst_point.z()) + ")");
  if (m.min_sj < opt.target_min_sj)
    return Status::Warning("minimum scaled Jacobian " + std::to_string(m.min_sj) + " below the target " +
                           std::to_string(opt.target_min_sj));
  return Status::Ok();
}

}  // namespace geode
