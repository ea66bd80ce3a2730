// The last general fallback of paving (pave.h) for a stuck loop: cut it in two by a chord between
// two of its nodes, with new nodes along the chord at about the target size (recursive
// decomposition after Joe, "Quadrilateral mesh generation in polygonal regions", CAD 27, 1995,
// and Talbert and Parkinson 1990).
#pragma once
#include <array>
#include <functional>
#include <optional>
#include <vector>

#include "mesher/core/cad_query.h"
#include "mesher/surface/pave_front.h"

namespace geode::surface {

// Chooses the chord of loop `l` of `loops` (local ids, face on the left) and returns the two parts
// it leaves, or nothing when no chord qualifies (loops of fewer than 6 nodes; no chord inside the
// angles at both ends that crosses no front). The number k of new nodes is the nearest to
// (chord length / size) - 1 of the parity that makes both parts even whatever the positions of
// the ends, so an even loop always splits into two even loops of at least 4 nodes. Among the
// qualifying chords the one cutting the loop most evenly for its length (chord length over the
// shorter part's front length) is taken. The k new nodes are added to `lm` (projected onto the
// face); part one runs [i .. j] then the chord back to i, part two [j .. i] then the chord to j.
// `size(i)` is the target edge length at local node i. "Inside the angle" at an end of front angle
// t means the chord leaves it between inside x t and (1 - inside) x t from the front edge after
// it; paving asks with 0.2 first and, when no chord qualifies, with kSplitInsideRelaxed: a thin
// sliver whose front nodes nearly touch a long front edge has no chord at 0.2 (gmsh_part.step face
// 24: a 16-node loop along a 28.6-long boundary edge, every one of paving's variants stuck).
std::optional<std::array<FrontLoop, 2>> split_loop_by_chord(
    const CadQuery& cad, LocalMesh& lm, const std::vector<FrontLoop>& loops, Index l,
    const std::function<double(Index)>& size, double inside = 0.2);
constexpr double kSplitInsideRelaxed = 0.1;

}  // namespace geode::surface
