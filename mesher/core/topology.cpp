// Derived topology by sorting 64-bit keys; see topology.h.
#include "mesher/core/topology.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <utility>

#include "mesher/core/face_incidences.h"
#include "mesher/core/hex_table.h"

namespace geode {
namespace {

std::uint64_t pack(Index a, Index b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint32_t>(b);
}

// One hex side in the bucket of its lowest node: its other three nodes ascending, then where it
// came from (6 hex + side).
struct SideKey {
  Index b, c, d;
  Index hs;
  bool operator<(const SideKey& o) const {
    if (b != o.b) return b < o.b;
    if (c != o.c) return c < o.c;
    if (d != o.d) return d < o.d;
    return hs < o.hs;
  }
  bool same_face(const SideKey& o) const { return b == o.b && c == o.c && d == o.d; }
};

// The node ids of side s of hex h, ascending (a sorting network of 5 compare-exchanges).
std::array<Index, 4> sorted_side(const Hex& h, int s) {
  std::array<Index, 4> q;
  for (int k = 0; k < 4; ++k) q[k] = h[kHexFaces[s][k]];
  auto cx = [&q](int i, int j) { if (q[j] < q[i]) std::swap(q[i], q[j]); };
  cx(0, 1); cx(2, 3); cx(0, 2); cx(1, 3); cx(1, 2);
  return q;
}

template <class It>
void sort_keys(It begin, It end, const Context& ctx) {
  // The keys are totally ordered (ties broken by element index): any sort gives the same order.
  tbb::task_arena arena(std::max(1, ctx.threads));
  arena.execute([&] { tbb::parallel_sort(begin, end); });
}

}  // namespace

// Faces ordered by their sorted node ids are the sides bucketed by their lowest node (a counting
// sort, in hex order) and sorted within each bucket by the other three, then by 6 hex + side: the
// order of one global sort of (node ids, hex, side), with 16 bytes per side instead of 24, and
// buckets of a few dozen sides sorted independently (1 M hexes: 6 M sides).
namespace {

// build_faces, with the quads and hex_face arrays only when face_arrays.
FaceTopology faces_of(const std::vector<Hex>& hexes, const Context& ctx, bool face_arrays) {
  const std::size_t n = hexes.size();
  Index nodes = 0;
  for (const Hex& h : hexes)
    for (Index v : h) nodes = std::max(nodes, v + 1);
  std::vector<Index> start(static_cast<std::size_t>(nodes) + 1, 0);
  for (const Hex& h : hexes)
    for (int s = 0; s < 6; ++s) ++start[sorted_side(h, s)[0] + 1];
  for (Index v = 0; v < nodes; ++v) start[v + 1] += start[v];
  std::vector<SideKey> keys(6 * n);
  {
    std::vector<Index> fill(start.begin(), start.end() - 1);
    for (std::size_t h = 0; h < n; ++h)
      for (int s = 0; s < 6; ++s) {
        const std::array<Index, 4> q = sorted_side(hexes[h], s);
        keys[fill[q[0]]++] = {q[1], q[2], q[3], static_cast<Index>(6 * h + s)};
      }
  }
  tbb::task_arena arena(std::max(1, ctx.threads));
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<Index>(0, nodes, 4096), [&](const tbb::blocked_range<Index>& r) {
      for (Index v = r.begin(); v != r.end(); ++v)
        if (start[v + 1] - start[v] > 1) std::sort(keys.begin() + start[v], keys.begin() + start[v + 1]);
    });
  });

  FaceTopology t;
  t.inc_hex.resize(keys.size());
  t.inc_side.resize(keys.size());
  if (face_arrays) {
    t.hex_face.resize(6 * n);
    t.quads.reserve(keys.size() / 2 + 1);
  }
  t.offsets.reserve(keys.size() / 2 + 2);
  for (Index v = 0; v < nodes; ++v)
    for (Index i = start[v]; i < start[v + 1]; ++i) {
      const SideKey& k = keys[i];
      const Index hex = k.hs / 6;
      const std::int8_t side = static_cast<std::int8_t>(k.hs % 6);
      if (i == start[v] || !k.same_face(keys[i - 1])) {
        t.offsets.push_back(i);
        if (face_arrays) {
          Quad q;
          for (int c = 0; c < 4; ++c) q[c] = hexes[hex][kHexFaces[side][c]];
          t.quads.push_back(q);
        }
      }
      t.inc_hex[i] = hex;
      t.inc_side[i] = side;
      if (face_arrays)
        t.hex_face[static_cast<std::size_t>(k.hs)] = static_cast<Index>(t.offsets.size()) - 1;
    }
  t.offsets.push_back(static_cast<Index>(keys.size()));
  return t;
}

}  // namespace

FaceTopology build_faces(const std::vector<Hex>& hexes, const Context& ctx) {
  return faces_of(hexes, ctx, true);
}

FaceTopology build_face_incidences(const std::vector<Hex>& hexes, const Context& ctx) {
  return faces_of(hexes, ctx, false);
}

std::vector<Index> hex_neighbours(const FaceTopology& t) {
  std::vector<Index> nb(t.hex_face.size(), kNone);
  for (Index f = 0; f < t.num_faces(); ++f) {
    if (t.num_incidences(f) != 2) continue;
    const Index a = t.offsets[f], b = a + 1;
    nb[6 * static_cast<std::size_t>(t.inc_hex[a]) + t.inc_side[a]] = t.inc_hex[b];
    nb[6 * static_cast<std::size_t>(t.inc_hex[b]) + t.inc_side[b]] = t.inc_hex[a];
  }
  return nb;
}

BoundaryFaces boundary_faces(const FaceTopology& t) {
  BoundaryFaces b;
  for (Index f = 0; f < t.num_faces(); ++f) {
    if (!t.boundary(f)) continue;
    b.quads.push_back(t.quads[f]);  // corners of the only incidence: outward
    b.hex.push_back(t.inc_hex[t.offsets[f]]);
    b.side.push_back(t.inc_side[t.offsets[f]]);
    b.face.push_back(f);
  }
  return b;
}

EdgeTopology build_edges(const std::vector<Hex>& hexes, const Context& ctx) {
  const std::size_t n = hexes.size();
  // (edge key, position 12 h + e): sorting the pairs gives equal edges contiguous.
  std::vector<std::pair<std::uint64_t, std::uint64_t>> keys(12 * n);
  for (std::size_t h = 0; h < n; ++h)
    for (int e = 0; e < 12; ++e) {
      Index a = hexes[h][kHexEdges[e][0]], b = hexes[h][kHexEdges[e][1]];
      if (b < a) std::swap(a, b);
      keys[12 * h + e] = {pack(a, b), 12 * h + e};
    }
  sort_keys(keys.begin(), keys.end(), ctx);
  EdgeTopology t;
  t.hex_edge.resize(12 * n);
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (i == 0 || keys[i].first != keys[i - 1].first)
      t.edges.push_back({static_cast<Index>(keys[i].first >> 32),
                         static_cast<Index>(keys[i].first & 0xffffffffu)});
    t.hex_edge[keys[i].second] = t.num_edges() - 1;
  }
  return t;
}

NodeHexes node_to_hex(const std::vector<Hex>& hexes, Index num_nodes) {
  NodeHexes r;
  r.offsets.assign(static_cast<std::size_t>(num_nodes) + 1, 0);
  for (const Hex& h : hexes)
    for (Index v : h) ++r.offsets[v + 1];
  for (Index v = 0; v < num_nodes; ++v) r.offsets[v + 1] += r.offsets[v];
  r.hexes.resize(8 * hexes.size());
  std::vector<Index> fill(r.offsets.begin(), r.offsets.end() - 1);
  // hexes in ascending order: counting sort keeps the order of the scan
  for (std::size_t h = 0; h < hexes.size(); ++h)
    for (Index v : hexes[h]) r.hexes[fill[v]++] = static_cast<Index>(h);
  return r;
}

QuadEdges quad_edges(const std::vector<Quad>& quads) {
  // key (lower, higher) and the direction bit in the low bit of the second word
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keys;
  keys.reserve(4 * quads.size());
  for (const Quad& q : quads)
    for (int e = 0; e < 4; ++e) {
      const Index a = q[e], b = q[(e + 1) % 4];
      keys.push_back({a < b ? pack(a, b) : pack(b, a), a < b ? 0u : 1u});
    }
  std::sort(keys.begin(), keys.end());
  QuadEdges r;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (i == 0 || keys[i].first != keys[i - 1].first) {
      r.edges.push_back({static_cast<Index>(keys[i].first >> 32),
                         static_cast<Index>(keys[i].first & 0xffffffffu)});
      r.forward.push_back(0);
      r.backward.push_back(0);
    }
    (keys[i].second ? r.backward : r.forward).back() += 1;
  }
  return r;
}

}  // namespace geode
