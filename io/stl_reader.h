// STL (ASCII or binary) triangle surfaces, read for `geode grid` on a closed triangle surface, and
// written (ASCII, 17 significant digits, so a read gives back the same doubles).
// Vertices repeated per facet are merged when their coordinates are bit-identical (STL writers
// print one value per vertex), so a closed surface comes back watertight.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "mesher/core/mesh.h"
#include "mesher/core/status.h"

namespace geode {

// kBadInput (one line naming the file) for a missing, empty, truncated or malformed file, or one
// without triangles. Degenerate facets (a repeated vertex) are dropped.
Status read_stl(const std::string& path, std::vector<Vec3>& points,
                std::vector<std::array<Index, 3>>& triangles);

// Writes `triangles` (counter-clockwise about the outward normal) as an ASCII STL solid named
// `name`, atomically (temporary file renamed). kBadInput when the file cannot be written.
Status write_stl(const std::string& path, const std::vector<Vec3>& points,
                 const std::vector<std::array<Index, 3>>& triangles, const std::string& name = "geode");

}  // namespace geode
