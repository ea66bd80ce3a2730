// The Geode transition template's prescribed boundary and a checker of candidate fillings; see
// template.h.
//
// Derivation notes (issue 4; what is established, what is not):
// - Side faces. Enumerating every quad mesh of a side face with the definition's constraints
//   (symmetric_side_patterns) leaves exactly two mirror-symmetric patterns, kTopFan and
//   kBottomFan; a third chord structure (two diagonal chords crossing three times) has no
//   realisation with 3 inner nodes.
// - Dual sheets (the sheet of a boundary chord loop; Murdoch et al. 1997). With kBottomFan the
//   boundary loops are: the two bottom x-chords closed by the arches on the x = 0 / x = 1 faces,
//   the same for y, and one loop per vertical edge (up one side face, around a top corner on the
//   top, down the next side face). The x and y loops cross only on the bottom, in 4 points; if their
//   sheets were two disks their intersection arcs would pair those points in a way the
//   diagonal reflection cannot preserve, so with the required symmetry they must be one sheet.
//   With kTopFan, the bottom chords and the eight side chords through the vertical edges form one
//   self-intersecting loop, and the top chords with the side "U" chords another.
// - Forced hexes under minimal vertex links: with kTopFan, the 6 hexes of the two top prisms reach
//   the bottom corners, and one hex sits behind each side-face diamond (10 hexes, 7 inner nodes);
//   with kBottomFan, one column hex per bottom quad reaches the top corner above it and one hex
//   sits behind each side-face diamond (8 hexes). A search for the remaining hexes (16 and 18) under
//   the diagonal symmetry, with candidate corners restricted to void neighbours and inner nodes,
//   found no completion; either a choice made there (no inner edge at the side midpoints and top
//   corners, the fans at the top and bottom centres) is wrong or the restriction was too strong.
// - Shelling search (bench/template_search, geode_template_search; after Verhetsel, Pellerin and
//   Remacle, ACM TOG 38(4) 2019): glues hexes onto the not-yet-filled region's boundary surface,
//   kept a closed sphere, with exact budgets (26 hexes, 16 new nodes), a flat-corner and an
//   in-plane-edge prune, a cell-complex prune (a new hex meets each placed one in a face, an edge,
//   a vertex or nothing) and a mirror-canonical memo of dead surfaces. It finds the 2x2x2 grid
//   from its boundary, and on the bottom-fan template a 26-hex filling in 141,042 states (50 s,
//   one core): the one in template_table.cpp. It has every published count, an embedding with all
//   hexes valid by the exact test, and the half-turn symmetry about the vertical axis; it is not
//   mirror-symmetric through the diagonal's plane (the published template is), and a 1500 s search
//   restricted to mirror-symmetric shellings found nothing, so the published filling may not be
//   shellable in the search's sense. No top-fan filling has been found.
#include "mesher/volume/geode/template.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>

#include "mesher/core/hex_table.h"
#include "mesher/core/quality.h"

namespace geode {
namespace {

using Key = std::array<long long, 3>;
Key key_of(const Vec3& p) {
  return {std::llround(p.x() * 1e7), std::llround(p.y() * 1e7), std::llround(p.z() * 1e7)};
}

// Adds nodes by position (merging coincident ones) and quads oriented to the outward direction.
struct BoundaryBuilder {
  TemplateBoundary b;
  std::map<Key, Index> index;
  Index node(const Vec3& p) {
    auto it = index.find(key_of(p));
    if (it != index.end()) return it->second;
    b.nodes.push_back(p);
    return index[key_of(p)] = static_cast<Index>(b.nodes.size() - 1);
  }
  void quad(std::array<Vec3, 4> p, const Vec3& outward, int side) {
    const Vec3 n = (p[2] - p[0]).cross(p[3] - p[1]);
    if (n.dot(outward) < 0) std::swap(p[1], p[3]);
    b.quads.push_back({node(p[0]), node(p[1]), node(p[2]), node(p[3])});
    b.side.push_back(static_cast<std::int8_t>(side));
  }
};

Vec3 corner(int c) {
  return {double(kHexCornerRef[c][0]), double(kHexCornerRef[c][1]), double(kHexCornerRef[c][2])};
}

// Local positions (s along the bottom edge from A0, t up) of the inner nodes L, C, R.
std::array<std::array<double, 2>, 3> inner_positions(SidePattern p) {
  if (p == SidePattern::kTopFan) return {{{0.3, 0.4}, {0.5, 0.2}, {0.7, 0.4}}};
  return {{{0.35, 0.55}, {0.5, 0.75}, {0.65, 0.55}}};
}

// Quads of a pattern over labels 0 A0, 1 Am, 2 A1, 3 B1, 4 Bm, 5 B0, 6 L, 7 C, 8 R.
std::array<std::array<int, 4>, 5> pattern_quads(SidePattern p) {
  if (p == SidePattern::kTopFan)
    return {{{0, 1, 7, 6}, {1, 2, 8, 7}, {6, 7, 8, 4}, {0, 6, 4, 5}, {2, 3, 4, 8}}};
  return {{{0, 1, 6, 5}, {1, 8, 7, 6}, {2, 3, 8, 1}, {8, 3, 4, 7}, {6, 7, 4, 5}}};
}

}  // namespace

const char* to_string(SidePattern p) {
  return p == SidePattern::kTopFan ? "top-fan" : "bottom-fan";
}

TemplateBoundary transition_template_boundary(int diagonal, SidePattern pattern) {
  BoundaryBuilder bb;
  // Bottom: the 2x2 dicing.
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i)
      bb.quad({Vec3(0.5 * i, 0.5 * j, 0), Vec3(0.5 * (i + 1), 0.5 * j, 0),
               Vec3(0.5 * (i + 1), 0.5 * (j + 1), 0), Vec3(0.5 * i, 0.5 * (j + 1), 0)},
              -Vec3::UnitZ(), 4);
  // Top: two triangles on the diagonal, each diced into three quads (corner, edge midpoints,
  // centroid).
  const std::array<std::array<int, 3>, 2> tri =
      diagonal == 0 ? std::array<std::array<int, 3>, 2>{{{4, 5, 6}, {4, 6, 7}}}
                    : std::array<std::array<int, 3>, 2>{{{5, 6, 7}, {5, 7, 4}}};
  for (const auto& t : tri) {
    const Vec3 g = (corner(t[0]) + corner(t[1]) + corner(t[2])) / 3.0;
    for (int k = 0; k < 3; ++k) {
      const Vec3 a = corner(t[k]), b = corner(t[(k + 1) % 3]), c = corner(t[(k + 2) % 3]);
      bb.quad({a, 0.5 * (a + b), g, 0.5 * (a + c)}, Vec3::UnitZ(), 5);
    }
  }
  // Sides: the pattern in each side face, with A0 A1 its bottom edge.
  const auto lcr = inner_positions(pattern);
  const auto pq = pattern_quads(pattern);
  for (int s = 0; s < 4; ++s) {
    std::array<int, 4> f = kHexFaces[s];
    while (kHexCornerRef[f[0]][2] != 0 || kHexCornerRef[f[1]][2] != 0)
      std::rotate(f.begin(), f.begin() + 1, f.end());
    const Vec3 A0 = corner(f[0]), A1 = corner(f[1]), B1 = corner(f[2]), B0 = corner(f[3]);
    auto at = [&](double u, double t) {
      return (1 - t) * ((1 - u) * A0 + u * A1) + t * ((1 - u) * B0 + u * B1);
    };
    const std::array<Vec3, 9> lab = {A0, 0.5 * (A0 + A1), A1, B1, 0.5 * (B0 + B1), B0,
                                     at(lcr[0][0], lcr[0][1]), at(lcr[1][0], lcr[1][1]),
                                     at(lcr[2][0], lcr[2][1])};
    const Vec3 out = (A0 + B1) / 2 - Vec3(0.5, 0.5, 0.5);
    for (const auto& q : pq) bb.quad({lab[q[0]], lab[q[1]], lab[q[2]], lab[q[3]]}, out, s);
  }
  return bb.b;
}

namespace {

using Lq = std::array<int, 4>;
Lq canonical_cycle(Lq q) {
  Lq best = q;
  for (int r = 0; r < 4; ++r) {
    Lq a, b;
    for (int i = 0; i < 4; ++i) { a[i] = q[(i + r) % 4]; b[i] = q[(r - i + 4) % 4]; }
    best = std::min({best, a, b});
  }
  return best;
}
std::array<std::pair<int, int>, 4> quad_edges(const Lq& q) {
  std::array<std::pair<int, int>, 4> e;
  for (int i = 0; i < 4; ++i) e[i] = std::minmax(q[i], q[(i + 1) % 4]);
  return e;
}
bool is_boundary_edge(std::pair<int, int> e) {
  return (e.first < 6 && e.second < 6) &&
         (e.second - e.first == 1 || (e.first == 0 && e.second == 5));
}
// Candidate quads: no straight angle at Am or Bm, no chord between two boundary labels.
std::vector<Lq> candidate_quads() {
  std::set<Lq> out;
  std::array<int, 9> v = {0, 1, 2, 3, 4, 5, 6, 7, 8};
  std::function<void(Lq&, int, int)> pick = [&](Lq& q, int i, int used) {
    if (i == 4) {
      bool ok = true;
      std::set<std::pair<int, int>> es;
      for (auto e : quad_edges(q)) {
        es.insert(e);
        if (e.second < 6 && !is_boundary_edge(e)) ok = false;
      }
      if (es.count({0, 1}) && es.count({1, 2})) ok = false;
      if (es.count({3, 4}) && es.count({4, 5})) ok = false;
      if (ok) out.insert(canonical_cycle(q));
      return;
    }
    for (int x : v)
      if (!(used >> x & 1)) { q[i] = x; pick(q, i + 1, used | 1 << x); }
  };
  Lq q{};
  pick(q, 0, 0);
  return {out.begin(), out.end()};
}

}  // namespace

std::vector<std::array<std::array<int, 4>, 5>> symmetric_side_patterns() {
  const std::vector<Lq> cands = candidate_quads();
  std::set<std::array<Lq, 5>> found;
  std::vector<Lq> chosen;
  std::map<std::pair<int, int>, int> count;
  std::function<void()> rec = [&]() {
    std::pair<int, int> need{-1, -1};
    for (int i = 0; i < 6 && need.first < 0; ++i) {
      const std::pair<int, int> e(std::min(i, (i + 1) % 6), std::max(i, (i + 1) % 6));
      if (count[e] == 0) need = e;
    }
    for (auto& [e, c] : count)
      if (need.first < 0 && !is_boundary_edge(e) && c == 1) need = e;
    if (need.first < 0) {
      std::set<int> used;
      for (const Lq& q : chosen) used.insert(q.begin(), q.end());
      if (chosen.size() == 5 && used.size() == 9) {
        std::array<Lq, 5> s;
        std::copy(chosen.begin(), chosen.end(), s.begin());
        std::sort(s.begin(), s.end());
        found.insert(s);
      }
      return;
    }
    if (chosen.size() == 5) return;
    for (const Lq& q : cands) {
      const auto es = quad_edges(q);
      if (std::find(es.begin(), es.end(), need) == es.end()) continue;
      if (std::find(chosen.begin(), chosen.end(), q) != chosen.end()) continue;
      bool ok = true;
      for (auto e : es) ok = ok && count[e] < (is_boundary_edge(e) ? 1 : 2);
      if (!ok) continue;
      for (auto e : es) ++count[e];
      chosen.push_back(q);
      rec();
      chosen.pop_back();
      for (auto e : es) --count[e];
    }
  };
  rec();
  // Keep patterns whose inner nodes have degree >= 3 and that map to themselves under the mirror
  // (A0 <-> A1, B0 <-> B1) for some relabelling of the inner nodes; one per relabelling class.
  auto relabel = [](const std::array<Lq, 5>& s, const std::array<int, 9>& m) {
    std::array<Lq, 5> r;
    for (int i = 0; i < 5; ++i) {
      Lq q;
      for (int k = 0; k < 4; ++k) q[k] = m[s[i][k]];
      r[i] = canonical_cycle(q);
    }
    std::sort(r.begin(), r.end());
    return r;
  };
  std::set<std::array<Lq, 5>> classes;
  std::vector<std::array<std::array<int, 4>, 5>> out;
  for (const auto& s : found) {
    std::map<int, std::set<int>> nb;
    for (const Lq& q : s)
      for (auto e : quad_edges(q)) { nb[e.first].insert(e.second); nb[e.second].insert(e.first); }
    if (nb[6].size() < 3 || nb[7].size() < 3 || nb[8].size() < 3) continue;
    std::array<int, 3> perm = {6, 7, 8};
    bool symmetric = false;
    std::array<Lq, 5> canon = s;
    do {
      std::array<int, 9> mir = {2, 1, 0, 5, 4, 3, perm[0], perm[1], perm[2]};
      std::array<int, 9> rel = {0, 1, 2, 3, 4, 5, perm[0], perm[1], perm[2]};
      if (relabel(s, mir) == s) symmetric = true;
      canon = std::min(canon, relabel(s, rel));
    } while (std::next_permutation(perm.begin(), perm.end()));
    if (symmetric && classes.insert(canon).second) out.push_back(canon);
  }
  return out;
}

}  // namespace geode
