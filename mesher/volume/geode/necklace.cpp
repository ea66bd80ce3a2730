// See necklace.h.
#include "mesher/volume/geode/necklace.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "mesher/core/hex_table.h"
#include "mesher/volume/geode/trilinear.h"

namespace geode {
namespace {

// A node's name: sorted (global corner id, weight in millionths) pairs with non-zero weight.
using NodeName = std::vector<std::pair<Index, long long>>;

// The rotation of the reference cube taking canonical corner k to host-local corner frame[k], with
// canonical top (side 5) onto `top_side` and canonical corner 4 onto host corner `start`.
// Found by search over the 24 rotations (the corner permutations preserving edges and handedness).
bool frame_for(int top_side, int start, std::array<int, 8>& frame) {
  std::array<int, 8> p = {0, 1, 2, 3, 4, 5, 6, 7};
  auto is_edge = [](int a, int b) {
    for (const auto& e : kHexEdges)
      if ((e[0] == a && e[1] == b) || (e[0] == b && e[1] == a)) return true;
    return false;
  };
  do {
    bool ok = p[4] == start;
    for (const auto& e : kHexEdges) ok = ok && is_edge(p[e[0]], p[e[1]]);
    if (!ok) continue;
    // canonical top face maps onto the host top side
    std::array<int, 4> img, want = kHexFaces[top_side];
    for (int i = 0; i < 4; ++i) img[i] = p[kHexFaces[5][i]];
    std::array<int, 4> a = img, b = want;
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    if (a != b) continue;
    // handedness: corner 0's neighbours keep their order (kHexCornerNeighbours is positive)
    const auto& nb = kHexCornerNeighbours[0];
    const auto& hb = kHexCornerNeighbours[p[0]];
    std::array<int, 3> m = {p[nb[0]], p[nb[1]], p[nb[2]]};
    bool even = false;
    for (int r = 0; r < 3; ++r)
      if (m[0] == hb[r] && m[1] == hb[(r + 1) % 3] && m[2] == hb[(r + 2) % 3]) even = true;
    if (!even) continue;
    frame = p;
    return true;
  } while (std::next_permutation(p.begin(), p.end()));
  return false;
}

}  // namespace

void choose_void_diagonals(const Mesh& host, std::vector<NecklaceHex>& necklace) {
  for (NecklaceHex& n : necklace) {
    if (n.diagonal_from >= 0 || n.hex < 0 || n.hex >= host.num_hexes()) continue;
    if (n.top_side < 0 || n.top_side > 5) continue;
    int best = kHexFaces[n.top_side][0];
    for (int c : kHexFaces[n.top_side])
      if (host.hexes[n.hex][c] < host.hexes[n.hex][best]) best = c;
    n.diagonal_from = best;
  }
}

Status fill_necklace(const Mesh& host, const std::vector<NecklaceHex>& necklace,
                     const CanonicalTemplate& templ, NecklaceResult& out) {
  out = {};
  std::map<NodeName, Index> named;
  const int np = static_cast<int>(templ.points.size());
  for (const NecklaceHex& n : necklace) {
    if (n.hex < 0 || n.hex >= host.num_hexes())
      return Status::BadInput("necklace: host hex " + std::to_string(n.hex) + " out of range");
    const auto& top = kHexFaces.at(std::clamp(n.top_side, 0, 5));
    if (n.top_side < 0 || n.top_side > 5 || std::find(top.begin(), top.end(), n.diagonal_from) == top.end())
      return Status::BadInput("necklace: bad top side or diagonal corner at host hex " +
                              std::to_string(n.hex));
    std::array<int, 8> frame;
    if (!frame_for(n.top_side, n.diagonal_from, frame))
      return Status::Internal("necklace: no rotation for the requested frame");
    const Hex& h = host.hexes[n.hex];
    const std::array<Vec3, 8> hp = host.hex_points(n.hex);
    std::vector<Index> local(np);
    for (int i = 0; i < np; ++i) {
      const std::array<double, 8> w = trilinear_weights(templ.points[i]);
      NodeName name;
      Vec3 x = Vec3::Zero();
      for (int k = 0; k < 8; ++k) {
        x += w[k] * hp[frame[k]];
        const long long q = std::llround(w[k] * 1e6);
        if (q != 0) name.emplace_back(h[frame[k]], q);
      }
      std::sort(name.begin(), name.end());
      auto it = named.find(name);
      local[i] = it != named.end() ? it->second : (named[name] = out.mesh.nodes.add(x));
    }
    out.template_nodes.insert(out.template_nodes.end(), local.begin(), local.end());
    for (const auto& th : templ.hexes) {
      Hex g;
      for (int k = 0; k < 8; ++k) g[k] = local[th[k]];
      out.mesh.hexes.push_back(g);
      out.mesh.hex_block.push_back(0);
      for (int k = 0; k < 6; ++k) {  // template faces on z = 1 face the void
        bool on_top = true;
        for (int c : kHexFaces[k]) on_top = on_top && std::abs(templ.points[th[c]].z() - 1) < 1e-12;
        if (on_top) out.void_quads.push_back({g[kHexFaces[k][0]], g[kHexFaces[k][1]],
                                               g[kHexFaces[k][2]], g[kHexFaces[k][3]]});
      }
    }
    // The two void-facing triangles: canonical top (4,5,6,7) split on 4-6, outward = into the void.
    out.void_triangles.push_back({h[frame[4]], h[frame[5]], h[frame[6]]});
    out.void_triangles.push_back({h[frame[4]], h[frame[6]], h[frame[7]]});
  }
  if (out.mesh.hexes.empty()) return Status::Ok();
  out.mesh.blocks.push_back({1, "necklace", kNone, "geode"});
  return Status::Ok();
}

}  // namespace geode
