// Derived topology by sorting 64-bit keys; see topology.h.
#include "mesher/core/topology.h"

#include <tbb/parallel_sort.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <utility>

#include "mesher/core/hex_table.h"

namespace geode {
namespace {

std::uint64_t pack(Index a, Index b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint32_t>(b);
}

// One hex side: the face's node set as two 64-bit keys (sorted ids), then where it came from.
struct SideKey {
  std::uint64_t hi, lo;
  Index hex;
  std::int8_t side;
  bool operator<(const SideKey& o) const {
    if (hi != o.hi) return hi < o.hi;
    if (lo != o.lo) return lo < o.lo;
    if (hex != o.hex) return hex < o.hex;
    return side < o.side;
  }
  bool same_face(const SideKey& o) const { return hi == o.hi && lo == o.lo; }
};

template <class It>
void sort_keys(It begin, It end, const Context& ctx) {
  // The keys are totally ordered (ties broken by element index): any sort gives the same order.
  tbb::task_arena arena(std::max(1, ctx.threads));
  arena.execute([&] { tbb::parallel_sort(begin, end); });
}

}  // namespace

FaceTopology build_faces(const std::vector<Hex>& hexes, const Context& ctx) {
  const std::size_t n = hexes.size();
  std::vector<SideKey> keys(6 * n);
  for (std::size_t h = 0; h < n; ++h)
    for (int s = 0; s < 6; ++s) {
      std::array<Index, 4> q;
      for (int k = 0; k < 4; ++k) q[k] = hexes[h][kHexFaces[s][k]];
      std::sort(q.begin(), q.end());
      keys[6 * h + s] = {pack(q[0], q[1]), pack(q[2], q[3]), static_cast<Index>(h),
                         static_cast<std::int8_t>(s)};
    }
  sort_keys(keys.begin(), keys.end(), ctx);

  FaceTopology t;
  t.inc_hex.resize(keys.size());
  t.inc_side.resize(keys.size());
  t.hex_face.resize(6 * n);
  t.offsets.reserve(keys.size() / 2 + 2);
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const SideKey& k = keys[i];
    if (i == 0 || !k.same_face(keys[i - 1])) {
      t.offsets.push_back(static_cast<Index>(i));
      Quad q;
      for (int c = 0; c < 4; ++c) q[c] = hexes[k.hex][kHexFaces[k.side][c]];
      t.quads.push_back(q);
    }
    t.inc_hex[i] = k.hex;
    t.inc_side[i] = k.side;
    t.hex_face[6 * static_cast<std::size_t>(k.hex) + k.side] = t.num_faces() - 1;
  }
  t.offsets.push_back(static_cast<Index>(keys.size()));
  return t;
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
