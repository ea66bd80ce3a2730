// check_transition_template (declared in template.h): every count and property of issue 4 that a
// candidate filling of the transition template must have.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "mesher/core/hex_table.h"
#include "mesher/core/quality.h"
#include "mesher/volume/geode/template.h"

namespace geode {
namespace {

using PKey = std::array<long long, 3>;
PKey pkey(const Vec3& p) {
  return {std::llround(p.x() * 1e6), std::llround(p.y() * 1e6), std::llround(p.z() * 1e6)};
}
using QuadShape = std::set<PKey>;  // a quad by the positions of its corners

QuadShape shape(const std::array<Vec3, 4>& p) { return {pkey(p[0]), pkey(p[1]), pkey(p[2]), pkey(p[3])}; }

// The side (0..5) whose plane holds all four points, or -1.
int side_of(const std::array<Vec3, 4>& p) {
  for (int s = 0; s < 6; ++s) {
    const int axis = kHexFaceAxis[s];
    const double v = kHexCornerRef[kHexFaces[s][0]][axis];
    bool on = true;
    for (const Vec3& q : p) on = on && std::abs(q[axis] - v) < 1e-9;
    if (on) return s;
  }
  return -1;
}

// Reflection of a point across the vertical mid-line of side s.
Vec3 mirror_in_side(int s, Vec3 p) {
  const int along = kHexFaceAxis[s] == 0 ? 1 : 0;
  p[along] = 1.0 - p[along];
  return p;
}

}  // namespace

TemplateReport check_transition_template(const std::vector<Vec3>& pts,
                                         const std::vector<std::array<int, 8>>& hexes,
                                         int diagonal) {
  TemplateReport r;
  r.hexes = static_cast<int>(hexes.size());
  std::map<std::array<int, 4>, std::pair<int, std::array<int, 4>>> faces;  // sorted -> (count, one)
  std::set<std::pair<int, int>> edges;
  std::set<int> used;
  r.min_scaled_jacobian = 1.0;
  r.all_valid_exact = true;
  for (const auto& h : hexes) {
    std::array<Vec3, 8> p;
    for (int k = 0; k < 8; ++k) { p[k] = pts[h[k]]; used.insert(h[k]); }
    r.volume += hex_volume(p);
    r.min_scaled_jacobian = std::min(r.min_scaled_jacobian, hex_scaled_jacobian(p));
    r.all_valid_exact = r.all_valid_exact && hex_valid_exact(p);
    for (const auto& e : kHexEdges) edges.insert(std::minmax(h[e[0]], h[e[1]]));
    for (const auto& f : kHexFaces) {
      std::array<int, 4> q = {h[f[0]], h[f[1]], h[f[2]], h[f[3]]}, k = q;
      std::sort(k.begin(), k.end());
      auto& slot = faces[k];
      if (slot.first++ == 0) slot.second = q;
    }
  }
  r.nodes = static_cast<int>(used.size());
  r.edges = static_cast<int>(edges.size());
  r.faces = static_cast<int>(faces.size());
  r.faces_shared_by_at_most_two = true;
  r.boundary_on_cube = true;
  std::set<int> bnodes;
  std::array<std::set<QuadShape>, 6> by_side;
  std::array<std::set<PKey>, 6> side_nodes;
  for (const auto& [k, v] : faces) {
    if (v.first > 2) r.faces_shared_by_at_most_two = false;
    if (v.first != 1) continue;
    ++r.boundary_faces;
    std::array<Vec3, 4> p;
    for (int i = 0; i < 4; ++i) { p[i] = pts[v.second[i]]; bnodes.insert(v.second[i]); }
    const int s = side_of(p);
    if (s < 0) { r.boundary_on_cube = false; continue; }
    by_side[s].insert(shape(p));
    for (const Vec3& q : p) side_nodes[s].insert(pkey(q));
  }
  r.boundary_nodes = static_cast<int>(bnodes.size());
  r.interior_nodes = r.nodes - r.boundary_nodes;
  // Bottom and top against the prescribed boundary (their nodes are fixed); sides by counts and
  // mirror symmetry (their inner nodes are free).
  const TemplateBoundary want = transition_template_boundary(diagonal, SidePattern::kTopFan);
  std::array<std::set<QuadShape>, 6> want_side;
  for (std::size_t q = 0; q < want.quads.size(); ++q) {
    std::array<Vec3, 4> p;
    for (int i = 0; i < 4; ++i) p[i] = want.nodes[want.quads[q][i]];
    want_side[want.side[q]].insert(shape(p));
  }
  r.bottom_is_2x2 = by_side[4] == want_side[4];
  r.top_is_diced_triangles = by_side[5] == want_side[5];
  r.sides_mirror_symmetric = true;
  for (int s = 0; s < 4; ++s) {
    bool ok = by_side[s].size() == 5 && side_nodes[s].size() == 9;
    for (const QuadShape& q : by_side[s]) {
      QuadShape m;
      for (const PKey& k : q)
        m.insert(pkey(mirror_in_side(s, Vec3(k[0] * 1e-6, k[1] * 1e-6, k[2] * 1e-6))));
      ok = ok && by_side[s].count(m);
    }
    r.sides_mirror_symmetric = r.sides_mirror_symmetric && ok;
  }
  auto fail = [&r](bool cond, const char* what) {
    if (!cond && r.problem.empty()) r.problem = what;
  };
  fail(r.hexes == 26, "hex count is not 26");
  fail(r.nodes == 48, "node count is not 48");
  fail(r.boundary_nodes == 32, "boundary node count is not 32");
  fail(r.edges == 114, "edge count is not 114");
  fail(r.faces == 93, "face count is not 93");
  fail(r.boundary_faces == 30, "boundary face count is not 30");
  fail(r.faces_shared_by_at_most_two, "a face is shared by three or more hexes");
  fail(r.boundary_on_cube, "a boundary face is not on the cube");
  fail(r.bottom_is_2x2, "the bottom is not the 2x2 dicing");
  fail(r.top_is_diced_triangles, "the top is not the two diced triangles");
  fail(r.sides_mirror_symmetric, "a side face is not 5 quads, 9 nodes, mirror-symmetric");
  fail(std::abs(r.volume - 1.0) < 1e-9, "the hex volumes do not sum to the cube's");
  fail(r.all_valid_exact, "a hex is not valid by the exact test");
  return r;
}

}  // namespace geode
