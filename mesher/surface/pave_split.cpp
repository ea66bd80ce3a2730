#include "mesher/surface/pave_split.h"

#include <cmath>
#include <limits>

namespace geode::surface {

std::optional<std::array<FrontLoop, 2>> split_loop_by_chord(
    const CadQuery& cad, LocalMesh& lm, const std::vector<FrontLoop>& loops, Index l,
    const std::function<double(Index)>& size, double inside_fraction) {
  const FrontLoop L = loops[l];
  const Index n = static_cast<Index>(L.size());
  if (n < 6) return std::nullopt;
  const auto at = [&](Index k) { return L[((k % n) + n) % n]; };
  // The chord leaves node k inside its front angle, away from the front edges there.
  const auto inside = [&](Index k, Index other) {
    const Index b = at(k);
    const double t = front_angle(lm, at(k - 1), b, at(k + 1));
    const double a = front_angle(lm, other, b, at(k + 1));  // turn from next to `other`
    return a > inside_fraction * t && a < (1 - inside_fraction) * t;
  };
  std::vector<double> arc(n + 1, 0.0);  // front length from node 0
  for (Index i = 0; i < n; ++i) arc[i + 1] = arc[i] + (lm.p[at(i + 1)] - lm.p[L[i]]).norm();
  double best = std::numeric_limits<double>::infinity();
  Index bi = kNone, bj = kNone, bk = 0;
  for (Index i = 0; i < n; ++i)
    for (Index j = i + 2; j < n; ++j) {
      if ((i == 0 && j == n - 1) || lm.same(L[i], L[j])) continue;
      const double len = (lm.p[L[i]] - lm.p[L[j]]).norm();
      const double h = 0.5 * (size(L[i]) + size(L[j]));
      const Index d = j - i;
      // Parts of d + 1 + k and n - d + 1 + k nodes: k + d + 1 even makes both even (n is even).
      Index k = std::max<Index>(0, static_cast<Index>(std::lround(len / h)) - 1);
      if ((k + d + 1) % 2 != 0) k = (k > 0 && len / (k + 1) < 0.8 * h) ? k - 1 : k + 1;
      if (d + 1 + k < 4 || n - d + 1 + k < 4) continue;
      const double part = std::min(arc[j] - arc[i], arc[n] - (arc[j] - arc[i]));
      const double score = len / part;
      if (score >= best || !inside(i, L[j]) || !inside(j, L[i])) continue;
      if (!front_clear(lm, loops, {{L[i], L[j]}}, {L[i], L[j], L[i], L[j]}, L[i], 2 * len)) continue;
      best = score; bi = i; bj = j; bk = k;
    }
  if (bi == kNone) return std::nullopt;
  std::vector<Index> chord;  // from L[bj] towards L[bi]
  for (Index s = 1; s <= bk; ++s) {
    const double t = double(s) / double(bk + 1);
    const Index from = t < 0.5 ? L[bj] : L[bi];
    chord.push_back(add_free_node(cad, lm, (1 - t) * lm.p[L[bj]] + t * lm.p[L[bi]], lm.uv[from]));
  }
  FrontLoop one(L.begin() + bi, L.begin() + bj + 1);  // [i .. j], then the chord back to i
  one.insert(one.end(), chord.begin(), chord.end());
  FrontLoop two(L.begin() + bj, L.end());             // [j .. end, 0 .. i], then the chord to j
  two.insert(two.end(), L.begin(), L.begin() + bi + 1);
  two.insert(two.end(), chord.rbegin(), chord.rend());
  return std::array<FrontLoop, 2>{std::move(one), std::move(two)};
}

}  // namespace geode::surface
