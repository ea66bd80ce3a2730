// A starting solution for the interval program (intervals.h): from rounded counts, make every
// face's total even by changing counts by one along cheapest paths of curves between odd faces
// in the face adjacency graph (a greedy minimum T-join: each curve links the faces whose parity
// it changes; a path between two odd faces fixes both). Curves on mapped sides, fixed curves and
// degenerate curves are not changed. Given to GLPK as its first incumbent, it lets branch and
// cut start from a good feasible point on large models where it finds none by itself.
#pragma once
#include <vector>

#include "mesher/curve/intervals.h"

namespace geode {

// `n` (one entry per curve of the problem) is changed in place, within [lb, ub] per curve.
// `faces` are the faces to make even. Returns false if some face could not be fixed.
bool parity_repair(const IntervalProblem& pb, const std::vector<Index>& faces,
                   const std::vector<double>& lb, const std::vector<double>& ub,
                   std::vector<Index>& n);

}  // namespace geode
