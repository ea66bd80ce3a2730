// Dicing; see dice.h.
//
// Where the time goes (bench/dice, perf): the output is ~27 new hexes and ~27 new nodes per input
// hex, so the work per input hex must stay within a few hundred cycles to run near the speed of a
// memcpy of the output. Hence: when every sheet is diced (the usual case) all divisions are N and
// every offset is a formula (no per-edge, per-face or per-hex arrays to build or read); the
// lattice of a hex is filled with strides, its faces' orientation found among the side's own 4
// corners; the children's corners come from 8 lattice offsets per hex; all passes run in one TBB
// arena. Owner derivation and projection onto the CAD (boundary nodes only) are separate passes
// over the boundary edges and faces, timed apart (DiceReport).
#include "mesher/sheet/dice.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>
#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "mesher/core/hex_table.h"
#include "mesher/core/owner_rule.h"
#include "mesher/sheet/new_boundary_owner.h"
#include "mesher/sheet/side_sets.h"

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

// f(begin, end) over [0, n) in chunks of `grain`, on the arena's threads.
template <class F>
void parallel_range(tbb::task_arena& arena, Index n, Index grain, const F& f) {
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<Index>(0, n, grain),
                      [&](const tbb::blocked_range<Index>& r) { f(r.begin(), r.end()); });
  });
}

// Divisions and first new node of every edge, face and hex. When every sheet is diced they are
// formulas of the id (`uniform`); otherwise they are read from arrays.
struct Plan {
  bool uniform = true;
  int n = 1;                                 // the copies
  Index nodes0 = 0, face0 = 0, hex0 = 0;     // first edge, face and hex interior node
  std::vector<int> edge_div;                 // #edges (not uniform)
  std::vector<Index> edge_off;               // #edges + 1
  std::vector<std::array<int, 2>> face_div;  // #faces: along q0->q1, q0->q3
  std::vector<Index> face_off;               // #faces + 1
  std::vector<std::array<int, 3>> hex_div;   // #hexes
  std::vector<Index> hex_off;                // #hexes + 1, interior nodes
  std::vector<Index> child_off;              // #hexes + 1, children
  Index num_nodes = 0, num_children = 0;
  std::vector<char> boundary_edge;           // #edges: on a boundary face
  std::vector<Index> volume_of_hex;          // per hex, the CAD volume id (kNone if unknown)

  int ediv(Index e) const { return uniform ? n : edge_div[e]; }
  Index eoff(Index e) const { return uniform ? nodes0 + e * (n - 1) : edge_off[e]; }
  std::array<int, 2> fdiv(Index f) const { return uniform ? std::array<int, 2>{n, n} : face_div[f]; }
  Index foff(Index f) const { return uniform ? face0 + f * (n - 1) * (n - 1) : face_off[f]; }
  std::array<int, 3> hdiv(Index h) const { return uniform ? std::array<int, 3>{n, n, n} : hex_div[h]; }
  Index hoff(Index h) const { return uniform ? hex0 + h * (n - 1) * (n - 1) * (n - 1) : hex_off[h]; }
  Index coff(Index h) const { return uniform ? h * n * n * n : child_off[h]; }
};

// The node inside edge `e` at step k (0..n) from node `from` (an end of the edge).
inline Index edge_node(const Plan& p, const EdgeTopology& et, Index e, Index from, int k) {
  const int n = p.ediv(e);
  const auto& ab = et.edges[e];
  if (ab[0] != from) k = n - k;
  if (k == 0) return ab[0];
  if (k == n) return ab[1];
  return p.eoff(e) + k - 1;
}

// Node (i, j) of face f's lattice, i along q0->q1 in 0..ns, j along q0->q3 in 0..nt.
inline Index face_node(const Plan& p, const DiceTopology& t, Index f, int i, int j) {
  const Quad& q = t.faces.quads[f];
  const auto d = p.fdiv(f);
  const int ns = d[0], nt = d[1];
  auto edge = [&](int e) {
    const Index h = t.faces.inc_hex[t.faces.offsets[f]];
    const int s = t.faces.inc_side[t.faces.offsets[f]];
    return t.edges.hex_edge[12 * static_cast<std::size_t>(h) + kHexFaceEdges[s][e]];
  };
  if (j == 0) return edge_node(p, t.edges, edge(0), q[0], i);
  if (j == nt) return edge_node(p, t.edges, edge(2), q[3], i);
  if (i == 0) return edge_node(p, t.edges, edge(3), q[0], j);
  if (i == ns) return edge_node(p, t.edges, edge(1), q[1], j);
  return p.foff(f) + (i - 1) + (ns - 1) * (j - 1);
}

// The divisions and offsets when only some sheets are diced.
void plan_arrays(const Mesh& mesh, const DiceTopology& t, const std::vector<char>& chosen, Plan& p) {
  const Index nh = mesh.num_hexes(), ne = t.edges.num_edges(), nf = t.faces.num_faces();
  resize_output(p.edge_div, ne);
  resize_output(p.edge_off, ne + 1);
  p.edge_off[0] = p.nodes0;
  for (Index e = 0; e < ne; ++e) {
    p.edge_div[e] = chosen[t.sheets.edge_sheet[e]] ? p.n : 1;
    p.edge_off[e + 1] = p.edge_off[e] + p.edge_div[e] - 1;
  }
  resize_output(p.face_div, nf);
  resize_output(p.face_off, nf + 1);
  p.face_off[0] = p.face0 = p.edge_off[ne];
  for (Index f = 0; f < nf; ++f) {
    const Index h = t.faces.inc_hex[t.faces.offsets[f]];
    const int s = t.faces.inc_side[t.faces.offsets[f]];
    const std::size_t b = 12 * static_cast<std::size_t>(h);
    p.face_div[f] = {p.edge_div[t.edges.hex_edge[b + kHexFaceEdges[s][0]]],
                     p.edge_div[t.edges.hex_edge[b + kHexFaceEdges[s][3]]]};
    p.face_off[f + 1] = p.face_off[f] + (p.face_div[f][0] - 1) * (p.face_div[f][1] - 1);
  }
  resize_output(p.hex_div, nh);
  resize_output(p.hex_off, nh + 1);
  resize_output(p.child_off, nh + 1);
  p.hex_off[0] = p.hex0 = p.face_off[nf];
  p.child_off[0] = 0;
  for (Index h = 0; h < nh; ++h) {
    auto& d = p.hex_div[h];
    for (int k = 0; k < 3; ++k) d[k] = chosen[t.sheets.hex_sheet[3 * h + k]] ? p.n : 1;
    p.hex_off[h + 1] = p.hex_off[h] + (d[0] - 1) * (d[1] - 1) * (d[2] - 1);
    p.child_off[h + 1] = p.child_off[h] + d[0] * d[1] * d[2];
  }
  p.num_nodes = p.hex_off[nh];
  p.num_children = p.child_off[nh];
}

// The first hex with a repeated node, or kNone.
Index first_degenerate_hex(const Mesh& mesh, tbb::task_arena& arena) {
  return arena.execute([&] {
    return tbb::parallel_reduce(
        tbb::blocked_range<Index>(0, mesh.num_hexes(), 2048), kNone,
        [&](const tbb::blocked_range<Index>& r, Index found) {
          for (Index h = r.begin(); h < r.end() && found == kNone; ++h) {
            const Hex& c = mesh.hexes[h];
            for (int a = 0; a < 8 && found == kNone; ++a)
              for (int b = a + 1; b < 8; ++b)
                if (c[a] == c[b]) { found = h; break; }
          }
          return found;
        },
        [](Index a, Index b) { return a == kNone ? b : (b == kNone ? a : std::min(a, b)); });
  });
}

Status make_plan(const Mesh& mesh, const DiceTopology& t, const DiceOptions& o,
                 tbb::task_arena& arena, Plan& p) {
  const Index nh = mesh.num_hexes(), ne = t.edges.num_edges(), nf = t.faces.num_faces();
  const Index num_sheets = std::max<Index>(0, t.sheets.num_sheets());  // 0 when not built
  std::vector<char> chosen(num_sheets, o.sheets.empty() ? 1 : 0);
  for (Index s : o.sheets) {
    if (s < 0 || s >= num_sheets)
      return Status::BadInput("dice: sheet " + std::to_string(s) + " does not exist (the mesh has " +
                              std::to_string(num_sheets) + " sheets, or the topology was built "
                              "without them)");
    chosen[s] = 1;
  }
  const Index bad = first_degenerate_hex(mesh, arena);
  if (bad != kNone) return Status::BadInput("dice: hex " + std::to_string(bad) + " repeats a node");
  p.n = o.copies;
  p.nodes0 = mesh.nodes.size();
  p.uniform = std::find(chosen.begin(), chosen.end(), 0) == chosen.end();
  if (p.uniform) {
    const Index m = p.n - 1;
    p.face0 = p.nodes0 + ne * m;
    p.hex0 = p.face0 + nf * m * m;
    p.num_nodes = p.hex0 + nh * m * m * m;
    p.num_children = nh * p.n * p.n * p.n;
  } else {
    plan_arrays(mesh, t, chosen, p);
  }
  resize_output(p.boundary_edge, ne);
  std::fill(p.boundary_edge.begin(), p.boundary_edge.end(), 0);
  for (Index f = 0; f < nf; ++f) {
    if (!t.faces.boundary(f)) continue;
    const Index h = t.faces.inc_hex[t.faces.offsets[f]];
    const int s = t.faces.inc_side[t.faces.offsets[f]];
    for (int e = 0; e < 4; ++e)
      p.boundary_edge[t.edges.hex_edge[12 * static_cast<std::size_t>(h) + kHexFaceEdges[s][e]]] = 1;
  }
  resize_output(p.volume_of_hex, nh);
  for (Index h = 0; h < nh; ++h) {
    const Index b = h < static_cast<Index>(mesh.hex_block.size()) ? mesh.hex_block[h] : kNone;
    p.volume_of_hex[h] =
        b >= 0 && b < static_cast<Index>(mesh.blocks.size()) ? mesh.blocks[b].volume : kNone;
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
  void place(Nodes& n, Index i, Vec3 x, const std::vector<OwnerParent>& parents, Index volume,
             Index& projected_here, Index& failed_here) const {
    Owner o{OwnerDim::kVolume, volume, 0.0, 0.0};
    bool owned = true;
    for (const OwnerParent& q : parents)
      if (q.owner.dim == OwnerDim::kVolume || q.owner.dim == OwnerDim::kNone) owned = false;
    if (owned) o = cad ? new_boundary_owner(parents, x, *cad, volume) : owner_without_cad(parents, volume);
    if (cad && project && o.dim != OwnerDim::kVolume && o.dim != OwnerDim::kNone) {
      const ProjectedNode r = project_new_node(o, x, *cad);
      if (r.ok) { x = r.point; o = r.owner; ++projected_here; }
      else ++failed_here;
    }
    n.set_point(i, x);
    n.set_owner(i, o);
  }
  void add(Index p, Index f) {
    if (p) projected += p;
    if (f) failures += f;
  }
};

// Edge nodes. cad_pass false: every edge but the boundary edges when there is a CAD (those need
// derive_owner/projection); true: those boundary edges alone.
void place_edge_nodes(const Mesh& mesh, const DiceTopology& t, const Plan& p, Placer& pl,
                      Mesh& out, tbb::task_arena& arena, Index volume,
                      const std::vector<double>& cuts, bool cad_pass) {
  const bool cad = pl.cad != nullptr;
  parallel_range(arena, t.edges.num_edges(), 1024, [&](Index e0, Index e1) {
    std::vector<OwnerParent> par(2);
    Index np = 0, nf = 0;
    for (Index e = e0; e < e1; ++e) {
      const int n = p.ediv(e);
      const bool boundary = p.boundary_edge[e] != 0;
      if (n == 1 || (cad && boundary != cad_pass) || (!cad && cad_pass)) continue;
      const auto& ab = t.edges.edges[e];
      const Vec3 a = mesh.nodes.point(ab[0]), b = mesh.nodes.point(ab[1]);
      const Index off = p.eoff(e);
      for (int k = 1; k < n; ++k) {
        const double s = cuts.empty() ? static_cast<double>(k) / n : cuts[k - 1];
        if (!boundary) {  // inside the volume: no owner to derive, nothing to project
          out.nodes.set_point(off + k - 1, (1.0 - s) * a + s * b);
          out.nodes.set_owner(off + k - 1, {OwnerDim::kVolume, volume, 0.0, 0.0});
          continue;
        }
        par[0] = owner_parent(mesh.nodes, ab[0], 1.0 - s);
        par[1] = owner_parent(mesh.nodes, ab[1], s);
        pl.place(out.nodes, off + k - 1, (1.0 - s) * a + s * b, par, volume, np, nf);
      }
    }
    pl.add(np, nf);
  });
}

// The Coons patch of face f's placed boundary lattice (bilinear when its edges are straight) at
// every interior lattice node: x(i, j) for i in 1..ns-1, j in 1..nt-1.
template <class Emit>
void coons_face(const DiceTopology& t, const Plan& p, Index f, const Nodes& placed,
                std::vector<Vec3>& B, std::vector<Vec3>& T, std::vector<Vec3>& L,
                std::vector<Vec3>& R, const Emit& emit) {
  const auto d = p.fdiv(f);
  const int ns = d[0], nt = d[1];
  B.resize(ns + 1); T.resize(ns + 1); L.resize(nt + 1); R.resize(nt + 1);
  for (int i = 0; i <= ns; ++i) {
    B[i] = placed.point(face_node(p, t, f, i, 0));
    T[i] = placed.point(face_node(p, t, f, i, nt));
  }
  for (int j = 0; j <= nt; ++j) {
    L[j] = placed.point(face_node(p, t, f, 0, j));
    R[j] = placed.point(face_node(p, t, f, ns, j));
  }
  const Vec3 c0 = B[0], c1 = B[ns], c2 = T[ns], c3 = T[0];
  for (int j = 1; j < nt; ++j)
    for (int i = 1; i < ns; ++i) {
      const double u = static_cast<double>(i) / ns, v = static_cast<double>(j) / nt;
      const Vec3 x = (1 - v) * B[i] + v * T[i] + (1 - u) * L[j] + u * R[j] -
                     ((1 - u) * (1 - v) * c0 + u * (1 - v) * c1 + u * v * c2 + (1 - u) * v * c3);
      emit(i, j, u, v, x);
    }
}

// Face nodes. `straight`: no edge node was moved off its straight edge (no projection, uniform
// cuts), so the Coons patch of an inner face is the bilinear map of its corners, evaluated
// directly. cad_pass as in place_edge_nodes, for the boundary faces.
void place_face_nodes(const Mesh& mesh, const DiceTopology& t, const Plan& p, Placer& pl,
                      Mesh& out, tbb::task_arena& arena, bool straight, bool cad_pass) {
  const bool cad = pl.cad != nullptr;
  parallel_range(arena, t.faces.num_faces(), 512, [&](Index f0, Index f1) {
    std::vector<OwnerParent> par(4);
    std::vector<Vec3> B, T, L, R;
    Index np = 0, nfail = 0;
    for (Index f = f0; f < f1; ++f) {
      const auto d = p.fdiv(f);
      const int ns = d[0], nt = d[1];
      const bool boundary = t.faces.boundary(f);
      if (ns == 1 || nt == 1 || (cad && boundary != cad_pass) || (!cad && cad_pass)) continue;
      const Quad& q = t.faces.quads[f];
      const Index vol = p.volume_of_hex[t.faces.inc_hex[t.faces.offsets[f]]];
      const Index base = p.foff(f);
      if (straight && !boundary) {
        const Vec3 c0 = mesh.nodes.point(q[0]), c1 = mesh.nodes.point(q[1]),
                   c2 = mesh.nodes.point(q[2]), c3 = mesh.nodes.point(q[3]);
        Index id = base;
        for (int j = 1; j < nt; ++j)
          for (int i = 1; i < ns; ++i, ++id) {
            const double u = static_cast<double>(i) / ns, v = static_cast<double>(j) / nt;
            out.nodes.set_point(id, (1 - u) * (1 - v) * c0 + u * (1 - v) * c1 + u * v * c2 + (1 - u) * v * c3);
            out.nodes.set_owner(id, {OwnerDim::kVolume, vol, 0.0, 0.0});
          }
        continue;
      }
      coons_face(t, p, f, out.nodes, B, T, L, R, [&](int i, int j, double u, double v, const Vec3& x) {
        const Index id = base + (i - 1) + (ns - 1) * (j - 1);
        if (!boundary) {  // inside the volume: no owner to derive, nothing to project
          out.nodes.set_point(id, x);
          out.nodes.set_owner(id, {OwnerDim::kVolume, vol, 0.0, 0.0});
          return;
        }
        const double w[4] = {(1 - u) * (1 - v), u * (1 - v), u * v, (1 - u) * v};
        for (int c = 0; c < 4; ++c) par[c] = owner_parent(mesh.nodes, q[c], w[c]);
        pl.place(out.nodes, id, x, par, vol, np, nfail);
      });
    }
    pl.add(np, nfail);
  });
}

}  // namespace

namespace {

// The lattice of hex h's subdivision with divisions n: node ids at (i, j, k) in
// L[i + (nx+1)(j + (ny+1) k)]. Written with strides: no search beyond the side's own 4 corners.
void fill_lattice(const Mesh& mesh, const DiceTopology& t, const Plan& p, Index h,
                  const std::array<int, 3>& n, Index* L) {
  const Hex& c = mesh.hexes[h];
  const int sx = n[0] + 1, sy = n[1] + 1;
  const int stride[3] = {1, sx, sx * sy};
  auto origin = [&](int a) {  // lattice index of hex corner a
    return kHexCornerRef[a][0] * n[0] * stride[0] + kHexCornerRef[a][1] * n[1] * stride[1] +
           kHexCornerRef[a][2] * n[2] * stride[2];
  };
  for (int a = 0; a < 8; ++a) L[origin(a)] = c[a];
  const Index* he = &t.edges.hex_edge[12 * static_cast<std::size_t>(h)];
  for (int e = 0; e < 12; ++e) {
    const int d = kHexEdgeDirection[e], m = n[d];
    if (m == 1) continue;
    const int a = kHexEdges[e][0];
    const Index id = he[e], base = p.eoff(id);
    const bool forward = t.edges.edges[id][0] == c[a];
    Index* dst = L + origin(a);
    for (int s = 1; s < m; ++s) dst[s * stride[d]] = forward ? base + s - 1 : base + m - 1 - s;
  }
  const Index* hf = &t.faces.hex_face[6 * static_cast<std::size_t>(h)];
  for (int side = 0; side < 6; ++side) {
    const Index f = hf[side];
    const auto fd = p.fdiv(f);
    const int ns = fd[0], nt = fd[1];
    if (ns == 1 || nt == 1) continue;
    const Quad& q = t.faces.quads[f];
    int corner[4] = {0, 0, 0, 0};  // the hex corners of q[0], q[1], q[3]
    for (int m : {0, 1, 3})
      for (int r = 0; r < 4; ++r)
        if (c[kHexFaces[side][r]] == q[m]) corner[m] = kHexFaces[side][r];
    const auto& r0 = kHexCornerRef[corner[0]];
    int as = 0, at = 0;  // the hex axes along q0->q1 and q0->q3
    for (int k = 0; k < 3; ++k) {
      if (kHexCornerRef[corner[1]][k] != r0[k]) as = k;
      if (kHexCornerRef[corner[3]][k] != r0[k]) at = k;
    }
    const int di = r0[as] ? -stride[as] : stride[as], dj = r0[at] ? -stride[at] : stride[at];
    Index* row = L + origin(corner[0]);
    Index id = p.foff(f);
    for (int j = 1; j < nt; ++j)
      for (int i = 1; i < ns; ++i) row[i * di + j * dj] = id++;
  }
  Index id = p.hoff(h);
  for (int k = 1; k < n[2]; ++k)
    for (int j = 1; j < n[1]; ++j)
      for (int i = 1; i < n[0]; ++i) L[i + sx * (j + sy * k)] = id++;
}

// Interior nodes of hex h: 3D transfinite interpolation of its placed lattice boundary (Gordon and
// Hall 1973), which is the trilinear map of the corners when the boundary nodes were not moved.
void place_interior(const Plan& p, Index h, const std::array<int, 3>& n, const Index* L,
                    const std::array<Vec3, 8>& c, bool tfi, Nodes& out) {
  const int sx = n[0] + 1, sy = n[1] + 1;
  auto X = [&](int i, int j, int k) { return out.point(L[i + sx * (j + sy * k)]); };
  const int I = n[0], J = n[1], K = n[2];
  const Owner vol{OwnerDim::kVolume, p.volume_of_hex[h], 0.0, 0.0};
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
        out.set_owner(id, vol);
      }
}

// Per hex: the lattice, the interior nodes, the children (in lattice order) and their block.
void write_hexes(const Mesh& mesh, const DiceTopology& t, const Plan& p, bool tfi, Mesh& out,
                 tbb::task_arena& arena) {
  parallel_range(arena, mesh.num_hexes(), 128, [&](Index h0, Index h1) {
    std::vector<Index> L;
    for (Index h = h0; h < h1; ++h) {
      const std::array<int, 3> n = p.hdiv(h);
      const int sx = n[0] + 1, sy = n[1] + 1;
      L.resize(static_cast<std::size_t>(sx) * sy * (n[2] + 1));
      fill_lattice(mesh, t, p, h, n, L.data());
      if (n[0] > 1 && n[1] > 1 && n[2] > 1) {
        std::array<Vec3, 8> c;
        for (int a = 0; a < 8; ++a) c[a] = mesh.nodes.point(mesh.hexes[h][a]);
        place_interior(p, h, n, L.data(), c, tfi, out.nodes);
      }
      int corner_off[8];
      for (int a = 0; a < 8; ++a)
        corner_off[a] = kHexCornerRef[a][0] + sx * (kHexCornerRef[a][1] + sy * kHexCornerRef[a][2]);
      const Index first = p.coff(h);
      Hex* child = out.hexes.data() + first;
      for (int k = 0; k < n[2]; ++k)
        for (int j = 0; j < n[1]; ++j)
          for (int i = 0; i < n[0]; ++i, ++child) {
            const Index* base = L.data() + i + sx * (j + sy * k);
            Hex hx;
            for (int a = 0; a < 8; ++a) hx[a] = base[corner_off[a]];
            *child = hx;
          }
      const Index block = h < static_cast<Index>(mesh.hex_block.size()) ? mesh.hex_block[h] : 0;
      std::fill(out.hex_block.begin() + first, out.hex_block.begin() + first + n[0] * n[1] * n[2], block);
    }
  });
}

// Children of hex h on its side s, in lattice order, each on that same side (for carry_side_sets).
void side_children(const Plan& p, Index h, int s, std::vector<std::pair<Index, int>>& out) {
  out.clear();
  const auto n = p.hdiv(h);
  const int fa = kHexFaceAxis[s];
  const int fixed = kHexCornerRef[kHexFaces[s][0]][fa] ? n[fa] - 1 : 0;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const int r[3] = {i, j, k};
        if (r[fa] == fixed) out.push_back({p.coff(h) + i + n[0] * (j + n[1] * k), s});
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
    const auto n = p.fdiv(f);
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

// Output node arrays: the original nodes first, unchanged.
void copy_original_nodes(const Nodes& in, Index total, Nodes& out) {
  for (auto* a : {&out.x, &out.y, &out.z, &out.u, &out.v}) resize_output(*a, total);
  resize_output(out.owner_dim, total);
  resize_output(out.owner_id, total);
  std::copy(in.x.begin(), in.x.end(), out.x.begin());
  std::copy(in.y.begin(), in.y.end(), out.y.begin());
  std::copy(in.z.begin(), in.z.end(), out.z.begin());
  std::copy(in.owner_dim.begin(), in.owner_dim.end(), out.owner_dim.begin());
  std::copy(in.owner_id.begin(), in.owner_id.end(), out.owner_id.begin());
  std::copy(in.u.begin(), in.u.end(), out.u.begin());
  std::copy(in.v.begin(), in.v.end(), out.v.begin());
}

Status check_options(const DiceOptions& options) {
  if (options.copies < 1) return Status::BadInput("dice: the number of copies must be >= 1");
  if (options.cuts.empty()) return Status::Ok();
  bool ok = options.cuts.size() == static_cast<std::size_t>(options.copies - 1);
  for (std::size_t k = 0; ok && k < options.cuts.size(); ++k)
    ok = options.cuts[k] > (k ? options.cuts[k - 1] : 0.0) && options.cuts[k] < 1.0;
  if (!ok) return Status::BadInput("dice: the cuts must be copies - 1 increasing fractions in (0, 1)");
  return Status::Ok();
}

}  // namespace

DiceTopology build_dice_topology(const Mesh& mesh, const Context& ctx, bool sheets) {
  DiceTopology t;
  t.edges = build_edges(mesh.hexes, ctx);
  t.faces = build_faces(mesh.hexes, ctx);
  if (sheets) t.sheets = extract_sheets(mesh, t.edges);
  return t;
}

Status dice(const Mesh& mesh, const DiceTopology& topo, const DiceOptions& options,
            const CadQuery* cad, Mesh& out, const Context& ctx, DiceReport* report) {
  Status s = check_options(options);
  if (!s.ok()) return s;
  using Clock = std::chrono::steady_clock;
  auto clock = Clock::now();
  double geometry = 0, projection = 0;
  auto lap = [&](const char* what, double& sum) {  // phase times, summed and on the log sink
    const auto now = Clock::now();
    const double dt = std::chrono::duration<double>(now - clock).count();
    sum += dt;
    clock = now;
    if (ctx.log) ctx.info(std::string("dice: ") + what + " " + std::to_string(dt) + " s");
  };
  tbb::task_arena arena(std::max(1, ctx.threads));
  Plan p;
  s = make_plan(mesh, topo, options, arena, p);
  if (!s.ok()) return s;
  copy_original_nodes(mesh.nodes, p.num_nodes, out.nodes);
  lap("plan and node arrays", geometry);
  Placer pl{cad, options.project};
  // One volume id for edge nodes (edges do not know their hexes): that of the first hex, exact for
  // single-volume meshes; face and hex nodes use their own hex's volume.
  const Index volume = p.volume_of_hex.empty() ? kNone : p.volume_of_hex[0];
  place_edge_nodes(mesh, topo, p, pl, out, arena, volume, options.cuts, false);
  lap("edge nodes", geometry);
  if (cad) {
    place_edge_nodes(mesh, topo, p, pl, out, arena, volume, options.cuts, true);
    lap("edge nodes on the CAD", projection);
  }
  const bool straight = !(cad && options.project) && options.cuts.empty();
  place_face_nodes(mesh, topo, p, pl, out, arena, straight, false);
  lap("face nodes", geometry);
  if (cad) {
    place_face_nodes(mesh, topo, p, pl, out, arena, straight, true);
    lap("face nodes on the CAD", projection);
  }
  resize_output(out.hexes, p.num_children);
  resize_output(out.hex_block, p.num_children);
  const bool moved = (cad && options.project && pl.projected > 0) || !options.cuts.empty();
  write_hexes(mesh, topo, p, moved, out, arena);
  out.blocks = mesh.blocks;
  carry_side_sets(
      mesh, [&](Index h, int side, std::vector<std::pair<Index, int>>& ch) { side_children(p, h, side, ch); },
      out);
  dice_quads(mesh, topo, p, out);
  out.node_sets = mesh.node_sets;
  lap("hexes and interior nodes", geometry);
  if (report) {
    report->new_edge_nodes = p.face0 - p.nodes0;
    report->new_face_nodes = p.hex0 - p.face0;
    report->new_hex_nodes = p.num_nodes - p.hex0;
    report->projected = pl.projected;
    report->projection_failures = pl.failures;
    report->geometry_s = geometry;
    report->projection_s = projection;
  }
  return Status::Ok();
}

Status dice(const Mesh& mesh, const DiceOptions& options, const CadQuery* cad, Mesh& out,
            const Context& ctx, DiceReport* report) {
  return dice(mesh, build_dice_topology(mesh, ctx, !options.sheets.empty()), options, cad, out, ctx,
              report);
}

}  // namespace geode
