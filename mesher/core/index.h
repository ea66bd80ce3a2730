// The one index type of the mesh data model, so it can be widened in one place.
#pragma once
#include <cstdint>

namespace geode {

using Index = std::int32_t;
inline constexpr Index kNone = -1;

}  // namespace geode
