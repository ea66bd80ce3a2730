// How far a straight path runs inside a closed triangulated part before it leaves it: the local
// wall thickness under a boundary point, measured along the inward normal. Used to keep the
// boundary sheet of an overlay-grid mesh inside thin walls (overlay_grid.h, step 4): where the
// wall is thinner than two sheet depths the inner nodes placed from its two sides would cross
// (pump_housing: walls of 5 under cells of 4.84 gave 92 inverted hexes, most of them the cores
// between two such sheets).
// Ray-triangle tests after Moeller and Trumbore, "Fast, minimum storage ray-triangle
// intersection", J. Graphics Tools 2(1), 1997; triangles bucketed on a uniform grid.
#pragma once
#include <array>
#include <limits>
#include <vector>

#include "mesher/core/mesh.h"

namespace geode {

class WallRays {
 public:
  // `points`, `triangles`: a closed surface, triangles counter-clockwise about the outward
  // normal. `cell`: edge of the bucket grid (model units; about the longest ray asked).
  WallRays(const std::vector<Vec3>& points, const std::vector<std::array<Index, 3>>& triangles,
           double cell);
  // The distance from `x` along the unit direction `dir` to the first triangle the ray leaves
  // the part through (outward normal . dir > 0), beyond 1e-9 max_len (the surface the ray
  // starts on is entered, not left, so it is not met); +infinity when none is within max_len.
  double exit_distance(const Vec3& x, const Vec3& dir, double max_len) const;

 private:
  const std::vector<Vec3>& pts_;
  const std::vector<std::array<Index, 3>>& tris_;
  Vec3 lo_ = Vec3::Zero();
  double cell_ = 1.0;
  std::array<int, 3> dims_{{1, 1, 1}};
  std::vector<Index> offsets_, bucket_;  // CSR over grid cells
};

}  // namespace geode
