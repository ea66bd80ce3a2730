// Dicing; see dice.h.
#include "mesher/sheet/dice.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <string>
#include <cstdint>
#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "mesher/core/hex_table.h"
#include "mesher/core/owner_rule.h"

namespace geode {
namespace {

// Resizes an output array. A fresh large array is backed by transparent huge pages where the
// kernel offers them on request (THP "madvise" mode): first-touch page faults on 4 KiB pages cost
// more than writing the output itself on a virtual machine (measured in bench/dice).
template <class T>
void resize_output(std::vector<T>& v, std::size_t n) {
  if (v.capacity() < n) {
    std::vector<T>().swap(v);
    v.reserve(n);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    const std::uintptr_t page = std::uintptr_t(1) << 21;
    const std::uintptr_t b = (reinterpret_cast<std::uintptr_t>(v.data()) + page - 1) & ~(page - 1);
    const std::uintptr_t e = (reinterpret_cast<std::uintptr_t>(v.data() + n)) & ~(page - 1);
    if (e > b) madvise(reinterpret_cast<void*>(b), e - b, MADV_HUGEPAGE);
#endif
  }
  v.resize(n);
}

template <class F>
void parallel_range(Index n, Index grain, const Context& ctx, const F& f) {
  tbb::task_arena arena(std::max(1, ctx.threads));
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<Index>(0, n, grain),
                      [&](const tbb::blocked_range<Index>& r) { f(r.begin(), r.end()); });
  });
}

// Everything the passes share: divisions and node offsets per edge, face and hex.
struct Plan {
  Index nodes0 = 0;
  std::vector<int> edge_div;                 // #edges
  std::vector<Index> edge_off;               // #edges + 1, first new node of each edge
  std::vector<std::array<int, 2>> face_div;  // #faces: along q0->q1, q0->q3
  std::vector<Index> face_off;               // #faces + 1
  std::vector<std::array<int, 3>> hex_div;   // #hexes
  std::vector<Index> hex_off;                // #hexes + 1, interior nodes
  std::vector<Index> child_off;              // #hexes + 1, children
  std::vector<char> boundary_edge;           // #edges: on a boundary face
  std::vector<Index> volume_of_hex;          // per hex, the CAD volume id (kNone if unknown)
};

// The node inside edge `e` at step k (0..n) from node `from` (an end of the edge).
inline Index edge_node(const Plan& p, const EdgeTopology& et, Index e, Index from, int k) {
  const int n = p.edge_div[e];
  const auto& ab = et.edges[e];
  if (ab[0] != from) k = n - k;
  if (k == 0) return ab[0];
  if (k == n) return ab[1];
  return p.edge_off[e] + k - 1;
}

// Node (i, j) of face f's lattice, i along q0->q1 in 0..ns, j along q0->q3 in 0..nt.
inline Index face_node(const Plan& p, const DiceTopology& t, Index f, int i, int j) {
  const Quad& q = t.faces.quads[f];
  const int ns = p.face_div[f][0], nt = p.face_div[f][1];
  const Index h = t.faces.inc_hex[t.faces.offsets[f]];
  const int s = t.faces.inc_side[t.faces.offsets[f]];
  auto edge = [&](int e) { return t.edges.hex_edge[12 * static_cast<std::size_t>(h) + kHexFaceEdges[s][e]]; };
  if (j == 0) return edge_node(p, t.edges, edge(0), q[0], i);
  if (j == nt) return edge_node(p, t.edges, edge(2), q[3], i);
  if (i == 0) return edge_node(p, t.edges, edge(3), q[0], j);
  if (i == ns) return edge_node(p, t.edges, edge(1), q[1], j);
  return p.face_off[f] + (i - 1) + (ns - 1) * (j - 1);
}

Status make_plan(const Mesh& mesh, const DiceTopology& t, const DiceOptions& o, Plan& p) {
  const Index nh = mesh.num_hexes(), ne = t.edges.num_edges(), nf = t.faces.num_faces();
  std::vector<char> chosen(t.sheets.num_sheets(), o.sheets.empty() ? 1 : 0);
  for (Index s : o.sheets) {
    if (s < 0 || s >= t.sheets.num_sheets())
      return Status::BadInput("dice: sheet " + std::to_string(s) + " does not exist (the mesh has " +
                              std::to_string(t.sheets.num_sheets()) + " sheets)");
    chosen[s] = 1;
  }
  p.nodes0 = mesh.nodes.size();
  resize_output(p.edge_div, ne);
  resize_output(p.edge_off, ne + 1);
  p.edge_off[0] = p.nodes0;
  for (Index e = 0; e < ne; ++e) {
    p.edge_div[e] = chosen[t.sheets.edge_sheet[e]] ? o.copies : 1;
    p.edge_off[e + 1] = p.edge_off[e] + p.edge_div[e] - 1;
  }
  resize_output(p.face_div, nf);
  resize_output(p.face_off, nf + 1);
  p.face_off[0] = p.edge_off[ne];
  resize_output(p.boundary_edge, ne);
  std::fill(p.boundary_edge.begin(), p.boundary_edge.end(), 0);
  for (Index f = 0; f < nf; ++f) {
    const Index h = t.faces.inc_hex[t.faces.offsets[f]];
    const int s = t.faces.inc_side[t.faces.offsets[f]];
    const std::size_t b = 12 * static_cast<std::size_t>(h);
    p.face_div[f] = {p.edge_div[t.edges.hex_edge[b + kHexFaceEdges[s][0]]],
                     p.edge_div[t.edges.hex_edge[b + kHexFaceEdges[s][3]]]};
    p.face_off[f + 1] = p.face_off[f] + (p.face_div[f][0] - 1) * (p.face_div[f][1] - 1);
    if (t.faces.boundary(f))
      for (int e = 0; e < 4; ++e) p.boundary_edge[t.edges.hex_edge[b + kHexFaceEdges[s][e]]] = 1;
  }
  resize_output(p.hex_div, nh);
  resize_output(p.hex_off, nh + 1);
  resize_output(p.child_off, nh + 1);
  p.hex_off[0] = p.face_off[nf];
  p.child_off[0] = 0;
  resize_output(p.volume_of_hex, nh);
  std::fill(p.volume_of_hex.begin(), p.volume_of_hex.end(), kNone);
  for (Index h = 0; h < nh; ++h) {
    const Hex& c = mesh.hexes[h];
    for (int a = 0; a < 8; ++a)
      for (int b = a + 1; b < 8; ++b)
        if (c[a] == c[b]) return Status::BadInput("dice: hex " + std::to_string(h) + " repeats a node");
    auto& d = p.hex_div[h];
    for (int k = 0; k < 3; ++k) d[k] = chosen[t.sheets.hex_sheet[3 * h + k]] ? o.copies : 1;
    p.hex_off[h + 1] = p.hex_off[h] + (d[0] - 1) * (d[1] - 1) * (d[2] - 1);
    p.child_off[h + 1] = p.child_off[h] + d[0] * d[1] * d[2];
    if (h < static_cast<Index>(mesh.hex_block.size()) && mesh.hex_block[h] >= 0 &&
        mesh.hex_block[h] < static_cast<Index>(mesh.blocks.size()))
      p.volume_of_hex[h] = mesh.blocks[mesh.hex_block[h]].volume;
  }
  return Status::Ok();
}

// Owner of a new node without a CAD: the parents' common curve or face, parameters averaged.
Owner owner_without_cad(const std::vector<OwnerParent>& parents, Index volume) {
  const Owner& f = parents[0].owner;
  const Owner vol{OwnerDim::kVolume, volume, 0.0, 0.0};
  if (f.dim != OwnerDim::kCurve && f.dim != OwnerDim::kSurface) return vol;
  double u = 0, v = 0, w = 0;
  for (const OwnerParent& q : parents) {
    if (q.owner.dim != f.dim || q.owner.id != f.id) return vol;
    u += q.weight * q.owner.u;
    v += q.weight * q.owner.v;
    w += q.weight;
  }
  return {f.dim, f.id, u / w, v / w};
}

struct Placer {
  const CadQuery* cad;
  bool project;
  std::atomic<Index> projected{0}, failures{0};

  // Sets the owner (and with a CAD the projected point) of node `i` made from `parents`.
  void place(Nodes& n, Index i, Vec3 x, const std::vector<OwnerParent>& parents, bool boundary,
             Index volume) {
    Owner o{OwnerDim::kVolume, volume, 0.0, 0.0};
    bool owned = boundary;
    for (const OwnerParent& q : parents)
      if (q.owner.dim == OwnerDim::kVolume || q.owner.dim == OwnerDim::kNone) owned = false;
    if (owned) o = cad ? derive_owner(parents, *cad, volume) : owner_without_cad(parents, volume);
    if (cad && project && o.dim != OwnerDim::kVolume && o.dim != OwnerDim::kNone) {
      const ProjectedNode r = project_new_node(o, x, *cad);
      if (r.ok) { x = r.point; o = r.owner; ++projected; }
      else ++failures;
    }
    n.set_point(i, x);
    n.set_owner(i, o);
  }
};

void place_edge_nodes(const Mesh& mesh, const DiceTopology& t, const Plan& p, Placer& pl,
                      Mesh& out, const Context& ctx, Index volume, const std::vector<double>& cuts) {
  parallel_range(t.edges.num_edges(), 1024, ctx, [&](Index e0, Index e1) {
    std::vector<OwnerParent> par(2);
    for (Index e = e0; e < e1; ++e) {
      const int n = p.edge_div[e];
      if (n == 1) continue;
      const auto& ab = t.edges.edges[e];
      const Vec3 a = mesh.nodes.point(ab[0]), b = mesh.nodes.point(ab[1]);
      for (int k = 1; k < n; ++k) {
        const double s = cuts.empty() ? static_cast<double>(k) / n : cuts[k - 1];
        if (!p.boundary_edge[e]) {  // inside the volume: no owner to derive, nothing to project
          out.nodes.set_point(p.edge_off[e] + k - 1, (1.0 - s) * a + s * b);
          out.nodes.set_owner(p.edge_off[e] + k - 1, {OwnerDim::kVolume, volume, 0.0, 0.0});
          continue;
        }
        par[0] = owner_parent(mesh.nodes, ab[0], 1.0 - s);
        par[1] = owner_parent(mesh.nodes, ab[1], s);
        pl.place(out.nodes, p.edge_off[e] + k - 1, (1.0 - s) * a + s * b, par,
                 p.boundary_edge[e] != 0, volume);
      }
    }
  });
}

// `straight`: no edge node was moved off its straight edge (no projection, uniform cuts), so the
// Coons patch of the face lattice is the bilinear map of its corners, evaluated directly.
void place_face_nodes(const Mesh& mesh, const DiceTopology& t, const Plan& p, Placer& pl,
                      Mesh& out, const Context& ctx, bool straight) {
  parallel_range(t.faces.num_faces(), 512, ctx, [&](Index f0, Index f1) {
    std::vector<OwnerParent> par(4);
    std::vector<Vec3> B, T, L, R;  // the placed boundary lattice: bottom, top (in i), left, right (in j)
    for (Index f = f0; f < f1; ++f) {
      const int ns = p.face_div[f][0], nt = p.face_div[f][1];
      if (ns == 1 || nt == 1) continue;
      const Quad& q = t.faces.quads[f];
      const bool boundary = t.faces.boundary(f);
      const Index vol = p.volume_of_hex[t.faces.inc_hex[t.faces.offsets[f]]];
      if (straight && !boundary) {
        const Vec3 c0 = mesh.nodes.point(q[0]), c1 = mesh.nodes.point(q[1]),
                   c2 = mesh.nodes.point(q[2]), c3 = mesh.nodes.point(q[3]);
        Index id = p.face_off[f];
        for (int j = 1; j < nt; ++j)
          for (int i = 1; i < ns; ++i, ++id) {
            const double u = static_cast<double>(i) / ns, v = static_cast<double>(j) / nt;
            out.nodes.set_point(id, (1 - u) * (1 - v) * c0 + u * (1 - v) * c1 + u * v * c2 + (1 - u) * v * c3);
            out.nodes.set_owner(id, {OwnerDim::kVolume, vol, 0.0, 0.0});
          }
        continue;
      }
      B.resize(ns + 1); T.resize(ns + 1); L.resize(nt + 1); R.resize(nt + 1);
      for (int i = 0; i <= ns; ++i) {
        B[i] = out.nodes.point(face_node(p, t, f, i, 0));
        T[i] = out.nodes.point(face_node(p, t, f, i, nt));
      }
      for (int j = 0; j <= nt; ++j) {
        L[j] = out.nodes.point(face_node(p, t, f, 0, j));
        R[j] = out.nodes.point(face_node(p, t, f, ns, j));
      }
      const Vec3 c0 = B[0], c1 = B[ns], c2 = T[ns], c3 = T[0];
      const Index base = p.face_off[f];
      for (int j = 1; j < nt; ++j)
        for (int i = 1; i < ns; ++i) {
          const double u = static_cast<double>(i) / ns, v = static_cast<double>(j) / nt;
          // Coons patch of the placed boundary lattice (bilinear when the edges are straight).
          const Vec3 x = (1 - v) * B[i] + v * T[i] + (1 - u) * L[j] + u * R[j] -
                         ((1 - u) * (1 - v) * c0 + u * (1 - v) * c1 + u * v * c2 + (1 - u) * v * c3);
          const Index id = base + (i - 1) + (ns - 1) * (j - 1);
          if (!boundary) {  // inside the volume: no owner to derive, nothing to project
            out.nodes.set_point(id, x);
            out.nodes.set_owner(id, {OwnerDim::kVolume, vol, 0.0, 0.0});
            continue;
          }
          const double w[4] = {(1 - u) * (1 - v), u * (1 - v), u * v, (1 - u) * v};
          for (int c = 0; c < 4; ++c) par[c] = owner_parent(mesh.nodes, q[c], w[c]);
          pl.place(out.nodes, id, x, par, true, vol);
        }
    }
  });
}

}  // namespace

namespace {

// The lattice of hex h's subdivision: node ids at (i, j, k), i + (nx+1)(j + (ny+1) k).
void fill_lattice(const Mesh& mesh, const DiceTopology& t, const Plan& p, Index h,
                  std::vector<Index>& L) {
  const Hex& c = mesh.hexes[h];
  const auto& n = p.hex_div[h];
  const int sx = n[0] + 1, sy = n[1] + 1;
  L.assign(static_cast<std::size_t>(sx) * sy * (n[2] + 1), kNone);
  auto at = [&](int i, int j, int k) -> Index& { return L[i + sx * (j + sy * k)]; };
  for (int a = 0; a < 8; ++a)
    at(kHexCornerRef[a][0] * n[0], kHexCornerRef[a][1] * n[1], kHexCornerRef[a][2] * n[2]) = c[a];
  for (int e = 0; e < 12; ++e) {
    const int d = kHexEdgeDirection[e], a = kHexEdges[e][0];
    const Index id = t.edges.hex_edge[12 * static_cast<std::size_t>(h) + e];
    std::array<int, 3> r{kHexCornerRef[a][0] * n[0], kHexCornerRef[a][1] * n[1],
                         kHexCornerRef[a][2] * n[2]};
    for (int s = 1; s < n[d]; ++s) {
      r[d] = s;
      at(r[0], r[1], r[2]) = edge_node(p, t.edges, id, c[a], s);
    }
  }
  for (int side = 0; side < 6; ++side) {
    const Index f = t.faces.hex_face[6 * static_cast<std::size_t>(h) + side];
    const Quad& q = t.faces.quads[f];
    int corner[4];
    for (int m : {0, 1, 3})
      for (int a = 0; a < 8; ++a)
        if (c[a] == q[m]) corner[m] = a;
    const auto& r0 = kHexCornerRef[corner[0]];
    int as = 0, at_ = 0;  // the hex axes along q0->q1 and q0->q3
    for (int k = 0; k < 3; ++k) {
      if (kHexCornerRef[corner[1]][k] != r0[k]) as = k;
      if (kHexCornerRef[corner[3]][k] != r0[k]) at_ = k;
    }
    const int fa = kHexFaceAxis[side];
    std::array<int, 3> r{};
    r[fa] = r0[fa] * n[fa];
    for (int j = 1; j < n[at_]; ++j)
      for (int i = 1; i < n[as]; ++i) {
        r[as] = r0[as] ? n[as] - i : i;
        r[at_] = r0[at_] ? n[at_] - j : j;
        at(r[0], r[1], r[2]) = face_node(p, t, f, i, j);
      }
  }
  for (int k = 1; k < n[2]; ++k)
    for (int j = 1; j < n[1]; ++j)
      for (int i = 1; i < n[0]; ++i)
        at(i, j, k) = p.hex_off[h] + (i - 1) + (n[0] - 1) * ((j - 1) + (n[1] - 1) * (k - 1));
}

// Interior nodes of hex h: 3D transfinite interpolation of its placed lattice boundary (Gordon and
// Hall 1973), which is the trilinear map when the boundary nodes were not moved.
void place_interior(const Plan& p, Index h, const std::vector<Index>& L, bool tfi, Nodes& out) {
  const auto& n = p.hex_div[h];
  const int sx = n[0] + 1, sy = n[1] + 1;
  auto X = [&](int i, int j, int k) { return out.point(L[i + sx * (j + sy * k)]); };
  std::array<Vec3, 8> c;
  for (int a = 0; a < 8; ++a)
    c[a] = X(kHexCornerRef[a][0] * n[0], kHexCornerRef[a][1] * n[1], kHexCornerRef[a][2] * n[2]);
  const int I = n[0], J = n[1], K = n[2];
  for (int k = 1; k < K; ++k)
    for (int j = 1; j < J; ++j)
      for (int i = 1; i < I; ++i) {
        const double u = double(i) / I, v = double(j) / J, w = double(k) / K;
        const double U = 1 - u, V = 1 - v, W = 1 - w;
        const Vec3 tri = U * V * W * c[0] + u * V * W * c[1] + u * v * W * c[2] + U * v * W * c[3] +
                         U * V * w * c[4] + u * V * w * c[5] + u * v * w * c[6] + U * v * w * c[7];
        Vec3 x = tri;
        if (tfi) {
          const Vec3 F = U * X(0, j, k) + u * X(I, j, k) + V * X(i, 0, k) + v * X(i, J, k) +
                         W * X(i, j, 0) + w * X(i, j, K);
          const Vec3 E = U * V * X(0, 0, k) + u * V * X(I, 0, k) + U * v * X(0, J, k) +
                         u * v * X(I, J, k) + U * W * X(0, j, 0) + u * W * X(I, j, 0) +
                         U * w * X(0, j, K) + u * w * X(I, j, K) + V * W * X(i, 0, 0) +
                         v * W * X(i, J, 0) + V * w * X(i, 0, K) + v * w * X(i, J, K);
          x = F - E + tri;
        }
        const Index id = L[i + sx * (j + sy * k)];
        out.set_point(id, x);
        out.set_owner(id, {OwnerDim::kVolume, p.volume_of_hex[h], 0.0, 0.0});
      }
}

void write_hexes(const Mesh& mesh, const DiceTopology& t, const Plan& p, bool tfi, Mesh& out,
                 const Context& ctx) {
  parallel_range(mesh.num_hexes(), 256, ctx, [&](Index h0, Index h1) {
    std::vector<Index> L;
    for (Index h = h0; h < h1; ++h) {
      fill_lattice(mesh, t, p, h, L);
      place_interior(p, h, L, tfi, out.nodes);
      const auto& n = p.hex_div[h];
      const int sx = n[0] + 1, sy = n[1] + 1;
      Index child = p.child_off[h];
      const Index block = h < static_cast<Index>(mesh.hex_block.size()) ? mesh.hex_block[h] : 0;
      for (int k = 0; k < n[2]; ++k)
        for (int j = 0; j < n[1]; ++j)
          for (int i = 0; i < n[0]; ++i, ++child) {
            Hex& hx = out.hexes[child];
            for (int a = 0; a < 8; ++a)
              hx[a] = L[(i + kHexCornerRef[a][0]) +
                        sx * ((j + kHexCornerRef[a][1]) + sy * (k + kHexCornerRef[a][2]))];
            out.hex_block[child] = block;
          }
    }
  });
}

// Children of hex h on its side s, in lattice order.
void side_children(const Plan& p, Index h, int s, std::vector<Index>& out) {
  const auto& n = p.hex_div[h];
  const int fa = kHexFaceAxis[s];
  const int fixed = kHexCornerRef[kHexFaces[s][0]][fa] ? n[fa] - 1 : 0;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const int r[3] = {i, j, k};
        if (r[fa] == fixed) out.push_back(p.child_off[h] + i + n[0] * (j + n[1] * k));
      }
}

void dice_side_sets(const Mesh& mesh, const Plan& p, Mesh& out) {
  out.side_sets = mesh.side_sets;
  std::vector<Index> ch;
  for (std::size_t i = 0; i < mesh.side_sets.size(); ++i) {
    const SideSet& in = mesh.side_sets[i];
    SideSet& o = out.side_sets[i];
    o.hex.clear();
    o.side.clear();
    for (std::size_t k = 0; k < in.hex.size(); ++k) {
      ch.clear();
      side_children(p, in.hex[k], in.side[k], ch);
      for (Index c : ch) { o.hex.push_back(c); o.side.push_back(in.side[k]); }
    }
  }
}

// Quads that are faces of the hexes are split along with them, in their own orientation; others
// (not a hex face) are kept as they are.
void dice_quads(const Mesh& mesh, const DiceTopology& t, const Plan& p, Mesh& out) {
  out.quads.clear();
  out.quad_face.clear();
  auto sorted = [](Quad q) { std::sort(q.begin(), q.end()); return q; };
  for (Index qi = 0; qi < mesh.num_quads(); ++qi) {
    const Quad& m = mesh.quads[qi];
    const Index cad_face = qi < static_cast<Index>(mesh.quad_face.size()) ? mesh.quad_face[qi] : kNone;
    const Quad key = sorted(m);
    auto it = std::lower_bound(t.faces.quads.begin(), t.faces.quads.end(), key,
                               [&](const Quad& a, const Quad& b) { return sorted(a) < b; });
    if (it == t.faces.quads.end() || sorted(*it) != key) {
      out.quads.push_back(m);
      out.quad_face.push_back(cad_face);
      continue;
    }
    const Index f = static_cast<Index>(it - t.faces.quads.begin());
    const Quad& q = *it;
    static constexpr int kRef[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    int pos[4];
    for (int c = 0; c < 4; ++c)
      for (int d = 0; d < 4; ++d)
        if (q[d] == m[c]) pos[c] = d;
    const int* r0 = kRef[pos[0]];
    const int as = kRef[pos[1]][0] != r0[0] ? 0 : 1, at_ = 1 - as;  // canonical axes of m's axes
    const int n[2] = {p.face_div[f][0], p.face_div[f][1]};
    auto node = [&](int a, int b) {  // m's lattice (a along m0->m1, b along m0->m3)
      int r[2];
      r[as] = r0[as] ? n[as] - a : a;
      r[at_] = r0[at_] ? n[at_] - b : b;
      return face_node(p, t, f, r[0], r[1]);
    };
    for (int b = 0; b < n[at_]; ++b)
      for (int a = 0; a < n[as]; ++a) {
        out.quads.push_back({node(a, b), node(a + 1, b), node(a + 1, b + 1), node(a, b + 1)});
        out.quad_face.push_back(cad_face);
      }
  }
}

}  // namespace

DiceTopology build_dice_topology(const Mesh& mesh, const Context& ctx) {
  DiceTopology t;
  t.edges = build_edges(mesh.hexes, ctx);
  t.faces = build_faces(mesh.hexes, ctx);
  t.sheets = extract_sheets(mesh, t.edges);
  return t;
}

Status dice(const Mesh& mesh, const DiceTopology& topo, const DiceOptions& options,
            const CadQuery* cad, Mesh& out, const Context& ctx, DiceReport* report) {
  if (options.copies < 1) return Status::BadInput("dice: the number of copies must be >= 1");
  if (!options.cuts.empty()) {
    bool ok = options.cuts.size() == static_cast<std::size_t>(options.copies - 1);
    for (std::size_t k = 0; ok && k < options.cuts.size(); ++k)
      ok = options.cuts[k] > (k ? options.cuts[k - 1] : 0.0) && options.cuts[k] < 1.0;
    if (!ok) return Status::BadInput("dice: the cuts must be copies - 1 increasing fractions in (0, 1)");
  }
  auto clock = std::chrono::steady_clock::now();
  auto lap = [&](const char* what) {  // phase times on the log sink
    if (!ctx.log) return;
    const auto now = std::chrono::steady_clock::now();
    ctx.info(std::string("dice: ") + what + " " +
             std::to_string(std::chrono::duration<double>(now - clock).count()) + " s");
    clock = now;
  };
  Plan p;
  Status s = make_plan(mesh, topo, options, p);
  if (!s.ok()) return s;
  lap("plan");
  const Index nn = p.hex_off.back();
  for (auto* a : {&out.nodes.x, &out.nodes.y, &out.nodes.z, &out.nodes.u, &out.nodes.v})
    resize_output(*a, nn);
  resize_output(out.nodes.owner_dim, nn);
  resize_output(out.nodes.owner_id, nn);
  std::copy(mesh.nodes.x.begin(), mesh.nodes.x.end(), out.nodes.x.begin());
  std::copy(mesh.nodes.y.begin(), mesh.nodes.y.end(), out.nodes.y.begin());
  std::copy(mesh.nodes.z.begin(), mesh.nodes.z.end(), out.nodes.z.begin());
  std::copy(mesh.nodes.owner_dim.begin(), mesh.nodes.owner_dim.end(), out.nodes.owner_dim.begin());
  std::copy(mesh.nodes.owner_id.begin(), mesh.nodes.owner_id.end(), out.nodes.owner_id.begin());
  std::copy(mesh.nodes.u.begin(), mesh.nodes.u.end(), out.nodes.u.begin());
  std::copy(mesh.nodes.v.begin(), mesh.nodes.v.end(), out.nodes.v.begin());
  lap("node arrays");
  Placer pl{cad, options.project};
  // One volume id for edge nodes (edges do not know their hexes): that of the first hex, exact for
  // single-volume meshes; face and hex nodes use their own hex's volume.
  const Index volume = p.volume_of_hex.empty() ? kNone : p.volume_of_hex[0];
  place_edge_nodes(mesh, topo, p, pl, out, ctx, volume, options.cuts);
  lap("edge nodes");
  place_face_nodes(mesh, topo, p, pl, out, ctx, !(cad && options.project) && options.cuts.empty());
  lap("face nodes");
  resize_output(out.hexes, p.child_off.back());
  resize_output(out.hex_block, p.child_off.back());
  const bool moved = (cad && options.project && pl.projected > 0) || !options.cuts.empty();
  lap("hex arrays");
  write_hexes(mesh, topo, p, moved, out, ctx);
  lap("hexes and interior nodes");
  out.blocks = mesh.blocks;
  dice_side_sets(mesh, p, out);
  dice_quads(mesh, topo, p, out);
  out.node_sets = mesh.node_sets;
  if (report) {
    report->new_edge_nodes = p.face_off[0] - p.nodes0;
    report->new_face_nodes = p.hex_off[0] - p.face_off[0];
    report->new_hex_nodes = nn - p.hex_off[0];
    report->projected = pl.projected;
    report->projection_failures = pl.failures;
  }
  return Status::Ok();
}

Status dice(const Mesh& mesh, const DiceOptions& options, const CadQuery* cad, Mesh& out,
            const Context& ctx, DiceReport* report) {
  return dice(mesh, build_dice_topology(mesh, ctx), options, cad, out, ctx, report);
}

}  // namespace geode
