// A spatial index of the paving fronts (pave.h): every front entry (loop, position) binned by its
// node's 3D point in a uniform grid of cubes, the cells hashed into buckets stored as CSR arrays.
// Paving asks "which front nodes lie within r of x" several times for every quad it tries (the
// nearest front node, the front-clearance test, the opposite edges a bridge may take); answered
// by a scan of all fronts, those queries were 43% of paving's time on large stuck fronts
// (pump_housing.stp, profiled with perf). Here a query visits the cells of its box only.
//
// The grid is in 3D, the space where paving measures lengths and distances (pave.h: the front's
// geometry is taken on the surface itself), so the face's metric is honoured. Building is O(front)
// (a counting sort into the buckets, no allocation once the arrays have grown); paving rebuilds it
// when its fronts change. Queries return their entries in (loop, position) order, so callers that
// keep the first best candidate pick the same one as a scan of the loops in order would.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "mesher/surface/local_mesh.h"

namespace geode::surface {

using FrontLoop = std::vector<Index>;  // local node ids, face on the left, cyclic

struct FrontEntry {
  Index loop = kNone, pos = kNone;  // loops[loop][pos]
  Index node = kNone;               // that local node id
};

class FrontIndex {
 public:
  // Indexes every entry of `loops` (points lm.p) in cubes of edge `cell` (> 0; about the largest
  // common query radius is a good choice: a query then visits about 27 cells).
  void build(const LocalMesh& lm, const std::vector<FrontLoop>& loops, double cell);

  // Replaces `out` by the entries whose node lies within `radius` of x (a superset: the test has
  // a relative slack of 1e-9, so callers apply their own exact test), in (loop, position) order.
  // A box of more cells than there are entries is answered by a scan of all entries.
  void query(const LocalMesh& lm, const Vec3& x, double radius, std::vector<FrontEntry>& out) const;

  Index size() const { return static_cast<Index>(entries_.size()); }
  double cell() const { return cell_; }
  // The longest front edge (3D length) of the loops at build(): a front edge passes within r of x
  // only if one of its ends lies within r + max_edge() / 2 (front_clear() queries that far).
  double max_edge() const { return max_edge_; }

 private:
  std::array<std::int64_t, 3> cell_of(const Vec3& x) const;
  std::size_t bucket_of(const std::array<std::int64_t, 3>& c) const;

  double cell_ = 1.0;
  double max_edge_ = 0.0;
  std::vector<FrontEntry> entries_;                 // in (loop, position) order
  std::vector<std::array<std::int64_t, 3>> cells_;  // entries_[i]'s cell
  std::vector<Index> bucket_start_;                 // CSR: bucket b: items_[start[b], start[b+1])
  std::vector<Index> items_;                        // indices into entries_, ascending per bucket
  std::vector<Index> bucket_, fill_;                // build() scratch
  mutable std::vector<Index> hits_;                 // query() scratch
};

}  // namespace geode::surface
