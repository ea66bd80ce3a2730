#include "mesher/volume/map/map_volume.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "mesher/core/hex_table.h"
#include "mesher/volume/map/check_hexes.h"
#include "mesher/volume/map/volume_boundary.h"

namespace geode {
namespace {

using volume::Lattice;

// The structured grid of lattice points: node id per point (kNone where no inside cell touches).
struct Grid {
  std::array<int, 3> n{{0, 0, 0}};  // points per axis = dims + 1
  std::vector<Index> node;
  std::vector<char> boundary;       // the node is a surface node
  Index at(int i, int j, int k) const { return i + n[0] * (j + n[1] * k); }
  Index at(const std::array<int, 3>& p) const { return at(p[0], p[1], p[2]); }
};

// Surface nodes at their lattice points, new volume-owned nodes at the other corners of inside
// cells (in lattice order, so the numbering is deterministic).
void fill_grid(const Lattice& L, Index volume, Mesh& out, Grid& g) {
  for (int a = 0; a < 3; ++a) g.n[a] = L.dims[a] + 1;
  g.node.assign(static_cast<std::size_t>(g.n[0]) * g.n[1] * g.n[2], kNone);
  g.boundary.assign(g.node.size(), 0);
  for (Index v = 0; v < static_cast<Index>(L.point.size()); ++v)
    if (L.point[v][0] >= 0) { g.node[g.at(L.point[v])] = v; g.boundary[g.at(L.point[v])] = 1; }
  std::vector<char> used(g.node.size(), 0);
  for (int k = 0; k < L.dims[2]; ++k)
    for (int j = 0; j < L.dims[1]; ++j)
      for (int i = 0; i < L.dims[0]; ++i) {
        if (!L.inside[L.cell(i, j, k)]) continue;
        for (const auto& r : kHexCornerRef) used[g.at(i + r[0], j + r[1], k + r[2])] = 1;
      }
  const Owner own{OwnerDim::kVolume, volume, 0.0, 0.0};
  for (std::size_t p = 0; p < g.node.size(); ++p)
    if (used[p] && g.node[p] == kNone) g.node[p] = out.nodes.add(Vec3::Zero(), own);
}

// Arc-length fraction at index `along` of the grid line along axis a through the point q (whose
// a-coordinate is ignored).
double line_fraction(const Grid& g, const Nodes& x, int a, std::array<int, 3> q, int along) {
  double total = 0.0, upto = 0.0;
  for (int s = 0; s + 1 < g.n[a]; ++s) {
    std::array<int, 3> p0 = q, p1 = q;
    p0[a] = s;
    p1[a] = s + 1;
    const double l = (x.point(g.node[g.at(p1)]) - x.point(g.node[g.at(p0)])).norm();
    total += l;
    if (s < along) upto += l;
  }
  return total > 0 ? upto / total : double(along) / (g.n[a] - 1);
}

// Trilinearly blended transfinite interpolation (Gordon and Hall 1973) of the box's interior.
void tfi_box(const Grid& g, Nodes& x) {
  const int I = g.n[0] - 1, J = g.n[1] - 1, K = g.n[2] - 1;
  auto X = [&](int i, int j, int k) { return x.point(g.node[g.at(i, j, k)]); };
  for (int k = 1; k < K; ++k)
    for (int j = 1; j < J; ++j)
      for (int i = 1; i < I; ++i) {
        const std::array<int, 3> idx{{i, j, k}};
        std::array<double, 3> t{};
        for (int a = 0; a < 3; ++a) {
          const int b = (a + 1) % 3, c = (a + 2) % 3;
          const double tb = double(idx[b]) / (g.n[b] - 1), tc = double(idx[c]) / (g.n[c] - 1);
          std::array<int, 3> q = idx;
          double f = 0.0;
          q[b] = 0;            f += (1 - tb) * line_fraction(g, x, a, q, idx[a]);
          q[b] = g.n[b] - 1;   f += tb * line_fraction(g, x, a, q, idx[a]);
          q = idx; q[c] = 0;   f += (1 - tc) * line_fraction(g, x, a, q, idx[a]);
          q[c] = g.n[c] - 1;   f += tc * line_fraction(g, x, a, q, idx[a]);
          t[a] = 0.5 * f;
        }
        const double u = t[0], v = t[1], w = t[2];
        const Vec3 U = (1 - u) * X(0, j, k) + u * X(I, j, k);
        const Vec3 V = (1 - v) * X(i, 0, k) + v * X(i, J, k);
        const Vec3 W = (1 - w) * X(i, j, 0) + w * X(i, j, K);
        const Vec3 UV = (1 - u) * (1 - v) * X(0, 0, k) + (1 - u) * v * X(0, J, k) +
                        u * (1 - v) * X(I, 0, k) + u * v * X(I, J, k);
        const Vec3 VW = (1 - v) * (1 - w) * X(i, 0, 0) + (1 - v) * w * X(i, 0, K) +
                        v * (1 - w) * X(i, J, 0) + v * w * X(i, J, K);
        const Vec3 UW = (1 - u) * (1 - w) * X(0, j, 0) + (1 - u) * w * X(0, j, K) +
                        u * (1 - w) * X(I, j, 0) + u * w * X(I, j, K);
        Vec3 UVW = Vec3::Zero();
        for (const auto& r : kHexCornerRef)
          UVW += (r[0] ? u : 1 - u) * (r[1] ? v : 1 - v) * (r[2] ? w : 1 - w) *
                 X(r[0] * I, r[1] * J, r[2] * K);
        x.set_point(g.node[g.at(i, j, k)], U + V + W - UV - VW - UW + UVW);
      }
}

// Submap: line interpolation between the boundary nodes where each lattice line leaves the
// volume, averaged over the three axes, then Gauss-Seidel Laplacian smoothing on the lattice.
void fill_submap(const Grid& g, const MapOptions& opt, double diag, Nodes& x) {
  std::vector<Index> interior;
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const Index p = g.at(i, j, k);
        if (g.node[p] == kNone || g.boundary[p]) continue;
        interior.push_back(p);
        const std::array<int, 3> idx{{i, j, k}};
        Vec3 sum = Vec3::Zero();
        int count = 0;
        for (int a = 0; a < 3; ++a) {
          std::array<int, 3> lo = idx, hi = idx;
          while (lo[a] > 0 && !g.boundary[g.at(lo)]) --lo[a];
          while (hi[a] + 1 < g.n[a] && !g.boundary[g.at(hi)]) ++hi[a];
          if (!g.boundary[g.at(lo)] || !g.boundary[g.at(hi)] || hi[a] == lo[a]) continue;
          const double t = double(idx[a] - lo[a]) / (hi[a] - lo[a]);
          sum += (1 - t) * x.point(g.node[g.at(lo)]) + t * x.point(g.node[g.at(hi)]);
          ++count;
        }
        if (count) x.set_point(g.node[p], sum / count);
      }
  const int stride[3] = {1, g.n[0], g.n[0] * g.n[1]};
  for (int it = 0; it < opt.smooth_iterations; ++it) {
    double moved = 0.0;
    for (Index p : interior) {
      Vec3 s = Vec3::Zero();
      for (int a = 0; a < 3; ++a)
        s += x.point(g.node[p - stride[a]]) + x.point(g.node[p + stride[a]]);
      s /= 6.0;
      moved = std::max(moved, (s - x.point(g.node[p])).norm());
      x.set_point(g.node[p], s);
    }
    if (moved <= opt.smooth_tolerance * diag) break;
  }
}

void add_hexes(const Lattice& L, const Grid& g, Index block, Mesh& out) {
  for (int k = 0; k < L.dims[2]; ++k)
    for (int j = 0; j < L.dims[1]; ++j)
      for (int i = 0; i < L.dims[0]; ++i) {
        if (!L.inside[L.cell(i, j, k)]) continue;
        Hex h;
        for (int c = 0; c < 8; ++c) {
          const auto& r = kHexCornerRef[c];
          h[c] = g.node[g.at(i + r[0], j + r[1], k + r[2])];
        }
        out.hexes.push_back(h);
        out.hex_block.push_back(block);
      }
}

}  // namespace

Status mesh_volume_map(const CadQuery& cad, Index volume, const Mesh& surface,
                       const MapOptions& opt, Mesh& out, MapReport* report, const Context& ctx) {
  out = Mesh{};
  out.nodes = surface.nodes;
  MapReport rep;
  volume::VolumeBoundary vb;
  Status s = volume::volume_boundary(cad, volume, surface, vb);
  if (!s.ok()) return s;
  Lattice L;
  s = volume::build_lattice(surface.nodes, vb.quads, opt.lattice, L);
  if (!s.ok()) return Status::Failed("volume " + std::to_string(volume) + " is not mappable: " + s.message);
  rep.dims = L.dims;
  rep.submap = !L.full_box();
  Grid g;
  const Index before = out.nodes.size();
  fill_grid(L, volume, out, g);
  rep.new_nodes = out.nodes.size() - before;
  if (L.full_box()) {
    tfi_box(g, out.nodes);
  } else {
    Vec3 lo = surface.nodes.point(vb.quads[0][0]), hi = lo;
    for (const Quad& q : vb.quads)
      for (Index n : q) { lo = lo.cwiseMin(surface.nodes.point(n)); hi = hi.cwiseMax(surface.nodes.point(n)); }
    fill_submap(g, opt, (hi - lo).norm(), out.nodes);
  }
  out.blocks.push_back({1, "volume" + std::to_string(volume), volume, "map"});
  add_hexes(L, g, 0, out);
  out.quads = vb.quads;
  out.quad_face = vb.face;
  const Status checked = volume::check_volume_hexes(
      out, out.num_quads(), opt.improve, opt.improve_below_sj, opt.improve_options,
      "volume " + std::to_string(volume) + ": map: ", rep, ctx);
  if (report) *report = rep;
  return checked;
}

}  // namespace geode
