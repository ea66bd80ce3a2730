// See necklace.h.
#include "mesher/volume/geode/necklace.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "mesher/core/hex_table.h"
#include "mesher/core/quality.h"
#include "mesher/volume/geode/trilinear.h"

namespace geode {
namespace {

// A node's name: sorted (global corner id, weight in millionths) pairs with non-zero weight.
using NodeName = std::vector<std::pair<Index, long long>>;

// The rotation of the reference cube taking canonical corner k to host-local corner frame[k], with
// canonical top (side 5) onto `top_side` and canonical corner 4 onto host corner `start`.
// Found by search over the 24 rotations (the corner permutations preserving edges and handedness).
bool frame_search(int top_side, int start, std::array<int, 8>& frame) {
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

// frame_search for the 6 x 8 (top_side, start) pairs, searched once and kept: the search walks up
// to 8! permutations, and it ran for every necklace hex in every validity round (17% of the CPU
// samples of `geode mesh exhaust_manifold.brep`, perf).
bool frame_for(int top_side, int start, std::array<int, 8>& frame) {
  struct Entry {
    bool ok = false;
    std::array<int, 8> frame{};
  };
  static const std::array<Entry, 48> table = [] {
    std::array<Entry, 48> t;
    for (int side = 0; side < 6; ++side)
      for (int c = 0; c < 8; ++c) t[side * 8 + c].ok = frame_search(side, c, t[side * 8 + c].frame);
    return t;
  }();
  if (top_side < 0 || top_side > 5 || start < 0 || start > 7) return false;
  const Entry& e = table[top_side * 8 + start];
  if (e.ok) frame = e.frame;
  return e.ok;
}

}  // namespace

Vec3 necklace_point(const std::array<Vec3, 8>& c, const Vec3& p) {
  const double u = p.x(), v = p.y(), w = p.z();
  const Vec3 bottom = (1 - u) * (1 - v) * c[0] + u * (1 - v) * c[1] + u * v * c[2] + (1 - u) * v * c[3];
  const Vec3 top = u >= v ? Vec3(c[4] + u * (c[5] - c[4]) + v * (c[6] - c[5]))
                          : Vec3(c[4] + u * (c[6] - c[7]) + v * (c[7] - c[4]));
  return (1 - w) * bottom + w * top;
}

bool necklace_frame(int top_side, int diagonal_from, std::array<int, 8>& frame) {
  if (top_side < 0 || top_side > 5) return false;
  const auto& top = kHexFaces[top_side];
  if (std::find(top.begin(), top.end(), diagonal_from) == top.end()) return false;
  return frame_for(top_side, diagonal_from, frame);
}

std::vector<int> template_top_parents(const Vec3& p) {
  constexpr double kTol = 1e-9;
  const double x = p.x(), y = p.y();
  auto near = [](double a, double b) { return std::abs(a - b) < kTol; };
  if (!near(p.z(), 1)) return {};
  const bool x0 = near(x, 0), x1 = near(x, 1), y0 = near(y, 0), y1 = near(y, 1);
  if (x0 && y0) return {4};
  if (x1 && y0) return {5};
  if (x1 && y1) return {6};
  if (x0 && y1) return {7};
  if (y0) return near(x, 0.5) ? std::vector<int>{4, 5} : std::vector<int>{};
  if (x1) return near(y, 0.5) ? std::vector<int>{5, 6} : std::vector<int>{};
  if (y1) return near(x, 0.5) ? std::vector<int>{6, 7} : std::vector<int>{};
  if (x0) return near(y, 0.5) ? std::vector<int>{7, 4} : std::vector<int>{};
  if (near(x, y)) return near(x, 0.5) ? std::vector<int>{4, 6} : std::vector<int>{};
  return x > y ? std::vector<int>{4, 5, 6} : std::vector<int>{4, 6, 7};
}

Vec3 necklace_map_point(NecklaceMap map, const std::array<Vec3, 8>& c, const Vec3& p) {
  return map == NecklaceMap::kTrilinear ? trilinear_point(c, p) : necklace_point(c, p);
}

std::vector<Vec3> map_template(const std::array<Vec3, 8>& corners, const std::array<int, 8>& frame,
                               const CanonicalTemplate& templ, NecklaceMap map) {
  std::array<Vec3, 8> c;
  for (int k = 0; k < 8; ++k) c[k] = corners[frame[k]];
  std::vector<Vec3> out;
  out.reserve(templ.points.size());
  for (const Vec3& p : templ.points) {
    const std::vector<int> par = template_top_parents(p);
    Vec3 x = Vec3::Zero();
    for (int k : par) x += c[k];
    out.push_back(par.empty() ? necklace_map_point(map, c, p)
                              : Vec3(x / static_cast<double>(par.size())));
  }
  return out;
}

TemplateFit template_fit(const std::vector<Vec3>& p, const CanonicalTemplate& templ) {
  TemplateFit f;
  for (const auto& th : templ.hexes) {
    std::array<Vec3, 8> x;
    for (int k = 0; k < 8; ++k) x[k] = p[th[k]];
    f.min_sj = std::min(f.min_sj, hex_scaled_jacobian(x));
    if (!hex_valid_exact(x)) ++f.invalid;
  }
  return f;
}

NecklaceMap best_necklace_map(const std::array<Vec3, 8>& corners, const std::array<int, 8>& frame,
                              const CanonicalTemplate& templ, TemplateFit* fit) {
  const TemplateFit flat = template_fit(map_template(corners, frame, templ), templ);
  const TemplateFit tri =
      template_fit(map_template(corners, frame, templ, NecklaceMap::kTrilinear), templ);
  const bool use_tri = tri.invalid < flat.invalid ||
                       (tri.invalid == flat.invalid && tri.min_sj > flat.min_sj + 1e-9);  // ties: flat
  if (fit) *fit = use_tri ? tri : flat;
  return use_tri ? NecklaceMap::kTrilinear : NecklaceMap::kFlatTop;
}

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
                     const CanonicalTemplate& templ, NecklaceResult& out, bool best_fit_map) {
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
    std::array<Vec3, 8> corners;
    for (int k = 0; k < 8; ++k) corners[k] = hp[frame[k]];
    const NecklaceMap map =
        best_fit_map ? best_necklace_map(hp, frame, templ) : NecklaceMap::kFlatTop;
    out.trilinear_hexes += map == NecklaceMap::kTrilinear;
    for (int i = 0; i < np; ++i) {
      const std::array<double, 8> w = trilinear_weights(templ.points[i]);
      NodeName name;
      const Vec3 x = necklace_map_point(map, corners, templ.points[i]);
      for (int k = 0; k < 8; ++k) {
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
