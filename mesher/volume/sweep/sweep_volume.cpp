#include "mesher/volume/sweep/sweep_volume.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>
#include <vector>

#include "mesher/core/quality.h"
#include "mesher/volume/map/check_hexes.h"
#include "mesher/volume/map/volume_boundary.h"
#include "mesher/volume/sweep/lsq_projection.h"
#include "mesher/volume/sweep/sweep_columns.h"

namespace geode {
namespace {

using volume::AffineFit;
using volume::SweepColumns;

std::vector<Vec3> layer_points(const SweepColumns& sc, const Nodes& nodes, Index k) {
  std::vector<Vec3> p(sc.boundary.size());
  for (std::size_t b = 0; b < p.size(); ++b) p[b] = nodes.point(sc.at(b, k));
  return p;
}

// Mean normalized arc length of layer k along the columns, k = 0..L.
std::vector<double> layer_weights(const SweepColumns& sc, const Nodes& nodes) {
  const Index L = sc.layers;
  std::vector<double> w(L + 1, 0.0);
  for (std::size_t b = 0; b < sc.boundary.size(); ++b) {
    std::vector<double> s(L + 1, 0.0);
    for (Index k = 1; k <= L; ++k)
      s[k] = s[k - 1] + (nodes.point(sc.at(b, k)) - nodes.point(sc.at(b, k - 1))).norm();
    for (Index k = 0; k <= L; ++k) w[k] += s[L] > 0 ? s[k] / s[L] : double(k) / L;
  }
  for (double& x : w) x /= double(sc.boundary.size());
  return w;
}

double rms_radius(const std::vector<Vec3>& p) {
  Vec3 c = Vec3::Zero();
  for (const Vec3& q : p) c += q;
  c /= double(p.size());
  double s = 0.0;
  for (const Vec3& q : p) s += (q - c).squaredNorm();
  return std::sqrt(s / double(p.size()));
}

// The target layer: source interior nodes projected, then snapped onto the target face.
void place_target(const CadQuery& cad, Index target, const SweepColumns& sc,
                  const std::vector<Vec3>& x0, const std::vector<Vec3>& p0, const AffineFit& fit,
                  const SweepOptions& opt, std::vector<Vec3>& pL, std::vector<Owner>& own,
                  SweepReport& rep) {
  pL.resize(p0.size());
  own.assign(p0.size(), Owner{OwnerDim::kSurface, target, 0.0, 0.0});
  for (std::size_t i = 0; i < p0.size(); ++i) {
    const Vec3 q = opt.residual_correction ? volume::project_point(fit, x0, p0[i]) : fit(p0[i]);
    const Projection pr = cad.project_to_face(target, q);
    if (!pr.ok) { pL[i] = q; ++rep.target_projection_failures; continue; }
    pL[i] = pr.p;
    own[i].u = pr.u;
    own[i].v = pr.v;
  }
  (void)sc;
}

// New nodes of layers 1..L (layer L on the target face, last) in `out`; the interior node ids of
// every layer (layer 0: the source's own).
std::vector<std::vector<Index>> place_layers(const CadQuery& cad, Index volume, Index target_face,
                                             const Mesh& surface, const SweepColumns& sc,
                                             const SweepOptions& opt, Mesh& out, SweepReport& rep) {
  const Index L = sc.layers;
  const std::vector<Vec3> x0 = layer_points(sc, surface.nodes, 0);
  const std::vector<Vec3> xL = layer_points(sc, surface.nodes, L);
  std::vector<Vec3> p0(sc.interior.size());
  for (std::size_t i = 0; i < p0.size(); ++i) p0[i] = surface.nodes.point(sc.interior[i]);
  const double r0 = rms_radius(x0);
  const std::vector<double> w = layer_weights(sc, surface.nodes);

  // Interior node ids per layer: layer 0 the source's own, then new ones.
  std::vector<std::vector<Index>> ids(L + 1);
  ids[0] = sc.interior;
  const AffineFit fitL = volume::fit_affine(x0, xL, sc.edges);
  rep.max_residual_rel = r0 > 0 ? fitL.max_residual / r0 : 0.0;
  std::vector<Vec3> pL;
  std::vector<Owner> ownL;
  place_target(cad, target_face, sc, x0, p0, fitL, opt, pL, ownL, rep);
  const Index first_new = out.nodes.size();
  for (Index k = 1; k < L; ++k) {
    const std::vector<Vec3> xk = layer_points(sc, surface.nodes, k);
    const AffineFit fwd = volume::fit_affine(x0, xk, sc.edges);
    const AffineFit bwd = volume::fit_affine(xL, xk, sc.edges);
    rep.max_residual_rel = std::max(rep.max_residual_rel, r0 > 0 ? fwd.max_residual / r0 : 0.0);
    const double t = opt.blend_from_target ? w[k] : 0.0;
    for (std::size_t i = 0; i < p0.size(); ++i) {
      const Vec3 a = opt.residual_correction ? volume::project_point(fwd, x0, p0[i]) : fwd(p0[i]);
      const Vec3 b = opt.residual_correction ? volume::project_point(bwd, xL, pL[i]) : bwd(pL[i]);
      ids[k].push_back(out.nodes.add((1 - t) * a + t * b, {OwnerDim::kVolume, volume, 0.0, 0.0}));
    }
  }
  for (std::size_t i = 0; i < p0.size(); ++i) ids[L].push_back(out.nodes.add(pL[i], ownL[i]));
  rep.new_nodes = out.nodes.size() - first_new;
  return ids;
}

}  // namespace

Status mesh_volume_sweep(const CadQuery& cad, Index volume, Index source_face, Index target_face,
                         const Mesh& surface, const SweepOptions& opt, Mesh& out,
                         SweepReport* report, const Context& ctx) {
  out = Mesh{};
  out.nodes = surface.nodes;
  SweepReport rep;
  const std::string where = "volume " + std::to_string(volume) + ": sweep " +
                            std::to_string(source_face) + "->" + std::to_string(target_face) + ": ";
  // A target face the surface mesher failed on is not needed (the sweep re-meshes it); a failed
  // source is: swap them.
  auto has_quads = [&](Index f) {
    return std::find(surface.quad_face.begin(), surface.quad_face.end(), f) != surface.quad_face.end();
  };
  if (!has_quads(source_face) && has_quads(target_face)) {
    std::swap(source_face, target_face);
    rep.swapped = true;
  }
  volume::VolumeBoundary vb;
  Status s = volume::volume_boundary(cad, volume, surface, vb,
                                     has_quads(target_face) ? kNone : target_face);
  if (!s.ok()) return s;
  SweepColumns sc;
  s = volume::sweep_columns(vb.quads, vb.face, source_face, target_face, sc);
  if (!s.ok()) return Status::Failed(where + s.message);
  const Index L = sc.layers;
  rep.layers = L;
  rep.source_quads = static_cast<Index>(sc.source.size());

  const std::vector<std::vector<Index>> ids =
      place_layers(cad, volume, target_face, surface, sc, opt, out, rep);

  // Node of source node n at layer k.
  std::unordered_map<Index, std::pair<bool, Index>> where_is;  // boundary?, position
  for (std::size_t b = 0; b < sc.boundary.size(); ++b) where_is[sc.boundary[b]] = {true, Index(b)};
  for (std::size_t i = 0; i < sc.interior.size(); ++i) where_is[sc.interior[i]] = {false, Index(i)};
  auto node = [&](Index n, Index k) {
    const auto& [bnd, i] = where_is.at(n);
    return bnd ? sc.at(i, k) : ids[k][i];
  };
  for (Index k = 0; k < L; ++k)
    for (const Quad& q : sc.source) {
      // q runs counter-clockwise about the source's outward normal, against the sweep: reversed
      // it is the VTK bottom (0, 1, 2, 3 counter-clockwise about the direction to the top).
      const Index a = q[0], b = q[3], c = q[2], d = q[1];
      out.hexes.push_back({node(a, k), node(b, k), node(c, k), node(d, k), node(a, k + 1),
                           node(b, k + 1), node(c, k + 1), node(d, k + 1)});
      out.hex_block.push_back(0);
    }
  // Open boundary (no target quads): the orientation's sign was not decided; turn every hex and
  // quad over if the hexes came out negative.
  if (!vb.closed) {
    double vol = 0.0;
    for (Index h = 0; h < out.num_hexes(); ++h) vol += hex_volume(out.hex_points(h));
    if (vol < 0) {
      for (Hex& h : out.hexes) h = {h[0], h[3], h[2], h[1], h[4], h[7], h[6], h[5]};
      for (Quad& q : sc.source) std::swap(q[1], q[3]);
      for (Quad& q : vb.quads) std::swap(q[1], q[3]);
    }
  }
  out.blocks.push_back({1, "volume" + std::to_string(volume), volume, "sweep"});
  for (std::size_t q = 0; q < vb.quads.size(); ++q) {
    if (vb.face[q] == target_face) continue;
    out.quads.push_back(vb.quads[q]);
    out.quad_face.push_back(vb.face[q]);
  }
  const Index surface_quads = out.num_quads();  // the target's, after them, are the sweep's own
  for (const Quad& q : sc.source) {
    out.quads.push_back({node(q[0], L), node(q[3], L), node(q[2], L), node(q[1], L)});
    out.quad_face.push_back(target_face);
  }
  const Status checked = volume::check_volume_hexes(out, surface_quads, opt.improve,
                                                    opt.improve_below_sj, opt.improve_options,
                                                    where, rep, ctx);
  if (report) *report = rep;
  return checked;
}

}  // namespace geode
