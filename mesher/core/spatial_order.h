// A spatial order of points: ascending Morton code (Z-order: the bits of the three quantized
// coordinates interleaved, 21 per axis, over the points' bounding box), ties by index. Elements
// and nodes numbered in this order sit near their neighbours in memory, so the passes over a
// mesh's neighbourhoods (improve_hex_mesh's node stars, validation) miss the cache less. The
// order depends only on the points, so a mesh numbered by it is the same at any thread count.
#pragma once
#include <vector>

#include "mesher/core/mesh.h"

namespace geode {

// The indices 0 .. points.size() - 1 in Morton order of their points.
std::vector<Index> morton_order(const std::vector<Vec3>& points);

}  // namespace geode
