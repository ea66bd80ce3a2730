// The 2x2x2 dicing of the unit cube as a CanonicalTemplate: the stand-in template of the
// instantiation and necklace tests until the 26-hex Geode template is derived.
#pragma once
#include "mesher/volume/geode/necklace.h"

namespace geode {

inline CanonicalTemplate dicing2() {
  CanonicalTemplate t;
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) t.points.emplace_back(0.5 * i, 0.5 * j, 0.5 * k);
  auto id = [](int i, int j, int k) { return i + 3 * j + 9 * k; };
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i)
        t.hexes.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
                           id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1),
                           id(i, j + 1, k + 1)});
  return t;
}

}  // namespace geode
