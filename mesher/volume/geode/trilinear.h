// The trilinear map of the unit cube onto a hex (corners in VTK order, mesher/core/hex_table.h
// kHexCornerRef): the one copy used by the necklace filling, the Geode assembly and template
// instantiation.
#pragma once
#include <array>

#include "mesher/core/hex_table.h"
#include "mesher/core/mesh.h"

namespace geode {

// Weights of the 8 corners at reference point p (in [0, 1]^3); they sum to 1.
inline std::array<double, 8> trilinear_weights(const Vec3& p) {
  std::array<double, 8> w;
  for (int c = 0; c < 8; ++c) {
    const auto& r = kHexCornerRef[c];
    w[c] = (r[0] ? p.x() : 1 - p.x()) * (r[1] ? p.y() : 1 - p.y()) * (r[2] ? p.z() : 1 - p.z());
  }
  return w;
}

// The image of reference point s in the hex with corners h.
inline Vec3 trilinear_point(const std::array<Vec3, 8>& h, const Vec3& s) {
  const std::array<double, 8> w = trilinear_weights(s);
  Vec3 x = Vec3::Zero();
  for (int c = 0; c < 8; ++c) x += w[c] * h[c];
  return x;
}

}  // namespace geode
