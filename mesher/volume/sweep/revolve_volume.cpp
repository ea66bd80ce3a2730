#include "mesher/volume/sweep/revolve_volume.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

#include "mesher/core/quality.h"
#include "mesher/grid/planar_cad.h"
#include "mesher/surface/mesh_face.h"
#include "mesher/volume/map/check_hexes.h"
#include "mesher/volume/map/volume_boundary.h"
#include "mesher/volume/sweep/lsq_projection.h"

namespace geode {
namespace {

using volume::QuadEdgeMap;

struct Frame {
  Vec3 o, a, e1, e2;
  Vec3 rel(const Vec3& p) const { return p - o; }
  double theta(const Vec3& p) const {
    const Vec3 d = rel(p);
    return std::atan2(d.dot(e2), d.dot(e1));
  }
  double radius(const Vec3& p) const {
    const Vec3 d = rel(p);
    return (d - d.dot(a) * a).norm();
  }
};

Vec3 quad_normal(const Nodes& n, const Quad& q) {
  return (n.point(q[2]) - n.point(q[0])).cross(n.point(q[3]) - n.point(q[1]));
}

// The closed loops of the boundary edges of `quads` (edges used once), each ordered by increasing
// angle and started at its node on the cut (theta = 0).
Status cap_loops(const std::vector<Quad>& quads, const Nodes& nodes, const Frame& fr, double tol,
                 std::vector<std::vector<Index>>& loops) {
  std::map<std::pair<Index, Index>, int> count;
  for (const Quad& q : quads)
    for (int e = 0; e < 4; ++e) {
      const Index a = q[e], b = q[(e + 1) % 4];
      ++count[{std::min(a, b), std::max(a, b)}];
    }
  std::map<Index, std::vector<Index>> nb;
  for (const auto& [e, c] : count)
    if (c == 1) { nb[e.first].push_back(e.second); nb[e.second].push_back(e.first); }
  std::map<Index, bool> seen;
  for (const auto& [start, adj] : nb) {
    if (seen[start]) continue;
    std::vector<Index> loop{start};
    seen[start] = true;
    for (Index prev = kNone, cur = start;;) {
      const std::vector<Index>& n = nb[cur];
      if (n.size() != 2) return Status::Failed("cap boundary node " + std::to_string(cur) + " is not on one loop");
      const Index next = n[0] != prev ? n[0] : n[1];
      if (next == start) break;
      if (seen[next]) return Status::Failed("cap boundary loops cross");
      seen[next] = true;
      loop.push_back(next);
      prev = cur;
      cur = next;
    }
    // Direction of increasing angle, then start at the cut.
    const double d = std::remainder(fr.theta(nodes.point(loop[1])) - fr.theta(nodes.point(loop[0])), 2 * M_PI);
    if (d < 0) std::reverse(loop.begin(), loop.end());
    std::size_t s = 0;
    for (std::size_t i = 1; i < loop.size(); ++i)
      if (std::abs(fr.theta(nodes.point(loop[i]))) < std::abs(fr.theta(nodes.point(loop[s])))) s = i;
    const Vec3 d0 = fr.rel(nodes.point(loop[s]));
    if (std::abs(d0.dot(fr.e2)) > tol || d0.dot(fr.e1) <= 0)
      return Status::Failed("a cap loop has no node on the cut");
    std::rotate(loop.begin(), loop.begin() + s, loop.end());
    loops.push_back(loop);
  }
  return Status::Ok();
}

// The polar grid of annular cap `face` between its two loops, appended to `quads` (outward as the
// surface quads of the face were, sign `outward` of the normal along the axis).
Status cap_grid(const CadQuery& cad, Index face, const std::vector<Quad>& old, const Frame& fr,
                double tol, Index m_given, Mesh& out, std::vector<Quad>& quads,
                std::vector<Index>& qface, double* ratio = nullptr) {
  std::vector<std::vector<Index>> loops;
  Status s = cap_loops(old, out.nodes, fr, tol, loops);
  if (!s.ok()) return Status::Failed("cap face " + std::to_string(face) + ": " + s.message);
  if (loops.size() != 2) return Status::Failed("cap face " + std::to_string(face) + " is not an annulus");
  auto mean_r = [&](const std::vector<Index>& l) {
    double r = 0;
    for (Index n : l) r += fr.radius(out.nodes.point(n));
    return r / double(l.size());
  };
  if (mean_r(loops[0]) > mean_r(loops[1])) std::swap(loops[0], loops[1]);
  const std::vector<Index>& in = loops[0];
  const std::vector<Index>& ou = loops[1];
  if (in.size() != ou.size())
    return Status::Failed("cap face " + std::to_string(face) + ": inner loop has " +
                          std::to_string(in.size()) + " nodes, outer " + std::to_string(ou.size()));
  double h = 0, outward = 0;
  for (const Quad& q : old) {
    for (int e = 0; e < 4; ++e) h += (out.nodes.point(q[e]) - out.nodes.point(q[(e + 1) % 4])).norm();
    outward += quad_normal(out.nodes, q).dot(fr.a);
  }
  h /= 4.0 * double(old.size());
  const Index K = static_cast<Index>(in.size());
  const double width = (out.nodes.point(ou[0]) - out.nodes.point(in[0])).norm();
  if (ratio) { *ratio = width / h; return Status::Ok(); }  // the rings it would get, unrounded
  const Index m = m_given;
  std::vector<Index> g(K * (m + 1));  // node at angle k, ring j: g[k * (m + 1) + j]
  for (Index k = 0; k < K; ++k) {
    g[k * (m + 1)] = in[k];
    g[k * (m + 1) + m] = ou[k];
    for (Index j = 1; j < m; ++j) {
      const double t = double(j) / double(m);
      const Vec3 p = (1 - t) * out.nodes.point(in[k]) + t * out.nodes.point(ou[k]);
      const Projection pr = cad.project_to_face(face, p);
      g[k * (m + 1) + j] = pr.ok ? out.nodes.add(pr.p, {OwnerDim::kSurface, face, pr.u, pr.v})
                                 : out.nodes.add(p, {OwnerDim::kSurface, face, 0.0, 0.0});
    }
  }
  for (Index k = 0; k < K; ++k)
    for (Index j = 0; j < m; ++j) {
      const Index k1 = (k + 1) % K;
      Quad q{g[k * (m + 1) + j], g[k1 * (m + 1) + j], g[k1 * (m + 1) + j + 1], g[k * (m + 1) + j + 1]};
      if (quad_normal(out.nodes, q).dot(fr.a) * outward < 0) std::swap(q[1], q[3]);
      quads.push_back(q);
      qface.push_back(face);
    }
  return Status::Ok();
}

// The cut loop (nodes on the half-plane theta = 0, in loop order) and each node's angular column
// (K nodes, the node itself first), from the closed structured boundary `quads`.
struct Columns {
  std::vector<Index> loop;
  std::vector<std::vector<Index>> col;  // per loop position
  Index K = 0;
};

Status cut_loop(const std::vector<Quad>& quads, const Nodes& nodes, const Frame& fr, double tol,
                std::vector<Index>& loop) {
  auto on_cut = [&](Index n) {
    const Vec3 d = fr.rel(nodes.point(n));
    return std::abs(d.dot(fr.e2)) <= tol && d.dot(fr.e1) > 0;
  };
  std::map<Index, std::vector<Index>> nb;
  std::map<std::pair<Index, Index>, bool> seen;
  for (const Quad& q : quads)
    for (int e = 0; e < 4; ++e) {
      const Index a = q[e], b = q[(e + 1) % 4];
      if (!on_cut(a) || !on_cut(b) || seen[{std::min(a, b), std::max(a, b)}]) continue;
      seen[{std::min(a, b), std::max(a, b)}] = true;
      nb[a].push_back(b);
      nb[b].push_back(a);
    }
  if (nb.empty()) return Status::Failed("no boundary edge on the cut");
  const Index start = nb.begin()->first;
  loop = {start};
  for (Index prev = kNone, cur = start;;) {
    const std::vector<Index>& n = nb[cur];
    if (n.size() != 2) return Status::Failed("cut node " + std::to_string(cur) + " has " + std::to_string(n.size()) + " cut edges");
    const Index next = n[0] != prev ? n[0] : n[1];
    if (next == start) break;
    loop.push_back(next);
    if (loop.size() > nb.size()) return Status::Failed("the cut edges do not form one loop");
    prev = cur;
    cur = next;
  }
  if (loop.size() != nb.size()) return Status::Failed("the cut edges form more than one loop");
  return Status::Ok();
}

// From the cut edge (a, b), the quads on the side of increasing angle, around to (a, b) again.
Status walk_around(const std::vector<Quad>& quads, const QuadEdgeMap& em, const Nodes& nodes,
                   const Frame& fr, Index a, Index b, std::vector<char>& used,
                   std::vector<Index>& ca, std::vector<Index>& cb) {
  const QuadEdgeMap::Uses* u = em.find(a, b);
  if (!u || u->n != 2) return Status::Failed("cut edge without two quads");
  auto centroid_up = [&](Index q) {
    Vec3 c = Vec3::Zero();
    for (Index n : quads[q]) c += nodes.point(n);
    return fr.rel(c / 4.0).dot(fr.e2) > 0;
  };
  Index q = centroid_up(u->quad[0]) ? u->quad[0] : u->quad[1];
  ca = {a};
  cb = {b};
  for (Index x = a, y = b;;) {
    if (used[q]) return Status::Failed("boundary quad " + std::to_string(q) + " in two angular columns");
    used[q] = 1;
    const Quad& Q = quads[q];
    const int ix = int(std::find(Q.begin(), Q.end(), x) - Q.begin());
    const int iy = int(std::find(Q.begin(), Q.end(), y) - Q.begin());
    const int ix2 = (iy == (ix + 1) % 4) ? (ix + 3) % 4 : (ix + 1) % 4;
    const int iy2 = (iy == (ix + 1) % 4) ? (iy + 1) % 4 : (iy + 3) % 4;
    x = Q[ix2];
    y = Q[iy2];
    if (x == a && y == b) break;
    ca.push_back(x);
    cb.push_back(y);
    q = em.other(x, y, q);
    if (q == kNone) return Status::Failed("angular column leaves the boundary");
  }
  return Status::Ok();
}

Status angular_columns(const std::vector<Quad>& quads, const Nodes& nodes, const Frame& fr,
                       double tol, Columns& c) {
  Status s = cut_loop(quads, nodes, fr, tol, c.loop);
  if (!s.ok()) return s;
  QuadEdgeMap em;
  if (!em.build(quads)) return Status::Failed("boundary edge with more than two quads");
  std::vector<char> used(quads.size(), 0);
  const std::size_t P = c.loop.size();
  c.col.assign(P, {});
  for (std::size_t i = 0; i < P; ++i) {
    std::vector<Index> ca, cb;
    s = walk_around(quads, em, nodes, fr, c.loop[i], c.loop[(i + 1) % P], used, ca, cb);
    if (!s.ok()) return s;
    if (i == 0) c.K = static_cast<Index>(ca.size());
    if (static_cast<Index>(ca.size()) != c.K)
      return Status::Failed("angular columns of " + std::to_string(c.K) + " and " +
                            std::to_string(ca.size()) + " quads");
    for (auto [pos, col] : {std::pair{i, &ca}, std::pair{(i + 1) % P, &cb}}) {
      if (c.col[pos].empty()) c.col[pos] = *col;
      else if (c.col[pos] != *col) return Status::Failed("angular columns disagree at a cut node");
    }
  }
  if (std::find(used.begin(), used.end(), 0) != used.end())
    return Status::Failed("a boundary quad is in no angular column");
  return Status::Ok();
}

// The section: quads of the cut loop meshed on the meridian plane; `sec` gets the loop nodes first
// (positions 0..P-1), then the interior nodes.
Status mesh_section(const CadQuery& cad, const Frame& fr, const Columns& c, const Nodes& nodes,
                    Mesh& sec, const Context& ctx) {
  PlanarCad pc(&cad);
  const Index plane = pc.add_plane(fr.o, fr.e2);
  const std::size_t P = c.loop.size();
  FaceBoundary b;
  b.face = plane;
  double area = 0, h = 0;
  std::vector<std::array<double, 2>> uv(P);
  for (std::size_t i = 0; i < P; ++i) {
    const Projection pr = pc.project_to_face(plane, nodes.point(c.loop[i]), std::nullopt);
    uv[i] = {pr.u, pr.v};
    h += (nodes.point(c.loop[i]) - nodes.point(c.loop[(i + 1) % P])).norm();
  }
  h /= double(P);
  for (std::size_t i = 0; i < P; ++i)
    area += uv[i][0] * uv[(i + 1) % P][1] - uv[(i + 1) % P][0] * uv[i][1];
  std::vector<Index> order(P);
  for (std::size_t i = 0; i < P; ++i) order[i] = area > 0 ? Index(i) : Index((P - i) % P);
  for (std::size_t i = 0; i < P; ++i) {
    const Index k = order[i];
    sec.nodes.add(nodes.point(c.loop[k]), {OwnerDim::kSurface, plane, uv[k][0], uv[k][1]});
    b.loop_nodes.push_back(Index(i));
    b.u.push_back(uv[k][0]);
    b.v.push_back(uv[k][1]);
    if (nodes.owner_dim[c.loop[k]] == OwnerDim::kVertex) b.vertex_positions.push_back(Index(i));
  }
  b.loop_offsets.push_back(Index(P));
  // Back to loop positions: section node i is loop position order[i].
  // Size: the boundary's own edge lengths, inverse-distance weighted (power 2) from the edges'
  // midpoints, so the section grades as its boundary does (a constant size paved quads with three
  // nodes on a straight side where the curve meshes are finer than the mean).
  std::vector<Vec3> mid(P);
  std::vector<double> len(P);
  for (std::size_t i = 0; i < P; ++i) {
    const Vec3 a = sec.nodes.point(Index(i)), b2 = sec.nodes.point(Index((i + 1) % P));
    mid[i] = 0.5 * (a + b2);
    len[i] = (b2 - a).norm();
  }
  auto size = [&](const Vec3& p) {
    double sw = 0, s = 0;
    for (std::size_t i = 0; i < P; ++i) {
      const double d2 = (p - mid[i]).squaredNorm();
      if (d2 < 1e-24) return len[i];
      sw += 1.0 / d2;
      s += len[i] / d2;
    }
    return sw > 0 ? s / sw : h;
  };
  Status s = mesh_face(pc, b, size, FaceMeshOptions{}, sec, ctx);
  if (!s.ok()) return Status::Failed("meridian section: " + s.message);
  for (Quad& q : sec.quads)
    for (Index& n : q)
      if (n < Index(P)) n = order[n] + 0;  // loop position
  // Interior node positions stay as they are; loop nodes are re-read from `nodes` by position.
  return Status::Ok();
}

}  // namespace

Status mesh_volume_revolve(const CadQuery& cad, Index volume, const RevolveSpec& spec,
                           const Mesh& surface, const SweepOptions& opt, Mesh& out,
                           SweepReport* report, const Context& ctx) {
  out = Mesh{};
  out.nodes = surface.nodes;
  SweepReport rep;
  const std::string where = "volume " + std::to_string(volume) + ": revolve sweep: ";
  Frame fr{spec.origin, spec.axis.normalized(), spec.radial0.normalized(), Vec3::Zero()};
  fr.e2 = fr.a.cross(fr.e1);
  volume::VolumeBoundary vb;
  Status s = volume::volume_boundary(cad, volume, surface, vb);
  if (!s.ok()) return s;
  double diag = 0;
  for (const Quad& q : vb.quads)
    diag = std::max(diag, fr.radius(surface.nodes.point(q[0])));
  const double tol = 1e-7 * std::max(diag, 1e-12);
  std::vector<Quad> quads;
  std::vector<Index> qface;
  std::map<Index, std::vector<Quad>> capq;
  for (std::size_t q = 0; q < vb.quads.size(); ++q) {
    if (std::binary_search(spec.caps.begin(), spec.caps.end(), vb.face[q])) {
      capq[vb.face[q]].push_back(vb.quads[q]);
      continue;
    }
    quads.push_back(vb.quads[q]);
    qface.push_back(vb.face[q]);
  }
  const Index surface_quads = static_cast<Index>(quads.size());  // cap_grid appends the caps'
  // Rings per cap: width / the cap's mean quad edge, rounded, and one cap moved towards its
  // unrounded count when the section's boundary (cut edges of the sides plus the rings) is odd.
  Index cut_edges = 0;
  {
    std::map<std::pair<Index, Index>, bool> seen;
    auto on_cut = [&](Index n) {
      const Vec3 d = fr.rel(out.nodes.point(n));
      return std::abs(d.dot(fr.e2)) <= tol && d.dot(fr.e1) > 0;
    };
    for (const Quad& q : quads)
      for (int e = 0; e < 4; ++e) {
        const Index a = q[e], b = q[(e + 1) % 4];
        if (on_cut(a) && on_cut(b) && !seen[{std::min(a, b), std::max(a, b)}]) {
          seen[{std::min(a, b), std::max(a, b)}] = true;
          ++cut_edges;
        }
      }
  }
  std::map<Index, Index> rings;
  std::map<Index, double> ratio;
  Index total = cut_edges;
  for (const auto& [f, old] : capq) {
    s = cap_grid(cad, f, old, fr, tol, 0, out, quads, qface, &ratio[f]);
    if (!s.ok()) return Status::Failed(where + s.message);
    rings[f] = std::max<Index>(1, std::lround(ratio[f]));
    total += rings[f];
  }
  if (total % 2 && !capq.empty()) {
    Index best = capq.begin()->first;
    for (const auto& [f, r] : ratio)
      if (std::abs(r - double(rings[f])) > std::abs(ratio[best] - double(rings[best]))) best = f;
    rings[best] += (ratio[best] > double(rings[best]) || rings[best] == 1) ? 1 : -1;
  }
  for (const auto& [f, old] : capq) {
    s = cap_grid(cad, f, old, fr, tol, rings[f], out, quads, qface);
    if (!s.ok()) return Status::Failed(where + s.message);
  }
  Columns c;
  s = angular_columns(quads, out.nodes, fr, tol, c);
  if (!s.ok()) return Status::Failed(where + s.message);
  Mesh sec;
  s = mesh_section(cad, fr, c, out.nodes, sec, ctx);
  if (!s.ok()) return Status::Failed(where + s.message);
  const Index P = static_cast<Index>(c.loop.size()), K = c.K;
  rep.layers = K;
  rep.source_quads = sec.num_quads();

  // Layer k: the loop nodes' columns; interior nodes by the affine fit from layer 0.
  std::vector<Vec3> x0(P);
  std::vector<std::array<Index, 2>> edges(P);
  for (Index i = 0; i < P; ++i) {
    x0[i] = out.nodes.point(c.loop[i]);
    edges[i] = {i, (i + 1) % P};
  }
  const Index I = sec.nodes.size() - P;
  std::vector<std::vector<Index>> ids(K);
  const Index first_new = out.nodes.size();
  for (Index k = 0; k < K; ++k) {
    std::vector<Vec3> xk(P);
    for (Index i = 0; i < P; ++i) xk[i] = out.nodes.point(c.col[i][k]);
    const volume::AffineFit fit = volume::fit_affine(x0, xk, edges);
    for (Index i = 0; i < I; ++i) {
      const Vec3 p0 = sec.nodes.point(P + i);
      const Vec3 p = k == 0 ? p0 : opt.residual_correction ? volume::project_point(fit, x0, p0) : fit(p0);
      ids[k].push_back(out.nodes.add(p, {OwnerDim::kVolume, volume, 0.0, 0.0}));
    }
  }
  rep.new_nodes = out.nodes.size() - first_new;
  auto node = [&](Index n, Index k) { return n < P ? c.col[n][k] : ids[k][n - P]; };
  for (Index k = 0; k < K; ++k) {
    const Index k1 = (k + 1) % K;
    for (const Quad& q : sec.quads) {
      out.hexes.push_back({node(q[0], k), node(q[1], k), node(q[2], k), node(q[3], k),
                           node(q[0], k1), node(q[1], k1), node(q[2], k1), node(q[3], k1)});
      out.hex_block.push_back(0);
    }
  }
  double vol = 0.0;
  for (Index h = 0; h < out.num_hexes(); ++h) vol += hex_volume(out.hex_points(h));
  if (vol < 0)
    for (Hex& h : out.hexes) h = {h[0], h[3], h[2], h[1], h[4], h[7], h[6], h[5]};
  out.blocks.push_back({1, "volume" + std::to_string(volume), volume, "sweep"});
  out.quads = quads;
  out.quad_face = qface;
  const Status checked = volume::check_volume_hexes(out, surface_quads, opt.improve,
                                                    opt.improve_below_sj, opt.improve_options,
                                                    where, rep, ctx);
  if (report) *report = rep;
  return checked;
}

}  // namespace geode
