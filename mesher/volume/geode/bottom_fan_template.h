// A 26-hex Geode transition template (Leland et al., IMR 1998, figure 2; issue 4) with the
// bottom-fan side pattern (template.h SidePattern::kBottomFan): the connectivity is the candidate
// the lead's shelling search found (bench/template_search/candidate_bottom_fan.txt, found by
// `geode_template_search 1 180 1 0`), embedded here in the unit cube: the 32 boundary nodes of
// transition_template_boundary(0, kBottomFan) fixed, the 16 inner nodes placed by 2000 Laplacian
// passes and then maximize_min_scaled_jacobian (template_optimize.h, 2000 sweeps). The stored
// coordinates are that result; check_transition_template (template_check.cpp) passes on it with
// every hex valid by the exact test and minimum scaled Jacobian 0.3488 (tested in
// tests/volume/bottom_fan_template_test.cpp).
//
// Diagonal 0 (top split on corners 4-6), the frame fill_necklace (necklace.h) expects. To be
// replaced by template.h's transition_template(0) when the template owner lands it, if that one
// is better.
#pragma once
#include "mesher/volume/geode/necklace.h"

namespace geode {

CanonicalTemplate bottom_fan_template();

}  // namespace geode
